"""The lane-level route (bridge/road/lane_plan.py) on synthetic networks: connected, permitted, fewest
lane changes, and clear errors for routes with no lane sequence."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ecas.bridge.road.facts import LaneFacts, LinkFacts
from ecas.bridge.road.lane_plan import plan_lanes
from ecas.ego_controller.errors import ConfigError

LEN_M = 300.0  # m, every synthetic edge: long enough for any number of changes at 100 m each


def _lane(edge: str, i: int, permitted: bool = True, length: float = LEN_M) -> LaneFacts:
    shape = np.array([[0.0, 3.2 * i], [length, 3.2 * i]])
    return LaneFacts(f"{edge}_{i}", i, shape, 3.2, length, 1.0, 30.0, permitted)


class Net:
    """Edges e0..e{m-1} with given lane counts, permissions and links (from_lane -> (edge, to index))."""

    def __init__(self, lanes: list[list[bool]], links: dict[str, list[int]], length: float = LEN_M):
        self.edges = [f"e{k}" for k in range(len(lanes))]
        self.lanes = {
            e: [_lane(e, i, p, length) for i, p in enumerate(ps)] for e, ps in zip(self.edges, lanes, strict=True)
        }
        self.links = links  # "e{k}_{i}" -> indices of lanes of e{k+1}

    def lanes_of(self, edge: str) -> list[LaneFacts]:
        return self.lanes[edge]

    def links_of(self, lane_id: str) -> list[LinkFacts]:
        edge, i = lane_id.rsplit("_", 1)
        k = int(edge[1:])
        return [
            LinkFacts(lane_id, f"e{k + 1}_{j}", j, (f":j{k}_{i}_{j}",), "s", True, "M")
            for j in self.links.get(lane_id, [])
        ]

    def plan(self, depart: int, change_m: float = 100.0):
        return plan_lanes(self.edges, self.lanes_of, self.links_of, depart, lambda k: change_m, lambda e: f"J{e}")


def brute_force(net: Net, depart: int) -> float:
    """The fewest lane changes over every sequence of (exit lane, link) choices (inf: none exists)."""
    m = len(net.edges)
    best = float("inf")
    lanes = [net.lanes[e] for e in net.edges]

    def crossable(k: int, a: int, b: int) -> bool:
        return all(lanes[k][i].permitted for i in range(min(a, b), max(a, b) + 1))

    def walk(k: int, entry: int, changes: int) -> None:
        nonlocal best
        if not lanes[k][entry].permitted:
            return
        if k == m - 1:
            best = min(best, changes)
            return
        for x in range(len(lanes[k])):
            if not crossable(k, entry, x):
                continue
            for j in net.links.get(f"{net.edges[k]}_{x}", []):
                walk(k + 1, j, changes + abs(x - entry))

    walk(0, depart, 0)
    return best


@st.composite
def networks(draw):
    m = draw(st.integers(2, 5))
    lanes = [[draw(st.booleans()) or i == 0 for i in range(draw(st.integers(1, 4)))] for _ in range(m)]
    links: dict[str, list[int]] = {}
    for k in range(m - 1):
        for i in range(len(lanes[k])):
            links[f"e{k}_{i}"] = sorted(draw(st.sets(st.integers(0, len(lanes[k + 1]) - 1), max_size=2)))
    depart = draw(st.integers(0, len(lanes[0]) - 1))
    return Net(lanes, links), depart


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(networks())
def test_lane_plan_is_connected_permitted_and_has_the_fewest_changes(case):
    """Against a brute-force search over every lane sequence: the plan exists exactly when one exists,
    follows links only, uses permitted lanes only (also the ones a change crosses), and has the fewest
    lane changes (exact: integer counts)."""
    net, depart = case
    best = brute_force(net, depart)
    if best == float("inf"):
        with pytest.raises(ConfigError):
            net.plan(depart)
        return
    plan = net.plan(depart)
    assert plan.changes == best
    assert plan.steps[0].entry == depart
    for k, stp in enumerate(plan.steps):
        lo, hi = sorted((stp.entry, stp.exit))
        assert all(stp.lanes[i].permitted for i in range(lo, hi + 1))
        if k + 1 < len(plan.steps):
            assert stp.link is not None
            assert stp.link.from_lane == stp.lanes[stp.exit].id
            assert stp.link.to_index in net.links[stp.link.from_lane]
            assert plan.steps[k + 1].entry == stp.link.to_index


def test_a_lane_that_ends_is_left_before_its_end_and_late():
    """A 3-lane edge whose left lane has no link (a lane drop), then two more edges: the ego in the left
    lane changes once, on the edge where its lane ends (the later of two equally short plans)."""
    net = Net([[True] * 3, [True] * 3, [True] * 2], {"e0_0": [0], "e0_1": [1], "e0_2": [2], "e1_0": [0], "e1_1": [1]})
    plan = net.plan(2)
    assert plan.changes == 1
    assert [(s.entry, s.exit) for s in plan.steps] == [(2, 2), (2, 1), (1, 1)]


def test_a_change_moves_to_an_earlier_edge_when_the_edge_is_too_short():
    """Two changes are needed before a turn that leaves from lane 0; the last edge before it is 120 m, room
    for one 100 m change only: the other happens on the edge before."""
    lanes = [[True] * 3, [True] * 3, [True]]
    links = {"e0_0": [0], "e0_1": [1], "e0_2": [2], "e1_0": [0]}
    net = Net(lanes, links)
    net.lanes["e1"] = [_lane("e1", i, True, 120.0) for i in range(3)]
    plan = net.plan(2)
    assert plan.changes == 2
    assert [(s.entry, s.exit) for s in plan.steps[:2]] == [(2, 1), (1, 0)]


def test_a_lane_closed_to_the_vehicle_class_is_not_driven_or_crossed():
    """The only link to e1 leaves from lane 0; lane 1 (between the ego in lane 2 and lane 0) admits no
    passenger cars: no plan, and the error names the edges, the junction and the vehicle class."""
    net = Net([[True, False, True], [True]], {"e0_0": [0]})
    with pytest.raises(ConfigError, match=r"'e0' to 'e1' at junction 'Je0'.*vehicle class passenger"):
        net.plan(2)


def test_consecutive_edges_without_any_link_are_an_error_naming_them():
    net = Net([[True, True], [True]], {})
    with pytest.raises(ConfigError, match=r"no lane of 'e0' connects to 'e1' at junction 'Je0'"):
        net.plan(0)


def test_a_departure_lane_closed_to_the_class_is_an_error():
    net = Net([[True, False], [True]], {"e0_0": [0], "e0_1": [0]})
    with pytest.raises(ConfigError, match="does not admit vehicle class passenger"):
        net.plan(1)


def test_the_lane_ids_of_a_plan_run_through_the_internal_lanes():
    net = Net([[True, True], [True, True]], {"e0_0": [0], "e0_1": [1]})
    plan = net.plan(1)
    assert plan.lane_ids() == ["e0_1", ":j0_1_1", "e1_1"]


@pytest.mark.parametrize("n_lanes", [1, 2, 3])
def test_every_lane_of_a_straight_multilane_road_keeps_its_lane(n_lanes):
    """Lane i links to lane i on every edge: a plan from any lane has no change."""
    lanes = [[True] * n_lanes for _ in range(4)]
    links = {f"e{k}_{i}": [i] for k, i in itertools.product(range(3), range(n_lanes))}
    net = Net(lanes, links)
    for depart in range(n_lanes):
        assert net.plan(depart).changes == 0
