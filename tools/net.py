"""`ecas net build SPEC -o DIR`: a SUMO network from a road spec (see sumo_nets/README.md)."""

from __future__ import annotations

import sys


def main(argv=None) -> int:
    argv = list(argv or [])
    if not argv or argv[0] in ("-h", "--help"):
        print(
            "usage: ecas net build SPEC [SPEC ...] -o DIR\n\nBuild SUMO networks from road specs (TOML) with "
            "netconvert; see sumo_nets/README.md for the spec format."
        )
        return 0 if argv else 2
    if argv[0] != "build":
        print(f"error: unknown net command {argv[0]!r}; allowed: build", file=sys.stderr)
        return 2
    from ecas.tools.netbuild import main_net_build

    return int(main_net_build(argv[1:]) or 0)
