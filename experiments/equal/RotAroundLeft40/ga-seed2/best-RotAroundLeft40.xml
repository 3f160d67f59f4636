<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: ga on ./configs/experiments/rotate40.toml (seed 2), iteration 9 candidate 10, score -8525.579708543006 (lower is better), rotation (deg) 100.32377765776351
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
    &rleg2;: 15.083148839875166 &period; 1.570796327 0;
    &lleg3;: 7.2 &period; 0 28.44;
    &rleg3;: -7.2 &period; 0.0533655761779228 28.44;
    &lleg4;: -14.4 &period; 0 -46.33;
    &rleg4;: 12.601155520385575 &period; 0 -46.33;
    &lleg5;: 7.2 &period; 0 31;
    &rleg5;: -7.2 &period; -0.013481838644812172 31;
    &lleg6;: 18 &period; 1.570796327 0;
    &rleg6;: -18 &period; 1.570796327 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
