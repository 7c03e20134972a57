"""bridge/sumo/ against the real libsumo 1.28 on small networks built here with netconvert.

Network "curve" (2 lanes of 3.2 m, speed 30 m/s, coordinates as given: no offset normalisation):
  a: straight (0, 0) -> (200, 0) heading east
  b: arc of R = 300 m turning left by 40 deg (dense shape points), centre (200, 300)
  c: straight 150 m along the tangent at the end of b
  x: a lone 1-lane edge far away (for "route not connected")
"""

from __future__ import annotations

import math
import os
import pickle
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import sumolib
import sumolib.geomhelper as gh

from ecas.bridge.sumo import SumoWorld, psi_from_sumo_angle, sumo_angle_from_psi
from ecas.ego_controller.errors import ConfigError, EcasError
from ecas.ego_controller.types import Obstacle

R_CURVE = 300.0
LANE_W = 3.2
DATA = Path(__file__).resolve().parents[1] / "data" / "sumo_bridge"
LANE0_Y = -1.5 * LANE_W  # netconvert's default spreadType "right": the edge line is the road's left border
DT = 0.1


def _netconvert() -> str:
    try:
        import sumo  # eclipse-sumo wheel: ships the binaries, no SUMO_HOME needed

        exe = os.path.join(sumo.SUMO_HOME, "bin", "netconvert")
        if os.path.isfile(exe):
            return exe
    except ImportError:
        pass
    for cand in (os.path.join(os.path.dirname(sys.executable), "netconvert"), shutil.which("netconvert")):
        if cand and os.path.isfile(cand):
            return cand
    pytest.fail("netconvert not found (install eclipse-sumo)")


def _arc_points(n: int = 60) -> list[tuple[float, float]]:
    th0, dth = -math.pi / 2, math.radians(40.0)
    return [
        (200.0 + R_CURVE * math.cos(th0 + dth * i / n), R_CURVE + R_CURVE * math.sin(th0 + dth * i / n))
        for i in range(n + 1)
    ]


@pytest.fixture(scope="module")
def curve_net(tmp_path_factory) -> str:
    d = tmp_path_factory.mktemp("curve_net")
    arc = _arc_points()
    end = arc[-1]
    tang = math.radians(40.0)  # heading at the end of the arc (CCW from east)
    n3 = (end[0] + 150.0 * math.cos(tang), end[1] + 150.0 * math.sin(tang))
    (d / "t.nod.xml").write_text(
        "<nodes>\n"
        '  <node id="n0" x="0" y="0"/>\n'
        '  <node id="n1" x="200" y="0"/>\n'
        f'  <node id="n2" x="{end[0]:.4f}" y="{end[1]:.4f}"/>\n'
        f'  <node id="n3" x="{n3[0]:.4f}" y="{n3[1]:.4f}"/>\n'
        '  <node id="x0" x="0" y="-200"/>\n'
        '  <node id="x1" x="100" y="-200"/>\n'
        "</nodes>\n"
    )
    shape = " ".join(f"{x:.4f},{y:.4f}" for x, y in arc)
    attrs = f'numLanes="2" speed="30" width="{LANE_W}"'
    (d / "t.edg.xml").write_text(
        "<edges>\n"
        f'  <edge id="a" from="n0" to="n1" {attrs}/>\n'
        f'  <edge id="b" from="n1" to="n2" {attrs} shape="{shape}"/>\n'
        f'  <edge id="c" from="n2" to="n3" {attrs}/>\n'
        f'  <edge id="x" from="x0" to="x1" numLanes="1" speed="30" width="{LANE_W}"/>\n'
        "</edges>\n"
    )
    out = d / "curve.net.xml"
    subprocess.run(
        [
            _netconvert(),
            "-n", str(d / "t.nod.xml"),
            "-e", str(d / "t.edg.xml"),
            "-o", str(out),
            "--no-turnarounds",
            "--offset.disable-normalization",
        ],
        check=True,
        capture_output=True,
    )  # fmt: skip
    return str(out)


