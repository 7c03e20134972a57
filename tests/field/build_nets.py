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

Usage: python tests/field/build_nets.py [NETWORK ...]   (default: every folder with a build.toml)
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

ROADS = Path(__file__).resolve().parents[2] / "sumo_nets" / "roads"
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


def sumo_file(name: str) -> Path | None:
    """The eclipse-sumo wheel's file for a name of the form "$SUMO_HOME/data/...", else None."""
    if not name.startswith("$SUMO_HOME/"):
        return None
    import sumo  # the eclipse-sumo wheel: SUMO_HOME is its package folder

    return Path(sumo.SUMO_HOME) / name.removeprefix("$SUMO_HOME/")


def input_names(spec: dict) -> dict[str, list[str]]:
    """Input files by kind, as named in build.toml."""
    return {k: [v] if isinstance(v, str) else list(v) for k, v in spec.get("inputs", {}).items()}


def command(spec: dict) -> list[str]:
    """The command line a build.toml describes."""
    tool = spec["tool"]
    if tool not in ("netconvert", "netgenerate"):
        raise ValueError(f"tool: expected netconvert or netgenerate, got {tool!r}")
    cmd = [tool_path(tool)]
    for key, names in input_names(spec).items():
        if key not in INPUT_OPTIONS:
            raise ValueError(f"inputs.{key}: expected one of {sorted(INPUT_OPTIONS)}")
        # a wheel file is passed by its base name (build() puts a copy beside the inputs for the run), so
        # that the network's header names no path of this machine
        cmd += [INPUT_OPTIONS[key], ",".join(Path(n).name if sumo_file(n) else n for n in names)]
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
    copies = []
    for names in input_names(spec).values():
        for n in names:
            src = sumo_file(n)
            if src is not None and not (folder / src.name).exists():
                shutil.copyfile(src, folder / src.name)
                copies.append(folder / src.name)
    try:
        subprocess.run(cmd, cwd=folder, check=True)
    finally:
        for c in copies:
            c.unlink()
    return folder / spec["output"]


def main(argv: list[str]) -> int:
    names = argv or sorted(p.parent.name for p in ROADS.glob("*/build.toml"))
    for name in names:
        build(ROADS / name)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
