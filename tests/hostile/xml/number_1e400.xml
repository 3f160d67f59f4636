<behavior name="n" type="SlotBehavior">
  <slot delta="0.1">
    <move id="2" angle="1e400"/>
  </slot>
</behavior>
