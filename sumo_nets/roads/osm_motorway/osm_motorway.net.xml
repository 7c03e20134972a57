<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T07:09:06.797257+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <type-files value="osmNetconvert.typ.xml"/>
        <osm-files value="osm_motorway.osm.xml"/>
    </input>

    <output>
        <output-file value="osm_motorway.net.xml"/>
        <output.street-names value="true"/>
        <output.original-names value="true"/>
    </output>

    <projection>
        <proj.utm value="true"/>
    </projection>

    <processing>
        <geometry.remove value="true"/>
        <roundabouts.guess value="true"/>
    </processing>

    <tls_building>
        <tls.discard-simple value="true"/>
        <tls.join value="true"/>
        <tls.guess-signals value="true"/>
    </tls_building>

    <ramp_guessing>
        <ramps.guess value="true"/>
    </ramp_guessing>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.join value="true"/>
        <junctions.corner-detail value="5"/>
    </junctions>

    <formats>
        <osm.elevation value="true"/>
    </formats>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-686121.49,-5330430.20" convBoundary="0.00,0.00,2950.49,795.63" origBoundary="11.500000,48.099928,11.539930,48.106213" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.service" priority="1" numLanes="1" speed="5.56" allow="pedestrian delivery bicycle" oneway="0"/>

    <edge id=":1024_0" function="internal">
        <lane id=":1024_0_0" index="0" allow="delivery" speed="20.83" length="14.42" shape="697.64,93.81 701.90,95.40 705.26,96.07 708.32,96.35 711.67,96.77"/>
    </edge>
    <edge id=":1024_1" function="internal">
        <lane id=":1024_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="14.37" shape="697.64,93.81 710.42,100.47"/>
        <lane id=":1024_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="14.37" shape="696.32,96.73 709.03,103.35"/>
    </edge>
    <edge id=":1080_0" function="internal">
        <lane id=":1080_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.24" shape="2136.53,514.46 2139.02,514.40 2140.72,513.56 2142.41,512.75 2144.89,512.76"/>
        <lane id=":1080_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.24" shape="2136.53,514.46 2144.36,515.92"/>
        <lane id=":1080_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="8.24" shape="2135.94,517.61 2143.83,519.08"/>
    </edge>
    <edge id=":1092_0" function="internal">
        <lane id=":1092_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.77" length="2.64" shape="2428.48,600.61 2430.99,601.42"/>
    </edge>
    <edge id=":1092_1" function="internal">
        <lane id=":1092_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2.96" shape="2427.40,603.62 2430.10,604.56"/>
        <lane id=":1092_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="2.96" shape="2426.33,606.64 2429.23,607.64"/>
    </edge>

    <edge id="100" from="1000" to="1024" priority="14" type="highway.motorway" spreadType="center" shape="0.53,0.00 29.12,0.85 57.86,1.81 91.81,2.96 117.34,3.72 150.95,4.83 179.69,5.75 207.34,6.62 240.97,7.70 267.14,8.64 300.45,9.74 327.54,10.59 357.80,11.62 390.76,13.56 424.22,16.82 448.67,20.07 479.46,25.11 512.27,31.75 544.28,39.58 570.58,46.92 598.23,55.45 631.07,67.32 652.36,75.68 686.16,90.37 692.74,93.35">
        <lane id="100_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="709.15" shape="0.58,-1.60 29.17,-0.75 57.91,0.21 91.86,1.36 117.39,2.12 151.00,3.23 179.74,4.15 207.39,5.02 241.02,6.10 267.19,7.04 300.50,8.14 327.59,8.99 357.87,10.02 390.88,11.96 424.40,15.23 448.90,18.49 479.75,23.54 512.62,30.19 544.69,38.03 571.03,45.38 598.74,53.93 631.63,65.82 652.97,74.20 686.81,88.91 697.64,93.81">
            <param key="origId" value="100"/>
        </lane>
        <lane id="100_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="709.15" shape="0.48,1.60 29.07,2.45 57.81,3.41 91.76,4.56 117.29,5.32 150.90,6.43 179.64,7.35 207.29,8.22 240.92,9.30 267.09,10.24 300.40,11.34 327.49,12.19 357.73,13.22 390.64,15.16 424.04,18.41 448.44,21.65 479.17,26.68 511.92,33.31 543.87,41.13 570.13,48.46 597.72,56.97 630.51,68.82 651.75,77.16 685.51,91.83 696.32,96.73">
            <param key="origId" value="100"/>
        </lane>
        <param key="ref" value="A 99"/>
    </edge>
    <edge id="101" from="1024" to="1080" priority="14" type="highway.motorway" spreadType="center" shape="692.74,93.35 735.26,114.79 761.54,129.51 788.59,145.96 817.76,163.90 838.90,177.15 867.20,194.69 892.99,210.66 916.77,225.41 943.57,241.81 965.79,255.65 991.27,271.46 994.60,273.68 1016.78,290.84,0.97 1043.52,311.44,2.15 1065.89,327.85,3.13 1089.81,343.98,4.15 1116.91,360.92,5.27 1141.64,375.37,6.29 1159.36,385.05,7.00 1166.76,388.90,7.00 1196.92,403.62,7.00 1223.52,415.45,7.00 1247.65,425.29,7.00 1278.16,436.59,7.00 1306.09,445.65,7.00 1337.29,454.64,7.00 1365.09,461.71,7.00 1390.68,467.25,7.00 1425.49,473.35,7.00 1441.21,475.77,7.00 1448.13,476.59,6.76 1480.12,480.18,5.62 1512.73,482.76,4.48 1537.84,484.88,3.60 1570.51,487.38,2.45 1596.76,489.53,1.53 1631.79,492.26,0.30 1662.59,494.68 1690.83,496.93 1723.23,499.56 1748.81,501.51 1781.80,504.20 1810.96,506.54 1839.46,508.79 1839.73,508.80 1868.30,506.04 1901.34,502.88 1932.45,501.06 1959.01,500.23 1990.93,500.38 2016.34,501.34 2051.88,503.90 2081.53,507.22 2114.28,511.93 2140.17,516.77">
        <lane id="101_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1527.53" shape="710.42,100.47 736.01,113.38 762.35,128.13 789.42,144.60 818.60,162.54 839.75,175.79 868.04,193.33 893.83,209.30 917.61,224.05 944.41,240.45 966.63,254.29 992.14,270.11 995.53,272.38 1017.76,289.57,0.97 1044.48,310.16,2.15 1066.81,326.54,3.13 1090.68,342.64,4.15 1117.74,359.55,5.27 1142.43,373.98,6.29 1160.11,383.64,7.00 1167.48,387.47,7.00 1197.60,402.17,7.00 1224.15,413.98,7.00 1248.23,423.80,7.00 1278.68,435.08,7.00 1306.56,444.12,7.00 1337.71,453.10,7.00 1365.46,460.15,7.00 1390.99,465.68,7.00 1425.75,471.77,7.00 1441.43,474.18,7.00 1448.31,475.00,6.76 1480.27,478.59,5.62 1512.86,481.17,4.48 1537.97,483.29,3.60 1570.64,485.78,2.45 1596.89,487.94,1.53 1631.91,490.66,0.30 1662.72,493.08 1690.96,495.34 1723.36,497.96 1748.94,499.91 1781.93,502.61 1811.09,504.95 1839.59,507.19 1868.15,504.45 1901.22,501.28 1932.38,499.46 1958.99,498.63 1990.96,498.78 2016.43,499.74 2052.03,502.31 2081.73,505.63 2114.54,510.35 2136.53,514.46">
            <param key="origId" value="101 102 103"/>
        </lane>
        <lane id="101_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="1527.53" shape="709.03,103.35 734.51,116.20 760.73,130.89 787.76,147.32 816.92,165.26 838.05,178.51 866.36,196.05 892.15,212.02 915.93,226.77 942.73,243.17 964.95,257.01 990.40,272.81 993.67,274.98 1015.80,292.11,0.97 1042.56,312.72,2.15 1064.97,329.16,3.13 1088.94,345.32,4.15 1116.08,362.29,5.27 1140.85,376.76,6.29 1158.61,386.46,7.00 1166.04,390.33,7.00 1196.24,405.07,7.00 1222.89,416.92,7.00 1247.07,426.78,7.00 1277.64,438.10,7.00 1305.62,447.18,7.00 1336.87,456.18,7.00 1364.72,463.27,7.00 1390.37,468.82,7.00 1425.23,474.93,7.00 1440.99,477.36,7.00 1447.95,478.18,6.76 1479.97,481.77,5.62 1512.60,484.35,4.48 1537.71,486.47,3.60 1570.38,488.98,2.45 1596.63,491.12,1.53 1631.67,493.86,0.30 1662.46,496.28 1690.70,498.52 1723.10,501.16 1748.68,503.11 1781.67,505.79 1810.83,508.13 1839.33,510.39 1839.78,510.40 1868.45,507.63 1901.46,504.48 1932.52,502.66 1959.03,501.83 1990.90,501.98 2016.25,502.94 2051.73,505.49 2081.33,508.81 2114.02,513.51 2135.94,517.61">
            <param key="origId" value="101 102 103"/>
        </lane>
        <param key="ref" value="A 99"/>
    </edge>
    <edge id="104" from="1080" to="1092" priority="14" type="highway.motorway" spreadType="center" shape="2140.44,515.19 2142.97,515.62 2168.57,521.20 2198.78,528.80 2230.16,537.81 2253.92,545.60 2285.89,556.26 2312.06,565.04 2340.13,574.48 2368.20,583.89 2402.01,595.23 2425.74,603.03 2428.66,604.07">
        <lane id="104_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="296.51" shape="2144.89,512.76 2169.30,518.09 2199.61,525.71 2231.10,534.75 2254.93,542.56 2286.90,553.23 2313.08,562.01 2341.15,571.45 2369.22,580.86 2403.02,592.19 2426.75,599.99 2428.48,600.61">
            <param key="origId" value="104"/>
        </lane>
        <lane id="104_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="296.51" shape="2144.36,515.92 2168.57,521.20 2198.78,528.80 2230.16,537.81 2253.92,545.60 2285.89,556.26 2312.06,565.04 2340.13,574.48 2368.20,583.89 2402.01,595.23 2425.74,603.03 2427.40,603.62">
            <param key="origId" value="104"/>
        </lane>
        <lane id="104_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="296.51" shape="2143.83,519.08 2167.83,524.32 2197.94,531.90 2229.22,540.87 2252.92,548.64 2284.87,559.30 2311.04,568.08 2339.11,577.52 2367.18,586.93 2401.01,598.27 2424.74,606.07 2426.33,606.64">
            <param key="origId" value="104"/>
        </lane>
        <param key="ref" value="A 99"/>
    </edge>
    <edge id="105" from="1092" to="1110" priority="14" type="highway.motorway" spreadType="center" shape="2428.12,605.58 2454.55,614.44 2484.26,624.37 2516.42,635.19 2538.90,642.69 2570.23,653.19 2599.44,662.84 2630.49,673.40 2658.44,682.68 2687.38,692.28 2711.35,700.53 2740.81,710.33 2769.02,719.69 2801.43,730.61 2830.41,740.29 2852.83,747.82 2881.50,757.38 2910.37,767.05 2950.49,780.48">
        <lane id="105_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="549.24" shape="2430.10,604.56 2455.06,612.92 2484.77,622.85 2516.93,633.67 2539.41,641.17 2570.74,651.67 2599.95,661.32 2631.00,671.88 2658.94,681.16 2687.89,690.76 2711.86,699.01 2741.31,708.81 2769.53,718.17 2801.94,729.09 2830.92,738.77 2853.34,746.30 2882.01,755.86 2910.88,765.53 2951.00,778.96">
            <param key="origId" value="105"/>
        </lane>
        <lane id="105_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="549.24" shape="2429.23,607.64 2454.04,615.96 2483.75,625.89 2515.91,636.71 2538.39,644.21 2569.72,654.71 2598.93,664.36 2629.98,674.92 2657.94,684.20 2686.87,693.80 2710.84,702.05 2740.31,711.85 2768.51,721.21 2800.92,732.13 2829.90,741.81 2852.32,749.34 2880.99,758.90 2909.86,768.57 2949.98,782.00">
            <param key="origId" value="105"/>
        </lane>
        <param key="ref" value="A 99"/>
    </edge>
    <edge id="106" from="1219" to="1111" priority="14" type="highway.motorway" spreadType="center" shape="2945.28,795.63 2918.35,786.49 2892.19,777.82 2863.54,768.13 2834.16,758.47 2802.89,747.97 2777.11,739.33 2748.19,729.56 2724.79,721.80 2690.75,710.52 2664.57,701.63 2639.27,693.15 2610.70,683.62 2577.01,672.23 2549.84,663.27 2519.19,652.96 2493.00,644.19 2463.22,634.23 2434.38,624.54 2406.15,615.21 2380.64,606.52 2353.64,597.55 2324.88,587.93 2290.64,576.51 2262.76,567.19 2235.03,557.74 2210.24,550.28 2176.42,541.17 2147.93,534.63 2117.98,528.81 2090.81,524.59 2061.88,520.98 2033.90,518.42 2004.91,516.74 1976.07,516.08 1942.49,516.59 1917.74,517.85 1885.66,520.46 1854.34,523.37 1839.61,524.75 1822.08,523.40 1795.59,521.31 1762.92,518.67 1732.35,516.39 1705.61,514.20 1669.95,511.21 1646.71,509.55 1613.00,506.70,0.92 1580.76,504.24,2.05 1553.66,502.13,3.00 1525.17,499.86,3.99 1489.42,497.00,5.25 1461.18,494.29,6.23 1439.15,491.50,7.00 1429.23,490.08,7.00 1401.84,485.57,7.00 1370.93,479.40,7.00 1343.77,472.92,7.00 1312.97,464.48,7.00 1287.69,456.63,7.00 1255.54,445.49,7.00 1227.41,434.44,7.00 1198.61,422.10,7.00 1170.22,408.54,7.00 1151.90,399.27,7.00 1144.17,395.07,6.70 1117.26,379.92,5.63 1092.31,364.73,4.62 1068.91,349.26,3.65 1041.56,330.04,2.49 1018.43,312.34,1.48 998.83,297.23,0.61 985.41,286.83 972.54,278.77 945.49,261.97 920.76,246.60 898.01,232.62 867.16,213.39 846.97,200.99 816.16,181.90 795.53,169.05 768.97,152.57 745.28,138.62 713.14,121.16 689.05,109.29 663.74,97.78 631.56,84.56 603.94,74.38 580.24,66.60 550.75,57.84 524.58,51.01 489.61,43.26 461.14,38.09 436.11,34.34 407.16,31.04 373.67,28.36 341.45,26.96 312.65,25.99 286.61,25.23 250.71,24.13 222.36,23.27 191.14,22.10 167.96,21.31 136.41,20.34 108.04,19.49 70.66,18.22 44.15,17.36 15.01,16.43 0.00,15.92">
        <lane id="106_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3102.74" shape="2944.77,797.15 2917.84,788.01 2891.68,779.34 2863.03,769.65 2833.66,759.99 2802.38,749.49 2776.60,740.85 2747.68,731.08 2724.29,723.32 2690.24,712.04 2664.06,703.15 2638.76,694.67 2610.19,685.14 2576.50,673.75 2549.33,664.79 2518.68,654.48 2492.49,645.71 2462.71,635.75 2433.87,626.06 2405.64,616.73 2380.13,608.04 2353.13,599.07 2324.37,589.45 2290.13,578.03 2262.25,568.71 2234.54,559.26 2209.80,551.82 2176.03,542.72 2147.60,536.20 2117.70,530.39 2090.59,526.17 2061.71,522.57 2033.78,520.02 2004.85,518.34 1976.06,517.68 1942.54,518.19 1917.85,519.45 1885.80,522.05 1854.49,524.96 1839.62,526.36 1821.96,525.00 1795.46,522.90 1762.80,520.27 1732.23,517.99 1705.48,515.79 1669.83,512.81 1646.59,511.15 1612.87,508.29,0.92 1580.64,505.84,2.05 1553.53,503.73,3.00 1525.04,501.45,3.99 1489.28,498.59,5.25 1461.00,495.88,6.23 1438.94,493.09,7.00 1428.99,491.66,7.00 1401.55,487.14,7.00 1370.59,480.96,7.00 1343.37,474.47,7.00 1312.52,466.02,7.00 1287.19,458.15,7.00 1254.99,446.99,7.00 1226.80,435.92,7.00 1197.95,423.56,7.00 1169.51,409.98,7.00 1151.16,400.69,7.00 1143.40,396.47,6.70 1116.45,381.30,5.63 1091.45,366.08,4.62 1068.01,350.58,3.65 1040.61,331.33,2.49 1017.46,313.61,1.48 997.85,298.50,0.61 984.49,288.14 971.69,280.13 944.65,263.33 919.92,247.96 897.17,233.98 866.32,214.75 846.13,202.35 815.32,183.26 794.69,170.41 768.14,153.94 744.49,140.01 712.40,122.58 688.37,110.74 663.10,99.25 630.98,86.05 603.41,75.89 579.76,68.13 550.32,59.38 524.20,52.57 489.29,44.83 460.88,39.67 435.90,35.93 407.01,32.63 373.57,29.96 341.39,28.56 312.60,27.59 286.56,26.83 250.66,25.73 222.31,24.87 191.08,23.70 167.91,22.91 136.36,21.94 107.99,21.09 70.61,19.82 44.10,18.96 14.96,18.03 -0.05,17.52">
            <param key="origId" value="106 107 108"/>
        </lane>
        <lane id="106_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="33.33" length="3102.74" shape="2945.79,794.11 2918.86,784.97 2892.70,776.30 2864.05,766.61 2834.66,756.95 2803.40,746.45 2777.62,737.81 2748.70,728.04 2725.29,720.28 2691.26,709.00 2665.08,700.11 2639.78,691.63 2611.21,682.10 2577.52,670.71 2550.35,661.75 2519.70,651.44 2493.51,642.67 2463.73,632.71 2434.89,623.02 2406.66,613.69 2381.15,605.00 2354.15,596.03 2325.39,586.41 2291.15,574.99 2263.27,565.67 2235.52,556.22 2210.68,548.74 2176.81,539.62 2148.26,533.06 2118.26,527.23 2091.03,523.01 2062.05,519.39 2034.02,516.82 2004.97,515.14 1976.08,514.48 1942.44,514.99 1917.63,516.25 1885.52,518.87 1854.19,521.78 1839.60,523.14 1822.20,521.80 1795.72,519.72 1763.04,517.07 1732.47,514.79 1705.74,512.61 1670.07,509.61 1646.83,507.95 1613.13,505.11,0.92 1580.88,502.64,2.05 1553.79,500.53,3.00 1525.30,498.27,3.99 1489.56,495.41,5.25 1461.36,492.70,6.23 1439.36,489.91,7.00 1429.47,488.50,7.00 1402.13,484.00,7.00 1371.27,477.84,7.00 1344.17,471.37,7.00 1313.42,462.94,7.00 1288.19,455.11,7.00 1256.09,443.99,7.00 1228.02,432.96,7.00 1199.27,420.64,7.00 1170.93,407.10,7.00 1152.64,397.85,7.00 1144.94,393.67,6.70 1118.07,378.54,5.63 1093.17,363.38,4.62 1069.81,347.94,3.65 1042.51,328.75,2.49 1019.40,311.07,1.48 999.81,295.96,0.61 986.33,285.52 973.39,277.41 946.33,260.61 921.60,245.24 898.85,231.26 868.00,212.03 847.81,199.63 817.00,180.54 796.37,167.69 769.80,151.20 746.07,137.23 713.88,119.74 689.73,107.84 664.38,96.31 632.14,83.07 604.47,72.87 580.72,65.07 551.18,56.30 524.96,49.45 489.93,41.69 461.40,36.51 436.32,32.75 407.31,29.45 373.77,26.76 341.51,25.36 312.70,24.39 286.66,23.63 250.76,22.53 222.41,21.67 191.20,20.50 168.01,19.71 136.46,18.74 108.09,17.89 70.71,16.62 44.20,15.76 15.06,14.83 0.05,14.32">
            <param key="origId" value="106 107 108"/>
        </lane>
        <param key="ref" value="A 99"/>
    </edge>
    <edge id="109" from="1092" to="1230" priority="9" type="highway.motorway_link" spreadType="center" shape="2429.74,601.06 2453.74,607.86 2483.73,609.78 2513.74,608.11 2543.33,602.88 2572.08,594.14 2599.57,582.04 2625.41,566.75 2649.23,548.48 2670.68,527.49 2689.46,504.10 2705.30,478.63">
        <lane id="109_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="323.93" shape="2430.99,601.42 2453.74,607.86 2483.73,609.78 2513.74,608.11 2543.33,602.88 2572.08,594.14 2599.57,582.04 2625.41,566.75 2649.23,548.48 2670.68,527.49 2689.46,504.10 2705.30,478.63">
            <param key="origId" value="109"/>
        </lane>
    </edge>
    <edge id="110" from="1024" to="1236" priority="1" type="highway.service" spreadType="center" shape="692.74,93.35 720.33,98.33 748.29,96.00 774.68,86.53 797.71,70.57 820.75,54.61 843.78,38.65">
        <lane id="110_0" index="0" allow="pedestrian delivery bicycle" speed="8.33" length="148.96" shape="711.67,96.77 720.33,98.33 748.29,96.00 774.68,86.53 797.71,70.57 820.75,54.61 843.78,38.65">
            <param key="origId" value="110"/>
        </lane>
    </edge>

    <junction id="1000" type="dead_end" x="0.53" y="0.00" incLanes="" intLanes="" shape="0.43,3.20 0.63,-3.20"/>
    <junction id="1024" type="priority" x="692.74" y="93.35" incLanes="100_0 100_1" intLanes=":1024_0_0 :1024_1_0 :1024_1_1" shape="708.47,104.50 711.26,98.74 711.38,98.34 711.95,95.19 709.00,94.75 706.78,94.55 704.94,94.39 703.14,94.09 701.04,93.48 698.30,92.36 695.66,98.19">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1080" type="priority" x="2140.17" y="516.77" incLanes="101_0 101_1" intLanes=":1080_0_0 :1080_0_1 :1080_0_2" shape="2143.56,520.66 2145.15,511.18 2142.08,511.39 2141.00,511.99 2139.92,512.59 2138.60,512.97 2136.82,512.89 2135.64,519.18">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1092" type="priority" x="2428.12" y="605.58" incLanes="104_0 104_1 104_2" intLanes=":1092_0_0 :1092_1_0 :1092_1_1" shape="2428.79,609.18 2431.43,599.88 2429.02,599.11 2425.79,608.14">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1110" type="dead_end" x="2950.49" y="780.48" incLanes="105_0 105_1" intLanes="" shape="2951.51,777.45 2949.47,783.51"/>
    <junction id="1111" type="dead_end" x="0.00" y="15.92" incLanes="106_0 106_1" intLanes="" shape="-0.11,19.12 0.11,12.72"/>
    <junction id="1219" type="dead_end" x="2945.28" y="795.63" incLanes="" intLanes="" shape="2946.31,792.60 2944.25,798.66"/>
    <junction id="1230" type="dead_end" x="2705.30" y="478.63" incLanes="109_0" intLanes="" shape="2703.94,477.79 2706.66,479.47"/>
    <junction id="1236" type="dead_end" x="843.78" y="38.65" incLanes="110_0" intLanes="" shape="842.87,37.33 844.69,39.97"/>

    <connection from="100" to="110" fromLane="0" toLane="0" via=":1024_0_0" dir="R" state="M"/>
    <connection from="100" to="101" fromLane="0" toLane="0" via=":1024_1_0" dir="s" state="M"/>
    <connection from="100" to="101" fromLane="1" toLane="1" via=":1024_1_1" dir="s" state="M"/>
    <connection from="101" to="104" fromLane="0" toLane="0" via=":1080_0_0" dir="s" state="M"/>
    <connection from="101" to="104" fromLane="0" toLane="1" via=":1080_0_1" dir="s" state="M"/>
    <connection from="101" to="104" fromLane="1" toLane="2" via=":1080_0_2" dir="s" state="M"/>
    <connection from="104" to="109" fromLane="0" toLane="0" via=":1092_0_0" dir="s" state="M"/>
    <connection from="104" to="105" fromLane="1" toLane="0" via=":1092_1_0" dir="s" state="M"/>
    <connection from="104" to="105" fromLane="2" toLane="1" via=":1092_1_1" dir="s" state="M"/>

    <connection from=":1024_0" to="110" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1024_1" to="101" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1024_1" to="101" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1080_0" to="104" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1080_0" to="104" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1080_0" to="104" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1092_0" to="109" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1092_1" to="105" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1092_1" to="105" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
