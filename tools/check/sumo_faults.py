"""Cases `sumo.*`: the lead vanishes (removed, or teleported by SUMO) mid-manoeuvre, a vehicle appears
beside the ego, SUMO removes the ego, the simulation ends early: each detected within one step, handled,
reported (summary.json world_events, end_reason)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import NamedTuple

from .common import FAULTS, CaseResult, run_cli, run_failed, trace_problems


class SumoFault(NamedTuple):
    injected_event: str | None  # the event in the world's log that injects it (None: SUMO's own doing)
    detected_event: str  # the event that detects it
    end_reason: str  # the run's expected end_reason
    what: str  # one line for the report


SUMO_CASES = {  # scenario (sumo_nets/scenarios/faults/<name>.toml) -> the fault
    "lead_removed": SumoFault(
        "injected_remove", "vanished", "duration", "the stopped lead is removed mid-manoeuvre (10.5 s)"
    ),
    "lead_teleported": SumoFault(
        None, "teleported", "duration", "SUMO teleports the stopped lead (jam, --time-to-teleport 10)"
    ),
    "vehicle_appears_beside": SumoFault(
        "injected_insert", "appeared_nearby", "duration", "a car appears in the left lane beside the ego (9 s)"
    ),
    "ego_removed": SumoFault("injected_remove", "ego_removed", "ego_removed", "SUMO removes the ego (5 s)"),
    "simulation_ends_early": SumoFault(None, "world_ended", "world_ended", "SUMO's --end 6 before the 20 s duration"),
}
SUMO_DISMISS_GAP_M = 0.1  # m: a SUMO ego collision is dismissed only with at least this footprint gap


def sumo_contacts(s: dict) -> tuple[list[str], list[float]]:
    """SUMO's collisions with the ego and the footprint gap [m] to the other car over the run (the project's
    primary check; NaN when the car is unknown). SUMO's own check is per lane (no sublane model in these
    scenarios): it reports a collision when the ego, mid-swerve, is mapped onto a lane right behind or
    ahead of another car; such a report counts unless the footprints stayed SUMO_DISMISS_GAP_M apart over
    the whole run (the gaps are sampled at 100 Hz, the obstacles between SUMO steps at constant velocity:
    the margin covers that)."""
    gaps = s.get("min_gap_by_obstacle") or {}
    ego_sumo = [e["id"] for e in s["world_events"]["log"] if e["event"] == "sumo_collision_ego"]
    return ego_sumo, [gaps.get(next(v for v in e.split(" -> ") if v != "ego"), math.nan) for e in ego_sumo]


def case_sumo(out: str, scenario: str) -> CaseResult:
    inj_ev, det_ev, end_reason, _ = SUMO_CASES[scenario]
    o = Path(out)
    path = FAULTS / f"{scenario}.toml"
    rc, s, err = run_cli(path, o, "--can", "none")
    if rc != 0:
        return run_failed(rc, err)
    ev = s["world_events"]
    log = ev["log"]
    det = [e for e in log if e["event"] == det_ev]
    if inj_ev is not None:
        inj = [e for e in log if e["event"] == inj_ev]
    elif scenario == "lead_teleported":  # SUMO's own teleport (--time-to-teleport 10 on a stopped car)
        inj = [{"sumo_t_s": det[0]["sumo_t_s"]}] if det else [None]
    else:  # --end 6
        inj = [{"sumo_t_s": 6.0}]
    problems = []
    if len(det) != len(inj):
        problems.append(f"{len(inj)} injected, {len(det)} detected")
    delay = det[0]["sumo_t_s"] - inj[0]["sumo_t_s"] if det and inj and inj[0] else math.inf
    if not delay <= 0.1 + 1e-9:
        problems.append(f"detected {delay:.2f} s after the event (more than one 0.1 s step)")
    if s["end_reason"] != end_reason:
        problems.append(f"end_reason {s['end_reason']}, expected {end_reason}")
    ego_sumo, sumo_gaps = sumo_contacts(s)
    others = ev["counts"].get("sumo_collision_others", 0)
    if s["collision"] or s["road_departure"] or any(not g > SUMO_DISMISS_GAP_M for g in sumo_gaps):
        problems.append("collision or road departure")
    if others:
        problems.append(f"{others} SUMO collisions between other vehicles")
    problems += trace_problems(o)
    extra = {
        "lead_teleported": " (SUMO's own teleport of the stopped lead, --time-to-teleport 10)",
        "simulation_ends_early": " (SUMO --end 6 before the 20 s duration)",
    }.get(scenario, "")
    outcome = (
        f"{det_ev} detected at SUMO t = {det[0]['sumo_t_s']:.1f} s, {delay:.1f} s after the event{extra}; "
        f"end_reason {s['end_reason']}; no collision"
        + (
            f" (SUMO's per-lane check reported {len(ego_sumo)} with the ego at footprint gap "
            f">= {min(sumo_gaps):.2f} m: no contact)"
            if ego_sumo
            else ""
        )
        if det
        else ""
    )
    return {
        "injected": len(inj),
        "detected": len(det),
        "holds": not problems,
        "outcome": outcome if not problems else "; ".join(problems),
        "details": {
            "world_events": ev,
            "end_reason": s["end_reason"],
            "sim_time_s": s["sim_time_s"],
            "min_gap_m": s["min_gap_m"],
        },
    }
