<?xml version="1.0" encoding="UTF-8"?>
<!-- Traffic on osm_motorway: eastbound through (both lanes, the left one at up to 130 km/h), eastbound
     leaving by the off-ramp 109, westbound on 106; vehicles spread along the first edges at t = 0. -->
<routes>
    <vType id="truck" vClass="truck" accel="1.0" decel="4.0" sigma="0.2" length="12.0" width="2.5" maxSpeed="25.0" speedFactor="0.7" speedDev="0.0"/>
    <vType id="car"   accel="2.6" decel="4.5" sigma="0.2" length="4.5" width="1.8" maxSpeed="40.0" speedFactor="0.85" speedDev="0.05"/>
    <vType id="fast"  accel="3.0" decel="4.5" sigma="0.1" length="4.7" width="1.9" maxSpeed="45.0" speedFactor="1.05" speedDev="0.05" lcKeepRight="0.2"/>
    <route id="eb_through" edges="100 101 104 105"/>
    <route id="eb_exit"    edges="100 101 104 109"/>
    <route id="eb_from101" edges="101 104 105"/>
    <route id="wb"         edges="106"/>
    <flow id="warm_100" type="car"  route="eb_through" begin="0" end="1" number="8"  departLane="random" departPos="random_free" departSpeed="desired"/>
    <flow id="warm_101" type="fast" route="eb_from101" begin="0" end="1" number="10" departLane="random" departPos="random_free" departSpeed="desired"/>
    <flow id="warm_106" type="car"  route="wb"         begin="0" end="1" number="20" departLane="random" departPos="random_free" departSpeed="desired"/>
    <flow id="eb_trucks" type="truck" route="eb_through" begin="0" end="600" period="15" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="wb_cars"   type="car"   route="wb"         begin="0" end="600" period="6"  departLane="random" departSpeed="max" departPos="base"/>
    <flow id="eb_exit"   type="car"   route="eb_exit"    begin="1" end="600" period="18" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="eb_cars"   type="car"   route="eb_through" begin="2" end="600" period="8"  departLane="0" departSpeed="max" departPos="base"/>
    <flow id="eb_fast"   type="fast"  route="eb_through" begin="4" end="600" period="7"  departLane="1" departSpeed="max" departPos="base"/>
</routes>
