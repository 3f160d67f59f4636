<?xml version="1.0" encoding="UTF-8"?>
<!--
skillopt behaviors/optimized/WalkEngine.xml (session 17): the walk engine (docs/skills.md, "The
walk engine") optimized from behaviors/walk/WalkEngine.xml by `skillopt optimize
configs/walk_engine.toml` (CMA-ES, walk_speed with w_h 0.5, 16 experiments per candidate,
would-be bests confirmed on 16 fresh ones; 300 generations, best at 186; run as
/tmp/s17/we16.toml, the same settings; experiments/session17/s17-we-s4/).
skillopt, 3 x 200 seeds (skillopt validate FILE -\-scenario walk -\-seeds 200
-\-seed-base 0 / 2^40 / 2^41): 195, 188, 194 of 200 up (96.2 %), 0.561 m/s, heading sd 6-7 deg;
most falls come in the stop (the last 0.5 s ramp and the 1 s after).
SimSpark (scripts/simspark-validate.sh FILE walk 4 -\-agent-noise): 20/20 up (seeds 0-19),
0.543 m/s (0.531-0.547), heading -6.9 sd 6.0 deg, ydist -0.22 m.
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
