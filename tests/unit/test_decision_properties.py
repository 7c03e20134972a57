"""Properties of the planners' decisions among road users (hypothesis): random cars alongside, ahead and
behind in the neighbouring lanes plus a stopped car at a random distance in the ego's lane, on a straight
road of three 3.5 m lanes and on a curve, for every planner and both solvers. For every step:
  * the plan's footprint overlaps no road user other than the ones its decision names unavoidable (least
    harm), and none at all when it is not a least-harm plan;
  * towards the stopped car within its braking distance no input accelerates;
  * boxed in (both neighbouring lanes taken beside the ego, the stopped car within its braking distance),
    the first two inputs brake at >= 0.8 mu g.
The footprints are compared as the planner predicts the road users (constant speed along their lane), with a
tolerance of 0.05 m of overlap (the QP's solver tolerance, the robust planner's tube centre against its
nominal states)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ecas.ego_controller.kpi import footprint, rect_gap
from ecas.ego_controller.mpc.registry import PLANNERS, make_planner
from ecas.ego_controller.mpc.solvers import SOLVERS
from ecas.ego_controller.params import G_MPS2, MPCParams, VehicleParams
from ecas.ego_controller.reference import Reference
from ecas.ego_controller.types import EgoState, Obstacle

VEH = VehicleParams()
MPC = MPCParams()
LANE = 3.5
ROADS = {
    "straight": Reference.from_curvature([(1500.0, 0.0, 0.0)], left_width=1.5 * LANE, right_width=1.5 * LANE),
    "curve": Reference.from_curvature(
        [(60.0, 0.0, 0.0), (60.0, 0.0, 1.0 / 400.0), (900.0, 1.0 / 400.0, 1.0 / 400.0)],
        left_width=1.5 * LANE,
        right_width=1.5 * LANE,
    ),
}
OFFSET = VEH.cg_to_front_bumper_m - 0.5 * VEH.length_m
TOL_M = 0.05
S0 = 150.0  # m, the ego's arc length

other_car = st.tuples(
    st.sampled_from((-LANE, LANE)),  # lane
    st.floats(-30.0, 40.0),  # along the road from the ego [m]
    st.floats(-6.0, 6.0),  # speed relative to the ego's [m/s]
)
scene = st.fixed_dictionaries(
    {
        "road": st.sampled_from(tuple(ROADS)),
        "v": st.floats(8.0, 30.0),
        "gap": st.floats(6.0, 80.0),  # bumper gap to the stopped car [m]
        "others": st.lists(other_car, max_size=3),
        "boxed": st.booleans(),
    }
)


def _on(ref: Reference, s: float, e_y: float, v: float, oid: str) -> Obstacle:
    d = ref.sample(s)
    psi = float(d["psi"])
    return Obstacle(float(d["x"]) - e_y * math.sin(psi), float(d["y"]) + e_y * math.cos(psi), psi, v, 4.5, 1.8, oid)


def _overlapping(ref: Reference, states: np.ndarray, ob: Obstacle) -> bool:
    pr = ref.project(ob.x, ob.y, ob.psi)
    for k in range(1, states.shape[0]):
        d = ref.sample(pr.s + ob.v * k * MPC.ts_s)
        psi = float(d["psi"])
        ox, oy = float(d["x"]) - pr.e_y * math.sin(psi), float(d["y"]) + pr.e_y * math.cos(psi)
        x, y, _, h = states[k]
        fp = footprint(x, y, h, VEH.length_m, VEH.width_m, OFFSET)
        if rect_gap(fp, footprint(ox, oy, psi + pr.e_psi, ob.length, ob.width)) < -TOL_M:
            return True
    return False


def _check(name: str, solver: str, sc: dict) -> None:
    ref = ROADS[sc["road"]]
    v = sc["v"]
    obs = [_on(ref, S0 + VEH.cg_to_front_bumper_m + sc["gap"] + 2.25, 0.0, 0.0, "stopped")]
    for i, (lane, ds, dv) in enumerate(sc["others"]):
        obs.append(_on(ref, S0 + ds, lane, max(v + dv, 0.0), f"o{i}"))
    if sc["boxed"]:
        obs += [_on(ref, S0, LANE, v, "box_l"), _on(ref, S0, -LANE, v, "box_r")]
    d0 = ref.sample(S0)
    ego = EgoState(float(d0["x"]), float(d0["y"]), float(d0["psi"]), v)
    pl = make_planner(name, solver=solver)
    plan = pl.plan(ego, ref, obs)
    assert np.all(np.isfinite(plan.u)) and np.all(np.isfinite(plan.states))
    dec = plan.info.get("decision") or {}
    allowed = set(dec.get("unavoidable", [])) if dec.get("least_harm") else set()
    hit = {ob.id for ob in obs if _overlapping(ref, plan.states, ob)}
    assert hit <= allowed, (hit, dec)
    a_brake = -max(MPC.min_ax_mps2, -0.9 * G_MPS2)
    within = sc["gap"] <= v * v / (2.0 * a_brake)
    if within and plan.fallback is None:
        assert np.all(plan.u[:, 1] <= 1e-6), plan.u[:, 1]
    boxed = sc["boxed"] and within
    if boxed and plan.fallback is None:
        assert np.all(plan.u[:2, 1] <= -0.8 * G_MPS2 + 1e-6), (plan.u[:2, 1], dec)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(sc=scene)
def test_nominal_osqp_decisions_hold_the_invariants(sc):
    """The invariants of the module docstring for the nominal planner on OSQP (150 random scenes)."""
    _check("nominal", "osqp", sc)


@pytest.mark.slow
@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("name", list(PLANNERS))
def test_every_planner_and_solver_holds_the_invariants(name, solver):
    """The invariants for every planner and both solvers (60 random scenes each)."""

    @settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(sc=scene)
    def run(sc):
        _check(name, solver, sc)

    run()
