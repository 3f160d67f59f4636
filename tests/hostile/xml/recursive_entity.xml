<!DOCTYPE behavior [
  <!ENTITY a "&b;">
  <!ENTITY b "&a;">
]>
<behavior name="r" type="SlotBehavior">
  <slot delta="&a;"/>
</behavior>
