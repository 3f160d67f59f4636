<behavior name="n" type="SlotBehavior">
  <slot delta="0.1">
    <move id="12345678901234567890" angle="1"/>
  </slot>
</behavior>
