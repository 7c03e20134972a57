"""tools/netbuild/ with the real netconvert, and the networks shipped in sumo_nets/."""

from __future__ import annotations

import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from ecas.ego_controller.errors import ConfigError, EcasError
from ecas.tools.net import main_net_build
from ecas.tools.netbuild.geometry import centre_line, main_route, plan_edges
from ecas.tools.netbuild.netconvert import (
    NETCONVERT_OPTIONS,
    build_network,
    netconvert_binary,
    validate_net,
    written_paths,
)
from ecas.tools.netbuild.spec import RoadSpec
from ecas.tools.netbuild.specfile import load_spec

sumolib = pytest.importorskip("sumolib")

SUMO_NETS = Path(__file__).resolve().parents[2] / "sumo_nets"
SHIPPED = sorted(SUMO_NETS.glob("*.toml"))
EXPECTED = {
    "curve_r500",
    "curve_r550",
    "curve_r600",
    "curve_r650",
    "curve_r700",
    "curve_r750",
    "s_curve_3lane",
    "curve_r400_3lane35",
    "junction_net",
    "ice_curve_r250",
    "long_loop",
}

SMALL = """
name = "small"
lanes = 3
lane_width_m = 4.0
speed_limit_kmh = 90.0
friction = 0.9
start = [1000.0, -500.0]
heading_deg = 30.0
max_edge_length_m = 120.0

[[segment]]
kind = "straight"
length_m = 50.0

[[segment]]
kind = "clothoid"
length_m = 60.0
radius_m = 300.0
direction = "right"

[[segment]]
kind = "arc"
length_m = 250.0
radius_m = 300.0
direction = "right"
friction_by_lane = [0.4, 0.6, 0.8]

[[segment]]
kind = "clothoid"
length_m = 60.0
"""


def curvature3(points) -> np.ndarray:
    """Signed curvature of the circle through each 3 consecutive points."""
    p = np.asarray(points, dtype=float)
    a, b, c = p[:-2], p[1:-1], p[2:]
    ab, bc, ca = (np.linalg.norm(b - a, axis=1), np.linalg.norm(c - b, axis=1), np.linalg.norm(a - c, axis=1))
    cross = (b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0]
    return 2.0 * cross / (ab * bc * ca)


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    out = tmp_path_factory.mktemp("small")
    spec_path = out / "small.toml"
    spec_path.write_text(SMALL)
    net_path = build_network(spec_path, out / "build")
    return load_spec(spec_path), net_path, sumolib.net.readNet(str(net_path), withInternal=True)


def test_build_writes_the_files(small):
    spec, net_path, _ = small
    assert net_path == net_path.parent / "small.net.xml"
    for p in written_paths(spec, net_path.parent):
        assert p.is_file() and p.stat().st_size > 0
    assert "generated on" not in net_path.read_text()[:300]  # timestamp stripped: rebuilds are identical


def test_lane_count_width_speed(small):
    spec, _, net = small
    for eid in main_route(spec):
        edge = net.getEdge(eid)
        assert edge.getLaneNumber() == 3
        for lane in edge.getLanes():
            assert lane.getWidth() == pytest.approx(4.0)
            assert lane.getSpeed() == pytest.approx(90.0 / 3.6)


def test_arc_lane_curvature_within_2_percent(small):
    spec, _, net = small
    _, edges = plan_edges(spec)
    arc = [e for e in edges if e.s0 >= 110.0 - 1e-9 and e.s1 <= 360.0 + 1e-9]
    assert arc
    for e in arc:
        for lane in net.getEdge(e.id).getLanes():
            k = curvature3(lane.getShape())
            assert len(k) > 20
            # right turn: negative curvature; lane 0 (rightmost) is on the inside
            r_lane = 300.0 + spec.lane_offset_m(lane.getIndex())
            assert np.all(np.abs(k * r_lane + 1.0) < 0.02), lane.getID()
            assert np.all(np.abs(k * 300.0 + 1.0) < 0.02 + 0.02), lane.getID()


