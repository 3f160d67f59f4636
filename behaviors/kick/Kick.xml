<?xml version="1.0" encoding="UTF-8"?>
<!--
  Kick: a right-foot forward kick as slots of the thesis's dialect (3.2.2, sine interpolation),
  ours (the thesis names a kick as future work). Hand-designed for the `kick` scenario: the robot
  stands in the ZeroWalk crouch (hip pitch 28.44, knee -46.33, ankle pitch 31) with the ball
  0.18 m in front of its torso and 0.055 m to its right, in front of the right foot. Then the
  start point of configs/kick.toml.
  Slot 0 (0.3 s): weight onto the left leg: hip rolls -10, ankle rolls +10 on both legs (the
    same sign on both legs is a lean to one side in the simulator's raw roll convention).
  Slot 1 (0.2 s): lift and cock the right leg: knee -86.33 (40 more flexed), hip pitch 23.44
    (5 back), ankle pitch 41.
  Slot 2 (0.2 s): the swing: hip pitch 78.44 (50 forward of the crouch), knee -26.33, ankle 11.
    Shorter swings miss the ball: the joints cap at 7 deg per cycle and the trial's P gain
    trails the target, so in 0.08 s the foot never gets there on skillopt, and in 0.16 s not
    on the real SimSpark (its legs follow more slowly; 0.12 s kicks 2.3 m on skillopt, 0 there).
  Slot 3 (0.4 s): back to the crouch on both legs.
  Kick scenario, no fall: ball 1.78 m forward on skillopt (mean of 20 noisy seeds), 1.13 m on
  the real SimSpark (docs/experiments.md).
-->
<behavior name="Kick" type="SlotBehavior">
  <slot name="0" delta="0.3">
    <move id="&lleg2;" angle="-10" />
    <move id="&rleg2;" angle="-10" />
    <move id="&lleg6;" angle="10" />
    <move id="&rleg6;" angle="10" />
  </slot>
  <slot name="1" delta="0.2">
    <move id="&rleg2;" angle="-10" />
    <move id="&rleg3;" angle="23.44" />
    <move id="&rleg4;" angle="-86.33" />
    <move id="&rleg5;" angle="41" />
  </slot>
  <slot name="2" delta="0.2">
    <move id="&rleg3;" angle="78.44" />
    <move id="&rleg4;" angle="-26.33" />
    <move id="&rleg5;" angle="11" />
  </slot>
  <slot name="3" delta="0.4">
    <move id="&lleg2;" angle="0" />
    <move id="&rleg2;" angle="0" />
    <move id="&rleg3;" angle="28.44" />
    <move id="&rleg4;" angle="-46.33" />
    <move id="&rleg5;" angle="31" />
    <move id="&lleg6;" angle="0" />
    <move id="&rleg6;" angle="0" />
  </slot>
</behavior>
