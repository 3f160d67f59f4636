<?xml version="1.0" encoding="UTF-8"?>
<!--
  GetUpFront, optimized: the thesis's appendix B.2 (hill climbing, table 6.5 "Optimized"),
  number for number as printed. Only the behaviour name ("Sol" in the thesis) is changed.
  Slots 4, 6 and 7 have negative deltas: they are skipped (thesis 6.3.5).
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
    <move id="6" angle="100.719" />
    <move id="7" angle="100.719" />
    <move id="8" angle="-132.533" />
    <move id="9" angle="-132.533" />
    <move id="10" angle="75" />
    <move id="11" angle="75" />
    <move id="14" angle="50" />
    <move id="15" angle="50" />
  </slot>
  <slot name="2" delta="0.07451">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="8" angle="-126.393" />
    <move id="9" angle="-126.393" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="51.605" />
    <move id="15" angle="51.605" />
  </slot>
  <slot name="3" delta="0.12546">
    <move id="2" angle="-90" />
    <move id="3" angle="-90" />
    <move id="8" angle="-100" />
    <move id="9" angle="-100" />
    <move id="10" angle="-45" />
    <move id="11" angle="-45" />
    <move id="12" angle="-25" />
    <move id="13" angle="25" />
  </slot>
  <slot name="4" delta="-0.09199">
    <move id="14" angle="0" />
    <move id="15" angle="0" />
  </slot>
  <slot name="5" delta="0.19476">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="8" angle="-120" />
    <move id="9" angle="-120" />
    <move id="10" angle="45" />
    <move id="11" angle="45" />
  </slot>
  <slot name="6" delta="-0.35815">
    <move id="2" angle="-61.5235" />
    <move id="3" angle="-61.5235" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="-119.439" />
    <move id="9" angle="-119.439" />
    <move id="10" angle="46.9777" />
    <move id="11" angle="46.9777" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="0" />
    <move id="15" angle="0" />
  </slot>
  <slot name="7" delta="-0.25731">
    <move id="2" angle="-57.2913" />
    <move id="3" angle="-57.2913" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="100" />
    <move id="7" angle="100" />
    <move id="8" angle="-130" />
    <move id="9" angle="-130" />
    <move id="10" angle="49.29" />
    <move id="11" angle="49.29" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="0" />
    <move id="15" angle="0" />
  </slot>
  <slot name="8" delta="0.15518">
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
