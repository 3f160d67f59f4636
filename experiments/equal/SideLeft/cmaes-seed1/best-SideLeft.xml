<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: cmaes on ./configs/experiments/sideleft.toml (seed 1), iteration 27 candidate 2, score -1002.2513200874733 (lower is better), side speed (m/s) 0.27834160242380684
-->
<!DOCTYPE behavior [
  <!ENTITY period "0.1776375908081348">
]>
<behavior name="SideLeft" type="CPGBehavior">
  <patterns>
    &lleg1;: -15 &period; 1.570796327 -10;
    &rleg1;: -15 &period; 1.570796327 -10;
    &lleg2;: -16.166199529457543 &period; 1.5935482615557115 0;
    &rleg2;: 16.166199529457543 &period; 1.7015803990803233 0;
    &lleg3;: 4.387227059055651 &period; 0.23248931364591335 28.44;
    &rleg3;: -4.387227059055651 &period; 0.22634040183743168 28.44;
    &lleg4;: -17.376960183901133 &period; 0.06874267218664779 -46.33;
    &rleg4;: 17.376960183901133 &period; 0.011764892108353915 -46.33;
    &lleg5;: 12.119464236556832 &period; 0.0207205644599389 31;
    &rleg5;: -12.119464236556832 &period; -0.2691428255559622 31;
    &lleg6;: 9.185134131611653 &period; 1.5695063269722136 0;
    &rleg6;: -9.185134131611653 &period; 1.6789149339894418 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
