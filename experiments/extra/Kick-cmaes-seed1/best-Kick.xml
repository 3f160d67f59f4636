<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on configs/kick.toml (seed 1), iteration 32 candidate 7, score -1342.0223618386613 (lower is better), kick distance (m) 3.433623051624083
-->
<behavior name="Kick" type="SlotBehavior">
  <slot name="0" delta="0.3368">
    <move id="&lleg2;" angle="-8.98" />
    <move id="&rleg2;" angle="-8.98" />
    <move id="&lleg6;" angle="9.39" />
    <move id="&rleg6;" angle="9.39" />
  </slot>
  <slot name="1" delta="0.2662">
    <move id="&rleg2;" angle="-10.47" />
    <move id="&rleg3;" angle="23.47" />
    <move id="&rleg4;" angle="-84.77" />
    <move id="&rleg5;" angle="41.82" />
  </slot>
  <slot name="2" delta="0.1287">
    <move id="&rleg3;" angle="81.16" />
    <move id="&rleg4;" angle="-14.45" />
    <move id="&rleg5;" angle="6.04" />
  </slot>
  <slot name="3" delta="0.3334">
    <move id="&lleg2;" angle="7.2" />
    <move id="&rleg2;" angle="7.2" />
    <move id="&rleg3;" angle="28.18" />
    <move id="&rleg4;" angle="-54.69" />
    <move id="&rleg5;" angle="21.42" />
    <move id="&lleg6;" angle="0.42" />
    <move id="&rleg6;" angle="0.42" />
  </slot>
</behavior>
