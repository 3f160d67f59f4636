<?xml version="1.0" encoding="UTF-8"?>
<!--
Written by hand for skillopt (session 5): the roll's slots (push, over, lie, rest) were set from
single-seed probes of the torso's pitch (rolled onto the back in 0.9-1.0 s on every probed seed, still by
1.3 s) and then followed by behaviors/t1/getup_back_tuned.xml's five slots unchanged. The elbows are set
in the rest slot because the roll twists them and the crab's hand placement depends on them (0/16 up on
seeds 1000-1015 without, 3/16 with). Optimized by configs/t1/getupfront_roll.toml.
-->
<behavior robot="T1" name="GetUpFront" description="T1 get-up from the front (behaviors/t1/fall_front.xml's lying pose) by rolling onto the back and reusing the back get-up: the left arm pushes the chest up while the left leg swings across and the right arm reaches overhead, the body rolls over its right side onto the back (about 1 s), lies still with the arms at its sides, then plays getup_back_tuned.xml's slots (sit up, crab, lift, snap, stand). Written by hand for skillopt (docs/experiments.md, T1).">
  <slot name="push" delta="0.25">
    <move joint="Right_Hip_Pitch" angle="0" kp="350" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="0" kp="350" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="0" kp="350" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="0" kp="350" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="-150" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-170" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-80" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="80" kp="80" kd="1.5"/>
    <move joint="Left_Hip_Pitch" angle="-100" kp="350" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="120" kp="350" kd="6"/>
    <move joint="Right_Hip_Roll" angle="0" kp="350" kd="6"/>
    <move joint="Waist" angle="0" kp="100" kd="5"/>
  </slot>
  <slot name="over" delta="0.25">
    <move joint="Right_Hip_Pitch" angle="0" kp="350" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="0" kp="350" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="0" kp="350" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="0" kp="350" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="-120" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-170" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-80" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="80" kp="80" kd="1.5"/>
    <move joint="Left_Hip_Pitch" angle="-100" kp="350" kd="6"/>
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
  <slot name="rest" delta="0.6">
    <move joint="Left_Hip_Pitch" angle="0" kp="100" kd="3"/>
    <move joint="Right_Hip_Pitch" angle="0" kp="100" kd="3"/>
    <move joint="Left_Knee_Pitch" angle="0" kp="100" kd="3"/>
    <move joint="Right_Knee_Pitch" angle="0" kp="100" kd="3"/>
    <move joint="Left_Ankle_Pitch" angle="0" kp="100" kd="3"/>
    <move joint="Right_Ankle_Pitch" angle="0" kp="100" kd="3"/>
    <move joint="Left_Shoulder_Pitch" angle="0" kp="40" kd="1"/>
    <move joint="Right_Shoulder_Pitch" angle="0" kp="40" kd="1"/>
    <move joint="Waist" angle="0" kp="100" kd="5"/>
    <move joint="Left_Elbow_Pitch" angle="0" kp="20" kd="0.2"/>
    <move joint="Right_Elbow_Pitch" angle="0" kp="20" kd="0.2"/>
    <move joint="Left_Elbow_Yaw" angle="-28.65" kp="10" kd="0.2"/>
    <move joint="Right_Elbow_Yaw" angle="28.65" kp="10" kd="0.2"/>
    <move joint="Head_pitch" angle="0" kp="5" kd="0.1"/>
  </slot>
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
