<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: ga on ./configs/experiments/getupfront.toml (seed 1), iteration 8 candidate 4, score -984.6000000000001 (lower is better), time to get up (s) 1.54
-->
<behavior name="GetUpFront" type="SlotBehavior">
  <slot name="0" delta="0.3">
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
  <slot name="1" delta="0">
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="-125.64010040396764" />
    <move id="9" angle="-125.64010040396764" />
    <move id="10" angle="75" />
    <move id="11" angle="75" />
    <move id="14" angle="50" />
    <move id="15" angle="50" />
  </slot>
  <slot name="2" delta="0.07864847588742088">
    <move id="2" angle="-74.26566070261674" />
    <move id="3" angle="-74.26566070261674" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="8" angle="-130.00000002334068" />
    <move id="9" angle="-130.00000002334068" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="43.442517819125015" />
    <move id="15" angle="43.442517819125015" />
  </slot>
  <slot name="3" delta="0.2">
    <move id="2" angle="-90" />
    <move id="3" angle="-90" />
    <move id="8" angle="-100" />
    <move id="9" angle="-100" />
    <move id="10" angle="-45" />
    <move id="11" angle="-45" />
    <move id="12" angle="-25" />
    <move id="13" angle="25" />
  </slot>
  <slot name="4" delta="0">
    <move id="14" angle="0" />
    <move id="15" angle="0" />
  </slot>
  <slot name="5" delta="0.2">
    <move id="2" angle="-64.71557066819841" />
    <move id="3" angle="-64.71557066819841" />
    <move id="8" angle="-111.18088334290212" />
    <move id="9" angle="-111.18088334290212" />
    <move id="10" angle="32.120818034407606" />
    <move id="11" angle="32.120818034407606" />
  </slot>
  <slot name="6" delta="0.2">
    <move id="2" angle="-74.43428077163296" />
    <move id="3" angle="-74.43428077163296" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="-119.5061436536173" />
    <move id="9" angle="-119.5061436536173" />
    <move id="10" angle="33.9106567454878" />
    <move id="11" angle="33.9106567454878" />
    <move id="12" angle="-30.399679375873795" />
    <move id="13" angle="30.399679375873795" />
    <move id="14" angle="0" />
    <move id="15" angle="0" />
  </slot>
  <slot name="7" delta="0.3">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="41.828550359110494" />
    <move id="5" angle="-41.828550359110494" />
    <move id="6" angle="100.0000000003249" />
    <move id="7" angle="100.0000000003249" />
    <move id="8" angle="-130" />
    <move id="9" angle="-130" />
    <move id="10" angle="45" />
    <move id="11" angle="45" />
    <move id="12" angle="-36.65456233195185" />
    <move id="13" angle="36.65456233195185" />
    <move id="14" angle="0" />
    <move id="15" angle="0" />
  </slot>
  <slot name="8" delta="0.256391601460476">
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
