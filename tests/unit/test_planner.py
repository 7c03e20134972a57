"""Planners (ego_controller/mpc): the nominal MPC against an LQR oracle, solver agreement,
the Plan contract for every planner x solver, robustness to any input, fallbacks, and the
behaviour around obstacles in every lane."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.kpi import footprint, rect_gap
from ecas.ego_controller.models import lti_discrete, terminal_lqr_weights
from ecas.ego_controller.mpc.base import Plan
from ecas.ego_controller.mpc.registry import PLANNERS, make_planner
from ecas.ego_controller.mpc.solvers import SOLVERS, QPResult
from ecas.ego_controller.params import MPCParams, VehicleParams
from ecas.ego_controller.reference import Reference
from ecas.ego_controller.types import EgoState, Obstacle
from ecas.tools.demo import demo_reference

VEH = VehicleParams()
MPC = MPCParams()
LIM = 1e-9  # tolerance on the input limits: the planner clips the solver's output to them


AVAILABLE = list(PLANNERS)  # every registered planner: one that fails to build fails its tests

# Straight two-lane road along +x: the ego's lane centre is the reference (e_y = 0), its right
# edge 2.5 m to the right, the adjacent (left) lane centred at e_y = 5 m, the left edge at 7.5 m.
TWO_LANES = Reference.from_curvature([(1500.0, 0.0, 0.0)], left_width=7.5, right_width=2.5)
LANE_BOUNDARY = 2.5  # m, between the ego's lane and the left one
CURVED = demo_reference()  # straight, clothoid, R = 750 m arc to the right; two 5 m lanes


def on_road(
    ref: Reference,
    s: float,
    e_y: float,
    v: float,
    dpsi: float = 0.0,
    oid: str = "",
    length: float = 4.5,
    width: float = 1.8,
) -> Obstacle:
    d = ref.sample(s)
    psi = float(d["psi"])
    return Obstacle(
        float(d["x"]) - e_y * math.sin(psi), float(d["y"]) + e_y * math.cos(psi), psi + dpsi, v, length, width, oid
    )


def ego_on(ref: Reference, s: float, e_y: float, v: float, dpsi: float = 0.0) -> EgoState:
    d = ref.sample(s)
    psi = float(d["psi"])
    return EgoState(float(d["x"]) - e_y * math.sin(psi), float(d["y"]) + e_y * math.cos(psi), psi + dpsi, v)


def e_y_of(ref: Reference, plan: Plan) -> np.ndarray:
    return np.array([ref.project(x, y).e_y for x, y in plan.states[:, :2]])


def assert_plan_within_limits(plan: Plan, planner, ego: EgoState | None = None) -> None:
    p = planner.p
    N = planner.horizon
    assert isinstance(plan.status, str)
    assert plan.u.shape == (N, 2)
    assert plan.states.shape == (N + 1, 4)
    assert np.all(np.isfinite(plan.u)) and np.all(np.isfinite(plan.states))
    assert np.all(np.abs(plan.u[:, 0]) <= p.max_steer_rad + LIM)
    assert np.all(plan.u[:, 1] >= p.min_ax_mps2 - LIM) and np.all(plan.u[:, 1] <= p.max_ax_mps2 + LIM)
    assert plan.fallback in (None, "shifted", "brake")
    assert (plan.fallback is None) == (plan.status == "solved")
    if ego is not None and ego.finite and plan.fallback != "shifted":
        np.testing.assert_array_equal(plan.states[0], [ego.x, ego.y, ego.vx, ego.psi])


# ---------------------------------------------------------------------------------- LQR oracle

WIDE = Reference.from_curvature([(2000.0, 0.0, 0.0)], left_width=50.0, right_width=50.0)
V_REF = 20.0


def finite_horizon_lqr_u0(mp: MPCParams, v0: float, xi0: np.ndarray) -> np.ndarray:
    """u_0 of the finite-horizon LQR of the planner's QP (mpc/qp.py) on a straight road along +x
    with no active constraint, by the backward Riccati recursion.

    Error state e = [x - x_r, y, v - v_ref, psi, 1]: the reference x_r advances at the predicted
    speed (the ego's v0 at the first call), the model at v, so x - x_r gains ts (v_ref - v0) per
    step (the constant fifth state carries it). Stage cost on e_1 .. e_{N-1}: diag(q_x, q_ey,
    q_v, q_epsi); inputs: diag(r_delta, r_ax) on u_0 .. u_{N-1} (rate weights zero); terminal at
    N: q_x on x and p_terminal_scale * the DARE weights (p_ey, p_ey_psi cross term, p_psi, p_v)."""
    N, ts = mp.horizon, mp.ts_s
    Ad, Bd = lti_discrete(v0, ts, VEH)
    pe, pep, pp, pv = (
        mp.p_terminal_scale * w
        for w in terminal_lqr_weights(v0, ts, mp.q_ey, mp.q_epsi, mp.q_v, mp.r_delta, mp.r_ax, VEH)
    )
    A = np.eye(5)
    A[:4, :4] = Ad
    A[0, 4] = ts * (V_REF - v0)
    B = np.zeros((5, 2))
    B[:4] = Bd
    Q = np.diag([mp.q_x, mp.q_ey, mp.q_v, mp.q_epsi, 0.0])
    R = np.diag([mp.r_delta, mp.r_ax])
    P = np.zeros((5, 5))
    P[0, 0], P[1, 1], P[2, 2], P[3, 3] = mp.q_x, pe, pv, pp
    P[1, 3] = P[3, 1] = pep
    K = None
    for _ in range(N):
        K = np.linalg.solve(R + B.T @ P @ B, B.T @ P @ A)
        P = Q + A.T @ P @ (A - B @ K)
    e0 = np.array([xi0[0], xi0[1], xi0[2] - V_REF, xi0[3], 1.0])
    return -K @ e0


ORACLE_CASES = [
    # (q_x, speed offset from v_ref, terminal scale): lateral only; with x and speed error and a
    # non-default terminal scale; braking towards v_ref
    (0.0, 0.0, 1.0),
    (0.3, -0.5, 2.0),
    (0.0, 1.0, 1.0),
]


def _oracle_plan(solver: str, q_x: float, dv: float, scale: float):
    mp = MPCParams(
        r_ddelta=0.0, r_dax=0.0, max_steer_rate_radps=10.0, q_x=q_x, p_terminal_scale=scale, slip_model="kinematic"
    )
    pl = make_planner("nominal", solver=solver, mpc=mp, v_ref_mps=V_REF)
    v0 = V_REF + dv  # a multiple of 0.5 m/s: the planner's terminal-weight cache key is exact
    plan = pl.plan(EgoState(100.0, 0.05, 0.001, v0), WIDE, [])
    return plan, finite_horizon_lqr_u0(mp, v0, np.array([0.0, 0.05, v0, 0.001]))


@pytest.mark.parametrize("q_x, dv, scale", ORACLE_CASES)
def test_first_input_equals_finite_horizon_lqr_piqp(q_x, dv, scale):
    """With no active constraint (road 50 m wide each side, no obstacle, small offset y = 0.05 m,
    psi = 0.001 rad, steering rate bound 10 rad/s, inputs far from their bounds) and the rate
    weights set to zero, the QP is an equality-constrained LQ problem: its first input is the
    finite-horizon LQR gain of the same cost. PIQP stops at 1e-6 residuals; an interior-point
    method converges superlinearly near the end, so the inputs agree to ~1e-8 here: tolerance
    1e-5 relative + 1e-8 absolute. A wrong cost term is far outside it: dropping the terminal
    cross term or changing the terminal scale moves delta_0 by > 1e-3 relative."""
    plan, u_lqr = _oracle_plan("piqp", q_x, dv, scale)
    assert plan.status == "solved"
    np.testing.assert_allclose(plan.u[0], u_lqr, rtol=1e-5, atol=1e-8)
    assert abs(plan.u[0, 0]) > 1e-3  # the lateral channel is exercised (not a trivial 0 == 0)


def test_lqr_oracle_is_sensitive_to_the_terminal_weights():
    """Guard for the oracle test's tolerance argument: halving the terminal scale changes the
    oracle's delta_0 by more than 1e-3 relative (100x the PIQP tolerance)."""
    u1 = finite_horizon_lqr_u0(MPCParams(p_terminal_scale=1.0), V_REF, np.array([0.0, 0.05, V_REF, 0.001]))
    u2 = finite_horizon_lqr_u0(MPCParams(p_terminal_scale=0.5), V_REF, np.array([0.0, 0.05, V_REF, 0.001]))
    assert abs(u1[0] - u2[0]) > 1e-3 * abs(u1[0])


def test_first_input_equals_finite_horizon_lqr_osqp():
    """The oracle test above on OSQP with its default settings (eps 1e-4), at the tolerance that
    eps promises: 1e-3 relative + 1e-5 absolute."""
    plan, u_lqr = _oracle_plan("osqp", 0.0, 0.0, 1.0)
    assert plan.status == "solved"
    np.testing.assert_allclose(plan.u[0], u_lqr, rtol=1e-3, atol=1e-5)


# ---------------------------------------------------------------------------------- solver agreement

S_EGO = 300.0  # on the demo road's R = 750 m arc


def three_obstacles(v: float) -> list[Obstacle]:
    """Stopped in the ego's lane 40 m ahead, moving in the adjacent lane 10 m ahead, and one
    falling back in the ego's lane 35 m behind (all three get rows)."""
    return [
        on_road(CURVED, S_EGO + 40.0, 0.0, 0.0, oid="stopped"),
        on_road(CURVED, S_EGO + 10.0, 5.0, 0.8 * v, oid="adjacent"),
        on_road(CURVED, S_EGO - 35.0, 0.0, 0.9 * v, oid="behind"),
    ]


def _first_inputs(v: float, osqp_settings: dict) -> tuple[np.ndarray, np.ndarray, Plan]:
    ego = ego_on(CURVED, S_EGO, 0.0, v)
    po = make_planner("nominal", solver="osqp", solver_settings=osqp_settings).plan(ego, CURVED, three_obstacles(v))
    pp = make_planner("nominal", solver="piqp").plan(ego, CURVED, three_obstacles(v))
    assert po.status == "solved" and pp.status == "solved"
    assert pp.active_obstacles == 3
    return po.u[0], pp.u[0], pp


@pytest.mark.parametrize("v", [12.0, 15.0, 18.0, 22.2])
def test_osqp_and_piqp_agree_on_the_first_input(v):
    """On the same problem (curved road, three obstacles) OSQP and PIQP give the same first input
    within 1e-3 rad and 1e-2 m/s^2 (far below what the steering and torque loops resolve), OSQP
    run at eps 1e-6 so that its stopping rule is tight (see the xfail test below for its default)."""
    uo, up, _ = _first_inputs(v, {"eps": 1e-6, "max_iter": 20000})
    assert abs(uo[0] - up[0]) <= 1e-3
    assert abs(uo[1] - up[1]) <= 1e-2


def test_osqp_default_settings_agree_with_piqp():
    """The agreement test with OSQP's default settings, at 12 and 22.2 m/s."""
    for v in (12.0, 22.2):
        uo, up, _ = _first_inputs(v, {})
        assert abs(uo[0] - up[0]) <= 1e-3
        assert abs(uo[1] - up[1]) <= 1e-2


# ---------------------------------------------------------------------------------- conformance


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("name", AVAILABLE)
def test_plan_contract(name, solver):
    """Every available planner on every solver: a solved plan with u (N, 2) and states (N+1, 4),
    finite, inputs within the planner's bounds (the planner clips to them: tolerance 1e-9),
    states[0] exactly the ego state; the status is a str. A second call from the predicted next
    state (warm-started from the shifted first plan) is solved too and within the same limits."""
    pl = make_planner(name, solver=solver)
    ego = ego_on(CURVED, 100.0, 0.3, 22.2, 0.01)
    obs = [on_road(CURVED, 180.0, 0.0, 0.0, oid="stopped"), on_road(CURVED, 95.0, 5.0, 18.0, oid="left")]
    plan = pl.plan(ego, CURVED, obs)
    assert plan.status == "solved", plan.status
    assert_plan_within_limits(plan, pl, ego)
    assert plan.ok and plan.fallback is None
    x, y, v, psi = (float(c) for c in plan.states[1])
    ego2 = EgoState(x, y, psi, v)
    obs2 = [Obstacle(*o.at(MPC.ts_s), o.psi, o.v, o.length, o.width, o.id) for o in obs]
    plan2 = pl.plan(ego2, CURVED, obs2)
    assert plan2.status == "solved", plan2.status
    assert_plan_within_limits(plan2, pl, ego2)


# ---------------------------------------------------------------------------------- any input

PLANNERS_BY_SOLVER = {s: make_planner("nominal", solver=s) for s in SOLVERS}

obstacle_st = st.builds(
    lambda ds, e_y, dpsi, v, length, width: (ds, e_y, dpsi, v, length, width),
    st.floats(-60.0, 120.0),
    st.floats(-8.0, 10.0),
    st.floats(-0.5, 0.5),
    st.floats(0.0, 40.0),
    st.floats(2.0, 15.0),
    st.floats(1.0, 3.0),
)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    solver=st.sampled_from(SOLVERS),
    s=st.floats(0.0, CURVED.length),
    e_y=st.floats(-30.0, 30.0),
    dpsi=st.floats(-math.pi, math.pi),
    v=st.floats(0.0, 40.0),
    obstacles=st.lists(obstacle_st, max_size=4),
    steps=st.integers(1, 3),
)
def test_outputs_finite_and_within_limits_for_any_finite_input(solver, s, e_y, dpsi, v, obstacles, steps):
    """For any finite ego (on or far off the road, any heading, 0..40 m/s) and up to four
    obstacles anywhere around it, every plan (a few consecutive steps, so warm starts and sticky
    decisions are exercised) is finite, within the input limits, and solved or a fallback.
    Limits within 1e-9: solved plans are clipped to them, fallbacks are built inside them."""
    pl = PLANNERS_BY_SOLVER[solver]
    pl.reset()
    ego = ego_on(CURVED, s, e_y, v, dpsi)
    obs = [
        on_road(CURVED, min(max(s + o[0], 0.0), CURVED.length), o[1], o[3], o[2], f"o{i}", o[4], o[5])
        for i, o in enumerate(obstacles)
    ]
    for _ in range(steps):
        plan = pl.plan(ego, CURVED, obs)
        assert_plan_within_limits(plan, pl, ego)
        x, y, vv, psi = (float(c) for c in plan.states[1])
        ego = EgoState(x, y, psi, vv)


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize(
    "bad",
    [dict(x=math.nan), dict(y=math.inf), dict(psi=math.nan), dict(vx=-math.inf)],
    ids=["x_nan", "y_inf", "psi_nan", "vx_-inf"],
)
@pytest.mark.parametrize("with_previous", [False, True], ids=["fresh", "after_plan"])
def test_non_finite_ego_gives_a_fallback_plan(solver, bad, with_previous):
    """A non-finite state estimate never raises: the plan is a fallback ("shifted" or "brake")
    with status "bad_state", finite, within the input limits (1e-9, as above); the planner
    recovers on the next finite state."""
    pl = make_planner("nominal", solver=solver)
    good = ego_on(CURVED, 100.0, 0.0, 22.2)
    if with_previous:
        assert pl.plan(good, CURVED, []).ok
    fields = dict(x=good.x, y=good.y, psi=good.psi, vx=good.vx)
    fields.update(bad)
    plan = pl.plan(EgoState(**fields), CURVED, [on_road(CURVED, 150.0, 0.0, 0.0, oid="a")])
    assert plan.status == "bad_state"
    assert plan.fallback in ("shifted", "brake")
    assert_plan_within_limits(plan, pl)
    assert pl.plan(good, CURVED, []).ok


