"""`ecas bench run`: the default SUMO scenario K times, its real-time factor and where the wall time
goes (the loop's own timing figures, the output writing, the rest of run_scenario)."""

from __future__ import annotations

import math
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

TARGET_RTF = 50.0


def bench_run(repeat: int = 3, scenario: Path | None = None) -> dict:
    """run_scenario on the default scenario `repeat` times; the loop's own timing figures plus
    the output writing time (measured around write_run) and the rest of the wall time."""
    import ecas.tools.output as output_mod
    import ecas.tools.run as run_mod
    from ecas.tools.scenario import DEFAULT_SCENARIO, load_scenario

    sc = load_scenario(scenario or DEFAULT_SCENARIO)
    runs = []
    orig_write = output_mod.write_run  # run_scenario imports it from ecas.tools.output when it runs
    io = {"s": 0.0}

    def timed_write(*args: Any, **kwargs: Any) -> Any:
        t0 = time.perf_counter()
        try:
            return orig_write(*args, **kwargs)
        finally:
            io["s"] += time.perf_counter() - t0

    output_mod.write_run = timed_write
    try:
        for _ in range(repeat):
            io["s"] = 0.0
            with tempfile.TemporaryDirectory(prefix="ecas_bench_") as tmp:
                t0 = time.perf_counter()
                s = run_mod.run_scenario(sc, Path(tmp) / "out", plots=False, quiet=True)
                wall = time.perf_counter() - t0
            tm = s["timing_s"]
            loop = s["wall_time_s"]
            r = {k: float(tm.get(k, 0.0)) for k in ("world_s", "planner_s", "tv_s", "plant_s", "kpi_s")}
            r["io_s"] = io["s"]
            r["other_loop_s"] = loop - sum(tm.get(k, 0.0) for k in ("world_s", "planner_s", "tv_s", "plant_s", "kpi_s"))
            r["other_setup_s"] = wall - loop - io["s"]
            r.update(
                wall_s=wall,
                loop_wall_s=loop,
                sim_time_s=s["sim_time_s"],
                realtime_factor=s["realtime_factor"],
                realtime_factor_end_to_end=s["sim_time_s"] / wall if wall > 0 else math.nan,
                end_reason=s["end_reason"],
                collision=s["collision"],
                planner_ms_median=s["planner_ms"]["median"],
            )
            runs.append(r)
    finally:
        output_mod.write_run = orig_write
    med = {k: statistics.median(r[k] for r in runs) for k in runs[0] if isinstance(runs[0][k], float)}
    return {
        "scenario": str(sc.path),
        "repeat": repeat,
        "runs": runs,
        "median": med,
        "target_realtime_factor": TARGET_RTF,
        "realtime_factor_ok": bool(med["realtime_factor"] >= TARGET_RTF),
    }
