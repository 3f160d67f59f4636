<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on ./configs/experiments/sideleft.toml (seed 3), iteration 0 candidate 5, score -1000.9914701857809 (lower is better), side speed (m/s) 0.16770806305779437
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.41534281241847926">
]>
<behavior name="SideLeft" type="CPGBehavior">
  <patterns>
    &lleg1;: -15 &period; 1.570796327 -10;
    &rleg1;: -15 &period; 1.570796327 -10;
    &lleg2;: -13.373734845488608 &period; 1.6178984081895609 0;
    &rleg2;: 13.373734845488608 &period; 1.640457347885463 0;
    &lleg3;: 9.329226150914605 &period; -0.053656668740683526 28.44;
    &rleg3;: -9.329226150914605 &period; 0.09139996721766253 28.44;
    &lleg4;: -33.46942352267646 &period; -0.07083653767573855 -46.33;
    &rleg4;: 33.46942352267646 &period; 0.053424454652106955 -46.33;
    &lleg5;: 13.20082169803048 &period; -0.10223578282934218 31;
    &rleg5;: -13.20082169803048 &period; 0.0021271267425612634 31;
    &lleg6;: 6.095659405132514 &period; 1.5519698341154322 0;
    &rleg6;: -6.095659405132514 &period; 1.502785344180287 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
