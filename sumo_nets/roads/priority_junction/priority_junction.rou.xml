<?xml version="1.0" encoding="UTF-8"?>
<!-- Major-road traffic at priority_junction: both directions every few seconds (gaps of 2-6 s at 70 km/h),
     so that a vehicle from the minor road has to wait for a gap; a few minor-road vehicles. -->
<routes>
    <vType id="car" accel="2.6" decel="4.5" sigma="0.3" length="4.5" width="1.8" maxSpeed="25.0" speedFactor="1.0" speedDev="0.05"/>
    <route id="WE" edges="w_in e_out"/>
    <route id="EW" edges="e_in w_out"/>
    <route id="NS" edges="n_in s_out"/>
    <flow id="major_WE" type="car" route="WE" begin="0" end="600" probability="0.30" departSpeed="max"/>
    <flow id="major_EW" type="car" route="EW" begin="0" end="600" probability="0.30" departSpeed="max"/>
    <flow id="minor_NS" type="car" route="NS" begin="5" end="600" period="30"     departSpeed="max"/>
</routes>
