"""Planner failures and the minimal-risk manoeuvre (bridge/failures.py, bridge/engine.py), on the analytic
R = 750 m road (no SUMO: fast). `ecas check` runs the same faults through `ecas run` in SUMO
(tests/integration/test_check.py); here the boundaries: K - 1 failures never start the MRM, K do; the MRM is latched;
it stops the ego in its lane on the curve and holds it; a non-finite plan never reaches the
actuators; the impact speed is the ego's speed at the first footprint overlap."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecas.bridge.engine_records import TRACE_COLUMNS
from ecas.bridge.failures import MRM_AFTER_FAILURES
from ecas.bridge.loop import CoSim
from ecas.bridge.stack import StackConfig, build_stack
from ecas.bridge.world import AnalyticObstacle, AnalyticWorld
from ecas.ego_controller.actuators import brake_dead_time_s
from ecas.ego_controller.mpc.base import Plan
from ecas.ego_controller.params import G_MPS2, KMH, PlantParams, VehicleParams
from ecas.tools.check.solver_faults import InjectedPlanner
from ecas.tools.demo import demo_reference

K = MRM_AFTER_FAILURES
COL = {c: i for i, c in enumerate(TRACE_COLUMNS)}


def _loop(obstacles=(), wrap=None, duration_s=6.0, speed_kmh=80.0, s0=100.0):
    """The closed loop on the analytic road (in the R = 750 m arc from s = 120 m); wrap(planner) -> planner."""
    ref = demo_reference()
    d = ref.sample(s0)
    cfg = StackConfig()
    pl, tv, plant = build_stack(cfg, float(d["x"]), float(d["y"]), float(d["psi"]), speed_kmh * KMH)
    pl = wrap(pl) if wrap else pl
    sim = CoSim(AnalyticWorld(ref, list(obstacles)), ref, pl, tv, plant, cfg.vehicle, cfg.plant)
    res = sim.run(duration_s)
    return res.summary, res.trace, pl


@pytest.mark.parametrize("count", [K - 1, K])
def test_mrm_starts_after_exactly_k_consecutive_failures(count):
    """count consecutive exceptions inside the solver call from period 10: K - 1 are bridged by the
    planner's fallback and the planner takes over again; K start the MRM at the K-th failed period."""
    s, tr, pl = _loop(wrap=lambda p: InjectedPlanner(p, "exception", first=10, count=count))
    assert s["planner_failures_by_kind"]["exception"] == pl.injected == count
    assert s["max_consecutive_planner_failures"] == count
    if count < K:
        assert not s["mrm"] and s["mrm_reason"] is None
        assert pl.calls == 60  # the planner kept planning every period
        assert tr[-1, COL["vx"]] > 15.0
    else:
        assert s["mrm"] and s["mrm_t_s"] == pytest.approx((10 + K - 1) * 0.1)
        assert f"{K} consecutive planner failures (exception x{K}" in s["mrm_reason"]
        # latched: the planner is never asked again, although its faults ended with the K-th call
        assert pl.calls == 10 + K and s["planner_status"]["mrm"] == 60 - (10 + K)


def test_mrm_stops_in_lane_on_the_curve_and_holds_the_ego():
    """OSQP max_iter = 1 from the start, no backup solver: every period fails, the MRM brakes from 80 km/h to
    a stop in the ego's lane of the R = 750 m arc at the road's limit, and holds it there."""
    from ecas.ego_controller.mpc.registry import make_planner

    def one_iteration(p):
        return InjectedPlanner(
            make_planner("nominal", solver="osqp", solver_settings={"max_iter": 1}, backup_solver=None), None
        )

    s, tr, pl = _loop(wrap=one_iteration, duration_s=6.0)
    assert s["mrm"] and s["planner_failures_by_kind"]["qp"] == K == pl.calls
    assert s["mrm_t_s"] == pytest.approx((K - 1) * 0.1)
    t, vx, ax, ey = tr[:, COL["t"]], tr[:, COL["vx"]], tr[:, COL["ax"]], tr[:, COL["ey"]]
    stop = s["mrm_standstill_t_s"]
    assert stop is not None and stop < 4.0  # 22 m/s at ~9 m/s^2 after ~1 s of the planner's fallback braking
    assert np.all(np.abs(vx[t > stop + 0.2]) < 0.1)  # held at standstill
    assert np.max(np.abs(ey)) < 0.3 and not s["road_departure"]  # in its lane, on the curve
    full = (t > s["mrm_t_s"] + 0.3) & (t < stop - 0.3)
    assert np.median(-ax[full]) > 8.0  # the road's braking limit (mu = 1), not a gentle stop
    assert s["impact_speed_kmh"] is None and not s["collision"]
    # min_gap_m: NaN with no obstacle in range; stop_m: NaN without a stop line
    assert np.all(np.isfinite(np.delete(tr, [COL["min_gap_m"], COL["stop_m"]], axis=1)))
    assert s["commands_nonfinite"] == 0


