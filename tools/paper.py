"""`ecas paper --out DIR [--quick] [--workers N]`: the paper's two experiments in one command.

One documented parameter set for every run (the defaults of ecas.ego_controller.params; no per-case
tuning to force agreement):
1. R = 750 m, high friction (mu = 1), a stopped lead vehicle, 60/65/70/75/80 km/h x the planners,
   torque vectoring on;
2. mu = 0.4, 75 km/h, R = 500..750 m in 50 m steps x the planners x torque vectoring on and off.
Writes table_speed.csv, table_radius.csv, claims.md and the figures into DIR (the runs themselves
in DIR/runs/<experiment>/cases/). The lateral / heading errors compared with the paper's are, as
the paper's, between the generated (planned) and the actual trajectory over the manoeuvre
(max_abs_track_ey_m, max_abs_track_epsi_rad: every plan against the actual path over its whole
horizon, kpi.PlanTracker; the one-step errors max_abs_plan_ey_m, small by construction against a plan
restarted every period, are kept beside them); the errors to the lane centre (max_abs_ey_m) include the
lane change itself, the ones after the manoeuvre (max_abs_ey_after_m) do not. IACA_delta is compared
as a steering-wheel angle (iaca_delta_sw_rad, VehicleParams.steering_ratio), as the paper's values
can only be.
`--quick` runs a reduced grid (60/80 km/h; R = 500/750 m).
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import time
from pathlib import Path

import numpy as np

from ecas.ego_controller.mpc.registry import available_planners
from ecas.sumo_nets import data_path
from ecas.tools.outdir import check_out_dir
from ecas.tools.sweep import Case, Sweep, run_sweep

SCENARIOS = data_path("scenarios")
PAPER = data_path("paper")
SPEEDS = (60.0, 65.0, 70.0, 75.0, 80.0)
RADII = (500, 550, 600, 650, 700, 750)


def _read_paper(name: str) -> list[dict]:
    with (PAPER / name).open() as f:
        return list(csv.DictReader(ln for ln in f if not ln.startswith("#")))


def _cases(experiment: str, planners, speeds, radii) -> list[Case]:
    cases = []
    if experiment == "speed":
        for pl in planners:
            for v in speeds:
                ov = {"controller.planner": pl, "ego.speed_kmh": v, "controller.torque_vectoring": True}
                cases.append(Case(f"speed-{pl}-{int(v)}", ov))
    else:
        for pl in planners:
            for r in radii:
                for tv in (True, False):
                    ov = {
                        "controller.planner": pl,
                        "sumo.net": f"../curve_r{r}.net.xml",
                        "road.friction": 0.4,
                        "ego.speed_kmh": 75.0,
                        "controller.torque_vectoring": tv,
                    }
                    cases.append(Case(f"radius-{pl}-{r}-{'tv' if tv else 'notv'}", ov))
    return cases


def _summaries(out: Path, cases: list[Case]) -> dict[str, dict]:
    res = {}
    for c in cases:
        p = out / "cases" / c.id / "summary.json"
        if p.exists():
            res[c.id] = json.loads(p.read_text())
    return res


def _fmt(v) -> str:
    if v is None:
        return ""
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def write_tables(out: Path, planners, speeds, radii, s_speed: dict, s_radius: dict) -> tuple[list, list]:
    paper_speed = {(r["planner"], float(r["speed_kmh"])): r for r in _read_paper("paper_table_speed.csv")}
    paper_radius = {(r["planner"], int(r["radius_m"])): r for r in _read_paper("paper_table_radius.csv")}
    rows_s = []
    for pl in planners:
        for v in speeds:
            s = s_speed.get(f"speed-{pl}-{int(v)}", {})
            pp = paper_speed.get((pl, v), {})
            rows_s.append(
                {
                    "planner": pl,
                    "speed_kmh": v,
                    "iaca_delta_rad": s.get("iaca_delta_rad"),
                    "iaca_delta_sw_rad": s.get("iaca_delta_sw_rad"),
                    "iaca_ax_mps2": s.get("iaca_ax_mps2"),
                    "max_abs_ey_m": s.get("max_abs_ey_m"),
                    "max_abs_track_ey_m": s.get("max_abs_track_ey_m"),
                    "max_abs_plan_ey_m": s.get("max_abs_plan_ey_m"),
                    "max_abs_ey_after_m": s.get("max_abs_ey_after_m"),
                    "min_gap_m": s.get("min_gap_m"),
                    "collision": s.get("collision"),
                    "paper_iaca_delta_rad": pp.get("iaca_delta_rad"),
                    "paper_iaca_ax_mps2": pp.get("iaca_ax_mps2"),
                }
            )
    rows_r = []
    for pl in planners:
        for r in radii:
            for tv in (True, False):
                s = s_radius.get(f"radius-{pl}-{r}-{'tv' if tv else 'notv'}", {})
                pp = paper_radius.get((pl, r), {}) if tv else {}
                rows_r.append(
                    {
                        "planner": pl,
                        "radius_m": r,
                        "torque_vectoring": tv,
                        "iaca_mz_nm": s.get("iaca_mz_nm"),
                        "ey_max_m": s.get("max_abs_track_ey_m"),
                        "epsi_max_rad": s.get("max_abs_track_epsi_rad"),
                        "ey_plan_step_m": s.get("max_abs_plan_ey_m"),
                        "ey_after_m": s.get("max_abs_ey_after_m"),
                        "epsi_after_rad": s.get("max_abs_epsi_after_rad"),
                        "ey_max_whole_run_m": s.get("max_abs_ey_m"),
                        "max_abs_beta_rad": s.get("max_abs_beta_rad"),
                        "loss_of_control": (s.get("loss_of_control") or {}).get("kind"),
                        "collision": s.get("collision"),
                        "paper_iaca_mz_nm": pp.get("iaca_mz_nm"),
                        "paper_ey_max_m": pp.get("ey_max_m"),
                        "paper_epsi_max_rad": pp.get("epsi_max_rad"),
                    }
                )
    for name, rows in (("table_speed.csv", rows_s), ("table_radius.csv", rows_r)):
        with (out / name).open("w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            for row in rows:
                w.writerow({k: _fmt(v) for k, v in row.items()})
    return rows_s, rows_r


def _num(x):
    try:
        v = float(x)
        return v if math.isfinite(v) else None
    except (TypeError, ValueError):
        return None


def _verdict(ok: bool | None) -> str:
    return "n/a" if ok is None else ("holds" if ok else "does not hold")


def write_claims(out: Path, planners, speeds, radii, rows_s, rows_r) -> list[dict]:
    """claims.md: C1..C9 of sumo_nets/paper/paper_claims.md, the paper's figure, ours, and the verdict."""

    def sp(pl, key):
        return [(r["speed_kmh"], _num(r[key])) for r in rows_s if r["planner"] == pl]

    def rd(pl, key, tv=True):
        return [(r["radius_m"], _num(r[key])) for r in rows_r if r["planner"] == pl and r["torque_vectoring"] == tv]

    def ok_all(vals):
        vals = [v for v in vals if v is not None]
        return all(vals) if vals else None

    claims = []
    have = set(planners)
    # C1: all avoid at 60..80 km/h
    coll = [r["collision"] for r in rows_s]
    claims.append(
        (
            "C1",
            "all planners avoid the lead vehicle at 60..80 km/h, R = 750 m, high friction",
            "no collision",
            f"collisions: {sum(1 for c in coll if c is True)} of {len(coll)} runs",
            ok_all([c is False for c in coll]),
        )
    )
    # C2: IACA_delta does not rise with speed
    c2 = []
    txt = []
    for pl in planners:
        v = [x for _, x in sp(pl, "iaca_delta_sw_rad")]
        if None not in v and len(v) > 1:
            c2.append(v[-1] <= v[0] * 1.05)
            txt.append(f"{pl}: {v[0]:.4f} -> {v[-1]:.4f} rad (steering wheel)")
    claims.append(
        (
            "C2",
            "IACA_delta falls (does not rise) as speed rises, every planner",
            "nominal 0.1207 -> 0.0918 rad (60 -> 80 km/h)",
            "; ".join(txt),
            ok_all(c2),
        )
    )
    # C3: robust least longitudinal effort (~40 % below)
    if {"robust", "nominal"} <= have:
        rob = dict(sp("robust", "iaca_ax_mps2"))
        nom = dict(sp("nominal", "iaca_ax_mps2"))
        off = dict(sp("offset_free", "iaca_ax_mps2")) if "offset_free" in have else {}
        res = [rob[v] < nom[v] and (v not in off or rob[v] < off[v]) for v in rob if rob[v] and nom.get(v)]
        txt = ", ".join(f"{int(v)}: {rob[v]:.3f} vs {nom[v]:.3f}" for v in rob if rob[v] and nom.get(v))
        claims.append(
            (
                "C3",
                "robust MPC needs the least longitudinal effort (IACA_ax ~40 % below the others)",
                "robust 1.31 vs nominal 1.67 m/s^2 at 80 km/h",
                f"robust vs nominal: {txt}",
                ok_all(res),
            )
        )
    else:
        claims.append(
            (
                "C3",
                "robust MPC needs the least longitudinal effort",
                "robust 1.31 vs nominal 1.67 m/s^2",
                "robust planner not run",
                None,
            )
        )
    # C4: offset-free smallest max e_y (at 80 km/h)
    if "offset_free" in have:
        at80 = {pl: dict(sp(pl, "max_abs_track_ey_m")).get(max(speeds)) for pl in planners}
        best = min((v, pl) for pl, v in at80.items() if v is not None)[1] if any(at80.values()) else None
        claims.append(
            (
                "C4",
                "offset-free MPC tracks best (smallest max lateral error)",
                "80 km/h: nominal 0.34, offset-free 0.18, robust 0.28 m",
                ", ".join(f"{pl} {v:.3f} m" for pl, v in at80.items() if v is not None),
                None if best is None else best == "offset_free",
            )
        )
    else:
        claims.append(
            (
                "C4",
                "offset-free MPC tracks best",
                "nominal 0.34, offset-free 0.18, robust 0.28 m",
                "offset-free planner not run",
                None,
            )
        )
    # C5: max e_y grows with speed
    c5, txt = [], []
    for pl in planners:
        v = [x for _, x in sp(pl, "max_abs_track_ey_m")]
        if None not in v and len(v) > 1:
            c5.append(v[-1] >= v[0])
            txt.append(f"{pl}: {v[0]:.3f} -> {v[-1]:.3f} m")
    claims.append(
        (
            "C5",
            "max lateral error grows with speed (60 -> 80 km/h)",
            "grows for every planner",
            "; ".join(txt),
            ok_all(c5),
        )
    )
    # C6: robust keeps the largest margin
    gaps = {pl: [x for _, x in sp(pl, "min_gap_m") if x is not None] for pl in planners}
    if "robust" in have and all(gaps.values()):
        mean_gap = {pl: float(np.mean(g)) for pl, g in gaps.items()}
        claims.append(
            (
                "C6",
                "robust MPC keeps the largest safety margin to the lead vehicle",
                "qualitative (trajectory figure)",
                ", ".join(f"{pl} {g:.2f} m" for pl, g in mean_gap.items()),
                max(mean_gap, key=mean_gap.get) == "robust",
            )
        )
    else:
        claims.append(
            ("C6", "robust MPC keeps the largest safety margin", "qualitative", "robust planner not run", None)
        )

    # C7: R = 500, mu 0.4: without TV e_y > 1 m (unstable), with TV in lane
    def unstable(pl, tv):
        r = next(
            (x for x in rows_r if x["planner"] == pl and x["torque_vectoring"] == tv and x["radius_m"] == min(radii)),
            None,
        )
        if r is None or r["collision"] is None:
            return None
        ey, beta = _num(r["ey_max_m"]), _num(r["max_abs_beta_rad"])
        # the loss-of-control monitor's side slip or heading detection: the run then ends in the MRM, which
        # cuts short the spin that the other two signs would show
        monitor = r.get("loss_of_control") in ("sideslip", "heading")
        return bool(r["collision"] or ey is None or ey > 1.0 or (beta is not None and beta > 0.15) or monitor)

    res = [None if unstable(pl, False) is None else (unstable(pl, False) and not unstable(pl, True)) for pl in planners]
    claims.append(
        (
            "C7",
            f"R = {min(radii)} m, mu = 0.4, 75 km/h: without TV the vehicle loses stability "
            "(e_y > 1 m); with TV every planner stays in its lane",
            "without TV > 1 m; with TV nominal 0.37, offset-free 0.27, robust 0.48 m",
            "; ".join(
                f"{pl}: lost stability without TV {unstable(pl, False)}, with TV {unstable(pl, True)}"
                for pl in planners
            )
            + " (lost = collision, lateral error to the plan > 1 m, |beta| > 0.15 rad, or the loss-of-control "
            "monitor's side-slip / heading detection)",
            ok_all(res),
        )
    )
    # C8: with TV, max errors grow as the radius shrinks
    c8, txt = [], []
    for pl in planners:
        e = dict(rd(pl, "ey_max_m"))
        if e.get(min(radii)) is not None and e.get(max(radii)) is not None:
            c8.append(e[min(radii)] >= e[max(radii)])
            txt.append(f"{pl}: e_y {e[max(radii)]:.3f} (R {max(radii)}) -> {e[min(radii)]:.3f} m (R {min(radii)})")
    claims.append(
        (
            "C8",
            "with TV, max lateral and heading errors grow as the radius shrinks (750 -> 500 m)",
            "nominal 0.214 -> 0.3745 m",
            "; ".join(txt),
            ok_all(c8),
        )
    )
    # C9: robust least IACA_Mz at every radius
    if "robust" in have:
        mz = {pl: dict(rd(pl, "iaca_mz_nm")) for pl in planners}
        res = [
            mz["robust"][r] == min(mz[pl][r] for pl in planners)
            for r in radii
            if all(mz[pl].get(r) is not None for pl in planners)
        ]
        claims.append(
            (
                "C9",
                "robust MPC needs the least torque-vectoring yaw moment at every radius",
                "robust 287-327 N m vs nominal 506-568 N m",
                "; ".join(
                    f"R {r}: " + ", ".join(f"{pl} {mz[pl].get(r, float('nan')):.0f}" for pl in planners) for r in radii
                ),
                ok_all(res),
            )
        )
    else:
        claims.append(
            ("C9", "robust MPC needs the least yaw moment", "robust 287-327 N m", "robust planner not run", None)
        )
    lines = [
        "# The paper's claims against our runs",
        "",
        "Our plant is ECAS's two-track model with Pacejka tyres, not IPG CarMaker, and our weights are one "
        "documented set (ego_controller/params.py) for every run: the paper's numbers are not expected to be "
        "matched, the direction of each claim is what is checked.",
        "",
        "| claim | statement | paper | ours | verdict |",
        "|---|---|---|---|---|",
    ]
    out_claims = []
    for cid, stmt, paper, ours, ok in claims:
        lines.append(f"| {cid} | {stmt} | {paper} | {ours} | {_verdict(ok)} |")
        out_claims.append({"claim": cid, "holds": ok, "ours": ours})
    lines += [
        "",
        "Where a claim does not hold, the likely reasons: our plant (Magic Formula tyres per axle, "
        "understeering) is not CarMaker's car, whose parameters the paper does not publish; the nominal "
        "planner predicts with the dynamic single-track model (MPCParams.slip_model auto) while the "
        "offset-free and robust planners keep the paper's kinematic one, so a comparison between the "
        "planners also compares their prediction models; our planner weights and time gap (t_gap 1.8 s) are "
        "chosen for this plant, not the paper's (unpublished) ones; the steering values of the paper "
        "(IACA_delta ~0.1 rad at 80 km/h) are far above what a 2.64 m wheelbase car can use at 80 km/h "
        "(0.05 rad already gives ~9 m/s^2), so they are compared as steering-wheel angles "
        "(iaca_delta_sw_rad, road-wheel angle times VehicleParams.steering_ratio). The lateral and heading "
        "errors are the paper's tracking errors: every plan against the actual path over its whole horizon "
        "within the manoeuvre (max_abs_track_ey_m).",
    ]
    (out / "claims.md").write_text("\n".join(lines) + "\n")
    return out_claims


