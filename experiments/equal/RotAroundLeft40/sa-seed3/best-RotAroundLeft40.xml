<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: sa on ./configs/experiments/rotate40.toml (seed 3), iteration 69 candidate 1, score -8500.664847729928 (lower is better), rotation (deg) 91.99598540900209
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
    &rleg2;: 18 &period; 1.533660530679977 0;
    &lleg3;: 7.2 &period; 0 28.44;
    &rleg3;: -7.2 &period; 0 28.44;
    &lleg4;: -13.259429816093672 &period; 0.05311119695729709 -46.33;
    &rleg4;: 14.136967046649811 &period; 0 -46.33;
    &lleg5;: 7.2 &period; -0.013034932100993324 31;
    &rleg5;: -4.144257924419441 &period; 0.048943453135311024 31;
    &lleg6;: 18 &period; 1.570796327 0;
    &rleg6;: -18 &period; 1.6009688267894768 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
