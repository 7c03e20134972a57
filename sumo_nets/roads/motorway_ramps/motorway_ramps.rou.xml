<?xml version="1.0" encoding="UTF-8"?>
<!-- Background traffic on motorway_ramps: the main road's three lanes (the left ones faster than 100 km/h:
     speedFactor 1.0 on the 120 km/h limit), some leaving by the off-ramp, and the on-ramp;
     vehicles spread over m0 and m2 at t = 0 so that the road is not empty when an ego starts. -->
<routes>
    <vType id="truck" vClass="truck" accel="1.0" decel="4.0" sigma="0.2" length="12.0" width="2.5" maxSpeed="25.0" speedFactor="0.75" speedDev="0.0"/>
    <vType id="car"   accel="2.6" decel="4.5" sigma="0.2" length="4.5" width="1.8" maxSpeed="40.0" speedFactor="0.9" speedDev="0.05"/>
    <vType id="fast"  accel="3.0" decel="4.5" sigma="0.1" length="4.7" width="1.9" maxSpeed="45.0" speedFactor="1.0" speedDev="0.05" lcKeepRight="0.2"/>
    <route id="through" edges="m0 m1 m2 m3 m4 m5"/>
    <route id="exit"    edges="m0 m1 m2 m3 ramp_out"/>
    <route id="ramp"    edges="ramp_in m1 m2 m3 m4 m5"/>
    <route id="from_m2" edges="m2 m3 m4 m5"/>
    <!-- warm start: vehicles spread over m0 and m2 at t = 0 (random free positions, the run's seed) -->
    <flow id="warm_m0" type="car"  route="through" begin="0" end="1" number="14" departLane="random" departPos="random_free" departSpeed="desired"/>
    <flow id="warm_m2" type="fast" route="from_m2" begin="0" end="1" number="8"  departLane="random" departPos="random_free" departSpeed="desired"/>
    <flow id="trucks_right" type="truck" route="through" begin="0" end="300" period="14" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="ramp_cars"    type="car"   route="ramp"    begin="0" end="300" period="12" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cars_exit"    type="car"   route="exit"    begin="1" end="300" period="20" departLane="1" departSpeed="max" departPos="base"/>
    <flow id="cars_mid"     type="car"   route="through" begin="2" end="300" period="7"  departLane="1" departSpeed="max" departPos="base"/>
    <flow id="fast_left"    type="fast"  route="through" begin="4" end="300" period="6"  departLane="2" departSpeed="max" departPos="base"/>
</routes>
