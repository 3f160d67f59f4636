<?xml version="1.0" encoding="UTF-8"?>
<!--
The start of session 15's run s15-guf-fast-server-s152 (configs/getupfront_fast_server.toml):
session 14's GetUpFront (behaviors/optimized/session14/GetUpFront.xml) with slot 0's delta
0.3 -> 0.1 s; 588/600 on skillopt at 0.98 s, 49/50 on SimSpark (docs/experiments.md,
"GetUpFront: shorter slots, on both simulators"). Resume or re-run from it by pointing the
config's `behavior` here.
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
  <slot name="1" delta="0.033">
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="-130" />
    <move id="9" angle="-130" />
    <move id="10" angle="72.5" />
    <move id="11" angle="72.5" />
    <move id="14" angle="50" />
    <move id="15" angle="50" />
  </slot>
  <slot name="2" delta="0.1">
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
  <slot name="4" delta="0.4">
    <move id="14" angle="0" />
    <move id="15" angle="0" />
  </slot>
  <slot name="5" delta="0.1612">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="8" angle="-120" />
    <move id="9" angle="-120" />
    <move id="10" angle="45" />
    <move id="11" angle="45" />
  </slot>
  <slot name="6" delta="0.0731">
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
