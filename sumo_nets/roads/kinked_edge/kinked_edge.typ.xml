<?xml version="1.0" encoding="UTF-8"?>
<!-- A two-lane one-way road: 3.5 m lanes, 100 km/h, motor vehicles. -->
<types>
    <type id="road" numLanes="2" speed="27.78" width="3.5" priority="8"
          disallow="pedestrian bicycle moped rail rail_urban rail_electric rail_fast tram ship aircraft drone cable_car subway container"/>
</types>
