<?xml version="1.0" encoding="UTF-8"?>
<!--
skillopt behaviors/walk/SideStepLeft.xml: a side walk to the left with lifted steps,
hand-designed in session 15 (docs/skills.md section 6, docs/experiments.md "A side walk with
lifted steps"). Not the thesis's SideWalkLeft (behaviors/thesis/original/SideLeft.xml), whose
0.25 s period the legs do not follow on the SimSpark-like physics; its structure, at the
forward walk's crouch and a slower period:
- lift: the knees alternate (phase 0, opposite amplitudes; the left leg is lifted while
  sin(wt) > 0), with hip and ankle pitch at half the knee's amplitude in phase, so the lifted
  foot stays flat;
- step: the hip rolls open the legs while the left foot is in the air and close them while the
  right one is (-cos(wt), phase -pi/2; opposite raw amplitudes = mirrored motion), the ankle
  rolls keep the feet flat (the opposite of the hip rolls);
- no sway: the hip-roll sway of the forward walk (equal amplitudes) made it slower and no
  steadier (a grid over sway 0 / 4 / 7 deg, session 15);
- heading: the step alone turns the robot about -70 deg in 4 s (clockwise); the hip yaw-pitch
  oscillating at phase +pi/2 (equal amplitudes, 4 deg) cancels it (a grid over 0-12 deg and
  four phases, session 15; about 9 deg of heading per degree of yaw amplitude);
- period 0.38 s, knee 16 deg, rolls 10 deg: the grid's (periods 0.37-0.42 s, knee 14-20, rolls
  10-14, yaw 4-6) steadiest. The scenario's 4 s of CPG end mid-cycle and the robot then holds
  the last targets for 1 s: at 0.38 s (10.5 periods) both feet are down then; at 0.39 s the
  left foot is in the air and every trial falls in that second.
Offsets: the crouch of behaviors/optimized/Walk.xml (hip 27.72, knee -50.87, ankle 32.92 deg).
Measured (side-left: 4 s of CPG, then 1 s holding; noise on): `skillopt validate FILE
--scenario side-left --seeds 100` no fall in 100/100, 1.08 m left (0.27 m/s), heading +2.3 deg
mean, |heading| < 15 deg in 100/100 (max 10.3); real SimSpark 0.7.3 with skillopt's noise
(`scripts/simspark-validate.sh FILE side-left 4 --agent-noise`, seeds 0-19): no fall in 20/20,
1.14 m left (0.285 m/s), heading -6.7 deg mean, |heading| < 15 deg in 20/20 (max 13.4).
Fields per line: id: amplitude (deg) period (s) phase (rad) offset (deg);
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.38">
]>
<behavior name="SideStepLeft" type="CPGBehavior">
  <patterns>
    &lleg1;: 4 &period; 1.5708 0;
    &rleg1;: 4 &period; 1.5708 0;
    &lleg2;: 10 &period; -1.5708 0;
    &rleg2;: -10 &period; -1.5708 0;
    &lleg3;: 8 &period; 0 27.72;
    &rleg3;: -8 &period; 0 27.72;
    &lleg4;: -16 &period; 0 -50.87;
    &rleg4;: 16 &period; 0 -50.87;
    &lleg5;: 8 &period; 0 32.92;
    &rleg5;: -8 &period; 0 32.92;
    &lleg6;: -10 &period; -1.5708 0;
    &rleg6;: 10 &period; -1.5708 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
