"""bridge/sumo/junctions.py against the real libsumo on the shipped junction networks: the signal of the
ego's own connection, and the foes of a connection (who they are, their distance and speed as SUMO has
them, priority, and that vehicles held by a red are left out).

signal_junction: fixed-time program, north-south green 0-30 s, yellow 30-34 s, all red 34-36 s, east-west
green 36-66 s (sumo_nets/roads/README.md). priority_junction: the major road east-west ('M'), the minor
road north-south ('m').
"""

from __future__ import annotations

import pytest

from ecas.bridge.sumo import SumoWorld
from ecas.bridge.sumo.junctions import JunctionQueries
from ecas.sumo_nets import data_path


def _run_to(sw: SumoWorld, t_s: float) -> None:
    while sw.api.simulation.getTime() < t_s - 1e-9:
        sw.step()


def _connection(sw: SumoWorld, from_lane: str, to_lane: str) -> tuple[str, str, tuple[str, ...]]:
    (lk,) = [lk for lk in sw.network.lane(from_lane).links if lk.lane == to_lane]
    return from_lane, to_lane, tuple(sw.network.internal_chain(lk.via))


def _car(sw: SumoWorld, vid: str, edges: list[str], pos_m: float, speed_mps: float) -> None:
    sw.api.route.add(f"r_{vid}", edges)
    sw.api.vehicle.add(vid, f"r_{vid}", departPos=str(pos_m), departSpeed=str(speed_mps), departLane="0")


def test_the_signal_of_a_connection_is_its_own_link_index_and_state():
    """signal() names the traffic light and the link index whose controlled link is exactly the ego's
    connection (getControlledLinks), and signal_state() reads the program: red for the west approach at
    t = 10 s (north-south green), green at t = 40 s (east-west green). Exact: both are SUMO's own data."""
    with SumoWorld(str(data_path("roads", "signal_junction/signal_junction.net.xml")), ()) as sw:
        jq = JunctionQueries(sw.api, sw.network)
        tls, index = jq.signal("w_in_0", "e_out_0")
        controlled = sw.api.trafficlight.getControlledLinks(tls)[index]
        assert any(link[0] == "w_in_0" and link[1] == "e_out_0" for link in controlled)
        assert jq.signal("w_in_0", "n_out_0") is None  # no such connection: the left turn leaves from lane 1
        _run_to(sw, 10.0)
        assert jq.signal_state(tls, index) == "r"
        _run_to(sw, 40.0)
        assert jq.signal_state(tls, index) in "Gg"


def test_a_major_road_car_is_a_priority_foe_of_the_minor_crossing_with_sumos_distance_and_speed():
    """A car approaching on the major road is a foe of the minor road's straight connection with
    has_priority, its distance to the junction SUMO's lane length minus its lane position and its speed
    SUMO's (to 1e-9: the same numbers); a car on the minor road is a foe of the major connection without
    priority; the ego's own id is excluded."""
    with SumoWorld(str(data_path("roads", "priority_junction/priority_junction.net.xml")), ()) as sw:
        jq = JunctionQueries(sw.api, sw.network)
        _car(sw, "major", ["w_in", "e_out"], 200.0, 15.0)
        _car(sw, "minor", ["s_in", "n_out"], 100.0, 10.0)
        sw.step()
        V = sw.api.vehicle
        foes = {f.id: f for f in jq.foes(*_connection(sw, "s_in_0", "n_out_0"), exclude=("minor",))}
        assert set(foes) == {"major"}
        f = foes["major"]
        lane_len = sw.api.lane.getLength(V.getLaneID("major"))
        assert f.has_priority
        assert f.dist_m == pytest.approx(lane_len - V.getLanePosition("major"), abs=1e-9)
        assert f.speed_mps == pytest.approx(V.getSpeed("major"), abs=1e-9)
        assert f.length_m == pytest.approx(V.getLength("major"), abs=1e-9)
        assert f.inside_left_m == 0.0
        foes = {f.id: f for f in jq.foes(*_connection(sw, "w_in_0", "e_out_0"), exclude=("major",))}
        assert set(foes) == {"minor"} and not foes["minor"].has_priority


def test_cars_held_by_a_red_are_no_foes_and_become_foes_at_green():
    """A car queued on the north approach while north-south is red (t = 40 s) is not a foe of the west
    approach's straight connection (it stops at its line); at the next north-south green (t = 72.5 s) it
    is. SUMO's own driver keeps the red, so the car is still on its approach lane then."""
    with SumoWorld(str(data_path("roads", "signal_junction/signal_junction.net.xml")), ()) as sw:
        jq = JunctionQueries(sw.api, sw.network)
        conn = _connection(sw, "w_in_0", "e_out_0")
        _run_to(sw, 37.0)
        _car(sw, "queued", ["n_in", "s_out"], 250.0, 5.0)
        _run_to(sw, 45.0)
        assert sw.api.vehicle.getLaneID("queued") == "n_in_0"
        assert sw.api.vehicle.getSpeed("queued") < 0.1  # standing at its red
        assert "queued" not in {f.id for f in jq.foes(*conn, exclude=())}
        _run_to(sw, 72.5)
        assert "queued" in {f.id for f in jq.foes(*conn, exclude=())}
