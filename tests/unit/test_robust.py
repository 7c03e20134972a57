"""Tube-based robust MPC planner (ego_controller/mpc/robust.py): the control law u = u_bar + K (xi -
xi_bar), the tightened half-planes, the reset rules, and Monte-Carlo closed loops in which the true state
stays inside xi_bar (+) Z: the LPV plant itself (random models in the polytope P) and the nominal model
with disturbances drawn from W."""

from __future__ import annotations

import numpy as np
import pytest

from ecas.ego_controller.mpc.input_bounds import input_bounds
from ecas.ego_controller.mpc.registry import make_planner
from ecas.ego_controller.mpc.robust import RobustMPC
from ecas.ego_controller.params import MPCParams, VehicleParams
from ecas.ego_controller.planner_params import RobustParams
from ecas.ego_controller.reference import Reference
from ecas.ego_controller.robust_sets import TubeKey, tube_sets
from ecas.ego_controller.types import EgoState, Obstacle

VEH = VehicleParams()
MPC = MPCParams()
RP = RobustParams()
TS = tube_sets(TubeKey(RP.v_nom_mps))
STRAIGHT = Reference.from_curvature([(4000.0, 0.0, 0.0)], left_width=7.5, right_width=2.5)


def test_robust_planner_is_selectable_and_rejects_unknown_options():
    pl = make_planner("robust", solver="piqp")
    assert isinstance(pl, RobustMPC) and pl.name == "robust" and pl.solver == "piqp"
    with pytest.raises(TypeError):
        RobustMPC(no_such_option=1)
    assert len(pl.sets) == len(pl.bands) >= 10  # every band computed at construction (offline)


def _closed_loop(plant: str, seed: int, steps: int = 80, e_y0: float = 1.0):
    """The robust planner on a straight road against a linear plant in the fixed frame (the local frame
    is then the fixed frame shifted along x): "lpv": xi+ = A xi + B u with (A, B) a random point of
    P = co{(A_j, B_j)} every step (label Pset); "w": xi+ = A_bar xi + B_bar u + w with w drawn from W
    (a vertex or a random convex combination of W's vertices). Returns the per-step records."""
    rng = np.random.default_rng(seed)
    pl = make_planner("robust")
    from ecas.ego_controller.robust_sets import lpv_models

    _, models, A_bar, B_bar = lpv_models(RP.v_nom_mps, MPC.ts_s, VEH, RP.speed_spread, RP.n_vertices)
    xi = np.array([100.0, e_y0, RP.v_nom_mps, 0.0])
    out = []
    for _ in range(steps):
        ego = EgoState(float(xi[0]), float(xi[1]), float(xi[3]), float(xi[2]))
        plan = pl.plan(ego, STRAIGHT, [])
        u = plan.u[0]
        if plant == "lpv":
            lam = rng.dirichlet(np.ones(len(models)))
            A = sum(l_ * m[0] for l_, m in zip(lam, models, strict=True))
            B = sum(l_ * m[1] for l_, m in zip(lam, models, strict=True))
            xi_next = A @ xi + B @ u
        else:
            if rng.random() < 0.3:
                w = TS.W[rng.integers(len(TS.W))]
            else:
                w = rng.dirichlet(np.ones(len(TS.W)) * 0.5) @ TS.W
            xi_next = A_bar @ xi + B_bar @ u + w
        out.append((xi.copy(), plan, xi_next - (A_bar @ xi + B_bar @ u)))
        xi = xi_next
    return pl, out


@pytest.mark.parametrize("plant", ["lpv", "w"])
def test_monte_carlo_true_state_stays_in_the_tube(plant):
    """10 runs x 80 steps each (8 s): every step's error e = xi - xi_bar (measured state minus the carried
    nominal state, Plan.info["tube_error"]) lies in Z, so the planner never resets its tube; the realised
    disturbance (the LPV mismatch (A - A_bar) xi + (B - B_bar) u, or the drawn w) lies in W; the true
    state stays in X (|e_psi| <= 0.15 rad, speed in the band) and the applied input in U. With the LPV
    plant the lateral error settles (|y| < 0.1 m at the end)."""
    from ecas.ego_controller.robust_sets import h_rep

    F, g = h_rep(TS.W @ TS.Z.basis)
    for seed in range(10):
        pl, out = _closed_loop(plant, seed)
        assert pl.counters["tube_resets"] == 0 and pl.counters["band_changes"] == 0
        assert pl.counters["qp_failures"] == 0
        for k, (xi, plan, w) in enumerate(out):
            assert plan.ok
            e = np.array(plan.info["tube_error"])
            assert TS.Z.contains(e, tol=1e-6), (seed, k, e)
            assert np.all(F @ (TS.Z.basis.T @ w) <= g + 1e-12) and np.all(np.abs(w[[0, 2]]) < 1e-9)  # w in W
            assert abs(xi[3]) <= RP.e_psi_max_rad and TS.x_lo[2] <= xi[2] <= TS.x_hi[2]
            assert np.all(plan.u[0] >= TS.u_lo - 1e-9) and np.all(plan.u[0] <= TS.u_hi + 1e-9)
        if plant == "lpv":
            assert abs(out[-1][0][1]) < 0.1