@pytest.fixture(scope="module")
def sumolib_net(curve_net):
    return sumolib.net.readNet(curve_net, withInternal=True)


@pytest.fixture
def world(curve_net):
    w = SumoWorld(curve_net, step_length_s=DT)
    yield w
    w.close()


def _lane_point_and_heading(shape, offset):
    p = gh.positionAtShapeOffset(shape, offset)
    # rotationAtShapeOffset returns radians CCW from east
    return p, gh.rotationAtShapeOffset(shape, offset)


def _angle_diff(a: float, b: float) -> float:
    return abs(math.remainder(a - b, 2 * math.pi))


def _pose_on(ref, s_m: float) -> tuple[float, float, float]:
    """(x, y, psi) on the reference polyline at arc length s_m (linear interpolation)."""
    i = int(np.clip(np.searchsorted(ref.s, s_m) - 1, 0, len(ref.s) - 2))
    u = (s_m - ref.s[i]) / (ref.s[i + 1] - ref.s[i])
    p, q = ref.xy[i], ref.xy[i + 1]
    x, y = p + u * (q - p)
    return float(x), float(y), math.atan2(q[1] - p[1], q[0] - p[0])


def _project_s(ref, xy) -> float:
    off, _dist = gh.polygonOffsetAndDistanceToPoint(tuple(xy), [tuple(p) for p in ref.xy])
    return off


# --------------------------------------------------------------------------- obstacle frames
def test_obstacle_centre_and_heading_on_the_curve_match_the_lane_geometry(world, sumolib_net):
    """Checks the bumper->centre and angle conventions: a SUMO-driven car on the R = 300 m curve is
    converted to an Obstacle whose centre lies on the lane centre line (within 0.2 m) length/2 behind
    SUMO's front-bumper lane position, and whose psi matches the lane tangent (within 0.02 rad)."""
    world.add_obstacle("car0", "b", 0, 5.0, 15.0, length_m=5.0, width_m=2.0)
    world.add_obstacle("car1", "b", 1, 5.0, 15.0, length_m=4.0, width_m=1.7)
    n_checked = 0
    for _ in range(120):
        world.step()
        obs = {o.id: o for o in world.obstacles((300.0, 60.0), range_m=1000.0)}
        for vid, lane_id in (("car0", "b_0"), ("car1", "b_1")):
            st = world.sumo_state(vid)
            if st.lane_id != lane_id or not 10.0 < st.lane_pos_m < 190.0:
                continue
            o = obs[vid]
            assert isinstance(o, Obstacle) and o.length == st.length_m and o.width == st.width_m
            lane = sumolib_net.getLane(lane_id)
            shape = lane.getShape()
            # SUMO lane positions are in the lane's `length`; the drawn shape may be slightly longer
            scale = gh.polyLength(shape) / lane.getLength()
            off, dist = gh.polygonOffsetAndDistanceToPoint((o.x, o.y), shape)
            assert dist < 0.2, f"{vid}: centre {dist:.3f} m off the lane centre line"
            expected_off = (st.lane_pos_m - o.length / 2) * scale
            assert abs(off - expected_off) < 0.2, f"{vid}: centre at {off:.2f} m along the lane, not {expected_off:.2f}"
            _p, tangent = _lane_point_and_heading(shape, off)
            assert _angle_diff(o.psi, tangent) < 0.02
            assert -math.pi <= o.psi < math.pi
            assert o.v == pytest.approx(st.speed_mps)
            n_checked += 1
    assert n_checked > 100


