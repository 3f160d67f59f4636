<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: ga on ./configs/experiments/sideleft.toml (seed 1), iteration 28 candidate 1, score -1001.0090602144788 (lower is better), side speed (m/s) 0.14031452000177963
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.04">
]>
<behavior name="SideLeft" type="CPGBehavior">
  <patterns>
    &lleg1;: -15 &period; 1.570796327 -10;
    &rleg1;: -15 &period; 1.570796327 -10;
    &lleg2;: -6.819731568061809 &period; 1.629024803162872 0;
    &rleg2;: 6.819731568061809 &period; 1.3478152757011854 0;
    &lleg3;: 3.702626276967381 &period; 0.18106734794501927 28.44;
    &rleg3;: -3.702626276967381 &period; 0.1629072628334598 28.44;
    &lleg4;: -34 &period; 0.15222331487713048 -46.33;
    &rleg4;: 34 &period; -0.2350781740637456 -46.33;
    &lleg5;: 13.185273647672515 &period; -0.11222612025302856 31;
    &rleg5;: -13.185273647672515 &period; 0.14769466364106604 31;
    &lleg6;: 29.942339551030972 &period; 1.4862578985189892 0;
    &rleg6;: -29.942339551030972 &period; 1.5910380436755396 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
