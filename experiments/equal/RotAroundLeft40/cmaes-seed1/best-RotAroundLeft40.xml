<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on ./configs/experiments/rotate40.toml (seed 1), iteration 25 candidate 7, score -8339.700519743548 (lower is better), rotation (deg) 93.56647486699562
-->
<!DOCTYPE behavior [
  <!ENTITY amp4 "21.6">
  <!ENTITY period "0.40919013960330364">
]>
<behavior name="RotAroundLeft40" type="CPGBehavior">
  <patterns>
    &lleg1;: -&amp4; &period; 1.570796327 0;
    &rleg1;: -&amp4; &period; 1.570796327 0;
    &lleg2;: -23.209770879411092 &period; 1.62196509488175 0;
    &rleg2;: 15.757740207885737 &period; 1.6614968650700017 0;
    &lleg3;: 10.551181531477871 &period; 0.03399576144019522 28.44;
    &rleg3;: -11.567053464066895 &period; -0.04680046331917923 28.44;
    &lleg4;: -18.344427631137233 &period; -0.10470844840242388 -46.33;
    &rleg4;: 9.583964786811126 &period; 0.01945481373837138 -46.33;
    &lleg5;: 7.835022805854774 &period; -0.05790827741389618 31;
    &rleg5;: 4.192138122247836 &period; -0.11354942666148544 31;
    &lleg6;: 15.923739950145295 &period; 1.5243046908199511 0;
    &rleg6;: -21.03813389387729 &period; 1.5474997815160165 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
