<?xml version="1.0" encoding="UTF-8"?>
<!-- A first front get-up written by hand for skillopt (session 4) from the T1's joint ranges; it reaches a pike but does not get up yet (docs/t1.md). -->
<behavior robot="T1" name="GetUpFront" description="First attempt at a T1 get-up from the front (fall_front.xml's lying pose): tuck the knees under the hips, straighten the legs into a pike with the hands down, fold, stand. It reaches a pike with the torso at 0.43 m but does not get up: not a working get-up yet (docs/experiments.md, T1).">
  <slot name="tuck" delta="0.4" kp="350" kd="6">
    <move joint="Left_Hip_Pitch" angle="-103"/>
    <move joint="Right_Hip_Pitch" angle="-103"/>
    <move joint="Left_Knee_Pitch" angle="100"/>
    <move joint="Right_Knee_Pitch" angle="100"/>
    <move joint="Left_Ankle_Pitch" angle="20"/>
    <move joint="Right_Ankle_Pitch" angle="20"/>
    <move joint="Left_Shoulder_Pitch" angle="-90" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-90" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-80" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="80" kp="80" kd="1.5"/>
  </slot>
  <slot name="pike" delta="0.4" kp="400" kd="6">
    <move joint="Left_Hip_Pitch" angle="-103"/>
    <move joint="Right_Hip_Pitch" angle="-103"/>
    <move joint="Left_Knee_Pitch" angle="0"/>
    <move joint="Right_Knee_Pitch" angle="0"/>
    <move joint="Left_Ankle_Pitch" angle="20"/>
    <move joint="Right_Ankle_Pitch" angle="20"/>
    <move joint="Left_Shoulder_Pitch" angle="-90" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-90" kp="80" kd="1.5"/>
  </slot>
  <slot name="fold" delta="0.4" kp="400" kd="6">
    <move joint="Left_Hip_Pitch" angle="-103"/>
    <move joint="Right_Hip_Pitch" angle="-103"/>
    <move joint="Left_Knee_Pitch" angle="0"/>
    <move joint="Right_Knee_Pitch" angle="0"/>
    <move joint="Left_Ankle_Pitch" angle="20"/>
    <move joint="Right_Ankle_Pitch" angle="20"/>
    <move joint="Left_Shoulder_Pitch" angle="-90" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-90" kp="80" kd="1.5"/>
  </slot>
  <slot name="rise" delta="0.8" kp="350" kd="7">
    <move joint="Left_Hip_Pitch" angle="-5.7"/>
    <move joint="Right_Hip_Pitch" angle="-5.7"/>
    <move joint="Left_Knee_Pitch" angle="11.5"/>
    <move joint="Right_Knee_Pitch" angle="11.5"/>
    <move joint="Left_Ankle_Pitch" angle="-5.7" kp="450" kd="1"/>
    <move joint="Right_Ankle_Pitch" angle="-5.7" kp="450" kd="1"/>
    <move joint="Left_Shoulder_Pitch" angle="14" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="14" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-80" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="80" kp="50" kd="1.5"/>
  </slot>
</behavior>
