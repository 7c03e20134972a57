"""Offset-free MPC (ego_controller/mpc/offset_free.py): the disturbance model against the exact ZOH, the
observer (Kalman gain, poles, convergence to a constant disturbance), the target calculation, the state
constraints of label off:const, the reset rules, and the closed loop on a constant R = 500 m curve with
the real plant: no steady lateral offset, unlike the nominal planner."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from scipy.linalg import solve_discrete_are

from ecas.bridge.engine_records import TRACE_COLUMNS
from ecas.bridge.loop import CoSim
from ecas.bridge.stack import StackConfig, build_stack
from ecas.bridge.world import AnalyticWorld
from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.models import kinematic_bicycle_exact, lti_discrete, lti_matrices, zoh
from ecas.ego_controller.mpc.offset_free import OffsetFreeMPC, disturbance_matrix, observer_gain, observer_poles
from ecas.ego_controller.mpc.registry import make_planner
from ecas.ego_controller.params import MPCParams, VehicleParams
from ecas.ego_controller.planner_params import OffsetFreeParams
from ecas.ego_controller.reference import Reference
from ecas.ego_controller.types import EgoState

KINEMATIC = MPCParams(slip_model="kinematic")  # the nominal planner on the offset-free one's model


VEH = VehicleParams()
MPC = MPCParams()
OF = OffsetFreeParams()
STRAIGHT = Reference.from_curvature([(3000.0, 0.0, 0.0)], left_width=7.5, right_width=2.5)
WIDE = Reference.from_curvature([(2000.0, 0.0, 0.0)], left_width=50.0, right_width=50.0)
R_CURVE = 500.0
K_CURVE = -1.0 / R_CURVE  # curving right
CURVE = Reference.from_curvature(
    [(50.0, 0.0, 0.0), (60.0, 0.0, K_CURVE), (1200.0, K_CURVE, K_CURVE)], left_width=7.5, right_width=2.5
)


# ------------------------------------------------------------------------------ parameters
def test_offset_free_params_are_frozen_and_validated():
    with pytest.raises(dataclasses.FrozenInstanceError):
        OF.e_y_max_m = 1.0  # type: ignore[misc]
    with pytest.raises(ConfigError, match='did you mean "e_y_max_m"'):
        OffsetFreeParams.from_dict({"e_y_maxm": 1.0})
    with pytest.raises(ConfigError, match="e_psi_max_rad"):
        OffsetFreeParams(e_psi_max_rad=0.0)
    with pytest.raises(TypeError):
        OffsetFreeMPC(no_such_option=1)
    assert (OF.e_y_max_m, OF.e_psi_max_rad) == (4.0, 0.15)  # paper, label off:const


# ------------------------------------------------------------------------------ model and observer
@pytest.mark.parametrize("v", [5.0, 22.2, 30.0])
@pytest.mark.parametrize(
    "of, cols",
    [
        (OF, [[0, 1, 0, 0], [0, 0, 0, 1], [0, 0, 1, 0]]),  # d_y, d_psi, d_ax
        (OffsetFreeParams(longitudinal=False), [[0, 1, 0, 0], [0, 0, 0, 1]]),
        (OffsetFreeParams(disturbance_model="curvature"), [[0, 0, 0, "v"], [0, 0, 1, 0]]),  # d_kappa, d_ax
    ],
    ids=["lateral_yaw", "lateral_yaw_only", "curvature"],
)
def test_disturbance_matrix_is_the_exact_zoh_of_the_augmented_model(v, of, cols):
    """Label eq:Offset_MPC: [xi; d]+ = [[A_d, G], [0, I]] [xi; d] + [B_d; 0] u is the ZOH of the continuous
    model with y' += d_y, psi' += d_psi (or v d_kappa, the paper's curvature), v' += d_ax (Van Loan's matrix
    exponential), for every disturbance model. Tolerance 1e-14 (rounding)."""
    A, B = lti_matrices(v, VEH)
    Bd = np.array([[v if c == "v" else c for c in col] for col in cols], dtype=float).T
    Ad, BB = zoh(A, np.hstack([B, Bd]), MPC.ts_s)
    np.testing.assert_allclose(BB[:, 2:], disturbance_matrix(v, MPC.ts_s, of), atol=1e-14)
    np.testing.assert_allclose(Ad, lti_discrete(v, MPC.ts_s, VEH)[0], atol=1e-14)


def test_observer_gain_is_the_steady_state_kalman_gain():
    """L = P C' (C P C' + R)^-1 with P the filter DARE solution of d+ = d + w, nu = C d + v (C the y, v, psi
    rows of G); the error dynamics I - L C are stable, with poles near 0.8 at 80 km/h (documented choice:
    0.80 / 0.76 lateral, 0.82 longitudinal), and the augmented model is detectable (rank
    [[I - A, -G], [C, 0]] = n + n_d, Pannocchia & Rawlings 2003), for both disturbance models."""
    v = 22.2
    C = disturbance_matrix(v, MPC.ts_s)[[1, 2, 3]]
    Q = np.diag([OF.sigma_w_dy_mps**2, OF.sigma_w_dpsi_radps**2, OF.sigma_w_dax_mps2**2])
    R = np.diag([OF.sigma_v_y_m**2, OF.sigma_v_v_mps**2, OF.sigma_v_psi_rad**2])
    P = solve_discrete_are(np.eye(3), C.T, Q, R)
    np.testing.assert_allclose(observer_gain(v, MPC.ts_s, OF), P @ C.T @ np.linalg.inv(C @ P @ C.T + R))
    A = lti_discrete(v, MPC.ts_s, VEH)[0]
    for of in (OF, OffsetFreeParams(disturbance_model="curvature")):
        poles = np.abs(observer_poles(v, MPC.ts_s, of))
        assert np.all((poles > 0.7) & (poles < 0.85)), poles
        G = disturbance_matrix(v, MPC.ts_s, of)
        nd = G.shape[1]
        M = np.block([[np.eye(4) - A, -G], [np.eye(4), np.zeros((4, nd))]])
        assert np.linalg.matrix_rank(M) == 4 + nd


def _model_loop(planner, d_true, steps, ego0, ref=STRAIGHT):
    """The planner against its own kinematic model with a constant true disturbance d_true (straight road
    along +x: the local frame is the fixed frame shifted). Returns the list of (EgoState, Plan)."""
    ego = ego0
    out = []
    for _ in range(steps):
        plan = planner.plan(ego, ref, [])
        v = max(ego.vx, MPC.v_min_model_mps)
        Ad, Bd = lti_discrete(v, MPC.ts_s, VEH)
        xi = np.array([ego.x, ego.y, ego.vx, ego.psi])
        xi = Ad @ xi + Bd @ plan.u[0] + disturbance_matrix(v, MPC.ts_s) @ d_true
        out.append((ego, plan))
        ego = EgoState(float(xi[0]), float(xi[1]), float(xi[3]), float(xi[2]))
    return out


def test_observer_converges_to_a_constant_disturbance_and_the_offset_vanishes():
    """Against the model with d = [0.15 m/s, 0.01 rad/s, -0.2 m/s^2] (a sideslip, a yaw-rate offset and a
    deceleration the plan does not know of), the estimate converges to d within 1e-3 and the lateral and
    speed errors go to zero (< 5 mm and < 0.01 m/s after 15 s); the nominal planner on the same plant keeps
    a steady lateral offset and loses speed (> 0.05 m, > 0.1 m/s)."""
    d = np.array([0.15, 0.01, -0.2])
    pl = make_planner("offset_free")
    out = _model_loop(pl, d, 150, EgoState(100.0, 0.0, 0.0, 22.2))
    np.testing.assert_allclose(pl.d_hat, d, atol=1e-3)
    assert abs(out[-1][0].y) < 5e-3
    assert abs(out[-1][0].vx - 22.2) < 0.01
    nom = _model_loop(make_planner("nominal", mpc=KINEMATIC), d, 150, EgoState(100.0, 0.0, 0.0, 22.2))
    assert abs(nom[-1][0].y) > 0.05
    assert 22.2 - nom[-1][0].vx > 0.1


def test_the_papers_curvature_disturbance_removes_a_yaw_rate_offset():
    """disturbance_model "curvature" (eq:Offset_MPC): against the model with a yaw-rate offset of
    0.01 rad/s (what an unmodelled curvature of 0.01 / 22.2 1/m does), d_kappa converges to 0.01 / v within
    2 % and the lateral error goes to zero (< 5 mm after 15 s). A pure sideslip offset (d_y) is outside
    the paper's model: it leaves a heading offset, not a lateral one, so only the yaw case is tested."""
    of = OffsetFreeParams(disturbance_model="curvature")
    pl = make_planner("offset_free", offset_free=of)
    out = _model_loop(pl, np.array([0.0, 0.01, 0.0]), 150, EgoState(100.0, 0.0, 0.0, 22.2))
    assert pl.d_hat[0] == pytest.approx(0.01 / 22.2, rel=0.02)
    assert abs(out[-1][0].y) < 5e-3


