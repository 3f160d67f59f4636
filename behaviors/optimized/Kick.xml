<?xml version="1.0" encoding="UTF-8"?>
<!--
skillopt behaviors/optimized/Kick.xml: the kick optimized on the SimSpark-like default physics
of session 12 (docs/experiments.md, "Walk and kick re-optimized on the new default"), copied from
experiments/session12/s12-kick-cmaes-s1/best-Kick.xml (CMA-ES on configs/kick.toml, seed 1, 100 generations, robust scoring with 6 confirmation experiments, 7728 trials).
skillopt, 100 fresh seeds with noise: no fall in 100, ball 2.64 +- 1.16 m (median 3.11 m; under 1 m in 17).
Real SimSpark with skillopt's noise (scripts/simspark-validate.sh FILE kick 2 --agent-noise): no fall in 10 of 10, ball 2.91-2.96 m, 1-3 deg; noiseless 2.95 m.
The rapier-era Kick (sessions 4-11) is in behaviors/optimized/session2/.
Reproduce the check: skillopt validate behaviors/optimized/Kick.xml --scenario kick --seeds 100
-->
<!--
Optimized by skillopt: cmaes on configs/kick.toml (seed 1), iteration 96 candidate 5, score -1324.5989105344602 (lower is better), kick distance (m) 3.276437546300514
-->
<behavior name="Kick" type="SlotBehavior">
  <slot name="0" delta="0.4853">
    <move id="&lleg2;" angle="-4.94" />
    <move id="&rleg2;" angle="-4.94" />
    <move id="&lleg6;" angle="8.96" />
    <move id="&rleg6;" angle="8.96" />
  </slot>
  <slot name="1" delta="0.1424">
    <move id="&rleg2;" angle="-0.93" />
    <move id="&rleg3;" angle="28.65" />
    <move id="&rleg4;" angle="-92.59" />
    <move id="&rleg5;" angle="48.51" />
  </slot>
  <slot name="2" delta="0.1567">
    <move id="&rleg3;" angle="86.53" />
    <move id="&rleg4;" angle="-30.72" />
    <move id="&rleg5;" angle="-7.82" />
  </slot>
  <slot name="3" delta="0.3729">
    <move id="&lleg2;" angle="1.05" />
    <move id="&rleg2;" angle="1.05" />
    <move id="&rleg3;" angle="28.19" />
    <move id="&rleg4;" angle="-58.01" />
    <move id="&rleg5;" angle="31.5" />
    <move id="&lleg6;" angle="-4.18" />
    <move id="&rleg6;" angle="-4.18" />
  </slot>
</behavior>
