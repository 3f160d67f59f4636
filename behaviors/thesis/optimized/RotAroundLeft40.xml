<?xml version="1.0" encoding="UTF-8"?>
<!--
  RotAroundLeft40, optimized: the thesis's appendix B.4 (tabu search, table 6.10
  "optimized" columns agree with it), number for number as printed; only the behaviour name
  ("Sol") is changed.
  Fields per line: id: amplitude (deg) period (s) phase (rad) offset (deg);
-->
<behavior name="RotAroundLeft40" type="CPGBehavior">
  <patterns>
    2: -24 0.575333 1.5708 0;
    3: -24 0.575333 1.5708 0;
    4: -22.2925 0.575333 2.15309 0;
    5: 18.3508 0.575333 2.00391 0;
    6: 8 0.575333 0.182294 28.44;
    7: -11.95 0.575333 0 28.44;
    8: -16.9968 0.575333 0 -46.33;
    9: 16 0.575333 0.567934 -46.33;
    10: 14.3576 0.575333 0 31;
    11: -8 0.575333 0 31;
    12: 26.3867 0.575333 1.5708 0;
    13: -20 0.575333 1.5708 0;
    14: 0 0.575333 0 -90;
    15: 0 0.575333 0 -90;
  </patterns>
  <delta>0.575333</delta>
</behavior>