def test_observer_ignores_outliers_and_resets():
    """A one-step prediction error beyond the outlier thresholds (a jump of the ego) keeps the estimate
    and is counted; reset() zeroes it."""
    pl = make_planner("offset_free")
    _model_loop(pl, np.array([0.1, 0.0, 0.0]), 40, EgoState(100.0, 0.0, 0.0, 22.2))
    d_before = pl.d_hat.copy()
    assert abs(d_before[0]) > 0.05
    last = pl._prev.states[1]
    pl.plan(EgoState(float(last[0]), float(last[1]) + 1.0, float(last[3]), float(last[2])), STRAIGHT, [])
    np.testing.assert_array_equal(pl.d_hat, d_before)
    assert pl.counters["observer_outliers"] == 1
    pl.reset()
    np.testing.assert_array_equal(pl.d_hat, [0.0, 0.0, 0.0])


# ------------------------------------------------------------------------------ targets and constraints
def _kinematic_loop(planner, ref, s0, steps, v=22.2):
    """The planner against the exact (nonlinear) kinematic bicycle, inputs held over each period
    (100 Euler substeps). Returns the last plan and the lateral errors after each period."""
    d = ref.sample(s0)
    xi = np.array([float(d["x"]), float(d["y"]), v, float(d["psi"])])
    e_y, plan = [], None
    for _ in range(steps):
        plan = planner.plan(EgoState(float(xi[0]), float(xi[1]), float(xi[3]), float(xi[2])), ref, [])
        for _ in range(100):
            xi = xi + 0.01 * MPC.ts_s * kinematic_bicycle_exact(xi, plan.u[0], VEH)
        e_y.append(ref.project(float(xi[0]), float(xi[1])).e_y)
    return plan, np.array(e_y)


