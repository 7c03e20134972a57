"""Cases `determinism.*`: the same inputs give the same outputs. Two processes running the default scenario
with seeded CAN faults (the stable part of summary.json and trace.csv's SHA-256, compared here), and the
local process pool against Dask (when `distributed` is installed)."""

from __future__ import annotations

import csv
import hashlib
import json
import sys
from contextlib import redirect_stdout
from pathlib import Path
from typing import Any

from .child import in_child
from .common import DEFAULT, CaseResult, run_cli

VOLATILE = (  # summary keys left out of the comparison (wall-clock time, paths, bus names)
    "wall_time_s",
    "realtime_factor",
    "planner_ms",
    "timing_s",
    "cost_ms_per_cycle",
    "scenario",
    "log",
    "interface",
)
DETERMINISM_FAULTS = "drop=0.02,corrupt=0.01,reorder=0.01,masquerade=0.01,seed=3"


def stable(d: Any) -> Any:
    """d without its VOLATILE keys, at every depth."""
    if isinstance(d, dict):
        return {k: stable(v) for k, v in d.items() if k not in VOLATILE}
    if isinstance(d, list):
        return [stable(v) for v in d]
    return d


def case_one_run(out: str, args: list[str]) -> CaseResult:
    """One run of the two-process case (in a child): the stable part of its summary and the trace's digest."""
    o = Path(out)
    rc, s, err = run_cli(DEFAULT, o, *args)
    return {
        "rc": rc,
        "summary": stable(s),
        "trace_sha256": hashlib.sha256((o / "trace.csv").read_bytes()).hexdigest()
        if (o / "trace.csv").exists()
        else None,
        "holds": rc == 0,
        "outcome": err.strip(),
    }


def case_two_processes(out: Path, duration_s: float, timeout_s: float) -> CaseResult:
    """In the campaign's process: case_one_run twice, each in its own child, compared."""
    args = ["--can", "virtual", "--can-fault", DETERMINISM_FAULTS, "--duration", str(duration_s)]
    a = in_child(case_one_run, out / "a", {"args": args}, timeout_s)
    b = in_child(case_one_run, out / "b", {"args": args}, timeout_s)
    same = a.get("holds") and b.get("holds") and a["summary"] == b["summary"] and a["trace_sha256"] == b["trace_sha256"]
    inj = a.get("summary", {}).get("can", {}).get("injected", {}) if a.get("holds") else {}
    return {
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


def case_pool_vs_dask(out: str) -> CaseResult:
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
