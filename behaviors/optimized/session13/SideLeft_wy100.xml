<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt (session 13): cmaes on configs/sideleft.toml with [weights] w_y = 100, w_h = 0.5
(seed 2, 8,040 trials; runs/s13-side-wy100-s2), iteration 106 candidate 11, score -998.08, side speed 0.047 m/s.
On skillopt's default: no fall in 99/100 fresh seeds, 0.037 m/s left, |heading| median 9.3 deg; on the real
SimSpark (5 seeds, skillopt's noise): no fall, but 0.14 m to the RIGHT, heading -42 deg (docs/experiments.md,
"SideLeft on the default (session 13)"). Kept as the start of configs/sideleft_server.toml (session 14).
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.04">
]>
<behavior name="SideLeft" type="CPGBehavior">
  <patterns>
    &lleg1;: -15 &period; 1.570796327 -10;
    &rleg1;: -15 &period; 1.570796327 -10;
    &lleg2;: -6.04 &period; 1.3793 0;
    &rleg2;: 6.04 &period; 1.4671 0;
    &lleg3;: 18.82 &period; 0.0045 28.44;
    &rleg3;: -18.82 &period; 0.2172 28.44;
    &lleg4;: -17.64 &period; 0.2463 -46.33;
    &rleg4;: 17.64 &period; -0.1596 -46.33;
    &lleg5;: 13.32 &period; 0.1568 31;
    &rleg5;: -13.32 &period; 0.0539 31;
    &lleg6;: 17.17 &period; 1.4567 0;
    &rleg6;: -17.17 &period; 1.5328 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
