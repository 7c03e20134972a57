"""`ecas bench run --against PYTHON`: the default scenario as whole processes, this checkout's python and
another checkout's venv python alternating run by run, for each `--can` mode; medians and ratios.

Each contender runs its own checkout's code: `PYTHON -m ecas.tools.cli run [SCENARIO] --can MODE --no-plots
--out DIR [--duration S]`, timed around the process (start-up included), and its DIR/summary.json gives
the loop's real-time factor, wall time and per-component `timing_s`. That is all the other checkout needs
(the project's CLI since the CAN buses and summary.json's timing_s exist); without `--scenario` each side
runs its own default scenario (the paper's case). The runs alternate (this, other, this, other, ...) so that
the load of a shared machine hits both alike; compare the ratios, not the absolute figures.
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from ecas.ego_controller.errors import ConfigError

DEFAULT_MODES = ("none", "virtual")
RUN_TIMEOUT_S = 900.0  # one whole-process run; a hung contender is an error, not a hang
KPI_KEYS = ("collision", "min_gap_m", "max_abs_ey_m", "iaca_delta_rad")


def check_python(path: str) -> str:
    """The other checkout's interpreter, refused clearly if it is not an executable file."""
    p = Path(path)
    if not p.is_file() or not os.access(p, os.X_OK):
        raise ConfigError(f"--against {path}: not an executable file (give another checkout's .venv/bin/python)")
    return str(p)


def _one(python: str, mode: str, scenario: Path | None, duration_s: float | None, tmp: Path, tag: str) -> dict:
    out = tmp / tag
    cmd = [python, "-m", "ecas.tools.cli", "run"] + ([str(scenario)] if scenario else [])
    cmd += ["--can", mode, "--no-plots", "--out", str(out)]
    if duration_s is not None:
        cmd += ["--duration", f"{duration_s:g}"]
    env = dict(os.environ)
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):  # as the launcher sets them
        env.setdefault(var, "1")
    t0 = time.perf_counter()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=RUN_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        raise ConfigError(f"--against: {' '.join(cmd)} did not finish within {RUN_TIMEOUT_S:g} s") from None
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        tail = (p.stderr.strip().splitlines() or ["(no output)"])[-1]
        raise ConfigError(f"--against: {' '.join(cmd)} exited with {p.returncode}: {tail}")
    s = json.loads((out / "summary.json").read_text())
    r = {
        "process_wall_s": wall,
        "loop_wall_s": float(s["wall_time_s"]),
        "realtime_factor": float(s["realtime_factor"]),
        "timing_s": {k: float(v) for k, v in (s.get("timing_s") or {}).items()},
    }
    r.update({k: s.get(k) for k in KPI_KEYS})
    return r


def _medians(runs: list[dict]) -> dict:
    med = {k: statistics.median(r[k] for r in runs) for k in ("process_wall_s", "loop_wall_s", "realtime_factor")}
    keys = sorted({k for r in runs for k in r["timing_s"]})
    med["timing_s"] = {k: statistics.median(r["timing_s"].get(k, 0.0) for r in runs) for k in keys}
    return med


def bench_against(
    other: str,
    repeat: int = 5,
    modes: tuple[str, ...] = DEFAULT_MODES,
    scenario: Path | None = None,
    duration_s: float | None = None,
) -> dict:
    """`repeat` whole-process runs per mode of this checkout and of `other`, alternating; medians, ratios."""
    other = check_python(other)
    pythons = {"this": sys.executable, "against": other}
    runs: dict[str, dict[str, list[dict]]] = {c: {m: [] for m in modes} for c in pythons}
    load0 = os.getloadavg()
    with tempfile.TemporaryDirectory(prefix="ecas_bench_against_") as tmp:
        for i in range(repeat):
            for mode in modes:
                for who, py in pythons.items():
                    runs[who][mode].append(_one(py, mode, scenario, duration_s, Path(tmp), f"{who}_{mode}_{i}"))
    contenders = {
        who: {"python": py, "runs": runs[who], "median": {m: _medians(runs[who][m]) for m in modes}}
        for who, py in pythons.items()
    }
    ratios = {}
    for m in modes:
        a, b = contenders["this"]["median"][m], contenders["against"]["median"][m]
        ratios[m] = {
            "realtime_factor_this_over_against": a["realtime_factor"] / b["realtime_factor"],
            "process_wall_this_over_against": a["process_wall_s"] / b["process_wall_s"],
            "loop_wall_this_over_against": a["loop_wall_s"] / b["loop_wall_s"],
        }
    return {
        "scenario": str(scenario) if scenario else "(each checkout's default scenario)",
        "duration_s": duration_s,
        "repeat": repeat,
        "modes": list(modes),
        "load_average": {"start": load0, "end": os.getloadavg()},
        "contenders": contenders,
        "ratios": ratios,
    }


def _num(v) -> str:
    return f"{v:.4g}" if isinstance(v, float) else str(v)


def format_against(res: dict) -> str:
    """The text report of bench_against's result."""
    c = res["contenders"]
    la, lb = res["load_average"]["start"][0], res["load_average"]["end"][0]
    L = [
        f"ecas bench run --against: {res['scenario']}, {res['repeat']} whole-process runs per mode and side, "
        f"alternating (load average {la:.2f} -> {lb:.2f} on {os.cpu_count()} CPUs)",
        f"  this:    {c['this']['python']}",
        f"  against: {c['against']['python']}",
        "",
    ]
    for m in res["modes"]:
        a, b, r = c["this"]["median"][m], c["against"]["median"][m], res["ratios"][m]
        L.append(
            f"  --can {m:<8} real-time factor {a['realtime_factor']:6.2f}x vs {b['realtime_factor']:6.2f}x "
            f"(this / against {r['realtime_factor_this_over_against']:.2f})   whole process {a['process_wall_s']:.2f} "
            f"vs {b['process_wall_s']:.2f} s ({r['process_wall_this_over_against']:.2f})   loop {a['loop_wall_s']:.2f} "
            f"vs {b['loop_wall_s']:.2f} s ({r['loop_wall_this_over_against']:.2f})"
        )
        parts = [f"{k} {a['timing_s'][k]:.2f}/{b['timing_s'].get(k, float('nan')):.2f}" for k in a["timing_s"]]
        if parts:
            L.append(f"           components (s, this/against): {', '.join(parts)}")
        ka, kb = c["this"]["runs"][m][0], c["against"]["runs"][m][0]
        L.append(
            "           KPIs this/against: "
            + ", ".join(f"{k} {_num(ka.get(k))}/{_num(kb.get(k))}" for k in KPI_KEYS if ka.get(k) is not None)
        )
    return "\n".join(L)