def test_sumo_angle_and_psi_convert_both_ways_in_the_project_range():
    """psi in [-pi, pi) (the range of ego_controller.angles.wrap_angle): west is -pi; an angle that is
    already in range comes back bit for bit; the round trip returns SUMO's angle."""
    assert psi_from_sumo_angle(90.0) == 0.0 and psi_from_sumo_angle(0.0) == pytest.approx(math.pi / 2)
    assert psi_from_sumo_angle(270.0) == -math.pi
    assert psi_from_sumo_angle(315.0) == pytest.approx(0.75 * math.pi)
    for deg in np.linspace(0.0, 359.9, 3600):
        psi = psi_from_sumo_angle(float(deg))
        assert -math.pi <= psi < math.pi
        assert sumo_angle_from_psi(psi) == pytest.approx(deg, abs=1e-9)
        raw = math.radians(90.0 - deg)
        if -math.pi <= raw < math.pi:
            assert psi == raw


def test_obstacle_on_the_straight_heads_east_and_range_and_exclude_filter(world):
    """psi = 0 for a car heading east, centre = front bumper - length/2; range_m and exclude filter."""
    world.add_obstacle("east", "a", 0, 50.0, 0.0, length_m=4.0)
    world.add_obstacle("far", "c", 0, 100.0, 0.0)
    world.step()
    obs = world.obstacles((0.0, 0.0), range_m=150.0)
    assert [o.id for o in obs] == ["east"]
    o = obs[0]
    assert (o.x, o.y, o.psi) == pytest.approx((48.0, LANE0_Y, 0.0), abs=1e-6)
    assert world.obstacles((0.0, 0.0), range_m=150.0, exclude=("east",)) == []
    assert {o.id for o in world.obstacles((0.0, 0.0), range_m=1e4)} == {"east", "far"}


# --------------------------------------------------------------------------- reference
def test_ego_road_follows_the_lanes_through_the_junctions_with_correct_widths(world, sumolib_net):
    """The road model of a -> b -> c from lane 0: one line through the internal junction lanes, a station
    every metre, each within 0.11 m of the SUMO shape of the lane it is labelled with (the fit's tube
    on lanes is 0.1 m; inside junctions 0.6 m), the lanes a_0, b_0, c_0 in order, the corridor of 2 lanes of
    3.2 m (right 1.6 m, left 4.8 m, to the fit's 0.11 m), friction 1, limit 30 m/s, and the length of the
    lanes' shapes (0.5 m: the fit rounds the joints)."""
    road = world.ego_road(["a", "b", "c"], 0, 0.0, 20.0)
    g = road.geometry
    steps = np.hypot(*np.diff(g.xy, axis=0).T)
    assert steps.max() <= 1.01 and steps.min() > 0.9
    for p, lid in zip(g.xy[::5], g.lane_ids[::5], strict=True):
        dist = gh.polygonOffsetAndDistanceToPoint(tuple(p), sumolib_net.getLane(lid).getShape())[1]
        assert dist < (0.61 if lid.startswith(":") else 0.11), (lid, dist)
    assert any(lid.startswith(":") for lid in g.lane_ids), "internal junction lanes are part of the line"
    assert [lid for lid in dict.fromkeys(g.lane_ids) if not lid.startswith(":")] == ["a_0", "b_0", "c_0"]
    assert np.allclose(g.right_width_m, 1.6, atol=0.11) and np.allclose(g.left_width_m, 4.8, atol=0.11)
    assert np.allclose(g.friction, 1.0) and np.allclose(g.speed_limit_mps, 30.0)
    expected_len = sum(gh.polyLength(sumolib_net.getLane(lid).getShape()) for lid in dict.fromkeys(g.lane_ids))
    assert g.length_m == pytest.approx(expected_len, abs=0.5)
    on_b = np.array([lid == "b_0" for lid in g.lane_ids])  # the curve: the lane 0 centre, radius R - LANE0_Y
    r = np.hypot(g.xy[on_b, 0] - 200.0, g.xy[on_b, 1] - R_CURVE)
    assert np.allclose(r, R_CURVE - LANE0_Y, atol=0.11)
    ref = road.reference()
    assert ref.length == pytest.approx(g.length_m, abs=1.0) and np.all(ref.speed_cap <= 30.0 + 1e-9)

    g1 = world.ego_road(["a", "b", "c"], 1, 0.0, 20.0).geometry
    assert np.allclose(g1.right_width_m, 4.8, atol=0.11) and np.allclose(g1.left_width_m, 1.6, atol=0.11)
    with pytest.raises(ConfigError, match="lane 7 is not a lane of edge 'a'"):
        world.ego_road(["a", "b"], 7, 0.0, 20.0)


