"""Cases `loss_of_control.*`, `robust.*` and `collision_check.*`.

loss_of_control.*: scenarios with torque vectoring off in which the ego loses control; the monitor
(bridge/loss_of_control.py) must start the minimal-risk manoeuvre with the cause and reason in
summary.json, record the event (time, place, speed), bring the ego to a stop within LOC_ROAD_DISTANCE_M
of the road, with the hazard lights and the MRM's cause on the bus (the ECU side decodes the planner
status frame: summary can.mrm), and the command trace finite and within the actuator limits:
  ice_patch         a 60 m ice patch (mu 0.05) in a R = 250 m arc at 60 km/h
                    (sumo_nets/scenarios/loss_of_control/): physics no controller beats
  steer_off         a planner gone wrong: its steering is 0.08 rad to the left from 3 s on (injected
                    through the probes' wrap_planner), on the free R = 750 m road at 80 km/h
  weaving           a planner that weaves: its steering gets a 0.02 rad, 5 s sine from 3 s on (injected
                    likewise), on the same road
robust.low_friction: the robust planner's pass on R = 500 m at mu = 0.4 (shipped robust_r500_mu04):
  no collision, no road departure, no MRM (mpc/robust.py: the tube's reset rule).
collision_check.sumo_only: SUMO, without its sublane model, reports a collision with the ego that the
  footprint check does not see; summary.json must say so and suggest --lateral-resolution.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from ecas.bridge.probes import Probes
from ecas.sumo_nets import data_path

from .common import SCENARIOS, CaseResult, run_cli, run_failed, run_probed, trace_problems

LOC_ROAD_DISTANCE_M = 15.0  # m, the farthest the footprint may end up beyond the road edge
LOC_CAUSES = ("sideslip", "heading", "road_departure", "weaving")
WEAVE_AMP_RAD, WEAVE_PERIOD_S, WEAVE_FROM_S = 0.02, 5.0, 3.0
STEER_OFF_RAD, STEER_OFF_FROM_S = 0.08, 3.0  # the planner's steering bound, to the left

FREE_ROAD = f"""# the R = 750 m paper road without an obstacle, torque vectoring off
[sumo]
net = "{data_path("curve_r750.net.xml")}"
[ego]
route = ["e0", "e1", "e2", "e3", "e4", "e5", "e6", "e7"]
lane = 0
depart_pos = 60.0
speed_kmh = 80.0
[controller]
torque_vectoring = false
[run]
duration = 30.0
"""


class SteeringOffPlanner:
    """A planner whose steering is delta_rad from t0 on (a planner fault, injected after the planner)."""

    def __init__(self, planner: Any, delta_rad: float, t0_s: float):
        self._inner, self.delta, self.t0 = planner, delta_rad, t0_s
        self.calls = 0

    def plan(self, ego, ref, obstacles, **kw):
        plan = self._inner.plan(ego, ref, obstacles, **kw)
        if self.calls * self._inner.p.ts_s >= self.t0:
            plan.u[:, 0] = self.delta
        self.calls += 1
        return plan

    def __getattr__(self, name: str) -> Any:
        return getattr(self._inner, name)


class WeavingPlanner:
    """A planner whose steering weaves: amp sin(2 pi t / period) added to every plan's steering from t0 on
    (a planner fault, injected after the planner: the plan's states stay the planner's)."""

    def __init__(self, planner: Any, amp_rad: float, period_s: float, t0_s: float):
        self._inner, self.amp, self.period, self.t0 = planner, amp_rad, period_s, t0_s
        self.calls = 0

    def plan(self, ego, ref, obstacles, **kw):
        plan = self._inner.plan(ego, ref, obstacles, **kw)
        t = self.calls * self._inner.p.ts_s
        self.calls += 1
        if t >= self.t0:
            plan.u[:, 0] += self.amp * math.sin(2.0 * math.pi * (t - self.t0) / self.period)
        return plan

    def __getattr__(self, name: str) -> Any:
        return getattr(self._inner, name)


def _loc_result(rc: int, s: dict, err: str, out: Path, causes: tuple[str, ...]) -> CaseResult:
    if rc != 0:
        return run_failed(rc, err)
    loc = s.get("loss_of_control") or {}
    mrm_can = (s.get("can") or {}).get("mrm") or {}
    problems = []
    if not s.get("mrm") or s.get("mrm_cause") not in causes:
        problems.append(f"MRM {s.get('mrm')} with cause {s.get('mrm_cause')!r} (expected one of {', '.join(causes)})")
    if "loss of control" not in (s.get("mrm_reason") or ""):
        problems.append(f"mrm_reason {s.get('mrm_reason')!r}")
    if not all(k in loc for k in ("t_s", "s_m", "ey_m", "speed_kmh", "kind")):
        problems.append("the event's time, place and speed are not all in summary.loss_of_control")
    if s.get("mrm_standstill_t_s") is None:
        problems.append("the ego did not come to a stop")
    over = s.get("max_road_overshoot_m", math.inf)
    if not over <= LOC_ROAD_DISTANCE_M:
        problems.append(f"the footprint ended {over:.1f} m beyond the road edge (> {LOC_ROAD_DISTANCE_M:g} m)")
    if mrm_can.get("hazard_first_cycle") is None or mrm_can.get("cause") != s.get("mrm_cause"):
        problems.append(f"hazard lights / MRM cause on the bus: {mrm_can}")
    problems += trace_problems(out)
    return {
        "injected": "loss of control, torque vectoring off",
        "detected": f"{loc.get('kind')} at {loc.get('t_s', math.nan):.2f} s" if loc else None,
        "holds": not problems,
        "outcome": (
            f"MRM ({s['mrm_cause']}) at {s['mrm_t_s']:.2f} s, {loc.get('speed_kmh', math.nan):.0f} km/h, stop at "
            f"{s['mrm_standstill_t_s']:.2f} s, footprint at most {over:.1f} m off the road, hazard lights on the bus"
            if not problems
            else "; ".join(problems)
        ),
        "details": {
            "loss_of_control": loc,
            "counts": s.get("loss_of_control_counts"),
            "road_departures": s.get("road_departures"),
            "mrm_reason": s.get("mrm_reason"),
            "can_mrm": mrm_can,
            "collision": s.get("collision"),
        },
    }


def case_loc(out: str, scenario: str) -> CaseResult:
    o = Path(out)
    rc, s, err = run_cli(SCENARIOS / "loss_of_control" / f"{scenario}.toml", o, "--can", "virtual")
    return _loc_result(rc, s, err, o, LOC_CAUSES)


def case_weaving(out: str) -> CaseResult:
    o = Path(out)
    sc = o / "free_road.toml"
    sc.write_text(FREE_ROAD)
    probes = Probes(wrap_planner=lambda p: WeavingPlanner(p, WEAVE_AMP_RAD, WEAVE_PERIOD_S, WEAVE_FROM_S))
    rc, s, err = run_probed(sc, o / "run", probes, 30.0, can="virtual")
    res = _loc_result(rc, s, err, o / "run", ("weaving",))
    if res["holds"] and s.get("weaving_episodes", 0) < 1:
        res.update(holds=False, outcome=f"weaving_episodes {s.get('weaving_episodes')}")
    return res


def case_steer_off(out: str) -> CaseResult:
    o = Path(out)
    sc = o / "free_road.toml"
    sc.write_text(FREE_ROAD)
    probes = Probes(wrap_planner=lambda p: SteeringOffPlanner(p, STEER_OFF_RAD, STEER_OFF_FROM_S))
    rc, s, err = run_probed(sc, o / "run", probes, 30.0, can="virtual")
    return _loc_result(rc, s, err, o / "run", LOC_CAUSES)


def case_robust_low_friction(out: str) -> CaseResult:
    o = Path(out)
    rc, s, err = run_cli(SCENARIOS / "robust_r500_mu04.toml", o, "--can", "none")
    if rc != 0:
        return run_failed(rc, err)
    problems = [k for k in ("collision", "road_departure", "mrm") if s.get(k)]
    problems += trace_problems(o)
    return {
        "injected": "robust MPC, R = 500 m, mu = 0.4, a stopped car",
        "detected": f"footprint {s.get('max_road_overshoot_m', math.nan):.2f} m beyond the road edge at most",
        "holds": not problems,
        "outcome": (
            f"passed: min gap {s['min_gap_m']:.2f} m, max |e_y| {s['max_abs_ey_m']:.2f} m, no departure, no MRM"
            if not problems
            else "; ".join(problems)
        ),
        "details": {k: s.get(k) for k in ("min_gap_m", "max_abs_ey_m", "road_departures", "mrm_reason")},
    }


def case_sumo_only_collision(out: str) -> CaseResult:
    o = Path(out)
    rc, s, err = run_cli(SCENARIOS / "faults" / "sumo_lane_collision.toml", o, "--can", "none")
    if rc != 0:
        return run_failed(rc, err)
    note = s.get("collision_check_note") or ""
    holds = (
        s.get("sumo_collisions", 0) >= 1
        and s.get("sumo_collisions_unseen", 0) >= 1
        and not s.get("collision")
        and "--lateral-resolution" in note
    )
    return {
        "injected": "SUMO without its sublane model",
        "detected": f"{s.get('sumo_collisions_unseen')} of {s.get('sumo_collisions')} SUMO collisions unseen",
        "holds": holds,
        "outcome": note if holds else f"collision {s.get('collision')}, note {note!r}",
        "details": {k: s.get(k) for k in ("sumo_collisions", "sumo_collisions_unseen", "min_gap_by_obstacle")},
    }
