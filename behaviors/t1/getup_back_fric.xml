<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt on the session-9 physics (MuJoCo's soft normal contact and soft pyramidal friction,
T1Physics::soft_normal + soft_friction, rapier patches 24-25), CMA-ES with get_up_shaped, five rounds of about
8,000 trials each (docs/experiments.md, "T1 back get-up on the soft friction (session 9)"):
  A configs/t1/getupback_fric.toml (from getup_back_soft.xml, seed 91) and B configs/t1/getupback_fric_wide.toml
  (from getup_back_shaped.xml, seed 92, sigma0 6); C: B's config from B's best (seed 93, sigma0 4, stopped at
  iteration 50); D: from C's best, slots 3-5 only (seed 94, sigma0 4); E = this file: from D's best, slots 3-5
  (seed 95, sigma0 2), iteration 39 candidate 7, score -1136.68 (lower is better), 2.24 s.
  configs/t1/getupback_fric_late.toml is E's config from this file (for another round).
Validated: skillopt validate behaviors/t1/getup_back_fric.xml --robot t1 --scenario getup-back --seeds 100: 79/100 up, 2.24 s;
on rcssservermj (rcsssmj 0.2.1, validate --seeds 20 --server 127.0.0.1:36310 --monitor 127.0.0.1:36311 --protocol
rcssservermj --start-server): 0/20 (D's best: 60/100 on skillopt, 1/20 on the server). Noise off, the two agree until the
rise's jump, which goes higher on skillopt (torso 0.77 against 0.57 m; docs/t1.md, "Soft friction (session 9)").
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
  <slot name="squat" delta="0.2469">
    <move joint="Left_Hip_Pitch" angle="-89.64" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-89.64" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="39.07" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="39.07" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-49.84" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-49.84" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="-19.21" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-19.21" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-86.95" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="86.95" kp="80" kd="1.5"/>
  </slot>
  <slot name="rise" delta="0.5172">
    <move joint="Left_Hip_Pitch" angle="-7.66" kp="350" kd="7"/>
    <move joint="Right_Hip_Pitch" angle="-7.66" kp="350" kd="7"/>
    <move joint="Left_Knee_Pitch" angle="12.24" kp="350" kd="7"/>
    <move joint="Right_Knee_Pitch" angle="12.24" kp="350" kd="7"/>
    <move joint="Left_Ankle_Pitch" angle="-19.36" kp="450" kd="1"/>
    <move joint="Right_Ankle_Pitch" angle="-19.36" kp="450" kd="1"/>
    <move joint="Left_Shoulder_Pitch" angle="12.03" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="12.03" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-60.87" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="60.87" kp="50" kd="1.5"/>
  </slot>
  <slot name="stand" delta="0.3016">
    <move joint="Left_Hip_Pitch" angle="-19.74" kp="350" kd="7.5"/>
    <move joint="Right_Hip_Pitch" angle="-19.74" kp="350" kd="7.5"/>
    <move joint="Left_Knee_Pitch" angle="11.35" kp="350" kd="5.5"/>
    <move joint="Right_Knee_Pitch" angle="11.35" kp="350" kd="5.5"/>
    <move joint="Left_Ankle_Pitch" angle="-3.36" kp="450" kd="0.5"/>
    <move joint="Right_Ankle_Pitch" angle="-3.36" kp="450" kd="0.5"/>
    <move joint="Left_Shoulder_Pitch" angle="9.71" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="9.71" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-54.23" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="54.23" kp="50" kd="1.5"/>
  </slot>
</behavior>
