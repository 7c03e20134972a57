"""The loss-of-control monitor (bridge/loss_of_control.py) fed synthetic ticks on a straight road, and the
straight-line MRM's laws (bridge/failures.py): each detector's bound, dwell and event; road departures as
episodes from the footprint's corners; weaving from the turning points of e_y; the collision-check note."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecas.bridge.failures import (
    ABS_SLIP_MAX,
    FailureMonitor,
    anti_lock_brake,
    straight_line_steer,
)
from ecas.bridge.loss_of_control import (
    HEADING_MODEL_MAX_RAD,
    LOC_DWELL_S,
    WEAVE_SWING_M,
    LanePlaces,
    LossOfControlMonitor,
    collision_check_note,
    sideslip_bound_rad,
)
from ecas.ego_controller.params import VehicleParams
from ecas.ego_controller.reference import Projection, Reference
from ecas.ego_controller.types import VehicleMeasurement

V = VehicleParams()
REF = Reference.from_polyline(np.column_stack([np.linspace(0.0, 2000.0, 2001), np.zeros(2001)]), 7.5, 2.5)
DT = 0.01


def _meas(x=100.0, y=0.0, psi=0.0, vx=20.0, vy=0.0, r=0.0, omega=None, fz=(3500.0, 3500.0, 3200.0, 3200.0), delta=0.0):
    w = omega or (vx / V.wheel_radius_m,) * 4
    return VehicleMeasurement(x, y, psi, vx, vy, r, 0.0, 0.0, delta, w, (0.0,) * 4, (0.0,) * 4, fz)


def _feed(mon, ticks):
    """ticks: (t, meas) -> every event returned."""
    out = []
    for t, m in ticks:
        out += mon.tick(t, m, REF.project(m.X, m.Y, m.psi), 1.0)
    return out


def test_sideslip_bound_is_rajamanis():
    """beta_max = atan(0.02 mu g): 0.194 rad at mu = 1, 0.078 rad at mu = 0.4 (to 1e-3 rad: the printed
    values)."""
    assert sideslip_bound_rad(1.0) == pytest.approx(0.194, abs=1e-3)
    assert sideslip_bound_rad(0.4) == pytest.approx(0.078, abs=1e-3)
    assert HEADING_MODEL_MAX_RAD == pytest.approx(math.acos(0.95))


@pytest.mark.parametrize("held_s", [LOC_DWELL_S - 0.02, LOC_DWELL_S + 0.02])
def test_sideslip_counts_only_after_the_dwell(held_s):
    """|beta| 0.25 rad (above 0.194 at mu = 1) held for 0.18 s gives nothing; for 0.22 s one event, dated at
    the onset, with the peak value and the bound; the first event of the run is the monitor's `first`."""
    mon = LossOfControlMonitor(REF, V)
    vy = 20.0 * math.tan(0.25)
    n = int(round(held_s / DT))
    ev = _feed(mon, [(1.0 + k * DT, _meas(vy=vy)) for k in range(n)] + [(1.0 + n * DT, _meas())])
    if held_s < LOC_DWELL_S:
        assert ev == [] and mon.first is None
    else:
        assert [e.kind for e in ev] == ["sideslip"] and mon.first is ev[0]
        assert ev[0].t_s == pytest.approx(1.0) and ev[0].value == pytest.approx(0.25, abs=1e-9)
        assert ev[0].bound == pytest.approx(sideslip_bound_rad(1.0)) and "side slip" in ev[0].reason()


def test_heading_beyond_the_model_is_an_event_and_nothing_below_walking_pace():
    """A heading error of 0.35 rad (above 0.318) for 0.3 s at 20 m/s is one heading event (and no
    departure: the car stays inside the 10 m road); the same at 0.5 m/s is none."""
    for vx, n_events in ((20.0, 1), (0.5, 0)):
        mon = LossOfControlMonitor(REF, V)
        ev = _feed(mon, [(k * DT, _meas(psi=0.35, vx=vx)) for k in range(30)])
        assert [e.kind for e in ev] == ["heading"] * n_events


def test_departure_from_the_footprint_corners():
    """The right edge is 2.5 m from the lane centre. At e_y = -1.55 m a straight car's corners are at
    -2.45 m (on the road); heading 0.1 rad towards the edge puts the rear right corner 2.14 sin(0.1) m
    further out: off, by the analytic amount (1e-6 m); back to e_y = 0 ends the episode."""
    mon = LossOfControlMonitor(REF, V, lane_at=LanePlaces([0.0, 150.0], ["e0_0", "e1_0"]))
    assert _feed(mon, [(0.0, _meas(y=-1.55))]) == []
    psi = 0.1
    over = (-1.55 - (V.length_m - V.cg_to_front_bumper_m) * math.sin(psi) - 0.5 * V.width_m * math.cos(psi)) + 2.5
    ev = _feed(mon, [(0.01, _meas(y=-1.55, psi=psi)), (0.02, _meas(y=-1.55, psi=psi)), (0.03, _meas(y=0.0))])
    assert [e.kind for e in ev] == ["road_departure"]
    (d,) = mon.departures
    assert d.side == "right" and d.t_s == 0.01 and d.t_end_s == 0.03
    assert d.max_over_m == pytest.approx(-over, abs=1e-6) and d.place.lane == "e0_0" and d.place.edge == "e0"
    assert mon.summary()["loss_of_control_counts"]["road_departure"] == 1


