<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: pso on ./configs/experiments/getupback.toml (seed 2), iteration 5 candidate 8, score -978.6000000000003 (lower is better), time to get up (s) 2.14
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
  <slot name="1" delta="0.863276983294904">
    <move id="6" angle="99.85483419420369" />
    <move id="7" angle="99.85483419420369" />
    <move id="8" angle="0.9113104782305379" />
    <move id="9" angle="0.9113104782305379" />
    <move id="10" angle="29.446304461472636" />
    <move id="11" angle="29.446304461472636" />
    <move id="14" angle="-114.35095153555359" />
    <move id="15" angle="-114.35095153555359" />
  </slot>
  <slot name="2" delta="0.2600950669385242">
    <move id="2" angle="-90.00000001175157" />
    <move id="3" angle="-90.00000001175157" />
    <move id="14" angle="89.48405188726827" />
    <move id="15" angle="89.48405188726827" />
  </slot>
  <slot name="3" delta="0.12414046740942393">
    <move id="6" angle="98.22523735755907" />
    <move id="7" angle="98.22523735755907" />
    <move id="8" angle="-119.09048865848452" />
    <move id="9" angle="-119.09048865848452" />
    <move id="10" angle="46.038070683856745" />
    <move id="11" angle="46.038070683856745" />
    <move id="14" angle="76.46272028613352" />
    <move id="15" angle="76.46272028613352" />
  </slot>
  <slot name="4" delta="0.09560973508161838">
    <move id="2" angle="-63.28025542591535" />
    <move id="3" angle="-63.28025542591535" />
    <move id="4" angle="45" />
    <move id="5" angle="-45" />
    <move id="8" angle="-120.01858919842277" />
    <move id="9" angle="-120.01858919842277" />
    <move id="12" angle="-45" />
    <move id="13" angle="45" />
    <move id="14" angle="46.629658085047986" />
    <move id="15" angle="46.629658085047986" />
  </slot>
  <slot name="5" delta="0.05707143513106616">
    <move id="2" angle="-89.91945676361512" />
    <move id="3" angle="-89.91945676361512" />
    <move id="8" angle="-96.60267181724254" />
    <move id="9" angle="-96.60267181724254" />
    <move id="10" angle="-45" />
    <move id="11" angle="-45" />
    <move id="12" angle="-27.23878297634846" />
    <move id="13" angle="24.205268620536597" />
  </slot>
  <slot name="6" delta="0">
    <move id="14" angle="19.618086713319453" />
    <move id="15" angle="19.618086713319453" />
  </slot>
  <slot name="7" delta="0.019835762714124575">
    <move id="2" angle="-58.21719493738676" />
    <move id="3" angle="-58.21719493738676" />
    <move id="8" angle="-119.18357143363872" />
    <move id="9" angle="-119.18357143363872" />
    <move id="10" angle="42.372652868673846" />
    <move id="11" angle="42.372652868673846" />
  </slot>
  <slot name="8" delta="0.11999475812051">
    <move id="2" angle="-59.57276737160497" />
    <move id="3" angle="-59.57276737160497" />
    <move id="4" angle="44.38697240555777" />
    <move id="5" angle="-44.38697240555777" />
    <move id="6" angle="100.0000000003249" />
    <move id="7" angle="100.0000000003249" />
    <move id="8" angle="-118.94319746764239" />
    <move id="9" angle="-118.94319746764239" />
    <move id="10" angle="46.67496993518283" />
    <move id="11" angle="46.67496993518283" />
    <move id="12" angle="-43.99256958461627" />
    <move id="13" angle="43.99256958461627" />
    <move id="14" angle="-1.579892507634814" />
    <move id="15" angle="-1.579892507634814" />
  </slot>
  <slot name="9" delta="0.1335576690671394">
    <move id="2" angle="-59.52742425094276" />
    <move id="3" angle="-59.52742425094276" />
    <move id="4" angle="44.78637854984527" />
    <move id="5" angle="-44.78637854984527" />
    <move id="6" angle="98.28539336078892" />
    <move id="7" angle="98.28539336078892" />
    <move id="8" angle="-119.98064086869658" />
    <move id="9" angle="-119.98064086869658" />
    <move id="10" angle="40.489390968632414" />
    <move id="11" angle="40.489390968632414" />
    <move id="12" angle="-44.65377933690801" />
    <move id="13" angle="44.65377933690801" />
    <move id="14" angle="0.9518823390846642" />
    <move id="15" angle="0.9518823390846642" />
  </slot>
  <slot name="10" delta="0.36285947226542603">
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