# ---------------------------------------------------------------------------------- fallbacks


def test_solver_failure_without_previous_plan_brakes():
    """OSQP limited to 1 iteration, no backup solver, cannot converge: status "max_iter" (not solved), fallback
    "brake" (no previous plan): full planner deceleration on every step while moving, speeds
    decreasing, finite, within limits, and the brake plan stays near the lane (lane-keeping law:
    |e_y| < 0.5 m from a centred start over the 1.4 s horizon)."""
    pl = make_planner("nominal", solver="osqp", solver_settings={"max_iter": 1}, backup_solver=None)
    ego = ego_on(CURVED, 100.0, 0.0, 22.2)
    plan = pl.plan(ego, CURVED, [])
    assert plan.status == "max_iter"
    assert plan.fallback == "brake"
    assert_plan_within_limits(plan, pl, ego)
    assert np.all(plan.u[:, 1] < 0.0)
    assert plan.u[0, 1] == pytest.approx(max(MPC.min_ax_mps2, -0.9 * 9.81), abs=1e-12)
    assert np.all(np.diff(plan.states[:, 2]) < 0.0)
    assert np.max(np.abs(e_y_of(CURVED, plan))) < 0.5
    assert pl.counters["qp_failures"] == 1 and pl.counters["fallback_brake"] == 1


