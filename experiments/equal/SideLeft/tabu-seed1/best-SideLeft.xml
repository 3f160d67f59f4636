<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: tabu on ./configs/experiments/sideleft.toml (seed 1), iteration 74 candidate 2, score -1001.3348303097791 (lower is better), side speed (m/s) 0.14838230061850038
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.25">
]>
<behavior name="SideLeft" type="CPGBehavior">
  <patterns>
    &lleg1;: -15 &period; 1.570796327 -10;
    &rleg1;: -15 &period; 1.570796327 -10;
    &lleg2;: -9.034398190651451 &period; 1.570796327 0;
    &rleg2;: 9.034398190651451 &period; 1.570796327 0;
    &lleg3;: 12 &period; 0.04369691386418349 28.44;
    &rleg3;: -12 &period; 0 28.44;
    &lleg4;: -34 &period; -0.0750293024708081 -46.33;
    &rleg4;: 34 &period; -0.06209318328788838 -46.33;
    &lleg5;: 12 &period; 0 31;
    &rleg5;: -12 &period; 0 31;
    &lleg6;: 17.3936955001996 &period; 1.6200278815470222 0;
    &rleg6;: -17.3936955001996 &period; 1.6433766278244542 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
