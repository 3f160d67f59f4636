<?xml version="1.0" encoding="UTF-8"?>
<!--
skillopt behaviors/optimized/Walk.xml: the walk optimized on the SimSpark-like default physics
of session 12 (docs/experiments.md, "Walk and kick re-optimized on the new default"), copied from
experiments/session12/s12-walk-cmaes-long-s1/best-Walk.xml (CMA-ES on configs/walk.toml, seed 1, 200 generations, robust scoring with 8 confirmation experiments, 21,096 trials).
skillopt, 100 fresh seeds with noise (2^40 ..): no fall in 89, 0.469 m/s forward (heading -0.8 +- 13.1 deg).
Real SimSpark with skillopt's noise (scripts/simspark-validate.sh FILE walk 2 --agent-noise): no fall in 10 of 10, 0.462 m/s.
The rapier-era Walk (sessions 4-11) is in behaviors/optimized/session2/.
Reproduce the check: skillopt validate behaviors/optimized/Walk.xml --scenario walk --seeds 100
-->
<!--
Optimized by skillopt: cmaes on configs/walk.toml (seed 1), iteration 182 candidate 1, score -1045.7177364159147 (lower is better), walk speed (m/s) 0.469323939967724
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.3105">
]>
<behavior name="Walk" type="CPGBehavior">
  <patterns>
    &lleg1;: 0 &period; 0 0;
    &rleg1;: 0 &period; 0 0;
    &lleg2;: 6.64 &period; -0.8 10.68;
    &rleg2;: 6.64 &period; -0.8 5.59;
    &lleg3;: 24.48 &period; -0.6747 27.72;
    &rleg3;: -24.48 &period; -0.6747 22.23;
    &lleg4;: -24.52 &period; 0 -50.87;
    &rleg4;: 24.52 &period; 0 -38.18;
    &lleg5;: 21.26 &period; 0.6747 32.92;
    &rleg5;: -21.26 &period; 0.6747 25.13;
    &lleg6;: 4.09 &period; -0.8 -3.9;
    &rleg6;: 4.09 &period; -0.8 -2.54;
    &larm1;: 10.28 &period; 0 -90;
    &rarm1;: -10.28 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