def test_lane_centres_where_the_spec_says(small):
    spec, _, net = small
    line = centre_line(spec)
    for lane in net.getEdge("e0").getLanes():
        x, y = line.offset(spec.lane_offset_m(lane.getIndex()))
        # the first shape point of e0 is the spec's start shifted across by the lane offset
        assert lane.getShape()[0] == pytest.approx((x[0], y[0]), abs=1e-4)
    assert lane.getShape()[0] == pytest.approx(
        (1000.0 - 4.0 * math.sin(math.radians(30.0)), -500.0 + 4.0 * math.cos(math.radians(30.0))), abs=1e-4
    )
    # and in the arc, every lane point lies at its lane radius from the arc's centre
    arc_edge = next(e for e in plan_edges(spec)[1] if e.s0 >= 110.0 - 1e-9)
    j = int(np.searchsorted(line.s, arc_edge.s0))
    cx = line.x[j] + 300.0 * math.sin(line.psi[j])
    cy = line.y[j] - 300.0 * math.cos(line.psi[j])
    for lane in net.getEdge(arc_edge.id).getLanes():
        r = np.hypot(*(np.asarray(lane.getShape()) - (cx, cy)).T)
        assert np.allclose(r, 300.0 + spec.lane_offset_m(lane.getIndex()), atol=0.01)


def test_friction_in_net_and_sidecar(small):
    spec, net_path, net = small
    frictions = json.loads(net_path.with_name("small.friction.json").read_text())
    lane_ids = {lane.getID() for edge in net.getEdges(withInternal=True) for lane in edge.getLanes()}
    assert set(frictions) == lane_ids
    _, edges = plan_edges(spec)
    for e in edges:
        for i, mu in enumerate(e.friction_by_lane):
            assert frictions[f"{e.id}_{i}"] == pytest.approx(mu)
    arc = next(e for e in edges if e.s0 >= 110.0 - 1e-9)
    assert [frictions[f"{arc.id}_{i}"] for i in range(3)] == pytest.approx([0.4, 0.6, 0.8])
    assert frictions["e0_0"] == pytest.approx(0.9)


def route_is_connected(spec: RoadSpec, net) -> None:
    route = list(main_route(spec))
    pairs = list(zip(route[:-1], route[1:], strict=True)) + ([(route[-1], route[0])] if spec.closed else [])
    for a, b in pairs:
        to_b = net.getEdge(b)
        for lane in net.getEdge(a).getLanes():
            targets = [c.getToLane().getIndex() for c in lane.getOutgoing() if c.getTo() is to_b]
            assert lane.getIndex() in targets, f"{spec.name}: {lane.getID()} does not continue into {b}"


def test_every_network_is_shipped_with_its_files():
    assert {p.stem for p in SHIPPED} == EXPECTED
    readme = (SUMO_NETS.parent / "docs" / "scenarios.md").read_text()  # the table of networks
    for name in EXPECTED:
        assert f"`{name}`" in readme
        for p in written_paths(load_spec(SUMO_NETS / f"{name}.toml"), SUMO_NETS):
            assert p.is_file(), p


@pytest.mark.parametrize("spec_path", SHIPPED, ids=lambda p: p.stem)
def test_shipped_net_matches_rebuild(spec_path, tmp_path):
    spec = load_spec(spec_path)
    shipped_path = SUMO_NETS / f"{spec.name}.net.xml"
    validate_net(shipped_path)
    rebuilt_path = build_network(spec, tmp_path)
    shipped = sumolib.net.readNet(str(shipped_path))
    rebuilt = sumolib.net.readNet(str(rebuilt_path))
    assert {e.getID() for e in shipped.getEdges()} == {e.getID() for e in rebuilt.getEdges()}
    for edge in rebuilt.getEdges():
        old = shipped.getEdge(edge.getID())
        assert old.getLaneNumber() == edge.getLaneNumber()
        for la, lb in zip(old.getLanes(), edge.getLanes(), strict=True):
            assert np.allclose(la.getShape(), lb.getShape(), atol=1e-3)
            assert la.getWidth() == lb.getWidth()
    assert json.loads(rebuilt_path.with_name(f"{spec.name}.friction.json").read_text()) == json.loads(
        (SUMO_NETS / f"{spec.name}.friction.json").read_text()
    )
    # the ego route: the main road's edges in order, every lane continuing into the next edge
    route_is_connected(spec, shipped)
    for eid in main_route(spec):
        assert shipped.getEdge(eid).getLaneNumber() == spec.lanes


