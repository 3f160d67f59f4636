<?xml version="1.0" encoding="UTF-8"?>
<!--
skillopt behaviors/walk/RotStepLeft40.xml (session 15): a rotate-around (the thesis's
RotateAround, 6.5: counter-clockwise around a point 0.4 m in front) made from the side walk
with lifted steps: behaviors/optimized/SideStepRight.xml (0.28 m/s to the right) with the hip
yaw-pitches' amplitude 4 -> -8 deg (phase +pi/2), which turns it left while it steps right; a
grid over -20..20 deg (docs/experiments.md, "A rotate-around from the side step"). Stepping
right at 0.28 m/s while turning at about 40 deg/s is the 0.4 m circle.
skillopt, `skillopt validate FILE --scenario rotate-left-40 --seeds 30`: 30/30 without a fall,
90 deg reached in 2.27 s, at the end (after the 1 s wait) x 0.57 m, y -0.23 m, heading 135 deg
(target 0.4, -0.4, 90: it keeps turning in the wait). Real SimSpark with skillopt's noise
(seeds 0-9): 10/10, 2.42 s, x 0.59, y -0.30, heading 129 deg.
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.38">
]>
<behavior name="RotAroundLeft40" type="CPGBehavior">
  <patterns>
    &lleg1;: -8 &period; 1.5708 0;
    &rleg1;: -8 &period; 1.5708 0;
    &lleg2;: 10.21 &period; -1.5708 0;
    &rleg2;: -10.21 &period; -1.5708 0;
    &lleg3;: -7.59 &period; 0 27.1;
    &rleg3;: 7.59 &period; 0 26.07;
    &lleg4;: 16 &period; 0 -51.17;
    &rleg4;: -16 &period; 0 -50.51;
    &lleg5;: -8 &period; 0 32.92;
    &rleg5;: 8 &period; 0 32.92;
    &lleg6;: -10 &period; -1.5708 -0.4;
    &rleg6;: 10 &period; -1.5708 -1.5;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
