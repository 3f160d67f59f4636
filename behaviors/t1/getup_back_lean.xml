<?xml version="1.0" encoding="UTF-8"?>
<!--
Session 14, by hand: behaviors/t1/getup_back_diag.xml (cmaes on configs/t1/getupback_diag.toml, seed 121,
iteration 57 candidate 4) with the rise slot's hip pitch 10 deg more flexed (35.45 -> 25.45), a
lean forward for the server's weaker push. Measured (skillopt validate, noise on): rcssservermj
4/8 (getup_back_diag.xml 2/8; 5 and 15 deg: 3/8 and 3/8), skillopt 17/20 (17/20).
The start of configs/t1/getupback_server.toml.
-->
<behavior robot="T1" name="GetUpBack" description="T1 get-up from the back (session 14: session 12's getup_back_diag.xml leaning forward in the rise; session 9, re-optimized on the soft friction from the session-7 get-up): sit up, crab, lift the hips, snap into a short jump, land and hold the prepare stand. CMA-ES with the shaped get-up objective (get_up_shaped).">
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
  <slot name="squat" delta="0.2187">
    <move joint="Left_Hip_Pitch" angle="-65.9" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-65.9" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="33.82" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="33.82" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-49.11" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-49.11" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="-48.41" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-48.41" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-85.4" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="85.4" kp="80" kd="1.5"/>
  </slot>
  <slot name="rise" delta="0.4283">
    <move joint="Left_Hip_Pitch" angle="25.45" kp="350" kd="7"/>
    <move joint="Right_Hip_Pitch" angle="25.45" kp="350" kd="7"/>
    <move joint="Left_Knee_Pitch" angle="15.36" kp="350" kd="7"/>
    <move joint="Right_Knee_Pitch" angle="15.36" kp="350" kd="7"/>
    <move joint="Left_Ankle_Pitch" angle="-39.44" kp="450" kd="1"/>
    <move joint="Right_Ankle_Pitch" angle="-39.44" kp="450" kd="1"/>
    <move joint="Left_Shoulder_Pitch" angle="-9.76" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-9.76" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-57.94" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="57.94" kp="50" kd="1.5"/>
  </slot>
  <slot name="stand" delta="0.3383">
    <move joint="Left_Hip_Pitch" angle="-32.12" kp="350" kd="7.5"/>
    <move joint="Right_Hip_Pitch" angle="-32.12" kp="350" kd="7.5"/>
    <move joint="Left_Knee_Pitch" angle="14.07" kp="350" kd="5.5"/>
    <move joint="Right_Knee_Pitch" angle="14.07" kp="350" kd="5.5"/>
    <move joint="Left_Ankle_Pitch" angle="-0.16" kp="450" kd="0.5"/>
    <move joint="Right_Ankle_Pitch" angle="-0.16" kp="450" kd="0.5"/>
    <move joint="Left_Shoulder_Pitch" angle="-15.55" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-15.55" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-51.9" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="51.9" kp="50" kd="1.5"/>
  </slot>
</behavior>
