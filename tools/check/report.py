"""The campaign's report: DIR/reliability.md (the table and how each case is judged) and DIR/check.json
(every result)."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path

from .registry import Result
from .soak import SOAK_GROWTH_MAX, SOAK_MIN_VEHICLES


@dataclass(frozen=True)
class CampaignOptions:
    quick: bool
    soak_minutes: float
    only: str | None  # --only PATTERNS
    skip: str | None  # --skip PATTERNS


def _fmt(v: object) -> str:
    return "-" if v is None else str(v)


def write_check_json(out: Path, results: list[Result]) -> Path:
    p = out / "check.json"
    p.write_text(json.dumps([asdict(r) for r in results], indent=2, default=str) + "\n")
    return p


def judging(k: int) -> list[str]:
    """The report's section on how the cases are judged (K: the MRM's consecutive failures)."""
    return [
        "## How the cases are judged",
        "",
        f"- **Minimal-risk manoeuvre (MRM).** A planner period fails when the planner answers with a fallback "
        f"(QP status other than solved, a non-finite state, an exception) or when its solved plan predicts a "
        f"footprint overlap (the hard problem is infeasible; an overlap with an obstacle ahead also brakes at "
        f"the road's limit in that period). After K = {k} consecutive failed periods the "
        f"engine brakes to a stop in its lane (lane-keeping law on the reference, a_x at -mu g, the torque "
        f"vectoring's friction-circle share), latched, and holds the ego at standstill. "
        f"K = {k}: "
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
        "- **Limits**: planner-output sequences from a seeded generator (NaN, +-inf, huge, subnormal, zero, "
        "values on and just beyond each actuator limit and DBC range, ordinary values) through the 10 ms "
        "command path; no frame beyond the DBC ranges, the steering rate or the wheel torque limits, no ECU "
        "output beyond the actuator limits.",
        f"- **Soak**: RSS from /proc/self/status at 1/6 of the run (minute 5 of 30) and at the end, growth below "
        f"{100 * SOAK_GROWTH_MAX:.0f} %; >= {SOAK_MIN_VEHICLES} vehicles; a footprint collision counts against "
        f"the ego unless it was hit from behind inside its own lane; SUMO's per-lane collisions with the ego are "
        f"listed with the footprint gap to the other car (they count only with contact). The full length: "
        f"`ecas check --soak-minutes 30 --only soak` (or ECAS_SOAK_MINUTES=30).",
        "- **Determinism**: the stable part of summary.json (timings aside) and trace.csv's SHA-256.",
        "- **Loss of control** (torque vectoring off): the monitor (bridge/loss_of_control.py: |beta| above "
        "atan(0.02 mu g) for 0.2 s, |e_psi| above arccos(0.95) = 0.318 rad for 0.2 s, a footprint corner off "
        "the road, 4 swings of e_y of >= 1 m within 4 s each) must start the MRM with a loss-of-control cause "
        "and reason, record the event (time, station, lateral offset, speed) in summary.json, stop the ego "
        "with its footprint at most 15 m beyond the road edge, and the ECU must decode the hazard lights and "
        "the cause from the planner status frame; the trace finite and within the actuator limits. "
        "**Robust low friction**: the robust planner's pass at mu = 0.4 without collision, departure or MRM. "
        "**Collision check**: a SUMO collision the footprint check does not see is counted "
        "(`sumo_collisions_unseen`) and `collision_check_note` suggests `--lateral-resolution`.",
        "- **Signals**: SIGINT / SIGTERM during a real-time `ecas run` with a CAN log: exit 130 / 143, "
        "summary.json with end_reason `interrupted` and the simulated time, a trace row per 10 ms up to it, "
        "the plots, the CAN log closed. SIGTERM / SIGKILL to a sweep's parent while two workers run: no "
        "worker alive 5 s later (SIGTERM: the parent exits 143).",
        "- **Bad input** also covers an obstacle on the ego, `--out` naming a file, unreadable or empty CAN "
        "logs for `ecas can decode`, a `--can-fault` value out of range (the line exact: no unit dash), every "
        "input once with its paths as given and once in the other form (relative / absolute), and the "
        "plugin's misuses (before SUMO runs, after it closed, a SocketCAN interface that does not exist).",
        "- **Manoeuvres**: FMVSS 126 with torque vectoring must pass (S5.2.1-S5.2.3 at k = 1.5..6.5); without "
        "it is reported. ISO 3888-2 at 80 km/h with torque vectoring must pass (no cone touched, entry speed "
        "within 2 km/h, the course finished); without it is reported. The automated driver brakes from the "
        "entry gate (the standard's driver releases the throttle there) along a speed profile whose line "
        "uses at most 70 % of the friction, or where no course speed gets there (80 km/h: 72 %) the least "
        "(`ecas.tools.manoeuvres.iso3888_course.course_plan`); the planner is the nominal MPC "
        "with the dynamic single-track prediction (`ISO_MPC`).",
    ]


def write_report(out: Path, results: list[Result], wall_s: float, opts: CampaignOptions, code: int) -> Path:
    """DIR/reliability.md."""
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
        f"Campaign: {'quick (CI) form' if opts.quick else 'default form'}, soak {opts.soak_minutes:g} simulated "
        f"minutes{'; only ' + opts.only if opts.only else ''}{'; without ' + opts.skip if opts.skip else ''}. "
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
    lines += ["", *judging(MRM_AFTER_FAILURES)]
    if failed:
        lines += ["", "## Cases that do not hold", ""]
        for r in failed:
            lines.append(f"- `{r.name}`: {r.outcome}")
    p = out / "reliability.md"
    p.write_text("\n".join(lines) + "\n")
    return p
