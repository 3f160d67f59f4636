<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on configs/walk.toml (seed 1), iteration 36 candidate 9, score -1031.7671501295958 (lower is better), walk speed (m/s) 0.3238503727031876
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.3527">
]>
<behavior name="Walk" type="CPGBehavior">
  <patterns>
    &lleg1;: 0 &period; 0 0;
    &rleg1;: 0 &period; 0 0;
    &lleg2;: 2.81 &period; -0.8 6.4;
    &rleg2;: 2.81 &period; -0.8 4.44;
    &lleg3;: 21.01 &period; -0.6747 32.62;
    &rleg3;: -21.01 &period; -0.6747 27.7;
    &lleg4;: -26.12 &period; 0 -47.62;
    &rleg4;: 26.12 &period; 0 -38.01;
    &lleg5;: 21.35 &period; 0.6747 29.74;
    &rleg5;: -21.35 &period; 0.6747 25.73;
    &lleg6;: -1.33 &period; -0.8 -3.2;
    &rleg6;: -1.33 &period; -0.8 -1.12;
    &larm1;: 5.64 &period; 0 -90;
    &rarm1;: -5.64 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
