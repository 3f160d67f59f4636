<behavior name="loop" type="ParamBehavior" index_a="0" index_b="0" directory="."/>
