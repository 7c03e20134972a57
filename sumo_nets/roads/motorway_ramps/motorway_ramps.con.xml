<?xml version="1.0" encoding="UTF-8"?>
<!-- Every connection is given: the acceleration lane m1_0 and the dropped left lane m4_2 have none (they end);
     the deceleration lane m3_0 has none coming in (it opens on the right: reached by a lane change). -->
<connections>
    <connection from="m0" to="m1" fromLane="0" toLane="1"/>
    <connection from="m0" to="m1" fromLane="1" toLane="2"/>
    <connection from="m0" to="m1" fromLane="2" toLane="3"/>
    <connection from="ramp_in" to="m1" fromLane="0" toLane="0"/>
    <connection from="m1" to="m2" fromLane="1" toLane="0"/>
    <connection from="m1" to="m2" fromLane="2" toLane="1"/>
    <connection from="m1" to="m2" fromLane="3" toLane="2"/>
    <connection from="m2" to="m3" fromLane="0" toLane="1"/>
    <connection from="m2" to="m3" fromLane="1" toLane="2"/>
    <connection from="m2" to="m3" fromLane="2" toLane="3"/>
    <connection from="m3" to="ramp_out" fromLane="0" toLane="0"/>
    <connection from="m3" to="m4" fromLane="1" toLane="0"/>
    <connection from="m3" to="m4" fromLane="2" toLane="1"/>
    <connection from="m3" to="m4" fromLane="3" toLane="2"/>
    <connection from="m4" to="m5" fromLane="0" toLane="0"/>
    <connection from="m4" to="m5" fromLane="1" toLane="1"/>
</connections>
