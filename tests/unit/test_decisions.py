"""Decisions among road users (ego_controller/mpc/candidates.py) through the planner API, on the cases they
were built for: a straight road of three 3.5 m lanes with the ego in the middle one (boxed in, a car alongside
on one side with the other lane free), and an ego stopped behind a stopped car that drives round it once the
lane is free; the per-obstacle slacks of the QP; the explanation in Plan.info."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecas.ego_controller.kpi import footprint, rect_gap
from ecas.ego_controller.mpc.base import Plan
from ecas.ego_controller.mpc.footprints import overlaps
from ecas.ego_controller.mpc.nominal import OSQP_MAX_ITER_WITH_BACKUP, STANDSTILL_STEER_MPS
from ecas.ego_controller.mpc.qp import TrackingQP
from ecas.ego_controller.mpc.registry import PLANNERS, make_planner
from ecas.ego_controller.mpc.solvers import SOLVERS
from ecas.ego_controller.params import G_MPS2, KMH, MPCParams, VehicleParams
from ecas.ego_controller.reference import Reference
from ecas.ego_controller.types import EgoState, Obstacle

VEH = VehicleParams()
MPC = MPCParams()
LANE = 3.5  # m
THREE = Reference.from_curvature([(1500.0, 0.0, 0.0)], left_width=1.5 * LANE, right_width=1.5 * LANE)
TWO = Reference.from_curvature([(1500.0, 0.0, 0.0)], left_width=7.5, right_width=2.5)  # two 5 m lanes
OFFSET = VEH.cg_to_front_bumper_m - 0.5 * VEH.length_m  # the ego's geometric centre ahead of its CG
# the planners' braking bound at mu = 1: max(MPCParams.min_ax_mps2, -0.9 mu g) = -8 m/s^2
A_BRAKE = max(MPC.min_ax_mps2, -0.9 * G_MPS2)


def on_road(ref: Reference, s: float, e_y: float, v: float, oid: str) -> Obstacle:
    d = ref.sample(s)
    psi = float(d["psi"])
    return Obstacle(float(d["x"]) - e_y * math.sin(psi), float(d["y"]) + e_y * math.cos(psi), psi, v, 4.5, 1.8, oid)


def ego_on(ref: Reference, s: float, e_y: float, v: float) -> EgoState:
    d = ref.sample(s)
    psi = float(d["psi"])
    return EgoState(float(d["x"]) - e_y * math.sin(psi), float(d["y"]) + e_y * math.cos(psi), psi, v)


def overlap_steps(ref: Reference, plan: Plan, ob: Obstacle, tol_m: float = 0.0) -> int:
    """Steps 1..N at which the plan's footprint and the obstacle's overlap by more than tol_m (the obstacle
    moving along its lane at constant speed, as the planner predicts it)."""
    pr = ref.project(ob.x, ob.y, ob.psi)
    n = 0
    for k in range(1, plan.states.shape[0]):
        d = ref.sample(pr.s + ob.v * k * MPC.ts_s)
        psi = float(d["psi"])
        ox, oy = float(d["x"]) - pr.e_y * math.sin(psi), float(d["y"]) + pr.e_y * math.cos(psi)
        x, y, _, h = plan.states[k]
        gap = rect_gap(
            footprint(x, y, h, VEH.length_m, VEH.width_m, OFFSET),
            footprint(ox, oy, psi + pr.e_psi, ob.length, ob.width),
        )
        n += gap < -tol_m
    return n


def stopped_ahead(s0: float, gap_m: float) -> float:
    """Arc length of the centre of a car whose rear is gap_m ahead of the ego's front bumper (ego CG at s0)."""
    return s0 + VEH.cg_to_front_bumper_m + gap_m + 2.25


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("name", list(PLANNERS))
@pytest.mark.parametrize("kmh", [60.0, 100.0])
def test_boxed_in_brakes_at_the_limit_and_touches_no_car_alongside(name, solver, kmh):
    """Boxed in: a stopped car 9 m ahead (bumper to bumper) cannot be avoided, cars alongside in both
    neighbouring lanes at the ego's speed. The decision is least harm ("behind" with pinned braking): a_x at
    the braking bound on the first two inputs (>= 0.8 mu g: -0.9 mu g capped at -8 m/s^2), never positive,
    and the plan's footprint overlaps neither car alongside at any step (tolerance 0.05 m: the robust
    planner's tube centre against the QP's own states)."""
    v = kmh * KMH
    pl = make_planner(name, solver=solver)
    obs = [on_road(THREE, 100.0, LANE, v, "left"), on_road(THREE, 100.0, -LANE, v, "right")]
    obs.append(on_road(THREE, stopped_ahead(100.0, 9.0), 0.0, 0.0, "stopped"))
    plan = pl.plan(ego_on(THREE, 100.0, 0.0, v), THREE, obs)
    d = plan.info["decision"]
    assert plan.ok and d["least_harm"] and d["chosen"] == "behind" and d["unavoidable"] == ["stopped"]
    assert np.all(plan.u[:2, 1] <= -0.8 * G_MPS2) and np.all(plan.u[:, 1] <= 1e-9)
    assert overlap_steps(THREE, plan, obs[0], 0.05) == 0 and overlap_steps(THREE, plan, obs[1], 0.05) == 0


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("kmh", [60.0, 80.0, 100.0])
def test_car_alongside_on_the_left_passes_on_the_right(solver, kmh):
    """A car alongside on the left at the ego's speed, the right lane free, a stopped car 25 m ahead: the
    left is rejected for the car alongside, and the plan never overlaps the car alongside. At 60 and 80 km/h
    it passes on the right (its e_y falls below -1 m by the end of the horizon) and overlaps neither car.
    At 100 km/h the stopped car is 0.9 s ahead: with the plant's steering lag and tyres in the prediction
    (the default) no pass clears it, so the plan is the least-harm braking in lane (rejected right:
    "collides"), which the boxed-in case checks in detail."""
    v = kmh * KMH
    pl = make_planner("nominal", solver=solver)
    left = on_road(THREE, 100.0, LANE, v, "left")
    stopped = on_road(THREE, stopped_ahead(100.0, 25.0), 0.0, 0.0, "stopped")
    plan = pl.plan(ego_on(THREE, 100.0, 0.0, v), THREE, [left, stopped])
    d = plan.info["decision"]
    assert d["rejected"]["left"] == "no_room_alongside" and d["blockers"]["left"] == "left"
    assert overlap_steps(THREE, plan, left) == 0
    if kmh < 100.0:
        assert d["chosen"] == "right"
        assert THREE.project(*plan.states[-1, :2]).e_y < -1.0
        assert overlap_steps(THREE, plan, stopped) == 0
    else:
        assert d["chosen"] == "behind" and d["least_harm"] and d["rejected"]["right"] == "collides"
        assert np.all(plan.u[:, 1] <= 1e-9)


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("kmh", [60.0, 100.0])
def test_car_alongside_on_the_right_and_a_stopped_car_9m_ahead_never_accelerates(solver, kmh):
    """A car alongside on the right, the left lane free, the stopped car 9 m ahead: no pass can get clear in
    9 m (rejected: cannot reach), so the plan brakes at the limit in lane (least harm): no input accelerates
    towards the car within its braking distance, the first two are at the braking bound, and the plan
    does not touch the car alongside."""
    v = kmh * KMH
    pl = make_planner("nominal", solver=solver)
    right = on_road(THREE, 100.0, -LANE, v, "right")
    stopped = on_road(THREE, stopped_ahead(100.0, 9.0), 0.0, 0.0, "stopped")
    plan = pl.plan(ego_on(THREE, 100.0, 0.0, v), THREE, [right, stopped])
    d = plan.info["decision"]
    assert d["least_harm"] and d["rejected"]["left"] == "cannot_reach"
    assert np.all(plan.u[:, 1] <= 1e-9) and np.all(plan.u[:2, 1] <= A_BRAKE + 1e-6)
    assert overlap_steps(THREE, plan, right) == 0


