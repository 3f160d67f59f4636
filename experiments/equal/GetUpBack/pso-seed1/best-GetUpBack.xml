<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: pso on ./configs/experiments/getupback.toml (seed 1), iteration 4 candidate 3, score -979.2000000000002 (lower is better), time to get up (s) 2.079999999999999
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
  <slot name="1" delta="0.9928286754191605">
    <move id="6" angle="99.80532982750299" />
    <move id="7" angle="99.80532982750299" />
    <move id="8" angle="-0.6413035352754946" />
    <move id="9" angle="-0.6413035352754946" />
    <move id="10" angle="28.168903995932492" />
    <move id="11" angle="28.168903995932492" />
    <move id="14" angle="-118.53439496294354" />
    <move id="15" angle="-118.53439496294354" />
  </slot>
  <slot name="2" delta="0.13755214467892396">
    <move id="2" angle="-89.20798732305212" />
    <move id="3" angle="-89.20798732305212" />
    <move id="14" angle="91.30976587852784" />
    <move id="15" angle="91.30976587852784" />
  </slot>
  <slot name="3" delta="0.06071820817857804">
    <move id="6" angle="99.71628262499321" />
    <move id="7" angle="99.71628262499321" />
    <move id="8" angle="-120.65097233321481" />
    <move id="9" angle="-120.65097233321481" />
    <move id="10" angle="48.552813752383464" />
    <move id="11" angle="48.552813752383464" />
    <move id="14" angle="81.46095696130493" />
    <move id="15" angle="81.46095696130493" />
  </slot>
  <slot name="4" delta="0.03953903041946895">
    <move id="2" angle="-64.63196826089086" />
    <move id="3" angle="-64.63196826089086" />
    <move id="4" angle="41.42140233413137" />
    <move id="5" angle="-41.42140233413137" />
    <move id="8" angle="-119.87282733096772" />
    <move id="9" angle="-119.87282733096772" />
    <move id="12" angle="-43.67087674397525" />
    <move id="13" angle="43.67087674397525" />
    <move id="14" angle="48.01715040746728" />
    <move id="15" angle="48.01715040746728" />
  </slot>
  <slot name="5" delta="0.23581573420443133">
    <move id="2" angle="-88.11304820317956" />
    <move id="3" angle="-88.11304820317956" />
    <move id="8" angle="-101.8359775415186" />
    <move id="9" angle="-101.8359775415186" />
    <move id="10" angle="-45" />
    <move id="11" angle="-45" />
    <move id="12" angle="-26.40581015832067" />
    <move id="13" angle="23.50250531419502" />
  </slot>
  <slot name="6" delta="0">
    <move id="14" angle="19.68342876082798" />
    <move id="15" angle="19.68342876082798" />
  </slot>
  <slot name="7" delta="0.044627098099996224">
    <move id="2" angle="-62.11301257688926" />
    <move id="3" angle="-62.11301257688926" />
    <move id="8" angle="-119.63463646734284" />
    <move id="9" angle="-119.63463646734284" />
    <move id="10" angle="43.630874736321985" />
    <move id="11" angle="43.630874736321985" />
  </slot>
  <slot name="8" delta="0.14010166772680469">
    <move id="2" angle="-59.046090363080566" />
    <move id="3" angle="-59.046090363080566" />
    <move id="4" angle="44.489616551585684" />
    <move id="5" angle="-44.489616551585684" />
    <move id="6" angle="97.47840627393441" />
    <move id="7" angle="97.47840627393441" />
    <move id="8" angle="-119.61016062814272" />
    <move id="9" angle="-119.61016062814272" />
    <move id="10" angle="43.93171254270641" />
    <move id="11" angle="43.93171254270641" />
    <move id="12" angle="-43.296782115939465" />
    <move id="13" angle="43.296782115939465" />
    <move id="14" angle="-1.3945406468148853" />
    <move id="15" angle="-1.3945406468148853" />
  </slot>
  <slot name="9" delta="0.13465859952144066">
    <move id="2" angle="-59.41080109121097" />
    <move id="3" angle="-59.41080109121097" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="100.0000000003249" />
    <move id="7" angle="100.0000000003249" />
    <move id="8" angle="-119.92831698242159" />
    <move id="9" angle="-119.92831698242159" />
    <move id="10" angle="38.4732654073029" />
    <move id="11" angle="38.4732654073029" />
    <move id="12" angle="-44.61900610172304" />
    <move id="13" angle="44.61900610172304" />
    <move id="14" angle="1.0910060220296045" />
    <move id="15" angle="1.0910060220296045" />
  </slot>
  <slot name="10" delta="0.19539267769910582">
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
