<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on ./configs/experiments/getupback.toml (seed 1), iteration 7 candidate 13, score -975 (lower is better), time to get up (s) 2.5
-->
<behavior name="GetUpBack" type="ExpediteSlotBehavior">
  <slot name="0" delta="0.5">
    <move id="2" angle="0" />
    <move id="3" angle="0" />
    <move id="4" angle="0" />
    <move id="5" angle="0" />
    <move id="6" angle="0" />
    <move id="7" angle="0" />
    <move id="8" angle="0" />
    <move id="9" angle="0" />
    <move id="10" angle="0" />
    <move id="13" angle="0" />
    <move id="14" angle="-90" />
    <move id="15" angle="-90" />
  </slot>
  <slot name="1" delta="0.9000106617999846">
    <move id="6" angle="97.05942134201128" />
    <move id="7" angle="97.05942134201128" />
    <move id="8" angle="-3.2168227909058142" />
    <move id="9" angle="-3.2168227909058142" />
    <move id="10" angle="26.64773113533465" />
    <move id="11" angle="26.64773113533465" />
    <move id="14" angle="-116.5680536238108" />
    <move id="15" angle="-116.5680536238108" />
  </slot>
  <slot name="2" delta="0.07274453162129689">
    <move id="2" angle="-86.47080100497534" />
    <move id="3" angle="-86.47080100497534" />
    <move id="14" angle="88.37172310792403" />
    <move id="15" angle="88.37172310792403" />
  </slot>
  <slot name="3" delta="0">
    <move id="6" angle="98.67411664952036" />
    <move id="7" angle="98.67411664952036" />
    <move id="8" angle="-118.0598652474268" />
    <move id="9" angle="-118.0598652474268" />
    <move id="10" angle="42.999641104736725" />
    <move id="11" angle="42.999641104736725" />
    <move id="14" angle="79.4007464916721" />
    <move id="15" angle="79.4007464916721" />
  </slot>
  <slot name="4" delta="0">
    <move id="2" angle="-61.26777984301359" />
    <move id="3" angle="-61.26777984301359" />
    <move id="4" angle="40.48458961628059" />
    <move id="5" angle="-40.48458961628059" />
    <move id="8" angle="-118.62052025931983" />
    <move id="9" angle="-118.62052025931983" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="50.57834544547962" />
    <move id="15" angle="50.57834544547962" />
  </slot>
  <slot name="5" delta="0.584415652313084">
    <move id="2" angle="-88.85375033213553" />
    <move id="3" angle="-88.85375033213553" />
    <move id="8" angle="-101.02377408616115" />
    <move id="9" angle="-101.02377408616115" />
    <move id="10" angle="-38.801322321742404" />
    <move id="11" angle="-38.801322321742404" />
    <move id="12" angle="-24.907973756394657" />
    <move id="13" angle="29.372289883713886" />
  </slot>
  <slot name="6" delta="0">
    <move id="14" angle="14.729349243752688" />
    <move id="15" angle="14.729349243752688" />
  </slot>
  <slot name="7" delta="0">
    <move id="2" angle="-61.32064794884838" />
    <move id="3" angle="-61.32064794884838" />
    <move id="8" angle="-121.61708630409082" />
    <move id="9" angle="-121.61708630409082" />
    <move id="10" angle="42.969169802430024" />
    <move id="11" angle="42.969169802430024" />
  </slot>
  <slot name="8" delta="0.16974878191327317">
    <move id="2" angle="-59.33428614747661" />
    <move id="3" angle="-59.33428614747661" />
    <move id="4" angle="37.26606582066162" />
    <move id="5" angle="-37.26606582066162" />
    <move id="6" angle="97.76262456169242" />
    <move id="7" angle="97.76262456169242" />
    <move id="8" angle="-121.31346671628722" />
    <move id="9" angle="-121.31346671628722" />
    <move id="10" angle="41.448021899183615" />
    <move id="11" angle="41.448021899183615" />
    <move id="12" angle="-40.43520411682975" />
    <move id="13" angle="40.43520411682975" />
    <move id="14" angle="1.036940459601742" />
    <move id="15" angle="1.036940459601742" />
  </slot>
  <slot name="9" delta="0.5352787618075073">
    <move id="2" angle="-60.84982478538253" />
    <move id="3" angle="-60.84982478538253" />
    <move id="4" angle="43.52010837425883" />
    <move id="5" angle="-43.52010837425883" />
    <move id="6" angle="97.37715760246694" />
    <move id="7" angle="97.37715760246694" />
    <move id="8" angle="-120.01300173530099" />
    <move id="9" angle="-120.01300173530099" />
    <move id="10" angle="40.99493862287128" />
    <move id="11" angle="40.99493862287128" />
    <move id="12" angle="-43.74977097175298" />
    <move id="13" angle="43.74977097175298" />
    <move id="14" angle="3.501767373790706" />
    <move id="15" angle="3.501767373790706" />
  </slot>
  <slot name="10" delta="0.14652037658907247">
    <move id="2" angle="0" />
    <move id="3" angle="0" />
    <move id="4" angle="0" />
    <move id="5" angle="0" />
    <move id="6" angle="28.44" />
    <move id="7" angle="28.44" />
    <move id="8" angle="-46.33" />
    <move id="9" angle="-46.33" />
    <move id="10" angle="31" />
    <move id="11" angle="31" />
    <move id="12" angle="0" />
    <move id="13" angle="0" />
    <move id="14" angle="-90" />
    <move id="15" angle="-90" />
    <move id="16" angle="0" />
    <move id="17" angle="0" />
    <move id="18" angle="0" />
    <move id="19" angle="0" />
    <move id="20" angle="0" />
    <move id="21" angle="0" />
  </slot>
</behavior>