def write_figures(out: Path, planners, speeds, radii, rows_s, rows_r, run_speed: Path, run_radius: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figs = []
    colours = {"nominal": "tab:green", "offset_free": "tab:orange", "robust": "tab:gray"}
    # 1. trajectories of the planners at the highest speed, in road coordinates
    fig, ax = plt.subplots(figsize=(11, 4))
    for pl in planners:
        p = run_speed / "cases" / f"speed-{pl}-{int(max(speeds))}" / "trace.csv"
        if p.exists():
            tr = np.genfromtxt(p, delimiter=",", names=True)
            ax.plot(tr["s"], tr["ey"], color=colours.get(pl), label=pl)
    ax.axhline(2.5, color="0.5", ls="--", lw=0.8)
    ax.axhline(7.5, color="k", lw=1)
    ax.axhline(-2.5, color="k", lw=1)
    ax.set_xlabel("s [m]")
    ax.set_ylabel("e_y [m]")
    ax.set_title(f"trajectories at {max(speeds):.0f} km/h, R = 750 m (stopped lead in the ego lane)")
    ax.legend()
    figs.append(out / "trajectories.png")
    fig.tight_layout()
    fig.savefig(figs[-1], dpi=100)
    plt.close(fig)
    # 2. IACA bars against speed
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    w = 0.8 / max(len(planners), 1)
    for k, key in enumerate(("iaca_delta_sw_rad", "iaca_ax_mps2")):
        for j, pl in enumerate(planners):
            vals = [_num(r[key]) or 0.0 for r in rows_s if r["planner"] == pl]
            axes[k].bar(np.arange(len(speeds)) + j * w, vals, w, color=colours.get(pl), label=pl)
        axes[k].set_xticks(np.arange(len(speeds)) + w * (len(planners) - 1) / 2, [f"{v:.0f}" for v in speeds])
        axes[k].set_xlabel("speed [km/h]")
        axes[k].set_ylabel(key)
    axes[0].legend()
    figs.append(out / "iaca_speed.png")
    fig.tight_layout()
    fig.savefig(figs[-1], dpi=100)
    plt.close(fig)
    # 3. e_y and e_psi against radius with and without TV; 4. IACA_Mz bars
    fig, axes = plt.subplots(1, 3, figsize=(15, 4))
    for pl in planners:
        for tv, ls in ((True, "-"), (False, "--")):
            rr = [r for r in rows_r if r["planner"] == pl and r["torque_vectoring"] == tv]
            axes[0].plot(
                [r["radius_m"] for r in rr],
                [_num(r["ey_max_m"]) for r in rr],
                ls,
                color=colours.get(pl),
                label=f"{pl} TV {'on' if tv else 'off'}",
            )
            axes[1].plot([r["radius_m"] for r in rr], [_num(r["epsi_max_rad"]) for r in rr], ls, color=colours.get(pl))
    for j, pl in enumerate(planners):
        rr = [r for r in rows_r if r["planner"] == pl and r["torque_vectoring"]]
        axes[2].bar(
            np.arange(len(radii)) + j * w,
            [_num(r["iaca_mz_nm"]) or 0.0 for r in rr],
            w,
            color=colours.get(pl),
            label=pl,
        )
    axes[2].set_xticks(np.arange(len(radii)) + w * (len(planners) - 1) / 2, [str(r) for r in radii])
    for a, lab in zip(axes, ("max |e_y| [m]", "max |e_psi| [rad]", "IACA_Mz [N m] (TV on)"), strict=True):
        a.set_xlabel("radius [m]")
        a.set_ylabel(lab)
    axes[0].legend(fontsize=7)
    figs.append(out / "radius.png")
    fig.tight_layout()
    fig.savefig(figs[-1], dpi=100)
    plt.close(fig)
    # 5. speed and heading time series at 75 km/h (or the closest speed run)
    v_ts = 75.0 if 75.0 in speeds else max(speeds)
    fig, axes = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    for pl in planners:
        p = run_speed / "cases" / f"speed-{pl}-{int(v_ts)}" / "trace.csv"
        if p.exists():
            tr = np.genfromtxt(p, delimiter=",", names=True)
            axes[0].plot(tr["t"], tr["vx"] * 3.6, color=colours.get(pl), label=pl)
            axes[1].plot(tr["t"], tr["psi"], color=colours.get(pl))
    axes[0].set_ylabel("speed [km/h]")
    axes[1].set_ylabel("heading psi [rad]")
    axes[1].set_xlabel("t [s]")
    axes[0].legend()
    axes[0].set_title(f"speed and heading at {v_ts:.0f} km/h")
    figs.append(out / "speed_heading.png")
    fig.tight_layout()
    fig.savefig(figs[-1], dpi=100)
    plt.close(fig)
    return figs


def run_paper(out: Path, quick: bool = False, workers: int | None = None, planners=None, progress=None) -> dict:
    t0 = time.perf_counter()
    planners = tuple(planners or available_planners())
    speeds = (60.0, 80.0) if quick else SPEEDS
    radii = (500, 750) if quick else RADII
    out.mkdir(parents=True, exist_ok=True)
    base_speed = SCENARIOS / "curve_r750_mu10.toml"
    base_radius = SCENARIOS / "curve_r750_mu04.toml"
    c_speed = _cases("speed", planners, speeds, radii)
    c_radius = _cases("radius", planners, speeds, radii)
    run_speed, run_radius = out / "runs" / "speed", out / "runs" / "radius"
    st1 = run_sweep(Sweep(base_speed, base_speed, {}, tuple(c_speed), 600.0), run_speed, workers, progress=progress)
    st2 = run_sweep(Sweep(base_radius, base_radius, {}, tuple(c_radius), 600.0), run_radius, workers, progress=progress)
    rows_s, rows_r = write_tables(
        out, planners, speeds, radii, _summaries(run_speed, c_speed), _summaries(run_radius, c_radius)
    )
    claims = write_claims(out, planners, speeds, radii, rows_s, rows_r)
    figs = write_figures(out, planners, speeds, radii, rows_s, rows_r, run_speed, run_radius)
    wall = time.perf_counter() - t0
    n = len(c_speed) + len(c_radius)
    return {
        "runs": n,
        "failed": st1["failed"] + st2["failed"],
        "wall_s": wall,
        "per_run_s": wall / max(n, 1),
        "planners": planners,
        "claims": claims,
        "figures": [str(f) for f in figs],
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="ecas paper", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--out", type=Path, default=Path("runs/paper"))
    ap.add_argument("--quick", action="store_true", help="reduced grid (60/80 km/h; R = 500/750 m)")
    ap.add_argument("--workers", type=int, default=None)
    args = ap.parse_args(argv)
    check_out_dir(args.out)
    res = run_paper(args.out, args.quick, args.workers)
    print(
        f"ecas paper: {res['runs']} runs ({res['failed']} failed) with planners {', '.join(res['planners'])} in "
        f"{res['wall_s']:.1f} s ({res['per_run_s']:.2f} s per run, wall / runs) -> {args.out}"
    )
    for c in res["claims"]:
        print(f"  {c['claim']}: {_verdict(c['holds'])}")
    return 0
