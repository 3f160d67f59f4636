<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on ./configs/experiments/sideleft.toml (seed 2), iteration 8 candidate 4, score -1001.454412201338 (lower is better), side speed (m/s) 0.16613104591460098
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.07627243187509666">
]>
<behavior name="SideLeft" type="CPGBehavior">
  <patterns>
    &lleg1;: -15 &period; 1.570796327 -10;
    &rleg1;: -15 &period; 1.570796327 -10;
    &lleg2;: -24.448034370326557 &period; 1.664934540974179 0;
    &rleg2;: 24.448034370326557 &period; 1.616106060181609 0;
    &lleg3;: 9.633013702537278 &period; -0.04878779217526688 28.44;
    &rleg3;: -9.633013702537278 &period; 0.05048549756364218 28.44;
    &lleg4;: -35.6475478299385 &period; -0.024786144867389906 -46.33;
    &rleg4;: 35.6475478299385 &period; 0.03213776690888852 -46.33;
    &lleg5;: 13.843462000510865 &period; -0.02076133434598325 31;
    &rleg5;: -13.843462000510865 &period; -0.09584944365045643 31;
    &lleg6;: 18.262622000607518 &period; 1.5027387556370615 0;
    &rleg6;: -18.262622000607518 &period; 1.4520114260560604 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
