<?xml version="1.0" encoding="UTF-8"?>
<!--
(Session 12: moved to behaviors/optimized/session2/; optimized on rapier's settings, the default
up to session 11: play and validate it with --physics rapier. docs/experiments.md,
"Re-validation on the default of session 12", has its figures on the new default.)
skillopt behaviors/optimized/GetUpFront.xml: the best validated result of the chapter-6 campaign
(docs/experiments.md), copied from experiments/equal/GetUpFront/cmaes-seed1/best-GetUpFront.xml.
Validated on 100 fresh seeds with noise on (seeds 2^40 .. 2^40+99, none used in training):
time 0.76 s (original 2.10 s), no fall in 100 of 100 validation seeds.
Selection: the best mean validated measure (shortest time, highest speed, smallest error) among
the campaign's runs with at least 95 of 100 successes (SideLeft: with 100 of 100, no falls).
Reproduce the check: skillopt validate behaviors/optimized/session2/GetUpFront.xml --physics rapier --scenario getup-front
-->
<!--
Optimized by skillopt: cmaes on ./configs/experiments/getupfront.toml (seed 1), iteration 12 candidate 4, score -992.3999999999999 (lower is better), time to get up (s) 0.7599999999999999
-->
<behavior name="GetUpFront" type="SlotBehavior">
  <slot name="0" delta="0.3">
    <move id="6" angle="0" />
    <move id="7" angle="0" />
    <move id="8" angle="0" />
    <move id="9" angle="0" />
    <move id="10" angle="0" />
    <move id="11" angle="0" />
    <move id="14" angle="50" />
    <move id="15" angle="50" />
    <move id="20" angle="0" />
    <move id="21" angle="0" />
  </slot>
  <slot name="1" delta="0">
    <move id="6" angle="93.04182393943915" />
    <move id="7" angle="93.04182393943915" />
    <move id="8" angle="-130.00000002334068" />
    <move id="9" angle="-130.00000002334068" />
    <move id="10" angle="74.8781941164415" />
    <move id="11" angle="74.8781941164415" />
    <move id="14" angle="51.61912118674295" />
    <move id="15" angle="51.61912118674295" />
  </slot>
  <slot name="2" delta="0.02128989025671383">
    <move id="2" angle="-65.49902806322572" />
    <move id="3" angle="-65.49902806322572" />
    <move id="4" angle="44.015646712902814" />
    <move id="5" angle="-44.015646712902814" />
    <move id="8" angle="-127.40796385278134" />
    <move id="9" angle="-127.40796385278134" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="55.68707428118935" />
    <move id="15" angle="55.68707428118935" />
  </slot>
  <slot name="3" delta="0">
    <move id="2" angle="-86.47065075954858" />
    <move id="3" angle="-86.47065075954858" />
    <move id="8" angle="-106.3213252808421" />
    <move id="9" angle="-106.3213252808421" />
    <move id="10" angle="-45" />
    <move id="11" angle="-45" />
    <move id="12" angle="-26.58322574710558" />
    <move id="13" angle="26.58322574710558" />
  </slot>
  <slot name="4" delta="0">
    <move id="14" angle="5.904517731644709" />
    <move id="15" angle="5.904517731644709" />
  </slot>
  <slot name="5" delta="0">
    <move id="2" angle="-54.93263340105392" />
    <move id="3" angle="-54.93263340105392" />
    <move id="8" angle="-117.81103759335295" />
    <move id="9" angle="-117.81103759335295" />
    <move id="10" angle="47.44744546865552" />
    <move id="11" angle="47.44744546865552" />
  </slot>
  <slot name="6" delta="0.14544075127865558">
    <move id="2" angle="-61.94880058262537" />
    <move id="3" angle="-61.94880058262537" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="97.18993058432153" />
    <move id="7" angle="97.18993058432153" />
    <move id="8" angle="-114.7991022684936" />
    <move id="9" angle="-114.7991022684936" />
    <move id="10" angle="42.48883588623364" />
    <move id="11" angle="42.48883588623364" />
    <move id="12" angle="-42.01454560122376" />
    <move id="13" angle="42.01454560122376" />
    <move id="14" angle="1.9941561255688012" />
    <move id="15" angle="1.9941561255688012" />
  </slot>
  <slot name="7" delta="0.19252110328348496">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="42.787253945813575" />
    <move id="5" angle="-42.787253945813575" />
    <move id="6" angle="100.0000000003249" />
    <move id="7" angle="100.0000000003249" />
    <move id="8" angle="-126.66055294344528" />
    <move id="9" angle="-126.66055294344528" />
    <move id="10" angle="45.28339928893807" />
    <move id="11" angle="45.28339928893807" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="-1.8403098915793734" />
    <move id="15" angle="-1.8403098915793734" />
  </slot>
  <slot name="8" delta="0.04645398164141823">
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
