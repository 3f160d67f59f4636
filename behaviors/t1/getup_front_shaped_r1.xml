<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on configs/t1/getupfront_shaped.toml (seed 73), iteration 20 candidate 9, score -949.8593175553501 (lower is better), time to get up (s) 3.2800000000000007
-->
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
  <slot name="rest" delta="0.5602">
    <move joint="Left_Hip_Pitch" angle="5.43" kp="100" kd="3"/>
    <move joint="Right_Hip_Pitch" angle="-6.68" kp="100" kd="3"/>
    <move joint="Left_Knee_Pitch" angle="4.17" kp="100" kd="3"/>
    <move joint="Right_Knee_Pitch" angle="12.6" kp="100" kd="3"/>
    <move joint="Left_Ankle_Pitch" angle="-6.77" kp="100" kd="3"/>
    <move joint="Right_Ankle_Pitch" angle="-1.33" kp="100" kd="3"/>
    <move joint="Left_Shoulder_Pitch" angle="-10.59" kp="40" kd="1"/>
    <move joint="Right_Shoulder_Pitch" angle="5.74" kp="40" kd="1"/>
    <move joint="Waist" angle="0.67" kp="100" kd="5"/>
    <move joint="Left_Elbow_Pitch" angle="-0.45" kp="20" kd="0.2"/>
    <move joint="Right_Elbow_Pitch" angle="3.39" kp="20" kd="0.2"/>
    <move joint="Left_Elbow_Yaw" angle="-21.67" kp="10" kd="0.2"/>
    <move joint="Right_Elbow_Yaw" angle="28.19" kp="10" kd="0.2"/>
    <move joint="Head_pitch" angle="-8.7" kp="5" kd="0.1"/>
  </slot>
  <slot name="situp" delta="0.4306">
    <move joint="Left_Hip_Pitch" angle="-91.9" kp="350" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-91.9" kp="350" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="3.81" kp="350" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="3.81" kp="350" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-3.92" kp="350" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-3.92" kp="350" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="-93.59" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-93.59" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-84.17" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="84.17" kp="80" kd="1.5"/>
  </slot>
  <slot name="crab" delta="0.3167">
    <move joint="Left_Hip_Pitch" angle="-23.86" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-23.86" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="132.62" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="132.62" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-46.74" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-46.74" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="65.55" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="65.55" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-63.8" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="63.8" kp="80" kd="1.5"/>
  </slot>
  <slot name="lift" delta="0.3054">
    <move joint="Left_Hip_Pitch" angle="22.08" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="22.08" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="131.65" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="131.65" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-48.83" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-48.83" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="69.27" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="69.27" kp="80" kd="1.5"/>
  </slot>
  <slot name="squat" delta="0.2093">
    <move joint="Left_Hip_Pitch" angle="-95.96" kp="400" kd="6"/>
    <move joint="Right_Hip_Pitch" angle="-95.96" kp="400" kd="6"/>
    <move joint="Left_Knee_Pitch" angle="36.39" kp="400" kd="6"/>
    <move joint="Right_Knee_Pitch" angle="36.39" kp="400" kd="6"/>
    <move joint="Left_Ankle_Pitch" angle="-47.17" kp="400" kd="6"/>
    <move joint="Right_Ankle_Pitch" angle="-47.17" kp="400" kd="6"/>
    <move joint="Left_Shoulder_Pitch" angle="-37.48" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Pitch" angle="-37.48" kp="80" kd="1.5"/>
    <move joint="Left_Shoulder_Roll" angle="-88.4" kp="80" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="88.4" kp="80" kd="1.5"/>
  </slot>
  <slot name="rise" delta="0.3755">
    <move joint="Left_Hip_Pitch" angle="-7.52" kp="350" kd="7"/>
    <move joint="Right_Hip_Pitch" angle="-7.52" kp="350" kd="7"/>
    <move joint="Left_Knee_Pitch" angle="11.33" kp="350" kd="7"/>
    <move joint="Right_Knee_Pitch" angle="11.33" kp="350" kd="7"/>
    <move joint="Left_Ankle_Pitch" angle="-27.09" kp="450" kd="1"/>
    <move joint="Right_Ankle_Pitch" angle="-27.09" kp="450" kd="1"/>
    <move joint="Left_Shoulder_Pitch" angle="24.3" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="24.3" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-87.6" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="87.6" kp="50" kd="1.5"/>
  </slot>
  <slot name="stand" delta="0.2731">
    <move joint="Left_Hip_Pitch" angle="6" kp="350" kd="7.5"/>
    <move joint="Right_Hip_Pitch" angle="6" kp="350" kd="7.5"/>
    <move joint="Left_Knee_Pitch" angle="8.32" kp="350" kd="5.5"/>
    <move joint="Right_Knee_Pitch" angle="8.32" kp="350" kd="5.5"/>
    <move joint="Left_Ankle_Pitch" angle="-9.82" kp="450" kd="0.5"/>
    <move joint="Right_Ankle_Pitch" angle="-9.82" kp="450" kd="0.5"/>
    <move joint="Left_Shoulder_Pitch" angle="29.28" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Pitch" angle="29.28" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-75.09" kp="50" kd="1.5"/>
    <move joint="Right_Shoulder_Roll" angle="75.09" kp="50" kd="1.5"/>
  </slot>
</behavior>
