<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt (session 5), docs/experiments.md "T1":
  nice -n 10 skillopt optimize configs/t1/getupfront_roll.toml --robot t1 --max-trials 2000
(CMA-ES from behaviors/t1/getup_front_roll.xml, seed 31, 10 candidates x 12 experiments per
generation, robust scoring on: a would-be best re-run on 12 fresh experiments; 2,004 trials, best at
iteration 4, score -864.8 over 24 experiments).
Validated: skillopt validate behaviors/t1/getup_front_optimized.xml --scenario getup-front --seeds 100:
63/100 up, 3.10 s (the hand-made getup_front_roll.xml: 3/16 on seeds 1000-1015).
-->
<behavior robot="T1" name="GetUpFront" description="T1 get-up from the front (behaviors/t1/fall_front.xml's lying pose): roll over the right side onto the back (left arm pushes, left leg swings across, right arm overhead), lie still with the arms at the sides, then the back get-up (sit up, crab, lift, snap into a squat, stand). Hand-made structure (getup_front_roll.xml), numbers by CMA-ES on skillopt's sim (docs/experiments.md, T1).">
  <slot name="push" delta="0.25">
    <move joint="Right_Hip_Pitch" angle="0" kp="350" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="0" kp="350" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="0" kp="350" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="0" kp="350" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="-149.95" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-170" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-80" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="80" kp="80" kd="1.5"/>
    <move joint="Left_Hip_Pitch" angle="-100.13" kp="350" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="119.54" kp="350" kd="6"/>
    <move joint="Right_Hip_Roll" angle="0" kp="350" kd="6"/>
    <move joint="Waist" angle="0" kp="100" kd="5"/>
  </slot>
  <slot name="over" delta="0.25">
    <move joint="Right_Hip_Pitch" angle="0" kp="350" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="0" kp="350" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="0" kp="350" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="0" kp="350" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="-119.71" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-170" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-80" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="80" kp="80" kd="1.5"/>
    <move joint="Left_Hip_Pitch" angle="-100.06" kp="350" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="0" kp="350" kd="6"/>
    <move joint="Waist" angle="0" kp="100" kd="5"/>
  </slot>
  <slot name="lie" delta="0.3">
    <move joint="Left_Hip_Pitch" angle="0" kp="200" kd="5"/>
    <move joint="Right_Hip_Pitch" angle="0" kp="200" kd="5"/>
    <move joint="Left_Knee_Pitch" angle="0" kp="200" kd="5"/>
    <move joint="Right_Knee_Pitch" angle="0" kp="200" kd="5"/>
    <move joint="Left_Ankle_Pitch" angle="0" kp="200" kd="5"/>
    <move joint="Right_Ankle_Pitch" angle="0" kp="200" kd="5"/>
    <move joint="Left_Shoulder_Pitch" angle="0" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="0" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-80" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="80" kp="80" kd="1.5"/>
    <move joint="Waist" angle="0" kp="100" kd="5"/>
  </slot>
  <slot name="rest" delta="0.5963">
    <move joint="Left_Hip_Pitch" angle="0.08" kp="100" kd="3"/>
    <move joint="Right_Hip_Pitch" angle="-0.4" kp="100" kd="3"/>
    <move joint="Left_Knee_Pitch" angle="0" kp="100" kd="3"/>
    <move joint="Right_Knee_Pitch" angle="0" kp="100" kd="3"/>
    <move joint="Left_Ankle_Pitch" angle="-0.07" kp="100" kd="3"/>
    <move joint="Right_Ankle_Pitch" angle="0.08" kp="100" kd="3"/>
    <move joint="Left_Shoulder_Pitch" angle="-0.9" kp="40" kd="1"/>
    <move joint="Right_Shoulder_Pitch" angle="0.1" kp="40" kd="1"/>
    <move joint="Waist" angle="0.19" kp="100" kd="5"/>
    <move joint="Left_Elbow_Pitch" angle="-0.02" kp="20" kd="0.2"/>
    <move joint="Right_Elbow_Pitch" angle="-0.14" kp="20" kd="0.2"/>
    <move joint="Left_Elbow_Yaw" angle="-28.7" kp="10" kd="0.2"/>
    <move joint="Right_Elbow_Yaw" angle="28.95" kp="10" kd="0.2"/>
    <move joint="Head_pitch" angle="-0.53" kp="5" kd="0.1"/>
  </slot>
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