def _ey_run(ey_of_t, t_end, v=20.0):
    mon = LossOfControlMonitor(REF, V)
    t = np.arange(0.0, t_end, DT)
    ev = _feed(mon, [(float(tk), _meas(x=100.0 + v * tk, y=float(ey_of_t(tk)))) for tk in t])
    return mon, [e for e in ev if e.kind == "weaving"]


def test_weaving_is_four_swings_within_the_half_period():
    """e_y = 1.2 sin(2 pi (t - 2) / 5) from 2 s on (at rest before): the swings go from rest to the extrema
    at 3.25, 5.75, 8.25 and 10.75 s; the fourth is confirmed once e_y has come back 1 m from -1.2 m, at
    about 11.9 s (e_y = -0.2 m; window 10.75 .. 12.0 s); one episode however long it goes on."""
    mon, ev = _ey_run(lambda t: 1.2 * math.sin(2 * math.pi * (t - 2.0) / 5.0) if t > 2.0 else 0.0, 30.0)
    assert len(ev) == 1 and mon.weaving_episodes == 1 and mon.max_swings >= 10
    assert 10.75 < ev[0].t_s < 12.0


@pytest.mark.parametrize(
    "name,ey",
    [
        ("a lane change", lambda t: 3.5 / (1.0 + math.exp(-(t - 5.0)))),
        (
            "a pass and a return with a 1.5 m overshoot",
            lambda t: 3.5 * math.exp(-(((t - 6.0) / 2.0) ** 2)) - 1.5 * math.exp(-(((t - 10.0) / 1.2) ** 2)),
        ),
        ("a slow oscillation (10 s swings)", lambda t: 2.0 * math.sin(2 * math.pi * t / 20.0)),
        ("lane-keeping wander of 0.4 m", lambda t: 0.4 * math.sin(2 * math.pi * t / 3.0)),
    ],
)
def test_no_weaving_for_manoeuvres(name, ey):
    """A lane change (1 swing), a pass with its return and an overshoot (3 swings), an oscillation slower
    than 4 s per swing, and a wander below the 1 m swing are not weaving."""
    mon, ev = _ey_run(ey, 40.0)
    assert ev == [] and mon.weaving_episodes == 0, name
    assert WEAVE_SWING_M == 1.0


def test_collision_check_note():
    """None without unseen collisions; else it names the vehicle and its gap and suggests the sublane
    model (or says it was on)."""
    assert collision_check_note({}, False) is None
    note = collision_check_note({"obstacle0": 1.62, "veh3": None}, False)
    assert "obstacle0 (min footprint gap 1.62 m)" in note and "veh3 (never in perception range)" in note
    assert "--lateral-resolution" in note
    assert "sublane model was on" in collision_check_note({"x": 0.4}, True)


def test_mrm_brake_per_wheel_load_with_anti_lock():
    """Each wheel is braked at mu F_z (its torque through the rolling radius); a wheel whose brake slip is
    beyond ABS_SLIP_MAX (the front left here, 0.3) is released, the others not (slip 0.05)."""
    mu = (0.4, 0.4, 0.4, 0.4)
    rr = V.wheel_radius_m
    w = (20.0 * 0.7 / rr, 20.0 * 0.95 / rr, 20.0 * 0.95 / rr, 20.0 * 0.95 / rr)
    sb = anti_lock_brake(_meas(omega=w), mu, V)
    fz = (3500.0, 3500.0, 3200.0, 3200.0)
    assert sb.torques_nm[0] == 0.0 and 0.3 > ABS_SLIP_MAX > 0.05
    for i in (1, 2, 3):
        assert sb.torques_nm[i] == pytest.approx(-0.4 * fz[i] * rr)
    assert sb.ax_mps2 == pytest.approx(-0.4 * sum(fz[1:]) / V.mass_kg)


def test_straight_line_steer_and_the_latch():
    """The catch-a-skid steering is beta - l_r r / v; a heading or side-slip detection latches the MRM in a
    straight line; a road departure in the lane, and a later side slip turns that one straight."""
    m = _meas(vx=20.0, vy=-2.0, r=0.3)
    assert straight_line_steer(m, V) == pytest.approx(m.beta - V.lr_m * 0.3 / math.hypot(20.0, -2.0))
    fm = FailureMonitor(REF, V, 0.1)
    lat = fm.loss_of_control(3.0, "road_departure", "a")
    assert not lat.straight and lat.cause == "road_departure"
    lat = fm.loss_of_control(3.1, "sideslip", "b")
    assert lat.straight and lat.cause == "road_departure" and lat.reason == "a; then b" and lat.t_s == 3.0
    fm2 = FailureMonitor(REF, V, 0.1)
    assert fm2.loss_of_control(1.0, "heading", "c").straight


def test_projection_helper():
    """Projection of the synthetic poses (the tests' premise): a point 1.55 m right of the straight
    reference is at e_y = -1.55."""
    assert REF.project(100.0, -1.55, 0.0).e_y == pytest.approx(-1.55)
    assert isinstance(REF.project(1.0, 0.0), Projection)
