<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on configs/walk_engine.toml (seed 1), iteration 232 candidate 7, score -1054.6725892264692 (lower is better), walk speed (m/s) 0.5729273581217196
-->
<behavior name="WalkEngine" type="WalkEngineBehavior">
  <param name="period_s" value="0.4002" />
  <param name="stride_m" value="0.1709" />
  <param name="step_height_m" value="0.067" />
  <param name="hip_height_ratio" value="0.8023" />
  <param name="lean_deg" value="13.99" />
  <param name="foot_x_m" value="-0.0136" />
  <param name="foot_y_m" value="0.0235" />
  <param name="sway_m" value="0.0091" />
  <param name="sway_phase_rad" value="0" />
  <param name="double_support_ratio" value="0.0106" />
  <param name="arm_swing_deg" value="18.31" />
  <param name="gyro_pitch_gain" value="0.0554" />
  <param name="gyro_roll_gain" value="0.0653" />
</behavior>
