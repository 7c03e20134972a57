"""The prediction model's axle cornering stiffnesses (mpc/prediction.PredictionModel.stiffness): the plant's
tyres' at the static loads, not changed by friction, and the steady cornering they predict against the
plant's own in ISO 4138-like steady-state circular driving (ISO 4138:2021, the constant-speed method:
the speed held, the steering fixed, the steady yaw rate and side slip measured)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecas.ego_controller.models import single_track_matrices, steady_state_gains
from ecas.ego_controller.mpc.nominal import NominalMPC
from ecas.ego_controller.mpc.prediction import PredictionModel
from ecas.ego_controller.params import G_MPS2, KMH, MPCParams, TyreParams, VehicleParams
from ecas.ego_controller.plant import Plant
from ecas.ego_controller.speed_loop import road_load_n
from ecas.ego_controller.torque_vectoring import TorqueVectoring
from ecas.ego_controller.tyres import axle_cornering_stiffness

VEH = VehicleParams()
DYNAMIC = MPCParams(slip_model="dynamic")


def test_prediction_stiffness_is_the_plants_tyres_at_any_friction():
    """The planner's (C_f, C_r) are tyres.axle_cornering_stiffness of the tyres it is given (exact), the
    same at mu 1, 0.4 and 0.2 (friction caps the force, the planner's lateral-acceleration bound, not the
    slope); a planned a_x scales both by the friction ellipse's share sqrt(1 - (a_x / mu g)^2) (1e-12). A
    planner built with other tyres (a stiffer front) predicts with those. The torque vectoring's yaw-rate
    reference (inside its friction bound) is the prediction's steady yaw rate (1e-9): one K_us."""
    pm = PredictionModel(DYNAMIC, VEH, 14)
    cf, cr = axle_cornering_stiffness(VEH, TyreParams())
    for mu in (1.0, 0.4, 0.2):
        assert pm.stiffness(mu) == (cf, cr)
    share = math.sqrt(1.0 - (5.0 / G_MPS2) ** 2)
    assert pm.stiffness(1.0, -5.0) == pytest.approx((cf * share, cr * share), rel=1e-12)
    stiff_front = TyreParams(lky_front=0.9)
    planner = NominalMPC("osqp", mpc=DYNAMIC, tyre=stiff_front)
    assert planner.prediction.stiffness(1.0) == axle_cornering_stiffness(VEH, stiff_front)
    assert planner.prediction.stiffness(1.0)[0] > cf
    tv = TorqueVectoring()
    steady = PredictionModel(MPCParams(slip_model="steady_state"), VEH, 14)
    for v in (10.0, 22.2, 33.3):
        yaw_gain = steady.gains(v, 1.0)[1]  # L r / (v delta)
        assert tv.yaw_rate_reference(0.005, v, 0.4) == pytest.approx(yaw_gain * v * 0.005 / VEH.wheelbase_m, rel=1e-9)


def _plant_steady(v_mps: float, delta_rad: float, mu: float) -> tuple[float, float, float]:
    """(r [rad/s], beta [rad], a_y [m/s^2]) of the plant, means over 1 s after 8 s at the road-wheel angle
    delta_rad with the speed held at v_mps (a PI speed loop with the road load fed forward, the torque
    split equally; no torque vectoring)."""
    plant = Plant(vx=v_mps)
    integral, rec = 0.0, []
    for k in range(900):
        m = plant.measure()
        err = v_mps - m.vx
        integral += 800.0 * err * 0.01
        torque = 0.25 * (2000.0 * err + integral + VEH.wheel_radius_m * road_load_n(m.vx, VEH))
        plant.advance(0.01, delta_rad, (torque,) * 4, (mu,) * 4)
        if k >= 800:
            m = plant.measure()
            rec.append((m.r, math.atan2(m.vy, m.vx), m.ay))
    r, beta, ay = np.mean(rec, axis=0)
    return float(r), float(beta), float(ay)


CASES = [(40.0, 2.0, 1.0), (80.0, 1.0, 1.0), (80.0, 2.0, 1.0), (120.0, 2.0, 1.0), (80.0, 1.0, 0.4)]


