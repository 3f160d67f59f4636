<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: hcr on ./configs/experiments/sideleft.toml (seed 1), iteration 83 candidate 2, score -1000.7639977629226 (lower is better), side speed (m/s) 0.10381525944748622
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.25">
]>
<behavior name="SideLeft" type="CPGBehavior">
  <patterns>
    &lleg1;: -15 &period; 1.570796327 -10;
    &rleg1;: -15 &period; 1.570796327 -10;
    &lleg2;: -9.034398190651451 &period; 1.570796327 0;
    &rleg2;: 9.034398190651451 &period; 1.570796327 0;
    &lleg3;: 9.914648473713536 &period; -0.010909660271054958 28.44;
    &rleg3;: -9.914648473713536 &period; 0 28.44;
    &lleg4;: -30.496560112876477 &period; 0 -46.33;
    &rleg4;: 30.496560112876477 &period; 0 -46.33;
    &lleg5;: 12 &period; 0 31;
    &rleg5;: -12 &period; 0.01419749479362005 31;
    &lleg6;: 14.762249964055277 &period; 1.6113613495717314 0;
    &rleg6;: -14.762249964055277 &period; 1.570796327 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
