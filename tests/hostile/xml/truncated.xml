<?xml version="1.0"?>
<behavior name="t" type="SlotBehavior">
  <slot delta="0.1">
    <move id="2" angle="10"/>
    <move id="3" ang