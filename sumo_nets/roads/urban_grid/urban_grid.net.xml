<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T06:52:50.718188+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="4"/>
        <grid.length value="180"/>
        <grid.attach-length value="120"/>
    </grid_network>

    <output>
        <output-file value="urban_grid.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.lanewidth value="3.2"/>
        <default.speed value="13.89"/>
        <default.sidewalk-width value="2.0"/>
        <default.disallow value="rail rail_urban rail_electric rail_fast tram ship aircraft drone cable_car subway container"/>
        <default.junctions.type value="priority"/>
    </building_defaults>

    <tls_building>
        <tls.set value="B1,B2,C1,C2"/>
        <tls.green.time value="31"/>
        <tls.yellow.time value="4"/>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <pedestrian>
        <sidewalks.guess value="true"/>
    </pedestrian>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,780.00,780.00" origBoundary="0.00,0.00,780.00,780.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="115.20,130.40 114.85,127.95 113.80,126.20 112.05,125.15 109.60,124.80"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="115.20,130.40 115.20,109.60"/>
        <lane id=":A0_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="118.40,130.40 118.40,109.60"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="118.40,130.40 119.11,125.44"/>
    </edge>
    <edge id=":A0_16" function="internal">
        <lane id=":A0_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="119.11,125.44 119.15,125.15 121.40,121.40 125.15,119.15 130.40,118.40"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="130.40,124.80 127.95,125.15 126.20,126.20 125.15,127.95 124.80,130.40"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="130.40,124.80 109.60,124.80"/>
        <lane id=":A0_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="130.40,121.60 109.60,121.60"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="130.40,121.60 125.15,120.85 121.40,118.60 119.15,114.85 118.40,109.60"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="124.80,109.60 125.15,112.05 126.20,113.80 127.95,114.85 130.40,115.20"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="124.80,109.60 124.80,130.40"/>
        <lane id=":A0_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="121.60,109.60 121.60,130.40"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="121.60,109.60 120.89,114.56"/>
    </edge>
    <edge id=":A0_17" function="internal">
        <lane id=":A0_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="120.89,114.56 120.85,114.85 118.60,118.60 114.85,120.85 109.60,121.60"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="109.60,115.20 112.05,114.85 113.80,113.80 114.85,112.05 115.20,109.60"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="109.60,115.20 130.40,115.20"/>
        <lane id=":A0_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="109.60,118.40 130.40,118.40"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="109.60,118.40 114.85,119.15 118.60,121.40 120.85,125.15 121.60,130.40"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="115.20,310.40 114.85,307.95 113.80,306.20 112.05,305.15 109.60,304.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="115.20,310.40 115.20,289.60"/>
        <lane id=":A1_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="118.40,310.40 118.40,289.60"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="118.40,310.40 119.11,305.44"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="119.11,305.44 119.15,305.15 121.40,301.40 125.15,299.15 130.40,298.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="130.40,304.80 127.95,305.15 126.20,306.20 125.15,307.95 124.80,310.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="130.40,304.80 109.60,304.80"/>
        <lane id=":A1_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="130.40,301.60 109.60,301.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="130.40,301.60 125.15,300.85 121.40,298.60 119.15,294.85 118.40,289.60"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="124.80,289.60 125.15,292.05 126.20,293.80 127.95,294.85 130.40,295.20"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="124.80,289.60 124.80,310.40"/>
        <lane id=":A1_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="121.60,289.60 121.60,310.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="121.60,289.60 120.89,294.56"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="120.89,294.56 120.85,294.85 118.60,298.60 114.85,300.85 109.60,301.60"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="109.60,295.20 112.05,294.85 113.80,293.80 114.85,292.05 115.20,289.60"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="109.60,295.20 130.40,295.20"/>
        <lane id=":A1_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="109.60,298.40 130.40,298.40"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="109.60,298.40 114.85,299.15 118.60,301.40 120.85,305.15 121.60,310.40"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="115.20,490.40 114.85,487.95 113.80,486.20 112.05,485.15 109.60,484.80"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="115.20,490.40 115.20,469.60"/>
        <lane id=":A2_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="118.40,490.40 118.40,469.60"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="118.40,490.40 119.11,485.44"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="119.11,485.44 119.15,485.15 121.40,481.40 125.15,479.15 130.40,478.40"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="130.40,484.80 127.95,485.15 126.20,486.20 125.15,487.95 124.80,490.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="130.40,484.80 109.60,484.80"/>
        <lane id=":A2_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="130.40,481.60 109.60,481.60"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="130.40,481.60 125.15,480.85 121.40,478.60 119.15,474.85 118.40,469.60"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="124.80,469.60 125.15,472.05 126.20,473.80 127.95,474.85 130.40,475.20"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="124.80,469.60 124.80,490.40"/>
        <lane id=":A2_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="121.60,469.60 121.60,490.40"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="121.60,469.60 120.89,474.56"/>
    </edge>
    <edge id=":A2_17" function="internal">
        <lane id=":A2_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="120.89,474.56 120.85,474.85 118.60,478.60 114.85,480.85 109.60,481.60"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="109.60,475.20 112.05,474.85 113.80,473.80 114.85,472.05 115.20,469.60"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="109.60,475.20 130.40,475.20"/>
        <lane id=":A2_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="109.60,478.40 130.40,478.40"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="109.60,478.40 114.85,479.15 118.60,481.40 120.85,485.15 121.60,490.40"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="115.20,670.40 114.85,667.95 113.80,666.20 112.05,665.15 109.60,664.80"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="115.20,670.40 115.20,649.60"/>
        <lane id=":A3_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="118.40,670.40 118.40,649.60"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="118.40,670.40 119.11,665.44"/>
    </edge>
    <edge id=":A3_16" function="internal">
        <lane id=":A3_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="119.11,665.44 119.15,665.15 121.40,661.40 125.15,659.15 130.40,658.40"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="130.40,664.80 127.95,665.15 126.20,666.20 125.15,667.95 124.80,670.40"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="130.40,664.80 109.60,664.80"/>
        <lane id=":A3_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="130.40,661.60 109.60,661.60"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="130.40,661.60 125.15,660.85 121.40,658.60 119.15,654.85 118.40,649.60"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="124.80,649.60 125.15,652.05 126.20,653.80 127.95,654.85 130.40,655.20"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="124.80,649.60 124.80,670.40"/>
        <lane id=":A3_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="121.60,649.60 121.60,670.40"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="121.60,649.60 120.89,654.56"/>
    </edge>
    <edge id=":A3_17" function="internal">
        <lane id=":A3_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="120.89,654.56 120.85,654.85 118.60,658.60 114.85,660.85 109.60,661.60"/>
    </edge>
    <edge id=":A3_12" function="internal">
        <lane id=":A3_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="109.60,655.20 112.05,654.85 113.80,653.80 114.85,652.05 115.20,649.60"/>
    </edge>
    <edge id=":A3_13" function="internal">
        <lane id=":A3_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="109.60,655.20 130.40,655.20"/>
        <lane id=":A3_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="109.60,658.40 130.40,658.40"/>
    </edge>
    <edge id=":A3_15" function="internal">
        <lane id=":A3_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="109.60,658.40 114.85,659.15 118.60,661.40 120.85,665.15 121.60,670.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="295.20,130.40 294.85,127.95 293.80,126.20 292.05,125.15 289.60,124.80"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="295.20,130.40 295.20,109.60"/>
        <lane id=":B0_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="298.40,130.40 298.40,109.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="298.40,130.40 299.11,125.44"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="299.11,125.44 299.15,125.15 301.40,121.40 305.15,119.15 310.40,118.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="310.40,124.80 307.95,125.15 306.20,126.20 305.15,127.95 304.80,130.40"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="310.40,124.80 289.60,124.80"/>
        <lane id=":B0_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="310.40,121.60 289.60,121.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="310.40,121.60 305.15,120.85 301.40,118.60 299.15,114.85 298.40,109.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="304.80,109.60 305.15,112.05 306.20,113.80 307.95,114.85 310.40,115.20"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="304.80,109.60 304.80,130.40"/>
        <lane id=":B0_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="301.60,109.60 301.60,130.40"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="301.60,109.60 300.89,114.56"/>
    </edge>
    <edge id=":B0_17" function="internal">
        <lane id=":B0_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="300.89,114.56 300.85,114.85 298.60,118.60 294.85,120.85 289.60,121.60"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="289.60,115.20 292.05,114.85 293.80,113.80 294.85,112.05 295.20,109.60"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="289.60,115.20 310.40,115.20"/>
        <lane id=":B0_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="289.60,118.40 310.40,118.40"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="289.60,118.40 294.85,119.15 298.60,121.40 300.85,125.15 301.60,130.40"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="295.20,310.40 294.85,307.95 293.80,306.20 292.05,305.15 289.60,304.80"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="295.20,310.40 295.20,289.60"/>
        <lane id=":B1_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="298.40,310.40 298.40,289.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="298.40,310.40 299.11,305.44"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="299.11,305.44 299.15,305.15 301.40,301.40 305.15,299.15 310.40,298.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="310.40,304.80 307.95,305.15 306.20,306.20 305.15,307.95 304.80,310.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="310.40,304.80 289.60,304.80"/>
        <lane id=":B1_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="310.40,301.60 289.60,301.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="310.40,301.60 305.44,300.89"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="305.44,300.89 305.15,300.85 301.40,298.60 299.15,294.85 298.40,289.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="304.80,289.60 305.15,292.05 306.20,293.80 307.95,294.85 310.40,295.20"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="304.80,289.60 304.80,310.40"/>
        <lane id=":B1_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="301.60,289.60 301.60,310.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="301.60,289.60 300.89,294.56"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="300.89,294.56 300.85,294.85 298.60,298.60 294.85,300.85 289.60,301.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="289.60,295.20 292.05,294.85 293.80,293.80 294.85,292.05 295.20,289.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="289.60,295.20 310.40,295.20"/>
        <lane id=":B1_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="289.60,298.40 310.40,298.40"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="289.60,298.40 294.56,299.11"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="294.56,299.11 294.85,299.15 298.60,301.40 300.85,305.15 301.60,310.40"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="295.20,490.40 294.85,487.95 293.80,486.20 292.05,485.15 289.60,484.80"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="295.20,490.40 295.20,469.60"/>
        <lane id=":B2_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="298.40,490.40 298.40,469.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="298.40,490.40 299.11,485.44"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="299.11,485.44 299.15,485.15 301.40,481.40 305.15,479.15 310.40,478.40"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="310.40,484.80 307.95,485.15 306.20,486.20 305.15,487.95 304.80,490.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="310.40,484.80 289.60,484.80"/>
        <lane id=":B2_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="310.40,481.60 289.60,481.60"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="310.40,481.60 305.44,480.89"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="305.44,480.89 305.15,480.85 301.40,478.60 299.15,474.85 298.40,469.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="304.80,469.60 305.15,472.05 306.20,473.80 307.95,474.85 310.40,475.20"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="304.80,469.60 304.80,490.40"/>
        <lane id=":B2_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="301.60,469.60 301.60,490.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="301.60,469.60 300.89,474.56"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="300.89,474.56 300.85,474.85 298.60,478.60 294.85,480.85 289.60,481.60"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="289.60,475.20 292.05,474.85 293.80,473.80 294.85,472.05 295.20,469.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="289.60,475.20 310.40,475.20"/>
        <lane id=":B2_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="289.60,478.40 310.40,478.40"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="289.60,478.40 294.56,479.11"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="294.56,479.11 294.85,479.15 298.60,481.40 300.85,485.15 301.60,490.40"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="295.20,670.40 294.85,667.95 293.80,666.20 292.05,665.15 289.60,664.80"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="295.20,670.40 295.20,649.60"/>
        <lane id=":B3_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="298.40,670.40 298.40,649.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="298.40,670.40 299.11,665.44"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="299.11,665.44 299.15,665.15 301.40,661.40 305.15,659.15 310.40,658.40"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="310.40,664.80 307.95,665.15 306.20,666.20 305.15,667.95 304.80,670.40"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="310.40,664.80 289.60,664.80"/>
        <lane id=":B3_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="310.40,661.60 289.60,661.60"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="310.40,661.60 305.15,660.85 301.40,658.60 299.15,654.85 298.40,649.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="304.80,649.60 305.15,652.05 306.20,653.80 307.95,654.85 310.40,655.20"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="304.80,649.60 304.80,670.40"/>
        <lane id=":B3_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="301.60,649.60 301.60,670.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="301.60,649.60 300.89,654.56"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="300.89,654.56 300.85,654.85 298.60,658.60 294.85,660.85 289.60,661.60"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="289.60,655.20 292.05,654.85 293.80,653.80 294.85,652.05 295.20,649.60"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="289.60,655.20 310.40,655.20"/>
        <lane id=":B3_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="289.60,658.40 310.40,658.40"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="289.60,658.40 294.85,659.15 298.60,661.40 300.85,665.15 301.60,670.40"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="475.20,130.40 474.85,127.95 473.80,126.20 472.05,125.15 469.60,124.80"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="475.20,130.40 475.20,109.60"/>
        <lane id=":C0_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="478.40,130.40 478.40,109.60"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="478.40,130.40 479.11,125.44"/>
    </edge>
    <edge id=":C0_16" function="internal">
        <lane id=":C0_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="479.11,125.44 479.15,125.15 481.40,121.40 485.15,119.15 490.40,118.40"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="490.40,124.80 487.95,125.15 486.20,126.20 485.15,127.95 484.80,130.40"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="490.40,124.80 469.60,124.80"/>
        <lane id=":C0_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="490.40,121.60 469.60,121.60"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="490.40,121.60 485.15,120.85 481.40,118.60 479.15,114.85 478.40,109.60"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="484.80,109.60 485.15,112.05 486.20,113.80 487.95,114.85 490.40,115.20"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="484.80,109.60 484.80,130.40"/>
        <lane id=":C0_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="481.60,109.60 481.60,130.40"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="481.60,109.60 480.89,114.56"/>
    </edge>
    <edge id=":C0_17" function="internal">
        <lane id=":C0_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="480.89,114.56 480.85,114.85 478.60,118.60 474.85,120.85 469.60,121.60"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="469.60,115.20 472.05,114.85 473.80,113.80 474.85,112.05 475.20,109.60"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="469.60,115.20 490.40,115.20"/>
        <lane id=":C0_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="469.60,118.40 490.40,118.40"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="469.60,118.40 474.85,119.15 478.60,121.40 480.85,125.15 481.60,130.40"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="475.20,310.40 474.85,307.95 473.80,306.20 472.05,305.15 469.60,304.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="475.20,310.40 475.20,289.60"/>
        <lane id=":C1_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="478.40,310.40 478.40,289.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="478.40,310.40 479.11,305.44"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="479.11,305.44 479.15,305.15 481.40,301.40 485.15,299.15 490.40,298.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="490.40,304.80 487.95,305.15 486.20,306.20 485.15,307.95 484.80,310.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="490.40,304.80 469.60,304.80"/>
        <lane id=":C1_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="490.40,301.60 469.60,301.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="490.40,301.60 485.44,300.89"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="485.44,300.89 485.15,300.85 481.40,298.60 479.15,294.85 478.40,289.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="484.80,289.60 485.15,292.05 486.20,293.80 487.95,294.85 490.40,295.20"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="484.80,289.60 484.80,310.40"/>
        <lane id=":C1_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="481.60,289.60 481.60,310.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="481.60,289.60 480.89,294.56"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="480.89,294.56 480.85,294.85 478.60,298.60 474.85,300.85 469.60,301.60"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="469.60,295.20 472.05,294.85 473.80,293.80 474.85,292.05 475.20,289.60"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="469.60,295.20 490.40,295.20"/>
        <lane id=":C1_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="469.60,298.40 490.40,298.40"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="469.60,298.40 474.56,299.11"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="474.56,299.11 474.85,299.15 478.60,301.40 480.85,305.15 481.60,310.40"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="475.20,490.40 474.85,487.95 473.80,486.20 472.05,485.15 469.60,484.80"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="475.20,490.40 475.20,469.60"/>
        <lane id=":C2_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="478.40,490.40 478.40,469.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="478.40,490.40 479.11,485.44"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="479.11,485.44 479.15,485.15 481.40,481.40 485.15,479.15 490.40,478.40"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="490.40,484.80 487.95,485.15 486.20,486.20 485.15,487.95 484.80,490.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="490.40,484.80 469.60,484.80"/>
        <lane id=":C2_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="490.40,481.60 469.60,481.60"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="490.40,481.60 485.44,480.89"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="485.44,480.89 485.15,480.85 481.40,478.60 479.15,474.85 478.40,469.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="484.80,469.60 485.15,472.05 486.20,473.80 487.95,474.85 490.40,475.20"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="484.80,469.60 484.80,490.40"/>
        <lane id=":C2_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="481.60,469.60 481.60,490.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="481.60,469.60 480.89,474.56"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="480.89,474.56 480.85,474.85 478.60,478.60 474.85,480.85 469.60,481.60"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="469.60,475.20 472.05,474.85 473.80,473.80 474.85,472.05 475.20,469.60"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="469.60,475.20 490.40,475.20"/>
        <lane id=":C2_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="469.60,478.40 490.40,478.40"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="469.60,478.40 474.56,479.11"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="474.56,479.11 474.85,479.15 478.60,481.40 480.85,485.15 481.60,490.40"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="475.20,670.40 474.85,667.95 473.80,666.20 472.05,665.15 469.60,664.80"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="475.20,670.40 475.20,649.60"/>
        <lane id=":C3_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="478.40,670.40 478.40,649.60"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="478.40,670.40 479.11,665.44"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="479.11,665.44 479.15,665.15 481.40,661.40 485.15,659.15 490.40,658.40"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="490.40,664.80 487.95,665.15 486.20,666.20 485.15,667.95 484.80,670.40"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="490.40,664.80 469.60,664.80"/>
        <lane id=":C3_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="490.40,661.60 469.60,661.60"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="490.40,661.60 485.15,660.85 481.40,658.60 479.15,654.85 478.40,649.60"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="484.80,649.60 485.15,652.05 486.20,653.80 487.95,654.85 490.40,655.20"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="484.80,649.60 484.80,670.40"/>
        <lane id=":C3_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="481.60,649.60 481.60,670.40"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="481.60,649.60 480.89,654.56"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="480.89,654.56 480.85,654.85 478.60,658.60 474.85,660.85 469.60,661.60"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="469.60,655.20 472.05,654.85 473.80,653.80 474.85,652.05 475.20,649.60"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="469.60,655.20 490.40,655.20"/>
        <lane id=":C3_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="469.60,658.40 490.40,658.40"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="469.60,658.40 474.85,659.15 478.60,661.40 480.85,665.15 481.60,670.40"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="655.20,130.40 654.85,127.95 653.80,126.20 652.05,125.15 649.60,124.80"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="655.20,130.40 655.20,109.60"/>
        <lane id=":D0_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="658.40,130.40 658.40,109.60"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="658.40,130.40 659.11,125.44"/>
    </edge>
    <edge id=":D0_16" function="internal">
        <lane id=":D0_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="659.11,125.44 659.15,125.15 661.40,121.40 665.15,119.15 670.40,118.40"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="670.40,124.80 667.95,125.15 666.20,126.20 665.15,127.95 664.80,130.40"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="670.40,124.80 649.60,124.80"/>
        <lane id=":D0_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="670.40,121.60 649.60,121.60"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="670.40,121.60 665.15,120.85 661.40,118.60 659.15,114.85 658.40,109.60"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="664.80,109.60 665.15,112.05 666.20,113.80 667.95,114.85 670.40,115.20"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="664.80,109.60 664.80,130.40"/>
        <lane id=":D0_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="661.60,109.60 661.60,130.40"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="661.60,109.60 660.89,114.56"/>
    </edge>
    <edge id=":D0_17" function="internal">
        <lane id=":D0_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="660.89,114.56 660.85,114.85 658.60,118.60 654.85,120.85 649.60,121.60"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="649.60,115.20 652.05,114.85 653.80,113.80 654.85,112.05 655.20,109.60"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="649.60,115.20 670.40,115.20"/>
        <lane id=":D0_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="649.60,118.40 670.40,118.40"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="649.60,118.40 654.85,119.15 658.60,121.40 660.85,125.15 661.60,130.40"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="655.20,310.40 654.85,307.95 653.80,306.20 652.05,305.15 649.60,304.80"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="655.20,310.40 655.20,289.60"/>
        <lane id=":D1_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="658.40,310.40 658.40,289.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="658.40,310.40 659.11,305.44"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="659.11,305.44 659.15,305.15 661.40,301.40 665.15,299.15 670.40,298.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="670.40,304.80 667.95,305.15 666.20,306.20 665.15,307.95 664.80,310.40"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="670.40,304.80 649.60,304.80"/>
        <lane id=":D1_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="670.40,301.60 649.60,301.60"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="670.40,301.60 665.15,300.85 661.40,298.60 659.15,294.85 658.40,289.60"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="664.80,289.60 665.15,292.05 666.20,293.80 667.95,294.85 670.40,295.20"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="664.80,289.60 664.80,310.40"/>
        <lane id=":D1_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="661.60,289.60 661.60,310.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="661.60,289.60 660.89,294.56"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="660.89,294.56 660.85,294.85 658.60,298.60 654.85,300.85 649.60,301.60"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="649.60,295.20 652.05,294.85 653.80,293.80 654.85,292.05 655.20,289.60"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="649.60,295.20 670.40,295.20"/>
        <lane id=":D1_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="649.60,298.40 670.40,298.40"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="649.60,298.40 654.85,299.15 658.60,301.40 660.85,305.15 661.60,310.40"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="655.20,490.40 654.85,487.95 653.80,486.20 652.05,485.15 649.60,484.80"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="655.20,490.40 655.20,469.60"/>
        <lane id=":D2_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="658.40,490.40 658.40,469.60"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="658.40,490.40 659.11,485.44"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="659.11,485.44 659.15,485.15 661.40,481.40 665.15,479.15 670.40,478.40"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="670.40,484.80 667.95,485.15 666.20,486.20 665.15,487.95 664.80,490.40"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="670.40,484.80 649.60,484.80"/>
        <lane id=":D2_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="670.40,481.60 649.60,481.60"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="670.40,481.60 665.15,480.85 661.40,478.60 659.15,474.85 658.40,469.60"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="664.80,469.60 665.15,472.05 666.20,473.80 667.95,474.85 670.40,475.20"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="664.80,469.60 664.80,490.40"/>
        <lane id=":D2_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="661.60,469.60 661.60,490.40"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="661.60,469.60 660.89,474.56"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="660.89,474.56 660.85,474.85 658.60,478.60 654.85,480.85 649.60,481.60"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="649.60,475.20 652.05,474.85 653.80,473.80 654.85,472.05 655.20,469.60"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="649.60,475.20 670.40,475.20"/>
        <lane id=":D2_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="649.60,478.40 670.40,478.40"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="649.60,478.40 654.85,479.15 658.60,481.40 660.85,485.15 661.60,490.40"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="655.20,670.40 654.85,667.95 653.80,666.20 652.05,665.15 649.60,664.80"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="655.20,670.40 655.20,649.60"/>
        <lane id=":D3_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="658.40,670.40 658.40,649.60"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="658.40,670.40 659.11,665.44"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="659.11,665.44 659.15,665.15 661.40,661.40 665.15,659.15 670.40,658.40"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="670.40,664.80 667.95,665.15 666.20,666.20 665.15,667.95 664.80,670.40"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="670.40,664.80 649.60,664.80"/>
        <lane id=":D3_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="670.40,661.60 649.60,661.60"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="670.40,661.60 665.15,660.85 661.40,658.60 659.15,654.85 658.40,649.60"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="664.80,649.60 665.15,652.05 666.20,653.80 667.95,654.85 670.40,655.20"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="664.80,649.60 664.80,670.40"/>
        <lane id=":D3_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="661.60,649.60 661.60,670.40"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="5.01" width="3.20" shape="661.60,649.60 660.89,654.56"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="14.34" width="3.20" shape="660.89,654.56 660.85,654.85 658.60,658.60 654.85,660.85 649.60,661.60"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="6.51" length="9.03" width="3.20" shape="649.60,655.20 652.05,654.85 653.80,653.80 654.85,652.05 655.20,649.60"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="649.60,655.20 670.40,655.20"/>
        <lane id=":D3_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="20.80" width="3.20" shape="649.60,658.40 670.40,658.40"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="9.26" length="19.35" width="3.20" shape="649.60,658.40 654.85,659.15 658.60,661.40 660.85,665.15 661.60,670.40"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="127.40,130.40 127.40,289.60"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="124.80,130.40 124.80,289.60"/>
        <lane id="A0A1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="121.60,130.40 121.60,289.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="130.40,112.60 289.60,112.60"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="130.40,115.20 289.60,115.20"/>
        <lane id="A0B0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="130.40,118.40 289.60,118.40"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1">
        <lane id="A0bottom0_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="112.60,109.60 112.60,0.00"/>
        <lane id="A0bottom0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="115.20,109.60 115.20,0.00"/>
        <lane id="A0bottom0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="118.40,109.60 118.40,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1">
        <lane id="A0left0_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="109.60,127.40 0.00,127.40"/>
        <lane id="A0left0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="109.60,124.80 0.00,124.80"/>
        <lane id="A0left0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="109.60,121.60 0.00,121.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="112.60,289.60 112.60,130.40"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="115.20,289.60 115.20,130.40"/>
        <lane id="A1A0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="118.40,289.60 118.40,130.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="127.40,310.40 127.40,469.60"/>
        <lane id="A1A2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="124.80,310.40 124.80,469.60"/>
        <lane id="A1A2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="121.60,310.40 121.60,469.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="130.40,292.60 289.60,292.60"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="130.40,295.20 289.60,295.20"/>
        <lane id="A1B1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="130.40,298.40 289.60,298.40"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1">
        <lane id="A1left1_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="109.60,307.40 0.00,307.40"/>
        <lane id="A1left1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="109.60,304.80 0.00,304.80"/>
        <lane id="A1left1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="109.60,301.60 0.00,301.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="112.60,469.60 112.60,310.40"/>
        <lane id="A2A1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="115.20,469.60 115.20,310.40"/>
        <lane id="A2A1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="118.40,469.60 118.40,310.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="127.40,490.40 127.40,649.60"/>
        <lane id="A2A3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="124.80,490.40 124.80,649.60"/>
        <lane id="A2A3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="121.60,490.40 121.60,649.60"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="130.40,472.60 289.60,472.60"/>
        <lane id="A2B2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="130.40,475.20 289.60,475.20"/>
        <lane id="A2B2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="130.40,478.40 289.60,478.40"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="-1">
        <lane id="A2left2_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="109.60,487.40 0.00,487.40"/>
        <lane id="A2left2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="109.60,484.80 0.00,484.80"/>
        <lane id="A2left2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="109.60,481.60 0.00,481.60"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="112.60,649.60 112.60,490.40"/>
        <lane id="A3A2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="115.20,649.60 115.20,490.40"/>
        <lane id="A3A2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="118.40,649.60 118.40,490.40"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="130.40,652.60 289.60,652.60"/>
        <lane id="A3B3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="130.40,655.20 289.60,655.20"/>
        <lane id="A3B3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="130.40,658.40 289.60,658.40"/>
    </edge>
    <edge id="A3left3" from="A3" to="left3" priority="-1">
        <lane id="A3left3_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="109.60,667.40 0.00,667.40"/>
        <lane id="A3left3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="109.60,664.80 0.00,664.80"/>
        <lane id="A3left3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="109.60,661.60 0.00,661.60"/>
    </edge>
    <edge id="A3top0" from="A3" to="top0" priority="-1">
        <lane id="A3top0_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="127.40,670.40 127.40,780.00"/>
        <lane id="A3top0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="124.80,670.40 124.80,780.00"/>
        <lane id="A3top0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="121.60,670.40 121.60,780.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="289.60,127.40 130.40,127.40"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="289.60,124.80 130.40,124.80"/>
        <lane id="B0A0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="289.60,121.60 130.40,121.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="307.40,130.40 307.40,289.60"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="304.80,130.40 304.80,289.60"/>
        <lane id="B0B1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="301.60,130.40 301.60,289.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="310.40,112.60 469.60,112.60"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="310.40,115.20 469.60,115.20"/>
        <lane id="B0C0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="310.40,118.40 469.60,118.40"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1">
        <lane id="B0bottom1_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="292.60,109.60 292.60,0.00"/>
        <lane id="B0bottom1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="295.20,109.60 295.20,0.00"/>
        <lane id="B0bottom1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="298.40,109.60 298.40,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="289.60,307.40 130.40,307.40"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="289.60,304.80 130.40,304.80"/>
        <lane id="B1A1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="289.60,301.60 130.40,301.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="292.60,289.60 292.60,130.40"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="295.20,289.60 295.20,130.40"/>
        <lane id="B1B0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="298.40,289.60 298.40,130.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="307.40,310.40 307.40,469.60"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="304.80,310.40 304.80,469.60"/>
        <lane id="B1B2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="301.60,310.40 301.60,469.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="310.40,292.60 469.60,292.60"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="310.40,295.20 469.60,295.20"/>
        <lane id="B1C1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="310.40,298.40 469.60,298.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="289.60,487.40 130.40,487.40"/>
        <lane id="B2A2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="289.60,484.80 130.40,484.80"/>
        <lane id="B2A2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="289.60,481.60 130.40,481.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="292.60,469.60 292.60,310.40"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="295.20,469.60 295.20,310.40"/>
        <lane id="B2B1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="298.40,469.60 298.40,310.40"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="307.40,490.40 307.40,649.60"/>
        <lane id="B2B3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="304.80,490.40 304.80,649.60"/>
        <lane id="B2B3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="301.60,490.40 301.60,649.60"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="310.40,472.60 469.60,472.60"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="310.40,475.20 469.60,475.20"/>
        <lane id="B2C2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="310.40,478.40 469.60,478.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="289.60,667.40 130.40,667.40"/>
        <lane id="B3A3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="289.60,664.80 130.40,664.80"/>
        <lane id="B3A3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="289.60,661.60 130.40,661.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="292.60,649.60 292.60,490.40"/>
        <lane id="B3B2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="295.20,649.60 295.20,490.40"/>
        <lane id="B3B2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="298.40,649.60 298.40,490.40"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="310.40,652.60 469.60,652.60"/>
        <lane id="B3C3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="310.40,655.20 469.60,655.20"/>
        <lane id="B3C3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="310.40,658.40 469.60,658.40"/>
    </edge>
    <edge id="B3top1" from="B3" to="top1" priority="-1">
        <lane id="B3top1_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="307.40,670.40 307.40,780.00"/>
        <lane id="B3top1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="304.80,670.40 304.80,780.00"/>
        <lane id="B3top1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="301.60,670.40 301.60,780.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="469.60,127.40 310.40,127.40"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="469.60,124.80 310.40,124.80"/>
        <lane id="C0B0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="469.60,121.60 310.40,121.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="487.40,130.40 487.40,289.60"/>
        <lane id="C0C1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="484.80,130.40 484.80,289.60"/>
        <lane id="C0C1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="481.60,130.40 481.60,289.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="490.40,112.60 649.60,112.60"/>
        <lane id="C0D0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="490.40,115.20 649.60,115.20"/>
        <lane id="C0D0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="490.40,118.40 649.60,118.40"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1">
        <lane id="C0bottom2_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="472.60,109.60 472.60,0.00"/>
        <lane id="C0bottom2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="475.20,109.60 475.20,0.00"/>
        <lane id="C0bottom2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="478.40,109.60 478.40,0.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="469.60,307.40 310.40,307.40"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="469.60,304.80 310.40,304.80"/>
        <lane id="C1B1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="469.60,301.60 310.40,301.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="472.60,289.60 472.60,130.40"/>
        <lane id="C1C0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="475.20,289.60 475.20,130.40"/>
        <lane id="C1C0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="478.40,289.60 478.40,130.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="487.40,310.40 487.40,469.60"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="484.80,310.40 484.80,469.60"/>
        <lane id="C1C2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="481.60,310.40 481.60,469.60"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="490.40,292.60 649.60,292.60"/>
        <lane id="C1D1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="490.40,295.20 649.60,295.20"/>
        <lane id="C1D1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="490.40,298.40 649.60,298.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="469.60,487.40 310.40,487.40"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="469.60,484.80 310.40,484.80"/>
        <lane id="C2B2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="469.60,481.60 310.40,481.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="472.60,469.60 472.60,310.40"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="475.20,469.60 475.20,310.40"/>
        <lane id="C2C1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="478.40,469.60 478.40,310.40"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="487.40,490.40 487.40,649.60"/>
        <lane id="C2C3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="484.80,490.40 484.80,649.60"/>
        <lane id="C2C3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="481.60,490.40 481.60,649.60"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="490.40,472.60 649.60,472.60"/>
        <lane id="C2D2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="490.40,475.20 649.60,475.20"/>
        <lane id="C2D2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="490.40,478.40 649.60,478.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="469.60,667.40 310.40,667.40"/>
        <lane id="C3B3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="469.60,664.80 310.40,664.80"/>
        <lane id="C3B3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="469.60,661.60 310.40,661.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="472.60,649.60 472.60,490.40"/>
        <lane id="C3C2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="475.20,649.60 475.20,490.40"/>
        <lane id="C3C2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="478.40,649.60 478.40,490.40"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="490.40,652.60 649.60,652.60"/>
        <lane id="C3D3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="490.40,655.20 649.60,655.20"/>
        <lane id="C3D3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="490.40,658.40 649.60,658.40"/>
    </edge>
    <edge id="C3top2" from="C3" to="top2" priority="-1">
        <lane id="C3top2_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="487.40,670.40 487.40,780.00"/>
        <lane id="C3top2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="484.80,670.40 484.80,780.00"/>
        <lane id="C3top2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="481.60,670.40 481.60,780.00"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="649.60,127.40 490.40,127.40"/>
        <lane id="D0C0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="649.60,124.80 490.40,124.80"/>
        <lane id="D0C0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="649.60,121.60 490.40,121.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="667.40,130.40 667.40,289.60"/>
        <lane id="D0D1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="664.80,130.40 664.80,289.60"/>
        <lane id="D0D1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="661.60,130.40 661.60,289.60"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="-1">
        <lane id="D0bottom3_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="652.60,109.60 652.60,0.00"/>
        <lane id="D0bottom3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="655.20,109.60 655.20,0.00"/>
        <lane id="D0bottom3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="658.40,109.60 658.40,0.00"/>
    </edge>
    <edge id="D0right0" from="D0" to="right0" priority="-1">
        <lane id="D0right0_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="670.40,112.60 780.00,112.60"/>
        <lane id="D0right0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="670.40,115.20 780.00,115.20"/>
        <lane id="D0right0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="670.40,118.40 780.00,118.40"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="649.60,307.40 490.40,307.40"/>
        <lane id="D1C1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="649.60,304.80 490.40,304.80"/>
        <lane id="D1C1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="649.60,301.60 490.40,301.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="652.60,289.60 652.60,130.40"/>
        <lane id="D1D0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="655.20,289.60 655.20,130.40"/>
        <lane id="D1D0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="658.40,289.60 658.40,130.40"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="667.40,310.40 667.40,469.60"/>
        <lane id="D1D2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="664.80,310.40 664.80,469.60"/>
        <lane id="D1D2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="661.60,310.40 661.60,469.60"/>
    </edge>
    <edge id="D1right1" from="D1" to="right1" priority="-1">
        <lane id="D1right1_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="670.40,292.60 780.00,292.60"/>
        <lane id="D1right1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="670.40,295.20 780.00,295.20"/>
        <lane id="D1right1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="670.40,298.40 780.00,298.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="649.60,487.40 490.40,487.40"/>
        <lane id="D2C2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="649.60,484.80 490.40,484.80"/>
        <lane id="D2C2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="649.60,481.60 490.40,481.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="652.60,469.60 652.60,310.40"/>
        <lane id="D2D1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="655.20,469.60 655.20,310.40"/>
        <lane id="D2D1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="658.40,469.60 658.40,310.40"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="667.40,490.40 667.40,649.60"/>
        <lane id="D2D3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="664.80,490.40 664.80,649.60"/>
        <lane id="D2D3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="661.60,490.40 661.60,649.60"/>
    </edge>
    <edge id="D2right2" from="D2" to="right2" priority="-1">
        <lane id="D2right2_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="670.40,472.60 780.00,472.60"/>
        <lane id="D2right2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="670.40,475.20 780.00,475.20"/>
        <lane id="D2right2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="670.40,478.40 780.00,478.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="649.60,667.40 490.40,667.40"/>
        <lane id="D3C3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="649.60,664.80 490.40,664.80"/>
        <lane id="D3C3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="649.60,661.60 490.40,661.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" allow="pedestrian" speed="13.89" length="159.20" width="2.00" shape="652.60,649.60 652.60,490.40"/>
        <lane id="D3D2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="655.20,649.60 655.20,490.40"/>
        <lane id="D3D2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="159.20" width="3.20" shape="658.40,649.60 658.40,490.40"/>
    </edge>
    <edge id="D3right3" from="D3" to="right3" priority="-1">
        <lane id="D3right3_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="670.40,652.60 780.00,652.60"/>
        <lane id="D3right3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="670.40,655.20 780.00,655.20"/>
        <lane id="D3right3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="670.40,658.40 780.00,658.40"/>
    </edge>
    <edge id="D3top3" from="D3" to="top3" priority="-1">
        <lane id="D3top3_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="667.40,670.40 667.40,780.00"/>
        <lane id="D3top3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="664.80,670.40 664.80,780.00"/>
        <lane id="D3top3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="661.60,670.40 661.60,780.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="A0" priority="-1">
        <lane id="bottom0A0_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="127.40,0.00 127.40,109.60"/>
        <lane id="bottom0A0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="124.80,0.00 124.80,109.60"/>
        <lane id="bottom0A0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="121.60,0.00 121.60,109.60"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="B0" priority="-1">
        <lane id="bottom1B0_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="307.40,0.00 307.40,109.60"/>
        <lane id="bottom1B0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="304.80,0.00 304.80,109.60"/>
        <lane id="bottom1B0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="301.60,0.00 301.60,109.60"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="C0" priority="-1">
        <lane id="bottom2C0_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="487.40,0.00 487.40,109.60"/>
        <lane id="bottom2C0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="484.80,0.00 484.80,109.60"/>
        <lane id="bottom2C0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="481.60,0.00 481.60,109.60"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="D0" priority="-1">
        <lane id="bottom3D0_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="667.40,0.00 667.40,109.60"/>
        <lane id="bottom3D0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="664.80,0.00 664.80,109.60"/>
        <lane id="bottom3D0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="661.60,0.00 661.60,109.60"/>
    </edge>
    <edge id="left0A0" from="left0" to="A0" priority="-1">
        <lane id="left0A0_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="0.00,112.60 109.60,112.60"/>
        <lane id="left0A0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="0.00,115.20 109.60,115.20"/>
        <lane id="left0A0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="0.00,118.40 109.60,118.40"/>
    </edge>
    <edge id="left1A1" from="left1" to="A1" priority="-1">
        <lane id="left1A1_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="0.00,292.60 109.60,292.60"/>
        <lane id="left1A1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="0.00,295.20 109.60,295.20"/>
        <lane id="left1A1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="0.00,298.40 109.60,298.40"/>
    </edge>
    <edge id="left2A2" from="left2" to="A2" priority="-1">
        <lane id="left2A2_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="0.00,472.60 109.60,472.60"/>
        <lane id="left2A2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="0.00,475.20 109.60,475.20"/>
        <lane id="left2A2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="0.00,478.40 109.60,478.40"/>
    </edge>
    <edge id="left3A3" from="left3" to="A3" priority="-1">
        <lane id="left3A3_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="0.00,652.60 109.60,652.60"/>
        <lane id="left3A3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="0.00,655.20 109.60,655.20"/>
        <lane id="left3A3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="0.00,658.40 109.60,658.40"/>
    </edge>
    <edge id="right0D0" from="right0" to="D0" priority="-1">
        <lane id="right0D0_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="780.00,127.40 670.40,127.40"/>
        <lane id="right0D0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="780.00,124.80 670.40,124.80"/>
        <lane id="right0D0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="780.00,121.60 670.40,121.60"/>
    </edge>
    <edge id="right1D1" from="right1" to="D1" priority="-1">
        <lane id="right1D1_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="780.00,307.40 670.40,307.40"/>
        <lane id="right1D1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="780.00,304.80 670.40,304.80"/>
        <lane id="right1D1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="780.00,301.60 670.40,301.60"/>
    </edge>
    <edge id="right2D2" from="right2" to="D2" priority="-1">
        <lane id="right2D2_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="780.00,487.40 670.40,487.40"/>
        <lane id="right2D2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="780.00,484.80 670.40,484.80"/>
        <lane id="right2D2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="780.00,481.60 670.40,481.60"/>
    </edge>
    <edge id="right3D3" from="right3" to="D3" priority="-1">
        <lane id="right3D3_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="780.00,667.40 670.40,667.40"/>
        <lane id="right3D3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="780.00,664.80 670.40,664.80"/>
        <lane id="right3D3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="780.00,661.60 670.40,661.60"/>
    </edge>
    <edge id="top0A3" from="top0" to="A3" priority="-1">
        <lane id="top0A3_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="112.60,780.00 112.60,670.40"/>
        <lane id="top0A3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="115.20,780.00 115.20,670.40"/>
        <lane id="top0A3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="118.40,780.00 118.40,670.40"/>
    </edge>
    <edge id="top1B3" from="top1" to="B3" priority="-1">
        <lane id="top1B3_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="292.60,780.00 292.60,670.40"/>
        <lane id="top1B3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="295.20,780.00 295.20,670.40"/>
        <lane id="top1B3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="298.40,780.00 298.40,670.40"/>
    </edge>
    <edge id="top2C3" from="top2" to="C3" priority="-1">
        <lane id="top2C3_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="472.60,780.00 472.60,670.40"/>
        <lane id="top2C3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="475.20,780.00 475.20,670.40"/>
        <lane id="top2C3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="478.40,780.00 478.40,670.40"/>
    </edge>
    <edge id="top3D3" from="top3" to="D3" priority="-1">
        <lane id="top3D3_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="652.60,780.00 652.60,670.40"/>
        <lane id="top3D3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="655.20,780.00 655.20,670.40"/>
        <lane id="top3D3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft drone" speed="13.89" length="109.60" width="3.20" shape="658.40,780.00 658.40,670.40"/>
    </edge>

    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="4"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="31" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="4"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="4"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="31" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="4"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="4"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="31" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="4"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="4"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="31" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="4"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>

    <junction id="A0" type="priority" x="120.00" y="120.00" incLanes="A1A0_0 A1A0_1 A1A0_2 B0A0_0 B0A0_1 B0A0_2 bottom0A0_0 bottom0A0_1 bottom0A0_2 left0A0_0 left0A0_1 left0A0_2" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_16_0 :A0_4_0 :A0_5_0 :A0_5_1 :A0_7_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_17_0 :A0_12_0 :A0_13_0 :A0_13_1 :A0_15_0" shape="111.60,130.40 128.40,130.40 128.62,129.29 128.90,128.90 129.29,128.62 129.79,128.46 130.40,128.40 130.40,111.60 129.29,111.38 128.90,111.10 128.62,110.71 128.46,110.21 128.40,109.60 111.60,109.60 111.38,110.71 111.10,111.10 110.71,111.38 110.21,111.54 109.60,111.60 109.60,128.40 110.71,128.62 111.10,128.90 111.38,129.29 111.54,129.79">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="120.00" y="300.00" incLanes="A2A1_0 A2A1_1 A2A1_2 B1A1_0 B1A1_1 B1A1_2 A0A1_0 A0A1_1 A0A1_2 left1A1_0 left1A1_1 left1A1_2" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_16_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_17_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_15_0" shape="111.60,310.40 128.40,310.40 128.62,309.29 128.90,308.90 129.29,308.62 129.79,308.46 130.40,308.40 130.40,291.60 129.29,291.38 128.90,291.10 128.62,290.71 128.46,290.21 128.40,289.60 111.60,289.60 111.38,290.71 111.10,291.10 110.71,291.38 110.21,291.54 109.60,291.60 109.60,308.40 110.71,308.62 111.10,308.90 111.38,309.29 111.54,309.79">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="120.00" y="480.00" incLanes="A3A2_0 A3A2_1 A3A2_2 B2A2_0 B2A2_1 B2A2_2 A1A2_0 A1A2_1 A1A2_2 left2A2_0 left2A2_1 left2A2_2" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_16_0 :A2_4_0 :A2_5_0 :A2_5_1 :A2_7_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_17_0 :A2_12_0 :A2_13_0 :A2_13_1 :A2_15_0" shape="111.60,490.40 128.40,490.40 128.62,489.29 128.90,488.90 129.29,488.62 129.79,488.46 130.40,488.40 130.40,471.60 129.29,471.38 128.90,471.10 128.62,470.71 128.46,470.21 128.40,469.60 111.60,469.60 111.38,470.71 111.10,471.10 110.71,471.38 110.21,471.54 109.60,471.60 109.60,488.40 110.71,488.62 111.10,488.90 111.38,489.29 111.54,489.79">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="A3" type="priority" x="120.00" y="660.00" incLanes="top0A3_0 top0A3_1 top0A3_2 B3A3_0 B3A3_1 B3A3_2 A2A3_0 A2A3_1 A2A3_2 left3A3_0 left3A3_1 left3A3_2" intLanes=":A3_0_0 :A3_1_0 :A3_1_1 :A3_16_0 :A3_4_0 :A3_5_0 :A3_5_1 :A3_7_0 :A3_8_0 :A3_9_0 :A3_9_1 :A3_17_0 :A3_12_0 :A3_13_0 :A3_13_1 :A3_15_0" shape="111.60,670.40 128.40,670.40 128.62,669.29 128.90,668.90 129.29,668.62 129.79,668.46 130.40,668.40 130.40,651.60 129.29,651.38 128.90,651.10 128.62,650.71 128.46,650.21 128.40,649.60 111.60,649.60 111.38,650.71 111.10,651.10 110.71,651.38 110.21,651.54 109.60,651.60 109.60,668.40 110.71,668.62 111.10,668.90 111.38,669.29 111.54,669.79">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="300.00" y="120.00" incLanes="B1B0_0 B1B0_1 B1B0_2 C0B0_0 C0B0_1 C0B0_2 bottom1B0_0 bottom1B0_1 bottom1B0_2 A0B0_0 A0B0_1 A0B0_2" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_16_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_7_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_17_0 :B0_12_0 :B0_13_0 :B0_13_1 :B0_15_0" shape="291.60,130.40 308.40,130.40 308.62,129.29 308.90,128.90 309.29,128.62 309.79,128.46 310.40,128.40 310.40,111.60 309.29,111.38 308.90,111.10 308.62,110.71 308.46,110.21 308.40,109.60 291.60,109.60 291.38,110.71 291.10,111.10 290.71,111.38 290.21,111.54 289.60,111.60 289.60,128.40 290.71,128.62 291.10,128.90 291.38,129.29 291.54,129.79">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="300.00" y="300.00" incLanes="B2B1_0 B2B1_1 B2B1_2 C1B1_0 C1B1_1 C1B1_2 B0B1_0 B0B1_1 B0B1_2 A1B1_0 A1B1_1 A1B1_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_17_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_18_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_19_0" shape="291.60,310.40 308.40,310.40 308.62,309.29 308.90,308.90 309.29,308.62 309.79,308.46 310.40,308.40 310.40,291.60 309.29,291.38 308.90,291.10 308.62,290.71 308.46,290.21 308.40,289.60 291.60,289.60 291.38,290.71 291.10,291.10 290.71,291.38 290.21,291.54 289.60,291.60 289.60,308.40 290.71,308.62 291.10,308.90 291.38,309.29 291.54,309.79">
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
    <junction id="B2" type="traffic_light" x="300.00" y="480.00" incLanes="B3B2_0 B3B2_1 B3B2_2 C2B2_0 C2B2_1 C2B2_2 B1B2_0 B1B2_1 B1B2_2 A2B2_0 A2B2_1 A2B2_2" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_16_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_17_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_18_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_19_0" shape="291.60,490.40 308.40,490.40 308.62,489.29 308.90,488.90 309.29,488.62 309.79,488.46 310.40,488.40 310.40,471.60 309.29,471.38 308.90,471.10 308.62,470.71 308.46,470.21 308.40,469.60 291.60,469.60 291.38,470.71 291.10,471.10 290.71,471.38 290.21,471.54 289.60,471.60 289.60,488.40 290.71,488.62 291.10,488.90 291.38,489.29 291.54,489.79">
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
    <junction id="B3" type="priority" x="300.00" y="660.00" incLanes="top1B3_0 top1B3_1 top1B3_2 C3B3_0 C3B3_1 C3B3_2 B2B3_0 B2B3_1 B2B3_2 A3B3_0 A3B3_1 A3B3_2" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_16_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_17_0 :B3_12_0 :B3_13_0 :B3_13_1 :B3_15_0" shape="291.60,670.40 308.40,670.40 308.62,669.29 308.90,668.90 309.29,668.62 309.79,668.46 310.40,668.40 310.40,651.60 309.29,651.38 308.90,651.10 308.62,650.71 308.46,650.21 308.40,649.60 291.60,649.60 291.38,650.71 291.10,651.10 290.71,651.38 290.21,651.54 289.60,651.60 289.60,668.40 290.71,668.62 291.10,668.90 291.38,669.29 291.54,669.79">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="480.00" y="120.00" incLanes="C1C0_0 C1C0_1 C1C0_2 D0C0_0 D0C0_1 D0C0_2 bottom2C0_0 bottom2C0_1 bottom2C0_2 B0C0_0 B0C0_1 B0C0_2" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_16_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_7_0 :C0_8_0 :C0_9_0 :C0_9_1 :C0_17_0 :C0_12_0 :C0_13_0 :C0_13_1 :C0_15_0" shape="471.60,130.40 488.40,130.40 488.62,129.29 488.90,128.90 489.29,128.62 489.79,128.46 490.40,128.40 490.40,111.60 489.29,111.38 488.90,111.10 488.62,110.71 488.46,110.21 488.40,109.60 471.60,109.60 471.38,110.71 471.10,111.10 470.71,111.38 470.21,111.54 469.60,111.60 469.60,128.40 470.71,128.62 471.10,128.90 471.38,129.29 471.54,129.79">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="480.00" y="300.00" incLanes="C2C1_0 C2C1_1 C2C1_2 D1C1_0 D1C1_1 D1C1_2 C0C1_0 C0C1_1 C0C1_2 B1C1_0 B1C1_1 B1C1_2" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_16_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_17_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_18_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_19_0" shape="471.60,310.40 488.40,310.40 488.62,309.29 488.90,308.90 489.29,308.62 489.79,308.46 490.40,308.40 490.40,291.60 489.29,291.38 488.90,291.10 488.62,290.71 488.46,290.21 488.40,289.60 471.60,289.60 471.38,290.71 471.10,291.10 470.71,291.38 470.21,291.54 469.60,291.60 469.60,308.40 470.71,308.62 471.10,308.90 471.38,309.29 471.54,309.79">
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
    <junction id="C2" type="traffic_light" x="480.00" y="480.00" incLanes="C3C2_0 C3C2_1 C3C2_2 D2C2_0 D2C2_1 D2C2_2 C1C2_0 C1C2_1 C1C2_2 B2C2_0 B2C2_1 B2C2_2" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_16_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_17_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_18_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_19_0" shape="471.60,490.40 488.40,490.40 488.62,489.29 488.90,488.90 489.29,488.62 489.79,488.46 490.40,488.40 490.40,471.60 489.29,471.38 488.90,471.10 488.62,470.71 488.46,470.21 488.40,469.60 471.60,469.60 471.38,470.71 471.10,471.10 470.71,471.38 470.21,471.54 469.60,471.60 469.60,488.40 470.71,488.62 471.10,488.90 471.38,489.29 471.54,489.79">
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
    <junction id="C3" type="priority" x="480.00" y="660.00" incLanes="top2C3_0 top2C3_1 top2C3_2 D3C3_0 D3C3_1 D3C3_2 C2C3_0 C2C3_1 C2C3_2 B3C3_0 B3C3_1 B3C3_2" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_16_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_17_0 :C3_12_0 :C3_13_0 :C3_13_1 :C3_15_0" shape="471.60,670.40 488.40,670.40 488.62,669.29 488.90,668.90 489.29,668.62 489.79,668.46 490.40,668.40 490.40,651.60 489.29,651.38 488.90,651.10 488.62,650.71 488.46,650.21 488.40,649.60 471.60,649.60 471.38,650.71 471.10,651.10 470.71,651.38 470.21,651.54 469.60,651.60 469.60,668.40 470.71,668.62 471.10,668.90 471.38,669.29 471.54,669.79">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="D0" type="priority" x="660.00" y="120.00" incLanes="D1D0_0 D1D0_1 D1D0_2 right0D0_0 right0D0_1 right0D0_2 bottom3D0_0 bottom3D0_1 bottom3D0_2 C0D0_0 C0D0_1 C0D0_2" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_16_0 :D0_4_0 :D0_5_0 :D0_5_1 :D0_7_0 :D0_8_0 :D0_9_0 :D0_9_1 :D0_17_0 :D0_12_0 :D0_13_0 :D0_13_1 :D0_15_0" shape="651.60,130.40 668.40,130.40 668.62,129.29 668.90,128.90 669.29,128.62 669.79,128.46 670.40,128.40 670.40,111.60 669.29,111.38 668.90,111.10 668.62,110.71 668.46,110.21 668.40,109.60 651.60,109.60 651.38,110.71 651.10,111.10 650.71,111.38 650.21,111.54 649.60,111.60 649.60,128.40 650.71,128.62 651.10,128.90 651.38,129.29 651.54,129.79">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="D1" type="priority" x="660.00" y="300.00" incLanes="D2D1_0 D2D1_1 D2D1_2 right1D1_0 right1D1_1 right1D1_2 D0D1_0 D0D1_1 D0D1_2 C1D1_0 C1D1_1 C1D1_2" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_16_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_17_0 :D1_12_0 :D1_13_0 :D1_13_1 :D1_15_0" shape="651.60,310.40 668.40,310.40 668.62,309.29 668.90,308.90 669.29,308.62 669.79,308.46 670.40,308.40 670.40,291.60 669.29,291.38 668.90,291.10 668.62,290.71 668.46,290.21 668.40,289.60 651.60,289.60 651.38,290.71 651.10,291.10 650.71,291.38 650.21,291.54 649.60,291.60 649.60,308.40 650.71,308.62 651.10,308.90 651.38,309.29 651.54,309.79">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="D2" type="priority" x="660.00" y="480.00" incLanes="D3D2_0 D3D2_1 D3D2_2 right2D2_0 right2D2_1 right2D2_2 D1D2_0 D1D2_1 D1D2_2 C2D2_0 C2D2_1 C2D2_2" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_16_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_17_0 :D2_12_0 :D2_13_0 :D2_13_1 :D2_15_0" shape="651.60,490.40 668.40,490.40 668.62,489.29 668.90,488.90 669.29,488.62 669.79,488.46 670.40,488.40 670.40,471.60 669.29,471.38 668.90,471.10 668.62,470.71 668.46,470.21 668.40,469.60 651.60,469.60 651.38,470.71 651.10,471.10 650.71,471.38 650.21,471.54 649.60,471.60 649.60,488.40 650.71,488.62 651.10,488.90 651.38,489.29 651.54,489.79">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="D3" type="priority" x="660.00" y="660.00" incLanes="top3D3_0 top3D3_1 top3D3_2 right3D3_0 right3D3_1 right3D3_2 D2D3_0 D2D3_1 D2D3_2 C3D3_0 C3D3_1 C3D3_2" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_16_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_7_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_17_0 :D3_12_0 :D3_13_0 :D3_13_1 :D3_15_0" shape="651.60,670.40 668.40,670.40 668.62,669.29 668.90,668.90 669.29,668.62 669.79,668.46 670.40,668.40 670.40,651.60 669.29,651.38 668.90,651.10 668.62,650.71 668.46,650.21 668.40,649.60 651.60,649.60 651.38,650.71 651.10,651.10 650.71,651.38 650.21,651.54 649.60,651.60 649.60,668.40 650.71,668.62 651.10,668.90 651.38,669.29 651.54,669.79">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="bottom0" type="dead_end" x="120.00" y="0.00" incLanes="A0bottom0_0 A0bottom0_1 A0bottom0_2" intLanes="" shape="120.00,0.00 111.60,0.00 120.00,0.00" fringe="outer"/>
    <junction id="bottom1" type="dead_end" x="300.00" y="0.00" incLanes="B0bottom1_0 B0bottom1_1 B0bottom1_2" intLanes="" shape="300.00,0.00 291.60,0.00 300.00,0.00" fringe="outer"/>
    <junction id="bottom2" type="dead_end" x="480.00" y="0.00" incLanes="C0bottom2_0 C0bottom2_1 C0bottom2_2" intLanes="" shape="480.00,0.00 471.60,0.00 480.00,0.00" fringe="outer"/>
    <junction id="bottom3" type="dead_end" x="660.00" y="0.00" incLanes="D0bottom3_0 D0bottom3_1 D0bottom3_2" intLanes="" shape="660.00,0.00 651.60,0.00 660.00,0.00" fringe="outer"/>
    <junction id="left0" type="dead_end" x="0.00" y="120.00" incLanes="A0left0_0 A0left0_1 A0left0_2" intLanes="" shape="0.00,120.00 0.00,128.40 0.00,120.00" fringe="outer"/>
    <junction id="left1" type="dead_end" x="0.00" y="300.00" incLanes="A1left1_0 A1left1_1 A1left1_2" intLanes="" shape="0.00,300.00 0.00,308.40 0.00,300.00" fringe="outer"/>
    <junction id="left2" type="dead_end" x="0.00" y="480.00" incLanes="A2left2_0 A2left2_1 A2left2_2" intLanes="" shape="0.00,480.00 0.00,488.40 0.00,480.00" fringe="outer"/>
    <junction id="left3" type="dead_end" x="0.00" y="660.00" incLanes="A3left3_0 A3left3_1 A3left3_2" intLanes="" shape="0.00,660.00 0.00,668.40 0.00,660.00" fringe="outer"/>
    <junction id="right0" type="dead_end" x="780.00" y="120.00" incLanes="D0right0_0 D0right0_1 D0right0_2" intLanes="" shape="780.00,120.00 780.00,111.60 780.00,120.00" fringe="outer"/>
    <junction id="right1" type="dead_end" x="780.00" y="300.00" incLanes="D1right1_0 D1right1_1 D1right1_2" intLanes="" shape="780.00,300.00 780.00,291.60 780.00,300.00" fringe="outer"/>
    <junction id="right2" type="dead_end" x="780.00" y="480.00" incLanes="D2right2_0 D2right2_1 D2right2_2" intLanes="" shape="780.00,480.00 780.00,471.60 780.00,480.00" fringe="outer"/>
    <junction id="right3" type="dead_end" x="780.00" y="660.00" incLanes="D3right3_0 D3right3_1 D3right3_2" intLanes="" shape="780.00,660.00 780.00,651.60 780.00,660.00" fringe="outer"/>
    <junction id="top0" type="dead_end" x="120.00" y="780.00" incLanes="A3top0_0 A3top0_1 A3top0_2" intLanes="" shape="120.00,780.00 128.40,780.00 120.00,780.00" fringe="outer"/>
    <junction id="top1" type="dead_end" x="300.00" y="780.00" incLanes="B3top1_0 B3top1_1 B3top1_2" intLanes="" shape="300.00,780.00 308.40,780.00 300.00,780.00" fringe="outer"/>
    <junction id="top2" type="dead_end" x="480.00" y="780.00" incLanes="C3top2_0 C3top2_1 C3top2_2" intLanes="" shape="480.00,780.00 488.40,780.00 480.00,780.00" fringe="outer"/>
    <junction id="top3" type="dead_end" x="660.00" y="780.00" incLanes="D3top3_0 D3top3_1 D3top3_2" intLanes="" shape="660.00,780.00 668.40,780.00 660.00,780.00" fringe="outer"/>

    <junction id=":A0_16_0" type="internal" x="119.11" y="125.44" incLanes=":A0_3_0 bottom0A0_1 bottom0A0_2" intLanes=":A0_5_0 :A0_5_1 :A0_7_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_13_0 :A0_13_1 :A0_15_0"/>
    <junction id=":A0_17_0" type="internal" x="120.89" y="114.56" incLanes=":A0_11_0 A1A0_1 A1A0_2" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_5_0 :A0_5_1 :A0_7_0 :A0_13_0 :A0_13_1 :A0_15_0"/>
    <junction id=":A1_16_0" type="internal" x="119.11" y="305.44" incLanes=":A1_3_0 A0A1_1 A0A1_2" intLanes=":A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_17_0" type="internal" x="120.89" y="294.56" incLanes=":A1_11_0 A2A1_1 A2A1_2" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_5_0 :A1_5_1 :A1_7_0 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A2_16_0" type="internal" x="119.11" y="485.44" incLanes=":A2_3_0 A1A2_1 A1A2_2" intLanes=":A2_5_0 :A2_5_1 :A2_7_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_13_0 :A2_13_1 :A2_15_0"/>
    <junction id=":A2_17_0" type="internal" x="120.89" y="474.56" incLanes=":A2_11_0 A3A2_1 A3A2_2" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_5_0 :A2_5_1 :A2_7_0 :A2_13_0 :A2_13_1 :A2_15_0"/>
    <junction id=":A3_16_0" type="internal" x="119.11" y="665.44" incLanes=":A3_3_0 A2A3_1 A2A3_2" intLanes=":A3_5_0 :A3_5_1 :A3_7_0 :A3_8_0 :A3_9_0 :A3_9_1 :A3_13_0 :A3_13_1 :A3_15_0"/>
    <junction id=":A3_17_0" type="internal" x="120.89" y="654.56" incLanes=":A3_11_0 top0A3_1 top0A3_2" intLanes=":A3_0_0 :A3_1_0 :A3_1_1 :A3_5_0 :A3_5_1 :A3_7_0 :A3_13_0 :A3_13_1 :A3_15_0"/>
    <junction id=":B0_16_0" type="internal" x="299.11" y="125.44" incLanes=":B0_3_0 bottom1B0_1 bottom1B0_2" intLanes=":B0_5_0 :B0_5_1 :B0_7_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_13_0 :B0_13_1 :B0_15_0"/>
    <junction id=":B0_17_0" type="internal" x="300.89" y="114.56" incLanes=":B0_11_0 B1B0_1 B1B0_2" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_5_0 :B0_5_1 :B0_7_0 :B0_13_0 :B0_13_1 :B0_15_0"/>
    <junction id=":B1_16_0" type="internal" x="299.11" y="305.44" incLanes=":B1_3_0 B0B1_1 B0B1_2" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="305.44" y="300.89" incLanes=":B1_7_0 A1B1_1 A1B1_2" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1"/>
    <junction id=":B1_18_0" type="internal" x="300.89" y="294.56" incLanes=":B1_11_0 B2B1_1 B2B1_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_19_0" type="internal" x="294.56" y="299.11" incLanes=":B1_15_0 C1B1_1 C1B1_2" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0"/>
    <junction id=":B2_16_0" type="internal" x="299.11" y="485.44" incLanes=":B2_3_0 B1B2_1 B1B2_2" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_17_0" type="internal" x="305.44" y="480.89" incLanes=":B2_7_0 A2B2_1 A2B2_2" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_9_0 :B2_9_1 :B2_11_0 :B2_12_0 :B2_13_0 :B2_13_1"/>
    <junction id=":B2_18_0" type="internal" x="300.89" y="474.56" incLanes=":B2_11_0 B3B2_1 B3B2_2" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_19_0" type="internal" x="294.56" y="479.11" incLanes=":B2_15_0 C2B2_1 C2B2_2" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_9_0 :B2_9_1 :B2_11_0"/>
    <junction id=":B3_16_0" type="internal" x="299.11" y="665.44" incLanes=":B3_3_0 B2B3_1 B2B3_2" intLanes=":B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_17_0" type="internal" x="300.89" y="654.56" incLanes=":B3_11_0 top1B3_1 top1B3_2" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_5_0 :B3_5_1 :B3_7_0 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":C0_16_0" type="internal" x="479.11" y="125.44" incLanes=":C0_3_0 bottom2C0_1 bottom2C0_2" intLanes=":C0_5_0 :C0_5_1 :C0_7_0 :C0_8_0 :C0_9_0 :C0_9_1 :C0_13_0 :C0_13_1 :C0_15_0"/>
    <junction id=":C0_17_0" type="internal" x="480.89" y="114.56" incLanes=":C0_11_0 C1C0_1 C1C0_2" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_5_0 :C0_5_1 :C0_7_0 :C0_13_0 :C0_13_1 :C0_15_0"/>
    <junction id=":C1_16_0" type="internal" x="479.11" y="305.44" incLanes=":C1_3_0 C0C1_1 C0C1_2" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_17_0" type="internal" x="485.44" y="300.89" incLanes=":C1_7_0 B1C1_1 B1C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1"/>
    <junction id=":C1_18_0" type="internal" x="480.89" y="294.56" incLanes=":C1_11_0 C2C1_1 C2C1_2" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_19_0" type="internal" x="474.56" y="299.11" incLanes=":C1_15_0 D1C1_1 D1C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_9_0 :C1_9_1 :C1_11_0"/>
    <junction id=":C2_16_0" type="internal" x="479.11" y="485.44" incLanes=":C2_3_0 C1C2_1 C1C2_2" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_17_0" type="internal" x="485.44" y="480.89" incLanes=":C2_7_0 B2C2_1 B2C2_2" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_9_0 :C2_9_1 :C2_11_0 :C2_12_0 :C2_13_0 :C2_13_1"/>
    <junction id=":C2_18_0" type="internal" x="480.89" y="474.56" incLanes=":C2_11_0 C3C2_1 C3C2_2" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_19_0" type="internal" x="474.56" y="479.11" incLanes=":C2_15_0 D2C2_1 D2C2_2" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_9_0 :C2_9_1 :C2_11_0"/>
    <junction id=":C3_16_0" type="internal" x="479.11" y="665.44" incLanes=":C3_3_0 C2C3_1 C2C3_2" intLanes=":C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_17_0" type="internal" x="480.89" y="654.56" incLanes=":C3_11_0 top2C3_1 top2C3_2" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_5_0 :C3_5_1 :C3_7_0 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":D0_16_0" type="internal" x="659.11" y="125.44" incLanes=":D0_3_0 bottom3D0_1 bottom3D0_2" intLanes=":D0_5_0 :D0_5_1 :D0_7_0 :D0_8_0 :D0_9_0 :D0_9_1 :D0_13_0 :D0_13_1 :D0_15_0"/>
    <junction id=":D0_17_0" type="internal" x="660.89" y="114.56" incLanes=":D0_11_0 D1D0_1 D1D0_2" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_5_0 :D0_5_1 :D0_7_0 :D0_13_0 :D0_13_1 :D0_15_0"/>
    <junction id=":D1_16_0" type="internal" x="659.11" y="305.44" incLanes=":D1_3_0 D0D1_1 D0D1_2" intLanes=":D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_17_0" type="internal" x="660.89" y="294.56" incLanes=":D1_11_0 D2D1_1 D2D1_2" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_5_0 :D1_5_1 :D1_7_0 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D2_16_0" type="internal" x="659.11" y="485.44" incLanes=":D2_3_0 D1D2_1 D1D2_2" intLanes=":D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D2_17_0" type="internal" x="660.89" y="474.56" incLanes=":D2_11_0 D3D2_1 D3D2_2" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_5_0 :D2_5_1 :D2_7_0 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D3_16_0" type="internal" x="659.11" y="665.44" incLanes=":D3_3_0 D2D3_1 D2D3_2" intLanes=":D3_5_0 :D3_5_1 :D3_7_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_13_0 :D3_13_1 :D3_15_0"/>
    <junction id=":D3_17_0" type="internal" x="660.89" y="654.56" incLanes=":D3_11_0 top3D3_1 top3D3_2" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_5_0 :D3_5_1 :D3_7_0 :D3_13_0 :D3_13_1 :D3_15_0"/>

    <connection from="A0A1" to="A1B1" fromLane="1" toLane="1" via=":A1_8_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_9_0" dir="s" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="2" toLane="2" via=":A1_9_1" dir="s" state="M"/>
    <connection from="A0A1" to="A1left1" fromLane="2" toLane="2" via=":A1_11_0" dir="l" state="m"/>
    <connection from="A0B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_12_0" dir="r" state="m"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_13_0" dir="s" state="m"/>
    <connection from="A0B0" to="B0C0" fromLane="2" toLane="2" via=":B0_13_1" dir="s" state="m"/>
    <connection from="A0B0" to="B0B1" fromLane="2" toLane="2" via=":B0_15_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0left0" fromLane="1" toLane="1" via=":A0_0_0" dir="r" state="M"/>
    <connection from="A1A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_1_0" dir="s" state="M"/>
    <connection from="A1A0" to="A0bottom0" fromLane="2" toLane="2" via=":A0_1_1" dir="s" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="2" toLane="2" via=":A0_3_0" dir="l" state="m"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_8_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_9_0" dir="s" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="2" toLane="2" via=":A2_9_1" dir="s" state="M"/>
    <connection from="A1A2" to="A2left2" fromLane="2" toLane="2" via=":A2_11_0" dir="l" state="m"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="2" toLane="2" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="2" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A2A1" to="A1left1" fromLane="1" toLane="1" via=":A1_0_0" dir="r" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_1_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="2" toLane="2" via=":A1_1_1" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="2" toLane="2" via=":A1_3_0" dir="l" state="m"/>
    <connection from="A2A3" to="A3B3" fromLane="1" toLane="1" via=":A3_8_0" dir="r" state="M"/>
    <connection from="A2A3" to="A3top0" fromLane="1" toLane="1" via=":A3_9_0" dir="s" state="M"/>
    <connection from="A2A3" to="A3top0" fromLane="2" toLane="2" via=":A3_9_1" dir="s" state="M"/>
    <connection from="A2A3" to="A3left3" fromLane="2" toLane="2" via=":A3_11_0" dir="l" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_12_0" tl="B2" linkIndex="12" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_13_0" tl="B2" linkIndex="13" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="2" toLane="2" via=":B2_13_1" tl="B2" linkIndex="14" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="2" toLane="2" via=":B2_15_0" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="A3A2" to="A2left2" fromLane="1" toLane="1" via=":A2_0_0" dir="r" state="M"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_1_0" dir="s" state="M"/>
    <connection from="A3A2" to="A2A1" fromLane="2" toLane="2" via=":A2_1_1" dir="s" state="M"/>
    <connection from="A3A2" to="A2B2" fromLane="2" toLane="2" via=":A2_3_0" dir="l" state="m"/>
    <connection from="A3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_12_0" dir="r" state="m"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_13_0" dir="s" state="m"/>
    <connection from="A3B3" to="B3C3" fromLane="2" toLane="2" via=":B3_13_1" dir="s" state="m"/>
    <connection from="A3B3" to="B3top1" fromLane="2" toLane="2" via=":B3_15_0" dir="l" state="m"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_4_0" dir="r" state="m"/>
    <connection from="B0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_5_0" dir="s" state="m"/>
    <connection from="B0A0" to="A0left0" fromLane="2" toLane="2" via=":A0_5_1" dir="s" state="m"/>
    <connection from="B0A0" to="A0bottom0" fromLane="2" toLane="2" via=":A0_7_0" dir="l" state="m"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="2" toLane="2" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="B0B1" to="B1A1" fromLane="2" toLane="2" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_12_0" dir="r" state="m"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_13_0" dir="s" state="m"/>
    <connection from="B0C0" to="C0D0" fromLane="2" toLane="2" via=":C0_13_1" dir="s" state="m"/>
    <connection from="B0C0" to="C0C1" fromLane="2" toLane="2" via=":C0_15_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_4_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1left1" fromLane="1" toLane="1" via=":A1_5_0" dir="s" state="m"/>
    <connection from="B1A1" to="A1left1" fromLane="2" toLane="2" via=":A1_5_1" dir="s" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="2" toLane="2" via=":A1_7_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_0" dir="r" state="M"/>
    <connection from="B1B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_1_0" dir="s" state="M"/>
    <connection from="B1B0" to="B0bottom1" fromLane="2" toLane="2" via=":B0_1_1" dir="s" state="M"/>
    <connection from="B1B0" to="B0C0" fromLane="2" toLane="2" via=":B0_3_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_8_0" tl="B2" linkIndex="8" dir="r" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="2" toLane="2" via=":B2_9_1" tl="B2" linkIndex="10" dir="s" state="O"/>
    <connection from="B1B2" to="B2A2" fromLane="2" toLane="2" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="2" toLane="2" via=":C1_13_1" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="2" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_4_0" dir="r" state="m"/>
    <connection from="B2A2" to="A2left2" fromLane="1" toLane="1" via=":A2_5_0" dir="s" state="m"/>
    <connection from="B2A2" to="A2left2" fromLane="2" toLane="2" via=":A2_5_1" dir="s" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="2" toLane="2" via=":A2_7_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="2" toLane="2" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="2" toLane="2" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_8_0" dir="r" state="M"/>
    <connection from="B2B3" to="B3top1" fromLane="1" toLane="1" via=":B3_9_0" dir="s" state="M"/>
    <connection from="B2B3" to="B3top1" fromLane="2" toLane="2" via=":B3_9_1" dir="s" state="M"/>
    <connection from="B2B3" to="B3A3" fromLane="2" toLane="2" via=":B3_11_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_12_0" tl="C2" linkIndex="12" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_13_0" tl="C2" linkIndex="13" dir="s" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="2" toLane="2" via=":C2_13_1" tl="C2" linkIndex="14" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="2" toLane="2" via=":C2_15_0" tl="C2" linkIndex="15" dir="l" state="o"/>
    <connection from="B3A3" to="A3top0" fromLane="1" toLane="1" via=":A3_4_0" dir="r" state="m"/>
    <connection from="B3A3" to="A3left3" fromLane="1" toLane="1" via=":A3_5_0" dir="s" state="m"/>
    <connection from="B3A3" to="A3left3" fromLane="2" toLane="2" via=":A3_5_1" dir="s" state="m"/>
    <connection from="B3A3" to="A3A2" fromLane="2" toLane="2" via=":A3_7_0" dir="l" state="m"/>
    <connection from="B3B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="2" toLane="2" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="B3B2" to="B2C2" fromLane="2" toLane="2" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_12_0" dir="r" state="m"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_13_0" dir="s" state="m"/>
    <connection from="B3C3" to="C3D3" fromLane="2" toLane="2" via=":C3_13_1" dir="s" state="m"/>
    <connection from="B3C3" to="C3top2" fromLane="2" toLane="2" via=":C3_15_0" dir="l" state="m"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_4_0" dir="r" state="m"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_5_0" dir="s" state="m"/>
    <connection from="C0B0" to="B0A0" fromLane="2" toLane="2" via=":B0_5_1" dir="s" state="m"/>
    <connection from="C0B0" to="B0bottom1" fromLane="2" toLane="2" via=":B0_7_0" dir="l" state="m"/>
    <connection from="C0C1" to="C1D1" fromLane="1" toLane="1" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="2" toLane="2" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="O"/>
    <connection from="C0C1" to="C1B1" fromLane="2" toLane="2" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C0D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_12_0" dir="r" state="m"/>
    <connection from="C0D0" to="D0right0" fromLane="1" toLane="1" via=":D0_13_0" dir="s" state="m"/>
    <connection from="C0D0" to="D0right0" fromLane="2" toLane="2" via=":D0_13_1" dir="s" state="m"/>
    <connection from="C0D0" to="D0D1" fromLane="2" toLane="2" via=":D0_15_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="2" toLane="2" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="2" toLane="2" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C1C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_1_0" dir="s" state="M"/>
    <connection from="C1C0" to="C0bottom2" fromLane="2" toLane="2" via=":C0_1_1" dir="s" state="M"/>
    <connection from="C1C0" to="C0D0" fromLane="2" toLane="2" via=":C0_3_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="1" toLane="1" via=":C2_8_0" tl="C2" linkIndex="8" dir="r" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_9_0" tl="C2" linkIndex="9" dir="s" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="2" toLane="2" via=":C2_9_1" tl="C2" linkIndex="10" dir="s" state="O"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="2" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_12_0" dir="r" state="m"/>
    <connection from="C1D1" to="D1right1" fromLane="1" toLane="1" via=":D1_13_0" dir="s" state="m"/>
    <connection from="C1D1" to="D1right1" fromLane="2" toLane="2" via=":D1_13_1" dir="s" state="m"/>
    <connection from="C1D1" to="D1D2" fromLane="2" toLane="2" via=":D1_15_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_5_0" tl="B2" linkIndex="5" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="2" toLane="2" via=":B2_5_1" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="2" toLane="2" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="2" toLane="2" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="C2C1" to="C1D1" fromLane="2" toLane="2" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_8_0" dir="r" state="M"/>
    <connection from="C2C3" to="C3top2" fromLane="1" toLane="1" via=":C3_9_0" dir="s" state="M"/>
    <connection from="C2C3" to="C3top2" fromLane="2" toLane="2" via=":C3_9_1" dir="s" state="M"/>
    <connection from="C2C3" to="C3B3" fromLane="2" toLane="2" via=":C3_11_0" dir="l" state="m"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_12_0" dir="r" state="m"/>
    <connection from="C2D2" to="D2right2" fromLane="1" toLane="1" via=":D2_13_0" dir="s" state="m"/>
    <connection from="C2D2" to="D2right2" fromLane="2" toLane="2" via=":D2_13_1" dir="s" state="m"/>
    <connection from="C2D2" to="D2D3" fromLane="2" toLane="2" via=":D2_15_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3top1" fromLane="1" toLane="1" via=":B3_4_0" dir="r" state="m"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_5_0" dir="s" state="m"/>
    <connection from="C3B3" to="B3A3" fromLane="2" toLane="2" via=":B3_5_1" dir="s" state="m"/>
    <connection from="C3B3" to="B3B2" fromLane="2" toLane="2" via=":B3_7_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="2" toLane="2" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="C3C2" to="C2D2" fromLane="2" toLane="2" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_12_0" dir="r" state="m"/>
    <connection from="C3D3" to="D3right3" fromLane="1" toLane="1" via=":D3_13_0" dir="s" state="m"/>
    <connection from="C3D3" to="D3right3" fromLane="2" toLane="2" via=":D3_13_1" dir="s" state="m"/>
    <connection from="C3D3" to="D3top3" fromLane="2" toLane="2" via=":D3_15_0" dir="l" state="m"/>
    <connection from="D0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_4_0" dir="r" state="m"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_5_0" dir="s" state="m"/>
    <connection from="D0C0" to="C0B0" fromLane="2" toLane="2" via=":C0_5_1" dir="s" state="m"/>
    <connection from="D0C0" to="C0bottom2" fromLane="2" toLane="2" via=":C0_7_0" dir="l" state="m"/>
    <connection from="D0D1" to="D1right1" fromLane="1" toLane="1" via=":D1_8_0" dir="r" state="M"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_9_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1D2" fromLane="2" toLane="2" via=":D1_9_1" dir="s" state="M"/>
    <connection from="D0D1" to="D1C1" fromLane="2" toLane="2" via=":D1_11_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="2" toLane="2" via=":C1_5_1" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="2" toLane="2" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_0" dir="r" state="M"/>
    <connection from="D1D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_1_0" dir="s" state="M"/>
    <connection from="D1D0" to="D0bottom3" fromLane="2" toLane="2" via=":D0_1_1" dir="s" state="M"/>
    <connection from="D1D0" to="D0right0" fromLane="2" toLane="2" via=":D0_3_0" dir="l" state="m"/>
    <connection from="D1D2" to="D2right2" fromLane="1" toLane="1" via=":D2_8_0" dir="r" state="M"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_9_0" dir="s" state="M"/>
    <connection from="D1D2" to="D2D3" fromLane="2" toLane="2" via=":D2_9_1" dir="s" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="2" toLane="2" via=":D2_11_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_0" tl="C2" linkIndex="5" dir="s" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="2" toLane="2" via=":C2_5_1" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="2" toLane="2" via=":C2_7_0" tl="C2" linkIndex="7" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="1" toLane="1" via=":D1_0_0" dir="r" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_0" dir="s" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="2" toLane="2" via=":D1_1_1" dir="s" state="M"/>
    <connection from="D2D1" to="D1right1" fromLane="2" toLane="2" via=":D1_3_0" dir="l" state="m"/>
    <connection from="D2D3" to="D3right3" fromLane="1" toLane="1" via=":D3_8_0" dir="r" state="M"/>
    <connection from="D2D3" to="D3top3" fromLane="1" toLane="1" via=":D3_9_0" dir="s" state="M"/>
    <connection from="D2D3" to="D3top3" fromLane="2" toLane="2" via=":D3_9_1" dir="s" state="M"/>
    <connection from="D2D3" to="D3C3" fromLane="2" toLane="2" via=":D3_11_0" dir="l" state="m"/>
    <connection from="D3C3" to="C3top2" fromLane="1" toLane="1" via=":C3_4_0" dir="r" state="m"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_5_0" dir="s" state="m"/>
    <connection from="D3C3" to="C3B3" fromLane="2" toLane="2" via=":C3_5_1" dir="s" state="m"/>
    <connection from="D3C3" to="C3C2" fromLane="2" toLane="2" via=":C3_7_0" dir="l" state="m"/>
    <connection from="D3D2" to="D2C2" fromLane="1" toLane="1" via=":D2_0_0" dir="r" state="M"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_0" dir="s" state="M"/>
    <connection from="D3D2" to="D2D1" fromLane="2" toLane="2" via=":D2_1_1" dir="s" state="M"/>
    <connection from="D3D2" to="D2right2" fromLane="2" toLane="2" via=":D2_3_0" dir="l" state="m"/>
    <connection from="bottom0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_8_0" dir="r" state="M"/>
    <connection from="bottom0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_9_0" dir="s" state="M"/>
    <connection from="bottom0A0" to="A0A1" fromLane="2" toLane="2" via=":A0_9_1" dir="s" state="M"/>
    <connection from="bottom0A0" to="A0left0" fromLane="2" toLane="2" via=":A0_11_0" dir="l" state="m"/>
    <connection from="bottom1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_8_0" dir="r" state="M"/>
    <connection from="bottom1B0" to="B0B1" fromLane="1" toLane="1" via=":B0_9_0" dir="s" state="M"/>
    <connection from="bottom1B0" to="B0B1" fromLane="2" toLane="2" via=":B0_9_1" dir="s" state="M"/>
    <connection from="bottom1B0" to="B0A0" fromLane="2" toLane="2" via=":B0_11_0" dir="l" state="m"/>
    <connection from="bottom2C0" to="C0D0" fromLane="1" toLane="1" via=":C0_8_0" dir="r" state="M"/>
    <connection from="bottom2C0" to="C0C1" fromLane="1" toLane="1" via=":C0_9_0" dir="s" state="M"/>
    <connection from="bottom2C0" to="C0C1" fromLane="2" toLane="2" via=":C0_9_1" dir="s" state="M"/>
    <connection from="bottom2C0" to="C0B0" fromLane="2" toLane="2" via=":C0_11_0" dir="l" state="m"/>
    <connection from="bottom3D0" to="D0right0" fromLane="1" toLane="1" via=":D0_8_0" dir="r" state="M"/>
    <connection from="bottom3D0" to="D0D1" fromLane="1" toLane="1" via=":D0_9_0" dir="s" state="M"/>
    <connection from="bottom3D0" to="D0D1" fromLane="2" toLane="2" via=":D0_9_1" dir="s" state="M"/>
    <connection from="bottom3D0" to="D0C0" fromLane="2" toLane="2" via=":D0_11_0" dir="l" state="m"/>
    <connection from="left0A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_12_0" dir="r" state="m"/>
    <connection from="left0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_13_0" dir="s" state="m"/>
    <connection from="left0A0" to="A0B0" fromLane="2" toLane="2" via=":A0_13_1" dir="s" state="m"/>
    <connection from="left0A0" to="A0A1" fromLane="2" toLane="2" via=":A0_15_0" dir="l" state="m"/>
    <connection from="left1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_12_0" dir="r" state="m"/>
    <connection from="left1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_13_0" dir="s" state="m"/>
    <connection from="left1A1" to="A1B1" fromLane="2" toLane="2" via=":A1_13_1" dir="s" state="m"/>
    <connection from="left1A1" to="A1A2" fromLane="2" toLane="2" via=":A1_15_0" dir="l" state="m"/>
    <connection from="left2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_12_0" dir="r" state="m"/>
    <connection from="left2A2" to="A2B2" fromLane="1" toLane="1" via=":A2_13_0" dir="s" state="m"/>
    <connection from="left2A2" to="A2B2" fromLane="2" toLane="2" via=":A2_13_1" dir="s" state="m"/>
    <connection from="left2A2" to="A2A3" fromLane="2" toLane="2" via=":A2_15_0" dir="l" state="m"/>
    <connection from="left3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_12_0" dir="r" state="m"/>
    <connection from="left3A3" to="A3B3" fromLane="1" toLane="1" via=":A3_13_0" dir="s" state="m"/>
    <connection from="left3A3" to="A3B3" fromLane="2" toLane="2" via=":A3_13_1" dir="s" state="m"/>
    <connection from="left3A3" to="A3top0" fromLane="2" toLane="2" via=":A3_15_0" dir="l" state="m"/>
    <connection from="right0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_4_0" dir="r" state="m"/>
    <connection from="right0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_5_0" dir="s" state="m"/>
    <connection from="right0D0" to="D0C0" fromLane="2" toLane="2" via=":D0_5_1" dir="s" state="m"/>
    <connection from="right0D0" to="D0bottom3" fromLane="2" toLane="2" via=":D0_7_0" dir="l" state="m"/>
    <connection from="right1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_4_0" dir="r" state="m"/>
    <connection from="right1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_5_0" dir="s" state="m"/>
    <connection from="right1D1" to="D1C1" fromLane="2" toLane="2" via=":D1_5_1" dir="s" state="m"/>
    <connection from="right1D1" to="D1D0" fromLane="2" toLane="2" via=":D1_7_0" dir="l" state="m"/>
    <connection from="right2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_4_0" dir="r" state="m"/>
    <connection from="right2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_5_0" dir="s" state="m"/>
    <connection from="right2D2" to="D2C2" fromLane="2" toLane="2" via=":D2_5_1" dir="s" state="m"/>
    <connection from="right2D2" to="D2D1" fromLane="2" toLane="2" via=":D2_7_0" dir="l" state="m"/>
    <connection from="right3D3" to="D3top3" fromLane="1" toLane="1" via=":D3_4_0" dir="r" state="m"/>
    <connection from="right3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_5_0" dir="s" state="m"/>
    <connection from="right3D3" to="D3C3" fromLane="2" toLane="2" via=":D3_5_1" dir="s" state="m"/>
    <connection from="right3D3" to="D3D2" fromLane="2" toLane="2" via=":D3_7_0" dir="l" state="m"/>
    <connection from="top0A3" to="A3left3" fromLane="1" toLane="1" via=":A3_0_0" dir="r" state="M"/>
    <connection from="top0A3" to="A3A2" fromLane="1" toLane="1" via=":A3_1_0" dir="s" state="M"/>
    <connection from="top0A3" to="A3A2" fromLane="2" toLane="2" via=":A3_1_1" dir="s" state="M"/>
    <connection from="top0A3" to="A3B3" fromLane="2" toLane="2" via=":A3_3_0" dir="l" state="m"/>
    <connection from="top1B3" to="B3A3" fromLane="1" toLane="1" via=":B3_0_0" dir="r" state="M"/>
    <connection from="top1B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_0" dir="s" state="M"/>
    <connection from="top1B3" to="B3B2" fromLane="2" toLane="2" via=":B3_1_1" dir="s" state="M"/>
    <connection from="top1B3" to="B3C3" fromLane="2" toLane="2" via=":B3_3_0" dir="l" state="m"/>
    <connection from="top2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_0_0" dir="r" state="M"/>
    <connection from="top2C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_0" dir="s" state="M"/>
    <connection from="top2C3" to="C3C2" fromLane="2" toLane="2" via=":C3_1_1" dir="s" state="M"/>
    <connection from="top2C3" to="C3D3" fromLane="2" toLane="2" via=":C3_3_0" dir="l" state="m"/>
    <connection from="top3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_0_0" dir="r" state="M"/>
    <connection from="top3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_1_0" dir="s" state="M"/>
    <connection from="top3D3" to="D3D2" fromLane="2" toLane="2" via=":D3_1_1" dir="s" state="M"/>
    <connection from="top3D3" to="D3right3" fromLane="2" toLane="2" via=":D3_3_0" dir="l" state="m"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0_3" to="A0B0" fromLane="0" toLane="2" via=":A0_16_0" dir="l" state="m"/>
    <connection from=":A0_16" to="A0B0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_4" to="A0A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0_7" to="A0bottom0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_8" to="A0B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0_11" to="A0left0" fromLane="0" toLane="2" via=":A0_17_0" dir="l" state="m"/>
    <connection from=":A0_17" to="A0left0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_12" to="A0bottom0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A0_13" to="A0B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_13" to="A0B0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0_15" to="A0A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="2" via=":A1_16_0" dir="l" state="m"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_4" to="A1A2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_5" to="A1left1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_5" to="A1left1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_7" to="A1A0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_11" to="A1left1" fromLane="0" toLane="2" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1left1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_12" to="A1A0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_15" to="A1A2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A2_0" to="A2left2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_3" to="A2B2" fromLane="0" toLane="2" via=":A2_16_0" dir="l" state="m"/>
    <connection from=":A2_16" to="A2B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A2_4" to="A2A3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A2_5" to="A2left2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_5" to="A2left2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_7" to="A2A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A2_8" to="A2B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_11" to="A2left2" fromLane="0" toLane="2" via=":A2_17_0" dir="l" state="m"/>
    <connection from=":A2_17" to="A2left2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A2_12" to="A2A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_15" to="A2A3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A3_0" to="A3left3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A3_3" to="A3B3" fromLane="0" toLane="2" via=":A3_16_0" dir="l" state="m"/>
    <connection from=":A3_16" to="A3B3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A3_4" to="A3top0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A3_5" to="A3left3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_5" to="A3left3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A3_7" to="A3A2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A3_8" to="A3B3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A3_9" to="A3top0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_9" to="A3top0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A3_11" to="A3left3" fromLane="0" toLane="2" via=":A3_17_0" dir="l" state="m"/>
    <connection from=":A3_17" to="A3left3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A3_12" to="A3A2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A3_13" to="A3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_13" to="A3B3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A3_15" to="A3top0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_3" to="B0C0" fromLane="0" toLane="2" via=":B0_16_0" dir="l" state="m"/>
    <connection from=":B0_16" to="B0C0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_4" to="B0B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_7" to="B0bottom1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_8" to="B0C0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_11" to="B0A0" fromLane="0" toLane="2" via=":B0_17_0" dir="l" state="m"/>
    <connection from=":B0_17" to="B0A0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_12" to="B0bottom1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_15" to="B0B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="2" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="2" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="2" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="2" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="2" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="2" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="2" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2A2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="2" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="2" via=":B3_16_0" dir="l" state="m"/>
    <connection from=":B3_16" to="B3C3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_4" to="B3top1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_9" to="B3top1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_9" to="B3top1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_11" to="B3A3" fromLane="0" toLane="2" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3A3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_12" to="B3B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_15" to="B3top1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_3" to="C0D0" fromLane="0" toLane="2" via=":C0_16_0" dir="l" state="m"/>
    <connection from=":C0_16" to="C0D0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_7" to="C0bottom2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C0_8" to="C0D0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_11" to="C0B0" fromLane="0" toLane="2" via=":C0_17_0" dir="l" state="m"/>
    <connection from=":C0_17" to="C0B0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C0_12" to="C0bottom2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_13" to="C0D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_13" to="C0D0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_15" to="C0C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="2" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="2" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1C0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="2" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="2" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="2" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="2" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="2" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="2" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2C3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="2" via=":C3_16_0" dir="l" state="m"/>
    <connection from=":C3_16" to="C3D3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C3_4" to="C3top2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C3_8" to="C3D3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C3_9" to="C3top2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_9" to="C3top2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_11" to="C3B3" fromLane="0" toLane="2" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3B3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C3_12" to="C3C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_15" to="C3top2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D0_3" to="D0right0" fromLane="0" toLane="2" via=":D0_16_0" dir="l" state="m"/>
    <connection from=":D0_16" to="D0right0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D0_4" to="D0D1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D0_7" to="D0bottom3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D0_8" to="D0right0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D0_11" to="D0C0" fromLane="0" toLane="2" via=":D0_17_0" dir="l" state="m"/>
    <connection from=":D0_17" to="D0C0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D0_12" to="D0bottom3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D0_13" to="D0right0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_13" to="D0right0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D0_15" to="D0D1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_3" to="D1right1" fromLane="0" toLane="2" via=":D1_16_0" dir="l" state="m"/>
    <connection from=":D1_16" to="D1right1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_7" to="D1D0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D1_8" to="D1right1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_11" to="D1C1" fromLane="0" toLane="2" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D1_12" to="D1D0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D1_13" to="D1right1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_13" to="D1right1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_3" to="D2right2" fromLane="0" toLane="2" via=":D2_16_0" dir="l" state="m"/>
    <connection from=":D2_16" to="D2right2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D2_8" to="D2right2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_11" to="D2C2" fromLane="0" toLane="2" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2C2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D2_12" to="D2D1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D2_13" to="D2right2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_13" to="D2right2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_15" to="D2D3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_3" to="D3right3" fromLane="0" toLane="2" via=":D3_16_0" dir="l" state="m"/>
    <connection from=":D3_16" to="D3right3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D3_4" to="D3top3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D3_8" to="D3right3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D3_9" to="D3top3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_9" to="D3top3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_11" to="D3C3" fromLane="0" toLane="2" via=":D3_17_0" dir="l" state="m"/>
    <connection from=":D3_17" to="D3C3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D3_12" to="D3D2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D3_13" to="D3right3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_13" to="D3right3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_15" to="D3top3" fromLane="0" toLane="2" dir="l" state="M"/>

</net>
