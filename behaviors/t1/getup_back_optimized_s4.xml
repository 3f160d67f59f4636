<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt in two CMA-ES rounds from behaviors/t1/getup_back.xml (docs/experiments.md, T1):
round 1: skillopt optimize configs/t1/getupback.toml --robot t1 (seed 1, 6 generations x 8 candidates x 8 experiments, score -911.8);
round 2: the same config with behavior = round 1's best, num_exp = 12, n_max = 8, seed = 2 (768 trials): iteration 7 candidate 5, score -846.6 (lower is better), 1.70 s.
Validated: skillopt validate ... --scenario getup-back --seeds 100: 35/100 up, 1.70 s.
-->
<behavior robot="T1" name="GetUpBack" description="First T1 get-up from the back (behaviors/t1/fall_back.xml's lying pose): sit up with straight legs, fold the knees with the hands behind, lift the hips, snap into a squat and stand to the prepare pose. Structure designed by hand from the T1's geometry, numbers from a shaped random search, then CMA-ES on skillopt's sim (docs/experiments.md, T1).">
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
    <move joint="Left_Ankle_Pitch" angle="-6.52" kp="450" kd="1"/>
    <move joint="Right_Ankle_Pitch" angle="-6.52" kp="450" kd="1"/>
    <move joint="Left_Shoulder_Pitch" angle="14.9" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="14.9" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-80.85" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="80.85" kp="50" kd="1.5"/>
  </slot>
</behavior>
