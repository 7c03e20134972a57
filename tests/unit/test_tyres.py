"""The Magic Formula tyres (ego_controller/tyres.py) against their published parameter set and the
CommonRoad PAC2002 tyre, and the plant's wheel actuators (lag, rate limit, power limit)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecas.ego_controller.params import PlantParams, TyreParams, VehicleParams
from ecas.ego_controller.plant import Plant
from ecas.ego_controller.tyres import AxleTyre, combined_forces, linear_understeer_gradient, relaxation_length_m

TYRE = TyreParams()
T1 = AxleTyre.of(TYRE, 1.0)  # the tyre as published (LKY = 1)

# The published MF 6.1 set (sample.tir of the Modelica ExternData library, 205/60R15, FNOMIN 4000 N),
# including the terms the plant leaves out: shifts and the sign-dependent curvature PEY3 / PEX4.
FZ0 = 4000.0
SAMPLE = dict(
    PCX1=1.579, PDX1=1.0422, PDX2=-0.08285, PEX1=0.11113, PEX2=0.3143, PEX3=0.0, PEX4=0.001719,
    PKX1=21.687, PKX2=13.728, PKX3=-0.4098, PHX1=2.1615e-4, PHX2=0.0011598, PVX1=2.20283e-5, PVX2=1.0568e-4,
    PCY1=1.337, PDY1=0.8785, PDY2=-0.06452, PEY1=-0.8057, PEY2=-0.6046, PEY3=0.09854,
    PKY1=-15.324, PKY2=1.715, PKY4=2.0005, PHY1=-0.001806, PHY2=0.00352, PVY1=-0.00661, PVY2=0.03592,
)  # fmt: skip


def mf61_fy0(alpha: float, fz: float) -> float:
    """Pure lateral force of the full MF 6.1 pure-slip formula (zero camber, nominal pressure), the
    published curve (Pacejka 2012 ch. 4); ISO sign (PKY1 < 0) turned so that alpha > 0 gives F_y > 0."""
    c = SAMPLE
    dfz = fz / FZ0 - 1.0
    shy = c["PHY1"] + c["PHY2"] * dfz
    svy = fz * (c["PVY1"] + c["PVY2"] * dfz)
    ay = math.tan(alpha) + shy
    dy = (c["PDY1"] + c["PDY2"] * dfz) * fz
    ey = min((c["PEY1"] + c["PEY2"] * dfz) * (1.0 - c["PEY3"] * math.copysign(1.0, ay)), 1.0)
    ky = -c["PKY1"] * FZ0 * math.sin(c["PKY4"] * math.atan(fz / (c["PKY2"] * FZ0)))
    by = ky / (c["PCY1"] * dy)
    x = by * ay
    return dy * math.sin(c["PCY1"] * math.atan(x - ey * (x - math.atan(x)))) + svy


def mf61_fx0(kappa: float, fz: float) -> float:
    """Pure longitudinal force of the full MF 6.1 pure-slip formula (as mf61_fy0)."""
    c = SAMPLE
    dfz = fz / FZ0 - 1.0
    kx_ = kappa + c["PHX1"] + c["PHX2"] * dfz
    dx = (c["PDX1"] + c["PDX2"] * dfz) * fz
    ex = min((c["PEX1"] + c["PEX2"] * dfz + c["PEX3"] * dfz**2) * (1.0 - c["PEX4"] * math.copysign(1.0, kx_)), 1.0)
    kx = fz * (c["PKX1"] + c["PKX2"] * dfz) * math.exp(c["PKX3"] * dfz)
    bx = kx / (c["PCX1"] * dx)
    x = bx * kx_
    return dx * math.sin(c["PCX1"] * math.atan(x - ex * (x - math.atan(x)))) + fz * (c["PVX1"] + c["PVX2"] * dfz)


@pytest.mark.parametrize("fz", [1500.0, 3000.0, 4000.0, 6000.0])
def test_pure_slip_forces_follow_the_published_curves(fz):
    """Against the odd part (F(s) - F(-s)) / 2 of the published set's full pure-slip curves (what a
    left and a mirrored right tyre give on average: the plant leaves out the shifts and the
    sign-dependent curvature, which make the curve asymmetric by up to 10 % of the peak at light
    load) over |alpha| <= 15 deg and |kappa| <= 0.3: within 3 % of the peak force everywhere (the
    averaged curvature (1 +- PEY3) E differs slightly from E); the cornering and slip stiffness within
    1 % at the origin, the peaks within 2 %."""
    alphas = np.radians(np.linspace(-15.0, 15.0, 121))
    kappas = np.linspace(-0.3, 0.3, 121)
    ours_y = np.array([combined_forces(0.0, math.tan(a), fz, 1.0, T1)[1] for a in alphas])
    ref_y = np.array([0.5 * (mf61_fy0(a, fz) - mf61_fy0(-a, fz)) for a in alphas])
    ours_x = np.array([combined_forces(k, 0.0, fz, 1.0, T1)[0] for k in kappas])
    ref_x = np.array([0.5 * (mf61_fx0(k, fz) - mf61_fx0(-k, fz)) for k in kappas])
    assert np.max(np.abs(ours_y - ref_y)) <= 0.03 * np.max(np.abs(ref_y))
    assert np.max(np.abs(ours_x - ref_x)) <= 0.03 * np.max(np.abs(ref_x))
    assert np.max(ours_y) == pytest.approx(np.max(ref_y), rel=0.02)
    assert np.max(ours_x) == pytest.approx(np.max(ref_x), rel=0.02)
    h = 1e-4
    ky_ref = (mf61_fy0(h, fz) - mf61_fy0(-h, fz)) / (2 * h)
    kx_ref = (mf61_fx0(h, fz) - mf61_fx0(-h, fz)) / (2 * h)
    assert T1.cornering_stiffness(fz) == pytest.approx(ky_ref, rel=0.01)
    assert T1.slip_stiffness(fz) == pytest.approx(kx_ref, rel=0.01)


def test_load_sensitivity():
    """Cornering stiffness per load and friction fall with the load (what makes lateral load transfer
    cost an axle grip and stiffness); the stiffness itself still grows up to PKY2 Fz0."""
    loads = [1500.0, 3000.0, 4500.0, 6000.0]
    per_load = [T1.cornering_stiffness(f) / f for f in loads]
    mu_y = [T1.friction(f)[1] for f in loads]
    assert all(a > b for a, b in zip(per_load, per_load[1:], strict=False))
    assert all(a > b for a, b in zip(mu_y, mu_y[1:], strict=False))
    ky = [T1.cornering_stiffness(f) for f in loads]
    assert all(a < b for a, b in zip(ky, ky[1:], strict=False))


def test_friction_scales_the_peak_not_the_cornering_stiffness():
    """mu = 0.3 against 1: the slope at 0.05 deg is the same within 0.5 % (the curve is linear there
    at both frictions), the peak lateral and longitudinal forces scale with mu (1e-9: exact), and the
    peak slip angle is smaller on the low-friction road."""
    fz = 3500.0
    a = math.radians(0.05)
    s1 = combined_forces(0.0, math.tan(a), fz, 1.0, T1)[1] / math.tan(a)
    s03 = combined_forces(0.0, math.tan(a), fz, 0.3, T1)[1] / math.tan(a)
    assert s03 == pytest.approx(s1, rel=0.005)
    alphas = np.radians(np.linspace(0.1, 20.0, 400))
    f1 = np.array([combined_forces(0.0, math.tan(x), fz, 1.0, T1)[1] for x in alphas])
    f03 = np.array([combined_forces(0.0, math.tan(x), fz, 0.3, T1)[1] for x in alphas])
    assert np.max(f03) == pytest.approx(0.3 * np.max(f1), rel=1e-3)  # sampled peaks: 0.05 deg grid
    assert alphas[np.argmax(f03)] < alphas[np.argmax(f1)]
    kx1 = max(combined_forces(k, 0.0, fz, 1.0, T1)[0] for k in np.linspace(0.0, 0.4, 801))
    kx03 = max(combined_forces(k, 0.0, fz, 0.3, T1)[0] for k in np.linspace(0.0, 0.4, 801))
    assert kx03 == pytest.approx(0.3 * kx1, rel=1e-3)


def test_combined_slip_trend_against_commonroad_pac2002():
    """Oracle for the trend: the CommonRoad PAC2002 tyre (commonroad-vehicle-models, vehicle 2's tyre,
    its combined-slip weighting functions). Brake slip lowers the lateral force and side slip lowers
    the longitudinal force in both models, monotonically in the slip; at small slip (kappa 0.02 at
    alpha 4 deg) both keep > 90 % of the pure-slip force. Our similarity method reduces F_y under
    braking more than the measured weighting functions at large slip (docs/vehicle-model.md gives the
    numbers), so only the direction and the small-slip agreement are asserted."""
    from vehiclemodels.parameters_vehicle2 import parameters_vehicle2
    from vehiclemodels.utils.tire_model import (
        formula_lateral,
        formula_lateral_comb,
        formula_longitudinal,
        formula_longitudinal_comb,
    )

    p = parameters_vehicle2().tire
    fz, a = 3500.0, math.radians(4.0)
    fy0_cr, mu_y = formula_lateral(a, 0.0, fz, p)
    ours0 = combined_forces(0.0, math.tan(a), fz, 1.0, T1)
    cr_y, our_y, cr_x, our_x = [], [], [], []
    for k in (0.02, 0.05, 0.1, 0.2):
        cr_y.append(formula_lateral_comb(k, a, 0.0, mu_y, fz, fy0_cr, p) / fy0_cr)
        our_y.append(combined_forces(-k, math.tan(a), fz, 1.0, T1)[1] / ours0[1])
        fx0 = formula_longitudinal(k, 0.0, fz, p)
        cr_x.append(formula_longitudinal_comb(k, a, fx0, p) / fx0)
        our_x.append(combined_forces(-k, math.tan(a), fz, 1.0, T1)[0] / combined_forces(-k, 0.0, fz, 1.0, T1)[0])
    for seq in (cr_y, our_y):
        assert all(x > y for x, y in zip(seq, seq[1:], strict=False)) and seq[0] > 0.9
    assert all(x < 1.0 for x in cr_x + our_x)
    # magnitudes: cornering stiffness per load and peak friction of the same order (passenger tyres)
    assert 0.5 < T1.cornering_stiffness(FZ0) / FZ0 / -p.p_ky1 < 1.0
    assert 0.75 < T1.friction(FZ0)[1] / p.p_dy1 < 1.05


def test_relaxation_length_and_understeer_of_the_defaults():
    """The MF 6.1 relaxation length at the static loads is ~0.4 m (PTY1 R0 sin(2 atan(...))); the
    linear single-track understeer gradient of the defaults is positive (the front's LKY): ~1.8 deg/g."""
    veh = VehicleParams()
    sig = relaxation_length_m(TYRE, 3000.0)
    assert 0.3 < sig < 0.5
    k = math.degrees(linear_understeer_gradient(veh, TYRE)) * 9.81
    assert 1.0 < k < 3.0


def test_actuator_lag_rate_and_power_limit():
    """Motor: a step to 800 N m at low wheel speed is rate limited for the first steps (30 kN m/s: 60 N m
    per 2 ms) and reaches 63 % of the step within the lag and the rate ramp (< 0.06 s), ~100 % by 0.2 s;
    at 30 m/s (96.8 rad/s) the 1200 N m request is held at the power limit P / omega (50 kW: 517 N m,
    0.1 %: the limit uses the wheel speed at the start of the step). Brake: a 2000 N m request builds
    at most 12.5 kN m/s (25 N m per step) and is at least 90 % there after 0.3 s."""
    par = PlantParams()
    p = Plant(vx=2.0)
    p.step(0.0, (800.0,) * 4, (1.0,) * 4)
    assert p.actuator_torques().motor_nm[0] == pytest.approx(par.max_motor_rate_nmps * par.dt_s)
    t63 = None
    for _ in range(100):
        p.step(0.0, (800.0,) * 4, (1.0,) * 4)
        if t63 is None and p.actuator_torques().motor_nm[0] >= 0.632 * 800.0:
            t63 = p.time_s
    assert t63 is not None and t63 < 0.06
    assert p.actuator_torques().motor_nm[0] == pytest.approx(800.0, rel=0.01)

    q = Plant(vx=30.0)
    q.advance(0.3, 0.0, (1200.0,) * 4, (1.0,) * 4)
    w = q.state_vector()[6]
    motor = q.actuator_torques().motor_nm[0]
    assert motor * w == pytest.approx(par.max_drive_power_w, rel=1e-3)  # limit at the step's start omega
    assert motor < 0.5 * par.max_drive_torque_nm

    b = Plant(vx=20.0)
    prev = 0.0
    for _ in range(150):
        b.step(0.0, (-2000.0,) * 4, (1.0,) * 4)
        cur = b.actuator_torques().brake_nm[0]
        assert cur - prev <= par.max_brake_rate_nmps * par.dt_s + 1e-9
        prev = cur
    assert prev >= 0.9 * 2000.0
    assert b.actuator_torques().motor_nm == (0.0, 0.0, 0.0, 0.0)
