<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on configs/t1/getupback_shaped.toml (seed 71), iteration 191 candidate 7, score -1178.9225466059545 (lower is better), time to get up (s) 2.079999999999999
  skillopt optimize configs/t1/getupback_shaped.toml --robot t1 --max-trials 30000 --local-workers 2 --no-motion (stopped by hand after iteration 195, 18,816 trials)
Validated: skillopt validate behaviors/t1/getup_back_shaped.xml --robot t1 --scenario getup-back --seeds 100: 98/100 up, 2.08 s (up from 1.50 s);
on rcssservermj (rcsssmj 0.2.1, --server 127.0.0.1:61200 --protocol rcssservermj --start-server --server-batch 10, 20 seeds): 0/20.
-->
<behavior robot="T1" name="GetUpBack" description="T1 get-up from the back (session 7): sit up, crab, lift the hips, snap into a short jump, land and hold the prepare stand. CMA-ES with the shaped get-up objective (get_up_shaped) on getup_back_hold.xml (docs/experiments.md, T1 get-ups, session 7).">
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
  <slot name="crab" delta="0.3221">
    <move joint="Left_Hip_Pitch" angle="-19.3" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-19.3" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="126.15" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="126.15" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-48.47" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-48.47" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="69.39" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="69.39" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-63.46" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="63.46" kp="80" kd="1.5"/>
  </slot>
  <slot name="lift" delta="0.3446">
    <move joint="Left_Hip_Pitch" angle="27.29" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="27.29" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="129.78" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="129.78" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-49.84" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-49.84" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="69.8" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="69.8" kp="80" kd="1.5"/>
  </slot>
  <slot name="squat" delta="0.1983">
    <move joint="Left_Hip_Pitch" angle="-97.91" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-97.91" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="38.04" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="38.04" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-48.97" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-48.97" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="-35.95" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-35.95" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-86.07" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="86.07" kp="80" kd="1.5"/>
  </slot>
  <slot name="rise" delta="0.4147">
    <move joint="Left_Hip_Pitch" angle="-16.99" kp="350" kd="7"/>
    <move joint="Right_Hip_Pitch" angle="-16.99" kp="350" kd="7"/>
    <move joint="Left_Knee_Pitch" angle="10" kp="350" kd="7"/>
    <move joint="Right_Knee_Pitch" angle="10" kp="350" kd="7"/>
    <move joint="Left_Ankle_Pitch" angle="-22.31" kp="450" kd="1"/>
    <move joint="Right_Ankle_Pitch" angle="-22.31" kp="450" kd="1"/>
    <move joint="Left_Shoulder_Pitch" angle="22.87" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="22.87" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-82.89" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="82.89" kp="50" kd="1.5"/>
  </slot>
  <slot name="stand" delta="0.3143">
    <move joint="Left_Hip_Pitch" angle="2.41" kp="350" kd="7.5"/>
    <move joint="Right_Hip_Pitch" angle="2.41" kp="350" kd="7.5"/>
    <move joint="Left_Knee_Pitch" angle="2.93" kp="350" kd="5.5"/>
    <move joint="Right_Knee_Pitch" angle="2.93" kp="350" kd="5.5"/>
    <move joint="Left_Ankle_Pitch" angle="-5.06" kp="450" kd="0.5"/>
    <move joint="Right_Ankle_Pitch" angle="-5.06" kp="450" kd="0.5"/>
    <move joint="Left_Shoulder_Pitch" angle="27.74" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="27.74" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-65.56" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="65.56" kp="50" kd="1.5"/>
  </slot>
</behavior>
