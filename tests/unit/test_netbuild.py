"""tools/netbuild/ without netconvert: spec validation and the reference-line geometry."""

from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ecas.ego_controller.errors import ConfigError
from ecas.tools.netbuild.geometry import (
    JOINT_GAP_M,
    SHAPE_STEP_M,
    CentreLine,
    _edge_bounds,
    centre_line,
    main_route,
    plan_edges,
)
from ecas.tools.netbuild.spec import DIRECTIONS, SEGMENT_KINDS, RoadSpec
from ecas.tools.netbuild.specfile import load_spec, parse_spec

SUMO_NETS = Path(__file__).resolve().parents[2] / "sumo_nets"

BASE = {
    "name": "t",
    "lanes": 2,
    "lane_width_m": 5.0,
    "speed_limit_kmh": 100.0,
    "segment": [
        {"kind": "straight", "length_m": 200.0},
        {"kind": "clothoid", "length_m": 100.0, "radius_m": 750.0, "direction": "left"},
        {"kind": "arc", "length_m": 600.0, "radius_m": 750.0, "direction": "left", "friction": 0.4},
    ],
}


def spec_with(**changes) -> dict:
    data = copy.deepcopy(BASE)
    data.update(changes)
    return data


def seg_with(i: int, **changes) -> dict:
    data = copy.deepcopy(BASE)
    data["segment"][i].update(changes)
    for k, v in list(data["segment"][i].items()):
        if v is None:
            del data["segment"][i][k]
    return data


# ---------------------------------------------------------------------------------- validation


def test_valid_spec_fields_and_defaults():
    spec = parse_spec(BASE, "t.toml")
    assert spec.lanes == 2 and spec.lane_width_m == 5.0 and spec.friction == 1.0
    assert spec.start == (0.0, 0.0) and spec.heading_deg == 0.0 and spec.max_edge_length_m == 300.0
    assert [s.kind for s in spec.segments] == ["straight", "clothoid", "arc"]
    assert spec.length_m == 900.0
    assert spec.lane_frictions(0) == (1.0, 1.0) and spec.lane_frictions(2) == (0.4, 0.4)
    with pytest.raises(AttributeError):
        spec.lanes = 3  # frozen


def test_load_spec_names_the_file(tmp_path):
    path = tmp_path / "road.toml"
    path.write_text(
        'name = "road"\nlanes = 0\nlane_width_m = 5.0\nspeed_limit_kmh = 100.0\n'
        '[[segment]]\nkind = "straight"\nlength_m = 10.0\n'
    )
    with pytest.raises(ConfigError, match=r"road\.toml: lanes: 0 is out of range; allowed \[1, 8\]"):
        load_spec(path)


