<?xml version="1.0" encoding="UTF-8"?>
<!--
  GetUpBack, original (before optimization), reconstructed: appendix B.1 with every value that
  table 6.3 lists in its "Original" column put back (left and right joints alike, the skill
  keeps them equal, thesis 6.2.3):
    slot 1 delta 0.9; slot 2 delta 0.2, ids 14/15 90; slot 3 ids 10/11 45, ids 14/15 80;
    slot 4 delta 0.1, ids 2/3 -60, ids 8/9 -120; slot 5 ids 8/9 -100, ids 10/11 -45;
    slot 7 delta 0.15; slot 8 ids 6/7 100, id 12 -45; slot 9 delta 0.2, ids 2/3 -60,
    ids 8/9 -120, ids 14/15 0; slot 10 delta 0.3.
  Inferred, not printed: slot 8 id 13 = 45. B.1 has -43.9971 on both ankle rolls because the
  optimizer kept ids 12/13 equal (A.1 sym8); the unoptimized pose mirrors them (-45/45) as
  slots 4 and 9 do.
  Kept from B.1 although they look optimized, because table 6.3 gives no original for them:
    slot 1 ids 14/15 -117.857, slot 5 id 12 -26.4712, slot 9 ids 10/11 37.311.
  Sum of the deltas after the reset slot: 2.35 s (+ the reset slot), the thesis measured
  3.00 s for the original (table 6.2).
  Joint ids are the skill ids of docs/skills.md (2/3 hip yaw-pitch, 4/5 hip roll, 6/7 hip pitch,
  8/9 knee, 10/11 ankle pitch, 12/13 ankle roll, 14/15 shoulder pitch, 16-21 arms); degrees, seconds.
-->
<behavior name="GetUpBack" type="ExpediteSlotBehavior">
  <slot name="0" delta="0.5">
    <move id="2" angle="0" />
    <move id="3" angle="0" />
    <move id="4" angle="0" />
    <move id="5" angle="0" />
    <move id="6" angle="0" />
    <move id="7" angle="0" />
    <move id="8" angle="0" />
    <move id="9" angle="0" />
    <move id="10" angle="0" />
    <move id="13" angle="0" />
    <move id="14" angle="-90" />
    <move id="15" angle="-90" />
  </slot>
  <slot name="1" delta="0.9">
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="0" />
    <move id="9" angle="0" />
    <move id="10" angle="30" />
    <move id="11" angle="30" />
    <move id="14" angle="-117.857" />
    <move id="15" angle="-117.857" />
  </slot>
  <slot name="2" delta="0.2">
    <move id="2" angle="-90" />
    <move id="3" angle="-90" />
    <move id="14" angle="90" />
    <move id="15" angle="90" />
  </slot>
  <slot name="3" delta="0.05">
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="-120" />
    <move id="9" angle="-120" />
    <move id="10" angle="45" />
    <move id="11" angle="45" />
    <move id="14" angle="80" />
    <move id="15" angle="80" />
  </slot>
  <slot name="4" delta="0.1">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="8" angle="-120" />
    <move id="9" angle="-120" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="50" />
    <move id="15" angle="50" />
  </slot>
  <slot name="5" delta="0.2">
    <move id="2" angle="-90" />
    <move id="3" angle="-90" />
    <move id="8" angle="-100" />
    <move id="9" angle="-100" />
    <move id="10" angle="-45" />
    <move id="11" angle="-45" />
    <move id="12" angle="-26.4712" />
    <move id="13" angle="25" />
  </slot>
  <slot name="6" delta="0.1">
    <move id="14" angle="20" />
    <move id="15" angle="20" />
  </slot>
  <slot name="7" delta="0.15">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="8" angle="-120" />
    <move id="9" angle="-120" />
    <move id="10" angle="45" />
    <move id="11" angle="45" />
  </slot>
  <slot name="8" delta="0.15">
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
  <slot name="9" delta="0.2">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="-120" />
    <move id="9" angle="-120" />
    <move id="10" angle="37.311" />
    <move id="11" angle="37.311" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="0" />
    <move id="15" angle="0" />
  </slot>
  <slot name="10" delta="0.3">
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
