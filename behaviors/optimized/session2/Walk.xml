<?xml version="1.0" encoding="UTF-8"?>
<!--
(Session 12: moved to behaviors/optimized/session2/; optimized on rapier's settings, the default
up to session 11: play and validate it with --physics rapier. docs/experiments.md,
"Re-validation on the default of session 12", has its figures on the new default.)
skillopt behaviors/optimized/Walk.xml: the forward walk that does not fall. Three quarters of the
way from the hand-designed behaviors/walk/Walk.xml to the CMA-ES result
behaviors/optimized/WalkFast.xml (every amplitude, phase, offset and the period: walk + 0.75 x
(fast - walk)): the fast one falls in 8 of 100 fresh seeds, every fall while stopping (in the
second after its CPG has ramped down); the factor was picked on seeds 2^40 .. 2^40+99 (0.6, 0.75:
100/100; 0.7: 98; 0.8: 99; 0.9: 77) and checked on seeds 2^41 .. 2^41+99.
skillopt, walk scenario (4 s, 0.5 s ramps), 100 fresh seeds 2^41 .. 2^41+99: 0.628 m/s forward,
no fall in 100 of 100 (docs/experiments.md, "Forward walk").
Reproduce: skillopt validate behaviors/optimized/Walk.xml --scenario walk --seed-base 2199023255552
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.3236">
]>
<behavior name="Walk" type="CPGBehavior">
  <patterns>
    &lleg1;: 0.00 &period; 0.0000 0.00;
    &rleg1;: 0.00 &period; 0.0000 0.00;
    &lleg2;: -2.67 &period; -0.8000 1.71;
    &rleg2;: -2.67 &period; -0.8000 -0.25;
    &lleg3;: 29.75 &period; -0.6747 33.26;
    &rleg3;: -29.75 &period; -0.6747 31.70;
    &lleg4;: -32.91 &period; 0.0000 -51.89;
    &rleg4;: 32.91 &period; 0.0000 -45.81;
    &lleg5;: 19.20 &period; 0.6747 33.03;
    &rleg5;: -19.20 &period; 0.6747 28.10;
    &lleg6;: 2.03 &period; -0.8000 0.68;
    &rleg6;: 2.03 &period; -0.8000 1.28;
    &larm1;: -0.68 &period; 0.0000 -90.00;
    &rarm1;: 0.68 &period; 0.0000 -90.00;
  </patterns>
  <delta>&period;</delta>
</behavior>
