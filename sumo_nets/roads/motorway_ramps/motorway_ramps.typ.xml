<?xml version="1.0" encoding="UTF-8"?>
<!-- Road types: the motor-vehicle classes of the OSM typemap's highway.motorway (no pedestrians, bicycles, mopeds). -->
<types>
    <type id="motorway"      numLanes="3" speed="33.33" width="3.5" priority="10" oneway="true"
          disallow="pedestrian bicycle moped rail rail_urban rail_electric rail_fast tram drone aircraft scooter container wheelchair subway cable_car ship"/>
    <type id="motorway_link" numLanes="1" speed="22.22" width="3.5" priority="5" oneway="true"
          disallow="pedestrian bicycle moped rail rail_urban rail_electric rail_fast tram drone aircraft scooter container wheelchair subway cable_car ship"/>
</types>
