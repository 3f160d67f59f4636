<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: pso on ./configs/experiments/getupfront.toml (seed 1), iteration 8 candidate 12, score -992.1999999999999 (lower is better), time to get up (s) 0.7800000000000001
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
  <slot name="1" delta="0.15755417002090272">
    <move id="6" angle="100.0000000003249" />
    <move id="7" angle="100.0000000003249" />
    <move id="8" angle="-129.94588815036153" />
    <move id="9" angle="-129.94588815036153" />
    <move id="10" angle="75.00000000024367" />
    <move id="11" angle="75.00000000024367" />
    <move id="14" angle="48.947960454744006" />
    <move id="15" angle="48.947960454744006" />
  </slot>
  <slot name="2" delta="0">
    <move id="2" angle="-57.33947212435693" />
    <move id="3" angle="-57.33947212435693" />
    <move id="4" angle="44.57842802070729" />
    <move id="5" angle="-44.57842802070729" />
    <move id="8" angle="-129.70059131714527" />
    <move id="9" angle="-129.70059131714527" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="50.58773203833138" />
    <move id="15" angle="50.58773203833138" />
  </slot>
  <slot name="3" delta="0.0019075211228683294">
    <move id="2" angle="-89.8551114372834" />
    <move id="3" angle="-89.8551114372834" />
    <move id="8" angle="-99.63925151345873" />
    <move id="9" angle="-99.63925151345873" />
    <move id="10" angle="-44.81397936860247" />
    <move id="11" angle="-44.81397936860247" />
    <move id="12" angle="-21.949478329730542" />
    <move id="13" angle="21.949478329730542" />
  </slot>
  <slot name="4" delta="0.01890758489890366">
    <move id="14" angle="0.29639953215429726" />
    <move id="15" angle="0.29639953215429726" />
  </slot>
  <slot name="5" delta="0.12053557410836764">
    <move id="2" angle="-61.863524467002655" />
    <move id="3" angle="-61.863524467002655" />
    <move id="8" angle="-118.41651143974019" />
    <move id="9" angle="-118.41651143974019" />
    <move id="10" angle="42.07148912384819" />
    <move id="11" angle="42.07148912384819" />
  </slot>
  <slot name="6" delta="0.09280077913408658">
    <move id="2" angle="-56.27911479339032" />
    <move id="3" angle="-56.27911479339032" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="99.83897388561277" />
    <move id="7" angle="99.83897388561277" />
    <move id="8" angle="-118.20515106295261" />
    <move id="9" angle="-118.20515106295261" />
    <move id="10" angle="38.258961570000764" />
    <move id="11" angle="38.258961570000764" />
    <move id="12" angle="-41.962993653251246" />
    <move id="13" angle="41.962993653251246" />
    <move id="14" angle="-0.5249533096575133" />
    <move id="15" angle="-0.5249533096575133" />
  </slot>
  <slot name="7" delta="0">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="41.722229418623144" />
    <move id="5" angle="-41.722229418623144" />
    <move id="6" angle="98.0134969355872" />
    <move id="7" angle="98.0134969355872" />
    <move id="8" angle="-130.00000002334068" />
    <move id="9" angle="-130.00000002334068" />
    <move id="10" angle="46.26502356226148" />
    <move id="11" angle="46.26502356226148" />
    <move id="12" angle="-42.733357076322925" />
    <move id="13" angle="42.733357076322925" />
    <move id="14" angle="8.10379117205445" />
    <move id="15" angle="8.10379117205445" />
  </slot>
  <slot name="8" delta="0.03593858125716001">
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
