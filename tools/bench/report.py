"""The text reports of `ecas bench planner` and `ecas bench run` (the results are the JSON-able dicts
of planner.bench_planner and run.bench_run)."""

from __future__ import annotations

import math
from pathlib import Path

from ecas.tools.bench.planner import TARGET_CVXPY_RATIO, TOL_AX_MPS2, TOL_DELTA_RAD

RUN_PARTS = (
    ("world_s", "SUMO/world"),
    ("planner_s", "planner"),
    ("tv_s", "torque vectoring"),
    ("plant_s", "plant"),
    ("kpi_s", "KPI/trace"),
    ("io_s", "I/O (output)"),
    ("other_loop_s", "other: in loop"),
    ("other_setup_s", "other: setup/teardown"),
)


def _f(v: float | None, fmt: str = "{:.3f}") -> str:
    return "n/a" if v is None or (isinstance(v, float) and not math.isfinite(v)) else fmt.format(v)


def format_planner(res: dict) -> str:
    """The text report of planner.bench_planner's result."""
    L = []
    L.append(
        f"ecas bench planner: nominal MPC, N = {res['horizon']}, {res['obstacles_in_scene']} obstacles in the "
        f"scene ({res['rows_per_step']} half-plane rows/step: 2 road + {res['max_obstacles']} obstacle slots)"
    )
    L.append(f"  scene: {res['scene']}")
    rec = res["recording"]
    L.append(
        f"  recorded closed loop: {res['steps']} steps ({rec['wall_s']:.2f} s wall), collision "
        f"{rec['collision']}, min gap {_f(rec['min_gap_m'], '{:.2f}')} m, status {rec['planner_status']}"
    )
    L.append(
        f"  replayed {res['rounds']} rounds (+1 untimed warm-up), contenders alternating at every step; "
        "times in ms per planner step"
    )
    L.append("")
    hdr = (
        f"  {'contender':<24}{'median':>8}{'p99':>8}{'mean':>8}{'max':>8}  {'front-end':>9}{'qp.upd':>8}"
        f"{'sv.upd':>8}{'sv.solve':>9}{'internal':>9}{'solver%':>8}{'iters':>6}{'fail':>5}"
    )
    L.append(hdr)
    L.append("  " + "-" * (len(hdr) - 2))
    for key, c in res["contenders"].items():
        st, ph = c["step"], c["phases"]

        def med(name: str, ph: dict = ph) -> str:
            if name not in ph or (name == "solver_internal" and ph[name]["max_ms"] == 0.0):
                return "-"  # PIQP reports no run time unless its compute_timings setting is on
            return _f(ph[name]["median_ms"])

        if key.startswith("cvxpy"):
            fe, qpu, svu, svs = "-", med("param_update"), "-", med("solve_call")
            share = ph["solve_call"]["share"]
            label = "cvxpy/osqp (baseline)"
        else:
            fe, qpu, svu, svs = med("front_end"), med("qp_update"), med("solver_update"), med("solver_solve")
            share = ph["solver_solve"]["share"]
            label = key
        iters = _f(c.get("iterations_median"), "{:.0f}") if not key.startswith("cvxpy") else "-"
        L.append(
            f"  {label:<24}{_f(st['median_ms']):>8}{_f(st['p99_ms']):>8}{_f(st['mean_ms']):>8}"
            f"{_f(st['max_ms']):>8}  {fe:>9}{qpu:>8}{svu:>8}{svs:>9}{med('solver_internal'):>9}"
            f"{100 * share:>7.1f}%{iters:>6}{c['not_solved']:>5}"
        )
    L.append("")
    L.append(
        "  front-end = constraint generation etc. (plan - qp.update - qp.solve); qp.upd = TrackingQP.update "
        "(cvxpy: parameter values); sv.upd = data into the solver; sv.solve = the solver call (cvxpy: "
        "prob.solve); internal = the solver's own timer (QPResult.solve_time_s; OSQP: update + solve; '-': "
        "not reported); solver% = sum(sv.solve) / sum(step)"
    )
    for n in res.get("notes", []):
        L.append(f"  note: {n}")
    t = res["targets"]
    L.append("")
    L.append("  targets:")
    L.append(
        f"    osqp median <= {t['osqp_median_target_ms']} ms       {_f(t['osqp_median_ms'])} ms   "
        f"{'PASS' if t['osqp_median_ok'] else 'FAIL'}"
    )
    if "cvxpy_ratio" in t:
        L.append(
            f"    cvxpy / osqp median >= {t['cvxpy_ratio_target']:.0f}x   {t['cvxpy_ratio']:.1f}x   "
            f"{'PASS' if t['cvxpy_ratio_ok'] else 'FAIL'}   (cvxpy step vs full osqp planner step; "
            f"vs the osqp QP part only: {t['cvxpy_ratio_qp_only']:.1f}x)"
        )
    else:
        L.append(f"    cvxpy / osqp median >= {TARGET_CVXPY_RATIO:.0f}x   skipped (no baseline)")
    ag = res.get("agreement")
    if ag:
        L.append(
            f"  first-input agreement (|d delta_0| tol {TOL_DELTA_RAD:.0e} rad, |d a_x0| tol {TOL_AX_MPS2:.0e} "
            "m/s^2; exact = the captured QP on PIQP at eps 1e-9):"
        )
        labels = {
            "same_settings": "cvxpy vs project, both OSQP at the project's eps",
            "formulation": "cvxpy on PIQP eps 1e-9 vs exact",
            "project_vs_exact": "project OSQP vs exact",
            "cvxpy_vs_exact": "cvxpy OSQP vs exact",
        }
        for key in ("same_settings", "formulation", "project_vs_exact", "cvxpy_vs_exact"):
            if key not in ag:
                continue
            a = ag[key]
            L.append(
                f"    {labels[key]:<40} max {a['max_abs_d_delta0_rad']:.2e} rad  {a['max_abs_d_ax0_mps2']:.2e} "
                f"m/s^2   over tol {a['n_over_tol']}/{a['n']} steps"
            )
        if "cvxpy_agreement_ok" in res:
            L.append(
                f"    cvxpy baseline = the project's QP: {'OK' if res['cvxpy_agreement_ok'] else 'MISMATCH'} "
                "(formulation check); differences are OSQP's tolerance, see 'vs exact'"
            )
    if "cvxpy_compile_and_warmup_s" in res:
        L.append(f"  cvxpy compile + warm-up pass: {res['cvxpy_compile_and_warmup_s']:.2f} s")
    if res.get("others"):
        L.append("  other planners (osqp):")
        for name, o in res["others"].items():
            if "skipped" in o:
                L.append(f"    {name:<12} skipped: {o['skipped']}")
            else:
                L.append(
                    f"    {name:<12} median {_f(o['step']['median_ms'])} ms   p99 {_f(o['step']['p99_ms'])} ms"
                    f"   not solved {o['not_solved']}"
                )
    return "\n".join(L)


