<behavior name="WalkEngine" type="WalkEngineBehavior">
  <param name="period_s" value="0.326" />
  <param name="stride_m" value="0.1672" />
  <param name="step_height_m" value="0.0738" />
  <param name="hip_height_ratio" value="0.7907" />
  <param name="lean_deg" value="18.77" />
  <param name="foot_x_m" value="-0.0066" />
  <param name="foot_y_m" value="-0.0159" />
  <param name="sway_m" value="0.0044" />
  <param name="sway_phase_rad" value="0" />
  <param name="double_support_ratio" value="0.2503" />
  <param name="arm_swing_deg" value="8.78" />
  <param name="gyro_pitch_gain" value="0.0312" />
  <param name="gyro_roll_gain" value="0.0251" />
</behavior>
