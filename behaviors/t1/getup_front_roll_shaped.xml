<?xml version="1.0" encoding="UTF-8"?>
<!-- Session 7 (docs/experiments.md, "session 7"): the roll onto the back of behaviors/t1/getup_front_optimized.xml (slots push, over, lie, rest) followed by behaviors/t1/getup_back_shaped.xml (six slots); written for skillopt. -->
<behavior robot="T1" name="GetUpFront" description="T1 get-up from the front: roll onto the back (getup_front_optimized.xml's first four slots), then getup_back_shaped.xml's get-up (sit up, crab, lift, squat, rise, stand).">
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
