"""Tyre-force estimation from the sensor feedback (ego_controller/estimation.py) against the plant's own
forces, in closed loop with the torque vectoring; the quasi-static vertical loads."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecas.ego_controller.estimation import ForceEstimator
from ecas.ego_controller.params import G_MPS2, EstimationParams, VehicleParams
from ecas.ego_controller.plant import Plant
from ecas.ego_controller.torque_vectoring import TV_PERIOD_S, TorqueVectoring

VEH = VehicleParams()
MU1 = (1.0, 1.0, 1.0, 1.0)
FZ_WHEEL = VEH.mass_kg * G_MPS2 / 4.0  # 3335 N


def _errors(steer, accel, seconds=6.0, skip_after=()):
    """Peak |estimate - plant| per kind (fx, fy, fz per wheel [N]) over a closed-loop run at 80 km/h,
    leaving out the first 0.05 s and 0.05 s after each time in skip_after (an input step: the one-step
    lag of the backward differences). The estimator runs beside the torque vectoring's own."""
    plant, tv, est = Plant(vx=22.2), TorqueVectoring(), ForceEstimator(VEH)
    applied = (0.0,) * 4
    v_cmd = 22.2
    err = {"fx": 0.0, "fy": 0.0, "fz": 0.0}
    for k in range(int(seconds / TV_PERIOD_S)):
        t = k * TV_PERIOD_S
        m = plant.measure()
        f = est.update(m, applied, TV_PERIOD_S)
        if t > 0.05 and not any(0.0 <= t - ts < 0.05 for ts in skip_after):
            for kind in err:
                e = np.max(np.abs(np.subtract(getattr(f, kind), getattr(m, kind))))
                err[kind] = max(err[kind], float(e))
        d, a = steer(t), accel(t)
        v_cmd = max(v_cmd + a * TV_PERIOD_S, 0.0)
        applied = tv.step(d, v_cmd, a, m, MU1).torques_nm
        plant.advance(TV_PERIOD_S, d, applied, MU1)
    return err


def test_estimate_follows_the_plant_in_a_sine_steer():
    """0.03 rad, 0.5 Hz sine steer at 80 km/h (a_y up to ~5.6 m/s^2, wheel lateral forces up to ~1.9 kN):
    the estimate is within 30 N of the plant's longitudinal force, 40 N of its lateral force and 30 N of
    its vertical load on every wheel (measured 4, 12, 7 N; the bounds keep a margin for the plant's
    dynamics that the quasi-static estimate leaves out, and are below 1.2 % of a static wheel load)."""
    err = _errors(lambda t: 0.03 * math.sin(math.pi * t), lambda t: 0.0)
    assert err["fx"] < 30.0
    assert err["fy"] < 40.0
    assert err["fz"] < 30.0


def test_estimate_follows_the_plant_in_a_braking_turn():
    """A 0.02 rad step steer at 1 s, then -5 m/s^2 braking from 2 s to standstill: outside 0.05 s after
    each step the estimate is within 100 N (fx), 150 N (fy) and 30 N (fz) of the plant on every wheel
    (measured 11, 20, 5 N; the bounds leave room for the plant's wheel and load-transfer dynamics, which
    a new tyre or actuator model makes faster or slower, and are 3 % / 4.5 % / 1 % of a static wheel
    load)."""
    err = _errors(lambda t: 0.02 if t > 1.0 else 0.0, lambda t: -5.0 if t > 2.0 else 0.0, 5.0, (1.0, 2.0))
    assert err["fx"] < 100.0
    assert err["fy"] < 150.0
    assert err["fz"] < 30.0


def test_vertical_loads_keep_the_weight_and_move_it_the_right_way():
    """The quasi-static loads sum to m g (1e-9 relative) at any a_x, a_y; braking loads the front, a left
    turn (a_y > 0) the right wheels; the front's share of the lateral transfer is the setting's."""
    est = ForceEstimator(VEH)
    for ax, ay in ((0.0, 0.0), (-6.0, 0.0), (2.0, 5.0), (-3.0, -4.0)):
        assert sum(est.vertical_loads(ax, ay)) == pytest.approx(VEH.mass_kg * G_MPS2, rel=1e-9)
    fl, fr, rl, rr = est.vertical_loads(-6.0, 0.0)
    assert fl > FZ_WHEEL * VEH.lr_m / VEH.wheelbase_m * 2 > rl
    fl, fr, rl, rr = est.vertical_loads(0.0, 5.0)
    assert fr > fl and rr > rl
    front_only = ForceEstimator(VEH, EstimationParams(lateral_transfer_front=1.0))
    fl, fr, rl, rr = front_only.vertical_loads(0.0, 5.0)
    assert rl == pytest.approx(rr, rel=1e-12)
    assert fr - fl == pytest.approx(2 * VEH.mass_kg * 5.0 * VEH.h_cg_m / VEH.track_front_m, rel=1e-12)