def test_ego_road_of_an_ego_id_uses_its_route(world):
    world.add_ego("ego", ["a", "b"], 1, 10.0, 10.0)
    g = world.ego_road("ego", 1, 10.0, 10.0).geometry
    assert g.lane_ids[0] == "a_1" and g.lane_ids[-1] == "b_1"
    with pytest.raises(ConfigError, match="not an ego"):
        world.ego_road("nobody", 0, 0.0, 10.0)


# --------------------------------------------------------------------------- push_ego
@pytest.mark.parametrize(
    "where",
    ["straight", "curve_offset", "heading_west"],
)
def test_push_ego_pose_reads_back_as_front_bumper_and_sumo_angle(world, where):
    """SUMO's getPosition equals the front bumper of the pushed CG (within 0.05 m), its angle is
    90 - degrees(psi) (deg clockwise from north), and the Obstacle of the ego comes back at the centre."""
    L, cg_to_front = 4.6, 2.3 + 1.1  # CG 1.1 m ahead of the geometric centre
    world.add_ego("ego", ["a", "b", "c"], 0, 30.0, 10.0, length_m=L, width_m=1.9)
    world.step()
    ref = world.ego_road("ego", 0, 30.0, 10.0).geometry
    for k, s_m in enumerate(np.linspace(60.0, 380.0, 25)):
        x, y, psi = _pose_on(ref, s_m)
        if where == "curve_offset":  # 0.6 m left of the lane centre, yawed by 0.05 rad
            x, y, psi = x - 0.6 * math.sin(psi), y + 0.6 * math.cos(psi), psi + 0.05
        elif where == "heading_west":  # reversed heading, psi near +-pi
            psi = math.remainder(psi + math.pi, 2 * math.pi)
        world.push_ego("ego", x, y, psi, 10.0, L, cg_to_front)
        world.step()
        st = world.sumo_state("ego")
        fx, fy = x + cg_to_front * math.cos(psi), y + cg_to_front * math.sin(psi)
        assert math.hypot(st.x_front - fx, st.y_front - fy) < 0.05, (k, st)
        assert _angle_diff(math.radians(90.0 - st.angle_deg), psi) < 1e-6
        assert st.speed_mps == pytest.approx(10.0)
        (me,) = world.obstacles((x, y), exclude=())
        cx, cy = x + (cg_to_front - L / 2) * math.cos(psi), y + (cg_to_front - L / 2) * math.sin(psi)
        assert (me.x, me.y) == pytest.approx((cx, cy), abs=0.05)
        assert _angle_diff(me.psi, psi) < 1e-6
        assert world.obstacles((x, y)) == []  # the ego is excluded by default


def test_push_ego_rejects_a_length_other_than_the_inserted_one_and_non_finite_values(world):
    world.add_ego("ego", ["a"], 0, 30.0, 10.0, length_m=4.5)
    with pytest.raises(ConfigError, match=r"push_ego.length_m: 4.8 m differs from the 4.5 m"):
        world.push_ego("ego", 30.0, LANE0_Y, 0.0, 10.0, 4.8, 2.0)
    with pytest.raises(ConfigError, match="push_ego.psi_rad"):
        world.push_ego("ego", 30.0, LANE0_Y, float("nan"), 10.0, 4.5, 2.0)
    with pytest.raises(ConfigError, match="not an ego"):
        world.push_ego("car", 30.0, LANE0_Y, 0.0, 10.0, 4.5, 2.0)


