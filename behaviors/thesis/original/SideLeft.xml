<?xml version="1.0" encoding="UTF-8"?>
<!--
  SideLeft (thesis: SideWalkLeft), original (before optimization), reconstructed.
  Amplitudes and period: table 6.8, "original" column (leg 2: 10, leg 3: 12, leg 4: 34,
  leg 5: 12, leg 6: 10; period 0.25 s). Their signs: left/right opposite, as the optimizer
  kept them (thesis 6.4.1, A.3 "sym"), in the sign pattern of appendix B.3 (left hip roll
  negative, left hip pitch positive, left knee negative, left ankle pitch positive, left
  ankle roll positive).
  Not optimized, so as in B.3: ids 2/3 (hip yaw-pitch) amplitude -15, offset -10; ids 14/15
  (arms) static at -90; the offsets of ids 4-13 are the ZeroWalk pose (thesis 6.4.3).
  Phases, inferred: B.3's phases were changed by its optimization run, table 6.7 says the
  table-6.8 run did not change phases, and no table lists original phases. We use the
  phases of the original RotateAround (table 6.10), which the thesis says was made by
  modifying this SideWalk (6.5.1): pi/2 (1.570796327, as listing 5.1 writes it) on hip
  yaw-pitch, hip roll and ankle roll, 0 on hip pitch, knee and ankle pitch.
  The common period is the entity &period; as in listing 5.1, so it can be overridden.
  Fields per line: id: amplitude (deg) period (s) phase (rad) offset (deg);
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.25">
]>
<behavior name="SideLeft" type="CPGBehavior">
  <patterns>
    &lleg1;: -15 &period; 1.570796327 -10;
    &rleg1;: -15 &period; 1.570796327 -10;
    &lleg2;: -10 &period; 1.570796327 0;
    &rleg2;: 10 &period; 1.570796327 0;
    &lleg3;: 12 &period; 0 28.44;
    &rleg3;: -12 &period; 0 28.44;
    &lleg4;: -34 &period; 0 -46.33;
    &rleg4;: 34 &period; 0 -46.33;
    &lleg5;: 12 &period; 0 31;
    &rleg5;: -12 &period; 0 31;
    &lleg6;: 10 &period; 1.570796327 0;
    &rleg6;: -10 &period; 1.570796327 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
