<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: hc on ./configs/experiments/rotate40.toml (seed 1), iteration 25 candidate 1, score -8437.812927604038 (lower is better), rotation (deg) 100.55434306581704
-->
<!DOCTYPE behavior [
  <!ENTITY amp4 "21.6">
  <!ENTITY period "0.25">
]>
<behavior name="RotAroundLeft40" type="CPGBehavior">
  <patterns>
    &lleg1;: -&amp4; &period; 1.570796327 0;
    &rleg1;: -&amp4; &period; 1.570796327 0;
    &lleg2;: -18 &period; 1.570796327 0;
    &rleg2;: 18 &period; 1.570796327 0;
    &lleg3;: 7.2 &period; 0 28.44;
    &rleg3;: -7.2 &period; -0.015998851476614687 28.44;
    &lleg4;: -14.4 &period; 0 -46.33;
    &rleg4;: 14.4 &period; 0 -46.33;
    &lleg5;: 7.2 &period; 0 31;
    &rleg5;: -7.2 &period; 0 31;
    &lleg6;: 18 &period; 1.570796327 0;
    &rleg6;: -18 &period; 1.5271630957001419 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
