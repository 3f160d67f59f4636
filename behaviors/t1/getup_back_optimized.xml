<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt (session 5), docs/experiments.md "T1": the five get-up slots (situp, crab, lift,
squat, rise) of behaviors/t1/getup_front_optimized.xml, i.e. of
  skillopt optimize configs/t1/getupfront_roll.toml --robot t1 --max-trials 2000
(CMA-ES from behaviors/t1/getup_front_roll.xml = a roll + getup_back_tuned.xml, robust scoring on,
best at iteration 4, score -864.8), without the roll.
Validated: skillopt validate behaviors/t1/getup_back_optimized.xml --scenario getup-back --seeds 100:
71/100 up, 1.70 s (getup_back_tuned.xml: 50/100; session 4's getup_back_optimized_s4.xml: 35/100).
-->
<behavior robot="T1" name="GetUpBack" description="T1 get-up from the back (behaviors/t1/fall_back.xml's lying pose): sit up with straight legs, fold the knees with the hands behind, lift the hips, snap into a squat and stand. The back half of getup_front_optimized.xml (the same five slots, optimized by CMA-ES after the roll), played alone from the back (docs/experiments.md, T1).">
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
</behavior>