def test_a_follower_brakes_behind_the_pushed_ego_and_never_overlaps_it(world):
    """The ego, moved by push_ego at 5 m/s along lane 0 (through the a -> b junction), is seen by SUMO's
    traffic: a follower inserted 110 m behind at 20 m/s in the same lane (lane changes disabled) slows
    to the ego's speed and its front never passes the ego's rear."""
    L, cg_to_front = 4.5, 2.25
    world.add_ego("ego", ["a", "b", "c"], 0, 150.0, 5.0, length_m=L)
    world.add_obstacle("follower", "a", 0, 40.0, 20.0)
    ref = world.ego_road("ego", 0, 150.0, 5.0).geometry
    s_front = 150.0
    min_gap, speeds = math.inf, []
    for _ in range(int(25.0 / DT)):
        s_front += 5.0 * DT
        x, y, psi = _pose_on(ref, s_front - cg_to_front)
        world.push_ego("ego", x, y, psi, 5.0, L, cg_to_front)
        world.step()
        f = world.sumo_state("follower")
        assert f.lane_id in ("a_0", ":n1_0_0", "b_0"), f"follower left lane 0: {f.lane_id}"
        gap = (s_front - L) - _project_s(ref, (f.x_front, f.y_front))
        min_gap = min(min_gap, gap)
        speeds.append(f.speed_mps)
        assert world.collisions() == []
    assert max(speeds) == pytest.approx(20.0, abs=0.5)
    assert speeds[-1] < 6.0, "the follower slowed down to the ego's speed"
    assert min_gap > 0.0, f"the follower overlapped the ego (gap {min_gap:.2f} m)"


# --------------------------------------------------------------------------- obstacles behaviour
def test_obstacles_keep_speed_stand_still_and_brake_on_schedule(world):
    """speed 0 = stays put (30 s, no teleport); a moving one keeps its speed and lane; brake_at_s /
    brake_decel_mps2 decelerate it at that rate from that time to a stop."""
    world.add_obstacle("stopped", "a", 0, 120.0, 0.0)
    world.add_obstacle("cruise", "a", 1, 10.0, 12.0)
    world.add_obstacle("braker", "b", 0, 10.0, 15.0, brake_at_s=2.0, brake_decel_mps2=6.0)
    v_braker = {}
    for _ in range(int(30.0 / DT)):
        world.step()
        t = round(world.time_s, 6)
        if world.vehicle_exists("braker"):
            v_braker[t] = world.sumo_state("braker").speed_mps
        if t <= 10.0:
            assert world.sumo_state("cruise").speed_mps == pytest.approx(12.0)
            assert world.sumo_state("cruise").lane_id.endswith("_1")
    st = world.sumo_state("stopped")
    assert (st.lane_id, st.speed_mps) == ("a_0", 0.0) and st.lane_pos_m == pytest.approx(120.0)
    assert v_braker[1.9] == pytest.approx(15.0)
    assert v_braker[3.0] == pytest.approx(15.0 - 6.0 * 1.0, abs=0.2)
    assert v_braker[5.0] == 0.0 and v_braker[20.0] == 0.0
    assert world.teleported() == set()


def test_collisions_are_reported_when_the_ego_is_pushed_onto_a_stopped_obstacle(world):
    """collision.action warn: SUMO reports the overlap as plain dicts naming both vehicles."""
    world.add_obstacle("stopped", "a", 0, 100.0, 0.0)  # rear bumper at 95.5 m
    world.add_ego("ego", ["a", "b"], 0, 60.0, 0.0)
    world.step()
    assert world.collisions() == []
    world.push_ego("ego", 96.0, LANE0_Y, 0.0, 3.0, 4.5, 2.25)  # front at 98.25 m: 2.75 m overlap
    world.step()
    cols = world.collisions()
    assert cols and {cols[0]["collider"], cols[0]["victim"]} == {"ego", "stopped"}
    assert cols[0]["lane"] == "a_0" and isinstance(cols[0]["time_s"], float)
    pickle.dumps(cols)  # plain data


