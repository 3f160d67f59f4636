<?xml version="1.0" encoding="UTF-8"?>
<!--
skillopt behaviors/optimized/SideStepLeft.xml (session 15): the hand-designed side walk with
lifted steps (behaviors/walk/SideStepLeft.xml) optimized with SimSpark in the loop (hill
climbing on configs/sidestep_server.toml, seed 151, 150 iterations, 2,274 trials, half on the
real SimSpark; run record experiments/session15/s15-sidestep-server-s151/; docs/experiments.md,
"A side walk with lifted steps"). Hip roll amplitude 10 -> 10.21 deg, hip pitch 7.59, the
offsets of hip and knee pitch and ankle roll a little apart per leg.
skillopt, noise on, `skillopt validate FILE --scenario side-left --seeds 100 [--seed-base 2^41]`:
no fall in 99/100 and 99/100, 1.12 m left in 4 s (0.28 m/s), |heading| < 15 deg in every
upright trial (max 9.6 / 12.4), mean +1.8 / +2.9 deg.
Real SimSpark 0.7.3 with skillopt's noise (scripts/simspark-validate.sh FILE side-left 4
--agent-noise, seeds 0-19): no fall in 20/20, 1.20 m left (0.30 m/s), heading +1.2 deg mean,
|heading| < 15 deg in 20/20 (max 4.5).
Its mirror is SideStepRight.xml (same folder).
-->
<!--
Optimized by skillopt: hc on configs/sidestep_server.toml (seed 151), iteration 143 candidate 1, score -1027.562252700022 (lower is better), side speed (m/s) 0.2897259204911462
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.38">
]>
<behavior name="SideStepLeft" type="CPGBehavior">
  <patterns>
    &lleg1;: 4 &period; 1.5708 0;
    &rleg1;: 4 &period; 1.5708 0;
    &lleg2;: 10.21 &period; -1.5708 0;
    &rleg2;: -10.21 &period; -1.5708 0;
    &lleg3;: 7.59 &period; 0 26.07;
    &rleg3;: -7.59 &period; 0 27.1;
    &lleg4;: -16 &period; 0 -50.51;
    &rleg4;: 16 &period; 0 -51.17;
    &lleg5;: 8 &period; 0 32.92;
    &rleg5;: -8 &period; 0 32.92;
    &lleg6;: -10 &period; -1.5708 1.5;
    &rleg6;: 10 &period; -1.5708 0.4;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
