<?xml version="1.0" encoding="UTF-8"?>
<!--
(Session 12: moved to behaviors/optimized/session2/; optimized on rapier's settings, the default
up to session 11: play and validate it with --physics rapier. docs/experiments.md,
"Re-validation on the default of session 12", has its figures on the new default.)
skillopt behaviors/optimized/Kick.xml: the best of the CMA-ES run on configs/kick.toml (seed 1,
40 generations x 12 candidates x 6 experiments = 2,880 trials, `skillopt optimize configs/kick.toml
--local-workers 1`), copied from runs/kick-1/best-Kick.xml.
skillopt, kick scenario, 100 fresh seeds 2^40 .. 2^40+99: ball 2.94 +- 0.56 m (hand-designed
behaviors/kick/Kick.xml: 2.12), direction -0.3 +- 2.0 deg, no fall in 100 of 100.
The real SimSpark (`skillopt run --server`): it MISSES the ball (0 m, robot up; the hand-designed
kick sends it 1.15 m there): its swing (0.129 s) is faster than SimSpark's legs follow, and a 0.2 s
swing does not help this one either (docs/experiments.md, "Kick").
-->
<!--
Optimized by skillopt: cmaes on configs/kick.toml (seed 1), iteration 32 candidate 7, score -1342.0223618386613 (lower is better), kick distance (m) 3.433623051624083
-->
<behavior name="Kick" type="SlotBehavior">
  <slot name="0" delta="0.3368">
    <move id="&lleg2;" angle="-8.98" />
    <move id="&rleg2;" angle="-8.98" />
    <move id="&lleg6;" angle="9.39" />
    <move id="&rleg6;" angle="9.39" />
  </slot>
  <slot name="1" delta="0.2662">
    <move id="&rleg2;" angle="-10.47" />
    <move id="&rleg3;" angle="23.47" />
    <move id="&rleg4;" angle="-84.77" />
    <move id="&rleg5;" angle="41.82" />
  </slot>
  <slot name="2" delta="0.1287">
    <move id="&rleg3;" angle="81.16" />
    <move id="&rleg4;" angle="-14.45" />
    <move id="&rleg5;" angle="6.04" />
  </slot>
  <slot name="3" delta="0.3334">
    <move id="&lleg2;" angle="7.2" />
    <move id="&rleg2;" angle="7.2" />
    <move id="&rleg3;" angle="28.18" />
    <move id="&rleg4;" angle="-54.69" />
    <move id="&rleg5;" angle="21.42" />
    <move id="&lleg6;" angle="0.42" />
    <move id="&rleg6;" angle="0.42" />
  </slot>
</behavior>