@pytest.mark.parametrize("name", list(PLANNERS))
def test_an_ego_stopped_behind_a_stopped_car_drives_round_it_once_the_lane_is_free(name):
    """The ego approaches a stopped car at 8 m/s with a car keeping pace beside it in the other lane, and
    replans on its own plans' states until it stands still ("behind" all the way once the car is in reach,
    where that planner's behind line stops it); speed reference 50 km/h. Once the car beside is gone it
    chooses to pass on the left: the first input accelerates, the plan steers left from the first step
    whose guessed speed gives steering authority (below nominal.STANDSTILL_STEER_MPS the wheels hold the
    lane-keeping angle) and ends left of the lane centre, and no QP of the step runs to OSQP's iteration cap
    (OSQP_MAX_ITER_WITH_BACKUP, with the backup solver behind it)."""
    pl = make_planner(name, v_ref_mps=50.0 * KMH)
    ego = ego_on(TWO, 100.0, 0.0, 8.0)
    stopped = on_road(TWO, stopped_ahead(100.0, 60.0), 0.0, 0.0, "stopped")
    for _ in range(150):
        pr = TWO.project(ego.x, ego.y)
        plan = pl.plan(ego, TWO, [stopped, on_road(TWO, pr.s, 5.0, ego.vx, "beside")])
        assert plan.info.get("decision", {}).get("chosen", "behind") == "behind"  # (none: not in reach yet)
        x, y, v, psi = (float(c) for c in plan.states[1])
        ego = EgoState(x, y, psi, v)
        if v < 0.05:
            break
    assert ego.vx < 0.05
    ego = EgoState(ego.x, ego.y, ego.psi, 0.0)
    for _ in range(3):
        plan = pl.plan(ego, TWO, [stopped])
    d = plan.info["decision"]
    assert d["chosen"] == "left", d
    assert plan.u[0, 1] > 0.0
    moving = plan.states[:-1, 2] >= STANDSTILL_STEER_MPS  # the speed each input is applied at
    assert moving.any() and np.all(plan.u[moving, 0] > 0.0), (plan.states[:, 2], plan.u[:, 0])
    assert TWO.project(*plan.states[-1, :2]).e_y > 0.0
    assert all(c["iterations"] < OSQP_MAX_ITER_WITH_BACKUP for c in d["candidates"].values()), d["candidates"]


