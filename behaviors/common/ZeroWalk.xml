<?xml version="1.0" encoding="UTF-8"?>
<!--
  ZeroWalk: the pose the FC Portugal agent starts walking from (thesis figure 5.4), used to
  settle the robot before an experiment (thesis 5.7 step 4). The angles are those of the
  "zeroWalk" last slot of appendix B.1/B.2 (hip pitch 28.44, knee -46.33, ankle pitch 31,
  shoulder pitch -90, everything else 0). The delta (1 s) is ours: long enough to reach the
  pose from any other one at the joints' 7 deg per cycle.
-->
<behavior name="ZeroWalk" type="SlotBehavior">
  <slot name="0" delta="1">
    <move id="&head1;" angle="0" />
    <move id="&head2;" angle="0" />
    <move id="&lleg1;" angle="0" />
    <move id="&rleg1;" angle="0" />
    <move id="&lleg2;" angle="0" />
    <move id="&rleg2;" angle="0" />
    <move id="&lleg3;" angle="28.44" />
    <move id="&rleg3;" angle="28.44" />
    <move id="&lleg4;" angle="-46.33" />
    <move id="&rleg4;" angle="-46.33" />
    <move id="&lleg5;" angle="31" />
    <move id="&rleg5;" angle="31" />
    <move id="&lleg6;" angle="0" />
    <move id="&rleg6;" angle="0" />
    <move id="&larm1;" angle="-90" />
    <move id="&rarm1;" angle="-90" />
    <move id="&larm2;" angle="0" />
    <move id="&rarm2;" angle="0" />
    <move id="&larm3;" angle="0" />
    <move id="&rarm3;" angle="0" />
    <move id="&larm4;" angle="0" />
    <move id="&rarm4;" angle="0" />
  </slot>
</behavior>
