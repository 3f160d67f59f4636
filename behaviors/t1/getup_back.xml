<?xml version="1.0" encoding="UTF-8"?>
<!-- A first back get-up written by hand for skillopt (session 4): sit up with straight legs, fold, hips up, snap into a squat, stand; its numbers from a random search on skillopt's T1 world (docs/t1.md, docs/experiments.md "T1"). -->
<behavior robot="T1" name="GetUpBack" description="First T1 get-up from the back (behaviors/t1/fall_back.xml's lying pose): sit up with straight legs, fold the knees with the hands behind, lift the hips, snap into a squat and stand to the prepare pose. Structure designed by hand from the T1's geometry, numbers found by a shaped random search on skillopt's sim (docs/experiments.md, T1).">
  <slot name="situp" delta="0.475" kp="350" kd="6">
    <move joint="Left_Hip_Pitch" angle="-101.65"/>
    <move joint="Right_Hip_Pitch" angle="-101.65"/>
    <move joint="Left_Knee_Pitch" angle="0"/>
    <move joint="Right_Knee_Pitch" angle="0"/>
    <move joint="Left_Ankle_Pitch" angle="0"/>
    <move joint="Right_Ankle_Pitch" angle="0"/>
    <move joint="Left_Shoulder_Pitch" angle="-98.35" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-98.35" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-80" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="80" kp="80" kd="1.5"/>
  </slot>
  <slot name="crab" delta="0.296" kp="400" kd="6">
    <move joint="Left_Hip_Pitch" angle="0"/>
    <move joint="Right_Hip_Pitch" angle="0"/>
    <move joint="Left_Knee_Pitch" angle="134"/>
    <move joint="Right_Knee_Pitch" angle="134"/>
    <move joint="Left_Ankle_Pitch" angle="-49.52"/>
    <move joint="Right_Ankle_Pitch" angle="-49.52"/>
    <move joint="Left_Shoulder_Pitch" angle="69.28" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="69.28" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-63.21" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="63.21" kp="80" kd="1.5"/>
  </slot>
  <slot name="lift" delta="0.362" kp="400" kd="6">
    <move joint="Left_Hip_Pitch" angle="18.66"/>
    <move joint="Right_Hip_Pitch" angle="18.66"/>
    <move joint="Left_Knee_Pitch" angle="133.61"/>
    <move joint="Right_Knee_Pitch" angle="133.61"/>
    <move joint="Left_Ankle_Pitch" angle="-50"/>
    <move joint="Right_Ankle_Pitch" angle="-50"/>
    <move joint="Left_Shoulder_Pitch" angle="67.38" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="67.38" kp="80" kd="1.5"/>
  </slot>
  <slot name="squat" delta="0.177" kp="400" kd="6">
    <move joint="Left_Hip_Pitch" angle="-90.12"/>
    <move joint="Right_Hip_Pitch" angle="-90.12"/>
    <move joint="Left_Knee_Pitch" angle="60"/>
    <move joint="Right_Knee_Pitch" angle="60"/>
    <move joint="Left_Ankle_Pitch" angle="-50"/>
    <move joint="Right_Ankle_Pitch" angle="-50"/>
    <move joint="Left_Shoulder_Pitch" angle="-35.69" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-35.69" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-80" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="80" kp="80" kd="1.5"/>
  </slot>
  <slot name="rise" delta="0.362" kp="350" kd="7">
    <move joint="Left_Hip_Pitch" angle="-5.73"/>
    <move joint="Right_Hip_Pitch" angle="-5.73"/>
    <move joint="Left_Knee_Pitch" angle="11.46"/>
    <move joint="Right_Knee_Pitch" angle="11.46"/>
    <move joint="Left_Ankle_Pitch" angle="-5.73" kp="450" kd="1"/>
    <move joint="Right_Ankle_Pitch" angle="-5.73" kp="450" kd="1"/>
    <move joint="Left_Shoulder_Pitch" angle="14.32" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="14.32" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-80.21" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="80.21" kp="50" kd="1.5"/>
  </slot>
</behavior>