def test_target_on_a_constant_curve_is_the_steady_steering():
    """Against the exact kinematic bicycle on the R = 500 m arc (no obstacle), the offset-free plan settles
    on the steady-state steering L / R (within 2 %) with no lateral offset (< 5 mm over the last 2 s):
    the target calculation makes holding the curve cost nothing. The nominal planner, which penalises
    delta^2 and (psi - psi_r)^2, keeps an offset (> 2 cm) on the same plant."""
    plan, e_y = _kinematic_loop(make_planner("offset_free"), CURVE, 300.0, 80)
    assert plan.ok
    assert plan.u[0, 0] == pytest.approx(-VEH.wheelbase_m / R_CURVE, rel=0.02)
    assert np.max(np.abs(e_y[-20:])) < 5e-3
    _, e_nom = _kinematic_loop(make_planner("nominal", mpc=KINEMATIC), CURVE, 300.0, 80)
    assert np.mean(np.abs(e_nom[-20:])) > 0.02


def test_heading_error_rows_bound_the_plan():
    """Label off:const as rows: with |e_psi| <= 0.02 rad, a return from e_y = 3 m to the lane centre keeps
    the planned heading error within 0.02 rad (the nominal plan turns to -0.07 rad); with the default
    bounds the rows are inactive on the same problem and the plan is the nominal one (no slack)."""
    ego = EgoState(100.0, 3.0, 0.0, 22.2)
    nom = make_planner("nominal", mpc=KINEMATIC).plan(ego, WIDE, [])
    tight = make_planner("offset_free", offset_free=OffsetFreeParams(e_psi_max_rad=0.02)).plan(ego, WIDE, [])
    assert nom.states[:, 3].min() < -0.05
    assert tight.ok and tight.slack_max_m < 1e-3
    assert tight.states[:, 3].min() >= -0.02 - 2e-4
    default = make_planner("offset_free").plan(ego, WIDE, [])
    assert default.slack_max_m < 1e-6
    np.testing.assert_allclose(default.u[:, 0], nom.u[:, 0], atol=2e-4)


