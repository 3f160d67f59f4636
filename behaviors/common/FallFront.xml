<?xml version="1.0" encoding="UTF-8"?>
<!--
  FallFront: makes a standing robot fall on its front, to prepare GetUpFront experiments
  (thesis 5.7 step 3). Not from the thesis; our design from the joint sign conventions
  (docs/skills.md): ankle pitch +60 (toes up relative to the shank, so with the feet flat
  the shanks tip forwards), hip pitch +60 (bowing), knees straight, arms forward (0) to land
  on. Slot 2 straightens the body once it is going down, so it lies flat for the get-up.
-->
<behavior name="FallFront" type="SlotBehavior">
  <slot name="0" delta="0.3">
    <move id="&lleg3;" angle="60" />
    <move id="&rleg3;" angle="60" />
    <move id="&lleg4;" angle="0" />
    <move id="&rleg4;" angle="0" />
    <move id="&lleg5;" angle="60" />
    <move id="&rleg5;" angle="60" />
    <move id="&larm1;" angle="0" />
    <move id="&rarm1;" angle="0" />
  </slot>
  <slot name="1" delta="0.6">
    <move id="&lleg3;" angle="60" />
    <move id="&rleg3;" angle="60" />
  </slot>
  <slot name="2" delta="0.3">
    <move id="&lleg3;" angle="0" />
    <move id="&rleg3;" angle="0" />
    <move id="&lleg5;" angle="0" />
    <move id="&rleg5;" angle="0" />
  </slot>
</behavior>
