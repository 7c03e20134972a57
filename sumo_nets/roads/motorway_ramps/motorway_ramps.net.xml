<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T06:51:50.774608+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="motorway_ramps.nod.xml"/>
        <edge-files value="motorway_ramps.edg.xml"/>
        <connection-files value="motorway_ramps.con.xml"/>
        <type-files value="motorway_ramps.typ.xml"/>
    </input>

    <output>
        <output-file value="motorway_ramps.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,-143.99,4300.00,0.00" origBoundary="0.00,-143.99,4300.00,0.00" projParameter="!"/>

    <type id="motorway" priority="10" numLanes="3" speed="33.33" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1" width="3.50"/>
    <type id="motorway_link" priority="5" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1" width="3.50"/>

    <edge id=":acc_end_0" function="internal">
        <lane id=":acc_end_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.00" width="3.50" shape="1476.00,-8.75 1484.00,-8.75"/>
        <lane id=":acc_end_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.00" width="3.50" shape="1476.00,-5.25 1484.00,-5.25"/>
        <lane id=":acc_end_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.00" width="3.50" shape="1476.00,-1.75 1484.00,-1.75"/>
    </edge>
    <edge id=":dec_0" function="internal">
        <lane id=":dec_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.00" width="3.50" shape="2296.00,-8.75 2304.00,-8.75"/>
        <lane id=":dec_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.00" width="3.50" shape="2296.00,-5.25 2304.00,-5.25"/>
        <lane id=":dec_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.00" width="3.50" shape="2296.00,-1.75 2304.00,-1.75"/>
    </edge>
    <edge id=":diverge_0" function="internal">
        <lane id=":diverge_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="3.00" width="3.50" shape="2548.50,-12.25 2551.50,-12.25"/>
    </edge>
    <edge id=":diverge_1" function="internal">
        <lane id=":diverge_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.00" width="3.50" shape="2548.50,-8.75 2551.50,-8.75"/>
        <lane id=":diverge_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.00" width="3.50" shape="2548.50,-5.25 2551.50,-5.25"/>
        <lane id=":diverge_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.00" width="3.50" shape="2548.50,-1.75 2551.50,-1.75"/>
    </edge>
    <edge id=":drop_0" function="internal">
        <lane id=":drop_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.00" width="3.50" shape="3296.00,-8.75 3304.00,-8.75"/>
        <lane id=":drop_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.00" width="3.50" shape="3296.00,-5.25 3304.00,-5.25"/>
    </edge>
    <edge id=":merge_0" function="internal">
        <lane id=":merge_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.00" width="3.50" shape="1198.50,-8.75 1201.50,-8.75"/>
        <lane id=":merge_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.00" width="3.50" shape="1198.50,-5.25 1201.50,-5.25"/>
        <lane id=":merge_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3.00" width="3.50" shape="1198.50,-1.75 1201.50,-1.75"/>
    </edge>
    <edge id=":merge_3" function="internal">
        <lane id=":merge_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="3.00" width="3.50" shape="1198.50,-12.25 1201.50,-12.25"/>
    </edge>

    <edge id="m0" from="start" to="merge" priority="10" type="motorway">
        <lane id="m0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1198.50" width="3.50" shape="0.00,-8.75 1198.50,-8.75"/>
        <lane id="m0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1198.50" width="3.50" shape="0.00,-5.25 1198.50,-5.25"/>
        <lane id="m0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1198.50" width="3.50" shape="0.00,-1.75 1198.50,-1.75"/>
    </edge>
    <edge id="m1" from="merge" to="acc_end" priority="10" type="motorway">
        <lane id="m1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="274.50" width="3.50" acceleration="1" shape="1201.50,-12.25 1476.00,-12.25"/>
        <lane id="m1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="274.50" width="3.50" shape="1201.50,-8.75 1476.00,-8.75"/>
        <lane id="m1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="274.50" width="3.50" shape="1201.50,-5.25 1476.00,-5.25"/>
        <lane id="m1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="274.50" width="3.50" shape="1201.50,-1.75 1476.00,-1.75"/>
    </edge>
    <edge id="m2" from="acc_end" to="dec" priority="10" type="motorway">
        <lane id="m2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="812.00" width="3.50" shape="1484.00,-8.75 2296.00,-8.75"/>
        <lane id="m2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="812.00" width="3.50" shape="1484.00,-5.25 2296.00,-5.25"/>
        <lane id="m2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="812.00" width="3.50" shape="1484.00,-1.75 2296.00,-1.75"/>
    </edge>
    <edge id="m3" from="dec" to="diverge" priority="10" type="motorway">
        <lane id="m3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="244.50" width="3.50" shape="2304.00,-12.25 2548.50,-12.25"/>
        <lane id="m3_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="244.50" width="3.50" shape="2304.00,-8.75 2548.50,-8.75"/>
        <lane id="m3_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="244.50" width="3.50" shape="2304.00,-5.25 2548.50,-5.25"/>
        <lane id="m3_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="244.50" width="3.50" shape="2304.00,-1.75 2548.50,-1.75"/>
    </edge>
    <edge id="m4" from="diverge" to="drop" priority="10" type="motorway">
        <lane id="m4_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="744.50" width="3.50" shape="2551.50,-8.75 3296.00,-8.75"/>
        <lane id="m4_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="744.50" width="3.50" shape="2551.50,-5.25 3296.00,-5.25"/>
        <lane id="m4_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="744.50" width="3.50" shape="2551.50,-1.75 3296.00,-1.75"/>
    </edge>
    <edge id="m5" from="drop" to="end" priority="10" type="motorway" shape="3300.00,-3.50 4300.00,-3.50">
        <lane id="m5_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="996.00" width="3.50" shape="3304.00,-8.75 4300.00,-8.75"/>
        <lane id="m5_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="996.00" width="3.50" shape="3304.00,-5.25 4300.00,-5.25"/>
    </edge>
    <edge id="ramp_in" from="ramp_in_start" to="merge" priority="5" type="motorway_link" shape="815.25,-103.03 1003.19,-34.62 1012.61,-31.33 1022.10,-28.27 1031.66,-25.45 1041.30,-22.87 1050.99,-20.53 1060.74,-18.43 1070.54,-16.58 1080.38,-14.97 1090.26,-13.60 1100.17,-12.49 1110.11,-11.62 1120.06,-11.00 1130.03,-10.62 1140.00,-10.50 1200.00,-10.50">
        <lane id="ramp_in_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="397.52" width="3.50" shape="815.85,-104.67 1003.78,-36.27 1013.17,-32.99 1022.62,-29.94 1032.13,-27.13 1041.73,-24.57 1051.38,-22.24 1061.09,-20.15 1070.84,-18.30 1080.64,-16.70 1090.48,-15.34 1100.34,-14.23 1110.24,-13.37 1120.15,-12.75 1130.07,-12.37 1140.01,-12.25 1198.50,-12.25"/>
    </edge>
    <edge id="ramp_out" from="diverge" to="ramp_out_end" priority="5" type="motorway_link" shape="2550.00,-10.50 2590.00,-10.50 2599.35,-10.67 2608.68,-11.20 2617.99,-12.07 2627.26,-13.29 2636.48,-14.86 2645.63,-16.77 2654.70,-19.02 2663.69,-21.61 2672.57,-24.53 2681.34,-27.78 2689.97,-31.36 2698.47,-35.26 2706.82,-39.47 2715.00,-43.99 2888.21,-143.99">
        <lane id="ramp_out_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="368.48" width="3.50" shape="2551.50,-12.25 2589.98,-12.25 2599.28,-12.42 2608.55,-12.95 2617.79,-13.81 2627.00,-15.02 2636.15,-16.58 2645.24,-18.48 2654.25,-20.71 2663.17,-23.28 2671.99,-26.18 2680.70,-29.41 2689.27,-32.96 2697.71,-36.84 2706.00,-41.02 2714.14,-45.51 2887.34,-145.51"/>
    </edge>

    <junction id="acc_end" type="priority" x="1480.00" y="0.00" incLanes="m1_0 m1_1 m1_2 m1_3" intLanes=":acc_end_0_0 :acc_end_0_1 :acc_end_0_2" shape="1484.00,0.00 1484.00,-10.50 1480.96,-11.41 1479.04,-13.09 1477.81,-13.74 1476.00,-14.00 1476.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="dec" type="priority" x="2300.00" y="0.00" incLanes="m2_0 m2_1 m2_2" intLanes=":dec_0_0 :dec_0_1 :dec_0_2" shape="2304.00,0.00 2304.00,-14.00 2300.96,-13.09 2299.04,-11.41 2297.81,-10.76 2296.00,-10.50 2296.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="diverge" type="priority" x="2550.00" y="0.00" incLanes="m3_0 m3_1 m3_2 m3_3" intLanes=":diverge_0_0 :diverge_1_0 :diverge_1_1 :diverge_1_2" shape="2551.50,0.00 2551.50,-14.00 2548.50,-14.00 2548.50,0.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="drop" type="priority" x="3300.00" y="0.00" incLanes="m4_0 m4_1 m4_2" intLanes=":drop_0_0 :drop_0_1" shape="3304.00,-3.50 3304.00,-10.50 3296.00,-10.50 3296.00,0.00 3299.04,-0.91 3300.96,-2.59 3302.19,-3.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="end" type="dead_end" x="4300.00" y="-3.50" incLanes="m5_0 m5_1" intLanes="" shape="4300.00,-10.50 4300.00,-3.50"/>
    <junction id="merge" type="priority" x="1200.00" y="0.00" incLanes="m0_0 m0_1 m0_2 ramp_in_0" intLanes=":merge_0_0 :merge_0_1 :merge_0_2 :merge_3_0" shape="1201.50,0.00 1201.50,-14.00 1198.50,-14.00 1198.50,0.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="ramp_in_start" type="dead_end" x="815.25" y="-103.03" incLanes="" intLanes="" shape="815.25,-103.03 816.45,-106.32"/>
    <junction id="ramp_out_end" type="dead_end" x="2888.21" y="-143.99" incLanes="ramp_out_0" intLanes="" shape="2886.46,-147.02 2888.21,-143.99"/>
    <junction id="start" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-10.50"/>

    <connection from="m0" to="m1" fromLane="0" toLane="1" via=":merge_0_0" dir="s" state="M"/>
    <connection from="m0" to="m1" fromLane="1" toLane="2" via=":merge_0_1" dir="s" state="M"/>
    <connection from="m0" to="m1" fromLane="2" toLane="3" via=":merge_0_2" dir="s" state="M"/>
    <connection from="m1" to="m2" fromLane="1" toLane="0" via=":acc_end_0_0" dir="s" state="M"/>
    <connection from="m1" to="m2" fromLane="2" toLane="1" via=":acc_end_0_1" dir="s" state="M"/>
    <connection from="m1" to="m2" fromLane="3" toLane="2" via=":acc_end_0_2" dir="s" state="M"/>
    <connection from="m2" to="m3" fromLane="0" toLane="1" via=":dec_0_0" dir="s" state="M"/>
    <connection from="m2" to="m3" fromLane="1" toLane="2" via=":dec_0_1" dir="s" state="M"/>
    <connection from="m2" to="m3" fromLane="2" toLane="3" via=":dec_0_2" dir="s" state="M"/>
    <connection from="m3" to="ramp_out" fromLane="0" toLane="0" via=":diverge_0_0" dir="s" state="M"/>
    <connection from="m3" to="m4" fromLane="1" toLane="0" via=":diverge_1_0" dir="s" state="M"/>
    <connection from="m3" to="m4" fromLane="2" toLane="1" via=":diverge_1_1" dir="s" state="M"/>
    <connection from="m3" to="m4" fromLane="3" toLane="2" via=":diverge_1_2" dir="s" state="M"/>
    <connection from="m4" to="m5" fromLane="0" toLane="0" via=":drop_0_0" dir="s" state="M"/>
    <connection from="m4" to="m5" fromLane="1" toLane="1" via=":drop_0_1" dir="s" state="M"/>
    <connection from="ramp_in" to="m1" fromLane="0" toLane="0" via=":merge_3_0" dir="s" state="M"/>

    <connection from=":acc_end_0" to="m2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":acc_end_0" to="m2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":acc_end_0" to="m2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":dec_0" to="m3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":dec_0" to="m3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":dec_0" to="m3" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":diverge_0" to="ramp_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":diverge_1" to="m4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":diverge_1" to="m4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":diverge_1" to="m4" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":drop_0" to="m5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":drop_0" to="m5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":merge_0" to="m1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":merge_0" to="m1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":merge_0" to="m1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":merge_3" to="m1" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
