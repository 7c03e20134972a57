<?xml version="1.0" encoding="UTF-8"?>
<!-- Light background traffic on urban_grid: cars across the grid in both directions of rows 1 and 2 and of
     columns B and C (SUMO routes each flow from its first to its last edge at run time), one every 12-20 s. -->
<routes>
    <vType id="car" accel="2.6" decel="4.5" sigma="0.3" length="4.5" width="1.8" maxSpeed="20.0" speedFactor="1.0" speedDev="0.1"/>
    <flow id="row1_east"  type="car" begin="0" end="600" period="14" from="left1A1"   to="D1right1"  departLane="best" departSpeed="max"/>
    <flow id="row1_west"  type="car" begin="3" end="600" period="16" from="right1D1"  to="A1left1"   departLane="best" departSpeed="max"/>
    <flow id="row2_east"  type="car" begin="5" end="600" period="18" from="left2A2"   to="D2right2"  departLane="best" departSpeed="max"/>
    <flow id="row2_west"  type="car" begin="1" end="600" period="15" from="right2D2"  to="A2left2"   departLane="best" departSpeed="max"/>
    <flow id="colB_north" type="car" begin="2" end="600" period="13" from="bottom1B0" to="B3top1"    departLane="best" departSpeed="max"/>
    <flow id="colB_south" type="car" begin="6" end="600" period="17" from="top1B3"    to="B0bottom1" departLane="best" departSpeed="max"/>
    <flow id="colC_north" type="car" begin="4" end="600" period="12" from="bottom2C0" to="C3top2"    departLane="best" departSpeed="max"/>
    <flow id="colC_south" type="car" begin="0" end="600" period="20" from="top2C3"    to="C0bottom2" departLane="best" departSpeed="max"/>
    <flow id="turn_NE"    type="car" begin="7" end="600" period="25" from="bottom1B0" to="D2right2"  departLane="best" departSpeed="max"/>
    <flow id="turn_WN"    type="car" begin="9" end="600" period="25" from="left1A1"   to="C3top2"    departLane="best" departSpeed="max"/>
</routes>
