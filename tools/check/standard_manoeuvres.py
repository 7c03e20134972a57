"""Cases `manoeuvre.*`: FMVSS 126 sine with dwell with torque vectoring (must pass) and without (reported);
ISO 3888-2 double lane change at 80 km/h with torque vectoring (must pass: no cone touched) and without
(reported), each with its series 40..80 km/h (ecas.tools.manoeuvres)."""

from __future__ import annotations

import json
from pathlib import Path

from .common import CaseResult


def case_fmvss(out: str, tv: bool) -> CaseResult:
    from ecas.tools.manoeuvres.sine_with_dwell import fmvss126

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


def case_iso(out: str, tv: bool) -> CaseResult:
    from ecas.tools.manoeuvres.iso3888_run import iso3888_2_series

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
