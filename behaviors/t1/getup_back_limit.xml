<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on configs/t1/getupback_limit_robust.toml (seed 113), iteration 76 candidate 9, score -1134.3412071533644 (lower is better), time to get up (s) 2.1000000000000005
-->
<behavior robot="T1" name="GetUpBack" description="T1 get-up from the back (session 9, re-optimized on the soft friction from the session-7 get-up): sit up, crab, lift the hips, snap into a short jump, land and hold the prepare stand. CMA-ES with the shaped get-up objective (get_up_shaped).">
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
  <slot name="crab" delta="0.3498">
    <move joint="Left_Hip_Pitch" angle="1.92" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="1.92" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="113.04" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="113.04" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-48.7" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-48.7" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="50.78" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="50.78" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-77.12" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="77.12" kp="80" kd="1.5"/>
  </slot>
  <slot name="lift" delta="0.3224">
    <move joint="Left_Hip_Pitch" angle="42.79" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="42.79" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="122.55" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="122.55" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-49.02" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-49.02" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="61.67" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="61.67" kp="80" kd="1.5"/>
  </slot>
  <slot name="squat" delta="0.2175">
    <move joint="Left_Hip_Pitch" angle="-77.64" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-77.64" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="31.94" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="31.94" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-49.84" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-49.84" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="-31.34" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-31.34" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-77.67" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="77.67" kp="80" kd="1.5"/>
  </slot>
  <slot name="rise" delta="0.3909">
    <move joint="Left_Hip_Pitch" angle="22.25" kp="350" kd="7"/>
    <move joint="Right_Hip_Pitch" angle="22.25" kp="350" kd="7"/>
    <move joint="Left_Knee_Pitch" angle="7.8" kp="350" kd="7"/>
    <move joint="Right_Knee_Pitch" angle="7.8" kp="350" kd="7"/>
    <move joint="Left_Ankle_Pitch" angle="-33.77" kp="450" kd="1"/>
    <move joint="Right_Ankle_Pitch" angle="-33.77" kp="450" kd="1"/>
    <move joint="Left_Shoulder_Pitch" angle="-9.19" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-9.19" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-63.93" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="63.93" kp="50" kd="1.5"/>
  </slot>
  <slot name="stand" delta="0.325">
    <move joint="Left_Hip_Pitch" angle="-37" kp="350" kd="7.5"/>
    <move joint="Right_Hip_Pitch" angle="-37" kp="350" kd="7.5"/>
    <move joint="Left_Knee_Pitch" angle="17.46" kp="350" kd="5.5"/>
    <move joint="Right_Knee_Pitch" angle="17.46" kp="350" kd="5.5"/>
    <move joint="Left_Ankle_Pitch" angle="-1.71" kp="450" kd="0.5"/>
    <move joint="Right_Ankle_Pitch" angle="-1.71" kp="450" kd="0.5"/>
    <move joint="Left_Shoulder_Pitch" angle="-10.98" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-10.98" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-47.46" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="47.46" kp="50" kd="1.5"/>
  </slot>
</behavior>