def test_load_spec_bad_toml_and_missing_file(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("name = \n")
    with pytest.raises(ConfigError, match=r"bad\.toml: not valid TOML"):
        load_spec(bad)
    with pytest.raises(ConfigError, match=r"nope\.toml: cannot read"):
        load_spec(tmp_path / "nope.toml")


@pytest.mark.parametrize(
    "data, pattern",
    [
        (spec_with(lane_widht_m=5.0), r'^t\.toml: lane_widht_m: unknown key \(did you mean "lane_width_m"\?\)'),
        (seg_with(1, radus_m=5.0), r'^t\.toml: segment\[1\]\.radus_m: unknown key \(did you mean "radius_m"\?\)'),
        (spec_with(lanes=2.0), r"^t\.toml: lanes: expected an integer in \[1, 8\], got float 2\.0"),
        (spec_with(lanes=True), r"^t\.toml: lanes: expected an integer"),
        (spec_with(lanes=0), r"^t\.toml: lanes: 0 is out of range; allowed \[1, 8\]"),
        (spec_with(lane_width_m="5"), r"^t\.toml: lane_width_m: expected a number in \[1, 10\] m, got str"),
        (spec_with(start=[0.0]), r"^t\.toml: start: expected a list of 2 numbers"),
        (spec_with(friction=0.0), r"^t\.toml: friction: 0 is out of range; allowed \(0, 1\.5\]"),
        (spec_with(friction=1.6), r"^t\.toml: friction: 1\.6 is out of range; allowed \(0, 1\.5\]"),
        (spec_with(name="a b"), r"^t\.toml: name: 'a b' is not allowed"),
        (spec_with(closed="yes"), r"^t\.toml: closed: expected true or false"),
        (spec_with(segment=[]), r"^t\.toml: segment: expected an array"),
        (
            seg_with(0, length_m=-5.0),
            r"^t\.toml: segment\[0\]\.length_m: -5 m is out of range; allowed \[1, 100000\] m",
        ),
        (seg_with(0, length_m=0.0), r"^t\.toml: segment\[0\]\.length_m: 0 m is out of range"),
        (seg_with(2, radius_m=0.0), r"^t\.toml: segment\[2\]\.radius_m: 0 m is out of range; allowed \(0, inf\) m"),
        (seg_with(2, radius_m=-750.0), r"^t\.toml: segment\[2\]\.radius_m: -750 m is out of range"),
        (seg_with(2, radius_m=None), r"^t\.toml: segment\[2\]\.radius_m: missing"),
        (seg_with(2, direction="up"), r"^t\.toml: segment\[2\]\.direction: 'up' is not allowed; allowed: left, right"),
        (seg_with(1, kind="clothoide"), r'^t\.toml: segment\[1\]\.kind: .*did you mean "clothoid"'),
        (seg_with(0, radius_m=100.0), r'^t\.toml: segment\[0\]\.radius_m: not allowed for kind "straight"'),
        (seg_with(1, radius_m=None), r"^t\.toml: segment\[1\]\.direction: not allowed for a clothoid without"),
        (seg_with(2, friction_by_lane=[0.4]), r"^t\.toml: segment\[2\]\.friction_by_lane: expected a list of 2"),
        (seg_with(2, friction_by_lane=[0.4, 1.0]), r"^t\.toml: segment\[2\]\.friction_by_lane: give either"),
        (
            seg_with(2, friction=None, friction_by_lane=[0.4, 2.0]),
            r"^t\.toml: segment\[2\]\.friction_by_lane\[1\]: 2 is out of range",
        ),
        (seg_with(2, friction=-0.1), r"^t\.toml: segment\[2\]\.friction: -0\.1 is out of range"),
        (
            spec_with(side_road=[{"at_s_m": 100.0, "side": "right", "flow": "in"}]),
            r"^t\.toml: side_road\[0\]\.length_m: missing",
        ),
        (
            spec_with(side_road=[{"at_s_m": 100.0, "side": "right", "flow": "inn", "length_m": 50.0}]),
            r'^t\.toml: side_road\[0\]\.flow: .*did you mean "in"',
        ),
        (
            spec_with(side_road=[{"at_s_m": 2000.0, "side": "right", "flow": "in", "length_m": 50.0}]),
            r"^t\.toml: side_road\[0\]\.at_s_m: 2000 m is out of range; allowed \[5, 895\] m",
        ),
        (
            spec_with(side_road=[{"at_s_m": 202.0, "side": "right", "flow": "in", "length_m": 50.0}]),
            r"^t\.toml: side_road\[0\]\.at_s_m: 202 m is 2 m from the segment joint at 200 m",
        ),
        (spec_with(closed=True), r"^t\.toml: closed: the road ends .* m from its start"),
    ],
)
def test_spec_errors(data, pattern):
    with pytest.raises(ConfigError, match=pattern):
        parse_spec(data, "t.toml")


def test_missing_required_keys():
    for key in ("name", "lanes", "lane_width_m", "speed_limit_kmh", "segment"):
        data = copy.deepcopy(BASE)
        del data[key]
        with pytest.raises(ConfigError, match=rf"^t\.toml: {key}: missing"):
            parse_spec(data, "t.toml")


def test_friction_by_lane():
    spec = parse_spec(seg_with(2, friction=None, friction_by_lane=[0.4, 1.0]), "t.toml")
    assert spec.lane_frictions(2) == (0.4, 1.0)
    _, edges = plan_edges(spec)
    assert {e.friction_by_lane for e in edges if e.s0 >= 300.0} == {(0.4, 1.0)}


# ---------------------------------------------------------------------------------- geometry


def arc_spec(radius: float, length: float, direction: str = "left", **top) -> RoadSpec:
    return parse_spec(
        {
            "name": "arc",
            "lanes": 2,
            "lane_width_m": 5.0,
            "speed_limit_kmh": 100.0,
            "segment": [{"kind": "arc", "length_m": length, "radius_m": radius, "direction": direction}],
            **top,
        }
    )


@pytest.mark.parametrize(
    "radius, direction, start, heading",
    [(500.0, "left", (0.0, 0.0), 0.0), (750.0, "right", (1234.5, -678.9), 37.0), (60.0, "left", (5.0, 5.0), -170.0)],
)
def test_pure_arc_lies_on_circle(radius, direction, start, heading):
    spec = arc_spec(radius, 0.9 * math.pi * radius, direction, start=list(start), heading_deg=heading)
    line = centre_line(spec)
    sign = 1.0 if direction == "left" else -1.0
    psi0 = math.radians(heading)
    cx, cy = start[0] - sign * radius * math.sin(psi0), start[1] + sign * radius * math.cos(psi0)
    r = np.hypot(line.x - cx, line.y - cy)
    assert np.max(np.abs(r - radius)) < 0.01  # paper roads: within 1 cm
    assert np.max(np.abs(r - radius)) < 1e-6  # and in fact to quadrature precision
    assert np.allclose(line.kappa, sign / radius)
    # lane centres are concentric circles at R -/+ offset (lane 0 on the outside of a left turn)
    for lane in range(spec.lanes):
        x, y = line.offset(spec.lane_offset_m(lane))
        assert np.allclose(np.hypot(x - cx, y - cy), radius - sign * spec.lane_offset_m(lane), atol=1e-6)


def test_clothoid_matches_fresnel_closed_form():
    scipy_special = pytest.importorskip("scipy.special")
    radius, length = 500.0, 100.0
    spec = parse_spec(
        {
            "name": "c",
            "lanes": 1,
            "lane_width_m": 5.0,
            "speed_limit_kmh": 100.0,
            "segment": [{"kind": "clothoid", "length_m": length, "radius_m": radius, "direction": "left"}],
        }
    )
    line = centre_line(spec)
    a = math.sqrt(radius * length)  # clothoid parameter, kappa = s / A^2
    S, C = scipy_special.fresnel(line.s / (a * math.sqrt(math.pi)))
    assert np.allclose(line.x, a * math.sqrt(math.pi) * C, atol=1e-9)
    assert np.allclose(line.y, a * math.sqrt(math.pi) * S, atol=1e-9)
    assert np.allclose(line.psi, line.s**2 / (2 * a * a))  # paper: Clothoid_heading
    assert line.kappa[-1] == pytest.approx(1.0 / radius)


def chord_headings(line: CentreLine) -> np.ndarray:
    return np.unwrap(np.arctan2(np.diff(line.y), np.diff(line.x)))


@pytest.mark.parametrize("path", sorted(SUMO_NETS.glob("*.toml")), ids=lambda p: p.stem)
def test_heading_continuity_across_joints(path):
    spec = load_spec(path)
    line = centre_line(spec)
    chords = chord_headings(line)
    mid_psi = np.unwrap(np.interp(0.5 * (line.s[1:] + line.s[:-1]), line.s, line.psi))
    # a chord's direction is the heading at its middle to O(kappa' h^2): no kinks anywhere. The bound
    # kappa' h^2 / 12 is the chord's error where a clothoid starts (1.3e-5 rad for R = 250 m reached over
    # 100 m with h = 2 m); 1e-5 rad covers the other nets
    rate = float(np.max(np.abs(np.diff(line.kappa) / np.maximum(np.diff(line.s), 1e-9))))
    bound = max(1e-5, rate * SHAPE_STEP_M**2 / 12.0 * 1.01)
    assert np.max(np.abs(chords - (mid_psi - mid_psi[0] + chords[0]))) < bound
    for j in spec.segment_starts()[1:-1]:
        k = int(np.searchsorted(line.s, j))
        assert line.s[k] == pytest.approx(j)
        assert abs(chords[k] - chords[k - 1]) < 2 * SHAPE_STEP_M / 400.0 + 1e-9  # one step of kappa


def test_s_curve_heading_and_curvature():
    spec = load_spec(SUMO_NETS / "s_curve_3lane.toml")
    line = centre_line(spec)
    # left and right arcs of equal length: back to the initial heading
    assert line.psi[-1] == pytest.approx(math.radians(spec.heading_deg), abs=1e-12)
    assert line.kappa.max() == pytest.approx(1 / 400.0) and line.kappa.min() == pytest.approx(-1 / 400.0)
    assert spec.lane_offset_m(0) == -5.0 and spec.lane_offset_m(1) == 0.0 and spec.lane_offset_m(2) == 5.0


def test_long_loop_closes():
    spec = load_spec(SUMO_NETS / "long_loop.toml")
    line = centre_line(spec)
    assert math.hypot(line.x[-1] - line.x[0], line.y[-1] - line.y[0]) < 1e-6
    assert line.psi[-1] - line.psi[0] == pytest.approx(2 * math.pi)
    nodes, edges = plan_edges(spec)
    assert edges[-1].to_node == "n0" and len(nodes) == len(edges)
    assert edges[-1].shape[-1] == edges[0].shape[0]


def check_edges(spec: RoadSpec) -> None:
    nodes, edges = plan_edges(spec)
    pos = {n.id: (n.x, n.y) for n in nodes}
    main = [e for e in edges if e.id.startswith("e")]
    assert [e.id for e in main] == list(main_route(spec))
    assert main[0].s0 == 0.0 and main[-1].s1 == pytest.approx(spec.length_m)
    for a, b in zip(main[:-1], main[1:], strict=True):
        assert a.to_node == b.from_node and a.s1 == b.s0 and a.shape[-1] == b.shape[0]
    for e in edges:
        assert e.length_m <= spec.max_edge_length_m + 1e-9
        assert e.shape[0] == pos[e.from_node] and e.shape[-1] == pos[e.to_node]
        pts = np.asarray(e.shape)
        steps = np.hypot(*np.diff(pts, axis=0).T)
        assert steps.sum() <= e.length_m + 1e-6  # chords never longer than the arc
        if e.id.startswith("e") and not all(
            spec.segments[i].kind == "straight" for i in _segments_of(spec, e.s0, e.s1)
        ):
            assert steps.max() <= SHAPE_STEP_M + 1e-9


def test_joint_nodes_get_a_thin_junction_polygon():
    spec = load_spec(SUMO_NETS / "junction_net.toml")
    nodes, edges = plan_edges(spec)
    side_junctions = {e.to_node for e in edges if e.id.startswith("s") and e.to_node.startswith("n")}
    side_junctions |= {e.from_node for e in edges if e.id.startswith("s") and e.from_node.startswith("n")}
    assert side_junctions == {"n1", "n7"}
    for n in nodes:
        if n.id in side_junctions or n.id in ("n0", "n8") or n.id.startswith("s"):
            assert n.shape is None, n.id  # netconvert computes these
            continue
        pts = np.asarray(n.shape)
        assert pts.shape == (4, 2)
        # spans 2 * JOINT_GAP_M along the road and the whole carriageway (+ 0.5 m) across it
        sides = np.hypot(*np.diff(np.vstack([pts, pts[:1]]), axis=0).T)
        assert sides == pytest.approx([2 * JOINT_GAP_M, 2 * 5.5, 2 * JOINT_GAP_M, 2 * 5.5])
        assert pts.mean(axis=0) == pytest.approx((n.x, n.y))


def test_lane_shapes_stop_short_of_joints():
    spec = parse_spec(BASE, "t.toml")
    line = centre_line(spec)
    _, edges = plan_edges(spec)
    for k, e in enumerate(edges):
        assert len(e.lane_shapes) == spec.lanes
        for lane, shape in enumerate(e.lane_shapes):
            x, y = line.offset(spec.lane_offset_m(lane))
            s_first = e.s0 + (JOINT_GAP_M if k > 0 else 0.0)
            s_last = e.s1 - (JOINT_GAP_M if k < len(edges) - 1 else 0.0)
            for (px, py), s in ((shape[0], s_first), (shape[-1], s_last)):
                j = int(np.argmin(np.abs(line.s - s)))
                assert line.s[j] == pytest.approx(s)
                assert (px, py) == pytest.approx((x[j], y[j]))


def _segments_of(spec, s0, s1):
    joints = spec.segment_starts()
    return [i for i in range(len(spec.segments)) if joints[i] < s1 - 1e-9 and joints[i + 1] > s0 + 1e-9]


@pytest.mark.parametrize("max_len", [10.0, 99.0, 300.0, 5000.0])
def test_edges_no_longer_than_max(max_len):
    spec = parse_spec(spec_with(max_edge_length_m=max_len), "t.toml")
    check_edges(spec)
    bounds = _edge_bounds(spec)
    assert len(bounds) == sum(math.ceil(s.length_m / max_len) for s in spec.segments)


def test_side_roads_split_the_main_road():
    spec = load_spec(SUMO_NETS / "junction_net.toml")
    check_edges(spec)
    nodes, edges = plan_edges(spec)
    main = {e.id: e for e in edges if e.id.startswith("e")}
    assert {e.s1 for e in main.values()} >= {200.0, 1300.0}
    by_id = {e.id: e for e in edges}
    junction = by_id["s0e0"].to_node
    assert main["e0"].to_node == junction  # s0 joins (flow in) at s = 200 m
    assert by_id["s2e0"].from_node == by_id["s1e0"].to_node  # s1 in and s2 out share a junction
    # a side road at 90 degrees to the right: its far end lies 150 m to the right of the junction
    jx, jy = by_id["s0e0"].shape[-1]
    fx, fy = by_id["s0e0"].shape[0]
    assert (fx - jx, fy - jy) == pytest.approx((0.0, -150.0), abs=1e-9)


@settings(max_examples=40, deadline=None)
@given(
    st.lists(
        st.tuples(
            st.sampled_from(SEGMENT_KINDS),
            st.floats(1.0, 700.0),
            st.floats(30.0, 3000.0),
            st.sampled_from(DIRECTIONS),
        ),
        min_size=1,
        max_size=6,
    ),
    st.floats(10.0, 400.0),
    st.floats(-180.0, 180.0),
)
def test_random_chains(segments, max_len, heading):
    data = {
        "name": "h",
        "lanes": 1,
        "lane_width_m": 3.5,
        "speed_limit_kmh": 80.0,
        "heading_deg": heading,
        "max_edge_length_m": max_len,
        "segment": [],
    }
    for kind, length, radius, direction in segments:
        seg = {"kind": kind, "length_m": length}
        if kind != "straight":
            seg.update(radius_m=radius, direction=direction)
        data["segment"].append(seg)
    spec = parse_spec(data)
    check_edges(spec)
    line = centre_line(spec)
    # total heading change = integral of the piecewise-linear curvature
    turn = sum(0.5 * (k0 + k1) * s.length_m for s, (k0, k1) in zip(spec.segments, spec.curvatures(), strict=True))
    assert line.psi[-1] - line.psi[0] == pytest.approx(turn, abs=1e-9)
    assert np.all(np.diff(line.s) > 0)
