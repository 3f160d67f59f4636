<?xml version="1.0" encoding="UTF-8"?>
<!--
skillopt behaviors/optimized/GetUpFront.xml (session 15): session 14's GetUpFront (optimized with
SimSpark in the loop; now behaviors/optimized/session14/GetUpFront.xml: 1.18 s, 96/100 on
skillopt, 28/28 on SimSpark) with five deltas shortened by line searches on both simulators
(docs/experiments.md, "GetUpFront: shorter slots, on both simulators"): slot 0 (legs
straight, arms forward at 50 deg; not among appendix A.2's optimized slots, so no search had
touched it) 0.3 -> 0.1 s, then slot 1 0.033 -> 0.02, slot 2 0.1 -> 0.07, slot 5 0.1612 -> 0.12,
slot 6 0.0731 -> 0.05 s.
skillopt, noise on, `skillopt validate FILE --scenario getup-front --seeds 200 [--seed-base B]`:
up in 193/200 (2^40 ..), 195/200 (2^41 ..), 193/200 (3 x 2^40 ..): 581/600, time 0.86 s (session
14's: 581/600 at 1.18 s); FCP's up time 1.04 s (`skillopt run FILE --scenario getup-front
--seed 0 --repeat 20 --json`).
Real SimSpark 0.7.3 with skillopt's noise (`scripts/simspark-validate.sh FILE getup-front 8
--agent-noise`: 8 rounds of 5, seeds 0-39): up in 40 of 40, 0.86 s, FCP's up time 1.06 s
(1.04-1.10).
Reproduce the check: skillopt validate behaviors/optimized/GetUpFront.xml --scenario getup-front --seeds 200
-->
<behavior name="GetUpFront" type="SlotBehavior">
  <slot name="0" delta="0.1">
    <move id="6" angle="0" />
    <move id="7" angle="0" />
    <move id="8" angle="0" />
    <move id="9" angle="0" />
    <move id="10" angle="0" />
    <move id="11" angle="0" />
    <move id="14" angle="50" />
    <move id="15" angle="50" />
    <move id="20" angle="0" />
    <move id="21" angle="0" />
  </slot>
  <slot name="1" delta="0.02">
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="-130" />
    <move id="9" angle="-130" />
    <move id="10" angle="72.5" />
    <move id="11" angle="72.5" />
    <move id="14" angle="50" />
    <move id="15" angle="50" />
  </slot>
  <slot name="2" delta="0.07">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="8" angle="-130" />
    <move id="9" angle="-130" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="50" />
    <move id="15" angle="50" />
  </slot>
  <slot name="3" delta="0">
    <move id="2" angle="-90" />
    <move id="3" angle="-90" />
    <move id="8" angle="-100" />
    <move id="9" angle="-100" />
    <move id="10" angle="-45" />
    <move id="11" angle="-45" />
    <move id="12" angle="-25" />
    <move id="13" angle="25" />
  </slot>
  <slot name="4" delta="0.35">
    <move id="14" angle="0" />
    <move id="15" angle="0" />
  </slot>
  <slot name="5" delta="0.12">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="8" angle="-120" />
    <move id="9" angle="-120" />
    <move id="10" angle="45" />
    <move id="11" angle="45" />
  </slot>
  <slot name="6" delta="0.05">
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
  <slot name="7" delta="0.0454">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="-130" />
    <move id="9" angle="-130" />
    <move id="10" angle="45" />
    <move id="11" angle="45" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="0" />
    <move id="15" angle="0" />
  </slot>
  <slot name="8" delta="0.0189">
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
