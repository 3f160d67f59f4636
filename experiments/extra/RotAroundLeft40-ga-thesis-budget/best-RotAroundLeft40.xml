<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: ga on configs/experiments/rotate40.toml (seed 1), iteration 68 candidate 6, score -8667.5930995523 (lower is better), rotation (deg) 100.19056180814778
-->
<!DOCTYPE behavior [
  <!ENTITY amp4 "21.6">
  <!ENTITY period "0.04">
]>
<behavior name="RotAroundLeft40" type="CPGBehavior">
  <patterns>
    &lleg1;: -&amp4; &period; 1.570796327 0;
    &rleg1;: -&amp4; &period; 1.570796327 0;
    &lleg2;: -23.424646587689118 &period; 1.4484111101844035 0;
    &rleg2;: 8.9114305896134 &period; 1.670216550553812 0;
    &lleg3;: 7.2 &period; -0.028995639264437115 28.44;
    &rleg3;: -1.2959939297623517 &period; 0 28.44;
    &lleg4;: -12.69875846407048 &period; 0.2365068682957277 -46.33;
    &rleg4;: 22.304424502568125 &period; 0.06148950934733133 -46.33;
    &lleg5;: 11.569882963253846 &period; -0.009284263665401166 31;
    &rleg5;: -2.466613857675285 &period; 0.0515261304250752 31;
    &lleg6;: 12.298532570134686 &period; 1.6460331558281942 0;
    &rleg6;: -18 &period; 1.4616075764144365 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
