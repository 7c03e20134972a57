"""Cases `manoeuvre.*`: FMVSS 126 sine with dwell with torque vectoring (must pass) and without (reported);
ISO 3888-2 double lane change at 80 km/h with torque vectoring (must pass: no cone touched) and without
(reported), each with its series 40..80 km/h; the plant's own characteristics: ISO 4138 steady-state
circular driving (the understeer gradient must lie in a passenger car's range, KUS_RANGE_DEG_PER_G) and
ISO 7401 step steer (the yaw-rate response time in T_R_RANGE_S) (ecas.tools.manoeuvres)."""

from __future__ import annotations

import json
from pathlib import Path

from .common import CaseResult

KUS_RANGE_DEG_PER_G = (1.5, 4.0)  # a passenger car's understeer gradient (road-wheel angle per g)
T_R_RANGE_S = (0.1, 0.5)  # yaw-rate response time of a passenger car's step steer at 80 km/h (loose)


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


def case_iso4138(out: str, mu: float) -> CaseResult:
    from ecas.tools.manoeuvres.figures import iso4138_plot
    from ecas.tools.manoeuvres.steady_circle import iso4138

    r = iso4138(mu)
    Path(out).mkdir(parents=True, exist_ok=True)
    (Path(out) / "iso4138.json").write_text(json.dumps(r, indent=2))
    iso4138_plot(Path(out) / "iso4138.png", [r])
    k = r["understeer_gradient_deg_per_g"]
    lo, hi = KUS_RANGE_DEG_PER_G
    ay = r["max_steady_ay_mps2"]
    return {
        "injected": f"{len(r['points'])} speed steps on R = {r['radius_target_m']:.0f} m, mu {mu:g}",
        "detected": f"K = {k:.2f} deg/g",
        "holds": lo <= k <= hi,
        "outcome": f"understeer gradient {k:.2f} deg/g (range {lo:g}..{hi:g}), max steady a_y {ay:.2f} m/s^2 "
        f"= {ay / (mu * 9.81):.2f} mu g",
        "details": {k2: v for k2, v in r.items() if k2 != "points"},
    }


def case_iso7401(out: str, mu: float) -> CaseResult:
    from ecas.tools.manoeuvres.figures import iso7401_plot
    from ecas.tools.manoeuvres.step_steer import iso7401

    r = iso7401(mu, with_series=True)
    Path(out).mkdir(parents=True, exist_ok=True)
    iso7401_plot(Path(out) / "iso7401.png", [r])
    slim = {k: v for k, v in r.items() if k != "series"}
    (Path(out) / "iso7401.json").write_text(json.dumps(slim, indent=2))
    t_r = r["yaw_rate_response_time_s"]
    lo, hi = T_R_RANGE_S
    return {
        "injected": f"road-wheel step to {r['steady_ay_mps2']:.2f} m/s^2 at {r['speed_kmh']:.0f} km/h, mu {mu:g}",
        "detected": f"T_r {t_r:.3f} s",
        "holds": lo <= t_r <= hi,
        "outcome": f"yaw-rate response time {t_r:.3f} s (range {lo:g}..{hi:g}), peak response time "
        f"{r['yaw_rate_peak_response_time_s']:.3f} s, overshoot {100 * r['yaw_rate_overshoot']:.1f} %",
        "details": slim,
    }