def test_lateral_error_rows_are_the_path_lateral_error():
    """The e_y rows are n_k . (p_k - p_r,k) in the local frame: on the curve, the row values at the planned
    states equal the planned states' lateral errors found by projecting them onto the reference."""
    pl = make_planner("offset_free")
    captured = {}
    orig = pl.qp.update

    def upd(**kw):
        captured.update(kw)
        return orig(**kw)

    pl.qp.update = upd
    d = CURVE.sample(400.0)
    ego = EgoState(
        float(d["x"]) - 1.0 * math.sin(float(d["psi"])),
        float(d["y"]) + 1.0 * math.cos(float(d["psi"])),
        float(d["psi"]) + 0.02,
        22.2,
    )
    plan = pl.plan(ego, CURVE, [])
    rows = captured["state_rows"]
    _, xi, _ = pl.qp.unpack(pl.qp.pack(plan.u, np.zeros((pl.horizon, 4)), 0.0))
    frame_th = float(CURVE.sample(plan.s0)["psi"])
    ox, oy = float(CURVE.sample(plan.s0)["x"]), float(CURVE.sample(plan.s0)["y"])
    c, s = math.cos(frame_th), math.sin(frame_th)
    for k in range(pl.horizon):
        gx, gy = plan.states[k + 1, :2]
        lx, ly = c * (gx - ox) + s * (gy - oy), -s * (gx - ox) + c * (gy - oy)
        row_value = rows[k, 0, 0] * lx + rows[k, 0, 1] * ly - (rows[k, 0, 3] - OF.e_y_max_m)
        assert row_value == pytest.approx(CURVE.project(gx, gy).e_y, abs=0.02)


# ------------------------------------------------------------------------------ closed loop with the plant
def _curve_run(planner: str, tv: bool, duration_s: float = 30.0):
    d = CURVE.sample(10.0)
    cfg = StackConfig(planner=planner, torque_vectoring=tv, mpc=KINEMATIC)
    pl, tvc, plant = build_stack(cfg, float(d["x"]), float(d["y"]), float(d["psi"]), 80.0 / 3.6)
    res = CoSim(AnalyticWorld(CURVE, []), CURVE, pl, tvc, plant, cfg.vehicle, cfg.plant).run(duration_s)
    t = res.trace[:, TRACE_COLUMNS.index("t")]
    e_y = res.trace[:, TRACE_COLUMNS.index("ey")]
    s = res.trace[:, TRACE_COLUMNS.index("s")]
    return t, e_y, s, res.summary, pl


@pytest.fixture(scope="module")
def nominal_curve():
    return _curve_run("nominal", True)


@pytest.mark.parametrize("tv", [True, False], ids=["tv_on", "tv_off"])
def test_no_steady_lateral_offset_on_a_constant_curve(tv, nominal_curve):
    """R = 500 m, 80 km/h, nothing on the road, the real plant (two-track, Pacejka tyres) with torque
    vectoring on and off: after the transient (the last 10 s, the ego well inside the arc) the mean |e_y|
    of the offset-free MPC is below 0.02 m and below the nominal planner's (which holds ~0.26 m: its cost
    penalises the steering a curve needs, and its model the plant's sideslip)."""
    t, e_y, s, summary, pl = _curve_run("offset_free", tv)
    after = t > 20.0
    assert s[after].min() > 110.0 + 100.0  # on the arc, past its entry
    mean_of = float(np.mean(np.abs(e_y[after])))
    tn, eyn, _, _, _ = nominal_curve
    mean_nom = float(np.mean(np.abs(eyn[tn > 20.0])))
    assert mean_of < 0.02, mean_of
    assert mean_of < mean_nom and mean_nom > 0.1, (mean_of, mean_nom)
    assert summary["planner_status"] == {"solved": 300}
    assert abs(pl.d_hat[0]) > 0.05  # the sideslip mismatch was estimated (dynamic vs kinematic beta)
