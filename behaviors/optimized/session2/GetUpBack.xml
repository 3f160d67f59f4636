<?xml version="1.0" encoding="UTF-8"?>
<!--
(Session 12: moved to behaviors/optimized/session2/; optimized on rapier's settings, the default
up to session 11: play and validate it with --physics rapier. docs/experiments.md,
"Re-validation on the default of session 12", has its figures on the new default.)
skillopt behaviors/optimized/GetUpBack.xml: the best validated result of the chapter-6 campaign
(docs/experiments.md), copied from experiments/equal/GetUpBack/pso-seed3/best-GetUpBack.xml.
Validated on 100 fresh seeds with noise on (seeds 2^40 .. 2^40+99, none used in training):
time 2.06 s (original 2.40 s), no fall in 98 of 100 validation seeds.
Selection: the best mean validated measure (shortest time, highest speed, smallest error) among
the campaign's runs with at least 95 of 100 successes (SideLeft: with 100 of 100, no falls).
Reproduce the check: skillopt validate behaviors/optimized/session2/GetUpBack.xml --physics rapier --scenario getup-back
-->
<!--
Optimized by skillopt: pso on ./configs/experiments/getupback.toml (seed 3), iteration 5 candidate 19, score -979.3999999999997 (lower is better), time to get up (s) 2.0599999999999996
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
  <slot name="1" delta="0.9390778566152801">
    <move id="6" angle="98.1935872406359" />
    <move id="7" angle="98.1935872406359" />
    <move id="8" angle="-0.04419610575844135" />
    <move id="9" angle="-0.04419610575844135" />
    <move id="10" angle="30.290826025184273" />
    <move id="11" angle="30.290826025184273" />
    <move id="14" angle="-119.99999997747156" />
    <move id="15" angle="-119.99999997747156" />
  </slot>
  <slot name="2" delta="0.02306619633464478">
    <move id="2" angle="-88.16467861269221" />
    <move id="3" angle="-88.16467861269221" />
    <move id="14" angle="91.56459619778734" />
    <move id="15" angle="91.56459619778734" />
  </slot>
  <slot name="3" delta="0">
    <move id="6" angle="100.0000000003249" />
    <move id="7" angle="100.0000000003249" />
    <move id="8" angle="-118.9305304266313" />
    <move id="9" angle="-118.9305304266313" />
    <move id="10" angle="45.70138264725442" />
    <move id="11" angle="45.70138264725442" />
    <move id="14" angle="83.3781952384082" />
    <move id="15" angle="83.3781952384082" />
  </slot>
  <slot name="4" delta="0.04803549629488144">
    <move id="2" angle="-58.06053697060714" />
    <move id="3" angle="-58.06053697060714" />
    <move id="4" angle="43.715900241451806" />
    <move id="5" angle="-43.715900241451806" />
    <move id="8" angle="-117.36723657294152" />
    <move id="9" angle="-117.36723657294152" />
    <move id="12" angle="-43.82562807397489" />
    <move id="13" angle="43.82562807397489" />
    <move id="14" angle="49.1365685919662" />
    <move id="15" angle="49.1365685919662" />
  </slot>
  <slot name="5" delta="0.12608642539831966">
    <move id="2" angle="-90.00000001175157" />
    <move id="3" angle="-90.00000001175157" />
    <move id="8" angle="-99.6321206602814" />
    <move id="9" angle="-99.6321206602814" />
    <move id="10" angle="-44.683806617393174" />
    <move id="11" angle="-44.683806617393174" />
    <move id="12" angle="-25.14736759341944" />
    <move id="13" angle="27.5510487157771" />
  </slot>
  <slot name="6" delta="0.029915893756506252">
    <move id="14" angle="18.877944134134193" />
    <move id="15" angle="18.877944134134193" />
  </slot>
  <slot name="7" delta="0.18889190570800116">
    <move id="2" angle="-60.850566930432045" />
    <move id="3" angle="-60.850566930432045" />
    <move id="8" angle="-120.17369922756558" />
    <move id="9" angle="-120.17369922756558" />
    <move id="10" angle="46.44051212481684" />
    <move id="11" angle="46.44051212481684" />
  </slot>
  <slot name="8" delta="0.18543319734550281">
    <move id="2" angle="-55.60250128942719" />
    <move id="3" angle="-55.60250128942719" />
    <move id="4" angle="43.479191036675225" />
    <move id="5" angle="-43.479191036675225" />
    <move id="6" angle="98.318328666397" />
    <move id="7" angle="98.318328666397" />
    <move id="8" angle="-117.04765232429858" />
    <move id="9" angle="-117.04765232429858" />
    <move id="10" angle="43.155988326504215" />
    <move id="11" angle="43.155988326504215" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="-0.5974734372561632" />
    <move id="15" angle="-0.5974734372561632" />
  </slot>
  <slot name="9" delta="0.15269057434518274">
    <move id="2" angle="-57.93238498254325" />
    <move id="3" angle="-57.93238498254325" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="99.856607290694" />
    <move id="7" angle="99.856607290694" />
    <move id="8" angle="-120.6626308310278" />
    <move id="9" angle="-120.6626308310278" />
    <move id="10" angle="38.50193727863172" />
    <move id="11" angle="38.50193727863172" />
    <move id="12" angle="-44.09915388826038" />
    <move id="13" angle="44.09915388826038" />
    <move id="14" angle="-0.10375773276210465" />
    <move id="15" angle="-0.10375773276210465" />
  </slot>
  <slot name="10" delta="0.25877346840392007">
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
