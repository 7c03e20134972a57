<?xml version="1.0" encoding="UTF-8"?>
<!-- Each arm is a two-way road: <arm>_in towards the junction, <arm>_out away from it (the edge line is the road's centre). -->
<edges>
    <edge id="w_in"  from="W" to="C" type="arterial"/>
    <edge id="w_out" from="C" to="W" type="arterial"/>
    <edge id="e_in"  from="E" to="C" type="arterial"/>
    <edge id="e_out" from="C" to="E" type="arterial"/>
    <edge id="s_in"  from="S" to="C" type="arterial"/>
    <edge id="s_out" from="C" to="S" type="arterial"/>
    <edge id="n_in"  from="N" to="C" type="arterial"/>
    <edge id="n_out" from="C" to="N" type="arterial"/>
</edges>
