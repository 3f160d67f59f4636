<?xml version="1.0" encoding="UTF-8"?>
<!--
Optimized by skillopt: sa on ./configs/experiments/rotate40.toml (seed 1), iteration 16 candidate 2, score -8605.959255489637 (lower is better), rotation (deg) 95.29860546156566
-->
<!DOCTYPE behavior [
  <!ENTITY amp4 "21.6">
  <!ENTITY period "0.25">
]>
<behavior name="RotAroundLeft40" type="CPGBehavior">
  <patterns>
    &lleg1;: -&amp4; &period; 1.570796327 0;
    &rleg1;: -&amp4; &period; 1.570796327 0;
    &lleg2;: -18 &period; 1.570796327 0;
    &rleg2;: 18 &period; 1.570796327 0;
    &lleg3;: 7.2 &period; 0.04791254261349022 28.44;
    &rleg3;: -8.573136677531869 &period; 0 28.44;
    &lleg4;: -14.4 &period; 0.0134755365560702 -46.33;
    &rleg4;: 18.804516979311707 &period; 0 -46.33;
    &lleg5;: 7.2 &period; 0 31;
    &rleg5;: -7.2 &period; 0 31;
    &lleg6;: 15.198126426125253 &period; 1.6371030572198921 0;
    &rleg6;: -18 &period; 1.6862731028117295 0;
    &larm1;: 0 &period; 0 -90;
    &rarm1;: 0 &period; 0 -90;
  </patterns>
  <delta>&period;</delta>
</behavior>
