<?xml version="1.0" encoding="UTF-8"?>
<!--
skillopt behaviors/optimized/WalkEngine.xml (session 17): the walk engine (docs/skills.md, "The
walk engine") optimized from behaviors/walk/WalkEngine.xml by `skillopt optimize
configs/walk_engine.toml` (CMA-ES, walk_speed with w_h 0.5, 16 experiments per candidate,
would-be bests confirmed on 16 fresh ones, 300 generations; run as /tmp/s17/we16.toml, the same
settings: experiments/session17/s17-we-s4/), then picked among the run's 12 best confirmed
candidates on 200 seeds from 3 x 2^40 (`skillopt pick RUN_DIR`: iteration 188,
candidate 9; the run's own best, iteration 186, measured 577/600 below).
skillopt, 3 x 200 seeds (skillopt validate FILE -\-scenario walk -\-seeds 200 -\-seed-base
0 / 2^40 / 2^41): 197, 193, 195 of 200 up (97.5 %), 0.562 m/s, heading sd 6.2-6.4 deg; most
falls come in the stop (the last 0.5 s ramp and the 1 s after).
SimSpark (scripts/simspark-validate.sh FILE walk 4 -\-agent-noise): 20/20 up (seeds 0-19),
0.544 m/s (0.531 at the least), heading -7.8 sd 6.6 deg, ydist -0.24 m.
-->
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