# --------------------------------------------------------------------------- lifecycle
def test_a_second_world_is_refused_and_a_new_one_starts_after_close(curve_net):
    """libsumo runs one simulation per process and a second start() silently replaces the first."""
    w1 = SumoWorld(curve_net)
    try:
        with pytest.raises(EcasError, match="one simulation per process; close the running one first"):
            SumoWorld(curve_net)
        w1.add_obstacle("car", "a", 0, 10.0, 0.0)
        w1.step()
        assert w1.vehicle_exists("car")  # the refused attempt did not disturb the running one
    finally:
        w1.close()
    w1.close()  # idempotent
    with pytest.raises(EcasError, match="closed"):
        w1.step()
    with SumoWorld(curve_net, seed=7) as w2:
        w2.step()
        assert w2.time_s == pytest.approx(DT)
        assert not w2.vehicle_exists("car")
    assert w2.closed


def test_a_world_dropped_without_close_does_not_block_the_next_one(curve_net):
    """A SumoWorld garbage-collected without close() ends its simulation (weakref finalizer)."""
    SumoWorld(curve_net).step()  # not kept: collected at once in CPython
    with SumoWorld(curve_net) as w:
        assert w.time_s == 0.0


def test_route_file_traffic_is_observed_and_arrivals_are_recorded(curve_net):
    """Vehicles from route files are obstacles like any other; arrived() collects those that finished."""
    with SumoWorld(curve_net, [DATA / "traffic.rou.xml"]) as w:
        seen = set()
        for _ in range(int(40.0 / DT)):
            w.step()
            for o in w.obstacles((300.0, 60.0), range_m=1e4):
                seen.add(o.id)
                assert (o.length, o.width) == (4.0, 1.7)
        assert seen == {"quick", "slow"}
        assert "quick" in w.arrived() and not w.vehicle_exists("quick")


def test_libsumo_errors_become_picklable_ecas_errors_with_context(world):
    """TraCIException (a SWIG object) does not pickle: the boundary re-raises EcasError with its text."""
    world.step()
    with pytest.raises(EcasError) as info:
        world.sumo_state("ghost")
    err = info.value
    assert type(err) is EcasError and "ghost" in str(err) and "reading vehicle" in str(err)
    assert err.__cause__ is None and err.__suppress_context__
    again = pickle.loads(pickle.dumps(err))
    assert str(again) == str(err)