@pytest.mark.parametrize("name", ["curve_r500", "s_curve_3lane", "junction_net", "long_loop"])
def test_lane_polylines_along_the_route_always_advance(name):
    """Each lane chained along the ego route (lane, internal lane, next lane, ...) is continuous
    and never steps backwards (netconvert's own joint junctions would: see JOINT_GAP_M)."""
    spec = load_spec(SUMO_NETS / f"{name}.toml")
    net = sumolib.net.readNet(str(SUMO_NETS / f"{name}.net.xml"), withInternal=True)
    route = list(main_route(spec))
    for i in range(spec.lanes):
        pts: list = []
        for a, b in zip(route[:-1], route[1:], strict=True):
            lane = net.getLane(f"{a}_{i}")
            con = next(c for c in lane.getOutgoing() if c.getTo().getID() == b and c.getToLane().getIndex() == i)
            for piece in (lane.getShape(), net.getLane(con.getViaLaneID()).getShape()):
                if pts:
                    assert math.dist(piece[0], pts[-1]) < 1e-6  # continuous
                pts += [p for p in piece if not pts or math.dist(p, pts[-1]) > 1e-9]
        d = np.diff(np.asarray(pts), axis=0)
        step = np.hypot(*d.T)
        u = d / step[:, None]
        assert step.min() > 0.09  # the shortest piece: the 2 * JOINT_GAP_M internal lane
        assert np.min(np.sum(u[1:] * u[:-1], axis=1)) > 0.9999  # < 0.8 deg between chords


