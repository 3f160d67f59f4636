<behavior name="n" type="StepBehavior">
  <step wait="NaN">
    <move id="2" angle="1"/>
  </step>
</behavior>
