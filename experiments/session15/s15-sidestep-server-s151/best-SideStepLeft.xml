<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: hc on configs/sidestep_server.toml (seed 151), iteration 143 candidate 1, score -1027.562252700022 (lower is better), side speed (m/s) 0.2897259204911462
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.38">
]>
<behavior name="SideStepLeft" type="CPGBehavior">
  <patterns>
    &lleg1;: 4 &period; 1.5708 0;
    &rleg1;: 4 &period; 1.5708 0;
    &lleg2;: 10.21 &period; -1.5708 0;
    &rleg2;: -10.21 &period; -1.5708 0;
    &lleg3;: 7.59 &period; 0 26.07;
    &rleg3;: -7.59 &period; 0 27.1;
    &lleg4;: -16 &period; 0 -50.51;
    &rleg4;: 16 &period; 0 -51.17;
    &lleg5;: 8 &period; 0 32.92;
    &rleg5;: -8 &period; 0 32.92;
    &lleg6;: -10 &period; -1.5708 1.5;
    &rleg6;: 10 &period; -1.5708 0.4;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
