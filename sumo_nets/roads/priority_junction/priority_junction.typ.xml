<?xml version="1.0" encoding="UTF-8"?>
<!-- A rural major road (one 3.5 m lane per direction, 70 km/h) and a minor road (3.25 m, 50 km/h):
     the priority values make the major road's links 'M' and the minor road's 'm' (yield). -->
<types>
    <type id="major" numLanes="1" speed="19.44" width="3.5" priority="10"
          disallow="pedestrian rail rail_urban rail_electric rail_fast tram ship aircraft drone cable_car subway container"/>
    <type id="minor" numLanes="1" speed="13.89" width="3.25" priority="4"
          disallow="pedestrian rail rail_urban rail_electric rail_fast tram ship aircraft drone cable_car subway container"/>
</types>