def test_solver_failure_after_a_solved_plan_shifts_then_brakes(monkeypatch):
    """After a solved plan, a failed QP gives the previous plan shifted by one step ("shifted",
    same inputs and states one step on, status the solver's word) while it is valid: younger than
    half the horizon (N // 2 = 7 steps) and starting within 1 m of the ego; then "brake".
    Exact equality: the shifted plan is a copy of the previous arrays."""
    pl = make_planner("nominal", solver="osqp")
    ego = ego_on(CURVED, 100.0, 0.0, 22.2)
    first = pl.plan(ego, CURVED, [])
    assert first.ok
    monkeypatch.setattr(pl.qp, "solve", lambda warm_z=None: QPResult("max_iter", None, 1, 0.0))
    N = pl.horizon
    for k in range(1, N // 2):
        x, y, v, psi = (float(c) for c in first.states[k])
        plan = pl.plan(EgoState(x, y, psi, v), CURVED, [])
        assert plan.status == "max_iter" and plan.fallback == "shifted"
        np.testing.assert_array_equal(plan.u, np.vstack([first.u[k:], np.repeat(first.u[-1:], k, axis=0)]))
        np.testing.assert_array_equal(plan.states[0], first.states[k])
        assert_plan_within_limits(plan, pl)
    x, y, v, psi = (float(c) for c in first.states[N // 2])
    plan = pl.plan(EgoState(x, y, psi, v), CURVED, [])
    assert plan.fallback == "brake" and plan.status == "max_iter"
    assert plan.u[0, 1] < 0.0
    assert_plan_within_limits(plan, pl)
    assert pl.counters["fallback_shifted"] == N // 2 - 1 and pl.counters["fallback_brake"] == 1


def test_shifted_fallback_needs_the_ego_near_the_previous_plan(monkeypatch):
    """A previous plan whose next state is > 1 m from the ego is not valid any more: brake."""
    pl = make_planner("nominal", solver="piqp")
    ego = ego_on(CURVED, 100.0, 0.0, 22.2)
    first = pl.plan(ego, CURVED, [])
    assert first.ok
    monkeypatch.setattr(pl.qp, "solve", lambda warm_z=None: QPResult("infeasible", None, 1, 0.0))
    x, y, v, psi = (float(c) for c in first.states[1])
    plan = pl.plan(EgoState(x, y + 1.5, psi, v), CURVED, [])
    assert plan.status == "infeasible" and plan.fallback == "brake"
    assert_plan_within_limits(plan, pl)


def test_exception_inside_a_step_becomes_a_fallback(monkeypatch):
    """Anything raised inside a step (here the QP update) becomes a fallback with an "error: ..."
    status naming the exception; the planner does not raise."""
    pl = make_planner("nominal", solver="osqp")

    def boom(*args, **kwargs):
        raise RuntimeError("injected")

    monkeypatch.setattr(pl.qp, "update", boom)
    plan = pl.plan(ego_on(CURVED, 100.0, 0.0, 22.2), CURVED, [])
    assert plan.status.startswith("error: RuntimeError: injected")
    assert plan.fallback == "brake"
    assert_plan_within_limits(plan, pl)


# ---------------------------------------------------------------------------------- obstacles in every lane


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize(
    "e_y0, dpsi0", [(0.0, 0.0), (1.0, 0.03), (1.8, 0.05)], ids=["centred", "drifting_left", "near_boundary"]
)
def test_adjacent_lane_obstacle_alongside_keeps_the_ego_in_its_lane(solver, e_y0, dpsi0):
    """A car in the left lane alongside the ego at the ego's speed, and a stopped car in the
    ego's lane 50 m ahead (so the planner would like to move left): the planned CG stays in the
    ego's own lane (e_y below the lane boundary at 2.5 m) over the whole horizon, also when the
    ego starts drifting towards the boundary, and the planned footprints keep the lateral margin
    from the neighbour's predicted footprints. The margin tolerance is the heading term the
    first step's inflation cannot know (it uses the predicted heading, 0 at a first call):
    reach * sin(max |planned heading|), plus 1e-3 m solver tolerance."""
    v = 20.0
    pl = make_planner("nominal", solver=solver)
    ego = ego_on(TWO_LANES, 100.0, e_y0, v, dpsi0)
    neighbour = on_road(TWO_LANES, 100.0, 5.0, v, oid="neighbour")
    plan = pl.plan(ego, TWO_LANES, [neighbour, on_road(TWO_LANES, 150.0, 0.0, 0.0, oid="stopped")])
    assert plan.ok
    e_y = e_y_of(TWO_LANES, plan)
    assert np.all(e_y < LANE_BOUNDARY)
    reach = max(VEH.cg_to_front_bumper_m, VEH.length_m - VEH.cg_to_front_bumper_m)
    tol = reach * math.sin(np.max(np.abs(plan.states[:, 3]))) + 1e-3
    offset = VEH.cg_to_front_bumper_m - 0.5 * VEH.length_m
    for k in range(1, pl.horizon + 1):
        x, y, _, psi = plan.states[k]
        ox, oy = neighbour.at(k * MPC.ts_s)
        gap = rect_gap(
            footprint(x, y, psi, VEH.length_m, VEH.width_m, offset),
            footprint(ox, oy, neighbour.psi, neighbour.length, neighbour.width),
        )
        assert gap >= MPC.lateral_margin_m - tol


@pytest.mark.parametrize("solver", SOLVERS)
def test_obstacle_in_the_ego_lane_makes_the_plan_move_left(solver):
    """A stopped car in the ego's lane 50 m ahead at 20 m/s, the left lane free: the plan steers
    left (delta_0 > 0) and the planned lateral offset grows monotonically to more than 1 m at the
    end of the horizon (it starts the lane change; 1 m is a third of the way to clearing it)."""
    pl = make_planner("nominal", solver=solver)
    plan = pl.plan(ego_on(TWO_LANES, 100.0, 0.0, 20.0), TWO_LANES, [on_road(TWO_LANES, 150.0, 0.0, 0.0, oid="a")])
    assert plan.ok
    e_y = e_y_of(TWO_LANES, plan)
    assert plan.u[0, 0] > 0.0
    assert np.all(np.diff(e_y) > 0.0)
    assert e_y[-1] > 1.0


@pytest.mark.parametrize("solver", SOLVERS)
def test_every_lane_blocked_gives_a_braking_plan(solver):
    """Three stopped cars 15 m ahead leave no gap for the ego (2.4 m needed, 0.6 m left between
    them and at the edges) at 20 m/s: no region is reachable, yet the planner returns a finite
    plan (solved with slack, or a fallback) braking hard on its first input (a_x <= half the
    braking bound, -4 m/s^2) and never raises."""
    pl = make_planner("nominal", solver=solver)
    obs = [on_road(TWO_LANES, 115.0 + 4.6, e_y, 0.0, oid=f"b{i}", width=2.0) for i, e_y in enumerate((0.0, 2.6, 5.2))]
    ego = ego_on(TWO_LANES, 100.0, 0.0, 20.0)
    for _ in range(3):
        plan = pl.plan(ego, TWO_LANES, obs)
        assert_plan_within_limits(plan, pl)
        assert plan.u[0, 1] <= 0.5 * MPC.min_ax_mps2
        x, y, v, psi = (float(c) for c in plan.states[1])
        ego = EgoState(x, y, psi, v)


def test_obstacle_halfplanes_of_a_batch_equal_those_of_each_obstacle_alone():
    """The planner builds the rows of all obstacles of a step at once ((J, N) arrays, grouped by
    passing mode); each obstacle's rows are bit for bit the ones it gets when built alone, for
    every mode (side, FCC/RCC, behind) and mixed batches."""
    blocked = [on_road(TWO_LANES, 140.0, e_y, 0.0, oid=f"b{i}", width=2.0) for i, e_y in enumerate((0.0, 2.6, 5.2))]
    scenes = [
        blocked
        + [
            on_road(TWO_LANES, 105.0, 5.0, 20.0, oid="c"),  # left lane alongside: laterally clear
            on_road(TWO_LANES, 128.0, 0.0, 15.0, oid="d"),
        ],  # the ego's lane, before the blocked line
        [
            on_road(TWO_LANES, 135.0, 0.0, 0.0, oid="a"),
            on_road(TWO_LANES, 105.0, 5.0, 20.0, oid="c"),
            on_road(TWO_LANES, 150.0, 5.0, 10.0, oid="f"),
        ],
    ]
    modes, batches = set(), 0
    for obs in scenes:
        pl = make_planner("nominal")
        calls = []
        orig = pl.obstacle_rows.halfplanes

        def spy(*args, calls=calls, orig=orig):
            calls.append(args)
            return orig(*args)

        pl.obstacle_rows.halfplanes = spy
        ego = ego_on(TWO_LANES, 100.0, 0.0, 20.0)
        for _ in range(3):
            plan = pl.plan(ego, TWO_LANES, obs)
            x, y, v, psi = (float(c) for c in plan.states[1])
            ego = EgoState(x, y, psi, v)
        for args in calls:
            hz, ref, sel, hp, active = args
            modes |= {c.decision.mode for c in sel}
            batches += len({c.decision.mode for c in sel}) > 1
            for c in sel:
                hp1, act1 = np.zeros_like(hp), np.zeros_like(active)
                orig(hz, ref, [c], hp1, act1)
                assert np.array_equal(hp1[:, c.row], hp[:, c.row])
                assert np.array_equal(act1[:, c.row], active[:, c.row])
    assert modes == {"side", "behind", "fcc"}
    assert batches > 0


@pytest.mark.parametrize("solver", SOLVERS)
def test_a_faster_car_cutting_in_inside_the_safety_radius_is_followed_not_passed(solver):
    """Passing-side rule 7: a car at 25 m/s cuts into the ego's lane 30 m ahead of the ego at 22 m/s (inside
    R ~ 50 m), a car closes in the left lane from behind. Over 1 s of replanning on the plans' own
    states the ego neither leaves its lane (|e_y| < 0.3 m: the lane-keeping noise of a straight road
    is ~0) nor brakes hard (a_x > -2 m/s^2: the gap is opening); the same cut-in car at 15 m/s (slower)
    still makes it react (brake below -2 m/s^2 or steer out by > 0.3 m): the rule is about speed."""
    for v_cut, expect_calm in ((25.0, True), (15.0, False)):
        pl = make_planner("nominal", solver=solver)
        ego = ego_on(TWO_LANES, 100.0, 0.0, 22.0)
        cut = on_road(TWO_LANES, 130.0, 0.0, v_cut, oid="cut")
        left = on_road(TWO_LANES, 83.0, 5.0, 27.0, oid="left")
        worst_ey, min_ax = 0.0, 0.0
        for k in range(10):
            dt = 0.1 * k
            obs = [
                Obstacle(cut.x + v_cut * dt, cut.y, cut.psi, v_cut, 4.5, 1.8, "cut"),
                Obstacle(left.x + 27.0 * dt, left.y, left.psi, 27.0, 4.5, 1.8, "left"),
            ]
            plan = pl.plan(ego, TWO_LANES, obs)
            assert_plan_within_limits(plan, pl)
            worst_ey = max(worst_ey, float(np.max(np.abs(e_y_of(TWO_LANES, plan)))))
            min_ax = min(min_ax, float(plan.u[0, 1]))
            x, y, v, psi = (float(c) for c in plan.states[1])
            ego = EgoState(x, y, psi, v)
        if expect_calm:
            assert worst_ey < 0.3 and min_ax > -2.0, (worst_ey, min_ax)
        else:
            assert worst_ey > 0.3 or min_ax < -2.0, (worst_ey, min_ax)


def test_closing_from_behind_rule_6():
    """constraints.closing_from_behind on hand-computed cases (ego 22 m/s, target 30 m ahead at 15 m/s,
    R 45 m: the pass window (30 + 45) / 7 = 10.7 s is capped at 4 s): a car 16.6 m behind at 27.3 m/s
    closes 5.3 m/s x 4 s + 0.5 s x 27.3 m/s = 34.9 m > its 12.1 m gap -> blocks; the same car 60 m
    behind does not (55.5 m > 34.9 m); a car at the ego's speed 20 m behind does not (15.5 > 11 m);
    one ahead of the ego never does."""
    from ecas.ego_controller.constraints import closing_from_behind

    def f(s_o, v_o):
        return closing_from_behind(s_o, v_o, 4.5, 100.0, 22.0, 4.5, 130.0, 15.0, 45.0, 0.5, 4.0, 1.4)

    assert f(100.0 - 16.6, 27.3)
    assert not f(100.0 - 60.0, 27.3)
    assert not f(100.0 - 20.0, 22.0)
    assert not f(105.0, 40.0)


def test_the_backup_solver_rescues_a_step_osqp_cannot_finish():
    """OSQP limited to 1 iteration behind which PIQP stands (the default): the step is "solved" by the
    backup, counted (1 call, 1 rescue, no QP failure), and its first input equals PIQP's own planner's
    to 1e-9 (the same QP, the same solver)."""
    pl = make_planner("nominal", solver="osqp", solver_settings={"max_iter": 1})
    ref_pl = make_planner("nominal", solver="piqp")
    ego = ego_on(CURVED, 100.0, 0.3, 22.2)
    obs = [on_road(CURVED, 150.0, 0.0, 0.0, oid="a")]
    plan, want = pl.plan(ego, CURVED, obs), ref_pl.plan(ego, CURVED, obs)
    assert plan.status == "solved" and plan.fallback is None
    assert pl.counters["qp_backup_solves"] == 1 and pl.counters["qp_backup_rescues"] == 1
    assert pl.counters["qp_failures"] == 0
    np.testing.assert_allclose(plan.u[0], want.u[0], rtol=0, atol=1e-9)
    with pytest.raises(ConfigError, match="backup_solver"):
        make_planner("nominal", solver="osqp", backup_solver="gurobi")
