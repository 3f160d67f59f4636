<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on ./configs/experiments/getupfront.toml (seed 3), iteration 10 candidate 6, score -990.6000000000001 (lower is better), time to get up (s) 0.9400000000000002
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
  <slot name="1" delta="0.12906509056571594">
    <move id="6" angle="97.01020039214534" />
    <move id="7" angle="97.01020039214534" />
    <move id="8" angle="-127.50643415817413" />
    <move id="9" angle="-127.50643415817413" />
    <move id="10" angle="72.41932018611006" />
    <move id="11" angle="72.41932018611006" />
    <move id="14" angle="49.819860374721195" />
    <move id="15" angle="49.819860374721195" />
  </slot>
  <slot name="2" delta="0.08438166772270574">
    <move id="2" angle="-54.19994014862139" />
    <move id="3" angle="-54.19994014862139" />
    <move id="4" angle="44.48988098638435" />
    <move id="5" angle="-44.48988098638435" />
    <move id="8" angle="-130.00000002334068" />
    <move id="9" angle="-130.00000002334068" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="53.59262030707283" />
    <move id="15" angle="53.59262030707283" />
  </slot>
  <slot name="3" delta="0.02943151323400057">
    <move id="2" angle="-88.34688385683214" />
    <move id="3" angle="-88.34688385683214" />
    <move id="8" angle="-95.26978317950531" />
    <move id="9" angle="-95.26978317950531" />
    <move id="10" angle="-44.797145597378126" />
    <move id="11" angle="-44.797145597378126" />
    <move id="12" angle="-26.68952573893526" />
    <move id="13" angle="26.68952573893526" />
  </slot>
  <slot name="4" delta="0">
    <move id="14" angle="-1.6787828971849614" />
    <move id="15" angle="-1.6787828971849614" />
  </slot>
  <slot name="5" delta="0">
    <move id="2" angle="-55.2614292576872" />
    <move id="3" angle="-55.2614292576872" />
    <move id="8" angle="-121.14741140807303" />
    <move id="9" angle="-121.14741140807303" />
    <move id="10" angle="44.27267930639092" />
    <move id="11" angle="44.27267930639092" />
  </slot>
  <slot name="6" delta="0.2641538801459845">
    <move id="2" angle="-57.59182985031507" />
    <move id="3" angle="-57.59182985031507" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="6" angle="95.91661152273346" />
    <move id="7" angle="95.91661152273346" />
    <move id="8" angle="-123.33297319357203" />
    <move id="9" angle="-123.33297319357203" />
    <move id="10" angle="46.54055041994399" />
    <move id="11" angle="46.54055041994399" />
    <move id="12" angle="-40.68765788354404" />
    <move id="13" angle="40.68765788354404" />
    <move id="14" angle="-1.40028871533251" />
    <move id="15" angle="-1.40028871533251" />
  </slot>
  <slot name="7" delta="0">
    <move id="2" angle="-60" />
    <move id="3" angle="-60" />
    <move id="4" angle="44.010652308158924" />
    <move id="5" angle="-44.010652308158924" />
    <move id="6" angle="96.82477290405853" />
    <move id="7" angle="96.82477290405853" />
    <move id="8" angle="-125.7728887473837" />
    <move id="9" angle="-125.7728887473837" />
    <move id="10" angle="47.72719686499657" />
    <move id="11" angle="47.72719686499657" />
    <move id="12" angle="-42.39759736763123" />
    <move id="13" angle="42.39759736763123" />
    <move id="14" angle="-1.9322578710514158" />
    <move id="15" angle="-1.9322578710514158" />
  </slot>
  <slot name="8" delta="0.07232559261234604">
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
