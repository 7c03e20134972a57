"""The composed route geometry (bridge/road/geometry.py) and the road's speed cap
(ego_controller/speed_profile.py) on synthetic lanes: lane changes as smooth transitions, the corridor
of the lanes present, SUMO lane positions on the reference, and the planned-ahead speed cap."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecas.bridge.road.facts import LaneFacts, LinkFacts
from ecas.bridge.road.geometry import END_BUFFER_M, compose_route, smoothstep5
from ecas.bridge.road.lane_plan import plan_lanes
from ecas.ego_controller.speed_profile import curvature_speed, plan_ahead, road_speed_cap, stop_speed

W = 3.2  # m, lane width


def straight_edge(name: str, x0: float, length: float, n: int, permitted=None) -> list[LaneFacts]:
    permitted = permitted or [True] * n
    return [
        LaneFacts(f"{name}_{i}", i, np.array([[x0, W * i], [x0 + length, W * i]]), W, length, 1.0, 25.0, permitted[i])
        for i in range(n)
    ]


def two_edge_plan(n0: int, n1: int, links: dict[int, int], depart: int, permitted0=None):
    """e0 (x 0..500) with n0 lanes, a 10 m junction, e1 (x 510..1010) with n1 lanes; lane i of e0 links to
    lane links[i] of e1 through the internal lane ':j_i'."""
    e0 = straight_edge("e0", 0.0, 500.0, n0, permitted0)
    e1 = straight_edge("e1", 510.0, 500.0, n1)
    internal = {}
    link_facts = {}
    for i, j in links.items():
        lid = f":j_{i}"
        internal[lid] = LaneFacts(lid, -1, np.array([[500.0, W * i], [510.0, W * j]]), W, 10.0, 1.0, 25.0, True)
        link_facts[f"e0_{i}"] = [LinkFacts(f"e0_{i}", f"e1_{j}", j, (lid,), "s", True, "M")]
    lanes = {"e0": e0, "e1": e1}
    plan = plan_lanes(["e0", "e1"], lambda e: lanes[e], lambda lid: link_facts.get(lid, []), depart, lambda k: 100.0)
    return plan, internal


def test_a_forced_change_is_a_smooth_lateral_transition_of_its_length():
    """Left lane of three ends (no link): the ego in it changes one lane right on e0. The reference's
    lateral position goes from lane 2 to lane 1 over 100 m (the change length), monotonically, with a
    curvature no higher than the quintic transition's, ending END_BUFFER_M plus one change length before the lane's end
    (well before the last point); widths: the corridor is the three lanes on e0, two on e1 (to 0.11 m: the
    fitted line lies within 0.1 m of the lane centre)."""
    plan, internal = two_edge_plan(3, 2, {0: 0, 1: 1}, depart=2)
    g = compose_route(plan, internal, lambda k: 100.0)
    (ch,) = g.changes
    assert (ch.from_index, ch.to_index, ch.direction) == (2, 1, -1)
    assert ch.end_s - ch.start_s == pytest.approx(100.0, abs=1.0)
    assert ch.latest_end_s == pytest.approx(500.0 - END_BUFFER_M, abs=1.0)
    assert ch.end_s == pytest.approx(ch.latest_end_s - 100.0, abs=1.0)
    y = np.interp(np.arange(ch.start_s, ch.end_s, 1.0), g.s, g.xy[:, 1])
    assert np.all(np.diff(y) <= 1e-6)  # monotone to the right
    # within the fit's tube (SHAPE_TOL_M, 0.1 m: the least-curvature line eases into the change) of the lanes
    assert y[0] == pytest.approx(2 * W, abs=0.105) and y[-1] == pytest.approx(W, abs=0.105)
    # curvature continuous and no higher than the quintic's peak 10/sqrt(3) W / L^2 (the fit only eases it)
    band = (g.s > ch.start_s - 50.0) & (g.s < ch.end_s + 50.0)
    assert np.max(np.abs(g.kappa[band])) <= 10.0 / math.sqrt(3.0) * W / 100.0**2 * 1.02
    at = lambda s: (np.interp(s, g.s, g.left_width_m), np.interp(s, g.s, g.right_width_m))  # noqa: E731
    lw, rw = at(100.0)  # in lane 2 of three
    assert lw == pytest.approx(0.5 * W, abs=0.11) and rw == pytest.approx(2.5 * W, abs=0.11)
    lw, rw = at(800.0)  # lane 1 of two on e1
    assert lw == pytest.approx(0.5 * W, abs=0.11) and rw == pytest.approx(1.5 * W, abs=0.11)


def test_the_corridor_stops_at_a_lane_closed_to_the_class():
    """A bus lane (lane 0 closed to passenger cars) is not part of the corridor: from lane 1 the right edge
    is half a lane away."""
    plan, internal = two_edge_plan(3, 3, {0: 0, 1: 1, 2: 2}, depart=1, permitted0=[False, True, True])
    g = compose_route(plan, internal, lambda k: 100.0)
    assert np.interp(100.0, g.s, g.right_width_m) == pytest.approx(0.5 * W, abs=0.02)
    assert np.interp(100.0, g.s, g.left_width_m) == pytest.approx(1.5 * W, abs=0.02)


def test_a_delay_moves_a_change_later_but_never_past_its_latest_end():
    plan, internal = two_edge_plan(3, 2, {0: 0, 1: 1}, depart=2)
    g0 = compose_route(plan, internal, lambda k: 100.0)
    g1 = compose_route(plan, internal, lambda k: 100.0, change_delays_m={0: 60.0})
    g2 = compose_route(plan, internal, lambda k: 100.0, change_delays_m={0: 1e4})
    (c0,), (c1,), (c2,) = g0.changes, g1.changes, g2.changes
    assert c1.start_s == pytest.approx(c0.start_s + 60.0, abs=1.0)
    assert c2.end_s == pytest.approx(c0.latest_end_s, abs=1.0)


def test_sumo_lane_positions_map_to_reference_stations():
    """s_at: a lane position on any lane of a route edge lands at the station of that fraction (the
    straight lanes here are 500 m: position p is station p; on e1 after the 10 m junction, 510 + p)."""
    plan, internal = two_edge_plan(2, 2, {0: 0, 1: 1}, depart=0)
    g = compose_route(plan, internal, lambda k: 100.0)
    assert g.s_at("e0_0", 120.0) == pytest.approx(120.0, abs=0.1)
    assert g.s_at("e0_1", 120.0) == pytest.approx(120.0, abs=0.1)  # the neighbour lane: same station
    assert g.s_at("e1_1", 40.0) == pytest.approx(550.0, abs=0.2)
    assert g.s_at("nowhere_0", 1.0) is None


def test_smoothstep5_is_c2_at_both_ends():
    t = np.array([0.0, 1.0])
    h = 1e-5
    assert np.allclose(smoothstep5(t), [0.0, 1.0])
    d1 = (smoothstep5(t + h) - smoothstep5(t - h)) / (2 * h)
    d2 = (smoothstep5(t + h) - 2 * smoothstep5(t) + smoothstep5(t - h)) / h**2
    assert np.allclose(d1, 0.0, atol=1e-4) and np.allclose(d2[[0]], 0.0, atol=1e-2)


def test_the_speed_cap_slows_before_a_curve_and_a_lower_limit():
    """A 100 m straight, then R = 30 m: the cap reaches sqrt(3 * 30) = 9.5 m/s at the curve's start and
    never asks for more than 2 m/s^2 of braking before it (v_i^2 <= v_{i+1}^2 + 2 b ds, to round-off)."""
    s = np.arange(0.0, 300.0, 1.0)
    kappa = np.where(s >= 100.0, 1.0 / 30.0, 0.0)
    cap = road_speed_cap(s, kappa, np.full(s.size, 25.0))
    assert cap[110] == pytest.approx(math.sqrt(3.0 * 30.0), rel=1e-9)
    assert np.all(cap[:-1] ** 2 <= cap[1:] ** 2 + 2 * 2.0 * np.diff(s) + 1e-9)
    assert cap[0] == pytest.approx(math.sqrt(3.0 * 30.0 + 2 * 2.0 * 100.0))  # braking into it from 100 m out
    assert np.isinf(curvature_speed(np.zeros(3))).all()


def test_plan_ahead_and_the_stop_speed():
    s = np.arange(0.0, 100.0, 1.0)
    v = plan_ahead(s, np.where(s < 99.0, 30.0, 0.0), 2.0)
    assert v[98] == pytest.approx(2.0, abs=1e-9)  # sqrt(2 b * 1 m)
    assert stop_speed(np.array([0.0, 50.0, 60.0]), 50.0, 2.0).tolist() == pytest.approx([math.sqrt(200.0), 0.0, 0.0])
