<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: sa on ./configs/experiments/sideleft.toml (seed 1), iteration 30 candidate 2, score -1000.2416118268044 (lower is better), side speed (m/s) 0.0935776669783311
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.25">
]>
<behavior name="SideLeft" type="CPGBehavior">
  <patterns>
    &lleg1;: -15 &period; 1.570796327 -10;
    &rleg1;: -15 &period; 1.570796327 -10;
    &lleg2;: -9.034398190651451 &period; 1.570796327 0;
    &rleg2;: 9.034398190651451 &period; 1.5010115607610008 0;
    &lleg3;: 12 &period; 0 28.44;
    &rleg3;: -12 &period; 0 28.44;
    &lleg4;: -37.86105404183762 &period; 0.08130985351119834 -46.33;
    &rleg4;: 37.86105404183762 &period; 0.022162210844636418 -46.33;
    &lleg5;: 9.479773735753291 &period; 0 31;
    &rleg5;: -9.479773735753291 &period; -0.08725997582898186 31;
    &lleg6;: 10 &period; 1.53832954744818 0;
    &rleg6;: -10 &period; 1.570796327 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
