<?xml version="1.0" encoding="UTF-8"?>
<!--
  GetUpBack, optimized: the thesis's appendix B.1 (hill climbing, table 6.3 "Optimized"),
  number for number as printed. Only the behaviour name ("Sol" in the thesis) is changed.
  Slot 4 has a negative delta: the slot is skipped (thesis 6.2.5).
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
  <slot name="1" delta="0.53274">
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="0" />
    <move id="9" angle="0" />
    <move id="10" angle="30" />
    <move id="11" angle="30" />
    <move id="14" angle="-117.857" />
    <move id="15" angle="-117.857" />
  </slot>
  <slot name="2" delta="0.00624">
    <move id="2" angle="-90" />
    <move id="3" angle="-90" />
    <move id="14" angle="91.8835" />
    <move id="15" angle="91.8835" />
  </slot>
  <slot name="3" delta="0.05">
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="-120" />
    <move id="9" angle="-120" />
    <move id="10" angle="48.5158" />
    <move id="11" angle="48.5158" />
    <move id="14" angle="79.3633" />
    <move id="15" angle="79.3633" />
  </slot>
  <slot name="4" delta="-0.01867">
    <move id="2" angle="-56.9144" />
    <move id="3" angle="-56.9144" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="8" angle="-123.681" />
    <move id="9" angle="-123.681" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="50" />
    <move id="15" angle="50" />
  </slot>
  <slot name="5" delta="0.2">
    <move id="2" angle="-90" />
    <move id="3" angle="-90" />
    <move id="8" angle="-96.5803" />
    <move id="9" angle="-96.5803" />
    <move id="10" angle="-46.1314" />
    <move id="11" angle="-46.1314" />
    <move id="12" angle="-26.4712" />
    <move id="13" angle="25" />
  </slot>
  <slot name="6" delta="0.1">
    <move id="14" angle="20" />
    <move id="15" angle="20" />
  </slot>
  <slot name="7" delta="0.08525">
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
    <move id="6" angle="100.15" />
    <move id="7" angle="100.15" />
    <move id="8" angle="-120" />
    <move id="9" angle="-120" />
    <move id="10" angle="45" />
    <move id="11" angle="45" />
    <move id="12" angle="-43.9971" />
    <move id="13" angle="-43.9971" />
    <move id="14" angle="0" />
    <move id="15" angle="0" />
  </slot>
  <slot name="9" delta="0.14617">
    <move id="2" angle="-58.0933" />
    <move id="3" angle="-58.0933" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="-123.925" />
    <move id="9" angle="-123.925" />
    <move id="10" angle="37.311" />
    <move id="11" angle="37.311" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="-4.75392" />
    <move id="15" angle="-4.75392" />
  </slot>
  <slot name="10" delta="0.05553">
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
