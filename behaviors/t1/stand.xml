<?xml version="1.0" encoding="UTF-8"?>
<!-- The T1's prepare stand (RCSSServerMJ's start pose, ../shared/rcssservermj/t1-facts.json), held with PD gains; written by hand for skillopt (session 4, docs/t1.md). -->
<behavior robot="T1" name="Stand" description="Booster's prepare stand (booster_gym deploy/configs/T1.yaml, as skillopt-sim PREPARE_STAND): every joint to its prepare angle in 0.5 s with the prepare gains, from the beam's zero pose. The start of every T1 trial.">
  <slot name="prepare" delta="0.5">
    <move joint="AAHead_yaw" angle="0" kp="5" kd="0.1"/>
    <move joint="Head_pitch" angle="0" kp="5" kd="0.1"/>
    <move joint="Left_Shoulder_Pitch" angle="14.3239" kp="40" kd="0.5"/>
    <move joint="Left_Shoulder_Roll" angle="-80.2141" kp="50" kd="1.5"/>
    <move joint="Left_Elbow_Pitch" angle="0" kp="20" kd="0.2"/>
    <move joint="Left_Elbow_Yaw" angle="-28.6479" kp="10" kd="0.2"/>
    <move joint="Right_Shoulder_Pitch" angle="14.3239" kp="40" kd="0.5"/>
    <move joint="Right_Shoulder_Roll" angle="80.2141" kp="50" kd="1.5"/>
    <move joint="Right_Elbow_Pitch" angle="0" kp="20" kd="0.2"/>
    <move joint="Right_Elbow_Yaw" angle="28.6479" kp="10" kd="0.2"/>
    <move joint="Waist" angle="0" kp="100" kd="5"/>
    <move joint="Left_Hip_Pitch" angle="-5.7296" kp="350" kd="7.5"/>
    <move joint="Left_Hip_Roll" angle="0" kp="350" kd="7.5"/>
    <move joint="Left_Hip_Yaw" angle="0" kp="180" kd="3"/>
    <move joint="Left_Knee_Pitch" angle="11.4592" kp="350" kd="5.5"/>
    <move joint="Left_Ankle_Pitch" angle="-5.7296" kp="450" kd="0.5"/>
    <move joint="Left_Ankle_Roll" angle="0" kp="450" kd="0.5"/>
    <move joint="Right_Hip_Pitch" angle="-5.7296" kp="350" kd="7.5"/>
    <move joint="Right_Hip_Roll" angle="0" kp="350" kd="7.5"/>
    <move joint="Right_Hip_Yaw" angle="0" kp="180" kd="3"/>
    <move joint="Right_Knee_Pitch" angle="11.4592" kp="350" kd="5.5"/>
    <move joint="Right_Ankle_Pitch" angle="-5.7296" kp="450" kd="0.5"/>
    <move joint="Right_Ankle_Roll" angle="0" kp="450" kd="0.5"/>
  </slot>
</behavior>
