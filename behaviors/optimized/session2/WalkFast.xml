<?xml version="1.0" encoding="UTF-8"?>
<!--
(Session 12: moved to behaviors/optimized/session2/; optimized on rapier's settings, the default
up to session 11: play and validate it with --physics rapier. docs/experiments.md,
"Re-validation on the default of session 12", has its figures on the new default.)
skillopt behaviors/optimized/WalkFast.xml: the best of the CMA-ES run on configs/walk.toml (seed 1,
40 generations x 12 candidates x 8 experiments = 3,840 trials, `skillopt optimize configs/walk.toml
--local-workers 1`), copied from runs/walk-2/best-Walk.xml. 100 fresh seeds 2^40 .. 2^40+99:
0.704 +- 0.039 m/s forward, but it falls in 8 of 100, each time in the second after it stopped;
behaviors/optimized/Walk.xml is the one that does not fall (docs/experiments.md, "Forward walk").
-->
<!--
Optimized by skillopt: cmaes on configs/walk.toml (seed 1), iteration 36 candidate 4, score -1068.7665174203112 (lower is better), walk speed (m/s) 0.7071519832883917
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.2982">
]>
<behavior name="Walk" type="CPGBehavior">
  <patterns>
    &lleg1;: 0 &period; 0 0;
    &rleg1;: 0 &period; 0 0;
    &lleg2;: -2.22 &period; -0.8 2.28;
    &rleg2;: -2.22 &period; -0.8 -0.33;
    &lleg3;: 32.2 &period; -0.6747 32.87;
    &rleg3;: -32.2 &period; -0.6747 30.79;
    &lleg4;: -32.22 &period; 0 -53.74;
    &rleg4;: 32.22 &period; 0 -45.64;
    &lleg5;: 18.13 &period; 0.6747 33.71;
    &rleg5;: -18.13 &period; 0.6747 27.13;
    &lleg6;: 1.37 &period; -0.8 0.91;
    &rleg6;: 1.37 &period; -0.8 1.71;
    &larm1;: -0.9 &period; 0 -90;
    &rarm1;: 0.9 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
