<?xml version="1.0" encoding="UTF-8"?>
<!-- Major-road traffic at priority_junction. At t = 0 a platoon on each major approach is placed so that it
     reaches the junction 13-18 s later, when an ego that departs 60 m along s_in at 50 km/h arrives
     (13.1 s): the ego has to wait for it. Then both major directions with a departure probability of
     0.3 per second (gaps of a few seconds at 70 km/h), and a minor-road car every 30 s. -->
<routes>
    <vType id="car" accel="2.6" decel="4.5" sigma="0.3" length="4.5" width="1.8" maxSpeed="25.0" speedFactor="1.0" speedDev="0.0"/>
    <route id="WE" edges="w_in e_out"/>
    <route id="EW" edges="e_in w_out"/>
    <route id="NS" edges="n_in s_out"/>
    <vehicle id="platoon_WE_0" type="car" route="WE" depart="0" departPos="140" departSpeed="19.44"/>
    <vehicle id="platoon_WE_1" type="car" route="WE" depart="0" departPos="100" departSpeed="19.44"/>
    <vehicle id="platoon_WE_2" type="car" route="WE" depart="0" departPos="60"  departSpeed="19.44"/>
    <vehicle id="platoon_EW_0" type="car" route="EW" depart="0" departPos="125" departSpeed="19.44"/>
    <vehicle id="platoon_EW_1" type="car" route="EW" depart="0" departPos="85"  departSpeed="19.44"/>
    <flow id="major_WE" type="car" route="WE" begin="0" end="600" probability="0.30" departSpeed="max"/>
    <flow id="major_EW" type="car" route="EW" begin="0" end="600" probability="0.30" departSpeed="max"/>
    <flow id="minor_NS" type="car" route="NS" begin="5" end="600" period="30"     departSpeed="max"/>
</routes>
