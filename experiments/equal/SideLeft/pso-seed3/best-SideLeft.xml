<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: pso on ./configs/experiments/sideleft.toml (seed 3), iteration 14 candidate 12, score -1001.4763993621397 (lower is better), side speed (m/s) 0.16142873794500348
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.1669793055879189">
]>
<behavior name="SideLeft" type="CPGBehavior">
  <patterns>
    &lleg1;: -15 &period; 1.570796327 -10;
    &rleg1;: -15 &period; 1.570796327 -10;
    &lleg2;: -9.481700984312535 &period; 1.6290765875091289 0;
    &rleg2;: 9.481700984312535 &period; 1.6160159470267033 0;
    &lleg3;: 6.692503289481706 &period; 0.011500920002118624 28.44;
    &rleg3;: -6.692503289481706 &period; -0.03908512642236134 28.44;
    &lleg4;: -34.766789059768065 &period; 0.012593256327573826 -46.33;
    &rleg4;: 34.766789059768065 &period; -0.0003298940307518482 -46.33;
    &lleg5;: 11.029936569045402 &period; 0.012263774059480825 31;
    &rleg5;: -11.029936569045402 &period; 0.020644854309962334 31;
    &lleg6;: 7.95377786911886 &period; 1.5786057020828574 0;
    &rleg6;: -7.95377786911886 &period; 1.57962773688478 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
