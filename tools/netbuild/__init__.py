"""Road specs (TOML) -> SUMO networks, behind `ecas net build SPEC -o DIR` (tools/net.py).

spec.py holds the spec's records, specfile.py reads and validates a spec file, geometry.py turns a
spec into the reference line and the nodes and edges of the network, netconvert.py writes
netconvert's plain-XML input, runs netconvert and checks the network it writes, friction.py the
<name>.friction.json sidecar (lane id -> mu).
"""
