<?xml version="1.0" encoding="UTF-8"?>
<!--
  SideLeft (thesis: SideWalkLeft), optimized: the thesis's appendix B.3, number for number
  as printed; only the behaviour name ("Sol") is changed.
  Note: B.3 is not the run of table 6.8 (tabu search: period 0.488572, leg 2 amplitude
  18.1656, ...); B.3 has period 0.423626 and unequal left/right amplitudes and changed
  phases, so it comes from another run (its configuration, A.3, also differs from table 6.6).
  The file the thesis prints is used here.
  Fields per line: id: amplitude (deg) period (s) phase (rad) offset (deg);
-->
<behavior name="SideLeft" type="CPGBehavior">
  <patterns>
    2: -15 0.423626 1.5708 -10;
    3: -15 0.423626 1.5708 -10;
    4: -14.1521 0.423626 1.5708 0;
    5: 10.8025 0.423626 2.45187 0;
    6: 9.05087 0.423626 0 28.44;
    7: -6.76724 0.423626 0 28.44;
    8: -29.7077 0.423626 0.804519 -46.33;
    9: 24 0.423626 0.94179 -46.33;
    10: 9.8671 0.423626 0.679823 31;
    11: -12 0.423626 0 31;
    12: 19.2081 0.423626 1.55665 0;
    13: -13.7167 0.423626 1.9362 0;
    14: 0 0.423626 0 -90;
    15: 0 0.423626 0 -90;
  </patterns>
  <delta>0.423626</delta>
</behavior>
