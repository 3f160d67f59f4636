<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: hc on ./configs/experiments/sideleft.toml (seed 1), iteration 71 candidate 2, score -1000.9727661279469 (lower is better), side speed (m/s) 0.10357763001581795
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.04999999999999999">
]>
<behavior name="SideLeft" type="CPGBehavior">
  <patterns>
    &lleg1;: -15 &period; 1.570796327 -10;
    &rleg1;: -15 &period; 1.570796327 -10;
    &lleg2;: -10.280391636961538 &period; 1.761386281317781 0;
    &rleg2;: 10.280391636961538 &period; 1.601097182069346 0;
    &lleg3;: 12 &period; 0.13235413494290332 28.44;
    &rleg3;: -12 &period; 0 28.44;
    &lleg4;: -36.30528358544338 &period; 0 -46.33;
    &rleg4;: 36.30528358544338 &period; -0.0011381315310769568 -46.33;
    &lleg5;: 11.766340302532052 &period; 0 31;
    &rleg5;: -11.766340302532052 &period; 0 31;
    &lleg6;: 7.916666666666666 &period; 1.570796327 0;
    &rleg6;: -7.916666666666666 &period; 1.5532611099459803 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
