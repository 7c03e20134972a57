<?xml version="1.0" encoding="UTF-8"?>
<!-- motorway_ramps: a 3-lane motorway (x east) with an on-ramp, a deceleration lane and off-ramp, and a lane drop.
     The motorway's edge geometry is its left border (netconvert's default spreadType "right"). -->
<nodes>
    <node id="start"    x="0.0"    y="0.0"/>
    <node id="merge"    x="1200.0" y="0.0"/>     <!-- on-ramp gore: the ramp becomes the acceleration lane -->
    <node id="acc_end"  x="1480.0" y="0.0"/>     <!-- the acceleration lane ends (280 m) -->
    <node id="dec"      x="2300.0" y="0.0"/>     <!-- the deceleration lane begins -->
    <node id="diverge"  x="2550.0" y="0.0"/>     <!-- the off-ramp leaves (deceleration lane 250 m) -->
    <node id="drop"     x="3300.0" y="0.0"/>     <!-- lane drop 3 -> 2 (the left lane ends) -->
    <node id="end"      x="4300.0" y="-3.5"/>
    <node id="ramp_in_start"  x="815.25"  y="-103.03"/>
    <node id="ramp_out_end"   x="2888.21" y="-143.99"/>
</nodes>
