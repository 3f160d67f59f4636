<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: pso on ./configs/experiments/sideleft.toml (seed 1), iteration 13 candidate 16, score -1001.3983298617411 (lower is better), side speed (m/s) 0.1698574479397642
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.2949471557765214">
]>
<behavior name="SideLeft" type="CPGBehavior">
  <patterns>
    &lleg1;: -15 &period; 1.570796327 -10;
    &rleg1;: -15 &period; 1.570796327 -10;
    &lleg2;: -9.70337332774976 &period; 1.527707791731817 0;
    &rleg2;: 9.70337332774976 &period; 1.520440608963113 0;
    &lleg3;: 10.070777877522573 &period; 0.023045313686486983 28.44;
    &rleg3;: -10.070777877522573 &period; -0.009609661976423163 28.44;
    &lleg4;: -33.61426016411281 &period; -0.031165123292777028 -46.33;
    &rleg4;: 33.61426016411281 &period; 0.0247166946123714 -46.33;
    &lleg5;: 13.83981164522731 &period; -0.0632621538761645 31;
    &rleg5;: -13.83981164522731 &period; 0.028873229357206535 31;
    &lleg6;: 9.526177036042112 &period; 1.5725022655659666 0;
    &rleg6;: -9.526177036042112 &period; 1.543392300078005 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
