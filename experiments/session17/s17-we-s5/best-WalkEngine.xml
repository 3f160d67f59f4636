<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on configs/walk_engine_fast.toml (seed 5), iteration 121 candidate 1, score -1056.5794678734924 (lower is better), walk speed (m/s) 0.6063908035603418
-->
<behavior name="WalkEngine" type="WalkEngineBehavior">
  <param name="period_s" value="0.3482" />
  <param name="stride_m" value="0.1964" />
  <param name="step_height_m" value="0.0749" />
  <param name="hip_height_ratio" value="0.7853" />
  <param name="lean_deg" value="17.03" />
  <param name="foot_x_m" value="0.0035" />
  <param name="foot_y_m" value="-0.0212" />
  <param name="sway_m" value="0.007" />
  <param name="sway_phase_rad" value="0" />
  <param name="double_support_ratio" value="0.2303" />
  <param name="arm_swing_deg" value="9.9" />
  <param name="gyro_pitch_gain" value="0.0255" />
  <param name="gyro_roll_gain" value="0.0372" />
  <param name="swing_linear_ratio" value="0.4106" />
</behavior>
