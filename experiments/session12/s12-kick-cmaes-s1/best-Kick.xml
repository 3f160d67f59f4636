<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on configs/kick.toml (seed 1), iteration 96 candidate 5, score -1324.5989105344602 (lower is better), kick distance (m) 3.276437546300514
-->
<behavior name="Kick" type="SlotBehavior">
  <slot name="0" delta="0.4853">
    <move id="&lleg2;" angle="-4.94" />
    <move id="&rleg2;" angle="-4.94" />
    <move id="&lleg6;" angle="8.96" />
    <move id="&rleg6;" angle="8.96" />
  </slot>
  <slot name="1" delta="0.1424">
    <move id="&rleg2;" angle="-0.93" />
    <move id="&rleg3;" angle="28.65" />
    <move id="&rleg4;" angle="-92.59" />
    <move id="&rleg5;" angle="48.51" />
  </slot>
  <slot name="2" delta="0.1567">
    <move id="&rleg3;" angle="86.53" />
    <move id="&rleg4;" angle="-30.72" />
    <move id="&rleg5;" angle="-7.82" />
  </slot>
  <slot name="3" delta="0.3729">
    <move id="&lleg2;" angle="1.05" />
    <move id="&rleg2;" angle="1.05" />
    <move id="&rleg3;" angle="28.19" />
    <move id="&rleg4;" angle="-58.01" />
    <move id="&rleg5;" angle="31.5" />
    <move id="&lleg6;" angle="-4.18" />
    <move id="&rleg6;" angle="-4.18" />
  </slot>
</behavior>
