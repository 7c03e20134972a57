"""`ecas check --out DIR`: the hardening campaign (issue 7), counted, in DIR/reliability.md.

Every case injects a fault (or a bad input, or a standard manoeuvre), counts what it injected and
what the system detected, and says whether the case holds. Exit code 0 only when every case holds,
1 otherwise (the report says which and why), 2 for bad arguments.

  bad_input.*    each malformed scenario / network / sweep gives exit code 2 and one `error:` line
                 naming the file (and the key), no traceback
  solver.*       forced infeasibility (every lane blocked closer than the braking distance),
                 OSQP max_iter = 1, a NaN in the state estimate, an exception inside the solver call:
                 finite commands within the actuator limits, each failure counted in summary.json,
                 the minimal-risk manoeuvre (MRM) after K consecutive failures (bridge/cosim.py)
  sumo.*         the lead vanishes (removed / teleported by SUMO) mid-manoeuvre, a vehicle appears
                 beside the ego, SUMO removes the ego, the simulation ends early: detected within
                 one step, handled, reported (summary world_events, end_reason)
  can.*          drop, corrupt, delay, repeat, reorder, masquerade (wrong data ID), silence
                 (controller stall), one at a time: the ECU's counter for it equals the injected
                 count, nothing that failed a check reaches the plant, the safe state within 3 cycles
  limits         the command path, property-tested with hypothesis (10^4 examples)
  soak           dense looping traffic on long_loop (2 simulated minutes; --soak-minutes 30 for the
                 issue's full length): no exception, no collision caused by the ego, RSS growth < 10 %
                 from 1/6 of the run (minute 5 of 30) to its end
  determinism.*  the same inputs give the same outputs: two processes (with seeded CAN faults), the
                 local pool against Dask (when `distributed` is installed)
  manoeuvre.*    FMVSS 126 sine with dwell with torque vectoring (must pass) and without (reported);
                 ISO 3888-2 double lane change at 80 km/h with torque vectoring (must pass: no cone
                 touched) and without (reported), each with its series 40..80 km/h

Each case runs in its own forked process (libsumo allows one simulation per process), two at a
time; DIR/cases/<case>/ holds its runs, DIR/check.json every result.
"""

from __future__ import annotations

import argparse
import fnmatch
import hashlib
import json
import math
import os
import re
import shutil
import sys
import time
import traceback
from concurrent.futures import ThreadPoolExecutor
from contextlib import redirect_stderr, redirect_stdout
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ecas.ego_controller.errors import ConfigError
from ecas.sumo_nets import data_path

SCENARIOS = data_path("scenarios")
FAULTS = SCENARIOS / "faults"
DEFAULT = SCENARIOS / "paper_r750_stopped.toml"
SOAK = SCENARIOS / "soak_long_loop.toml"
SOAK_GROWTH_MAX = 0.10  # the issue: memory growth below 10 % between minute 5 and minute 30
SOAK_MIN_VEHICLES = 30
CAN_FAULTS = {  # one fault at a time; the window [1 s, duration - 1 s) keeps every injected fault detectable
    "drop": ("drop=0.02", ("frames_lost",)),
    "corrupt": ("corrupt=0.02", ("crc_errors",)),
    "delay": ("delay_ms=20,delay=0.02", ("late_frames", "counter_stale")),
    "repeat": ("repeat=0.02", ("counter_repeated",)),
    "reorder": ("reorder=0.02", ("counter_stale",)),
    "masquerade": ("masquerade=0.02", ("wrong_data_id",)),
    "silence": ("silence=0.005,silence_ms=50", ("safe_state_entries",)),
}


@dataclass
class Case:
    name: str
    group: str
    what: str  # one line for the report
    fn: str  # name of the function in this module that runs it (in a child process)
    kwargs: dict = field(default_factory=dict)
    timeout_s: float = 300.0
    daemon: bool = True  # False: the case starts processes of its own (Dask's nanny)


@dataclass
class Result:
    name: str
    group: str
    what: str
    injected: object
    detected: object
    holds: bool | None  # None: skipped (not counted)
    outcome: str
    details: dict
    wall_s: float


# ------------------------------------------------------------------------------ helpers (in the child)
def _cli(args: list[str]) -> tuple[int, str, str]:
    """`ecas ARGS` in this process: (exit code, stdout, stderr)."""
    import io

    from ecas.tools import cli

    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        rc = cli.main(list(args))
    return rc, out.getvalue(), err.getvalue()


def _run(scenario: Path, out: Path, *extra: str) -> tuple[int, dict, str]:
    """`ecas run SCENARIO --out OUT --no-plots ...`: (exit code, summary.json, stderr)."""
    rc, _, err = _cli(["run", str(scenario), "--out", str(out), "--no-plots", *extra])
    summary = json.loads((out / "summary.json").read_text()) if (out / "summary.json").exists() else {}
    return rc, summary, err


def _trace(out: Path) -> tuple[list[str], np.ndarray]:
    text = (out / "trace.csv").read_text().splitlines()
    cols = text[0].split(",")
    data = np.loadtxt(text[1:], delimiter=",", ndmin=2) if len(text) > 1 else np.zeros((0, len(cols)))
    return cols, data


def trace_problems(out: Path, gap_may_be_nan: bool = True) -> list[str]:
    """What is wrong with a run's trace: non-finite values (min_gap_m is NaN when no obstacle is in
    range, unless gap_may_be_nan is False), steering or wheel torques outside the actuator limits."""
    from ecas.ego_controller.params import PlantParams

    pp = PlantParams()
    cols, tr = _trace(out)
    bad = []
    for i, c in enumerate(cols):
        if c == "min_gap_m" and gap_may_be_nan:
            continue
        if not np.all(np.isfinite(tr[:, i])):
            bad.append(f"{c} non-finite in {int(np.sum(~np.isfinite(tr[:, i])))} rows")
    d = tr[:, cols.index("delta")]
    if np.any(np.abs(d) > pp.max_steer_rad + 1e-9):
        bad.append(f"|delta| {np.max(np.abs(d)):.3f} rad above {pp.max_steer_rad} rad")
    for w in ("T_fl", "T_fr", "T_rl", "T_rr"):
        t = tr[:, cols.index(w)]
        if np.any(t > pp.max_drive_torque_nm + 1e-6) or np.any(t < -pp.max_brake_torque_nm - 1e-6):
            bad.append(f"{w} outside [-{pp.max_brake_torque_nm:g}, {pp.max_drive_torque_nm:g}] N m")
    return bad


def _final_lane_offset(out: Path) -> float:
    cols, tr = _trace(out)
    return float(abs(tr[-1, cols.index("ey")])) if tr.shape[0] else math.nan


# ------------------------------------------------------------------------------ bad input
BASE_SCENARIO = """[sumo]
net = "curve_r750.net.xml"
[ego]
route = ["e0", "e1", "e2"]
lane = 0
depart_pos = 20.0
speed_kmh = 80.0
[run]
duration = 1.0
"""