def test_each_obstacle_pays_for_its_own_slack():
    """TrackingQP with two obstacle row slots at one step: slot 2 asks x <= -1 (unreachable from x = 0 with
    the input bounds at 0: violated by 1 m), slot 3 asks y <= 0.5 (met). The slack of slot 2 is 1 m, the
    slack of slot 3 stays 0 (with one slack shared by a step's obstacle rows, y could use slot 2's 1 m for
    free), and the road's slack stays 0. Tolerance 1e-4 m (PIQP's eps 1e-6 scaled by the 1e4 weight)."""
    N = 2
    qp = TrackingQP(N, 4, "piqp")
    Ad, Bd = np.eye(4), np.zeros((4, 2))
    hp = np.zeros((N, 4, 3))
    active = np.zeros((N, 4), dtype=bool)
    hp[:, 2] = (1.0, 0.0, -1.0)  # x <= -1
    hp[:, 3] = (0.0, 1.0, 0.5)  # y <= 0.5
    active[:, 2:] = True
    ref = np.zeros((N, 4))
    ref[:, 1] = 2.0  # the cost pulls y to 2 (beyond slot 3's row)
    qw = dict(q_ey=1.0, q_x=0.0, q_v=0.0, q_epsi=0.0, r_delta=1.0, r_ax=1.0, r_ddelta=0.0, r_dax=0.0, slack_weight=1e4)
    qp.update(
        Ad, Bd, np.zeros(4), ref, np.zeros(N), np.ones(N), hp, active, np.zeros((N, 2)), np.zeros((N, 2)),
        1.0, np.zeros(2), 10.0, qw,
    )  # fmt: skip
    res = qp.solve()
    assert res.status == "solved"
    _, xi, slack = qp.unpack(res.x)
    np.testing.assert_allclose(slack[:, 1], 1.0, atol=1e-4)
    np.testing.assert_allclose(slack[:, 2], 0.0, atol=1e-4)
    np.testing.assert_allclose(slack[:, 0], 0.0, atol=1e-4)
    assert np.all(xi[:, 1] <= 0.5 + 1e-4)