@pytest.mark.parametrize(("v_kmh", "ay_mps2", "mu"), CASES)
def test_prediction_steady_cornering_matches_the_plant(v_kmh, ay_mps2, mu):
    """At speeds 40-120 km/h and a_y of 1-2 m/s^2 (mu 1) and 1 m/s^2 (mu 0.4, a quarter of the friction),
    the steering angle that the prediction says gives a_y held on the plant: the plant's yaw-rate gain r /
    delta is within 2.5 % of the prediction's and its side slip within 4e-4 rad (measured at most 2.3 % and
    2.5e-4 rad, at 120 km/h / 2 m/s^2 and 40 km/h / 2 m/s^2). The tolerance is what the linear model
    leaves out: the lateral load transfer, which on load-sensitive tyres lowers both axles' stiffness
    (the front's more, its roll-stiffness share being 0.6) in proportion to a_y; at 3 m/s^2 the yaw gain
    is already 5 % off. Both forms of the prediction agree: the dynamic single-track model's equilibrium
    (the matrices of slip_model "dynamic") and the steady-state gains (slip_model "steady_state"), to
    1e-9. The old stiffness, 12.15 mu per unit of static axle load (a neutral-steer pair fitted to the
    previous tyres), overstates the plant's yaw gain by more than 50 % from 80 km/h up (measured 61-142 %),
    so the test separates the two."""
    v = v_kmh * KMH
    pm = PredictionModel(DYNAMIC, VEH, 14)
    cf, cr = pm.stiffness(mu)
    A, B = single_track_matrices(v, cf, cr, VEH)
    vy, r = np.linalg.solve(A[4:, 4:], -B[4:, 0])  # per rad of road-wheel angle
    gb, gy = PredictionModel(MPCParams(slip_model="steady_state"), VEH, 14).gains(v, mu)
    assert vy / v == pytest.approx(gb, abs=1e-9) and r == pytest.approx(gy * v / VEH.wheelbase_m, rel=1e-9)
    delta = ay_mps2 / (v * r)
    r_p, beta_p, ay_p = _plant_steady(v, delta, mu)
    assert ay_p == pytest.approx(ay_mps2, rel=0.05)  # the case is the one asked for
    assert r_p / delta == pytest.approx(r, rel=0.025)
    assert abs(beta_p - vy / v * delta) < 4e-4
    if v_kmh >= 80.0:
        c = 12.15 * mu * VEH.mass_kg * G_MPS2 / VEH.wheelbase_m
        old_gy = steady_state_gains(v, c * VEH.lr_m, c * VEH.lf_m, VEH)[1] * v / VEH.wheelbase_m
        assert old_gy / (r_p / delta) - 1.0 > 0.5


def test_secant_stiffness_is_the_linear_one_at_zero_and_falls_towards_the_peak():
    """tyres.SecantStiffness: at a_y = 0 the axle stiffnesses are axle_cornering_stiffness (exact); they fall
    monotonically with a_y at mu 1 and 0.4 (1e-6 relative: the bisection of the held part), depend on
    a_y / mu through the used friction (at the same a_y a lower mu gives a lower stiffness) and stay
    positive and finite beyond the axle's peak (held there). The planner uses them per step at the guessed
    lateral acceleration with MPCParams.secant_stiffness (off by default): PredictionModel.stiffness(mu, a_x,
    a_y)."""
    from ecas.ego_controller.tyres import SecantStiffness

    sec = SecantStiffness(VEH, TyreParams())
    lin = axle_cornering_stiffness(VEH, TyreParams())
    assert sec(0.0, 1.0) == lin and sec(0.0, 0.4) == lin
    for mu in (1.0, 0.4):
        cs = [sec(a * mu, mu) for a in np.arange(0.0, 12.0, 0.5)]
        for (f0, r0), (f1, r1) in zip(cs, cs[1:], strict=False):
            assert f1 <= f0 * (1 + 1e-6) and r1 <= r0 * (1 + 1e-6) and f1 > 0.0 and r1 > 0.0  # 1e-6: bisection
    assert sec(3.0, 0.4)[0] < sec(3.0, 1.0)[0]
    pm = PredictionModel(DYNAMIC.with_(secant_stiffness=True), VEH, 14)
    assert pm.stiffness(1.0, 0.0, 5.0) == sec(5.0, 1.0)
    assert PredictionModel(DYNAMIC, VEH, 14).stiffness(1.0, 0.0, 5.0) == lin


@pytest.mark.parametrize(
    ("v_kmh", "ay_mps2", "mu"), [(80.0, 4.0, 1.0), (80.0, 6.0, 1.0), (60.0, 7.0, 1.0), (80.0, 2.4, 0.4)]
)
def test_secant_stiffness_predicts_the_plants_yaw_gain_beyond_the_linear_range(v_kmh, ay_mps2, mu):
    """Steady cornering on the plant (as above) at 0.4-0.7 mu g, the steering angle the secant stiffnesses
    say gives a_y: the plant's yaw-rate gain r / delta is within 4.5 % of the single-track steady state with
    the secant stiffnesses at that a_y (measured 0.3-3.6 %, the largest at 60 km/h / 7 m/s^2), while the
    linear stiffnesses overstate it by 8 % at 0.4 g and by more than 20 % from 6 m/s^2 (measured 8.2, 23,
    26 %; 8.7 % at mu 0.4). The tolerance is the longitudinal load transfer and the wheels' drive slip the
    secant model leaves out, and its steady force split l_other / L at a yaw rate that is still settling."""
    from ecas.ego_controller.tyres import SecantStiffness

    v = v_kmh * KMH
    sec = SecantStiffness(VEH, TyreParams())
    r_sec = steady_state_gains(v, *sec(ay_mps2, mu), VEH)[1] * v / VEH.wheelbase_m
    r_lin = steady_state_gains(v, *axle_cornering_stiffness(VEH, TyreParams()), VEH)[1] * v / VEH.wheelbase_m
    delta = ay_mps2 / (v * r_sec)
    r_p, _beta, ay_p = _plant_steady(v, delta, mu)
    assert ay_p == pytest.approx(ay_mps2, rel=0.05)
    assert r_sec == pytest.approx(r_p / delta, rel=0.045)
    assert r_lin / (r_p / delta) - 1.0 > (0.2 if ay_mps2 >= 6.0 else 0.07)
