<?xml version="1.0" encoding="UTF-8"?>
<!--
skillopt behaviors/optimized/SideLeft.xml: the best validated result of the chapter-6 campaign
(docs/experiments.md), copied from experiments/equal/SideLeft/pso-seed2/best-SideLeft.xml.
Validated on 100 fresh seeds with noise on (seeds 2^40 .. 2^40+99, none used in training):
0.196 +- 0.012 m/s to the left (original 0.085), |dx| 0.168 m, no fall in 100 of 100 validation seeds.
Selection: the best mean validated measure (shortest time, highest speed, smallest error) among
the campaign's runs with at least 95 of 100 successes (SideLeft: with 100 of 100, no falls).
Reproduce the check: skillopt validate behaviors/optimized/SideLeft.xml --scenario side-left
-->
<!--
Optimized by skillopt: pso on ./configs/experiments/sideleft.toml (seed 2), iteration 18 candidate 5, score -1001.312535743534 (lower is better), side speed (m/s) 0.197585695264947
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.2595435579916116">
]>
<behavior name="SideLeft" type="CPGBehavior">
  <patterns>
    &lleg1;: -15 &period; 1.570796327 -10;
    &rleg1;: -15 &period; 1.570796327 -10;
    &lleg2;: -11.227194034194097 &period; 1.5990446155611377 0;
    &rleg2;: 11.227194034194097 &period; 1.5819280909476188 0;
    &lleg3;: 8.865370688242901 &period; 0.021775120938993274 28.44;
    &rleg3;: -8.865370688242901 &period; -0.005866812230485338 28.44;
    &lleg4;: -34.100335460512994 &period; 0.019024660986394677 -46.33;
    &rleg4;: 34.100335460512994 &period; 0.0494486570824434 -46.33;
    &lleg5;: 13.437842460399562 &period; -0.0236819482241015 31;
    &rleg5;: -13.437842460399562 &period; 0.027378203672073408 31;
    &lleg6;: 9.369898557394109 &period; 1.5653256196999425 0;
    &rleg6;: -9.369898557394109 &period; 1.4893829366180684 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
