<?xml version="1.0" encoding="UTF-8"?>
<!--
Hand-tuned for skillopt (session 5) from behaviors/t1/getup_back_optimized.xml: the failures of that
get-up mostly fall backwards after the final rise (centre of mass behind the heels at landing), so the
rise's ankle pitch was scanned (-6.5, -7, -8, -9, -10, -11, -13 deg on 30-40 seeds each): -9 was best
(19/30 on seeds 1000-1029, 21/40 on seeds 2000-2039 against 12/30 and 14/40 for -6.5); the start of
configs/t1/getupback_robust.toml.
-->
<behavior robot="T1" name="GetUpBack" description="T1 get-up from the back (behaviors/t1/fall_back.xml's lying pose): sit up with straight legs, fold the knees with the hands behind, lift the hips, snap into a squat and stand. getup_back_optimized.xml with the rise slot's ankles at -9 deg (shank forward, the landing's centre of mass further over the feet), set by hand from a scan (docs/experiments.md, T1).">
  <slot name="situp" delta="0.482">
    <move joint="Left_Hip_Pitch" angle="-100.63" kp="350" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-100.63" kp="350" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="0.85" kp="350" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="0.85" kp="350" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="0.7" kp="350" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="0.7" kp="350" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="-98.11" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-98.11" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-79.52" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="79.52" kp="80" kd="1.5"/>
  </slot>
  <slot name="crab" delta="0.2915">
    <move joint="Left_Hip_Pitch" angle="-0.29" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-0.29" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="132.28" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="132.28" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-49.65" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-49.65" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="69.25" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="69.25" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-62.87" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="62.87" kp="80" kd="1.5"/>
  </slot>
  <slot name="lift" delta="0.3633">
    <move joint="Left_Hip_Pitch" angle="18.65" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="18.65" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="133.09" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="133.09" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-49.55" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-49.55" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="68.08" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="68.08" kp="80" kd="1.5"/>
  </slot>
  <slot name="squat" delta="0.1832">
    <move joint="Left_Hip_Pitch" angle="-90.49" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-90.49" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="60.56" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="60.56" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-49.83" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-49.83" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="-35.44" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-35.44" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-80.77" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="80.77" kp="80" kd="1.5"/>
  </slot>
  <slot name="rise" delta="0.3697">
    <move joint="Left_Hip_Pitch" angle="-5.06" kp="350" kd="7"/>
    <move joint="Right_Hip_Pitch" angle="-5.06" kp="350" kd="7"/>
    <move joint="Left_Knee_Pitch" angle="11.65" kp="350" kd="7"/>
    <move joint="Right_Knee_Pitch" angle="11.65" kp="350" kd="7"/>
    <move joint="Left_Ankle_Pitch" angle="-9" kp="450" kd="1"/>
    <move joint="Right_Ankle_Pitch" angle="-9" kp="450" kd="1"/>
    <move joint="Left_Shoulder_Pitch" angle="14.9" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="14.9" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-80.85" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="80.85" kp="50" kd="1.5"/>
  </slot>
</behavior>
