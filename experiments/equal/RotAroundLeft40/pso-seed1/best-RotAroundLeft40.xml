<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: pso on ./configs/experiments/rotate40.toml (seed 1), iteration 16 candidate 2, score -8519.601211871499 (lower is better), rotation (deg) 94.40749899871818
-->
<!DOCTYPE behavior [
  <!ENTITY amp4 "21.6">
  <!ENTITY period "0.21379728831599315">
]>
<behavior name="RotAroundLeft40" type="CPGBehavior">
  <patterns>
    &lleg1;: -&amp4; &period; 1.570796327 0;
    &rleg1;: -&amp4; &period; 1.570796327 0;
    &lleg2;: -18.497770367167117 &period; 1.5627074268174344 0;
    &rleg2;: 18.61448771760126 &period; 1.5645145336102602 0;
    &lleg3;: 7.24422284465934 &period; 0.010529305775209245 28.44;
    &rleg3;: -8.998915123116818 &period; 0.046995615182310664 28.44;
    &lleg4;: -13.73302473622844 &period; -0.010793052067233065 -46.33;
    &rleg4;: 14.22391554413084 &period; 0.01807553422143757 -46.33;
    &lleg5;: 6.815417760447777 &period; -0.03641687685573129 31;
    &rleg5;: -6.401853233283955 &period; 0.009664266781310708 31;
    &lleg6;: 17.47499337150787 &period; 1.5750913693200057 0;
    &rleg6;: -18.41267528204334 &period; 1.5501899726567376 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
