<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T06:57:53.983458+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="kinked_edge.nod.xml"/>
        <edge-files value="kinked_edge.edg.xml"/>
        <type-files value="kinked_edge.typ.xml"/>
    </input>

    <output>
        <output-file value="kinked_edge.net.xml"/>
    </output>

    <processing>
        <geometry.remove value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.join value="false"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,2000.20,120.10" origBoundary="0.00,0.00,2000.20,120.00" projParameter="!"/>

    <type id="road" priority="8" numLanes="2" speed="27.78" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" width="3.50"/>

    <edge id=":k_b_0" function="internal">
        <lane id=":k_b_0_0" index="0" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="0.17" width="3.50" shape="1000.00,-5.25 1000.26,-5.24"/>
        <lane id=":k_b_0_1" index="1" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="0.17" width="3.50" shape="1000.00,-1.75 1000.09,-1.75"/>
    </edge>
    <edge id=":k_c_0" function="internal">
        <lane id=":k_c_0_0" index="0" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="0.10" width="3.50" shape="1000.46,-5.23 1000.42,-5.24"/>
        <lane id=":k_c_0_1" index="1" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="0.10" width="3.50" shape="1000.29,-1.74 1000.42,-1.74"/>
    </edge>
    <edge id=":s_b_0" function="internal">
        <lane id=":s_b_0_0" index="0" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="5.79" length="2.74" width="3.50" shape="1000.00,114.75 1000.73,114.72 1001.42,114.71 1002.05,114.82 1002.62,115.19"/>
        <lane id=":s_b_0_1" index="1" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="0.60" width="3.50" shape="1000.00,118.25 1000.14,117.67"/>
    </edge>
    <edge id=":s_c_0" function="internal">
        <lane id=":s_c_0_0" index="0" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="0.60" width="3.50" shape="1002.76,115.33 1002.90,114.75"/>
        <lane id=":s_c_0_1" index="1" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="5.79" length="2.74" width="3.50" shape="1000.28,117.81 1000.85,118.18 1001.48,118.29 1002.17,118.28 1002.90,118.25"/>
    </edge>
    <edge id=":z_b_0" function="internal">
        <lane id=":z_b_0_0" index="0" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="0.10" width="3.50" shape="1000.00,54.75 999.98,54.75"/>
        <lane id=":z_b_0_1" index="1" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="0.10" width="3.50" shape="1000.00,58.25 999.98,58.25"/>
    </edge>
    <edge id=":z_c_0" function="internal">
        <lane id=":z_c_0_0" index="0" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="0.10" width="3.50" shape="1000.04,54.75 1000.02,54.75"/>
        <lane id=":z_c_0_1" index="1" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="0.10" width="3.50" shape="1000.04,58.25 1000.02,58.25"/>
    </edge>

    <edge id="k0" from="k_a" to="k_b" priority="8" type="road">
        <lane id="k0_0" index="0" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="1000.00" width="3.50" shape="0.00,-5.25 1000.00,-5.25"/>
        <lane id="k0_1" index="1" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="1000.00" width="3.50" shape="0.00,-1.75 1000.00,-1.75"/>
    </edge>
    <edge id="k1" from="k_c" to="k_d" priority="8" type="road">
        <lane id="k1_0" index="0" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="999.78" width="3.50" shape="1000.42,-5.24 2000.20,-5.24"/>
        <lane id="k1_1" index="1" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="999.78" width="3.50" shape="1000.42,-1.74 2000.20,-1.74"/>
    </edge>
    <edge id="kink" from="k_b" to="k_c" priority="8" type="road">
        <lane id="kink_0" index="0" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="0.20" width="3.50" shape="1000.26,-5.24 1000.46,-5.23"/>
        <lane id="kink_1" index="1" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="0.20" width="3.50" shape="1000.09,-1.75 1000.29,-1.74"/>
    </edge>
    <edge id="s0" from="s_a" to="s_b" priority="8" type="road">
        <lane id="s0_0" index="0" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="1000.00" width="3.50" shape="0.00,114.75 1000.00,114.75"/>
        <lane id="s0_1" index="1" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="1000.00" width="3.50" shape="0.00,118.25 1000.00,118.25"/>
    </edge>
    <edge id="s1" from="s_c" to="s_d" priority="8" type="road">
        <lane id="s1_0" index="0" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="997.10" width="3.50" shape="1002.90,114.75 2000.00,114.75"/>
        <lane id="s1_1" index="1" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="997.10" width="3.50" shape="1002.90,118.25 2000.00,118.25"/>
    </edge>
    <edge id="same" from="s_b" to="s_c" priority="8" type="road" shape="1000.00,120.00 1000.10,120.10">
        <lane id="same_0" index="0" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="0.20" width="3.50" shape="1002.62,115.19 1002.76,115.33"/>
        <lane id="same_1" index="1" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="0.20" width="3.50" shape="1000.14,117.67 1000.28,117.81"/>
    </edge>
    <edge id="z0" from="z_a" to="z_b" priority="8" type="road">
        <lane id="z0_0" index="0" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="1000.00" width="3.50" shape="0.00,54.75 1000.00,54.75"/>
        <lane id="z0_1" index="1" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="1000.00" width="3.50" shape="0.00,58.25 1000.00,58.25"/>
    </edge>
    <edge id="z1" from="z_c" to="z_d" priority="8" type="road">
        <lane id="z1_0" index="0" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="1000.00" width="3.50" shape="1000.02,54.75 2000.02,54.75"/>
        <lane id="z1_1" index="1" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="1000.00" width="3.50" shape="1000.02,58.25 2000.02,58.25"/>
    </edge>
    <edge id="zero" from="z_b" to="z_c" priority="8" type="road" shape="999.98,60.00 1000.04,60.00">
        <lane id="zero_0" index="0" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="0.10" width="3.50" shape="999.98,54.75 1000.04,54.75"/>
        <lane id="zero_1" index="1" disallow="pedestrian moped bicycle tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="27.78" length="0.10" width="3.50" shape="999.98,58.25 1000.04,58.25"/>
    </edge>

    <junction id="k_a" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-7.00"/>
    <junction id="k_b" type="priority" x="1000.00" y="0.00" incLanes="k0_0 k0_1" intLanes=":k_b_0_0 :k_b_0_1" shape="1000.05,0.00 1000.40,-6.99 999.95,-7.00 999.95,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="k_c" type="priority" x="1000.20" y="0.01" incLanes="kink_0 kink_1" intLanes=":k_c_0_0 :k_c_0_1" shape="1000.42,0.01 1000.42,-6.99 999.98,-0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="k_d" type="dead_end" x="2000.20" y="0.01" incLanes="k1_0 k1_1" intLanes="" shape="2000.20,-6.99 2000.20,0.01"/>
    <junction id="s_a" type="dead_end" x="0.00" y="120.00" incLanes="" intLanes="" shape="0.00,120.00 0.00,113.00"/>
    <junction id="s_b" type="priority" x="1000.00" y="120.00" incLanes="s0_0 s0_1" intLanes=":s_b_0_0 :s_b_0_1" shape="1000.00,120.00 1004.95,115.05 1003.42,113.68 1002.77,113.31 1002.05,113.11 1001.17,113.02 1000.00,113.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="s_c" type="priority" x="1000.00" y="120.00" incLanes="same_0 same_1" intLanes=":s_c_0_0 :s_c_0_1" shape="1002.90,120.00 1002.90,113.00 997.95,117.95">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="s_d" type="dead_end" x="2000.00" y="120.00" incLanes="s1_0 s1_1" intLanes="" shape="2000.00,113.00 2000.00,120.00"/>
    <junction id="z_a" type="dead_end" x="0.00" y="60.00" incLanes="" intLanes="" shape="0.00,60.00 0.00,53.00"/>
    <junction id="z_b" type="priority" x="1000.00" y="60.00" incLanes="z0_0 z0_1" intLanes=":z_b_0_0 :z_b_0_1" shape="999.99,60.00 999.99,53.00 999.99,60.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="z_c" type="priority" x="1000.02" y="60.00" incLanes="zero_0 zero_1" intLanes=":z_c_0_0 :z_c_0_1" shape="1000.03,60.00 1000.03,53.00 1000.03,60.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="z_d" type="dead_end" x="2000.02" y="60.00" incLanes="z1_0 z1_1" intLanes="" shape="2000.02,53.00 2000.02,60.00"/>

    <connection from="k0" to="kink" fromLane="0" toLane="0" via=":k_b_0_0" dir="s" state="M"/>
    <connection from="k0" to="kink" fromLane="1" toLane="1" via=":k_b_0_1" dir="s" state="M"/>
    <connection from="kink" to="k1" fromLane="0" toLane="0" via=":k_c_0_0" dir="s" state="M"/>
    <connection from="kink" to="k1" fromLane="1" toLane="1" via=":k_c_0_1" dir="s" state="M"/>
    <connection from="s0" to="same" fromLane="0" toLane="0" via=":s_b_0_0" dir="l" state="M"/>
    <connection from="s0" to="same" fromLane="1" toLane="1" via=":s_b_0_1" dir="l" state="M"/>
    <connection from="same" to="s1" fromLane="0" toLane="0" via=":s_c_0_0" dir="r" state="M"/>
    <connection from="same" to="s1" fromLane="1" toLane="1" via=":s_c_0_1" dir="r" state="M"/>
    <connection from="z0" to="zero" fromLane="0" toLane="0" via=":z_b_0_0" dir="s" state="M"/>
    <connection from="z0" to="zero" fromLane="1" toLane="1" via=":z_b_0_1" dir="s" state="M"/>
    <connection from="zero" to="z1" fromLane="0" toLane="0" via=":z_c_0_0" dir="s" state="M"/>
    <connection from="zero" to="z1" fromLane="1" toLane="1" via=":z_c_0_1" dir="s" state="M"/>

    <connection from=":k_b_0" to="kink" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":k_b_0" to="kink" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":k_c_0" to="k1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":k_c_0" to="k1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":s_b_0" to="same" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s_b_0" to="same" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":s_c_0" to="s1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s_c_0" to="s1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":z_b_0" to="zero" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":z_b_0" to="zero" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":z_c_0" to="z1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":z_c_0" to="z1" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