def test_control_law_is_nominal_input_plus_ancillary_feedback():
    """Label RMPC-controlaction: the applied input is u_bar_0 + K (xi - xi_bar) (no clipping active), and
    the planned states are the tube centre xi_bar_k + A_K^k e_0."""
    _, out = _closed_loop("w", 1, steps=20)
    for _, plan, _ in out[1:]:
        e = np.array(plan.info["tube_error"])
        np.testing.assert_allclose(plan.u[0], np.array(plan.info["u_bar_0"]) + TS.K @ e, atol=1e-12)


def test_half_planes_are_tightened_by_the_support_of_z():
    """The first plan's step-1 half-planes equal the nominal planner's (same front end) with b reduced by
    h_Z: for the collision rows h_Z(a) of the position part (|a_y| times Z's y extent: Z is symmetric and
    lives in the (y, psi) plane); for the two road rows the support of Z in (a, +-reach) on psi, the
    footprint's corners under Z's heading error (reach: the longer end of the car), which is more than the
    position part by at least reach x 20 % of Z's heading extent (the y-psi correlation of Z takes some
    of it back; 1e-9: float rounding). No obstacle in the ego's way (a stopped car and a slower car in the
    left lane): the same rows, no decision between candidate manoeuvres (which may differ between the planners)."""
    ego = EgoState(100.0, 0.0, 0.0, RP.v_nom_mps)
    obs = [Obstacle(160.0, 5.0, 0.0, 0.0, 4.5, 1.8, "stopped"), Obstacle(95.0, 5.0, 0.0, 18.0, 4.5, 1.8, "left")]
    nom_pl, rob_pl = make_planner("nominal"), make_planner("robust")
    nom = nom_pl.plan(ego, STRAIGHT, obs)
    rob = rob_pl.plan(ego, STRAIGHT, obs)
    reach = max(rob_pl._front, rob_pl._rear)
    assert len(nom.constraints) == len(rob.constraints) >= 3
    for i, (a, b) in enumerate(zip(nom.constraints, rob.constraints, strict=True)):
        assert (a.ax, a.ay) == pytest.approx((b.ax, b.ay), abs=1e-12)
        h_xy = float(TS.tighten(np.array([a.ax, a.ay, 0.0, 0.0])))
        assert h_xy == pytest.approx(abs(a.ay) * TS.z_hi[1], rel=1e-9)
        if i < 2:  # the road rows (left, right edge)
            h = max(float(TS.tighten(np.array([a.ax, a.ay, 0.0, c]))) for c in (reach, -reach))
            assert h > h_xy + 0.2 * reach * TS.z_hi[3]
        else:
            h = h_xy
        assert b.b == pytest.approx(a.b - h, abs=1e-9)


def test_input_bounds_are_tightened():
    """The nominal input is bounded by U_bar (|delta_bar| <= U's bound minus h_KZ at 80 km/h, mu = 1)."""
    pl = make_planner("robust")
    plan = pl.plan(EgoState(100.0, 2.0, 0.0, RP.v_nom_mps), STRAIGHT, [])
    d_step = min(input_bounds(RP.v_nom_mps, 1.0, pl.p, pl.vehicle).delta_max, TS.u_hi[0])
    assert plan.info["delta_bar_max"] == pytest.approx(d_step - TS.kz_hi[0])
    assert abs(plan.info["u_bar_0"][0]) <= plan.info["delta_bar_max"] + 1e-9


def test_reset_rules():
    """An error that has left Z (an ego moved by 1 m) is scaled back onto Z's boundary: the nominal start is
    xi - e / gauge_Z(e), the tube error on the boundary of Z and along the 1 m offset (so the ancillary
    feedback acts on it); the tube restarts from the measured state (e = 0) after a band change (speed
    outside the band's LPV range) and after a fallback."""
    pl = make_planner("robust")
    plan = pl.plan(EgoState(100.0, 0.5, 0.0, RP.v_nom_mps), STRAIGHT, [])
    x, y, v, psi = plan.states[1]
    plan = pl.plan(EgoState(float(x), float(y) + 1.0, float(psi), float(v)), STRAIGHT, [])
    e = np.array(plan.info["tube_error"])
    assert pl.counters["tube_resets"] == 1
    assert TS.Z.contains(e, tol=1e-9) and not TS.Z.contains(1.01 * e, tol=1e-9)  # on the boundary
    assert 0.0 < e[1] <= TS.z_hi[1] + 1e-9
    x, y, v, psi = plan.states[1]
    plan = pl.plan(EgoState(float(x), float(y), float(psi), 12.0), STRAIGHT, [])
    assert pl.counters["band_changes"] == 1 and plan.info["band_mps"] < 15.0
    assert np.allclose(plan.info["tube_error"], 0.0)
    pl.plan(EgoState(float("nan"), 0.0, 0.0, 12.0), STRAIGHT, [])  # a fallback
    assert pl._xbar_next is None


def test_band_is_kept_while_the_speed_is_in_its_range():
    """Hysteresis: the band of 80 km/h (LPV 17.8 .. 26.7 m/s) is kept at 18 and 26 m/s."""
    pl = make_planner("robust")
    for v in (22.2, 18.0, 26.0, 22.2):
        plan = pl.plan(EgoState(100.0, 0.0, 0.0, v), STRAIGHT, [])
        assert plan.info["band_mps"] == pytest.approx(RP.v_nom_mps)
    assert pl.counters["band_changes"] == 0
