<?xml version="1.0" encoding="UTF-8"?>
<!-- An urban arterial: two 3.25 m lanes per direction at 50 km/h, no pedestrians on the carriageway. -->
<types>
    <type id="arterial" numLanes="2" speed="13.89" width="3.25" priority="8"
          disallow="pedestrian rail rail_urban rail_electric rail_fast tram ship aircraft drone cable_car subway container"/>
</types>
