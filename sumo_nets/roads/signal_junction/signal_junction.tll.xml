<?xml version="1.0" encoding="UTF-8"?>
<!-- The junction's fixed-time program (cycle 72 s, offset 0): north-south green first, so that a vehicle
     arriving from the west at 50 km/h within the first 36 s meets red. Link indices (netconvert's order):
     0-3 n_in (right, straight x2, left), 4-7 e_in, 8-11 s_in, 12-15 w_in. Left turns ('g') yield to the
     oncoming straight traffic. -->
<tlLogics>
    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr" name="NS green"/>
        <phase duration="4"  state="yyyyrrrryyyyrrrr" name="NS yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg" name="EW green"/>
        <phase duration="4"  state="rrrryyyyrrrryyyy" name="EW yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>
</tlLogics>
