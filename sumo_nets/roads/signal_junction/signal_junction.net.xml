<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T06:54:27.625501+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="signal_junction.nod.xml"/>
        <edge-files value="signal_junction.edg.xml"/>
        <tllogic-files value="signal_junction.tll.xml"/>
        <type-files value="signal_junction.typ.xml"/>
    </input>

    <output>
        <output-file value="signal_junction.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-300.00,-300.00,300.00,300.00" origBoundary="-300.00,-300.00,300.00,300.00" projParameter="!"/>

    <type id="arterial" priority="8" numLanes="2" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" width="3.25"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.53" length="9.07" width="3.25" shape="-4.88,10.50 -5.23,8.04 -6.28,6.28 -8.04,5.23 -10.50,4.88"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="21.00" width="3.25" shape="-4.88,10.50 -4.88,-10.50"/>
        <lane id=":C_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="21.00" width="3.25" shape="-1.62,10.50 -1.62,-10.50"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.31" length="5.18" width="3.25" shape="-1.62,10.50 -0.89,5.37"/>
    </edge>
    <edge id=":C_16" function="internal">
        <lane id=":C_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.31" length="14.37" width="3.25" shape="-0.89,5.37 -0.87,5.20 1.41,1.41 5.20,-0.87 10.50,-1.62"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.53" length="9.07" width="3.25" shape="10.50,4.88 8.04,5.23 6.28,6.28 5.23,8.04 4.88,10.50"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="21.00" width="3.25" shape="10.50,4.88 -10.50,4.88"/>
        <lane id=":C_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="21.00" width="3.25" shape="10.50,1.62 -10.50,1.62"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.31" length="5.18" width="3.25" shape="10.50,1.62 5.37,0.89"/>
    </edge>
    <edge id=":C_17" function="internal">
        <lane id=":C_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.31" length="14.37" width="3.25" shape="5.37,0.89 5.20,0.87 1.41,-1.41 -0.87,-5.20 -1.62,-10.50"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.53" length="9.07" width="3.25" shape="4.88,-10.50 5.23,-8.04 6.28,-6.28 8.04,-5.23 10.50,-4.88"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="21.00" width="3.25" shape="4.88,-10.50 4.88,10.50"/>
        <lane id=":C_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="21.00" width="3.25" shape="1.62,-10.50 1.62,10.50"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.31" length="5.18" width="3.25" shape="1.62,-10.50 0.89,-5.37"/>
    </edge>
    <edge id=":C_18" function="internal">
        <lane id=":C_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.31" length="14.37" width="3.25" shape="0.89,-5.37 0.87,-5.20 -1.41,-1.41 -5.20,0.87 -10.50,1.62"/>
    </edge>
    <edge id=":C_12" function="internal">
        <lane id=":C_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.53" length="9.07" width="3.25" shape="-10.50,-4.88 -8.04,-5.23 -6.28,-6.28 -5.23,-8.04 -4.88,-10.50"/>
    </edge>
    <edge id=":C_13" function="internal">
        <lane id=":C_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="21.00" width="3.25" shape="-10.50,-4.88 10.50,-4.88"/>
        <lane id=":C_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="21.00" width="3.25" shape="-10.50,-1.62 10.50,-1.62"/>
    </edge>
    <edge id=":C_15" function="internal">
        <lane id=":C_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.31" length="5.18" width="3.25" shape="-10.50,-1.62 -5.37,-0.89"/>
    </edge>
    <edge id=":C_19" function="internal">
        <lane id=":C_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.31" length="14.37" width="3.25" shape="-5.37,-0.89 -5.20,-0.87 -1.41,1.41 0.87,5.20 1.62,10.50"/>
    </edge>

    <edge id="e_in" from="E" to="C" priority="8" type="arterial">
        <lane id="e_in_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="289.50" width="3.25" shape="300.00,4.88 10.50,4.88"/>
        <lane id="e_in_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="289.50" width="3.25" shape="300.00,1.62 10.50,1.62"/>
    </edge>
    <edge id="e_out" from="C" to="E" priority="8" type="arterial">
        <lane id="e_out_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="289.50" width="3.25" shape="10.50,-4.88 300.00,-4.88"/>
        <lane id="e_out_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="289.50" width="3.25" shape="10.50,-1.62 300.00,-1.62"/>
    </edge>
    <edge id="n_in" from="N" to="C" priority="8" type="arterial">
        <lane id="n_in_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="289.50" width="3.25" shape="-4.88,300.00 -4.88,10.50"/>
        <lane id="n_in_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="289.50" width="3.25" shape="-1.62,300.00 -1.62,10.50"/>
    </edge>
    <edge id="n_out" from="C" to="N" priority="8" type="arterial">
        <lane id="n_out_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="289.50" width="3.25" shape="4.88,10.50 4.88,300.00"/>
        <lane id="n_out_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="289.50" width="3.25" shape="1.62,10.50 1.62,300.00"/>
    </edge>
    <edge id="s_in" from="S" to="C" priority="8" type="arterial">
        <lane id="s_in_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="289.50" width="3.25" shape="4.88,-300.00 4.88,-10.50"/>
        <lane id="s_in_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="289.50" width="3.25" shape="1.62,-300.00 1.62,-10.50"/>
    </edge>
    <edge id="s_out" from="C" to="S" priority="8" type="arterial">
        <lane id="s_out_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="289.50" width="3.25" shape="-4.88,-10.50 -4.88,-300.00"/>
        <lane id="s_out_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="289.50" width="3.25" shape="-1.62,-10.50 -1.62,-300.00"/>
    </edge>
    <edge id="w_in" from="W" to="C" priority="8" type="arterial">
        <lane id="w_in_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="289.50" width="3.25" shape="-300.00,-4.88 -10.50,-4.88"/>
        <lane id="w_in_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="289.50" width="3.25" shape="-300.00,-1.62 -10.50,-1.62"/>
    </edge>
    <edge id="w_out" from="C" to="W" priority="8" type="arterial">
        <lane id="w_out_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="289.50" width="3.25" shape="-10.50,4.88 -300.00,4.88"/>
        <lane id="w_out_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="289.50" width="3.25" shape="-10.50,1.62 -300.00,1.62"/>
    </edge>

    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr" name="NS green"/>
        <phase duration="4"  state="yyyyrrrryyyyrrrr" name="NS yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg" name="EW green"/>
        <phase duration="4"  state="rrrryyyyrrrryyyy" name="EW yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>

    <junction id="C" type="traffic_light" x="0.00" y="0.00" incLanes="n_in_0 n_in_1 e_in_0 e_in_1 s_in_0 s_in_1 w_in_0 w_in_1" intLanes=":C_0_0 :C_1_0 :C_1_1 :C_16_0 :C_4_0 :C_5_0 :C_5_1 :C_17_0 :C_8_0 :C_9_0 :C_9_1 :C_18_0 :C_12_0 :C_13_0 :C_13_1 :C_19_0" shape="-6.50,10.50 6.50,10.50 6.94,8.28 7.50,7.50 8.28,6.94 9.28,6.61 10.50,6.50 10.50,-6.50 8.28,-6.94 7.50,-7.50 6.94,-8.28 6.61,-9.28 6.50,-10.50 -6.50,-10.50 -6.94,-8.28 -7.50,-7.50 -8.28,-6.94 -9.28,-6.61 -10.50,-6.50 -10.50,6.50 -8.28,6.94 -7.50,7.50 -6.94,8.28 -6.61,9.28">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="E" type="dead_end" x="300.00" y="0.00" incLanes="e_out_0 e_out_1" intLanes="" shape="300.00,0.00 300.00,-6.50 300.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="300.00" incLanes="n_out_0 n_out_1" intLanes="" shape="0.00,300.00 6.50,300.00 0.00,300.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-300.00" incLanes="s_out_0 s_out_1" intLanes="" shape="0.00,-300.00 -6.50,-300.00 0.00,-300.00"/>
    <junction id="W" type="dead_end" x="-300.00" y="0.00" incLanes="w_out_0 w_out_1" intLanes="" shape="-300.00,0.00 -300.00,6.50 -300.00,0.00"/>

    <junction id=":C_16_0" type="internal" x="-0.89" y="5.37" incLanes=":C_3_0 s_in_0 s_in_1" intLanes=":C_5_0 :C_5_1 :C_7_0 :C_8_0 :C_9_0 :C_9_1 :C_13_0 :C_13_1 :C_15_0"/>
    <junction id=":C_17_0" type="internal" x="5.37" y="0.89" incLanes=":C_7_0 w_in_0 w_in_1" intLanes=":C_1_0 :C_1_1 :C_3_0 :C_9_0 :C_9_1 :C_11_0 :C_12_0 :C_13_0 :C_13_1"/>
    <junction id=":C_18_0" type="internal" x="0.89" y="-5.37" incLanes=":C_11_0 n_in_0 n_in_1" intLanes=":C_0_0 :C_1_0 :C_1_1 :C_5_0 :C_5_1 :C_7_0 :C_13_0 :C_13_1 :C_15_0"/>
    <junction id=":C_19_0" type="internal" x="-5.37" y="-0.89" incLanes=":C_15_0 e_in_0 e_in_1" intLanes=":C_1_0 :C_1_1 :C_3_0 :C_4_0 :C_5_0 :C_5_1 :C_9_0 :C_9_1 :C_11_0"/>

    <connection from="e_in" to="n_out" fromLane="0" toLane="0" via=":C_4_0" tl="C" linkIndex="4" dir="r" state="o"/>
    <connection from="e_in" to="w_out" fromLane="0" toLane="0" via=":C_5_0" tl="C" linkIndex="5" dir="s" state="o"/>
    <connection from="e_in" to="w_out" fromLane="1" toLane="1" via=":C_5_1" tl="C" linkIndex="6" dir="s" state="o"/>
    <connection from="e_in" to="s_out" fromLane="1" toLane="1" via=":C_7_0" tl="C" linkIndex="7" dir="l" state="o"/>
    <connection from="n_in" to="w_out" fromLane="0" toLane="0" via=":C_0_0" tl="C" linkIndex="0" dir="r" state="O"/>
    <connection from="n_in" to="s_out" fromLane="0" toLane="0" via=":C_1_0" tl="C" linkIndex="1" dir="s" state="O"/>
    <connection from="n_in" to="s_out" fromLane="1" toLane="1" via=":C_1_1" tl="C" linkIndex="2" dir="s" state="O"/>
    <connection from="n_in" to="e_out" fromLane="1" toLane="1" via=":C_3_0" tl="C" linkIndex="3" dir="l" state="o"/>
    <connection from="s_in" to="e_out" fromLane="0" toLane="0" via=":C_8_0" tl="C" linkIndex="8" dir="r" state="O"/>
    <connection from="s_in" to="n_out" fromLane="0" toLane="0" via=":C_9_0" tl="C" linkIndex="9" dir="s" state="O"/>
    <connection from="s_in" to="n_out" fromLane="1" toLane="1" via=":C_9_1" tl="C" linkIndex="10" dir="s" state="O"/>
    <connection from="s_in" to="w_out" fromLane="1" toLane="1" via=":C_11_0" tl="C" linkIndex="11" dir="l" state="o"/>
    <connection from="w_in" to="s_out" fromLane="0" toLane="0" via=":C_12_0" tl="C" linkIndex="12" dir="r" state="o"/>
    <connection from="w_in" to="e_out" fromLane="0" toLane="0" via=":C_13_0" tl="C" linkIndex="13" dir="s" state="o"/>
    <connection from="w_in" to="e_out" fromLane="1" toLane="1" via=":C_13_1" tl="C" linkIndex="14" dir="s" state="o"/>
    <connection from="w_in" to="n_out" fromLane="1" toLane="1" via=":C_15_0" tl="C" linkIndex="15" dir="l" state="o"/>

    <connection from=":C_0" to="w_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_1" to="s_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_1" to="s_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_3" to="e_out" fromLane="0" toLane="1" via=":C_16_0" dir="l" state="m"/>
    <connection from=":C_16" to="e_out" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_4" to="n_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_5" to="w_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_5" to="w_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_7" to="s_out" fromLane="0" toLane="1" via=":C_17_0" dir="l" state="m"/>
    <connection from=":C_17" to="s_out" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_8" to="e_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_9" to="n_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_9" to="n_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_11" to="w_out" fromLane="0" toLane="1" via=":C_18_0" dir="l" state="m"/>
    <connection from=":C_18" to="w_out" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_12" to="s_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_13" to="e_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_13" to="e_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_15" to="n_out" fromLane="0" toLane="1" via=":C_19_0" dir="l" state="m"/>
    <connection from=":C_19" to="n_out" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