def test_shipped_nets_load_in_libsumo(tmp_path):
    """Start and close libsumo on every shipped net and drive a car along the ego route (in a
    subprocess: libsumo allows one simulation per process)."""
    pytest.importorskip("libsumo")
    script = tmp_path / "drive.py"
    script.write_text(DRIVE)
    names = sorted(p.stem for p in SHIPPED)
    proc = subprocess.run(
        [sys.executable, str(script), str(SUMO_NETS), *names],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=Path(__file__).resolve().parents[2],
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == [f"{n}:ok" for n in names]


DRIVE = """
import sys
import libsumo
from ecas.tools.netbuild.geometry import main_route
from ecas.tools.netbuild.netconvert import validate_net
from ecas.tools.netbuild.specfile import load_spec

folder = sys.argv[1]
for name in sys.argv[2:]:
    spec = load_spec(f"{folder}/{name}.toml")
    net = f"{folder}/{name}.net.xml"
    validate_net(net)
    libsumo.start(["sumo", "-n", net, "--no-step-log", "--no-warnings", "--begin", "0"])
    route = list(main_route(spec))
    libsumo.route.add("r", route)
    libsumo.vehicle.add("v", "r", departSpeed="max", departLane="0")
    seen = []
    for _ in range(2000):
        libsumo.simulationStep()
        if libsumo.simulation.getMinExpectedNumber() == 0:
            break
        road = libsumo.vehicle.getRoadID("v")
        if not road.startswith(":") and (not seen or seen[-1] != road):
            seen.append(road)
    libsumo.close()
    assert seen == route, (name, seen)
    print(f"{name}:ok")
"""


@pytest.mark.parametrize("radius", [500, 550, 600, 650, 700, 750])
def test_paper_roads_arc_curvature(radius):
    """In the 1000 m arc of curve_r<R>, every 3 consecutive lane points give 1/R within 2 %
    (and the lane's own radius R -/+ offset within 0.2 %)."""
    spec = load_spec(SUMO_NETS / f"curve_r{radius}.toml")
    net = sumolib.net.readNet(str(SUMO_NETS / f"curve_r{radius}.net.xml"))
    _, edges = plan_edges(spec)
    arc = [e for e in edges if e.s0 >= 300.0 - 1e-9 and e.s1 <= 1300.0 + 1e-9]
    assert sum(e.length_m for e in arc) == pytest.approx(1000.0)
    for e in arc:
        for lane in net.getEdge(e.id).getLanes():
            k = curvature3(lane.getShape())
            assert np.all(np.abs(k * radius - 1.0) < 0.02)
            r_lane = radius - spec.lane_offset_m(lane.getIndex())
            assert np.all(np.abs(k * r_lane - 1.0) < 0.002)


def test_junction_net_has_junctions_on_the_route():
    spec = load_spec(SUMO_NETS / "junction_net.toml")
    net = sumolib.net.readNet(str(SUMO_NETS / "junction_net.net.xml"))
    route = main_route(spec)
    ends = [net.getEdge(e).getToNode() for e in route[:-1]]
    crossings = [n for n in ends if len(n.getIncoming()) + len(n.getOutgoing()) > 2]
    assert len(crossings) == 2
    assert all(node.getType() == "priority" for node in crossings)


# ---------------------------------------------------------------------------------- validate_net


def test_validate_net_accepts_a_network(small):
    _, net_path, _ = small
    assert validate_net(net_path).tag == "net"


def test_validate_net_truncated(tmp_path):
    src = (SUMO_NETS / "curve_r500.net.xml").read_bytes()
    bad = tmp_path / "cut.net.xml"
    bad.write_bytes(src[: len(src) // 2])
    with pytest.raises(ConfigError, match=r"cut\.net\.xml: truncated or malformed XML at line \d+"):
        validate_net(bad)


def test_validate_net_not_xml(tmp_path):
    bad = tmp_path / "junk.net.xml"
    bad.write_text("this is not a network\n")
    with pytest.raises(ConfigError, match=r"junk\.net\.xml: not XML"):
        validate_net(bad)
    with pytest.raises(ConfigError, match=r"missing\.net\.xml: cannot read"):
        validate_net(tmp_path / "missing.net.xml")


def test_validate_net_not_a_network(tmp_path):
    other = tmp_path / "nodes.xml"
    shutil.copy(SUMO_NETS / "curve_r500.nod.xml", other)
    with pytest.raises(ConfigError, match=r"nodes\.xml: not a SUMO network \(root element is <nodes>\)"):
        validate_net(other)
    empty = tmp_path / "empty.net.xml"
    empty.write_text('<?xml version="1.0"?>\n<net version="1.20"/>\n')
    with pytest.raises(ConfigError, match=r"empty\.net\.xml: not a usable SUMO network"):
        validate_net(empty)


# ---------------------------------------------------------------------------------- CLI, failures


def test_cli_prints_written_paths(tmp_path, capsys):
    spec_path = tmp_path / "small.toml"
    spec_path.write_text(SMALL)
    assert main_net_build([str(spec_path), "-o", str(tmp_path / "out")]) == 0
    printed = capsys.readouterr().out.split()
    assert [Path(p).name for p in printed] == ["small.nod.xml", "small.edg.xml", "small.net.xml", "small.friction.json"]
    assert all(Path(p).is_file() for p in printed)


def test_netconvert_failure_raises_with_stderr(tmp_path, monkeypatch):
    from ecas.tools.netbuild import netconvert

    monkeypatch.setattr(netconvert, "NETCONVERT_OPTIONS", (*NETCONVERT_OPTIONS, "--no-such-option"))
    spec_path = tmp_path / "small.toml"
    spec_path.write_text(SMALL)
    with pytest.raises(EcasError, match=r"netconvert failed with exit code \d+:\n.*no-such-option"):
        build_network(spec_path, tmp_path)


def test_netconvert_found_without_sumo_home(monkeypatch):
    monkeypatch.delenv("SUMO_HOME", raising=False)
    assert Path(netconvert_binary()).is_file()
