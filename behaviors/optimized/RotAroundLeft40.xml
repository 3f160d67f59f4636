<?xml version="1.0" encoding="UTF-8"?>
<!--
skillopt behaviors/optimized/RotAroundLeft40.xml: the best validated result of the chapter-6 campaign
(docs/experiments.md), copied from experiments/equal/RotAroundLeft40/ga-seed3/best-RotAroundLeft40.xml.
Validated on 100 fresh seeds with noise on (seeds 2^40 .. 2^40+99, none used in training):
end 0.087 +- 0.040 m from the quarter circle's end (original, adjusted: 0.154 m), heading error 9.6 deg, no fall in 100 of 100 validation seeds.
Selection: the best mean validated measure (shortest time, highest speed, smallest error) among
the campaign's runs with at least 95 of 100 successes (SideLeft: with 100 of 100, no falls).
Reproduce the check: skillopt validate behaviors/optimized/RotAroundLeft40.xml --scenario rotate-left-40
-->
<!--
Optimized by skillopt: ga on ./configs/experiments/rotate40.toml (seed 3), iteration 26 candidate 0, score -8475.19687209515 (lower is better), rotation (deg) 93.72491741917212
-->
<!DOCTYPE behavior [
  <!ENTITY amp4 "21.6">
  <!ENTITY period "0.04">
]>
<behavior name="RotAroundLeft40" type="CPGBehavior">
  <patterns>
    &lleg1;: -&amp4; &period; 1.570796327 0;
    &rleg1;: -&amp4; &period; 1.570796327 0;
    &lleg2;: -26.662586407639253 &period; 1.5773972701518193 0;
    &rleg2;: 10.085527219329933 &period; 1.5825562890597418 0;
    &lleg3;: -5.768995160294992 &period; 0.0665225082476493 28.44;
    &rleg3;: -12.739779005051126 &period; 0.010375588876933572 28.44;
    &lleg4;: -14.4 &period; 0.12825396937610128 -46.33;
    &rleg4;: 14.4 &period; 0 -46.33;
    &lleg5;: 7.2 &period; 0.1392687559355975 31;
    &rleg5;: -7.2 &period; -0.17311769272471314 31;
    &lleg6;: 13.885824481336464 &period; 1.570796327 0;
    &rleg6;: -18 &period; 1.3496980493620423 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
