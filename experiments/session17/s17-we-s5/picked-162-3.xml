<behavior name="WalkEngine" type="WalkEngineBehavior">
  <param name="period_s" value="0.343" />
  <param name="stride_m" value="0.1884" />
  <param name="step_height_m" value="0.0747" />
  <param name="hip_height_ratio" value="0.791" />
  <param name="lean_deg" value="17.38" />
  <param name="foot_x_m" value="-0.0007" />
  <param name="foot_y_m" value="-0.0204" />
  <param name="sway_m" value="0.0076" />
  <param name="sway_phase_rad" value="0" />
  <param name="double_support_ratio" value="0.2392" />
  <param name="arm_swing_deg" value="10.86" />
  <param name="gyro_pitch_gain" value="0.0391" />
  <param name="gyro_roll_gain" value="0.0352" />
  <param name="swing_linear_ratio" value="0.3381" />
</behavior>
