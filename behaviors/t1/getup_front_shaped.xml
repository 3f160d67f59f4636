<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on configs/t1/getupfront_shaped_r2.toml (seed 74), iteration 81 candidate 0, score -1128.6218497601328 (lower is better), time to get up (s) 3.3200000000000003
  round 1: skillopt optimize configs/t1/getupfront_shaped.toml --robot t1 --max-trials 40000 --local-workers 2 --no-motion (stopped by hand after iteration 57, 5,568 trials; best at iteration 20 = getup_front_shaped_r1.xml)
  round 2: skillopt optimize configs/t1/getupfront_shaped_r2.toml ... (stopped by hand after iteration 173, 16,704 trials); kept: iteration 81's best, 46/50 on seeds 20000-20049 against iteration 101's 39/50.
Validated: skillopt validate behaviors/t1/getup_front_shaped.xml --robot t1 --scenario getup-front --seeds 100: 90/100 up, 3.32 s (up from 2.80 s);
on rcssservermj (rcsssmj 0.2.1, --start-server --server-batch 10, 20 seeds): 0/20.
-->
<behavior robot="T1" name="GetUpFront" description="T1 get-up from the front (session 7): roll onto the back (getup_front_optimized.xml's first four slots), then getup_back_shaped.xml's throw (sit up, crab, lift, squat, rise, stand), re-tuned to the state after the roll by CMA-ES with get_up_shaped (docs/experiments.md, T1 get-ups, session 7).">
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
  <slot name="rest" delta="0.5862">
    <move joint="Left_Hip_Pitch" angle="6.54" kp="100" kd="3"/>
    <move joint="Right_Hip_Pitch" angle="-10.02" kp="100" kd="3"/>
    <move joint="Left_Knee_Pitch" angle="4.26" kp="100" kd="3"/>
    <move joint="Right_Knee_Pitch" angle="9.74" kp="100" kd="3"/>
    <move joint="Left_Ankle_Pitch" angle="-9.6" kp="100" kd="3"/>
    <move joint="Right_Ankle_Pitch" angle="-2.98" kp="100" kd="3"/>
    <move joint="Left_Shoulder_Pitch" angle="-7.77" kp="40" kd="1"/>
    <move joint="Right_Shoulder_Pitch" angle="8.25" kp="40" kd="1"/>
    <move joint="Waist" angle="-4.09" kp="100" kd="5"/>
    <move joint="Left_Elbow_Pitch" angle="6.14" kp="20" kd="0.2"/>
    <move joint="Right_Elbow_Pitch" angle="-1.86" kp="20" kd="0.2"/>
    <move joint="Left_Elbow_Yaw" angle="-18.12" kp="10" kd="0.2"/>
    <move joint="Right_Elbow_Yaw" angle="29.62" kp="10" kd="0.2"/>
    <move joint="Head_pitch" angle="-13.31" kp="5" kd="0.1"/>
  </slot>
  <slot name="situp" delta="0.4233">
    <move joint="Left_Hip_Pitch" angle="-100.69" kp="350" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-100.69" kp="350" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="6.09" kp="350" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="6.09" kp="350" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-9.19" kp="350" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-9.19" kp="350" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="-92.27" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-92.27" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-77.3" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="77.3" kp="80" kd="1.5"/>
  </slot>
  <slot name="crab" delta="0.3279">
    <move joint="Left_Hip_Pitch" angle="-16.54" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-16.54" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="130.46" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="130.46" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-42.04" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-42.04" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="67.13" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="67.13" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-69.92" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="69.92" kp="80" kd="1.5"/>
  </slot>
  <slot name="lift" delta="0.3312">
    <move joint="Left_Hip_Pitch" angle="16.96" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="16.96" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="133.35" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="133.35" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-48.04" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-48.04" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="69.9" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="69.9" kp="80" kd="1.5"/>
  </slot>
  <slot name="squat" delta="0.2021">
    <move joint="Left_Hip_Pitch" angle="-96.67" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-96.67" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="42.03" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="42.03" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-47.5" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-47.5" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="-36.91" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-36.91" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-90.21" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="90.21" kp="80" kd="1.5"/>
  </slot>
  <slot name="rise" delta="0.3892">
    <move joint="Left_Hip_Pitch" angle="-14.12" kp="350" kd="7"/>
    <move joint="Right_Hip_Pitch" angle="-14.12" kp="350" kd="7"/>
    <move joint="Left_Knee_Pitch" angle="12.43" kp="350" kd="7"/>
    <move joint="Right_Knee_Pitch" angle="12.43" kp="350" kd="7"/>
    <move joint="Left_Ankle_Pitch" angle="-29.43" kp="450" kd="1"/>
    <move joint="Right_Ankle_Pitch" angle="-29.43" kp="450" kd="1"/>
    <move joint="Left_Shoulder_Pitch" angle="23.89" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="23.89" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-90.55" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="90.55" kp="50" kd="1.5"/>
  </slot>
  <slot name="stand" delta="0.2596">
    <move joint="Left_Hip_Pitch" angle="4.14" kp="350" kd="7.5"/>
    <move joint="Right_Hip_Pitch" angle="4.14" kp="350" kd="7.5"/>
    <move joint="Left_Knee_Pitch" angle="12.54" kp="350" kd="5.5"/>
    <move joint="Right_Knee_Pitch" angle="12.54" kp="350" kd="5.5"/>
    <move joint="Left_Ankle_Pitch" angle="-12.08" kp="450" kd="0.5"/>
    <move joint="Right_Ankle_Pitch" angle="-12.08" kp="450" kd="0.5"/>
    <move joint="Left_Shoulder_Pitch" angle="24.42" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="24.42" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-72.9" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="72.9" kp="50" kd="1.5"/>
  </slot>
</behavior>
