"""Rebuild the road test networks of sumo_nets/roads/ from their build.toml files.

Each network folder holds a build.toml that states exactly how its .net.xml is made:

    tool = "netconvert"            # or "netgenerate"
    generate = ["gen_osm.py"]      # optional: Python scripts run first (in the folder) that write inputs
    inputs = { nodes = "x.nod.xml", edges = "x.edg.xml" }   # netconvert only
    # a file named "$SUMO_HOME/..." is one of the eclipse-sumo wheel's own (e.g. its OSM typemaps)
    options = ["--no-turnarounds", "true"]
    output = "x.net.xml"

The tool runs in the network's folder with relative paths, from the eclipse-sumo wheel next to this
Python (the venv's bin/), so the written header names only relative files.

Usage: python sumo_nets/roads/tools/build_nets.py [NETWORK ...]   (default: every folder with a build.toml)
"""

from __future__ import annotations

import subprocess
import sys
import tomllib
from pathlib import Path

ROADS = Path(__file__).resolve().parent.parent
INPUT_OPTIONS = {
    "nodes": "--node-files",
    "edges": "--edge-files",
    "connections": "--connection-files",
    "tls": "--tllogic-files",
    "types": "--type-files",
    "osm": "--osm-files",
}


def tool_path(tool: str) -> str:
    """The SUMO tool beside this interpreter (the venv's bin/), else the one on PATH."""
    cand = Path(sys.executable).parent / tool
    return str(cand) if cand.exists() else tool


def sumo_file(name: str) -> str:
    """A name of the form "$SUMO_HOME/data/..." resolved in the eclipse-sumo wheel; others unchanged."""
    if not name.startswith("$SUMO_HOME/"):
        return name
    import sumo  # the eclipse-sumo wheel: SUMO_HOME is its package folder

    return str(Path(sumo.SUMO_HOME) / name.removeprefix("$SUMO_HOME/"))


def command(spec: dict) -> list[str]:
    """The command line a build.toml describes."""
    tool = spec["tool"]
    if tool not in ("netconvert", "netgenerate"):
        raise ValueError(f"tool: expected netconvert or netgenerate, got {tool!r}")
    cmd = [tool_path(tool)]
    for key, files in spec.get("inputs", {}).items():
        if key not in INPUT_OPTIONS:
            raise ValueError(f"inputs.{key}: expected one of {sorted(INPUT_OPTIONS)}")
        names = [files] if isinstance(files, str) else list(files)
        cmd += [INPUT_OPTIONS[key], ",".join(sumo_file(f) for f in names)]
    cmd += [str(o) for o in spec.get("options", [])]
    cmd += ["--output-file", spec["output"]]
    return cmd


def build(folder: Path) -> Path:
    """Run the folder's generators and tool; return the written network."""
    spec = tomllib.loads((folder / "build.toml").read_text())
    for script in spec.get("generate", []):
        subprocess.run([sys.executable, script], cwd=folder, check=True)
    cmd = command(spec)
    print(f"{folder.name}: {' '.join(Path(cmd[0]).name if i == 0 else c for i, c in enumerate(cmd))}")
    subprocess.run(cmd, cwd=folder, check=True)
    return folder / spec["output"]


def main(argv: list[str]) -> int:
    names = argv or sorted(p.parent.name for p in ROADS.glob("*/build.toml"))
    for name in names:
        build(ROADS / name)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
