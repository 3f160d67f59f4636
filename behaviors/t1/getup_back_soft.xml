<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on configs/t1/getupback_soft.toml (seed 81), iteration 80 candidate 8, score -1175.9978002782764 (lower is better), time to get up (s) 2.14
  skillopt optimize configs/t1/getupback_soft.toml --robot t1 --max-trials 8000 --local-workers 2 --no-motion (8,016 trials, 275 CPU s)
  from getup_back_shaped.xml, on the session-8 physics (MuJoCo's soft normal contact, T1Physics::soft_normal).
Validated: skillopt validate behaviors/t1/getup_back_soft.xml --robot t1 --scenario getup-back --seeds 100: 95/100 up, 2.14 s;
on rcssservermj (rcsssmj 0.2.1, validate --server 127.0.0.1:36220 --protocol rcssservermj --start-server, 20 seeds): 0/20
(the throw's jump goes higher and pitches forward on skillopt, backwards on MuJoCo: docs/t1.md, "Soft normal contact (session 8)").
-->
<behavior robot="T1" name="GetUpBack" description="T1 get-up from the back (session 8, re-optimized on the soft normal contact from the session-7 get-up): sit up, crab, lift the hips, snap into a short jump, land and hold the prepare stand. CMA-ES with the shaped get-up objective (get_up_shaped) on getup_back_hold.xml (docs/experiments.md, T1 get-ups, session 7).">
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
  <slot name="crab" delta="0.3165">
    <move joint="Left_Hip_Pitch" angle="-26.52" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-26.52" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="133.21" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="133.21" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-37.69" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-37.69" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="69.87" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="69.87" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-72.37" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="72.37" kp="80" kd="1.5"/>
  </slot>
  <slot name="lift" delta="0.3728">
    <move joint="Left_Hip_Pitch" angle="29.66" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="29.66" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="124.94" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="124.94" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-45.06" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-45.06" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="69.9" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="69.9" kp="80" kd="1.5"/>
  </slot>
  <slot name="squat" delta="0.2171">
    <move joint="Left_Hip_Pitch" angle="-97.68" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-97.68" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="39.38" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="39.38" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-45.36" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-45.36" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="-44.18" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-44.18" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-83.58" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="83.58" kp="80" kd="1.5"/>
  </slot>
  <slot name="rise" delta="0.414">
    <move joint="Left_Hip_Pitch" angle="-20.68" kp="350" kd="7"/>
    <move joint="Right_Hip_Pitch" angle="-20.68" kp="350" kd="7"/>
    <move joint="Left_Knee_Pitch" angle="21.48" kp="350" kd="7"/>
    <move joint="Right_Knee_Pitch" angle="21.48" kp="350" kd="7"/>
    <move joint="Left_Ankle_Pitch" angle="-21.64" kp="450" kd="1"/>
    <move joint="Right_Ankle_Pitch" angle="-21.64" kp="450" kd="1"/>
    <move joint="Left_Shoulder_Pitch" angle="23.61" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="23.61" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-85.14" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="85.14" kp="50" kd="1.5"/>
  </slot>
  <slot name="stand" delta="0.3246">
    <move joint="Left_Hip_Pitch" angle="8.04" kp="350" kd="7.5"/>
    <move joint="Right_Hip_Pitch" angle="8.04" kp="350" kd="7.5"/>
    <move joint="Left_Knee_Pitch" angle="0.97" kp="350" kd="5.5"/>
    <move joint="Right_Knee_Pitch" angle="0.97" kp="350" kd="5.5"/>
    <move joint="Left_Ankle_Pitch" angle="-4.18" kp="450" kd="0.5"/>
    <move joint="Right_Ankle_Pitch" angle="-4.18" kp="450" kd="0.5"/>
    <move joint="Left_Shoulder_Pitch" angle="17.1" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="17.1" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-67.85" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="67.85" kp="50" kd="1.5"/>
  </slot>
</behavior>
