<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on ./configs/experiments/getupfront.toml (seed 2), iteration 8 candidate 1, score -991.6000000000001 (lower is better), time to get up (s) 0.84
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
  <slot name="1" delta="0.10990266585767214">
    <move id="6" angle="91.74503191572887" />
    <move id="7" angle="91.74503191572887" />
    <move id="8" angle="-126.26261880278712" />
    <move id="9" angle="-126.26261880278712" />
    <move id="10" angle="70.24671240746196" />
    <move id="11" angle="70.24671240746196" />
    <move id="14" angle="52.27321043661474" />
    <move id="15" angle="52.27321043661474" />
  </slot>
  <slot name="2" delta="0">
    <move id="2" angle="-54.69812472094049" />
    <move id="3" angle="-54.69812472094049" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="8" angle="-129.540515447037" />
    <move id="9" angle="-129.540515447037" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="58.306992333736545" />
    <move id="15" angle="58.306992333736545" />
  </slot>
  <slot name="3" delta="0">
    <move id="2" angle="-84.23074637614249" />
    <move id="3" angle="-84.23074637614249" />
    <move id="8" angle="-101.58328914831125" />
    <move id="9" angle="-101.58328914831125" />
    <move id="10" angle="-38.505525490499544" />
    <move id="11" angle="-38.505525490499544" />
    <move id="12" angle="-28.816454521023672" />
    <move id="13" angle="28.816454521023672" />
  </slot>
  <slot name="4" delta="0.08711045767113478">
    <move id="14" angle="0.1761400817994078" />
    <move id="15" angle="0.1761400817994078" />
  </slot>
  <slot name="5" delta="0.052593963364978374">
    <move id="2" angle="-58.47043853504529" />
    <move id="3" angle="-58.47043853504529" />
    <move id="8" angle="-118.16499115570609" />
    <move id="9" angle="-118.16499115570609" />
    <move id="10" angle="37.78402177667625" />
    <move id="11" angle="37.78402177667625" />
  </slot>
  <slot name="6" delta="0.1277379539068858">
    <move id="2" angle="-57.920259628477005" />
    <move id="3" angle="-57.920259628477005" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="95.81113926597803" />
    <move id="7" angle="95.81113926597803" />
    <move id="8" angle="-113.51368515422958" />
    <move id="9" angle="-113.51368515422958" />
    <move id="10" angle="49.017947847186505" />
    <move id="11" angle="49.017947847186505" />
    <move id="12" angle="-41.50736105155811" />
    <move id="13" angle="41.50736105155811" />
    <move id="14" angle="1.5086250926050049" />
    <move id="15" angle="1.5086250926050049" />
  </slot>
  <slot name="7" delta="0.0035227817362436025">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="43.571496532404076" />
    <move id="5" angle="-43.571496532404076" />
    <move id="6" angle="95.88664816772548" />
    <move id="7" angle="95.88664816772548" />
    <move id="8" angle="-127.24066996143101" />
    <move id="9" angle="-127.24066996143101" />
    <move id="10" angle="48.621035413694926" />
    <move id="11" angle="48.621035413694926" />
    <move id="12" angle="-42.37687776551193" />
    <move id="13" angle="42.37687776551193" />
    <move id="14" angle="-1.4089831797853005" />
    <move id="15" angle="-1.4089831797853005" />
  </slot>
  <slot name="8" delta="0.09199027433753387">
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
