<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: pso on ./configs/experiments/getupfront.toml (seed 3), iteration 6 candidate 9, score -992.3999999999999 (lower is better), time to get up (s) 0.7599999999999999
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
  <slot name="1" delta="0.013771205734194908">
    <move id="6" angle="99.7680946693298" />
    <move id="7" angle="99.7680946693298" />
    <move id="8" angle="-125.45128098411088" />
    <move id="9" angle="-125.45128098411088" />
    <move id="10" angle="72.97960647067255" />
    <move id="11" angle="72.97960647067255" />
    <move id="14" angle="51.267236513282036" />
    <move id="15" angle="51.267236513282036" />
  </slot>
  <slot name="2" delta="0.018187439145885977">
    <move id="2" angle="-58.86576806340635" />
    <move id="3" angle="-58.86576806340635" />
    <move id="4" angle="43.63400493846722" />
    <move id="5" angle="-43.63400493846722" />
    <move id="8" angle="-130.00000002334068" />
    <move id="9" angle="-130.00000002334068" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="48.67597616484526" />
    <move id="15" angle="48.67597616484526" />
  </slot>
  <slot name="3" delta="0">
    <move id="2" angle="-88.31637002228447" />
    <move id="3" angle="-88.31637002228447" />
    <move id="8" angle="-98.74944403589072" />
    <move id="9" angle="-98.74944403589072" />
    <move id="10" angle="-44.75595844015707" />
    <move id="11" angle="-44.75595844015707" />
    <move id="12" angle="-25.715005190233164" />
    <move id="13" angle="25.715005190233164" />
  </slot>
  <slot name="4" delta="0.0026733078656693346">
    <move id="14" angle="0.3576821204488171" />
    <move id="15" angle="0.3576821204488171" />
  </slot>
  <slot name="5" delta="0.015105509390356826">
    <move id="2" angle="-64.14671221582017" />
    <move id="3" angle="-64.14671221582017" />
    <move id="8" angle="-118.37728772002674" />
    <move id="9" angle="-118.37728772002674" />
    <move id="10" angle="42.1440104867159" />
    <move id="11" angle="42.1440104867159" />
  </slot>
  <slot name="6" delta="0.13165657709041415">
    <move id="2" angle="-58.62114103862838" />
    <move id="3" angle="-58.62114103862838" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="99.82956070743086" />
    <move id="7" angle="99.82956070743086" />
    <move id="8" angle="-128.83589442691917" />
    <move id="9" angle="-128.83589442691917" />
    <move id="10" angle="44.28231418399555" />
    <move id="11" angle="44.28231418399555" />
    <move id="12" angle="-44.2317857597302" />
    <move id="13" angle="44.2317857597302" />
    <move id="14" angle="-2.3481049625317496" />
    <move id="15" angle="-2.3481049625317496" />
  </slot>
  <slot name="7" delta="0.072904903552298">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="38.64486181627636" />
    <move id="5" angle="-38.64486181627636" />
    <move id="6" angle="100.0000000003249" />
    <move id="7" angle="100.0000000003249" />
    <move id="8" angle="-125.16866649143942" />
    <move id="9" angle="-125.16866649143942" />
    <move id="10" angle="44.033073026005624" />
    <move id="11" angle="44.033073026005624" />
    <move id="12" angle="-44.62742476113163" />
    <move id="13" angle="44.62742476113163" />
    <move id="14" angle="1.4064345598035817" />
    <move id="15" angle="1.4064345598035817" />
  </slot>
  <slot name="8" delta="0.14510078428342224">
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
