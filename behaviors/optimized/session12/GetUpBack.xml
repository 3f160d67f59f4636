<?xml version="1.0" encoding="UTF-8"?>
<!--
skillopt behaviors/optimized/GetUpBack.xml: the best GetUpBack optimized on the SimSpark-like default
physics of session 12 (docs/experiments.md, "Get-ups re-optimized on the new default"), copied
from experiments/session12/s12-gub-hc-s1/best-GetUpBack.xml (hill climbing, configs/getupback.toml, seed 1, robust scoring on, 6,000 trials).
Validated on 100 fresh seeds with noise on (2^40 .. 2^40+99): up in 95, time 1.74 s (original 2.40 s).
Real SimSpark with skillopt's noise (scripts/simspark-validate.sh FILE getup-back 4 --agent-noise): up in 19 of 20, 1.74 s.
The chapter-6 campaign's GetUpBack (optimized on rapier's old settings) is in
behaviors/optimized/session2/.
Reproduce the check: skillopt validate behaviors/optimized/GetUpBack.xml --scenario getup-back --seeds 100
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
  <slot name="1" delta="0.9">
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
  <slot name="5" delta="0.2">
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
  <slot name="8" delta="0.1313">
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
  <slot name="10" delta="0.1">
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
