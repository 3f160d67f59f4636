<?xml version="1.0" encoding="UTF-8"?>
<!--
skillopt behaviors/walk/WalkEngine.xml (session 17): the walk engine's hand-set forward gait
(docs/skills.md, "The walk engine"): the ZeroWalk crouch's leg (hip 0.19 m above the ankle, the
torso 13.1 deg forward, the ankles 0.0195 m behind the hips) stepping 0.10 m per stance in a
0.36 s cycle with a 0.03 m lift, no sway, open loop (gyro gains 0). Every parameter the file leaves out takes its default.
Reproduce its figure: skillopt validate behaviors/walk/WalkEngine.xml -\-scenario walk -\-seeds 100
-->
<behavior name="WalkEngine" type="WalkEngineBehavior">
  <param name="period_s" value="0.36" />
  <param name="stride_m" value="0.1" />
  <param name="step_height_m" value="0.03" />
  <param name="hip_height_ratio" value="0.8636" />
  <param name="lean_deg" value="13.1" />
  <param name="foot_x_m" value="-0.0195" />
  <param name="foot_y_m" value="0" />
  <param name="sway_m" value="0" />
  <param name="sway_phase_rad" value="0" />
  <param name="double_support_ratio" value="0" />
  <param name="arm_swing_deg" value="10" />
  <param name="gyro_pitch_gain" value="0" />
  <param name="gyro_roll_gain" value="0" />
</behavior>
