<?xml version="1.0" encoding="UTF-8"?>
<!--
  FallBack: makes a standing robot fall on its back, to prepare GetUpBack experiments
  (thesis 5.7 step 3, "executes any preparation skill (such as falling for getups)").
  Not from the thesis (it prints no fall skill); our design from the joint sign conventions
  (docs/skills.md): ankle pitch to its minimum -45 (toes down, so with the feet flat the
  shanks tip backwards over the heels), hip pitch to -25 (hips extended, torso leaning back),
  knees straight, arms hanging (-90) so they land beside the body. Slot 2 straightens the
  ankles again once the robot is going down, so it lies flat for the get-up.
-->
<behavior name="FallBack" type="SlotBehavior">
  <slot name="0" delta="0.3">
    <move id="&lleg3;" angle="-25" />
    <move id="&rleg3;" angle="-25" />
    <move id="&lleg4;" angle="0" />
    <move id="&rleg4;" angle="0" />
    <move id="&lleg5;" angle="-45" />
    <move id="&rleg5;" angle="-45" />
    <move id="&larm1;" angle="-90" />
    <move id="&rarm1;" angle="-90" />
  </slot>
  <slot name="1" delta="0.6">
    <move id="&lleg3;" angle="-25" />
    <move id="&rleg3;" angle="-25" />
  </slot>
  <slot name="2" delta="0.3">
    <move id="&lleg3;" angle="0" />
    <move id="&rleg3;" angle="0" />
    <move id="&lleg5;" angle="0" />
    <move id="&rleg5;" angle="0" />
  </slot>
</behavior>
