<?xml version="1.0" encoding="UTF-8"?>
<!-- kinked_edge: two roads (x east), each two 1000 m straight edges joined through a tiny edge.
     Road k (y = 0): the tiny edge is 0.2 m long and 3 deg off the road's direction (a digitising kink).
     Road z (y = 60): the tiny edge's end nodes are 0.02 m apart (a near-zero-length edge, as left by
     merged OSM nodes); netconvert gives its lanes its minimum length, 0.1 m (a length="0" attribute gives
     the same). Road s (y = 120): the tiny edge's end nodes are at the same position (netconvert warns and
     builds a 0.2 m lane at 45 deg). -->
<nodes>
    <node id="k_a" x="0.0"         y="0.0"/>
    <node id="k_b" x="1000.0"      y="0.0"/>
    <node id="k_c" x="1000.19973"  y="0.01047"/>
    <node id="k_d" x="2000.19973"  y="0.01047"/>
    <node id="z_a" x="0.0"         y="60.0"/>
    <node id="z_b" x="1000.0"      y="60.0"/>
    <node id="z_c" x="1000.02"     y="60.0"/>
    <node id="z_d" x="2000.02"     y="60.0"/>
    <node id="s_a" x="0.0"         y="120.0"/>
    <node id="s_b" x="1000.0"      y="120.0"/>
    <node id="s_c" x="1000.0"      y="120.0"/>
    <node id="s_d" x="2000.0"      y="120.0"/>
</nodes>