def test_the_footprint_overlaps_are_the_kpi_ones():
    """footprints.overlaps against kpi.rect_gap on a grid of relative poses (offsets -6 .. 6 m along, -3 .. 3
    m across, headings -0.6 .. 0.6 rad, a 4.5 x 1.8 m ego with its centre offset and a 12 x 2.5 m truck):
    the same verdict wherever rect_gap is not within 1e-9 m of zero (touching)."""
    xs, ys, hs = np.linspace(-8.0, 8.0, 17), np.linspace(-3.0, 3.0, 13), np.linspace(-0.6, 0.6, 5)
    n = 0
    for h_ego in hs:
        for h_ob in hs:
            ox, oy = np.meshgrid(xs, ys)
            got = overlaps(
                np.array([0.0]), np.array([0.0]), np.array([h_ego]), VEH.length_m, VEH.width_m, OFFSET,
                ox.reshape(-1, 1), oy.reshape(-1, 1), np.full((ox.size, 1), h_ob),
                np.full(ox.size, 12.0), np.full(ox.size, 2.5),
            )[:, 0]  # fmt: skip
            for i, (x, y) in enumerate(zip(ox.ravel(), oy.ravel(), strict=True)):
                gap = rect_gap(
                    footprint(0.0, 0.0, h_ego, VEH.length_m, VEH.width_m, OFFSET), footprint(x, y, h_ob, 12.0, 2.5)
                )
                if abs(gap) > 1e-9:
                    assert bool(got[i]) == (gap < 0.0), (x, y, h_ego, h_ob, gap)
                    n += 1
    assert n > 1000


def test_the_decision_is_explained():
    """Plan.info["decision"] names the obstacle, the chosen candidate and why, every solved candidate's
    status, cost and predicted contacts, and every rejected one's reason from candidates.REASONS."""
    from ecas.ego_controller.mpc.candidates import KINDS, REASONS

    pl = make_planner("nominal")
    v = 80.0 * KMH
    obs = [on_road(THREE, 100.0, LANE, v, "left"), on_road(THREE, stopped_ahead(100.0, 40.0), 0.0, 0.0, "stopped")]
    d = pl.plan(ego_on(THREE, 100.0, 0.0, v), THREE, obs).info["decision"]
    assert d["obstacle"] == "stopped" and d["chosen"] in KINDS and d["why"]
    assert set(d["candidates"]) | set(d["rejected"]) >= {"behind", "left", "right"}
    assert all(r in REASONS for r in d["rejected"].values())
    for c in d["candidates"].values():
        assert {"status", "cost", "collides", "pinned_braking", "iterations", "road_slack_m"} <= set(c)


@pytest.mark.parametrize("solver", SOLVERS)
def test_a_stop_line_in_the_last_row_slot_stays_in_every_candidate(solver):
    """One obstacle row slot (max_obstacles 1) taken by a stopped car 20 m ahead that needs a decision, and a
    stop line 30 m ahead of the ego's front (beyond the car) at 10 m/s, the other lane free: the stop line's
    row takes the last slot (road_targets.stop_rows), and no candidate's rows for the car may overwrite it:
    every solved candidate's QP holds the step's stop row unchanged (exact: the same numbers)."""
    from ecas.ego_controller.types import StopLine

    pl = make_planner("nominal", solver=solver, mpc=MPCParams(max_obstacles=1))
    s0 = 100.0
    stopped = on_road(TWO, stopped_ahead(s0, 20.0), 0.0, 0.0, "stopped")
    line = StopLine(s0 + VEH.cg_to_front_bumper_m + 30.0, "red")
    plan = pl.plan(ego_on(TWO, s0, 0.0, 10.0), TWO, [stopped], stops=[line])
    assert plan.status == "solved" and "decision" in plan.info and plan.active_obstacles == 1
    row = pl.stop_row0
    assert row == pl.rows_per_step - 1  # the last slot, where the car's row was
    st, done, _ = pl.decider._last
    assert len(done) >= 2
    for e in done:
        assert np.array_equal(e.qa["hp"][:, row], st.hp[:, row]) and e.qa["hp_active"][:, row].all(), e.m.kind