def format_run(res: dict) -> str:
    """The text report of run.bench_run's result."""
    runs, med = res["runs"], res["median"]
    L = [
        f"ecas bench run: {Path(res['scenario']).name} x {res['repeat']} "
        f"({runs[0]['sim_time_s']:.1f} s simulated per run, {runs[0]['end_reason']}, "
        f"collision {runs[0]['collision']})",
        "",
    ]
    cols = [f"run {i + 1}" for i in range(len(runs))] + ["median"]
    hdr = f"  {'':<24}" + "".join(f"{c:>18}" for c in cols)
    L.append(hdr)
    L.append("  " + "-" * (len(hdr) - 2))
    allr = runs + [med]
    for key, label in RUN_PARTS:
        cells = "".join(f"{r[key]:>9.3f} s {100 * r[key] / r['wall_s']:>5.1f}%" for r in allr)
        L.append(f"  {label:<24}{cells}")
    L.append("  " + "-" * (len(hdr) - 2))
    L.append(f"  {'wall (run_scenario)':<24}" + "".join(f"{r['wall_s']:>9.3f} s {100.0:>5.1f}%" for r in allr))
    L.append(
        f"  {'  of which the loop':<24}"
        + "".join(f"{r['loop_wall_s']:>9.3f} s {100 * r['loop_wall_s'] / r['wall_s']:>5.1f}%" for r in allr)
    )
    L.append(f"  {'planner step median':<24}" + "".join(f"{r['planner_ms_median']:>15.3f} ms" for r in allr))
    L.append(f"  {'real-time factor':<24}" + "".join(f"{r['realtime_factor']:>17.1f}x" for r in allr))
    L.append(f"  {'  end to end':<24}" + "".join(f"{r['realtime_factor_end_to_end']:>17.1f}x" for r in allr))
    L.append("")
    L.append(
        "  real-time factor = simulated time / loop wall time (LoopResult.summary); end to end = over the whole "
        "run_scenario call (SUMO start-up, reference, output writing included)"
    )
    L.append(
        f"  target: real-time factor >= {res['target_realtime_factor']:.0f}   median {med['realtime_factor']:.1f}x"
        f"   {'PASS' if res['realtime_factor_ok'] else 'FAIL'}"
    )
    return "\n".join(L)
