<?xml version="1.0" encoding="UTF-8"?>
<!--
  GetUpFront, original (before optimization), reconstructed: appendix B.2 with every value that
  table 6.5 lists in its "Original" column put back (left and right joints alike):
    slot 1 ids 6/7 100, ids 8/9 -130; slot 2 delta 0.1, ids 8/9 -130, ids 14/15 50;
    slot 3 delta 0.2; slot 4 delta 0.2; slot 5 delta 0.2; slot 6 delta 0.2, ids 2/3 -60,
    ids 8/9 -120, ids 10/11 45; slot 7 delta 0.3, ids 2/3 -60, ids 10/11 45; slot 8 delta 0.5.
  Table 6.5's slot 3 also repeats slot 2's "leg 4 -130 / arm 1 50" rows, but B.2's slot 3 has
  no arm move and its knees are at -100: those rows are a copy of slot 2's and are not applied.
  Sum of the deltas: 2.1 s; the thesis measured 2.00 s for the original (table 6.4).
  Joint ids are the skill ids of docs/skills.md (2/3 hip yaw-pitch, 4/5 hip roll, 6/7 hip pitch,
  8/9 knee, 10/11 ankle pitch, 12/13 ankle roll, 14/15 shoulder pitch, 16-21 arms); degrees, seconds.
-->
<behavior name="GetUpFront" type="SlotBehavior">
  <slot name="0" delta="0.3">
    <move id="6" angle="0" />
    <move id="7" angle="0" />
    <move id="8" angle="0" />
    <move id="9" angle="0" />
    <move id="10" angle="0" />
    <move id="11" angle="0" />
    <move id="14" angle="50" />
    <move id="15" angle="50" />
    <move id="20" angle="0" />
    <move id="21" angle="0" />
  </slot>
  <slot name="1" delta="0.1">
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="-130" />
    <move id="9" angle="-130" />
    <move id="10" angle="75" />
    <move id="11" angle="75" />
    <move id="14" angle="50" />
    <move id="15" angle="50" />
  </slot>
  <slot name="2" delta="0.1">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="8" angle="-130" />
    <move id="9" angle="-130" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="50" />
    <move id="15" angle="50" />
  </slot>
  <slot name="3" delta="0.2">
    <move id="2" angle="-90" />
    <move id="3" angle="-90" />
    <move id="8" angle="-100" />
    <move id="9" angle="-100" />
    <move id="10" angle="-45" />
    <move id="11" angle="-45" />
    <move id="12" angle="-25" />
    <move id="13" angle="25" />
  </slot>
  <slot name="4" delta="0.2">
    <move id="14" angle="0" />
    <move id="15" angle="0" />
  </slot>
  <slot name="5" delta="0.2">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="8" angle="-120" />
    <move id="9" angle="-120" />
    <move id="10" angle="45" />
    <move id="11" angle="45" />
  </slot>
  <slot name="6" delta="0.2">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="-120" />
    <move id="9" angle="-120" />
    <move id="10" angle="45" />
    <move id="11" angle="45" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="0" />
    <move id="15" angle="0" />
  </slot>
  <slot name="7" delta="0.3">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="-130" />
    <move id="9" angle="-130" />
    <move id="10" angle="45" />
    <move id="11" angle="45" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="0" />
    <move id="15" angle="0" />
  </slot>
  <slot name="8" delta="0.5">
    <move id="2" angle="0" />
    <move id="3" angle="0" />
    <move id="4" angle="0" />
    <move id="5" angle="0" />
    <move id="6" angle="28.44" />
    <move id="7" angle="28.44" />
    <move id="8" angle="-46.33" />
    <move id="9" angle="-46.33" />
    <move id="10" angle="31" />
    <move id="11" angle="31" />
    <move id="12" angle="0" />
    <move id="13" angle="0" />
    <move id="14" angle="-90" />
    <move id="15" angle="-90" />
    <move id="16" angle="0" />
    <move id="17" angle="0" />
    <move id="18" angle="0" />
    <move id="19" angle="0" />
    <move id="20" angle="0" />
    <move id="21" angle="0" />
  </slot>
</behavior>
