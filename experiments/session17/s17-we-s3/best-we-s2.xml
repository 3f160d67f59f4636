<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on configs/walk_engine_refine.toml (seed 2), iteration 154 candidate 5, score -1052.5117532081595 (lower is better), walk speed (m/s) 0.5836843713940233
-->
<behavior name="WalkEngine" type="WalkEngineBehavior">
  <param name="period_s" value="0.3593" />
  <param name="stride_m" value="0.1675" />
  <param name="step_height_m" value="0.0751" />
  <param name="hip_height_ratio" value="0.8152" />
  <param name="lean_deg" value="13.81" />
  <param name="foot_x_m" value="-0.006" />
  <param name="foot_y_m" value="0.0157" />
  <param name="sway_m" value="0.0134" />
  <param name="sway_phase_rad" value="0.4977" />
  <param name="double_support_ratio" value="0.0108" />
  <param name="arm_swing_deg" value="31.45" />
  <param name="gyro_pitch_gain" value="0.0196" />
  <param name="gyro_roll_gain" value="0.0782" />
</behavior>
