<?xml version="1.0" encoding="UTF-8"?>
<!-- Traffic at signal_junction: north-south flows that use their green (0-30 s of each 72 s cycle) and
     east-west flows (oncoming for an ego from the west) that use theirs (36-66 s), some turning. -->
<routes>
    <vType id="car" accel="2.6" decel="4.5" sigma="0.2" length="4.5" width="1.8" maxSpeed="20.0" speedFactor="1.0" speedDev="0.05"/>
    <route id="NS" edges="n_in s_out"/>
    <route id="SN" edges="s_in n_out"/>
    <route id="EW" edges="e_in w_out"/>
    <route id="ES" edges="e_in s_out"/>
    <route id="WE" edges="w_in e_out"/>
    <route id="SW" edges="s_in w_out"/>
    <flow id="f_NS"  type="car" route="NS" begin="0" end="600" period="4"  departLane="best" departSpeed="max"/>
    <flow id="f_SN"  type="car" route="SN" begin="0" end="600" period="5"  departLane="best" departSpeed="max"/>
    <flow id="f_EW"  type="car" route="EW" begin="1" end="600" period="4"  departLane="best" departSpeed="max"/>
    <flow id="f_SW"  type="car" route="SW" begin="2" end="600" period="15" departLane="best" departSpeed="max"/>
    <flow id="f_ES"  type="car" route="ES" begin="3" end="600" period="20" departLane="best" departSpeed="max"/>
    <flow id="f_WE"  type="car" route="WE" begin="8" end="600" period="9"  departLane="best" departSpeed="max"/>
</routes>
