<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on /tmp/s17/we16.toml (seed 3), iteration 186 candidate 3, score -1053.8935951884732 (lower is better), walk speed (m/s) 0.565467523922345
-->
<behavior name="WalkEngine" type="WalkEngineBehavior">
  <param name="period_s" value="0.3261" />
  <param name="stride_m" value="0.1673" />
  <param name="step_height_m" value="0.0738" />
  <param name="hip_height_ratio" value="0.7904" />
  <param name="lean_deg" value="18.77" />
  <param name="foot_x_m" value="-0.0065" />
  <param name="foot_y_m" value="-0.016" />
  <param name="sway_m" value="0.0043" />
  <param name="sway_phase_rad" value="0" />
  <param name="double_support_ratio" value="0.2517" />
  <param name="arm_swing_deg" value="8.84" />
  <param name="gyro_pitch_gain" value="0.0312" />
  <param name="gyro_roll_gain" value="0.0253" />
</behavior>
