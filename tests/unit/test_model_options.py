"""The nominal planner's prediction-model options (models.py): the steering delay, the per-step heading
and speed linearisation, the single-track steady state and the dynamic single-track model; and the
QP pattern they need (TrackingQP ltv / steer_delay / nx = 6)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.models import (
    dynamic_ltv_matrices,
    heading_ltv_matrices,
    lti_discrete,
    lti_discrete_delayed,
    single_track_matrices,
    steady_state_gains,
    zoh,
)
from ecas.ego_controller.mpc.nominal import NominalMPC
from ecas.ego_controller.mpc.offset_free import OffsetFreeMPC
from ecas.ego_controller.mpc.robust import RobustMPC
from ecas.ego_controller.params import G_MPS2, MPCParams, VehicleParams
from ecas.ego_controller.types import EgoState

VEH = VehicleParams()
C = 12.15 * G_MPS2 * VEH.mass_kg / VEH.wheelbase_m  # the default stiffness per unit of axle lever (mu 1)
CF, CR = C * VEH.lr_m, C * VEH.lf_m  # axle cornering stiffnesses [N/rad] (load-proportional)


def test_delayed_steering_splits_the_hold_exactly():
    """lti_discrete_delayed: delay 0 is lti_discrete (b1 = 0); delay = ts moves the whole steering column to
    b1 (delta_{k-1} acts over the step); in between the step equals an accurate integration of the
    continuous model with the wheel angle switching from delta_{k-1} to delta_k at t = delay (RK45 at
    rtol 1e-10: the model is polynomial in t, so 1e-9 absolute)."""
    v, ts = 22.2, 0.1
    Ad, Bd = lti_discrete(v, ts, VEH)
    a0, b0, b1 = lti_discrete_delayed(v, ts, 0.0, VEH)
    np.testing.assert_array_equal(a0, Ad)
    np.testing.assert_array_equal(b0, Bd)
    assert not b1.any()
    _, bf, b1f = lti_discrete_delayed(v, ts, ts, VEH)
    np.testing.assert_allclose(bf[:, 0], 0.0, atol=1e-15)
    np.testing.assert_allclose(b1f, Bd[:, 0], atol=1e-12)
    delay, d_prev, d_now, a = 0.04, 0.05, -0.03, -2.0
    A, B = np.zeros((4, 4)), np.zeros((4, 2))  # lti_matrices, written out: the small-angle model at v
    A[0, 2], A[1, 3], B[1, 0], B[2, 1], B[3, 0] = 1.0, v, v * VEH.lr_m / VEH.wheelbase_m, 1.0, v / VEH.wheelbase_m
    x0 = np.array([0.0, 0.1, v, 0.02])
    sol = solve_ivp(
        lambda t, x: A @ x + B @ np.array([d_prev if t < delay else d_now, a]),
        (0.0, ts),
        x0,
        rtol=1e-10,
        atol=1e-12,
        max_step=delay / 4,
    )
    ad, bd, b1d = lti_discrete_delayed(v, ts, delay, VEH)
    np.testing.assert_allclose(ad @ x0 + bd @ [d_now, a] + b1d * d_prev, sol.y[:, -1], atol=1e-9)
    with pytest.raises(ValueError, match="within"):
        lti_discrete_delayed(v, ts, 0.2, VEH)


@pytest.mark.parametrize("psi_bar", [0.0, 0.3, -0.5])
def test_heading_linearisation_is_the_frame_model_turned(psi_bar):
    """heading_ltv_matrices at psi_bar predicts, for a state on that heading, the frame model's step turned
    by psi_bar (exact: the model is linear in the turned axes), with or without a delay; at psi_bar = 0 it
    is lti_discrete(_delayed) itself. Tolerance 1e-12 (rounding of the rotation)."""
    v, ts, delay = 18.0, 0.1, 0.05
    Ad, Bd, b1, c = heading_ltv_matrices(np.array([v]), ts, np.array([psi_bar]), VEH, delay_s=delay)
    a0, b0, b10 = lti_discrete_delayed(v, ts, delay, VEH)
    u, d_prev = np.array([0.04, -1.5]), 0.01
    local = a0 @ np.array([0.0, 0.0, v, 0.02]) + b0 @ u + b10 * d_prev  # heading psi_bar + 0.02 in the turned axes
    R = np.array([[math.cos(psi_bar), -math.sin(psi_bar)], [math.sin(psi_bar), math.cos(psi_bar)]])
    xi = np.array([0.0, 0.0, v, psi_bar + 0.02])
    got = Ad[0] @ xi + Bd[0] @ u + b1[0] * d_prev + c[0]
    np.testing.assert_allclose(got[:2], R @ local[:2], atol=1e-12)
    np.testing.assert_allclose(got[2:], [local[2], local[3] + psi_bar], atol=1e-12)
    if psi_bar == 0.0:
        np.testing.assert_allclose(Ad[0], a0, atol=1e-15)
        np.testing.assert_allclose(Bd[0], b0, atol=1e-15)


def test_heading_linearisation_follows_a_turn_the_frame_model_misreads():
    """On a circle that turns by 0.45 rad within 1.4 s (the ISO 3888-2 lane change's order), rolling the
    per-step linearisation about the true headings stays within 3 cm of the exact kinematic model (RK45 at
    rtol 1e-10; measured 2.0 cm: the heading held over each step's linearisation); the frame's
    small-angle model runs ahead along x by > 0.6 m (why ltv_heading exists)."""
    v, ts, N, delta = 15.0, 0.1, 14, 0.057  # ~0.32 rad/s of yaw rate
    L, beta = VEH.wheelbase_m, math.atan(VEH.lr_m / VEH.wheelbase_m * math.tan(delta))
    sol = solve_ivp(
        lambda t, x: [v * math.cos(x[2] + beta), v * math.sin(x[2] + beta), v * math.cos(beta) * math.tan(delta) / L],
        (0.0, N * ts),
        [0.0, 0.0, 0.0],
        t_eval=ts * np.arange(N + 1),
        rtol=1e-10,
        atol=1e-12,
    )
    exact = sol.y.T  # (N + 1, 3): x, y, psi
    Ad, Bd, _, c = heading_ltv_matrices(np.full(N, v), ts, exact[:N, 2], VEH)
    Af, Bf = lti_discrete(v, ts, VEH)
    ltv, frame = np.array([0.0, 0.0, v, 0.0]), np.array([0.0, 0.0, v, 0.0])
    u = np.array([delta, 0.0])
    for k in range(N):
        ltv = Ad[k] @ ltv + Bd[k] @ u + c[k]
        frame = Af @ frame + Bf @ u
    assert exact[-1, 2] > 0.4
    assert np.hypot(*(ltv[:2] - exact[-1, :2])) < 0.03
    assert frame[0] - exact[-1, 0] > 0.6


def test_steady_state_gains_limits_and_sign():
    """steady_state_gains: at walking pace the kinematic (lr / L, 1); the side slip turns negative with speed
    (at 60 km/h the hand formula's -0.425 delta for the default car, exact to 1e-12);
    a neutral-steer car (stiffness proportional to the axle load) keeps the kinematic yaw gain exactly."""
    gb, gy = steady_state_gains(0.01, CF, CR, VEH)
    assert gb == pytest.approx(VEH.lr_m / VEH.wheelbase_m, abs=1e-6) and gy == pytest.approx(1.0, abs=1e-12)
    gb60, gy60 = steady_state_gains(60 / 3.6, CF, CR, VEH)
    hand = (VEH.lr_m - VEH.mass_kg * VEH.lf_m * (60 / 3.6) ** 2 / (CR * VEH.wheelbase_m)) / VEH.wheelbase_m
    assert gb60 == pytest.approx(hand, abs=1e-12) and gb60 == pytest.approx(-0.425, abs=1e-3)
    assert gy60 == pytest.approx(1.0, abs=1e-12)
    # an understeering car (softer front) yaws less
    assert steady_state_gains(25.0, 0.7 * CF, CR, VEH)[1] < 1.0


@pytest.mark.parametrize("tau", [0.0, 0.1])
def test_single_track_steady_state_is_steady_state_gains(tau):
    """The dynamic single-track model's equilibrium under a constant steer (v_y' = r' = 0) has the side slip
    and yaw rate of steady_state_gains, with or without the torque vectoring's yaw loop (its reference is
    that yaw rate, so it adds no moment in the steady state). Tolerance 1e-9 (a linear solve)."""
    v, delta = 20.0, 0.02
    A, B = single_track_matrices(v, 0.8 * CF, CR, VEH, tau)  # a little understeer, so the loop is not trivial
    vy, r = np.linalg.solve(A[4:, 4:], -B[4:, 0] * delta)
    gb, gy = steady_state_gains(v, 0.8 * CF, CR, VEH)
    assert vy / v == pytest.approx(gb * delta, abs=1e-9)
    assert r == pytest.approx(gy * v * delta / VEH.wheelbase_m, abs=1e-9)


def test_dynamic_matrices_are_the_zoh_turned():
    """dynamic_ltv_matrices at psi_bar = 0 without delay is the ZOH of single_track_matrices (exact); with
    the yaw loop in its own column the two steering columns add up to the combined one."""
    v, ts = 20.0, 0.1
    Ad, Bd, b1, c = dynamic_ltv_matrices(np.array([v]), ts, np.array([0.0]), [(CF, CR)], VEH, 0.1)
    a, b = zoh(*single_track_matrices(v, CF, CR, VEH, 0.1), ts)
    np.testing.assert_allclose(Ad[0], a, atol=1e-14)
    np.testing.assert_allclose(Bd[0], b, atol=1e-14)
    assert not b1.any() and not c[0].any()
    _, b3 = single_track_matrices(v, CF, CR, VEH, 0.1, yaw_loop_column=True)
    np.testing.assert_allclose(b3[:, 0] + b3[:, 2], single_track_matrices(v, CF, CR, VEH, 0.1)[1][:, 0], atol=1e-12)


@pytest.mark.parametrize("delay", [0.0, 0.08])
def test_dynamic_step_equals_an_integration_of_the_turned_model(delay):
    """One step of dynamic_ltv_matrices at psi_bar = 0.4 rad from a state off that heading equals an accurate
    integration (RK45, rtol 1e-10) of the continuous single-track model in the axes turned by psi_bar, turned
    back: the road wheels see delta_{k-1} for the delay, then delta_k, and so does the torque vectoring's yaw
    loop (it reads the road-wheel angle applied). 1e-8 absolute (the integration)."""
    v, ts, psi_bar, tau = 18.0, 0.1, 0.4, 0.1
    d_prev, d_now, a = 0.06, -0.02, -3.0
    Ad, Bd, b1, c = dynamic_ltv_matrices(np.array([v]), ts, np.array([psi_bar]), [(CF, CR)], VEH, tau, delay)
    A, B = single_track_matrices(v, CF, CR, VEH, tau, yaw_loop_column=True)
    xi = np.array([1.0, 2.0, v, psi_bar + 0.03, -0.3, 0.2])  # global x, y, v, psi, v_y, r
    R = np.array([[math.cos(psi_bar), -math.sin(psi_bar)], [math.sin(psi_bar), math.cos(psi_bar)]])
    turned = np.concatenate([R.T @ xi[:2], [xi[2], xi[3] - psi_bar], xi[4:]])

    def f(t, x):
        tyre = d_prev if t < delay else d_now
        return A @ x + B @ np.array([tyre, a, tyre])

    sol = solve_ivp(f, (0.0, ts), turned, rtol=1e-10, atol=1e-12, max_step=0.01)
    end = sol.y[:, -1]
    want = np.concatenate([R @ end[:2], [end[2], end[3] + psi_bar], end[4:]])
    got = Ad[0] @ xi + Bd[0] @ np.array([d_now, a]) + b1[0] * d_prev + c[0]
    np.testing.assert_allclose(got, want, atol=1e-8)


def _step_residual(pl, qa, u, xi, delay):
    """max |xi_{k+1} - (A_k xi_k + B_k u_k + b1_k delta_{k-1} + c_k)| over the horizon of a solved step."""
    N = pl.horizon
    A, B = np.asarray(qa["Ad"]), np.asarray(qa["Bd"])
    b1 = np.broadcast_to(np.asarray(qa["b1"]), (N, len(qa["xi0"]))) if delay else None  # one column, or per step
    prev, worst = qa["xi0"], 0.0
    for k in range(N):
        Ak, Bk = (A[k], B[k]) if A.ndim == 3 else (A, B)
        nxt = Ak @ prev + Bk @ u[k] + (qa["affine"][k] if qa.get("affine") is not None else 0.0)
        if delay:
            nxt = nxt + b1[k] * (qa["u_prev"][0] if k == 0 else u[k - 1, 0])
        worst = max(worst, float(np.max(np.abs(xi[k] - nxt))))
        prev = xi[k]
    return worst


@pytest.mark.parametrize(
    "opts",
    [
        dict(ltv_heading=True),
        dict(steer_delay_s=0.05),
        dict(ltv_heading=True, slip_model="steady_state", steer_delay_s=0.1),
        dict(slip_model="dynamic"),
        dict(ltv_heading=True, slip_model="dynamic", steer_delay_s=0.05, yaw_control_tau_s=0.1),
    ],
    ids=["ltv", "delay", "ltv_ss_delay", "dynamic", "dynamic_all"],
)
@pytest.mark.parametrize("solver", ["osqp", "piqp"])
def test_the_qp_solution_obeys_each_model_option(opts, solver):
    """With each option the QP's predicted states satisfy that option's model, step by step, to the solvers'
    tolerance (2e-3: OSQP's eps 1e-4 on states of order 10-100 m, PIQP's tighter), on a curve with the
    ego off the line; the plan is finite, its steering within the bound."""
    from ecas.ego_controller.reference import Reference

    s = np.linspace(0.0, 300.0, 601)
    R = 150.0
    ref = Reference.from_polyline(np.column_stack([R * np.sin(s / R), R * (1 - np.cos(s / R))]), 3.5, 3.5)
    pl = NominalMPC(solver, mpc=MPCParams(**opts), backup_solver=None)
    captured = {}
    real = pl.qp.update

    def spy(**kw):
        captured.clear()
        captured.update(kw)
        return real(**kw)

    pl.qp.update = spy
    ego = EgoState(0.0, 0.4, 0.05, 18.0, vy=-0.2, r=0.1)
    for _ in range(3):  # the later steps linearise about the previous plan
        plan = pl.plan(ego, ref, [])
        assert plan.status == "solved"
        st = plan.states[1]
        ego = EgoState(float(st[0]), float(st[1]), float(st[3]), float(st[2]), vy=-0.2, r=0.1)
    r = pl.qp.solve()  # the last step's data (captured by the spy) solved again
    assert r.status == "solved"
    u, xi, _ = pl.qp.unpack(r.x)
    assert _step_residual(pl, captured, u, xi, opts.get("steer_delay_s", 0.0) > 0.0) < 2e-3
    # the QP's own steering (not the clipped plan) within each step's bound, to the solvers' tolerance
    assert np.all(np.isfinite(u)) and np.all(np.abs(u[:, 0]) <= captured["u_hi"][:, 0] + 1e-3)


@pytest.mark.parametrize("cls", [OffsetFreeMPC, RobustMPC])
@pytest.mark.parametrize("opt", [dict(ltv_heading=True), dict(slip_model="dynamic"), dict(steer_delay_s=0.05)])
def test_model_options_are_refused_by_the_other_planners(cls, opt):
    """The offset-free and robust planners' observer and sets are built on the kinematic LTI model: an
    option they cannot honour is a clear error, not silently ignored."""
    with pytest.raises(ConfigError, match="needs the nominal planner"):
        cls("osqp", mpc=MPCParams(**opt))


def test_model_option_values_are_validated():
    with pytest.raises(ConfigError, match="yaw_control_tau_s: 0.1 s needs slip_model"):
        MPCParams(yaw_control_tau_s=0.1, slip_model="kinematic")
    with pytest.raises(ConfigError, match="cornering_stiffness_per_load: 20.0 is not read"):
        MPCParams(cornering_stiffness_per_load=20.0, slip_model="kinematic")
    with pytest.raises(ConfigError, match=r"slip_model: 'dynamc' is not one of .*did you mean \"dynamic\""):
        MPCParams(slip_model="dynamc")
    with pytest.raises(ConfigError, match="steer_delay_s: 0.2 s must not exceed ts_s 0.1"):
        MPCParams(steer_delay_s=0.2)
    with pytest.raises(ConfigError, match="ltv_heading: expected true or false"):
        MPCParams(ltv_heading=1)


def test_the_papers_model_builds_the_papers_qp():
    """slip_model "kinematic" with ltv_turn_rad 0 is the paper's model: a 4-state QP without the
    delayed-steering or turned-heading entries, and one (A_d, B_d) pair for the horizon. With the default
    ltv_turn_rad the kinematic planner's QP holds per-step matrices, and a step on a straight road gets the
    paper's LTI pair in every step (exact). The steady-state gains at walking pace give the kinematic
    matrices (1e-6: the gains' own limit)."""
    pl = NominalMPC("osqp", mpc=MPCParams(slip_model="kinematic", ltv_turn_rad=0.0))
    assert pl.qp.NX == 4 and not pl.qp.ltv and not pl.qp.steer_delay
    assert MPCParams().steer_delay_s == 0.0 and not MPCParams().ltv_heading
    from ecas.ego_controller.reference import Reference

    auto = NominalMPC("osqp", mpc=MPCParams(slip_model="kinematic"))
    assert auto.qp.ltv
    ref = Reference.from_polyline(np.column_stack([np.linspace(0, 300, 301), np.zeros(301)]), 3.5, 3.5)
    st = auto._front_end(EgoState(10.0, 0.0, 0.0, 20.0), ref, [])
    assert not auto.prediction.turning(st)
    mm = auto.prediction.matrices(st, None, per_step=True)
    ad, bd = lti_discrete(st.v_nom, 0.1, VEH)
    assert np.array_equal(mm.Ad, np.repeat(ad[None], auto.horizon, 0)) and np.array_equal(
        mm.Bd, np.repeat(bd[None], auto.horizon, 0)
    )
    assert not np.any(mm.affine)
    _, b_kin = lti_discrete(0.01, 0.1, VEH)
    _, b_ss = lti_discrete(0.01, 0.1, VEH, steady_state_gains(0.01, CF, CR, VEH))
    np.testing.assert_allclose(b_ss, b_kin, atol=1e-6)


def test_a_non_finite_yaw_rate_is_a_bad_state_only_for_the_dynamic_model():
    """EgoState.finite covers what every planner reads (pose, speed); the dynamic model also reads v_y and
    r, so a NaN there is its bad state (fallback), while the kinematic planner plans as usual."""
    from ecas.ego_controller.reference import Reference

    ref = Reference.from_polyline(np.column_stack([np.linspace(0, 300, 301), np.zeros(301)]), 3.5, 3.5)
    ego = EgoState(0.0, 0.0, 0.0, 20.0, vy=0.0, r=math.nan)
    assert ego.finite
    assert NominalMPC("osqp", mpc=MPCParams(slip_model="kinematic")).plan(ego, ref, []).status == "solved"
    plan = NominalMPC("osqp", mpc=MPCParams(slip_model="dynamic")).plan(ego, ref, [])
    assert plan.status == "bad_state" and np.all(np.isfinite(plan.u))


def test_auto_resolves_to_the_dynamic_model_for_the_nominal_planner_only():
    """slip_model "auto" (the default): the nominal planner predicts with the dynamic single-track model
    (6 states: v_y, r), the offset-free and robust planners, built on the kinematic LTI model, with that
    one (no error); an explicit choice is kept."""
    assert MPCParams().slip_model == "auto"
    assert NominalMPC("osqp").p.slip_model == "dynamic" and NominalMPC("osqp").qp.NX == 6
    assert OffsetFreeMPC("osqp").p.slip_model == "kinematic"
    assert RobustMPC("osqp").p.slip_model == "kinematic"
    assert NominalMPC("osqp", mpc=MPCParams(slip_model="steady_state")).p.slip_model == "steady_state"
