<?xml version="1.0" encoding="ISO-8859-1"?>
<behavior name="n" type="SlotBehavior">
  <slot delta="0.1">
    <move id="2" angle="1ÿ0"/>
  </slot>
</behavior>
