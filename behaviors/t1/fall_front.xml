<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by hand for skillopt (session 4): angles from the T1's joint ranges (robots/t1/t1.json), checked on skillopt's T1 world to land on the front (crates/trial/tests/t1.rs; docs/t1.md). -->
<behavior robot="T1" name="FallFront" description="Falls on the front from the prepare stand: ankles toes-up and hips forward tip the body forwards, then it lies with straight legs and the arms at its sides (the start of getup-front; with noise every angle moves by up to 3 deg).">
  <slot name="lean" delta="0.4" kp="300" kd="6">
    <move joint="Left_Hip_Pitch" angle="-35"/>
    <move joint="Right_Hip_Pitch" angle="-35"/>
    <move joint="Left_Knee_Pitch" angle="0"/>
    <move joint="Right_Knee_Pitch" angle="0"/>
    <move joint="Left_Ankle_Pitch" angle="-28"/>
    <move joint="Right_Ankle_Pitch" angle="-28"/>
  </slot>
  <slot name="fall" delta="0.8" kp="300" kd="6">
    <move joint="Left_Hip_Pitch" angle="-35"/>
    <move joint="Right_Hip_Pitch" angle="-35"/>
  </slot>
  <slot name="lie" delta="0.5" kp="100" kd="3">
    <move joint="Left_Hip_Pitch" angle="0"/>
    <move joint="Right_Hip_Pitch" angle="0"/>
    <move joint="Left_Ankle_Pitch" angle="0"/>
    <move joint="Right_Ankle_Pitch" angle="0"/>
    <move joint="Left_Shoulder_Pitch" angle="0" kp="40" kd="1"/>
    <move joint="Right_Shoulder_Pitch" angle="0" kp="40" kd="1"/>
  </slot>
</behavior>
