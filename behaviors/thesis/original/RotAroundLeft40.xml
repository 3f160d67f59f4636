<?xml version="1.0" encoding="UTF-8"?>
<!--
  RotAroundLeft40 (thesis: RotateAroundLeft, optimized for a 0.4 m radius), original (before
  optimization), reconstructed.
  Amplitudes, phases and period of ids 4-13: table 6.10, "original" columns (period 0.25 s).
  Ids 2/3 (hip yaw-pitch): listing 5.1, "&lleg1;: -&amp4; &period; 1.570796327 0;" with
  <!ENTITY amp4 "24"> (B.4 prints the same -24 and the phase rounded to 1.5708).
  Offsets: the ZeroWalk pose, not optimized (thesis 6.4.3, 6.5.3); ids 14/15 (arms) static
  at -90, as in B.4.
  The thesis notes the original was not designed for the 0.4 m radius (6.5.1): its measured
  errors were x 0.17 m, y 0.55 m, direction 2.34 deg (table 6.9).
  Fields per line: id: amplitude (deg) period (s) phase (rad) offset (deg);
-->
<!DOCTYPE behavior [
  <!ENTITY amp4 "24">
  <!ENTITY period "0.25">
]>
<behavior name="RotAroundLeft40" type="CPGBehavior">
  <patterns>
    &lleg1;: -&amp4; &period; 1.570796327 0;
    &rleg1;: -&amp4; &period; 1.570796327 0;
    &lleg2;: -20 &period; 1.570796327 0;
    &rleg2;: 20 &period; 1.570796327 0;
    &lleg3;: 8 &period; 0 28.44;
    &rleg3;: -8 &period; 0 28.44;
    &lleg4;: -16 &period; 0 -46.33;
    &rleg4;: 16 &period; 0 -46.33;
    &lleg5;: 8 &period; 0 31;
    &rleg5;: -8 &period; 0 31;
    &lleg6;: 20 &period; 1.570796327 0;
    &rleg6;: -20 &period; 1.570796327 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
