"""The speed loop (ego_controller/speed_loop.py, torque_vectoring.speed_torque): the road-load
feed-forward against the plant's own resistance, the steady-state error of the closed loop with the
plant, the integral term against a resistance the feed-forward does not know, the continuous target."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecas.ego_controller.params import KMH, TVParams, VehicleParams
from ecas.ego_controller.plant import Plant
from ecas.ego_controller.speed_loop import SpeedTarget, road_load_n
from ecas.ego_controller.torque_vectoring import TV_PERIOD_S, TorqueVectoring

VEH = VehicleParams()
MU1 = (1.0, 1.0, 1.0, 1.0)


@pytest.mark.parametrize("v_kmh", [50.0, 70.0, 90.0, 110.0, 130.0])
def test_road_load_feed_forward_holds_the_plants_speed(v_kmh):
    """Open loop, straight: the four wheels driven with R F_rl(v) / 4 each (the feed-forward alone) hold
    the plant's speed, so F_rl is the plant's own resistance. Over 5 s the speed must change by less than
    0.02 km/h (the wheels start at zero slip and lose ~0.002 m/s building it: the plant's own transient);
    without the feed-forward it falls by F_rl / M * 5 s = 0.9 .. 3.3 km/h, so the test separates the two
    by two orders of magnitude."""
    v0 = v_kmh * KMH
    plant = Plant(vx=v0)
    t_wheel = 0.25 * VEH.wheel_radius_m * road_load_n(v0, VEH)
    for _ in range(500):
        m = plant.measure()
        t_wheel = 0.25 * VEH.wheel_radius_m * road_load_n(m.vx, VEH)
        plant.advance(TV_PERIOD_S, 0.0, (t_wheel,) * 4, MU1)
    dv_kmh = (plant.measure().vx - v0) / KMH
    assert abs(dv_kmh) < 0.02
    coast_drop_kmh = road_load_n(v0, VEH) / VEH.mass_kg * 5.0 / KMH
    assert coast_drop_kmh > 40 * 0.02


def _closed_loop(v_kmh: float, tv: TorqueVectoring, plant: Plant, seconds: float) -> np.ndarray:
    """Speed [m/s] per 10 ms of the torque vectoring driving `plant` straight at a constant target."""
    target = SpeedTarget(tv.tv.speed_target_band_mps)
    target.follow(v_kmh * KMH)
    out = []
    for _ in range(int(round(seconds / TV_PERIOD_S))):
        m = plant.measure()
        cmd = tv.step(0.0, target.step(0.0, m.vx, TV_PERIOD_S), 0.0, m, MU1)
        plant.advance(TV_PERIOD_S, 0.0, cmd.torques_nm, MU1)
        out.append(plant.measure().vx)
    return np.asarray(out)


@pytest.mark.parametrize("v_kmh", [50.0, 80.0, 130.0])
def test_speed_loop_steady_state_error_below_0_05_kmh(v_kmh):
    """Closed loop with the plant (torque vectoring on, estimated forces), starting 1 km/h below the
    target: after 15 s the speed is within 0.05 km/h of it (the issue's bound) over the last 2 s. With the
    paper's P term alone (no feed-forward, no integral) the error is T_rl / K_p (0.3 .. 1.6 km/h), which
    the test also checks so that the bound is not met by accident."""
    plant = Plant(vx=(v_kmh - 1.0) * KMH)
    v = _closed_loop(v_kmh, TorqueVectoring(), plant, 15.0)
    err_kmh = np.abs(v[-200:] / KMH - v_kmh)
    assert err_kmh.max() < 0.05
    paper = TorqueVectoring(tv=TVParams(ff_road_load=0.0, ki_speed_nm_per_m=0.0))
    v_p = _closed_loop(v_kmh, paper, Plant(vx=(v_kmh - 1.0) * KMH), 15.0)
    p_err = v_kmh - v_p[-1] / KMH
    expected = VEH.wheel_radius_m * road_load_n(v_kmh * KMH, VEH) / TVParams().kp_speed_nm_per_mps / KMH
    assert p_err == pytest.approx(expected, rel=0.1)


def test_integral_removes_a_resistance_the_feed_forward_does_not_know():
    """The plant has 1.6 times the drag and twice the rolling resistance the controller assumes (a head
    wind, a worse road: 183 N of extra resistance at 80 km/h). With the integral term the error is below
    0.05 km/h after 20 s (PI zero at 0.5 1/s: the integral settles in ~ 4 / 0.5 = 8 s); without it, it stays at
    183 N * R / K_p = 0.1 km/h."""
    plant_veh = VEH.with_(drag_coef_n_per_mps2=1.6 * VEH.drag_coef_n_per_mps2, rolling_resistance=0.024)
    v = _closed_loop(80.0, TorqueVectoring(), Plant(vehicle=plant_veh, vx=80.0 * KMH), 20.0)
    assert np.abs(v[-200:] / KMH - 80.0).max() < 0.05
    no_i = TorqueVectoring(tv=TVParams(ki_speed_nm_per_m=0.0))
    v_n = _closed_loop(80.0, no_i, Plant(vehicle=plant_veh, vx=80.0 * KMH), 20.0)
    assert 80.0 - v_n[-1] / KMH > 0.08


def test_integral_is_bounded_and_not_wound_up_by_a_cut_request():
    """A target the car cannot reach (200 km/h from 80 km/h, the wheels at their drive limit) does not
    integrate (conditional integration): the integral term stays 0 while the request is cut; a reachable
    error integrates at K_i e per step up to +-integral_max_nm."""
    tv = TorqueVectoring()
    plant = Plant(vx=80.0 * KMH)
    for _ in range(50):
        m = plant.measure()
        cmd = tv.step(0.0, 200.0 * KMH, 0.0, m, MU1)
        plant.advance(TV_PERIOD_S, 0.0, cmd.torques_nm, MU1)
    assert tv.t_int_nm == 0.0
    tv2 = TorqueVectoring(tv=TVParams(ki_speed_nm_per_m=1e5, integral_max_nm=300.0))
    m = Plant(vx=20.0).measure()
    for _ in range(100):
        tv2.step(0.0, 20.2, 0.0, m, MU1)
    assert tv2.t_int_nm == pytest.approx(300.0, rel=1e-12)


def test_speed_target_is_continuous_and_held_near_the_measured_speed():
    """SpeedTarget integrates a_x* (exact to rounding for a constant a_x*), does not restart from the
    measured speed, and is held within the band of it (0.5 m/s by default), never negative."""
    t = SpeedTarget(0.5)
    t.follow(20.0)
    for _ in range(10):
        v = t.step(-2.0, 20.1, 0.01)
    assert v == pytest.approx(19.8, abs=1e-12)  # measured 20.1 does not pull it back
    assert t.step(0.0, 25.0, 0.01) == pytest.approx(24.5, abs=1e-12)  # band
    t.follow(0.01)
    assert t.step(-5.0, 0.0, 0.01) == 0.0
    nan = SpeedTarget(0.5)
    assert nan.step(1.0, 10.0, 0.1) == pytest.approx(10.1)  # starts from the measured speed
    assert math.isfinite(nan.v_mps)
