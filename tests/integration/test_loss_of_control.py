"""Loss of control with torque vectoring off (bridge/loss_of_control.py, bridge/failures.py): the monitor
starts the minimal-risk manoeuvre with its cause and reason, records the event, brings the ego to a stop
within 15 m of the road, and the hazard lights and the MRM's cause reach the ECU over the bus.

On the analytic R = 750 m road (no SUMO: seconds): a planner that weaves (weaving -> braking in the lane)
and one that steers hard to the left (heading / side slip -> braking in a straight line). In SUMO, each in
its own process (the `ecas check` cases): the ice patch in a R = 250 m arc, the planner steering off on
the free road, and the robust planner's pass at mu = 0.4 that must stay within the road."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecas.bridge.can.channel import make_channel
from ecas.bridge.engine_records import TRACE_COLUMNS
from ecas.bridge.loop import CoSim
from ecas.bridge.stack import StackConfig, build_stack
from ecas.bridge.world import AnalyticWorld
from ecas.ego_controller.params import KMH
from ecas.tools.check.loss_of_control import (
    LOC_ROAD_DISTANCE_M,
    WEAVE_AMP_RAD,
    WEAVE_FROM_S,
    WEAVE_PERIOD_S,
    WeavingPlanner,
    case_loc,
    case_robust_low_friction,
    case_steer_off,
)
from ecas.tools.demo import demo_reference
from ecas.tools.sweep import call_forked

COL = {c: i for i, c in enumerate(TRACE_COLUMNS)}


class SteerLeft:
    """A planner whose steering is 0.08 rad to the left from 2 s on (a planner gone wrong)."""

    def __init__(self, planner):
        self._inner, self.calls = planner, 0

    def plan(self, ego, ref, obstacles, **kw):
        plan = self._inner.plan(ego, ref, obstacles, **kw)
        if self.calls * 0.1 >= 2.0:
            plan.u[:, 0] = 0.08
        self.calls += 1
        return plan

    def __getattr__(self, name):
        return getattr(self._inner, name)


def _analytic(wrap, duration_s=25.0, speed_kmh=80.0):
    ref = demo_reference()
    d = ref.sample(100.0)
    cfg = StackConfig(torque_vectoring=False)
    pl, tv, plant = build_stack(cfg, float(d["x"]), float(d["y"]), float(d["psi"]), speed_kmh * KMH)
    ch = make_channel("virtual", cfg.plant)
    sim = CoSim(AnalyticWorld(ref, []), ref, wrap(pl), tv, plant, cfg.vehicle, cfg.plant, channel=ch)
    res = sim.run(duration_s)
    return res.summary, res.trace


def _common(s, tr, cause):
    assert s["mrm"] and s["mrm_cause"] == cause, s["mrm_reason"]
    assert s["mrm_reason"].startswith(f"loss of control ({cause})")
    loc = s["loss_of_control"]
    assert loc["kind"] == cause and all(math.isfinite(loc[k]) for k in ("t_s", "s_m", "ey_m", "speed_kmh"))
    assert s["mrm_standstill_t_s"] is not None
    assert s["max_road_overshoot_m"] <= LOC_ROAD_DISTANCE_M
    assert s["can"]["mrm"]["cause"] == cause and s["can"]["mrm"]["hazard_first_cycle"] is not None
    assert s["can"]["mrm"]["hazard_cycles"] > 0
    nan_ok = [COL[c] for c in ("min_gap_m", "stop_m") if c in COL]  # NaN: no obstacle / no stop line
    assert np.all(np.isfinite(np.delete(tr, nan_ok, axis=1)))
    assert s["commands_nonfinite"] == 0
    t, vx = tr[:, COL["t"]], tr[:, COL["vx"]]
    assert np.all(np.abs(vx[t > s["mrm_standstill_t_s"] + 0.2]) < 0.1)  # held at standstill
    # the side slip's KPI is the peak while moving (a trace row per tick: exact), not the standstill's jitter
    moving = np.abs(vx) >= 1.0
    assert s["max_abs_beta_rad"] == np.max(np.abs(tr[moving, COL["beta"]]))


def test_weaving_planner_ends_in_an_mrm_in_the_lane():
    """0.02 rad, 5 s sine on the planner's steering from 3 s: four swings of >= 1 m within 4 s each are
    weaving, the MRM brakes in the lane (the lane-keeping law: back near the lane centre, |e_y| < 1 m at
    standstill), hazard lights on the bus."""
    s, tr = _analytic(lambda p: WeavingPlanner(p, WEAVE_AMP_RAD, WEAVE_PERIOD_S, WEAVE_FROM_S))
    _common(s, tr, "weaving")
    assert s["weaving_episodes"] == 1 and s["max_weaving_swings"] >= 4
    assert abs(tr[-1, COL["ey"]]) < 1.0
    stop_t = s["mrm_standstill_t_s"]
    assert stop_t > s["mrm_t_s"]


def test_planner_steering_off_the_road_ends_in_straight_line_braking():
    """0.08 rad to the left at 80 km/h from 2 s: the heading error or the side slip passes its bound (or
    the footprint leaves the road first); the MRM stops the car within 15 m of the road. Straight-line
    braking after heading / side slip: the yaw (0.3-0.6 rad/s when it starts) is stopped, the car turns
    less than 0.5 rad more from the MRM to standstill and does not spin (|beta| < 0.5 rad while it moves
    faster than 2 m/s; at standstill beta is the angle of centimetres per second)."""
    s, tr = _analytic(SteerLeft)
    assert s["mrm_cause"] in ("heading", "sideslip", "road_departure"), s["mrm_reason"]
    _common(s, tr, s["mrm_cause"])
    if s["mrm_cause"] != "road_departure":
        t, psi = tr[:, COL["t"]], tr[:, COL["psi"]]
        i0, i1 = np.searchsorted(t, s["mrm_t_s"]), np.searchsorted(t, s["mrm_standstill_t_s"])
        assert abs(psi[i1] - psi[i0]) < 0.5
        moving = np.hypot(tr[:, COL["vx"]], tr[:, COL["vy"]]) > 2.0
        assert np.max(np.abs(tr[moving, COL["beta"]])) < 0.5


@pytest.mark.slow
@pytest.mark.parametrize("case", ["ice_patch", "steer_off"])
def test_loss_of_control_cases_in_sumo(case, tmp_path):
    """The check cases loss_of_control.ice_patch and .steer_off (tools/check/loss_of_control.py, one SUMO
    run each over the virtual bus): the MRM with a loss-of-control cause, the event's time, place and
    speed, a stop within 15 m of the road, the hazard lights and the cause decoded by the ECU, a finite
    in-limit trace."""
    fn, args = (case_loc, (str(tmp_path), "ice_patch")) if case == "ice_patch" else (case_steer_off, (str(tmp_path),))
    res, why = call_forked(fn, args, 600.0)
    assert res is not None, why
    assert res["holds"], res["outcome"]


@pytest.mark.slow
def test_robust_low_friction_pass_returns_within_the_road(tmp_path):
    """robust_r500_mu04 (R = 500 m, mu = 0.4, 90 km/h, torque vectoring on): no collision, no road departure,
    no MRM (the case robust.low_friction)."""
    res, why = call_forked(case_robust_low_friction, (str(tmp_path),), 600.0)
    assert res is not None, why
    assert res["holds"], res["outcome"]