@pytest.mark.parametrize(
    ("content", "match"),
    [
        (None, "not a complete, well-formed XML"),  # truncated copy of a real net
        ("this is not xml at all\n", "not a complete, well-formed XML"),
        ('<?xml version="1.0"?>\n<routes><vType id="t"/></routes>\n', r"root element is <routes>, expected <net>"),
        ("", "not a complete, well-formed XML|empty"),
    ],
    ids=["truncated", "not-xml", "not-a-net", "empty"],
)
def test_bad_net_files_are_config_errors_before_libsumo_sees_them(curve_net, tmp_path, content, match):
    bad = tmp_path / "bad.net.xml"
    if content is None:
        data = open(curve_net, "rb").read()
        bad.write_bytes(data[: len(data) * 2 // 3])
    else:
        bad.write_text(content)
    with pytest.raises(ConfigError, match=match) as info:
        SumoWorld(bad)
    assert str(info.value).startswith(f"{bad}:")
    with SumoWorld(curve_net):  # nothing was left running
        pass


def test_missing_files_bad_route_files_and_options_are_config_errors(curve_net, tmp_path, monkeypatch):
    with pytest.raises(ConfigError, match="network file not found"):
        SumoWorld(tmp_path / "missing.net.xml")
    rou = tmp_path / "cut.rou.xml"
    rou.write_text('<routes>\n  <vehicle id="v" depart="0">\n    <route edges="a b"/>\n')
    with pytest.raises(ConfigError, match=f"{rou}: not a complete"):
        SumoWorld(curve_net, [rou])
    with pytest.raises(ConfigError, match="extra_options: --seed is set by the SumoWorld argument seed"):
        SumoWorld(curve_net, extra_options=("--seed", "3"))
    with pytest.raises(ConfigError, match="SUMO refused to start.*no-such-option"):
        SumoWorld(curve_net, extra_options=("--no-such-option", "1"))
    with pytest.raises(ConfigError, match="collision_action"):
        SumoWorld(curve_net, collision_action="explode")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    if sys.platform.startswith("linux"):
        with pytest.raises(ConfigError, match="gui: True needs a display"):
            SumoWorld(curve_net, gui=True)
    with SumoWorld(curve_net, extra_options=("--time-to-teleport", "100")) as w:
        assert "100" in w.command and w.command.count("--time-to-teleport") == 1
    # SUMO takes either the sublane model or lanechange.duration: the default sublane model gives way
    with SumoWorld(curve_net) as w:
        assert "--lateral-resolution" in w.command
    with SumoWorld(curve_net, extra_options=("--lanechange.duration", "2.0")) as w:
        assert "--lateral-resolution" not in w.command
        w.step()


# --------------------------------------------------------------------------- validation
def test_add_ego_validation_names_the_key(world):
    with pytest.raises(ConfigError, match=r"ego.route: edges 'a' -> 'x' are not connected"):
        world.add_ego("ego", ["a", "x"], 0, 10.0, 10.0)
    with pytest.raises(ConfigError, match=r"ego.route: edges 'b' -> 'a' are not connected"):
        world.add_ego("ego", ["a", "b", "a"], 0, 10.0, 10.0)
    with pytest.raises(ConfigError, match=r"ego.route: edge 'nope' is not in the network"):
        world.add_ego("ego", ["a", "nope"], 0, 10.0, 10.0)
    with pytest.raises(ConfigError, match=r"ego.route: the route is empty"):
        world.add_ego("ego", [], 0, 10.0, 10.0)
    with pytest.raises(ConfigError, match=r"ego.lane: 2 is not a lane index of edge 'a' \(0..1\)"):
        world.add_ego("ego", ["a", "b"], 2, 10.0, 10.0)
    with pytest.raises(ConfigError, match=r"ego.depart_pos: 250 m is outside \[0, 19\d\.\d+\] m"):
        world.add_ego("ego", ["a", "b"], 0, 250.0, 10.0)
    with pytest.raises(ConfigError, match=r"ego.speed: -1 m/s is outside \[0.0, 150.0\] m/s"):  # params.Limit
        world.add_ego("ego", ["a"], 0, 10.0, -1.0)
    with pytest.raises(ConfigError, match=r"ego.width: 12 m is outside \[0.1, 10.0\] m"):
        world.add_ego("ego", ["a"], 0, 10.0, 10.0, width_m=12.0)
    world.add_ego("ego", ["a", "b"], 0, 10.0, np.int64(10), np.float32(4.5))  # numpy scalars are numbers
    with pytest.raises(ConfigError, match=r"ego.id: a vehicle 'ego' already exists"):
        world.add_ego("ego", ["a"], 1, 10.0, 10.0)
    world.step()
    assert world.vehicle_exists("ego") and world.egos == ("ego",)


def test_add_obstacle_validation_names_the_key(world):
    with pytest.raises(ConfigError, match=r"obstacle\[3\].edge: edge 'zz' is not in the network"):
        world.add_obstacle("o", "zz", 0, 10.0, 0.0, index=3)
    with pytest.raises(ConfigError, match=r"obstacle\[3\].lane: 1 is not a lane index of edge 'x'"):
        world.add_obstacle("o", "x", 1, 10.0, 0.0, index=3)
    with pytest.raises(ConfigError, match=r"obstacle\[0\].pos: 120 m is outside"):
        world.add_obstacle("o", "x", 0, 120.0, 0.0, index=0)
    with pytest.raises(ConfigError, match=r"obstacle\['o'\].length: 0 m is outside \[0.1, 50.0\] m"):
        world.add_obstacle("o", "a", 0, 10.0, 0.0, length_m=0.0)
    with pytest.raises(ConfigError, match=r"obstacle\['o'\].speed: expected a finite number, got nan"):
        world.add_obstacle("o", "a", 0, 10.0, math.nan)
    with pytest.raises(ConfigError, match=r"brake_at_s and brake_decel_mps2 go together"):
        world.add_obstacle("o", "a", 0, 10.0, 5.0, brake_at_s=1.0)


def test_an_ego_is_inserted_even_where_sumo_insertion_checks_would_refuse(world):
    """A plain vehicle.add at 25 m/s 20 m behind a stopped car waits forever in SUMO 1.28; add_ego
    places the ego there at the next step anyway (the scenario asked for it)."""
    world.add_obstacle("stopped", "a", 0, 60.0, 0.0)
    world.step()
    world.add_ego("ego", ["a", "b"], 0, 40.0, 25.0)
    world.step()
    assert world.vehicle_exists("ego")
    st = world.sumo_state("ego")
    assert st.lane_id == "a_0" and st.lane_pos_m == pytest.approx(40.0)


# --------------------------------------------------------------------------- cost
@pytest.mark.bench
def test_obstacles_and_push_ego_are_cheap_with_30_vehicles(world, capsys):
    """obstacles() runs at 10 Hz in the loop: it must cost well under 1 ms with ~30 vehicles."""
    for i in range(30):
        world.add_obstacle(f"v{i}", "a" if i < 16 else "b", i % 2, 10.0 + 12.0 * (i % 16 // 2), 10.0)
    world.add_ego("ego", ["a", "b", "c"], 0, 5.0, 10.0)
    world.step()
    assert len(world.vehicle_ids()) == 31
    t_obs, t_push = [], []
    for k in range(300):
        t0 = time.perf_counter()
        obs = world.obstacles((100.0, 0.0))
        t1 = time.perf_counter()
        world.push_ego("ego", 5.0 + 0.01 * k, LANE0_Y, 0.0, 10.0, 4.5, 2.25)
        t2 = time.perf_counter()
        t_obs.append(t1 - t0)
        t_push.append(t2 - t1)
    assert len(obs) == 30
    med_obs, med_push = statistics.median(t_obs) * 1e6, statistics.median(t_push) * 1e6
    with capsys.disabled():
        print(f"\n  obstacles() with 30 vehicles: {med_obs:.0f} us median; push_ego(): {med_push:.1f} us median")
    assert med_obs < 1000.0
    assert med_push < 500.0


def test_centre_line_spikes_from_backward_internal_lanes_are_dropped():
    """netconvert can leave a centimetre-long internal lane pointing backwards at a joint in a curve;
    the reference must not double back there (the heading would flip for one segment)."""
    from ecas.bridge.road.geometry import forward_points

    pts = [(0.0, 0.0), (10.0, 0.0), (9.99, 0.001), (20.0, 0.0), (30.0, 0.0)]
    keep = forward_points(pts)
    kept = [pts[i] for i in keep]
    d = np.diff(np.asarray(kept), axis=0)
    assert ((d[:-1] * d[1:]).sum(axis=1) > 0).all() and kept[0] == pts[0] and kept[-1] == pts[-1]
    assert forward_points([(0.0, 0.0), (5.0, 0.0), (5.0, 5.0), (0.0, 5.0)]) == [0, 1, 2, 3]  # long: kept
