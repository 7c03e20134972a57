<?xml version="1.0" encoding="UTF-8"?>
<!-- Two-way roads: <arm>_in towards the junction, <arm>_out away from it. -->
<edges>
    <edge id="w_in"  from="W" to="C" type="major"/>
    <edge id="w_out" from="C" to="W" type="major"/>
    <edge id="e_in"  from="E" to="C" type="major"/>
    <edge id="e_out" from="C" to="E" type="major"/>
    <edge id="s_in"  from="S" to="C" type="minor"/>
    <edge id="s_out" from="C" to="S" type="minor"/>
    <edge id="n_in"  from="N" to="C" type="minor"/>
    <edge id="n_out" from="C" to="N" type="minor"/>
</edges>
