"""The judgement of a planner period (bridge/failures.py), without a loop: each kind of failure, the
period's mode, the run of consecutive failures, the MRM latch after K, the handled lane hold."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecas.bridge.failures import FAILURE_LOG_MAX, FailureMonitor, PeriodMode
from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.mpc.base import Plan
from ecas.ego_controller.params import VehicleParams
from ecas.ego_controller.plant import Plant
from ecas.ego_controller.types import Obstacle
from ecas.tools.demo import demo_reference

REF = demo_reference()
TS = 0.1


def _ego(s0=100.0, v=22.0):
    d = REF.sample(s0)
    meas = Plant(x=float(d["x"]), y=float(d["y"]), psi=float(d["psi"]), vx=v).measure()
    return meas, REF.project(meas.X, meas.Y, meas.psi)


def _plan(status="solved", fallback=None, s0=100.0, v=22.0, e_y=0.0, n=14):
    """A plan along the lane (offset e_y) at constant speed v."""
    d = REF.sample(s0 + v * TS * np.arange(n + 1))
    x, y = d["x"] - e_y * np.sin(d["psi"]), d["y"] + e_y * np.cos(d["psi"])
    states = np.column_stack([x, y, np.full(n + 1, v), d["psi"]])
    return Plan(status, np.zeros((n, 2)), states, fallback)


def _ahead(ds, e_y=0.0, s0=100.0, v=0.0, width=1.8, oid="ob"):
    d = REF.sample(s0 + ds)
    return Obstacle(
        float(d["x"] - e_y * np.sin(d["psi"])),
        float(d["y"] + e_y * np.cos(d["psi"])),
        float(d["psi"]),
        v,
        4.5,
        width,
        oid,
    )


def test_a_clean_plan_is_followed_and_breaks_the_run_of_failures():
    fm = FailureMonitor(REF, VehicleParams(), TS)
    meas, pr = _ego()
    assert fm.judge(_plan("max_iter", "shifted"), 0.0, [], meas, pr).mode is PeriodMode.PLAN
    assert fm.streak == ["qp"] and fm.counts["qp"] == 1
    assert fm.judge(_plan(), 0.1, [], meas, pr).mode is PeriodMode.PLAN
    assert fm.streak == [] and fm.max_streak == 1 and fm.mrm is None


def test_kinds_and_the_latch_after_k():
    fm = FailureMonitor(REF, VehicleParams(), TS, mrm_after=3)
    meas, pr = _ego()
    bad = _plan()
    bad.u[0, 0] = math.nan
    modes = [
        fm.judge(p, 0.1 * k, [], meas, pr).mode
        for k, p in enumerate([_plan("bad_state", "brake"), _plan("error: RuntimeError: x", "shifted"), bad])
    ]
    assert modes == [PeriodMode.PLAN, PeriodMode.PLAN, PeriodMode.MRM]  # the 3rd failure latches
    assert fm.counts == {"qp": 0, "bad_state": 1, "exception": 1, "nonfinite_plan": 1, "collision_predicted": 0}
    assert fm.mrm is not None and fm.mrm.t_s == pytest.approx(0.2) and fm.mrm.standstill_t_s is None
    assert (
        fm.mrm.reason
        == "3 consecutive planner failures (bad_state x1, exception x1, nonfinite_plan x1; last status 'solved')"
    )
    assert [e["kind"] for e in fm.log] == ["bad_state", "exception", "nonfinite_plan"]


def test_a_non_finite_plan_gets_emergency_braking_for_that_period():
    fm = FailureMonitor(REF, VehicleParams(), TS)
    meas, pr = _ego()
    p = _plan()
    p.states[1, 0] = math.inf
    assert fm.judge(p, 0.0, [], meas, pr).mode is PeriodMode.EBRAKE and fm.streak == ["nonfinite_plan"]


def test_a_predicted_collision_holds_the_lane_brakes_or_keeps_the_plan():
    meas, pr = _ego()
    swerve = _plan(e_y=3.0)  # into the left lane
    # a car in the left lane: the lane-keeping alternative clears it -> lane hold, not counted towards the MRM
    fm = FailureMonitor(REF, VehicleParams(), TS)
    v = fm.judge(swerve, 0.0, [_ahead(15.0, e_y=3.0, oid="left")], meas, pr)
    assert v.mode is PeriodMode.LANE_HOLD and v.lane_hold_states is not None and fm.streak == []
    assert fm.counts["collision_predicted"] == 1 and fm.lane_hold_periods == 1 and fm.log[0]["lane_hold"] is True
    # both lanes blocked ahead: emergency braking, counted
    fm = FailureMonitor(REF, VehicleParams(), TS)
    obs = [_ahead(15.0, e_y=3.0, oid="left"), _ahead(15.0, oid="right")]
    assert fm.judge(swerve, 0.0, obs, meas, pr).mode is PeriodMode.EBRAKE
    assert fm.ebrake_periods == 1 and fm.streak == ["collision_predicted"] and fm.log[0]["obstacle"] == "left"
    # only a car from behind in the ego's lane: the plan is kept; its own overlap is ahead: counted
    fm = FailureMonitor(REF, VehicleParams(), TS)
    obs = [_ahead(15.0, e_y=3.0, oid="left"), _ahead(-8.0, v=40.0, oid="behind")]
    assert fm.judge(swerve, 0.0, obs, meas, pr).mode is PeriodMode.PLAN and fm.streak == ["collision_predicted"]


def test_the_log_is_bounded_and_k_is_validated():
    fm = FailureMonitor(REF, VehicleParams(), TS, mrm_after=10**6)
    meas, pr = _ego()
    for k in range(FAILURE_LOG_MAX + 5):
        fm.judge(_plan("infeasible", "shifted"), 0.1 * k, [], meas, pr)
    assert len(fm.log) == FAILURE_LOG_MAX and fm.counts["qp"] == FAILURE_LOG_MAX + 5
    for bad in (0, 1.5, True, "7"):
        with pytest.raises(ConfigError, match="mrm_after_failures"):
            FailureMonitor(REF, VehicleParams(), TS, mrm_after=bad)  # type: ignore[arg-type]


def test_a_car_beside_on_a_curve_is_predicted_along_its_lane():
    """A tight curve to the right (R = 150 m), the ego on its lane centre at 25 m/s with a plan along it, a
    car 3.5 m to its right (the inside) beside it at the same speed. Along its lane (the judgement's
    prediction) the car stays beside the ego: no collision predicted, the plan is followed. Extrapolated
    straight along its heading it drifts into the ego's lane ((25 x 1.4)^2 / (2 x 150) = 4.1 m outwards
    within the horizon): it would be."""
    from ecas.bridge.failures import first_collision
    from ecas.ego_controller.reference import Reference

    ref = Reference.from_curvature([(600.0, -1.0 / 150.0, -1.0 / 150.0)], left_width=5.25, right_width=5.25)
    v = 25.0
    d = ref.sample(100.0 + v * TS * np.arange(15))
    states = np.column_stack([d["x"], d["y"], np.full(15, v), d["psi"]])
    c = ref.sample(100.0)
    psi = float(c["psi"])
    beside = Obstacle(float(c["x"]) + 3.5 * math.sin(psi), float(c["y"]) - 3.5 * math.cos(psi), psi, v, 4.5, 1.8, "b")
    veh = VehicleParams()
    off = veh.cg_to_front_bumper_m - 0.5 * veh.length_m
    assert first_collision(states, [beside], veh, off, TS) is beside
    assert first_collision(states, [beside], veh, off, TS, ref) is None
    fm = FailureMonitor(ref, veh, TS)
    meas = Plant(x=float(c["x"]), y=float(c["y"]), psi=psi, vx=v).measure()
    verdict = fm.judge(Plan("solved", np.zeros((14, 2)), states), 0.0, [beside], meas, ref.project(c["x"], c["y"]))
    assert verdict.mode is PeriodMode.PLAN and fm.counts["collision_predicted"] == 0


def test_a_least_harm_pass_is_the_planners_decision():
    """A plan that swerves right into a stopped car ahead (its footprint overlaps it) and says it is the
    planner's least-harm pass with that car unavoidable: kept (PLAN), counted towards the MRM. The same plan
    without that word, or naming another car unavoidable, goes to EBRAKE (the lane ahead is blocked)."""
    meas, pr = _ego()
    car = _ahead(30.0, e_y=-1.0, oid="stopped")
    plan = _plan(e_y=-1.0)
    plan.info["decision"] = {"least_harm": True, "chosen": "right", "unavoidable": ["stopped"]}
    fm = FailureMonitor(REF, VehicleParams(), TS)
    assert fm.judge(plan, 0.0, [car], meas, pr).mode is PeriodMode.PLAN
    assert fm.counts["collision_predicted"] == 1 and fm.streak == ["collision_predicted"]
    for info in ({}, {"least_harm": True, "chosen": "right", "unavoidable": ["other"]}):
        plan.info["decision"] = info
        assert FailureMonitor(REF, VehicleParams(), TS).judge(plan, 0.0, [car], meas, pr).mode is PeriodMode.EBRAKE
