<?xml version="1.0" encoding="UTF-8"?>
<!--
skillopt behaviors/optimized/GetUpBack.xml (session 15): session 12's optimized GetUpBack
(behaviors/optimized/session12/GetUpBack.xml: hill climbing on configs/getupback.toml, 1.74 s,
95/100 on skillopt, 19/20 on SimSpark) with four deltas shortened by line searches on both
simulators (docs/experiments.md, "GetUpBack: a shorter wait, on both simulators"): slot 1 (the
wait lying with the hips at 100 deg and the arms back) 0.9 -> 0.6 s, then slot 5 0.2 -> 0.15,
slot 8 0.1313 -> 0.1 and slot 10 (the ZeroWalk pose) 0.1 -> 0.05 s.
skillopt, noise on, `skillopt validate FILE --scenario getup-back --seeds 200 [--seed-base B]`:
up in 200/200 (2^40 ..), 200/200 (2^41 ..), 199/200 (3 x 2^40 ..): 599/600, time 1.32 s;
FCP's up time (`skillopt run FILE --scenario getup-back --seed 0 --repeat 20 --json`) 1.54 s.
Real SimSpark 0.7.3 with skillopt's noise (scripts/simspark-validate.sh FILE getup-back 12
--agent-noise: 12 rounds of 5, seeds 0-59): up in 54 of 55 (five lost to the server), 1.32 s,
FCP's up time 1.49 s.
Slot 1 alone at 0.55 s falls on skillopt (8/200 up) and still gets up on SimSpark (5/6): the
margin is skillopt's.
Reproduce the check: skillopt validate behaviors/optimized/GetUpBack.xml --scenario getup-back --seeds 200
-->
<!--
Optimized by skillopt: hc on configs/getupback.toml (seed 1), iteration 64 candidate 4, score -982.5999999999996 (lower is better), time to get up (s) 1.7400000000000002
-->
<behavior name="GetUpBack" type="ExpediteSlotBehavior">
  <slot name="0" delta="0.5">
    <move id="2" angle="0" />
    <move id="3" angle="0" />
    <move id="4" angle="0" />
    <move id="5" angle="0" />
    <move id="6" angle="0" />
    <move id="7" angle="0" />
    <move id="8" angle="0" />
    <move id="9" angle="0" />
    <move id="10" angle="0" />
    <move id="13" angle="0" />
    <move id="14" angle="-90" />
    <move id="15" angle="-90" />
  </slot>
  <slot name="1" delta="0.6">
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="0" />
    <move id="9" angle="0" />
    <move id="10" angle="30" />
    <move id="11" angle="30" />
    <move id="14" angle="-117.857" />
    <move id="15" angle="-117.857" />
  </slot>
  <slot name="2" delta="0.0333">
    <move id="2" angle="-90" />
    <move id="3" angle="-90" />
    <move id="14" angle="90" />
    <move id="15" angle="90" />
  </slot>
  <slot name="3" delta="0.05">
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="-120" />
    <move id="9" angle="-120" />
    <move id="10" angle="45" />
    <move id="11" angle="45" />
    <move id="14" angle="80" />
    <move id="15" angle="80" />
  </slot>
  <slot name="4" delta="0.1">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="8" angle="-120" />
    <move id="9" angle="-120" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="50" />
    <move id="15" angle="50" />
  </slot>
  <slot name="5" delta="0.15">
    <move id="2" angle="-90" />
    <move id="3" angle="-90" />
    <move id="8" angle="-100" />
    <move id="9" angle="-100" />
    <move id="10" angle="-45" />
    <move id="11" angle="-45" />
    <move id="12" angle="-26.4712" />
    <move id="13" angle="25" />
  </slot>
  <slot name="6" delta="0">
    <move id="14" angle="20" />
    <move id="15" angle="20" />
  </slot>
  <slot name="7" delta="0">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="8" angle="-120" />
    <move id="9" angle="-120" />
    <move id="10" angle="45" />
    <move id="11" angle="45" />
  </slot>
  <slot name="8" delta="0.1">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="-120" />
    <move id="9" angle="-120" />
    <move id="10" angle="45" />
    <move id="11" angle="45" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="0" />
    <move id="15" angle="0" />
  </slot>
  <slot name="9" delta="0.1677">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="-120" />
    <move id="9" angle="-120" />
    <move id="10" angle="37.311" />
    <move id="11" angle="37.311" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="0" />
    <move id="15" angle="0" />
  </slot>
  <slot name="10" delta="0.05">
    <move id="2" angle="0" />
    <move id="3" angle="0" />
    <move id="4" angle="0" />
    <move id="5" angle="0" />
    <move id="6" angle="28.44" />
    <move id="7" angle="28.44" />
    <move id="8" angle="-46.33" />
    <move id="9" angle="-46.33" />
    <move id="10" angle="31" />
    <move id="11" angle="31" />
    <move id="12" angle="0" />
    <move id="13" angle="0" />
    <move id="14" angle="-90" />
    <move id="15" angle="-90" />
    <move id="16" angle="0" />
    <move id="17" angle="0" />
    <move id="18" angle="0" />
    <move id="19" angle="0" />
    <move id="20" angle="0" />
    <move id="21" angle="0" />
  </slot>
</behavior>