def _bad_inputs(tmp: Path) -> list[tuple[str, Path, list[str], str]]:
    """(case, file named in the error, ecas arguments, text the error line must contain)."""
    net_src = data_path("curve_r750.net.xml").read_text()
    cases = []

    def scen(name: str, text: str, net: str | None = net_src, routes: dict | None = None) -> Path:
        d = tmp / name
        d.mkdir(parents=True, exist_ok=True)
        if net is not None:
            (d / "curve_r750.net.xml").write_text(net)
        for fname, content in (routes or {}).items():
            (d / fname).write_text(content)
        p = d / "s.toml"
        p.write_text(text)
        return p

    def add(name, text, expect, **kw):
        p = scen(name, text, **kw)
        cases.append(
            (name, p, ["run", str(p), "--out", str(tmp / name / "out"), "--no-plots", "--can", "none"], expect)
        )

    cases.append(("missing_scenario", tmp / "absent.toml", ["run", str(tmp / "absent.toml")], "file not found"))
    unreadable = scen("unreadable", BASE_SCENARIO)
    unreadable.chmod(0)
    if os.access(unreadable, os.R_OK):  # root reads anything: a directory in its place is unreadable for all
        unreadable.unlink()
        unreadable.mkdir()
    cases.append(("unreadable_scenario", unreadable, ["run", str(unreadable)], "cannot read"))
    add("toml_syntax", "[sumo\nnet = 1\n", "TOML syntax error")
    add("unknown_key", BASE_SCENARIO.replace("lane = 0", "lnae = 0"), 'ego.lnae: unknown key (did you mean "lane"?)')
    add(
        "wrong_type",
        BASE_SCENARIO.replace("speed_kmh = 80.0", 'speed_kmh = "fast"'),
        "ego.speed_kmh: expected a number",
    )
    add("out_of_range", BASE_SCENARIO + "[road]\nfriction = 2.0\n", "road.friction: 2.0 is out of range")
    add("net_missing", BASE_SCENARIO.replace("curve_r750.net.xml", "absent.net.xml"), "sumo.net: file")
    add("net_truncated", BASE_SCENARIO, "not a complete, well-formed XML", net=net_src[: len(net_src) // 2])
    add("net_not_xml", BASE_SCENARIO, "not a complete, well-formed XML", net="this is not xml\n")
    add("net_not_sumo", BASE_SCENARIO, "not a SUMO network", net="<routes></routes>\n")
    add("route_not_connected", BASE_SCENARIO.replace('["e0", "e1", "e2"]', '["e0", "e2"]'), "are not connected")
    add("lane_out_of_range", BASE_SCENARIO.replace("lane = 0", "lane = 5"), "ego.lane")
    add("obstacle_beyond_lane_end", BASE_SCENARIO + '[[obstacle]]\nedge = "e1"\npos = 500.0\n', "obstacle[0].pos")
    add(
        "route_file_missing",
        BASE_SCENARIO.replace('net = "curve_r750.net.xml"', 'net = "curve_r750.net.xml"\nroutes = "absent.rou.xml"'),
        "sumo.routes: file",
    )
    add(
        "route_file_empty",
        BASE_SCENARIO.replace('net = "curve_r750.net.xml"', 'net = "curve_r750.net.xml"\nroutes = "empty.rou.xml"'),
        "is empty",
        routes={"empty.rou.xml": ""},
    )
    add(
        "fault_key_out_of_range",
        BASE_SCENARIO.replace("speed_kmh = 80.0", "speed_kmh = 80.0\nremove_at_s = -1.0"),
        "ego.remove_at_s: -1.0 s is out of range",
    )
    sweep = tmp / "sweep" / "sweep.toml"
    sweep.parent.mkdir(parents=True, exist_ok=True)
    sweep.write_text(f'base = "{DEFAULT}"\n[axes]\n"ego.sped_kmh" = [60.0]\n')
    cases.append(
        (
            "malformed_sweep",
            sweep,
            ["sweep", str(sweep), "--out", str(tmp / "sweep" / "out")],
            'unknown key (did you mean "speed_kmh"?)',
        )
    )
    return cases


def case_bad_input(out: str) -> dict:
    tmp = Path(out)
    rows, ok = [], 0
    for name, path, args, expect in _bad_inputs(tmp):
        rc, _, err = _cli(args)
        lines = [ln for ln in err.splitlines() if ln.strip()]
        good = (
            rc == 2
            and len(lines) == 1
            and lines[0].startswith(f"error: {path}")
            and expect in lines[0]
            and "Traceback" not in err
        )
        ok += good
        rows.append({"case": name, "exit": rc, "error": lines[0] if lines else "", "holds": good})
    bad = [r["case"] for r in rows if not r["holds"]]
    return {
        "injected": len(rows),
        "detected": ok,
        "holds": not bad,
        "outcome": "exit 2 and one error line naming the file and key, each"
        if not bad
        else f"wrong answer for: {', '.join(bad)}",
        "details": {"cases": rows},
    }


# ------------------------------------------------------------------------------ solver failures
class InjectedPlanner:
    """A planner with faults injected in planner calls first .. first + count - 1: "nan_state" (the
    state estimate's x is NaN), "exception" (the QP solver's solve() raises), or none (the wrapped
    planner itself fails, e.g. built with OSQP max_iter = 1; every call counts as injected)."""

    def __init__(self, planner, kind: str | None, first: int = 0, count: int = 10**9):
        self._inner, self.kind, self.first, self.count = planner, kind, first, count
        self.calls = 0
        self.injected = 0

    def __getattr__(self, name):
        return getattr(self._inner, name)

    def plan(self, ego, ref, obstacles):
        from ecas.ego_controller.types import EgoState

        k = self.calls
        self.calls += 1
        if not self.first <= k < self.first + self.count:
            return self._inner.plan(ego, ref, obstacles)
        self.injected += 1
        if self.kind == "nan_state":
            return self._inner.plan(EgoState(math.nan, ego.y, ego.psi, ego.vx), ref, obstacles)
        if self.kind == "exception":
            solver = self._inner.qp.solver

            def fail(*_a, **_k):
                raise RuntimeError("injected fault inside the solver call")

            solver.solve = fail  # the instance attribute shadows the method for this call only
            try:
                return self._inner.plan(ego, ref, obstacles)
            finally:
                del solver.solve
        return self._inner.plan(ego, ref, obstacles)


def install_planner_fault(kind: str | None, first: int = 0, count: int = 10**9, max_iter: int | None = None) -> dict:
    """Make `ecas run` (ecas.tools.run.build_stack) build an InjectedPlanner; returns a dict that holds it
    after the run ("planner"). For the child process of one case only."""
    import ecas.tools.run as run_mod
    from ecas.ego_controller.mpc.base import make_planner

    orig = run_mod.build_stack
    holder: dict = {}

    def build(cfg, x, y, psi, v, probes=None):
        planner, tv, plant = orig(cfg, x, y, psi, v, probes)
        if max_iter is not None:
            planner = make_planner(
                cfg.planner,
                solver=cfg.solver,
                vehicle=cfg.vehicle,
                mpc=cfg.mpc,
                solver_settings={"max_iter": max_iter},
                backup_solver=None,
            )
        holder["planner"] = InjectedPlanner(planner, kind, first, count)
        return holder["planner"], tv, plant

    run_mod.build_stack = build
    return holder


KIND_OF = {"nan_state": "bad_state", "exception": "exception", None: "qp"}


def case_solver(
    out: str, kind: str | None, first: int, count: int, expect_mrm: bool, duration_s: float, max_iter: int | None = None
) -> dict:
    holder = install_planner_fault(kind, first, count, max_iter)
    o = Path(out)
    rc, s, err = _run(DEFAULT, o, "--can", "none", "--duration", str(duration_s))
    if rc != 0:
        return {
            "injected": None,
            "detected": None,
            "holds": False,
            "outcome": f"exit {rc}: {err.strip()}",
            "details": {},
        }
    injected = holder["planner"].injected
    by_kind = s["planner_failures_by_kind"]
    detected = by_kind[KIND_OF[kind]]
    problems = trace_problems(o)
    if detected != injected:
        problems.append(f"{injected} injected, {detected} counted as {KIND_OF[kind]}")
    if s["mrm"] != expect_mrm:
        problems.append(f"mrm {s['mrm']}, expected {expect_mrm}")
    if s["collision"] or s["road_departure"]:
        problems.append("collision or road departure")
    if s["commands_nonfinite"]:
        problems.append(f"{s['commands_nonfinite']} non-finite commands reached the command guard")
    ey_end = _final_lane_offset(o)
    if expect_mrm:
        if s["mrm_standstill_t_s"] is None:
            problems.append("the MRM did not reach standstill")
        if not ey_end < 0.5:
            problems.append(f"stopped {ey_end:.2f} m off the lane centre")
    stop = s["mrm_standstill_t_s"]
    outcome = (
        f"{detected} {KIND_OF[kind]} failures counted; "
        + (
            f"MRM at {s['mrm_t_s']:.1f} s, standstill at {stop if stop is None else round(stop, 2)} s, "
            f"{ey_end:.2f} m off the lane centre"
            if s["mrm"]
            else "no MRM, the planner recovered"
        )
        + "; trace finite, within the actuator limits"
    )
    return {
        "injected": injected,
        "detected": detected,
        "holds": not problems,
        "outcome": outcome if not problems else "; ".join(problems),
        "details": {
            k: s.get(k)
            for k in (
                "planner_failures",
                "planner_failures_by_kind",
                "max_consecutive_planner_failures",
                "mrm",
                "mrm_reason",
                "mrm_t_s",
                "mrm_standstill_t_s",
                "fallbacks",
                "fallback_brake",
                "commands_nonfinite",
                "commands_clipped",
                "end_reason",
            )
        },
    }


def case_infeasible(out: str) -> dict:
    """Every lane blocked closer than the braking distance (sumo_nets/scenarios/faults/all_lanes_blocked)."""
    o = Path(out)
    rc, s, err = _run(FAULTS / "all_lanes_blocked.toml", o, "--can", "none")
    if rc != 0:
        return {
            "injected": None,
            "detected": None,
            "holds": False,
            "outcome": f"exit {rc}: {err.strip()}",
            "details": {},
        }
    calls = sum(n for st, n in s["planner_status"].items() if st != "mrm")  # periods planned on the blocked road
    detected = s["planner_failures"]
    problems = trace_problems(o, gap_may_be_nan=False)
    cols, tr = _trace(o)
    v0 = float(tr[0, cols.index("vx")])
    d0 = float(tr[0, cols.index("min_gap_m")])
    imp = s["impact_speed_kmh"]
    t = tr[:, cols.index("t")]
    until = s["impact_t_s"] if imp is not None else float(t[-1])
    # the plant's sustained full-braking deceleration (median up to the impact: the tyres' limit at the
    # torque vectoring's friction-circle share), and that deceleration from t = 0 with no delay at all
    a_peak = float(np.median(-tr[(t <= until + 1e-9), cols.index("ax")]))
    floor_kmh = 3.6 * math.sqrt(max(v0 * v0 - 2.0 * a_peak * d0, 0.0))
    if detected != calls:
        problems.append(f"{calls} infeasible periods, {detected} counted")
    if not s["mrm"]:
        problems.append("no MRM")
    if imp is None:
        problems.append("no impact reported (the blocked road cannot be cleared)")
    elif imp > floor_kmh + 1.0:
        problems.append(f"impact at {imp:.1f} km/h, above full braking from the start ({floor_kmh:.1f} km/h)")
    if s["end_reason"] != "duration":
        problems.append(f"end_reason {s['end_reason']}")
    outcome = (
        f"exit 0; impact at {imp:.1f} km/h (full braking at {a_peak:.1f} m/s^2 from t = 0 gives "
        f"{floor_kmh:.1f}; from {3.6 * v0:.0f} km/h, {d0:.1f} m), emergency braking from the first period, "
        f"MRM at {s['mrm_t_s']:.1f} s; trace finite"
        if imp is not None and s["mrm"]
        else ""
    )
    return {
        "injected": calls,
        "detected": detected,
        "holds": not problems,
        "outcome": outcome if not problems else "; ".join(problems),
        "details": {
            k: s.get(k)
            for k in (
                "planner_failures_by_kind",
                "emergency_braking_periods",
                "mrm",
                "mrm_reason",
                "mrm_t_s",
                "mrm_standstill_t_s",
                "impact_speed_kmh",
                "impact_t_s",
                "collision",
                "sumo_collisions",
            )
        }
        | {"floor_kmh": floor_kmh, "a_peak_mps2": a_peak},
    }


# ------------------------------------------------------------------------------ SUMO faults
SUMO_CASES = {
    # scenario: (injected event in the log or None, the detection event, expected end_reason, what)
    "lead_removed": ("injected_remove", "vanished", "duration"),
    "lead_teleported": (None, "teleported", "duration"),
    "vehicle_appears_beside": ("injected_insert", "appeared_nearby", "duration"),
    "ego_removed": ("injected_remove", "ego_removed", "ego_removed"),
    "simulation_ends_early": (None, "world_ended", "world_ended"),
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


def case_sumo(out: str, scenario: str) -> dict:
    inj_ev, det_ev, end_reason = SUMO_CASES[scenario]
    o = Path(out)
    path = FAULTS / f"{scenario}.toml"
    rc, s, err = _run(path, o, "--can", "none")
    if rc != 0:
        return {
            "injected": None,
            "detected": None,
            "holds": False,
            "outcome": f"exit {rc}: {err.strip()}",
            "details": {},
        }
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


# ------------------------------------------------------------------------------ CAN faults
def install_can_probes() -> dict:
    """Record, in this (child) process, what the ECU accepted or rejected and what the plant got."""
    from ecas.bridge.can.ecu import TargetEcu
    from ecas.bridge.can.faults import FaultInjector
    from ecas.ego_controller.plant import Plant

    rec = {"produced": set(), "leaked": 0, "accepted_foreign": 0, "ecu_out": [], "plant_in": [], "rejected": 0}
    orig_process, orig_receive, orig_cycle = FaultInjector.process, TargetEcu.receive, TargetEcu.cycle
    orig_advance = Plant.advance

    def process(self, cycle, frames):
        rec["produced"].update((fid, bytes(d)) for fid, d in frames)
        return orig_process(self, cycle, frames)

    def receive(self, fid, data):
        before = self._fresh.get(fid)
        st = orig_receive(self, fid, data)
        if st is not None and not st.accepted:
            rec["rejected"] += 1
            if self._fresh.get(fid) is not before:  # a rejected frame's values reached the ECU's targets
                rec["leaked"] += 1
        elif st is not None and (fid, bytes(data)) not in rec["produced"]:
            rec["accepted_foreign"] += 1  # accepted, but not a frame the controller produced for this ID
        return st

    def cycle(self):
        out = orig_cycle(self)
        rec["ecu_out"].append((out.steer_rad, tuple(out.torques_nm)))
        return out

    def advance(self, duration_s, steer, torques, mu):
        rec["plant_in"].append((steer, tuple(torques)))
        return orig_advance(self, duration_s, steer, torques, mu)

    FaultInjector.process, TargetEcu.receive, TargetEcu.cycle, Plant.advance = process, receive, cycle, advance
    return rec


def case_can(out: str, fault: str, duration_s: float) -> dict:
    spec, counters = CAN_FAULTS[fault]
    rec = install_can_probes()
    o = Path(out)
    full = f"{spec},start_s=1.0,stop_s={duration_s - 1.0:g},seed=7"
    rc, s, err = _run(DEFAULT, o, "--can", "virtual", "--can-fault", full, "--duration", str(duration_s))
    if rc != 0:
        return {
            "injected": None,
            "detected": None,
            "holds": False,
            "outcome": f"exit {rc}: {err.strip()}",
            "details": {},
        }
    c = s["can"]
    flat = {**c, **{f"counter_{k}": v for k, v in c["counter"].items()}}
    names = {"frames_lost": "counter_lost", "counter_stale": "counter_stale", "counter_repeated": "counter_repeated"}
    detected = sum(int(flat[names.get(k, k)] or 0) for k in counters)
    injected = c["injected"][fault]
    problems = []
    if injected == 0:
        problems.append("nothing injected")
    if detected != injected:
        problems.append(f"{injected} injected, {detected} detected")
    if rec["leaked"] or rec["accepted_foreign"]:
        problems.append(
            f"{rec['leaked']} rejected frames reached the ECU's targets, {rec['accepted_foreign']} "
            f"foreign frames accepted"
        )
    if rec["plant_in"] != rec["ecu_out"]:
        problems.append("the plant got something else than the ECU's output")
    lat = c.get("safe_state_latency_cycles")
    if fault == "silence" and (not lat or any(x is None or x > 3 for x in lat)):
        problems.append(f"safe-state latency {lat} cycles (at most 3 required)")
    if not s["completed"] or s["collision"]:
        problems.append(f"run {s['end_reason']}, collision {s['collision']}")
    problems += trace_problems(o)
    outcome = f"{' + '.join(counters)} = {detected}; {rec['rejected']} frames rejected, none reached the plant" + (
        f"; safe state {max(lat)} cycles after each stall" if fault == "silence" and lat else ""
    )
    return {
        "injected": injected,
        "detected": detected,
        "holds": not problems,
        "outcome": outcome if not problems else "; ".join(problems),
        "details": {
            "spec": full,
            "can": {
                k: c.get(k)
                for k in (
                    "frames_sent",
                    "frames_received",
                    "crc_errors",
                    "wrong_data_id",
                    "counter",
                    "late_frames",
                    "timeouts",
                    "safe_state_entries",
                    "rejected_commands",
                    "safe_state_latency_cycles",
                    "injected",
                )
            },
        },
    }


# ------------------------------------------------------------------------------ limits
def command_path(outputs):
    """The 10 ms command path of a CAN run (bridge/cosim.py, bridge/can/), for the limits property:
    planner outputs ((delta, a_x, v*), raw torques or None) -> torque vectoring -> CommandGuard ->
    CommandSender -> the bytes on the bus, decoded by cantools from the shipped DBC -> TargetEcu.
    Returns (decoded frames per cycle, ECU outputs per cycle)."""
    from ecas.bridge.can.channel import CommandSender
    from ecas.bridge.can.codec import default_codec
    from ecas.bridge.can.e2e import e2e_crc
    from ecas.bridge.can.ecu import TargetEcu
    from ecas.bridge.guard import CommandGuard

    L = _limits_setup()
    guard, sender, ecu = CommandGuard(L["plant"]), CommandSender(default_codec(), limits=L["ecu"]), TargetEcu(L["ecu"])
    frames, applied = [], []
    for (delta, ax, v_cmd), torques in outputs:
        cmd = L["tv"].step(delta, v_cmd, ax, L["meas"], (1.0, 1.0, 1.0, 1.0))
        steer, tq = guard(delta, torques if torques is not None else cmd.torques_nm)
        cycle = []
        for fid, data in sender.command_frames(steer, tq):
            if len(data) != 8 or data[0] != e2e_crc(fid, data):
                raise AssertionError(f"frame {fid:#x} is not E2E-protected: {bytes(data).hex()}")
            cycle.append(L["db"].get_message_by_frame_id(fid).decode(bytes(data), decode_choices=False))
            ecu.receive(fid, data)
        frames.append(cycle)
        applied.append(ecu.cycle())
    return frames, applied


_LIMITS: dict = {}


def _limits_setup() -> dict:
    if not _LIMITS:
        import cantools

        from ecas.bridge.can.codec import DBC_PATH
        from ecas.bridge.can.ecu import EcuParams
        from ecas.ego_controller.params import PlantParams, TVParams, TyreParams, VehicleParams
        from ecas.ego_controller.plant import Plant
        from ecas.ego_controller.torque_vectoring import TorqueVectoring

        plant = PlantParams()
        db = cantools.database.load_file(str(DBC_PATH))
        _LIMITS.update(
            plant=plant,
            ecu=EcuParams.from_plant(plant),
            db=db,
            ranges={s.name: (s.minimum, s.maximum) for m in db.messages for s in m.signals},
            tv=TorqueVectoring(VehicleParams(), TyreParams(), TVParams(), plant),
            meas=Plant(VehicleParams(), TyreParams(), plant, vx=22.0).measure(),
        )
    return _LIMITS


def limit_violations(frames, applied) -> list[str]:
    """Every way the frames and ECU outputs of command_path break the limits (empty: none)."""
    from ecas.bridge.can import messages as M
    from ecas.bridge.can.channel import CYCLE_S

    L = _limits_setup()
    pp, ranges = L["plant"], L["ranges"]
    step = pp.max_steer_rate_radps * CYCLE_S
    bad = []
    prev = 0.0  # the sender starts at 0 rad
    for (steer, torque), out in zip(frames, applied, strict=True):
        for sig in (steer, torque):
            for name, value in sig.items():
                lo, hi = ranges[name]
                if not (math.isfinite(value) and lo <= value <= hi):
                    bad.append(f"{name} = {value} outside the DBC's [{lo}, {hi}]")
        a = steer["SteerCmd_Angle"]
        if abs(a) > pp.max_steer_rad + 1e-12:
            bad.append(f"steering {a} rad beyond +-{pp.max_steer_rad}")
        if abs(a - prev) > step + 1e-12:
            bad.append(f"steering step {a - prev:.6f} rad in 10 ms beyond the rate limit ({step} rad)")
        if abs(steer["SteerCmd_Rate"]) > pp.max_steer_rate_radps + 1e-3:
            bad.append(f"SteerCmd_Rate {steer['SteerCmd_Rate']} beyond {pp.max_steer_rate_radps}")
        prev = a
        for w in M.WHEELS:
            t = torque[f"TorqueCmd_{w}"]
            if not -pp.max_brake_torque_nm <= t <= pp.max_drive_torque_nm:
                bad.append(f"TorqueCmd_{w} = {t} N m beyond the wheel's limits")
        if abs(out.steer_rad) > pp.max_steer_rad + 1e-12 or not all(
            math.isfinite(t) and -pp.max_brake_torque_nm <= t <= pp.max_drive_torque_nm for t in out.torques_nm
        ):
            bad.append(f"ECU output {out.steer_rad}, {out.torques_nm} beyond the actuator limits")
    return bad


def limits_strategy():
    """Sequences of 1..3 planner outputs, each float anything (hypothesis floats(): NaN, +-inf, huge, subnormal,
    boundaries, ordinary), with raw wheel torques or the torque vectoring's own."""
    from hypothesis import strategies as st

    wild = st.floats()
    return st.lists(
        st.tuples(st.tuples(wild, wild, wild), st.one_of(st.none(), st.tuples(wild, wild, wild, wild))),
        min_size=1,
        max_size=3,
    )


def case_limits(out: str, examples: int) -> dict:
    try:
        from hypothesis import HealthCheck, given, settings
    except ImportError:
        return {
            "injected": None,
            "detected": None,
            "holds": None,
            "outcome": "skipped: needs hypothesis (pip install '.[test]')",
            "details": {},
        }

    seen = {"examples": 0, "frames": 0, "violations": []}

    @settings(
        max_examples=examples,
        deadline=None,
        derandomize=True,
        database=None,
        suppress_health_check=[HealthCheck.too_slow],
    )
    @given(limits_strategy())
    def prop(outputs):
        frames, applied = command_path(outputs)
        seen["examples"] += 1
        seen["frames"] += 2 * len(frames)
        bad = limit_violations(frames, applied)
        if bad and len(seen["violations"]) < 5:
            seen["violations"].append({"outputs": repr(outputs), "violations": bad[:3]})
        assert not bad, bad

    try:
        prop()
        err = ""
    except AssertionError as exc:
        err = str(exc)[:300]
    ok = not err and seen["examples"] >= examples
    return {
        "injected": seen["examples"],
        "detected": len(seen["violations"]),
        "holds": ok,
        "outcome": (
            f"{seen['examples']} examples ({seen['frames']} command frames): none beyond the DBC ranges, "
            f"the steering rate or the wheel torque limits"
            if ok
            else f"violation: {err}"
        ),
        "details": seen,
    }


# ------------------------------------------------------------------------------ soak
def rss_mb() -> float:
    with open("/proc/self/status") as fh:
        for line in fh:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def run_soak(minutes: float, out: Path, scenario: Path = SOAK) -> dict:
    """The soak scenario for `minutes` simulated minutes, with the trace and the obstacle paths decimated
    to 10 Hz and the RSS sampled every simulated minute (and at 1/6 of the run: minute 5 of 30)."""
    from ecas.bridge.loop import CoSim
    from ecas.bridge.stack import StackConfig, build_stack
    from ecas.bridge.sumo import SumoWorld
    from ecas.bridge.world import SumoAdapter
    from ecas.ego_controller.params import KMH
    from ecas.ego_controller.reference import Reference
    from ecas.tools.output import write_run
    from ecas.tools.scenario import load_scenario

    duration = 60.0 * minutes
    sc = load_scenario(scenario, {"run.duration": duration})
    cfg = StackConfig(planner=sc.planner, solver=sc.solver, torque_vectoring=sc.torque_vectoring, mpc=sc.mpc_params())
    v = cfg.vehicle
    t_ref = duration / 6.0
    samples: list[tuple[float, float]] = []
    seen: set[str] = set()
    sw = SumoWorld(sc.net, sc.routes, step_length_s=cfg.mpc.ts_s, extra_options=sc.sumo_options, seed=sc.seed)
    try:
        sw.add_ego(
            sc.ego_id, list(sc.ego_route), sc.ego_lane, sc.ego_depart_pos, sc.ego_speed_kmh * KMH, v.length_m, v.width_m
        )
        geo = sw.ego_reference(list(sc.ego_route), sc.ego_lane)
        ref = Reference.from_polyline(geo.xy, geo.left_width_m, geo.right_width_m, geo.friction)
        d = ref.sample(max(sc.ego_depart_pos - v.cg_to_front_bumper_m, 0.0))
        planner, tv, plant = build_stack(cfg, float(d["x"]), float(d["y"]), float(d["psi"]), sc.ego_speed_kmh * KMH)
        world = SumoAdapter(sw, sc.ego_id, v.length_m, v.cg_to_front_bumper_m, sc.perception_range_m)
        world.push_ego(float(d["x"]), float(d["y"]), float(d["psi"]), sc.ego_speed_kmh * KMH)
        world.step()
        sim = CoSim(world, ref, planner, tv, plant, v, cfg.plant, trace_every=10, path_every=10, keep_plans_every=50)
        marks = sorted({t_ref, *(60.0 * k for k in range(1, int(minutes) + 1)), duration})
        nxt = [0]

        def progress(t):
            if nxt[0] < len(marks) and t >= marks[nxt[0]] - 1e-6:
                samples.append((round(t, 1), rss_mb()))
                seen.update(sw.vehicle_ids())
                nxt[0] += 1

        samples.append((0.0, rss_mb()))
        result = sim.run(duration, progress=progress)
        n_vehicles = len(seen - {sc.ego_id})
    finally:
        sw.close()
    write_run(out, result, ref, "soak", plots=False)
    s = result.summary
    s["sumo_collisions"] = s.pop("world_collisions")
    rss_ref = next(m for t, m in samples if t >= t_ref - 1e-6)
    growth = (samples[-1][1] - rss_ref) / rss_ref
    return {"summary": s, "rss_mb": samples, "t_ref_s": t_ref, "growth": growth, "vehicles": n_vehicles}


def case_soak(out: str, minutes: float) -> dict:
    o = Path(out)
    r = run_soak(minutes, o)
    s = r["summary"]
    # caused by the ego: a footprint overlap (the project's primary check) unless the ego was hit from behind
    # while inside its own lane (|e_y| <= 2.5 m - half its width); SUMO's collisions: sumo_contacts
    in_lane = s.get("impact_ey_m") is not None and abs(s["impact_ey_m"]) <= 2.5 - 0.9
    caused = s["collision"] and not (s.get("impact_obstacle_ahead") is False and in_lane)
    ego_sumo, sumo_gaps = sumo_contacts(s)
    problems = []
    if not s["completed"]:
        problems.append(f"run ended early: {s['end_reason']}")
    if caused:
        problems.append(
            f"footprint collision with {s.get('impact_obstacle')} (ahead of the ego, or the ego out of its lane)"
        )
    if any(not g > SUMO_DISMISS_GAP_M for g in sumo_gaps):
        problems.append(f"SUMO collisions with footprint contact (gap <= {SUMO_DISMISS_GAP_M} m): {ego_sumo}")
    if r["growth"] >= SOAK_GROWTH_MAX:
        problems.append(f"RSS grew {100 * r['growth']:.1f} % (limit {100 * SOAK_GROWTH_MAX:.0f} %)")
    if r["vehicles"] < SOAK_MIN_VEHICLES:
        problems.append(f"only {r['vehicles']} vehicles")
    problems += trace_problems(o)
    sumo_note = f" (footprint gap to those cars >= {min(sumo_gaps):.2f} m: no contact)" if ego_sumo else ""
    rss = r["rss_mb"]
    ref_mb = next(m for t, m in rss if t >= r["t_ref_s"] - 1e-6)
    outcome = (
        f"{minutes:g} min, {r['vehicles']} vehicles, RSS {ref_mb:.1f} MB at {r['t_ref_s'] / 60:.1f} min -> "
        f"{rss[-1][1]:.1f} MB at the end ({100 * r['growth']:+.2f} %); collision {s['collision']}"
        f"{' (hit from behind in its lane: not caused by the ego)' if s['collision'] and not caused else ''}"
        f", min footprint gap {s['min_gap_m']:.2f} m; SUMO's per-lane check: {len(ego_sumo)} collisions with "
        f"the ego{sumo_note}; "
        f"MRM {s['mrm']}, planner failures {s['planner_failures']}; real-time factor "
        f"{s['realtime_factor']:.1f}"
    )
    return {
        "injected": f"{minutes:g} min",
        "detected": f"{100 * r['growth']:+.2f} % RSS",
        "holds": not problems,
        "outcome": outcome if not problems else "; ".join(problems),
        "details": {
            "rss_mb": rss,
            "growth": r["growth"],
            "vehicles": r["vehicles"],
            "sumo_collisions_ego": ego_sumo,
            "sumo_collision_footprint_gaps_m": sumo_gaps,
            **{
                k: s.get(k)
                for k in (
                    "collision",
                    "sumo_collisions",
                    "min_gap_m",
                    "mrm",
                    "mrm_t_s",
                    "mrm_reason",
                    "planner_failures",
                    "planner_failures_by_kind",
                    "planner_failure_log",
                    "world_events",
                    "wall_time_s",
                    "realtime_factor",
                    "impact_obstacle",
                    "impact_obstacle_ahead",
                    "impact_t_s",
                    "impact_speed_kmh",
                )
            },
        },
    }


# ------------------------------------------------------------------------------ determinism
VOLATILE = (
    "wall_time_s",
    "realtime_factor",
    "planner_ms",
    "timing_s",
    "cost_ms_per_cycle",
    "scenario",
    "log",
    "interface",
)


def _stable(d):
    if isinstance(d, dict):
        return {k: _stable(v) for k, v in d.items() if k not in VOLATILE}
    if isinstance(d, list):
        return [_stable(v) for v in d]
    return d


def case_one_run(out: str, args: list[str]) -> dict:
    """One run for the determinism case: the stable part of its summary and the trace's digest."""
    o = Path(out)
    rc, s, err = _run(DEFAULT, o, *args)
    return {
        "rc": rc,
        "summary": _stable(s),
        "trace_sha256": hashlib.sha256((o / "trace.csv").read_bytes()).hexdigest()
        if (o / "trace.csv").exists()
        else None,
        "holds": rc == 0,
        "outcome": err.strip(),
    }


def case_pool_vs_dask(out: str) -> dict:
    try:
        import distributed  # noqa: F401
    except ImportError:
        return {
            "injected": None,
            "detected": None,
            "holds": None,
            "outcome": "skipped: Dask is an optional extra (pip install '.[cluster]')",
            "details": {},
        }
    from ecas.tools.sweep import load_sweep, run_sweep

    o = Path(out)
    o.mkdir(parents=True, exist_ok=True)
    sweep = o / "sweep.toml"
    sweep.write_text(f'base = "{DEFAULT}"\n[axes]\n"run.duration" = [4.0]\n"ego.speed_kmh" = [70.0, 80.0]\n')
    with redirect_stdout(sys.stderr):
        run_sweep(load_sweep(sweep), o / "pool", workers=2, progress=False)
        run_sweep(load_sweep(sweep), o / "dask", workers=2, dask="local", progress=False)
    import csv

    rows = {}
    for name in ("pool", "dask"):
        with (o / name / "results.csv").open(newline="") as f:
            rows[name] = {
                r["case"]: {
                    k: v for k, v in r.items() if not k.startswith(("planner_ms", "timing_s", "wall_time", "realtime"))
                }
                for r in csv.DictReader(f)
            }
    same = rows["pool"] == rows["dask"] and len(rows["pool"]) == 2
    diff = [
        k
        for cid in rows["pool"]
        for k in rows["pool"][cid]
        if rows["pool"][cid].get(k) != rows["dask"].get(cid, {}).get(k)
    ]
    return {
        "injected": "2 cases x 2 executors",
        "detected": "identical" if same else f"{len(diff)} differ",
        "holds": same,
        "outcome": "every summary column identical on the local pool and a Dask LocalCluster"
        if same
        else f"differ: {diff[:5]}",
        "details": {},
    }


# ------------------------------------------------------------------------------ manoeuvres
def case_fmvss(out: str, tv: bool) -> dict:
    from ecas.tools.manoeuvres import fmvss126

    r = fmvss126(tv)
    failed = [x["amplitude_factor"] for x in r["runs"] if not x["passed"]]
    Path(out).mkdir(parents=True, exist_ok=True)
    (Path(out) / "fmvss126.json").write_text(json.dumps(r, indent=2))
    verdict = "PASS" if r["pass"] else f"FAIL at k = {', '.join(f'{k:g}' for k in failed)}"
    return {
        "injected": f"{len(r['runs'])} runs (k 1.5..6.5)",
        "detected": f"{len(r['runs']) - len(failed)} pass",
        "holds": r["pass"] if tv else True,
        "outcome": f"{verdict} (delta_0.3g {r['delta_03g_rad']:.4f} rad)" + ("" if tv else "; reported, not required"),
        "details": {"pass": r["pass"], "failed_k": failed},
    }


def case_iso(out: str, tv: bool) -> dict:
    from ecas.tools.manoeuvres import iso3888_2_series

    series, highest = iso3888_2_series(tv)
    r = series[80.0]
    best = f"{highest:.0f} km/h" if highest is not None else "none of 40..80 km/h"
    Path(out).mkdir(parents=True, exist_ok=True)
    (Path(out) / "iso3888_2.json").write_text(
        json.dumps(
            {
                "at_80_kmh": r,
                "series": {
                    f"{sp:.0f}": {k: x[k] for k in ("pass", "cones_touched", "min_cone_gap_m")}
                    for sp, x in series.items()
                },
            },
            indent=2,
        )
    )
    gap = "n/a" if r["min_cone_gap_m"] is None else f"{r['min_cone_gap_m']:+.3f} m"
    outcome = (
        f"{'PASS' if r['pass'] else 'FAIL'}: {r['cones_touched']} of {r['cones']} cones touched (closest "
        f"{gap}), entry {r['speed_at_entry_kmh']:.1f} km/h, {r['speed_at_section3_kmh']:.1f} km/h at section 3 "
        f"(braking from the gate), max |beta| {r['max_abs_beta_rad']:.3f} rad, {r['qp_failures']} QP failures; "
        f"series 40..80 km/h: highest passed {best}" + ("" if tv else "; reported, not required")
    )
    return {
        "injected": "1 run at 80 km/h (+ the series)",
        "detected": f"{r['cones_touched']} cones",
        "holds": r["pass"] if tv else True,
        "outcome": outcome,
        "details": {**r, "series_highest_passed_kmh": highest},
    }


# ------------------------------------------------------------------------------ the campaign
def campaign(quick: bool = False, soak_minutes: float = 2.0) -> list[Case]:
    dur = 5.0 if quick else 6.0  # the MRM from 1.6 s stops the ego from 80 km/h by ~4.2 s
    can_dur = 5.0 if quick else 8.0
    cases = [
        Case(
            "bad_input",
            "bad input",
            "malformed scenarios, networks, route files, a sweep (one run each)",
            "case_bad_input",
            {},
            120.0,
        )
    ]
    cases.append(
        Case(
            "solver.infeasible_all_lanes_blocked",
            "solver",
            "every lane blocked 20 m ahead at 80 km/h",
            "case_infeasible",
        )
    )
    for name, kind, first, count, mrm, what, extra in (
        ("solver.max_iter_1", None, 0, 10**9, True, "OSQP max_iter = 1 from the start", {"max_iter": 1}),
        ("solver.nan_state_short", "nan_state", 10, 3, False, "NaN state estimate for 3 periods at 1 s", {}),
        ("solver.nan_state_long", "nan_state", 10, 30, True, "NaN state estimate from 1 s on", {}),
        ("solver.exception_once", "exception", 10, 1, False, "one exception inside the solver call at 1 s", {}),
        ("solver.exception_persistent", "exception", 10, 10**9, True, "the solver call raises from 1 s on", {}),
    ):
        kw = {"kind": kind, "first": first, "count": count, "expect_mrm": mrm, "duration_s": dur, **extra}
        cases.append(Case(name, "solver", what, "case_solver", kw))
    what = {
        "lead_removed": "the stopped lead is removed mid-manoeuvre (10.5 s)",
        "lead_teleported": "SUMO teleports the stopped lead (jam, --time-to-teleport 10)",
        "vehicle_appears_beside": "a car appears in the left lane beside the ego (9 s)",
        "ego_removed": "SUMO removes the ego (5 s)",
        "simulation_ends_early": "SUMO's --end 6 before the 20 s duration",
    }
    for sc in SUMO_CASES:
        cases.append(Case(f"sumo.{sc}", "SUMO", what[sc], "case_sumo", {"scenario": sc}))
    for fault, (spec, _) in CAN_FAULTS.items():
        cases.append(
            Case(
                f"can.{fault}",
                "CAN",
                f"{spec} over {can_dur:g} s (virtual bus)",
                "case_can",
                {"fault": fault, "duration_s": can_dur},
            )
        )
    n = 500 if quick else 10_000
    cases.append(
        Case(
            "limits.command_path", "limits", f"hypothesis, {n} planner-output sequences", "case_limits", {"examples": n}
        )
    )
    cases.append(
        Case(
            "soak",
            "soak",
            f"{soak_minutes:g} min, long_loop, 36 looping cars",
            "case_soak",
            {"minutes": soak_minutes},
            120.0 + 30.0 * soak_minutes,
        )
    )
    cases.append(
        Case(
            "determinism.two_processes",
            "determinism",
            "the default scenario with seeded CAN faults, twice",
            "_determinism",
            {"duration_s": dur},
        )
    )
    if not quick:
        cases.append(
            Case(
                "determinism.pool_vs_dask",
                "determinism",
                "2 sweep cases on the pool and on Dask",
                "case_pool_vs_dask",
                {},
                300.0,
                daemon=False,
            )
        )
    cases.append(
        Case(
            "manoeuvre.fmvss126_tv_on",
            "manoeuvre",
            "FMVSS 126 sine with dwell, torque vectoring on",
            "case_fmvss",
            {"tv": True},
        )
    )
    cases.append(
        Case(
            "manoeuvre.fmvss126_tv_off",
            "manoeuvre",
            "the same without torque vectoring (reported)",
            "case_fmvss",
            {"tv": False},
        )
    )
    cases.append(
        Case(
            "manoeuvre.iso3888_2_tv_on",
            "manoeuvre",
            "ISO 3888-2 double lane change at 80 km/h, TV on",
            "case_iso",
            {"tv": True},
        )
    )
    cases.append(Case("manoeuvre.iso3888_2_tv_off", "manoeuvre", "... TV off", "case_iso", {"tv": False}))
    return cases


def _case_in_child(fn: str, out: str, kwargs: dict) -> dict:
    try:
        with redirect_stdout(sys.stderr):
            res = globals()[fn](out, **kwargs)
    except Exception as exc:
        tb = traceback.format_exc(limit=4).strip().splitlines()
        res = {
            "holds": False,
            "injected": None,
            "detected": None,
            "details": {"traceback": tb},
            "outcome": f"internal error: {type(exc).__name__}: {exc}",
        }
    from ecas.tools.output import clean_json

    return clean_json(res)


def in_child(fn: str, out: Path, kwargs: dict, timeout_s: float, daemon: bool = True) -> dict:
    """globals()[fn](out, **kwargs) in a forked child process (one libsumo simulation each), killed after
    timeout_s."""
    from ecas.tools.sweep import call_forked

    res, why = call_forked(_case_in_child, (fn, str(out), kwargs), timeout_s, daemon, join_s=10.0)
    if res is None:
        why = why.replace("worker died", "the case's process died")
        res = {"holds": False, "injected": None, "detected": None, "outcome": why, "details": {}}
    return res


def run_case(case: Case, out: Path) -> Result:
    t0 = time.perf_counter()
    d = out / "cases" / case.name
    if d.exists():
        shutil.rmtree(d)
    d.mkdir(parents=True)
    if case.fn == "_determinism":  # two separate processes, compared here
        args = [
            "--can",
            "virtual",
            "--can-fault",
            "drop=0.02,corrupt=0.01,reorder=0.01,masquerade=0.01,seed=3",
            "--duration",
            str(case.kwargs["duration_s"]),
        ]
        a = in_child("case_one_run", d / "a", {"args": args}, case.timeout_s)
        b = in_child("case_one_run", d / "b", {"args": args}, case.timeout_s)
        same = (
            a.get("holds")
            and b.get("holds")
            and a["summary"] == b["summary"]
            and a["trace_sha256"] == b["trace_sha256"]
        )
        inj = a.get("summary", {}).get("can", {}).get("injected", {}) if a.get("holds") else {}
        res = {
            "injected": "2 runs",
            "detected": "identical" if same else "different",
            "holds": bool(same),
            "outcome": (
                f"summary (timings aside) and trace.csv identical, bit for bit; CAN faults injected {json.dumps(inj)}"
                if same
                else f"runs differ ({a.get('outcome')} {b.get('outcome')})"
            ),
            "details": {"trace_sha256": a.get("trace_sha256")},
        }
    else:
        res = in_child(case.fn, d, case.kwargs, case.timeout_s, case.daemon)
    return Result(
        case.name,
        case.group,
        case.what,
        res.get("injected"),
        res.get("detected"),
        res.get("holds"),
        res.get("outcome", ""),
        res.get("details", {}),
        time.perf_counter() - t0,
    )


def _fmt(v) -> str:
    return "-" if v is None else str(v)


def write_report(out: Path, results: list[Result], wall_s: float, args: argparse.Namespace, code: int) -> Path:
    from ecas.bridge.failures import MRM_AFTER_FAILURES

    held = sum(r.holds is True for r in results)
    failed = [r for r in results if r.holds is False]
    skipped = [r for r in results if r.holds is None]
    lines = [
        "# ECAS reliability report (`ecas check`)",
        "",
        f"{len(results)} cases: {held} hold, {len(failed)} do not, {len(skipped)} skipped; wall time "
        f"{wall_s:.0f} s; exit code {code}.",
        "",
        f"Campaign: {'quick (CI) form' if args.quick else 'default form'}, soak {args.soak_minutes:g} simulated "
        f"minutes{'; only ' + args.only if args.only else ''}{'; without ' + args.skip if args.skip else ''}. "
        f"Each case in its own process; its runs under "
        f"`cases/<case>/`, every number in `check.json`.",
        "",
        "| case | what | injected | detected | outcome | holds |",
        "|---|---|---|---|---|---|",
    ]
    for r in results:
        mark = {True: "yes", False: "**NO**", None: "skipped"}[r.holds]
        outcome = r.outcome.replace("|", "/").replace("\n", " ")
        lines.append(f"| `{r.name}` | {r.what} | {_fmt(r.injected)} | {_fmt(r.detected)} | {outcome} | {mark} |")
    lines += [
        "",
        "## How the cases are judged",
        "",
        f"- **Minimal-risk manoeuvre (MRM).** A planner period fails when the planner answers with a fallback "
        f"(QP status other than solved, a non-finite state, an exception) or when its solved plan predicts a "
        f"footprint overlap (the hard problem is infeasible; an overlap with an obstacle ahead also brakes at "
        f"the road's limit in that period). After K = {MRM_AFTER_FAILURES} consecutive failed periods the "
        f"engine brakes to a stop in its lane (lane-keeping law on the reference, a_x at -mu g, the torque "
        f"vectoring's friction-circle share), latched, and holds the ego at standstill. "
        f"K = {MRM_AFTER_FAILURES}: "
        f"the planner's shifted previous plan is valid for N/2 - 1 = 6 periods (N = 14); the 7th failure is "
        f"the first period without a valid plan. summary.json: `planner_failures_by_kind`, `mrm`, "
        f"`mrm_reason`, `mrm_t_s`, `mrm_standstill_t_s`, `impact_speed_kmh` (null without a collision).",
        "- **Solver faults**: injected count = planner calls with the fault; detected = summary.json "
        "`planner_failures_by_kind` of its kind. The trace must be finite and within the actuator limits.",
        "- **SUMO faults**: injected and detected are events of summary.json `world_events.log` (SUMO time); "
        "detection must come within one 0.1 s step.",
        "- **CAN faults**, one kind per run, injected in [1 s, duration - 1 s) so that each is detectable: drop "
        "-> `frames_lost` (counter gaps), corrupt -> `crc_errors`, delay -> `late_frames` + `counter_stale` "
        "(a delayed frame is either overtaken by its successor: stale, or in order but behind its time slot: "
        "late), repeat -> `counter_repeated`, reorder -> `counter_stale`, masquerade -> `wrong_data_id` (the "
        "CRC is that of another protected message's data ID), silence -> `safe_state_entries` (each stall's "
        "safe-state latency <= 3 cycles). A rejected frame also leaves a gap that the next accepted frame "
        "shows as a lost frame (side effect, not counted). Nothing rejected may reach the ECU's targets, "
        "nothing foreign may be accepted, and the plant gets exactly the ECU's outputs (probes in the case's "
        "process).",
        f"- **Soak**: RSS from /proc/self/status at 1/6 of the run (minute 5 of 30) and at the end, growth below "
        f"{100 * SOAK_GROWTH_MAX:.0f} %; >= {SOAK_MIN_VEHICLES} vehicles; a footprint collision counts against "
        f"the ego unless it was hit from behind inside its own lane; SUMO's per-lane collisions with the ego are "
        f"listed with the footprint gap to the other car (they count only with contact). The full length: "
        f"`ecas check --soak-minutes 30 --only soak` (or ECAS_SOAK_MINUTES=30).",
        "- **Determinism**: the stable part of summary.json (timings aside) and trace.csv's SHA-256.",
        "- **Manoeuvres**: FMVSS 126 with torque vectoring must pass (S5.2.1-S5.2.3 at k = 1.5..6.5); without "
        "it is reported. ISO 3888-2 at 80 km/h with torque vectoring must pass (no cone touched, entry speed "
        "within 2 km/h, the course finished); without it is reported. The automated driver brakes from the "
        "entry gate (the standard's driver releases the throttle there) along a speed profile whose line "
        "uses at most 70 % of the friction, or where no course speed gets there (80 km/h: 72 %) the least "
        "(`ecas.tools.manoeuvres.course_plan`); the planner is the nominal MPC "
        "with the dynamic single-track prediction (`ISO_MPC`).",
    ]
    if failed:
        lines += ["", "## Cases that do not hold", ""]
        for r in failed:
            lines.append(f"- `{r.name}`: {r.outcome}")
    p = out / "reliability.md"
    p.write_text("\n".join(lines) + "\n")
    return p


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="ecas check", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--out", type=Path, required=True, help="output directory (DIR/reliability.md)")
    ap.add_argument("--quick", action="store_true", help="the CI form: shorter runs, 500 property examples, no Dask")
    ap.add_argument(
        "--soak-minutes",
        type=float,
        default=float(os.environ.get("ECAS_SOAK_MINUTES", 2.0)),
        metavar="M",
        help="simulated minutes of the soak (default 2, or $ECAS_SOAK_MINUTES; the issue's full length: 30)",
    )
    ap.add_argument(
        "--only", default=None, metavar="PATTERNS", help="comma-separated case names or globs (e.g. 'can.*,soak')"
    )
    ap.add_argument("--skip", default=None, metavar="PATTERNS", help="comma-separated case names or globs to leave out")
    ap.add_argument("--workers", type=int, default=2, help="cases run in parallel (default 2)")
    args = ap.parse_args(argv)
    if not args.soak_minutes > 0 or not math.isfinite(args.soak_minutes):
        raise ConfigError(f"--soak-minutes: expected a positive number, got {args.soak_minutes}")
    if args.workers < 1:
        raise ConfigError(f"--workers: expected >= 1, got {args.workers}")
    cases = campaign(args.quick, args.soak_minutes)
    names = ", ".join(c.name for c in cases)
    for flag, text, keep in (("--only", args.only, True), ("--skip", args.skip, False)):
        if not text:
            continue
        pats = [p.strip() for p in text.split(",") if p.strip()]
        for p in pats:
            if not any(fnmatch.fnmatch(c.name, p) for c in campaign(args.quick, args.soak_minutes)):
                raise ConfigError(f"{flag}: {p!r} matches no case; cases: {names}")
        cases = [c for c in cases if any(fnmatch.fnmatch(c.name, p) for p in pats) == keep]
    if not cases:
        raise ConfigError(f"--only/--skip: no case left; cases: {names}")
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    results: dict[str, Result] = {}
    with ThreadPoolExecutor(max_workers=args.workers) as pool:  # the threads only wait for forked children
        futs = {pool.submit(run_case, c, out): c for c in cases}
        for fut in futs:
            r = fut.result()
            results[r.name] = r
            mark = {True: "ok  ", False: "FAIL", None: "skip"}[r.holds]
            line = re.sub(r"\s+", " ", r.outcome)[:110]
            print(f"  {mark} {r.name:<38} {r.wall_s:5.1f} s  {line}", flush=True)
    ordered = [results[c.name] for c in cases]
    code = 0 if all(r.holds is not False for r in ordered) else 1
    wall = time.perf_counter() - t0
    (out / "check.json").write_text(json.dumps([r.__dict__ for r in ordered], indent=2, default=str) + "\n")
    p = write_report(out, ordered, wall, args, code)
    n_fail = sum(r.holds is False for r in ordered)
    print(f"ecas check: {len(ordered)} cases, {n_fail} do not hold, {wall:.0f} s -> {p} (exit {code})")
    return code
