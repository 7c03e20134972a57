<?xml version="1.0" encoding="UTF-8"?>
<!-- signal_junction: one signalised 4-arm junction at the origin, arms 300 m long. -->
<nodes>
    <node id="C" x="0.0"    y="0.0" type="traffic_light" tl="C"/>
    <node id="W" x="-300.0" y="0.0"/>
    <node id="E" x="300.0"  y="0.0"/>
    <node id="S" x="0.0"    y="-300.0"/>
    <node id="N" x="0.0"    y="300.0"/>
</nodes>
