"""Writing a run's results: summary.json, trace.csv, plots."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from ecas.bridge.engine_records import TRACE_COLUMNS
from ecas.bridge.loop import LoopResult
from ecas.tools.outdir import check_out_dir


def clean_json(obj):
    """JSON-safe: inf/nan -> None, numpy scalars -> Python."""
    if isinstance(obj, dict):
        return {str(k): clean_json(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [clean_json(v) for v in obj]
    if isinstance(obj, (np.floating, float)):
        v = float(obj)
        return v if math.isfinite(v) else None
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.bool_):
        return bool(obj)
    return obj


def write_summary(path: Path, summary: dict) -> None:
    path.write_text(json.dumps(clean_json(summary), indent=2, sort_keys=False) + "\n")


CODED = {"lane_code": "lane", "status_code": "status"}  # trace columns written as text (LoopResult.labels)


def write_trace(path: Path, trace: np.ndarray, labels: dict[str, tuple[str, ...]] | None = None) -> None:
    """trace.csv: the numeric columns of TRACE_COLUMNS, then edge, lane (SUMO ids of the ego's station on
    its road; empty without a road model) and status (the period's plan status, "/mode" when the engine
    overrode the plan: lane_hold, ebrake, mrm)."""
    labels = labels or {}
    num = [i for i, name in enumerate(TRACE_COLUMNS) if name not in CODED]
    header = [TRACE_COLUMNS[i] for i in num] + list(TEXT_COLUMNS)
    i_lane, i_status = TRACE_COLUMNS.index("lane_code"), TRACE_COLUMNS.index("status_code")
    lanes, statuses = labels.get("lane", ()), labels.get("status", ())
    with path.open("w") as fh:
        fh.write(",".join(header) + "\n")
        for row in trace:
            lane = lanes[int(row[i_lane])] if lanes else ""
            edge = lane.rsplit("_", 1)[0] if lane else ""
            status = statuses[int(row[i_status])] if statuses else ""
            fh.write(",".join(f"{row[i]:.6g}" for i in num) + f",{edge},{lane},{status}\n")


TEXT_COLUMNS = ("edge", "lane", "status")  # trace.csv's text columns, after the numeric ones


def trace_columns() -> list[str]:
    """trace.csv's numeric columns, in order."""
    return [name for name in TRACE_COLUMNS if name not in CODED]


def read_trace(path: Path) -> tuple[list[str], np.ndarray]:
    """(numeric column names, (n, k) array) of a trace.csv; the text columns are left out."""
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    num = [i for i, name in enumerate(header) if name not in TEXT_COLUMNS]
    if len(lines) < 2:
        return [header[i] for i in num], np.zeros((0, len(num)))
    data = np.loadtxt(lines[1:], delimiter=",", usecols=num, ndmin=2)
    return [header[i] for i in num], data


def write_run(out: Path, result: LoopResult, ref, title: str = "", plots: bool = True) -> dict:
    check_out_dir(out, "out")
    out.mkdir(parents=True, exist_ok=True)
    write_summary(out / "summary.json", result.summary)
    write_trace(out / "trace.csv", result.trace, result.labels)
    files = {"summary": out / "summary.json", "trace": out / "trace.csv"}
    if plots and result.trace.shape[0] > 1:
        from ecas.tools import plots as P  # matplotlib only in tools/

        files.update(P.run_plots(out / "plots", result, ref, title))
    return files


KPI_LINES = (
    ("collision", "collision", "{}"),
    ("min_gap_m", "min gap [m]", "{:.2f}"),
    ("road_departure", "road departure", "{}"),
    ("max_abs_ey_m", "max |e_y| [m]", "{:.3f}"),
    ("max_abs_epsi_rad", "max |e_psi| [rad]", "{:.4f}"),
    ("max_abs_beta_rad", "max |beta| [rad]", "{:.4f}"),
    ("max_abs_track_ey_m", "tracking |e_y| [m]", "{:.3f}"),
    ("max_abs_ey_after_m", "max |e_y| after [m]", "{:.3f}"),
    ("iaca_delta_rad", "IACA_delta [rad]", "{:.4f}"),
    ("iaca_delta_sw_rad", "IACA_delta_sw [rad]", "{:.4f}"),
    ("iaca_ax_mps2", "IACA_ax [m/s^2]", "{:.3f}"),
    ("iaca_mz_nm", "IACA_Mz [N m]", "{:.1f}"),
)


def format_summary(s: dict) -> str:
    lines = []
    for key, label, fmt in KPI_LINES:
        v = s.get(key)
        lines.append(f"  {label:<22} {'n/a' if v is None else fmt.format(v)}")
    pm = s.get("planner_ms", {})
    lines.append(
        f"  {'planner step [ms]':<22} median {pm.get('median', 0):.3f}  p99 {pm.get('p99', 0):.3f}  "
        f"max {pm.get('max', 0):.3f}"
    )
    if s.get("realtime_factor") is not None:
        lines.append(
            f"  {'real-time factor':<22} {s['realtime_factor']:.1f}x  ({s['sim_time_s']:.1f} s simulated "
            f"in {s['wall_time_s']:.2f} s)"
        )
    lines.append(f"  {'QP failures/fallbacks':<22} {s.get('qp_failures', 0)} / {s.get('fallbacks', 0)}")
    return "\n".join(lines)
