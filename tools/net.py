"""`ecas net build SPEC -o DIR`: SUMO networks from road specs (see docs/scenarios.md and
tools/netbuild/)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    argv = list(argv or [])
    if not argv or argv[0] in ("-h", "--help"):
        print(
            "usage: ecas net build SPEC [SPEC ...] -o DIR\n\nBuild SUMO networks from road specs (TOML) with "
            'netconvert; the spec format: docs/scenarios.md, "Road specs".'
        )
        return 0 if argv else 2
    if argv[0] != "build":
        print(f"error: unknown net command {argv[0]!r}; allowed: build", file=sys.stderr)
        return 2
    return int(main_net_build(argv[1:]) or 0)


def main_net_build(argv: list[str] | None = None) -> int:
    """`ecas net build SPEC [SPEC ...] -o DIR`: build each spec, print the written paths.
    Errors propagate as EcasError (the ecas CLI prints `error: ...`, exit code 2)."""
    from ecas.tools.netbuild.netconvert import build_network, written_paths
    from ecas.tools.netbuild.specfile import load_spec

    parser = argparse.ArgumentParser(
        prog="ecas net build", description="Build SUMO networks from road spec TOML files."
    )
    parser.add_argument("spec", nargs="+", help="road spec TOML file(s)")
    parser.add_argument("-o", "--out-dir", default=None, help="output directory (default: the directory of each spec)")
    args = parser.parse_args(argv)
    for spec_path in args.spec:
        spec = load_spec(spec_path)
        out_dir = Path(args.out_dir) if args.out_dir else Path(spec_path).parent
        build_network(spec, out_dir)
        for p in written_paths(spec, out_dir):
            print(p)
    return 0
