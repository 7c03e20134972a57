"""netconvert's plain-XML input (<name>.nod.xml, <name>.edg.xml) from the planned nodes and edges,
the netconvert run that turns it into <name>.net.xml, and the check that a network file is complete
before anything hands it to libsumo.

Lane shapes are written explicitly (exact offsets of the reference line, `customShape` in the
net), and each joint between two main-road edges gets a custom 0.1 m junction polygon (see
JOINT_GAP_M); junctions with side roads are left to netconvert (priority junctions, the main
road has the higher edge priority). netconvert (the one in the eclipse-sumo wheel, found
without SUMO_HOME) runs with options that keep the geometry as specified (NETCONVERT_OPTIONS).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

from ecas.ego_controller.errors import ConfigError, EcasError
from ecas.tools.netbuild.friction import write_friction_file
from ecas.tools.netbuild.geometry import plan_edges
from ecas.tools.netbuild.spec import RoadSpec
from ecas.tools.netbuild.specfile import load_spec

NETCONVERT_OPTIONS = (
    "--no-turnarounds",  # no U-turn connections at the carriageway's joints
    "--offset.disable-normalization",  # coordinates stay as in the spec (no shift to origin)
    "--junctions.corner-detail",
    "0",  # polygonal junction shapes at side-road junctions
    "--precision",
    "6",  # micrometre coordinates: with 2 m point spacing the 2-decimal default
    #                      leaves a 3-point curvature estimate of a R = 750 m lane 40 % noisy
    "--no-warnings",
)


def _fmt(v: float) -> str:
    return f"{v:.6f}".rstrip("0").rstrip(".") if v != 0 else "0"


def _write_xml(root: ET.Element, path: Path) -> None:
    ET.indent(root, space="    ")
    path.write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n", encoding="utf-8"
    )


def write_plain_xml(spec: RoadSpec, out_dir: str | os.PathLike) -> tuple[Path, Path]:
    """Write <name>.nod.xml and <name>.edg.xml (netconvert's plain-XML input)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    nodes, edges = plan_edges(spec)
    nod = ET.Element("nodes")
    nod.append(ET.Comment(f" built by tools/netbuild.py from {Path(spec.source).name} "))
    for n in nodes:
        el = ET.SubElement(nod, "node", id=n.id, x=_fmt(n.x), y=_fmt(n.y), type="priority")
        if n.shape is not None:
            el.set("shape", " ".join(f"{_fmt(x)},{_fmt(y)}" for x, y in n.shape))
    edg = ET.Element("edges")
    edg.append(ET.Comment(" shapes: centre of the carriageway (spreadType center) "))
    for e in edges:
        el = ET.SubElement(
            edg,
            "edge",
            id=e.id,
            attrib={"from": e.from_node, "to": e.to_node},
            priority=str(e.priority),
            numLanes=str(e.lanes),
            speed=_fmt(e.speed_mps),
            spreadType="center",
            shape=" ".join(f"{_fmt(x)},{_fmt(y)}" for x, y in e.shape),
        )
        for i, mu in enumerate(e.friction_by_lane):
            lane = ET.SubElement(el, "lane", index=str(i), width=_fmt(e.lane_width_m), friction=_fmt(mu))
            if e.lane_shapes is not None:
                lane.set("shape", " ".join(f"{_fmt(x)},{_fmt(y)}" for x, y in e.lane_shapes[i]))
    nod_path, edg_path = out / f"{spec.name}.nod.xml", out / f"{spec.name}.edg.xml"
    _write_xml(nod, nod_path)
    _write_xml(edg, edg_path)
    return nod_path, edg_path


def netconvert_binary() -> str:
    """Path of netconvert: the eclipse-sumo wheel's (no SUMO_HOME needed), else $SUMO_HOME/bin,
    else PATH."""
    candidates = []
    try:
        import sumo  # the eclipse-sumo wheel

        candidates.append(Path(sumo.SUMO_HOME) / "bin" / "netconvert")
    except ImportError:
        pass
    if os.environ.get("SUMO_HOME"):
        candidates.append(Path(os.environ["SUMO_HOME"]) / "bin" / "netconvert")
    for c in candidates:
        for name in (c, c.with_suffix(".exe")):
            if name.is_file():
                return str(name)
    found = shutil.which("netconvert")
    if found:
        return found
    raise EcasError("netconvert not found: install eclipse-sumo (pip install eclipse-sumo) or set SUMO_HOME")


def _sumo_env() -> dict[str, str]:
    env = dict(os.environ)
    if "SUMO_HOME" not in env:
        try:
            import sumo

            env["SUMO_HOME"] = str(sumo.SUMO_HOME)
        except ImportError:
            pass
    return env


def build_network(spec_or_path: RoadSpec | str | os.PathLike, out_dir: str | os.PathLike) -> Path:
    """Write <name>.nod.xml, <name>.edg.xml, <name>.net.xml and <name>.friction.json into
    out_dir; return the .net.xml path. EcasError with netconvert's stderr if it fails."""
    spec = spec_or_path if isinstance(spec_or_path, RoadSpec) else load_spec(spec_or_path)
    out = Path(out_dir)
    nod_path, edg_path = write_plain_xml(spec, out)
    net_path = out / f"{spec.name}.net.xml"
    cmd = [
        netconvert_binary(),
        "--node-files",
        nod_path.name,
        "--edge-files",
        edg_path.name,
        "--output-file",
        net_path.name,
        *NETCONVERT_OPTIONS,
    ]
    try:
        proc = subprocess.run(cmd, cwd=out, env=_sumo_env(), capture_output=True, text=True, timeout=300)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise EcasError(f"{spec.source}: netconvert could not run ({e})") from e
    if proc.returncode != 0:
        detail = (proc.stderr or proc.stdout).strip()
        raise EcasError(f"{spec.source}: netconvert failed with exit code {proc.returncode}:\n{detail}")
    # the header comment carries a timestamp: drop it so a rebuild is byte-identical
    text = net_path.read_text(encoding="utf-8")
    net_path.write_text(re.sub(r"<!-- generated on \S+ by", "<!-- generated by", text, count=1), encoding="utf-8")
    write_friction_file(spec, validate_net(net_path), net_path, out / f"{spec.name}.friction.json")
    return net_path


def written_paths(spec: RoadSpec, out_dir: str | os.PathLike) -> tuple[Path, ...]:
    out = Path(out_dir)
    return tuple(out / f"{spec.name}{ext}" for ext in (".nod.xml", ".edg.xml", ".net.xml", ".friction.json"))


def validate_net(path: str | os.PathLike) -> ET.Element:
    """Check that `path` is a complete SUMO network XML before anything hands it to libsumo
    (which segfaults on a truncated network). Returns the parsed root element."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as e:
        raise ConfigError(f"{path}: cannot read ({e.strerror or e})") from e
    head = data.lstrip(b"\xef\xbb\xbf \t\r\n")
    if not head.startswith(b"<"):
        raise ConfigError(f"{path}: not XML (the file does not start with '<': {head[:20]!r})")
    try:
        root = ET.fromstring(data)
    except ET.ParseError as e:
        line = e.position[0] if e.position else "?"
        raise ConfigError(f"{path}: truncated or malformed XML at line {line} ({e})") from e
    if root.tag != "net":
        raise ConfigError(f"{path}: not a SUMO network (root element is <{root.tag}>)")
    if not any(e.get("function") != "internal" and e.find("lane") is not None for e in root.iter("edge")):
        raise ConfigError(f"{path}: not a usable SUMO network (no edge with lanes)")
    return root
