<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T06:54:55.500252+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="priority_junction.nod.xml"/>
        <edge-files value="priority_junction.edg.xml"/>
        <type-files value="priority_junction.typ.xml"/>
    </input>

    <output>
        <output-file value="priority_junction.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-400.00,-250.00,400.00,250.00" origBoundary="-400.00,-250.00,400.00,250.00" projParameter="!"/>

    <type id="major" priority="10" numLanes="1" speed="19.44" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" width="3.50"/>
    <type id="minor" priority="4" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" width="3.25"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.56" length="9.17" width="3.50" shape="-1.62,7.50 -1.98,4.98 -3.03,3.19 -4.79,2.11 -7.25,1.75"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="15.00" width="3.25" shape="-1.62,7.50 -1.62,-7.50"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="7.91" length="13.84" width="3.50" shape="-1.62,7.50 -0.84,4.25 1.21,1.27 4.06,-0.91 7.25,-1.75"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.58" length="9.17" width="3.25" shape="7.25,1.75 4.79,2.11 3.03,3.19 1.98,4.98 1.62,7.50"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="19.44" length="14.50" width="3.50" shape="7.25,1.75 -7.25,1.75"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="7.94" length="4.32" width="3.25" shape="7.25,1.75 4.06,0.91 3.25,0.28"/>
    </edge>
    <edge id=":C_12" function="internal">
        <lane id=":C_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="7.94" length="9.52" width="3.25" shape="3.25,0.28 1.21,-1.27 -0.84,-4.25 -1.62,-7.50"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.56" length="9.17" width="3.50" shape="1.62,-7.50 1.98,-4.98 3.03,-3.19 4.79,-2.11 7.25,-1.75"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="15.00" width="3.25" shape="1.62,-7.50 1.62,7.50"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="7.91" length="13.84" width="3.50" shape="1.62,-7.50 0.84,-4.25 -1.21,-1.27 -4.06,0.91 -7.25,1.75"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.58" length="9.17" width="3.25" shape="-7.25,-1.75 -4.79,-2.11 -3.03,-3.19 -1.98,-4.98 -1.62,-7.50"/>
    </edge>
    <edge id=":C_10" function="internal">
        <lane id=":C_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="19.44" length="14.50" width="3.50" shape="-7.25,-1.75 7.25,-1.75"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="7.94" length="4.32" width="3.25" shape="-7.25,-1.75 -4.06,-0.91 -3.25,-0.28"/>
    </edge>
    <edge id=":C_13" function="internal">
        <lane id=":C_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="7.94" length="9.52" width="3.25" shape="-3.25,-0.28 -1.21,1.27 0.84,4.25 1.62,7.50"/>
    </edge>

    <edge id="e_in" from="E" to="C" priority="10" type="major">
        <lane id="e_in_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="19.44" length="392.75" width="3.50" shape="400.00,1.75 7.25,1.75"/>
    </edge>
    <edge id="e_out" from="C" to="E" priority="10" type="major">
        <lane id="e_out_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="19.44" length="392.75" width="3.50" shape="7.25,-1.75 400.00,-1.75"/>
    </edge>
    <edge id="n_in" from="N" to="C" priority="4" type="minor">
        <lane id="n_in_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="242.50" width="3.25" shape="-1.62,250.00 -1.62,7.50"/>
    </edge>
    <edge id="n_out" from="C" to="N" priority="4" type="minor">
        <lane id="n_out_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="242.50" width="3.25" shape="1.62,7.50 1.62,250.00"/>
    </edge>
    <edge id="s_in" from="S" to="C" priority="4" type="minor">
        <lane id="s_in_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="242.50" width="3.25" shape="1.62,-250.00 1.62,-7.50"/>
    </edge>
    <edge id="s_out" from="C" to="S" priority="4" type="minor">
        <lane id="s_out_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="242.50" width="3.25" shape="-1.62,-7.50 -1.62,-250.00"/>
    </edge>
    <edge id="w_in" from="W" to="C" priority="10" type="major">
        <lane id="w_in_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="19.44" length="392.75" width="3.50" shape="-400.00,-1.75 -7.25,-1.75"/>
    </edge>
    <edge id="w_out" from="C" to="W" priority="10" type="major">
        <lane id="w_out_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="19.44" length="392.75" width="3.50" shape="-7.25,1.75 -400.00,1.75"/>
    </edge>

    <junction id="C" type="priority" x="0.00" y="0.00" incLanes="n_in_0 e_in_0 s_in_0 w_in_0" intLanes=":C_0_0 :C_1_0 :C_2_0 :C_3_0 :C_4_0 :C_12_0 :C_6_0 :C_7_0 :C_8_0 :C_9_0 :C_10_0 :C_13_0" shape="-3.25,7.50 3.25,7.50 3.69,5.28 4.25,4.50 5.03,3.94 6.03,3.61 7.25,3.50 7.25,-3.50 5.03,-3.94 4.25,-4.50 3.69,-5.28 3.36,-6.28 3.25,-7.50 -3.25,-7.50 -3.69,-5.28 -4.25,-4.50 -5.03,-3.94 -6.03,-3.61 -7.25,-3.50 -7.25,3.50 -5.03,3.94 -4.25,4.50 -3.69,5.28 -3.36,6.28">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="E" type="dead_end" x="400.00" y="0.00" incLanes="e_out_0" intLanes="" shape="400.00,0.00 400.00,-3.50 400.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="250.00" incLanes="n_out_0" intLanes="" shape="0.00,250.00 3.25,250.00 0.00,250.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-250.00" incLanes="s_out_0" intLanes="" shape="0.00,-250.00 -3.25,-250.00 0.00,-250.00"/>
    <junction id="W" type="dead_end" x="-400.00" y="0.00" incLanes="w_out_0" intLanes="" shape="-400.00,0.00 -400.00,3.50 -400.00,0.00"/>

    <junction id=":C_12_0" type="internal" x="3.25" y="0.28" incLanes=":C_5_0 w_in_0" intLanes=":C_1_0 :C_2_0 :C_7_0 :C_8_0 :C_9_0 :C_10_0"/>
    <junction id=":C_13_0" type="internal" x="-3.25" y="-0.28" incLanes=":C_11_0 e_in_0" intLanes=":C_1_0 :C_2_0 :C_3_0 :C_4_0 :C_7_0 :C_8_0"/>

    <connection from="e_in" to="n_out" fromLane="0" toLane="0" via=":C_3_0" dir="r" state="M"/>
    <connection from="e_in" to="w_out" fromLane="0" toLane="0" via=":C_4_0" dir="s" state="M"/>
    <connection from="e_in" to="s_out" fromLane="0" toLane="0" via=":C_5_0" dir="l" state="m"/>
    <connection from="n_in" to="w_out" fromLane="0" toLane="0" via=":C_0_0" dir="r" state="m"/>
    <connection from="n_in" to="s_out" fromLane="0" toLane="0" via=":C_1_0" dir="s" state="m"/>
    <connection from="n_in" to="e_out" fromLane="0" toLane="0" via=":C_2_0" dir="l" state="m"/>
    <connection from="s_in" to="e_out" fromLane="0" toLane="0" via=":C_6_0" dir="r" state="m"/>
    <connection from="s_in" to="n_out" fromLane="0" toLane="0" via=":C_7_0" dir="s" state="m"/>
    <connection from="s_in" to="w_out" fromLane="0" toLane="0" via=":C_8_0" dir="l" state="m"/>
    <connection from="w_in" to="s_out" fromLane="0" toLane="0" via=":C_9_0" dir="r" state="M"/>
    <connection from="w_in" to="e_out" fromLane="0" toLane="0" via=":C_10_0" dir="s" state="M"/>
    <connection from="w_in" to="n_out" fromLane="0" toLane="0" via=":C_11_0" dir="l" state="m"/>

    <connection from=":C_0" to="w_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_1" to="s_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_2" to="e_out" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_3" to="n_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_4" to="w_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_5" to="s_out" fromLane="0" toLane="0" via=":C_12_0" dir="l" state="m"/>
    <connection from=":C_12" to="s_out" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_6" to="e_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_7" to="n_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_8" to="w_out" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_9" to="s_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_10" to="e_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_11" to="n_out" fromLane="0" toLane="0" via=":C_13_0" dir="l" state="m"/>
    <connection from=":C_13" to="n_out" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
