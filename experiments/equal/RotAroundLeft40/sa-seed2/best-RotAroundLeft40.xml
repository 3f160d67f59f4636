<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: sa on ./configs/experiments/rotate40.toml (seed 2), iteration 69 candidate 1, score -8539.544246690974 (lower is better), rotation (deg) 85.94704143474249
-->
<!DOCTYPE behavior [
  <!ENTITY amp4 "21.6">
  <!ENTITY period "0.25">
]>
<behavior name="RotAroundLeft40" type="CPGBehavior">
  <patterns>
    &lleg1;: -&amp4; &period; 1.570796327 0;
    &rleg1;: -&amp4; &period; 1.570796327 0;
    &lleg2;: -18.85261612672027 &period; 1.570796327 0;
    &rleg2;: 18 &period; 1.5152592156315463 0;
    &lleg3;: 7.2 &period; 0 28.44;
    &rleg3;: -7.2 &period; 0.06362899743419666 28.44;
    &lleg4;: -14.4 &period; 0 -46.33;
    &rleg4;: 14.4 &period; 0.017428424894532807 -46.33;
    &lleg5;: 7.2 &period; 0 31;
    &rleg5;: -2.998278894327986 &period; 0.05303951193332791 31;
    &lleg6;: 16.331570952872102 &period; 1.639152719088063 0;
    &rleg6;: -18 &period; 1.6611324785263113 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
