"""Torque vectoring (ego_controller/torque_vectoring.py): speed control, CIM, WLS correction,
friction circle, the paper's "without torque vectoring" mode.

Measurements are built by hand (no plant): tyre forces are what an ideal estimator reports, so these
tests run the torque vectoring with TVParams.forces "ideal" and the speed loop's P and a_x
feed-forward terms only (TVP); the road-load feed-forward, the integral and the estimator have their
own tests (test_speed_loop.py, test_estimation.py)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.params import G_MPS2, PlantParams, TVParams, TyreParams, VehicleParams
from ecas.ego_controller.plant import Plant
from ecas.ego_controller.torque_vectoring import (
    TV_PERIOD_S,
    YAW_RATE_TAU_S,
    TorqueVectoring,
    TVCommand,
    cg_force_jacobian,
    cg_forces,
)
from ecas.ego_controller.types import VehicleMeasurement
from ecas.ego_controller.tyres import linear_understeer_gradient

VEH = VehicleParams()
R = VEH.wheel_radius_m
M = VEH.mass_kg
FZ_STATIC = (
    0.5 * M * G_MPS2 * VEH.lr_m / VEH.wheelbase_m,
    0.5 * M * G_MPS2 * VEH.lr_m / VEH.wheelbase_m,
    0.5 * M * G_MPS2 * VEH.lf_m / VEH.wheelbase_m,
    0.5 * M * G_MPS2 * VEH.lf_m / VEH.wheelbase_m,
)
MU1 = (1.0, 1.0, 1.0, 1.0)


def TVP(**kw) -> TVParams:
    """TVParams with the plant's forces (the hand-made ones below) and the paper's speed loop plus the a_x
    feed-forward (no road load, no integral), changed by kw."""
    base = {"forces": "ideal", "ff_road_load": 0.0, "ki_speed_nm_per_m": 0.0}
    return TVParams(**{**base, **kw})


def meas(vx=20.0, r=0.0, delta=0.0, fx=(0.0,) * 4, fy=(0.0,) * 4, fz=FZ_STATIC, vy=0.0):
    return VehicleMeasurement(
        X=0.0,
        Y=0.0,
        psi=0.0,
        vx=vx,
        vy=vy,
        r=r,
        ax=0.0,
        ay=vx * r,
        delta=delta,
        omega=(vx / R,) * 4,
        fx=tuple(fx),
        fy=tuple(fy),
        fz=tuple(fz),
    )


def correction(cmd: TVCommand) -> list[float]:
    """Per-wheel torque minus the equal share T_ff / 4 [N m]."""
    return [t - 0.25 * cmd.t_ff_nm for t in cmd.torques_nm]


def fx_budget(m: VehicleMeasurement, mu, tv: TVParams = TVParams()) -> list[float]:
    out = []
    for i in range(4):
        cap = tv.friction_use * max(mu[i], 0.0) * max(m.fz[i], 0.0)
        out.append(math.sqrt(max(cap * cap - m.fy[i] ** 2, 0.0)))
    return out


# ---------------------------------------------------------------------------------- speed control


def test_straight_line_at_commanded_speed_gives_no_correction_and_equal_torques():
    """v* = v, a_x* = 0, no steering, no yaw rate, tyres unloaded longitudinally: F_des = F(f) = 0,
    so theta = 0. Tolerance 1e-9 N m: the only error is floating-point rounding."""
    cmd = TorqueVectoring(tv=TVP()).step(0.0, 20.0, 0.0, meas(vx=20.0), MU1)
    assert cmd.t_ff_nm == 0.0
    assert cmd.torques_nm == pytest.approx((0.0,) * 4, abs=1e-9)
    assert cmd.mz_nm == pytest.approx(0.0, abs=1e-9)
    assert cmd.f_des == pytest.approx((0.0, 0.0, 0.0), abs=1e-9)


def test_cruise_with_consistent_tyre_forces_keeps_equal_torques():
    """At v* > v with the wheels already transmitting the equal share (steady state), the torques
    stay equal (symmetry) and the correction stays tiny: only the W_f pull on the total force is
    left, w_f / (w_df + w_f + 4 w_Ex) of the share (0.25 %); tolerance 1 % of the share."""
    tv = TorqueVectoring(tv=TVP())
    t_ff = tv.speed_torque(20.5, 0.0, 20.0)
    f_share = 0.25 * t_ff / R
    cmd = tv.step(0.0, 20.5, 0.0, meas(vx=20.0, fx=(f_share,) * 4), MU1)
    t = cmd.torques_nm
    assert max(t) - min(t) == pytest.approx(0.0, abs=1e-9)
    assert max(abs(c) for c in correction(cmd)) <= 0.01 * 0.25 * t_ff


@pytest.mark.parametrize("enabled", [True, False])
def test_speed_deficit_gives_positive_total_torque_proportional_to_kp(enabled):
    """v* > v: total torque > 0 and proportional to K_p (ratio to K_p (v* - v) the same for every
    K_p to 1e-9, i.e. linear). With TV off it is exactly T_ff = K_p (v* - v). With TV on, the first
    step from unloaded tyres closes 4 w_Ex / (w_df + w_f + 4 w_Ex) = 98.5 % of F_x* (the W_df step
    penalty); accepted range 0.95..1."""
    ratios = []
    for kp in (500.0, 1000.0, 2000.0):  # shares below the 1200 N m drive limit
        tvp = TVP(kp_speed_nm_per_mps=kp, ff_accel=0.0, enabled=enabled)
        cmd = TorqueVectoring(tv=tvp).step(0.0, 21.0, 0.0, meas(vx=20.0), MU1)
        total = sum(cmd.torques_nm)
        assert cmd.t_ff_nm == pytest.approx(kp * 1.0, rel=1e-12)
        assert total > 0.0
        ratios.append(total / (kp * 1.0))
    assert ratios == pytest.approx([ratios[0]] * 3, rel=1e-9)
    if enabled:
        assert 0.95 < ratios[0] <= 1.0
    else:
        assert ratios[0] == pytest.approx(1.0, rel=1e-12)


def test_acceleration_feed_forward_adds_m_a_r():
    """T_ff = K_p (v* - v) + ff_accel M_eq a_x* R_eff (documented feed-forward, M_eq = M + 4 J / R^2 with
    the wheels' inertia); ff_accel = 0 gives the paper's P-only form. Exact up to rounding (rel 1e-12)."""
    tv = TorqueVectoring(tv=TVP(ff_accel=1.0))
    m_eq = M + 4.0 * VEH.wheel_inertia_kgm2 / R**2
    assert tv.speed_torque(20.0, -3.0, 20.0) == pytest.approx(m_eq * -3.0 * R, rel=1e-12)
    paper = TorqueVectoring(tv=TVP(ff_accel=0.0))
    assert paper.speed_torque(20.0, -3.0, 20.0) == 0.0


# ---------------------------------------------------------------------------------- yaw control


def _turn(r_measured, delta=0.04, vx=20.0):
    """A left turn: measured lateral forces of a steady turn at r_measured."""
    fy_total = M * vx * r_measured
    # lateral forces split so the yaw moment is zero (steady state): front share lr / L
    fyf = 0.5 * fy_total * VEH.lr_m / VEH.wheelbase_m
    fyr = 0.5 * fy_total * VEH.lf_m / VEH.wheelbase_m
    return meas(vx=vx, r=r_measured, delta=delta, fy=(fyf, fyf, fyr, fyr))


def test_yaw_rate_deficit_gives_outer_wheels_more_drive():
    """Understeer in a left turn (r below r_ref): G_z* > 0, so the correction drives the outer
    (right) wheels more and the inner (left) wheels less, mz > 0. Sign checks only."""
    tv = TorqueVectoring(tv=TVP())
    m = _turn(r_measured=0.1)
    r_ref = tv.yaw_rate_reference(0.04, 20.0, 1.0)
    assert r_ref > 0.2  # the bicycle reference asks for more than 0.1 rad/s
    cmd = tv.step(0.04, 20.0, 0.0, m, MU1)
    t = cmd.torques_nm
    assert cmd.f_des[2] > 0.0
    assert cmd.mz_nm > 0.0
    assert t[1] > t[0] and t[3] > t[2]  # FR > FL, RR > RL


def test_yaw_rate_excess_gives_counter_moment():
    """Oversteer in a left turn (r above r_ref): the correction's yaw moment is negative (outer
    wheels braked relative to the inner ones). Sign checks only."""
    tv = TorqueVectoring(tv=TVP())
    r_ref = tv.yaw_rate_reference(0.02, 20.0, 1.0)
    cmd = tv.step(0.02, 20.0, 0.0, _turn(r_measured=r_ref + 0.15, delta=0.02), MU1)
    assert cmd.mz_nm < 0.0
    assert cmd.torques_nm[1] < cmd.torques_nm[0] and cmd.torques_nm[3] < cmd.torques_nm[2]


def test_cim_desired_forces():
    """CIM: r_ref = v delta / (L + K_us v^2) (K_us of the plant's tyres: the linear single-track
    model at the static loads, tyres.linear_understeer_gradient), F_y* = M v r_ref, G_z* = I_z (r_ref -
    r) / tau, bounded r_ref. Exact formulas, tolerance rel 1e-12 (rounding)."""
    tv = TorqueVectoring(tv=TVP())
    k_us = linear_understeer_gradient(VEH, TyreParams())
    assert k_us > 0.0 and tv.k_us_mu1 == pytest.approx(k_us, rel=1e-12)
    v, delta, r = 15.0, 0.01, 0.02
    r_ss = v * delta / (VEH.wheelbase_m + k_us * v * v)
    assert r_ss < 0.85 * G_MPS2 / v  # inside the friction bound
    cmd = tv.step(delta, v, 0.0, meas(vx=v, r=r, delta=delta), MU1)
    assert cmd.r_ref_radps == pytest.approx(r_ss, rel=1e-12)
    assert cmd.f_des[1] == pytest.approx(M * v * r_ss, rel=1e-12)
    assert cmd.f_des[2] == pytest.approx(VEH.iz_kgm2 * (r_ss - r) / YAW_RATE_TAU_S, rel=1e-12)
    # the friction bound: yaw_rate_margin * mu g / v
    for mu in (1.0, 0.4):
        r_big = tv.yaw_rate_reference(0.3, 25.0, mu)
        assert r_big == pytest.approx(TVP().yaw_rate_margin * mu * G_MPS2 / 25.0, rel=1e-12)
        assert tv.yaw_rate_reference(-0.3, 25.0, mu) == pytest.approx(-r_big, rel=1e-12)


def test_realised_command_is_a_fixed_point():
    """The correction is incremental (module docstring, stage 4): when the wheels transmit what
    was commanded (f_x,i = T_i / R, same lateral forces), the next command repeats it instead of
    cancelling it. Iterating converges monotonically: each step leaves (1 - k) of the previous
    change, k ~ 0.97 at the default weights; tolerance: after 10 iterations the change is
    below 1e-3 of the first correction."""
    tv = TorqueVectoring(tv=TVP())
    base = _turn(r_measured=0.1)
    fx = [0.0] * 4
    first = None
    prev_change = math.inf
    for _ in range(10):
        cmd = tv.step(0.04, 20.0, 0.0, meas(vx=20.0, r=0.1, delta=0.04, fx=fx, fy=base.fy), MU1)
        new_fx = [t / R for t in cmd.torques_nm]
        change = max(abs(a - b) for a, b in zip(new_fx, fx, strict=True))
        first = first or change
        assert change <= prev_change + 1e-9
        prev_change = change
        fx = new_fx
    assert prev_change < 1e-3 * first
    assert cmd.mz_nm > 0.0  # the correction is held, not dropped


# ---------------------------------------------------------------------------------- limits


def test_enabled_false_gives_equal_split_and_no_moment():
    """The paper's "without torque vectoring": T_ff / 4 per wheel, mz = 0, even in an
    understeering turn. Exact (rounding only)."""
    tv = TorqueVectoring(tv=TVP(enabled=False))
    cmd = tv.step(0.04, 21.0, 1.0, _turn(r_measured=0.1), MU1)
    share = 0.25 * cmd.t_ff_nm
    assert cmd.torques_nm == pytest.approx((share,) * 4, rel=1e-12)
    assert cmd.mz_nm == 0.0


def test_correction_and_actuator_bounds():
    """A huge yaw error: each wheel's correction stays within max_correction_nm (friction
    budget made irrelevant by a huge mu); torques stay within the PlantParams limits."""
    tvp = TVP(max_correction_nm=300.0)
    tv = TorqueVectoring(tv=tvp)
    cmd = tv.step(0.3, 20.0, 0.0, meas(vx=20.0, r=-1.0, delta=0.3), (50.0,) * 4)
    assert max(abs(c) for c in correction(cmd)) <= 300.0 + 1e-9
    plant = PlantParams(max_drive_torque_nm=200.0, max_brake_torque_nm=100.0)
    tv2 = TorqueVectoring(plant=plant)
    for v_cmd in (0.0, 40.0):
        cmd = tv2.step(0.3, v_cmd, 0.0, meas(vx=20.0, r=-1.0, delta=0.3), MU1)
        assert all(-100.0 - 1e-9 <= t <= 200.0 + 1e-9 for t in cmd.torques_nm)


def test_saturated_lateral_force_leaves_no_longitudinal_budget():
    """A wheel whose lateral force already exceeds friction_use * mu * Fz gets zero torque
    (friction circle), the others still act. Exact."""
    fy = (0.99 * FZ_STATIC[0], 0.0, 0.0, 0.0)
    cmd = TorqueVectoring(tv=TVP()).step(0.0, 25.0, 0.0, meas(vx=20.0, fy=fy), MU1)
    assert cmd.torques_nm[0] == 0.0
    assert all(t > 0.0 for t in cmd.torques_nm[1:])


def test_non_finite_input_gives_zero_torque_and_counts():
    """A NaN anywhere in the inputs: zero torques, fault counted, no exception (the loop goes
    on, docs/architecture.md). A wrong number of friction values is a wiring error: ConfigError."""
    tv = TorqueVectoring(tv=TVP())
    cmd = tv.step(float("nan"), 20.0, 0.0, meas(), MU1)
    assert cmd.torques_nm == (0.0,) * 4 and tv.fault_count == 1
    cmd = tv.step(0.0, 20.0, 0.0, meas(fx=(0.0, math.inf, 0.0, 0.0)), MU1)
    assert cmd.torques_nm == (0.0,) * 4 and tv.fault_count == 2
    with pytest.raises(ConfigError, match="4 friction"):
        tv.step(0.0, 20.0, 0.0, meas(), (1.0, 1.0))
    with pytest.raises(ConfigError, match="TVParams"):
        TorqueVectoring(tv={"enabled": True})


# ---------------------------------------------------------------------------------- properties

finite = st.floats(allow_nan=False, allow_infinity=False)
forces = st.tuples(*[st.floats(-8000.0, 8000.0)] * 4)
loads = st.tuples(*[st.floats(-500.0, 9000.0)] * 4)
mus = st.tuples(*[st.floats(0.0, 1.5)] * 4)


@st.composite
def scenarios(draw):
    m = meas(
        vx=draw(st.floats(-2.0, 60.0)),
        r=draw(st.floats(-2.0, 2.0)),
        delta=draw(st.floats(-0.5, 0.5)),
        fx=draw(forces),
        fy=draw(forces),
        fz=draw(loads),
        vy=draw(st.floats(-5.0, 5.0)),
    )
    cmd_in = (draw(st.floats(-0.5, 0.5)), draw(st.floats(0.0, 60.0)), draw(st.floats(-10.0, 5.0)))
    return cmd_in, m, draw(mus)


@settings(max_examples=300, deadline=None)
@given(scenarios())
def test_every_wheel_stays_inside_its_friction_circle(sc):
    """For random commands, measurements and friction: |T_i / R| <= sqrt((friction_use mu_i
    Fz_i)^2 - fy_i^2) (0 if negative), and within the actuator limits. Tolerance 1e-9 relative
    (the clamp is exact; sqrt/multiply rounding only)."""
    (delta, v, ax), m, mu = sc
    cmd = TorqueVectoring(tv=TVP()).step(delta, v, ax, m, mu)
    plant = PlantParams()
    for t, cap in zip(cmd.torques_nm, fx_budget(m, mu), strict=True):
        assert abs(t) / R <= cap * (1 + 1e-9) + 1e-9
        assert -plant.max_brake_torque_nm <= t <= plant.max_drive_torque_nm


@settings(max_examples=300, deadline=None)
@given(
    finite,
    finite,
    finite,
    st.floats(-1e3, 1e3),
    st.floats(-1e2, 1e2),
    finite,
    st.tuples(*[finite] * 4),
    st.tuples(*[finite] * 4),
    st.tuples(*[finite] * 4),
    st.tuples(*[finite] * 4),
    st.booleans(),
)
def test_outputs_finite_for_finite_inputs(delta, v, ax, vx, r, d_meas, fx, fy, fz, mu, enabled):
    """Any finite input (including extreme and negative values) gives finite outputs: torques,
    mz, T_ff (as long as T_ff itself does not overflow), F_des. An overflowing combination is
    answered as a fault (zero torques), which is finite too."""
    tv = TorqueVectoring(tv=TVP(enabled=enabled))
    cmd = tv.step(delta, v, ax, meas(vx=vx, r=r, delta=d_meas, fx=fx, fy=fy, fz=fz), mu)
    values = [*cmd.torques_nm, cmd.mz_nm, cmd.t_ff_nm, *cmd.f_des, cmd.r_ref_radps]
    assert all(math.isfinite(x) for x in values), cmd


@settings(max_examples=100, deadline=None)
@given(st.floats(-0.6, 0.6), forces, forces)
def test_jacobian_matches_finite_differences(delta, fx, fy):
    """cg_force_jacobian against central differences of cg_forces (h = 1 N). F is linear in f,
    so the central difference is exact up to rounding: tolerance 1e-6 (|F| <= ~1e5, eps 2e-16,
    divided by 2h)."""
    jac = cg_force_jacobian(delta)
    f0 = [*fx, *fy]
    h = 1.0
    fd = np.zeros((3, 8))
    for j in range(8):
        up, dn = list(f0), list(f0)
        up[j] += h
        dn[j] -= h
        fp = np.array(cg_forces(up[:4], up[4:], delta))
        fm = np.array(cg_forces(dn[:4], dn[4:], delta))
        fd[:, j] = (fp - fm) / (2 * h)
    np.testing.assert_allclose(jac, fd, atol=1e-6)
    # and F(f) = grad_F f (linearity: the Taylor step of the paper is exact in f)
    np.testing.assert_allclose(jac @ np.array(f0), cg_forces(fx, fy, delta), atol=1e-6, rtol=1e-12)


def test_step_uses_the_same_cg_force_model():
    """The unrolled F(f) and A, b inside step agree with cg_forces / cg_force_jacobian: with the
    W_f and W_df penalties tiny, one step's corrections solve the 3 CG equations in the least-
    squares sense, so F(f + theta) matches F_des on the F_x and G_z rows (the F_y row is only
    reachable through sin(delta); it gets weight 0 here). Tolerance 1e-3 of |F_des| (the
    remaining regularisation)."""
    tvp = TVP(w_df=1e-9, w_f=0.0, w_error_fy=0.0, max_correction_nm=1e5, kp_speed_nm_per_mps=300.0)
    plant = PlantParams(max_drive_torque_nm=1e5, max_brake_torque_nm=1e5)
    tv = TorqueVectoring(tv=tvp, plant=plant)
    fx = (120.0, -40.0, 300.0, 50.0)
    fy = (900.0, 1100.0, 800.0, 950.0)
    m = meas(vx=18.0, r=0.05, delta=0.03, fx=fx, fy=fy)
    cmd = tv.step(0.035, 19.0, 0.0, m, (20.0,) * 4)
    new_fx = [t / R for t in cmd.torques_nm]
    got = cg_forces(new_fx, fy, 0.03)
    assert got[0] == pytest.approx(cmd.f_des[0], rel=1e-3)
    assert got[2] == pytest.approx(cmd.f_des[2], rel=1e-3)


log_weights = st.floats(-9.0, 6.0).map(lambda e: 10.0**e)


@settings(max_examples=200, deadline=None)
@given(scenarios(), log_weights, log_weights, log_weights, log_weights, st.floats(-6.0, 6.0))
def test_any_allowed_weights_give_finite_commands_inside_the_friction_circle(sc, wdf, wx, wy, wz, lwf):
    """Weights anywhere in their allowed ranges (down to W_df = 1e-9 against W_E = 1e6, an
    ill-conditioned 4x4 system): finite torques inside each friction circle (tolerance as in
    the friction-circle test)."""
    (delta, v, ax), m, mu = sc
    tvp = TVP(w_df=wdf, w_error_fx=wx, w_error_fy=wy, w_error_gz=wz, w_f=10.0**lwf)
    cmd = TorqueVectoring(tv=tvp).step(delta, v, ax, m, mu)
    assert all(math.isfinite(t) for t in cmd.torques_nm) and math.isfinite(cmd.mz_nm)
    for t, cap in zip(cmd.torques_nm, fx_budget(m, mu, tvp), strict=True):
        assert abs(t) / R <= cap * (1 + 1e-9) + 1e-9


# ---------------------------------------------------------------------------------- standstill


def test_no_yaw_rate_is_asked_of_a_car_that_does_not_move():
    """At v = 0 the steady-state reference v delta / (L + K_us v^2) is 0 for any steering (exactly), and it
    grows from 0 with the speed: the regularised speed of the friction bound must not leak into r_ss."""
    tv = TorqueVectoring(tv=TVP())
    for delta in (0.05, 0.3, -0.4):
        assert tv.yaw_rate_reference(delta, 0.0, 1.0) == 0.0
    assert 0.0 < tv.yaw_rate_reference(0.1, 0.1, 1.0) < tv.yaw_rate_reference(0.1, 1.0, 1.0)


def test_a_steered_car_held_at_standstill_by_the_torque_vectoring_does_not_turn():
    """The plant at standstill with the road wheels at 0.1 rad and v* = 0 (the speed loop holds it with the
    brakes), torque vectoring on with its force estimator, 10 s: the heading moves by less than 1 mrad and the
    yaw moment stays under 50 N m. (Before the reference used the body speed, the regularised 0.5 m/s asked
    for ~0.018 rad/s at standstill and the wheels' torque difference pivoted the car: ~7 kN m, 0.2 rad.)
    The bounds are the scale of the plant's creep at its regularised low-speed slip, far below the failure."""
    plant, tv = Plant(vx=0.0), TorqueVectoring()
    psi0 = plant.measure().psi
    mz_max = 0.0
    for _ in range(int(10.0 / TV_PERIOD_S)):
        m = plant.measure()
        cmd = tv.step(0.1, 0.0, 0.0, m, MU1)
        mz_max = max(mz_max, abs(cmd.mz_nm))
        plant.advance(TV_PERIOD_S, 0.1, cmd.torques_nm, MU1)
    assert abs(plant.measure().psi - psi0) < 1e-3
    assert mz_max < 50.0
