<?xml version="1.0" encoding="UTF-8"?>
<!--
  RotAroundLeft40 (thesis: RotateAroundLeft, optimized for a 0.4 m radius), original (before
  optimization), reconstructed, then ADJUSTED for this simulator (below). The faithful
  reconstruction is ../original/RotAroundLeft40.xml; this file is where skillopt's
  optimizations of the skill start (configs/rotate40.toml, configs/experiments/rotate40.toml).
  Amplitudes, phases and period of ids 4-13: table 6.10, "original" columns (period 0.25 s).
  Ids 2/3 (hip yaw-pitch): listing 5.1, "&lleg1;: -&amp4; &period; 1.570796327 0;" with
  <!ENTITY amp4 "21.6"> (B.4 prints the same -24 and the phase rounded to 1.5708).
  Offsets: the ZeroWalk pose, not optimized (thesis 6.4.3, 6.5.3); ids 14/15 (arms) static
  at -90, as in B.4.
  The thesis notes the original was not designed for the 0.4 m radius (6.5.1): its measured
  errors were x 0.17 m, y 0.55 m, direction 2.34 deg (table 6.9).
  Fields per line: id: amplitude (deg) period (s) phase (rad) offset (deg);

  The adjustment (issue 3: "adjust it as little as possible"): every leg amplitude is
  0.9 x the thesis's (amp4 24 -> 21.6; ids 4-13: 20 -> 18, 8 -> 7.2, 16 -> 14.4); periods,
  phases, offsets and the arms are unchanged. Why: at the 0.25 s period an amplitude A asks
  2 pi A / 0.25 deg/s of its joint, 603 deg/s for A = 24, while a SimSpark hinge is capped
  at 6.1395 rad/s (352 deg/s), so every leg joint saturated and lagged 15-20 deg and the
  robot fell backwards after about 1 s in 16 of 20 noisy seeds. Measured with `skillopt run
  FILE --scenario rotate-left-40 --seed 0 --repeat 20` (noise on): scale 1.0 up 4/20,
  0.95 18/20, 0.9 20/20 (and 50/50 on seeds 100-149), 0.85 down to 0.5 20/20. 0.9 is the
  smallest change that does not fall. docs/skills.md section 7 has the figures.
-->
<!DOCTYPE behavior [
  <!ENTITY amp4 "21.6">
  <!ENTITY period "0.25">
]>
<behavior name="RotAroundLeft40" type="CPGBehavior">
  <patterns>
    &lleg1;: -&amp4; &period; 1.570796327 0;
    &rleg1;: -&amp4; &period; 1.570796327 0;
    &lleg2;: -18 &period; 1.570796327 0;
    &rleg2;: 18 &period; 1.570796327 0;
    &lleg3;: 7.2 &period; 0 28.44;
    &rleg3;: -7.2 &period; 0 28.44;
    &lleg4;: -14.4 &period; 0 -46.33;
    &rleg4;: 14.4 &period; 0 -46.33;
    &lleg5;: 7.2 &period; 0 31;
    &rleg5;: -7.2 &period; 0 31;
    &lleg6;: 18 &period; 1.570796327 0;
    &rleg6;: -18 &period; 1.570796327 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