class NaNPlanner:
    """A planner that breaks its contract: a 'solved' plan full of NaN from period 5 on."""

    def __init__(self, inner):
        self.inner, self.calls = inner, 0

    def __getattr__(self, name):
        return getattr(self.inner, name)

    def plan(self, ego, ref, obstacles, stops=()):
        self.calls += 1
        p = self.inner.plan(ego, ref, obstacles, stops=stops)
        if self.calls > 5:
            return Plan("solved", np.full_like(p.u, math.nan), np.full_like(p.states, math.nan))
        return p


def test_a_nonfinite_plan_never_reaches_the_actuators():
    s, tr, pl = _loop(wrap=NaNPlanner, duration_s=3.0)
    assert s["planner_failures_by_kind"]["nonfinite_plan"] == K and s["mrm"]
    cols = [i for c, i in COL.items() if c not in ("min_gap_m", "v_cmd", "stop_m")]
    assert np.all(np.isfinite(tr[:, cols]))
    pp = PlantParams()
    assert np.max(np.abs(tr[:, COL["delta"]])) <= pp.max_steer_rad
    for w in ("T_fl", "T_fr", "T_rl", "T_rr"):
        assert np.all((tr[:, COL[w]] >= -pp.max_brake_torque_nm) & (tr[:, COL[w]] <= pp.max_drive_torque_nm))
    assert np.all(tr[tr[:, COL["t"]] > 0.6, COL["ax_cmd"]] < -8.0)  # braking from the first broken plan on


def test_every_lane_blocked_gives_emergency_braking_and_the_impact_speed():
    """Both lanes blocked by wide stopped vehicles 20 m ahead: every plan predicts a footprint overlap
    (the hard problem is infeasible), the engine brakes at the road's limit from the first period, the
    MRM follows after K; the impact speed is the ego's speed at the first overlap (from the trace)."""
    s_ego = 100.0
    obs = [
        AnalyticObstacle("right", s_ego + 25.0, 0.0, 0.0, width_m=4.5),
        AnalyticObstacle("left", s_ego + 25.0, 5.0, 0.0, width_m=4.5),
    ]
    s, tr, pl = _loop(obstacles=obs, s0=s_ego, duration_s=4.0)
    assert s["collision"] and s["mrm"]
    assert s["planner_failures_by_kind"]["collision_predicted"] == K == s["emergency_braking_periods"]
    t, vx = tr[:, COL["t"]], tr[:, COL["vx"]]
    i = int(np.argmax(np.nan_to_num(tr[:, COL["min_gap_m"]], nan=1.0) <= 0.0))
    assert s["impact_t_s"] == pytest.approx(t[i]) and s["impact_speed_kmh"] == pytest.approx(3.6 * vx[i])
    assert s["impact_obstacle_ahead"] is True
    moving = t < s["mrm_standstill_t_s"]
    assert moving[0] and np.all(tr[moving, COL["ax_cmd"]] < -9.0)  # -mu g from the very first tick to standstill
    # minimal: no more than 1 km/h above braking at the plant's sustained deceleration from t = 0 after the
    # brake actuator's own delay (its lag plus the ramp to the torque of a -mu g stop: the plant's
    # PlantParams, no delay of the engine's)
    a = float(np.median(-tr[: i + 1, COL["ax"]]))
    v0, d0 = tr[0, COL["vx"]], tr[0, COL["min_gap_m"]]
    veh = VehicleParams()
    delay = brake_dead_time_s(PlantParams(), veh.mass_kg * G_MPS2 * veh.wheel_radius_m / 4.0)  # per wheel, -1 g
    assert a > 8.5 and s["impact_speed_kmh"] <= 3.6 * math.sqrt(v0 * v0 - 2.0 * a * (d0 - v0 * delay)) + 1.0
    # the obstacles are always in range: even min_gap_m is finite (stop_m: NaN, no stop line here)
    assert np.all(np.isfinite(np.delete(tr, COL["stop_m"], axis=1)))


def test_k_1_engages_the_mrm_in_the_first_period():
    """mrm_after_failures = 1 with a planner that fails from the first call: the MRM from t = 0 (every
    attribute of the engine exists before the first tick, whatever the first period's mode)."""
    from ecas.ego_controller.mpc.registry import make_planner

    ref = demo_reference()
    d = ref.sample(100.0)
    cfg = StackConfig()
    _, tv, plant = build_stack(cfg, float(d["x"]), float(d["y"]), float(d["psi"]), 80.0 * KMH)
    pl = make_planner("nominal", solver_settings={"max_iter": 1}, backup_solver=None)
    sim = CoSim(AnalyticWorld(ref, []), ref, pl, tv, plant, cfg.vehicle, cfg.plant, mrm_after_failures=1)
    s = sim.run(1.0).summary
    assert s["mrm"] and s["mrm_t_s"] == 0.0 and s["planner_status"]["mrm"] == 9
