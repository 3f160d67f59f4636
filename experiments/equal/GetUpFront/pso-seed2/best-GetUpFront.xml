<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: pso on ./configs/experiments/getupfront.toml (seed 2), iteration 6 candidate 21, score -992.3999999999999 (lower is better), time to get up (s) 0.7599999999999999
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
  <slot name="1" delta="0.014014785731580007">
    <move id="6" angle="100.0000000003249" />
    <move id="7" angle="100.0000000003249" />
    <move id="8" angle="-127.72687277225671" />
    <move id="9" angle="-127.72687277225671" />
    <move id="10" angle="72.19970910247986" />
    <move id="11" angle="72.19970910247986" />
    <move id="14" angle="51.35766270549201" />
    <move id="15" angle="51.35766270549201" />
  </slot>
  <slot name="2" delta="0">
    <move id="2" angle="-59.81576396574205" />
    <move id="3" angle="-59.81576396574205" />
    <move id="4" angle="44.25597762399764" />
    <move id="5" angle="-44.25597762399764" />
    <move id="8" angle="-128.20316924336302" />
    <move id="9" angle="-128.20316924336302" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="49.250721740967855" />
    <move id="15" angle="49.250721740967855" />
  </slot>
  <slot name="3" delta="0.03956331691328043">
    <move id="2" angle="-88.53605311457933" />
    <move id="3" angle="-88.53605311457933" />
    <move id="8" angle="-99.14761343999271" />
    <move id="9" angle="-99.14761343999271" />
    <move id="10" angle="-44.69738306634875" />
    <move id="11" angle="-44.69738306634875" />
    <move id="12" angle="-22.67316479764516" />
    <move id="13" angle="22.67316479764516" />
  </slot>
  <slot name="4" delta="0.010625940150163379">
    <move id="14" angle="-4.4139875234981565" />
    <move id="15" angle="-4.4139875234981565" />
  </slot>
  <slot name="5" delta="0.12926364437057436">
    <move id="2" angle="-53.78322271840161" />
    <move id="3" angle="-53.78322271840161" />
    <move id="8" angle="-119.2566447253698" />
    <move id="9" angle="-119.2566447253698" />
    <move id="10" angle="43.88986545632997" />
    <move id="11" angle="43.88986545632997" />
  </slot>
  <slot name="6" delta="0.06811441394414347">
    <move id="2" angle="-52.00263453862255" />
    <move id="3" angle="-52.00263453862255" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="99.90937536782614" />
    <move id="7" angle="99.90937536782614" />
    <move id="8" angle="-119.56822373018501" />
    <move id="9" angle="-119.56822373018501" />
    <move id="10" angle="43.51540307934171" />
    <move id="11" angle="43.51540307934171" />
    <move id="12" angle="-42.99203828353872" />
    <move id="13" angle="42.99203828353872" />
    <move id="14" angle="-5.0057518463753405" />
    <move id="15" angle="-5.0057518463753405" />
  </slot>
  <slot name="7" delta="0.13830245894306004">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="44.18679072967084" />
    <move id="5" angle="-44.18679072967084" />
    <move id="6" angle="99.90280865657077" />
    <move id="7" angle="99.90280865657077" />
    <move id="8" angle="-130.00000002334068" />
    <move id="9" angle="-130.00000002334068" />
    <move id="10" angle="41.70406364954143" />
    <move id="11" angle="41.70406364954143" />
    <move id="12" angle="-41.25820842976869" />
    <move id="13" angle="41.25820842976869" />
    <move id="14" angle="-0.0631166041940263" />
    <move id="15" angle="-0.0631166041940263" />
  </slot>
  <slot name="8" delta="0.014880901054935239">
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
