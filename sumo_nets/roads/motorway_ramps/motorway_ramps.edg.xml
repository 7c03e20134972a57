<?xml version="1.0" encoding="UTF-8"?>
<!-- Types (motorway_ramps.typ.xml): motorway lanes 3.5 m at 120 km/h, ramps one 3.5 m lane at 80 km/h. Edge ids: m0..m5 along the motorway.
     The ramps' shapes end / start 10.5 m right of the motorway's left border, so that the ramp lane lines up
     with the acceleration / deceleration lane. m5's line is shifted 3.5 m to the right: its two lanes line up
     with m4's lanes 0 and 1 (the left lane ends). -->
<edges>
    <edge id="m0" from="start"   to="merge"   numLanes="3" type="motorway"/>
    <edge id="m1" from="merge"   to="acc_end" numLanes="4" type="motorway"/>
    <edge id="m2" from="acc_end" to="dec"     numLanes="3" type="motorway"/>
    <edge id="m3" from="dec"     to="diverge" numLanes="4" type="motorway"/>
    <edge id="m4" from="diverge" to="drop"    numLanes="3" type="motorway"/>
    <edge id="m5" from="drop"    to="end"     numLanes="2" type="motorway"
          shape="3300.00,-3.50 4300.00,-3.50"/>
    <edge id="ramp_in" from="ramp_in_start" to="merge" numLanes="1" type="motorway_link"
          shape="815.25,-103.03 1003.19,-34.62 1012.61,-31.33 1022.10,-28.27 1031.66,-25.45 1041.30,-22.87 1050.99,-20.53 1060.74,-18.43 1070.54,-16.58 1080.38,-14.97 1090.26,-13.60 1100.17,-12.49 1110.11,-11.62 1120.06,-11.00 1130.03,-10.62 1140.00,-10.50 1200.00,-10.50"/>
    <edge id="ramp_out" from="diverge" to="ramp_out_end" numLanes="1" type="motorway_link"
          shape="2550.00,-10.50 2590.00,-10.50 2599.35,-10.67 2608.68,-11.20 2617.99,-12.07 2627.26,-13.29 2636.48,-14.86 2645.63,-16.77 2654.70,-19.02 2663.69,-21.61 2672.57,-24.53 2681.34,-27.78 2689.97,-31.36 2698.47,-35.26 2706.82,-39.47 2715.00,-43.99 2888.21,-143.99"/>
</edges>
