"""What the cases of `ecas check` share, inside their child processes: the shipped scenarios they run,
`ecas run` called in-process (through the CLI, or with probes), and the checks of a run's trace."""

from __future__ import annotations

import io
import json
import math
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from ecas.bridge.probes import Probes
from ecas.ego_controller.errors import EcasError
from ecas.sumo_nets import data_path
from ecas.tools.output import read_trace as read_trace_csv

SCENARIOS = data_path("scenarios")
FAULTS = SCENARIOS / "faults"
DEFAULT = SCENARIOS / "paper_r750_stopped.toml"
SOAK = SCENARIOS / "soak_long_loop.toml"

CaseResult = dict[str, Any]  # injected, detected, holds (None: skipped), outcome, details (JSON-able)


class CliRun(NamedTuple):
    rc: int  # exit code
    out: str  # stdout
    err: str  # stderr


class RunOutcome(NamedTuple):
    rc: int  # exit code of `ecas run`
    summary: dict  # summary.json ({} when none was written)
    err: str  # stderr


class TraceTable(NamedTuple):
    columns: list[str]
    data: np.ndarray  # (rows, columns)


def cli(args: list[str]) -> CliRun:
    """`ecas ARGS` in this process."""
    from ecas.tools import cli as ecas_cli

    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        rc = ecas_cli.main(list(args))
    return CliRun(rc, out.getvalue(), err.getvalue())


def _summary(out: Path) -> dict:
    return json.loads((out / "summary.json").read_text()) if (out / "summary.json").exists() else {}


def run_cli(scenario: Path, out: Path, *extra: str) -> RunOutcome:
    """`ecas run SCENARIO --out OUT --no-plots ...`."""
    rc, _, err = cli(["run", str(scenario), "--out", str(out), "--no-plots", *extra])
    return RunOutcome(rc, _summary(out), err)


def run_probed(
    scenario: Path, out: Path, probes: Probes, duration_s: float, can: str = "none", can_fault: str | None = None
) -> RunOutcome:
    """`ecas run SCENARIO --out OUT --no-plots --can CAN [--can-fault F] --duration D` in this process, with
    probes (bridge/probes.py); errors come back as `ecas run` reports them (exit 2 or 1, one stderr line)."""
    from ecas.tools.run import run_scenario
    from ecas.tools.scenario import load_scenario

    try:
        sc = load_scenario(scenario, {"run.duration": duration_s})
        run_scenario(sc, out, plots=False, quiet=True, can=can, can_fault=can_fault, probes=probes)
    except EcasError as exc:
        return RunOutcome(2, _summary(out), f"error: {exc}\n")
    except Exception as exc:
        return RunOutcome(1, _summary(out), f"internal error: {type(exc).__name__}: {exc}\n")
    return RunOutcome(0, _summary(out), "")


def run_failed(rc: int, err: str) -> CaseResult:
    """The result of a case whose run did not finish."""
    return {"injected": None, "detected": None, "holds": False, "outcome": f"exit {rc}: {err.strip()}", "details": {}}


def read_trace(out: Path) -> TraceTable:
    cols, data = read_trace_csv(out / "trace.csv")
    return TraceTable(cols, data)


def trace_problems(out: Path, gap_may_be_nan: bool = True) -> list[str]:
    """What is wrong with a run's trace: non-finite values (min_gap_m is NaN when no obstacle is in
    range, unless gap_may_be_nan is False), steering or wheel torques outside the actuator limits."""
    from ecas.ego_controller.params import PlantParams

    pp = PlantParams()
    cols, tr = read_trace(out)
    bad = []
    for i, c in enumerate(cols):
        if c == "stop_m" or (c == "min_gap_m" and gap_may_be_nan):  # stop_m: NaN without a stop line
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


def final_lane_offset(out: Path) -> float:
    """|e_y| [m] at the end of the run's trace (NaN for an empty trace)."""
    cols, tr = read_trace(out)
    return float(abs(tr[-1, cols.index("ey")])) if tr.shape[0] else math.nan
