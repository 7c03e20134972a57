"""The <name>.friction.json sidecar of a built network: every lane id (internal junction lanes
included) -> its friction coefficient mu, read from the lanes' `friction` attribute that SUMO 1.28
stores in the net, and checked against the spec's lane frictions."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

from ecas.ego_controller.errors import EcasError
from ecas.tools.netbuild.geometry import plan_edges
from ecas.tools.netbuild.spec import RoadSpec


def lane_frictions(root: ET.Element) -> dict[str, float]:
    """lane id -> mu for every lane of the net (internal lanes included; SUMO's default 1)."""
    return {lane.get("id", ""): float(lane.get("friction", "1")) for lane in root.iter("lane")}


def check_frictions(spec: RoadSpec, frictions: dict[str, float], net_path: Path) -> None:
    """EcasError naming the lane where netconvert's friction differs from the spec's."""
    _, edges = plan_edges(spec)
    for e in edges:
        for i, mu in enumerate(e.friction_by_lane):
            got = frictions.get(f"{e.id}_{i}")
            if got is None or abs(got - mu) > 1e-6:
                raise EcasError(f"{net_path}: lane {e.id}_{i}: expected friction {mu:g}, netconvert wrote {got}")


def write_friction_file(spec: RoadSpec, net_root: ET.Element, net_path: Path, path: Path) -> None:
    """Write the sidecar for the net at net_path (parsed: net_root) after checking it against the spec."""
    frictions = lane_frictions(net_root)
    check_frictions(spec, frictions, net_path)
    path.write_text(json.dumps(frictions, indent=1, sort_keys=True) + "\n", encoding="utf-8")
