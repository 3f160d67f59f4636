<behavior name="n" type="SlotBehavior">
  <slot delta="-0">
    <move id="2" angle="-0"/>
  </slot>
</behavior>
