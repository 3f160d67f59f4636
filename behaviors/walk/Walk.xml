<?xml version="1.0" encoding="UTF-8"?>
<!--
  Walk: a forward walk as a CPG of the thesis's dialect (3.2.3), ours (the thesis describes FC
  Portugal's TFS walk in 3.3 but gives no file). Hand-designed from the ZeroWalk crouch (hip pitch
  28.44, knee -46.33, ankle pitch 31), then the start point of configs/walk.toml.
  One period (0.4 s) is two steps. With w = 2 pi t / period, per leg (the right leg is the left
  one half a period later: opposite amplitude, same phase):
  - lift: the knee (ids 8/9) flexes by 35 sin w; hip pitch and ankle pitch follow it by half
    (17.5 sin w each), so the foot stays parallel to the torso while the leg shortens;
  - swing: hip pitch -14 cos w (the leg moves forward while it is lifted), ankle pitch +14 cos w
    (keeps the foot flat); lift and swing together are one sine: amplitude 22.41, phase -/+0.6747;
  - sway: hip roll (ids 4/5) -4 sin(w - 0.8) on both legs, ankle roll (12/13) the opposite, so
    the torso shifts over the stance foot a little ahead of the lift (roll ids have the same sign
    on both legs for a motion to the same side: the simulator's raw convention);
  - lean: hip pitch offset 34.44 (ZeroWalk + 6 deg forward).
  Arms hold shoulder pitch -90 (their patterns are there for the optimizer; amplitude 0).
  skillopt, walk scenario, 20 noisy seeds: 0.41 m/s forward, no fall (docs/experiments.md).
  Fields per line: id: amplitude (deg) period (s) phase (rad) offset (deg);
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.4">
]>
<behavior name="Walk" type="CPGBehavior">
  <patterns>
    &lleg1;: 0 &period; 0 0;
    &rleg1;: 0 &period; 0 0;
    &lleg2;: -4 &period; -0.8 0;
    &rleg2;: -4 &period; -0.8 0;
    &lleg3;: 22.41 &period; -0.6747 34.44;
    &rleg3;: -22.41 &period; -0.6747 34.44;
    &lleg4;: -35 &period; 0 -46.33;
    &rleg4;: 35 &period; 0 -46.33;
    &lleg5;: 22.41 &period; 0.6747 31;
    &rleg5;: -22.41 &period; 0.6747 31;
    &lleg6;: 4 &period; -0.8 0;
    &rleg6;: 4 &period; -0.8 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
