<?xml version="1.0" encoding="UTF-8"?>
<!-- Session 7 start point of configs/t1/getupback_shaped.toml (docs/experiments.md, "session 7"): behaviors/t1/getup_back_optimized.xml (session 5) with the prepare stand appended as a sixth slot, "stand"; written for skillopt. -->
<behavior robot="T1" name="GetUpBack" description="T1 get-up from the back, session 7 start: getup_back_optimized.xml (sit up, crab, lift, squat, rise) and a held stand slot (the prepare pose) to be optimized with get_up_shaped.">
  <slot name="situp" delta="0.4834">
    <move joint="Left_Hip_Pitch" angle="-100.31" kp="350" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-100.31" kp="350" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="0.9" kp="350" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="0.9" kp="350" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="0.23" kp="350" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="0.23" kp="350" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="-97.53" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-97.53" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-79.75" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="79.75" kp="80" kd="1.5"/>
  </slot>
  <slot name="crab" delta="0.2893">
    <move joint="Left_Hip_Pitch" angle="0.14" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="0.14" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="132.41" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="132.41" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-48.91" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-48.91" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="68.87" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="68.87" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-62.15" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="62.15" kp="80" kd="1.5"/>
  </slot>
  <slot name="lift" delta="0.3623">
    <move joint="Left_Hip_Pitch" angle="19.03" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="19.03" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="132.87" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="132.87" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-49.06" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-49.06" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="67.8" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="67.8" kp="80" kd="1.5"/>
  </slot>
  <slot name="squat" delta="0.1811">
    <move joint="Left_Hip_Pitch" angle="-90.92" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-90.92" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="60.36" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="60.36" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-49.81" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-49.81" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="-35.63" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-35.63" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-80.9" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="80.9" kp="80" kd="1.5"/>
  </slot>
  <slot name="rise" delta="0.3702">
    <move joint="Left_Hip_Pitch" angle="-4.41" kp="350" kd="7"/>
    <move joint="Right_Hip_Pitch" angle="-4.41" kp="350" kd="7"/>
    <move joint="Left_Knee_Pitch" angle="11.18" kp="350" kd="7"/>
    <move joint="Right_Knee_Pitch" angle="11.18" kp="350" kd="7"/>
    <move joint="Left_Ankle_Pitch" angle="-9.44" kp="450" kd="1"/>
    <move joint="Right_Ankle_Pitch" angle="-9.44" kp="450" kd="1"/>
    <move joint="Left_Shoulder_Pitch" angle="15.24" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="15.24" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-81.5" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="81.5" kp="50" kd="1.5"/>
  </slot>
  <slot name="stand" delta="0.3">
    <move joint="Left_Hip_Pitch" angle="-5.73" kp="350" kd="7.5"/>
    <move joint="Right_Hip_Pitch" angle="-5.73" kp="350" kd="7.5"/>
    <move joint="Left_Knee_Pitch" angle="11.46" kp="350" kd="5.5"/>
    <move joint="Right_Knee_Pitch" angle="11.46" kp="350" kd="5.5"/>
    <move joint="Left_Ankle_Pitch" angle="-5.73" kp="450" kd="0.5"/>
    <move joint="Right_Ankle_Pitch" angle="-5.73" kp="450" kd="0.5"/>
    <move joint="Left_Shoulder_Pitch" angle="14.32" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="14.32" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-80.21" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="80.21" kp="50" kd="1.5"/>
  </slot>
</behavior>
