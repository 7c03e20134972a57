"""Figures of a run (the paper's trajectory and time-series figures). matplotlib lives only here."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from ecas.bridge.engine_records import TRACE_COLUMNS  # noqa: E402
from ecas.ego_controller.kpi import footprint  # noqa: E402


def _col(trace, name):
    return trace[:, TRACE_COLUMNS.index(name)]


def _road_frame(ref, x, y):
    """Project (x, y) points onto the reference: (s, e_y) for a straightened road view."""
    s_out, e_out = np.empty(len(x)), np.empty(len(x))
    hint = None
    for i, (a, b) in enumerate(zip(x, y, strict=True)):
        p = ref.project(float(a), float(b), 0.0, s_hint=hint)
        hint = p.s
        s_out[i], e_out[i] = p.s, p.e_y
    return s_out, e_out


OFF_CORRIDOR_M = 5.0  # m, road users farther than this beyond the corridor's edges are left out of the plot


def trajectory_plot(path: Path, result, ref, title: str = "", vehicle=None) -> Path:
    """The road straightened along the reference (s horizontal, e_y vertical, exaggerated): road edges,
    lane lines, the ego's path with footprints every second, the obstacles' paths and footprints;
    a second panel shows the same in the fixed x-y frame."""
    from ecas.ego_controller.params import VehicleParams

    v = vehicle or VehicleParams()
    tr = result.trace
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(12, 7.5), gridspec_kw={"height_ratios": [1.2, 1]})
    s, ey = _col(tr, "s"), _col(tr, "ey")
    s_lo, s_hi = max(s.min() - 20, ref.s[0]), min(s.max() + 20, ref.s[-1])
    m = (ref.s >= s_lo) & (ref.s <= s_hi)
    ax1.fill_between(ref.s[m], -ref.right_width[m], ref.left_width[m], color="0.92", zorder=0)
    ax1.plot(ref.s[m], ref.left_width[m], "k-", lw=1.2)
    ax1.plot(ref.s[m], -ref.right_width[m], "k-", lw=1.2)
    ax1.plot(ref.s[m], np.zeros(m.sum()), "k--", lw=0.6, alpha=0.5, label="reference (ego lane centre)")
    lane_w = 2.0 * float(np.median(ref.right_width[m]))
    k = 1
    while k * lane_w - 0.5 * lane_w < float(np.max(ref.left_width[m])) - 0.1:
        ax1.plot(ref.s[m], np.full(m.sum(), k * lane_w - 0.5 * lane_w), color="0.5", ls=(0, (6, 6)), lw=0.8)
        k += 1
    ax1.plot(s, ey, color="tab:blue", lw=1.8, label="ego CG")
    t = _col(tr, "t")
    co = v.cg_to_front_bumper_m - 0.5 * v.length_m
    for ti in np.arange(np.ceil(t[0]), t[-1], 1.0):
        i = int(np.searchsorted(t, ti))
        if i >= len(t):
            break
        fp = footprint(_col(tr, "x")[i], _col(tr, "y")[i], _col(tr, "psi")[i], v.length_m, v.width_m, co)
        fs, fe = _road_frame(ref, fp[:, 0], fp[:, 1])
        ax1.add_patch(Polygon(np.column_stack([fs, fe]), closed=True, fc="tab:blue", alpha=0.25, ec="tab:blue"))
        fp = np.asarray(fp)
        ax2.add_patch(Polygon(fp, closed=True, fc="tab:blue", alpha=0.25, ec="tab:blue"))
    for oid, pts in result.obstacle_paths.items():
        arr = np.asarray(pts)
        os_, oe = _road_frame(ref, arr[:, 1], arr[:, 2])
        # on the ego's corridor only (vehicles on ramps or other roads would land far off it)
        near = (oe <= np.interp(os_, ref.s, ref.left_width) + OFF_CORRIDOR_M) & (
            oe >= -np.interp(os_, ref.s, ref.right_width) - OFF_CORRIDOR_M
        )
        keep = (os_ >= s_lo) & (os_ <= s_hi) & near
        if not keep.any():
            continue
        ax1.plot(os_[keep], oe[keep], color="tab:red", lw=1.0, alpha=0.7)
        for j in np.linspace(0, len(arr) - 1, min(len(arr), 6)).astype(int):
            if not keep[j]:
                continue
            fp = footprint(arr[j, 1], arr[j, 2], arr[j, 3], arr[j, 4], arr[j, 5])
            fs, fe = _road_frame(ref, fp[:, 0], fp[:, 1])
            ax1.add_patch(Polygon(np.column_stack([fs, fe]), closed=True, fc="tab:red", alpha=0.35, ec="tab:red"))
            ax2.add_patch(Polygon(np.asarray(fp), closed=True, fc="tab:red", alpha=0.35, ec="tab:red"))
        ax1.annotate(oid, (os_[keep][0], oe[keep][0]), fontsize=7, color="tab:red")
    ax1.set_xlim(s_lo, s_hi)
    ax1.set_xlabel("s along the reference [m]")
    ax1.set_ylabel("lateral e_y [m]")
    ax1.set_title((title + "  " if title else "") + "road straightened along the reference (lateral exaggerated)")
    ax1.legend(loc="upper right", fontsize=8)
    le, re = ref.edges()
    ax2.plot(le[m, 0], le[m, 1], "k-", lw=1)
    ax2.plot(re[m, 0], re[m, 1], "k-", lw=1)
    ax2.plot(_col(tr, "x"), _col(tr, "y"), color="tab:blue", lw=1.5)
    ax2.set_aspect("equal", adjustable="datalim")
    ax2.set_xlabel("x [m]")
    ax2.set_ylabel("y [m]")
    ax2.set_title("fixed frame")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def timeseries_plot(path: Path, result, title: str = "") -> Path:
    """delta, a_x, speed, e_y, e_psi, M_z against time (the paper's time-series figures)."""
    tr = result.trace
    t = _col(tr, "t")
    panels = [
        ("delta", "road-wheel angle delta [rad]", [("delta", "actual"), ("delta_cmd", "planned")]),
        ("ax", "a_x [m/s^2]", [("ax", "actual"), ("ax_cmd", "planned")]),
        ("vx", "speed [km/h]", [("vx", "actual"), ("v_cmd", "planned")]),
        ("ey", "lateral error e_y [m]", [("ey", "")]),
        ("epsi", "heading error e_psi [rad]", [("epsi", "")]),
        ("mz", "torque-vectoring yaw moment M_z [N m]", [("mz", "")]),
    ]
    fig, axes = plt.subplots(len(panels), 1, figsize=(10, 12), sharex=True)
    for ax, (_, label, series) in zip(axes, panels, strict=True):
        for col, name in series:
            y = _col(tr, col) * (3.6 if col in ("vx", "v_cmd") else 1.0)
            ax.plot(t, y, lw=1.2, label=name or None, ls="-" if name != "planned" else "--")
        ax.set_ylabel(label, fontsize=8)
        ax.grid(alpha=0.3)
        if len(series) > 1:
            ax.legend(fontsize=7, loc="upper right")
    axes[-1].set_xlabel("time [s]")
    if title:
        axes[0].set_title(title)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def run_plots(out: Path, result, ref, title: str = "") -> dict:
    out.mkdir(parents=True, exist_ok=True)
    return {
        "trajectory": trajectory_plot(out / "trajectory.png", result, ref, title),
        "timeseries": timeseries_plot(out / "timeseries.png", result, title),
    }


def iso3888_2_plot(path: Path, runs: list[dict]) -> Path:
    """ISO 3888-2: the cones (touched ones red), the track limits, best_line and the ego's path with its
    footprint every 0.2 s, one panel per run (`manoeuvres.iso3888_run.iso3888_2(..., with_path=True)`)."""
    from matplotlib.patches import Circle

    fig, axes = plt.subplots(len(runs), 1, figsize=(11, 2.6 * len(runs)), squeeze=False)
    for ax, r in zip(axes[:, 0], runs, strict=True):
        for sec in r["course"]:
            for yl in (sec["right_m"], sec["left_m"]):
                ax.plot([sec["x0_m"], sec["x1_m"]], [yl, yl], color="0.6", lw=0.8)
        touched = set(r["touched"])
        for j, (cx, cy) in enumerate(r["cone_xy"]):
            ax.add_patch(Circle((cx, cy), r["cone_radius_m"], color="tab:red" if j in touched else "tab:orange"))
        ax.plot(r["line"]["x"], r["line"]["y"], "--", color="tab:green", lw=1.0, label="the line (reference)")
        px, py, ppsi = (np.asarray(r["path"][k]) for k in ("x", "y", "psi"))
        ax.plot(px, py, color="tab:blue", lw=1.2, label="ego CG")
        veh = r["vehicle"]
        for i in range(0, px.size, 20):
            fp = footprint(px[i], py[i], ppsi[i], veh["length_m"], veh["width_m"], veh["centre_offset_m"])
            ax.add_patch(Polygon(fp, closed=True, fill=False, ec="tab:blue", lw=0.4, alpha=0.6))
        verdict = (
            "PASS"
            if r["pass"]
            else f"FAIL, {r['cones_touched']} cones touched" + ("" if r["finished_course"] else ", course not finished")
        )
        ax.set_title(
            f"ISO 3888-2 at {r['speed_kmh']:.0f} km/h, torque vectoring "
            f"{'on' if r['torque_vectoring'] else 'off'}: {verdict} (closest "
            f"{'n/a' if r['min_cone_gap_m'] is None else format(r['min_cone_gap_m'], '+.2f')} m)",
            fontsize=9,
        )
        ax.set_xlim(-15.0, 76.0)
        seen = py[(px >= -15.0) & (px <= 76.0)]
        ax.set_ylim(
            min(-3.0, float(seen.min()) - 1.5) if seen.size else -3.0,
            max(7.5, float(seen.max()) + 1.5) if seen.size else 7.5,
        )
        ax.set_aspect("equal")
        ax.set_ylabel("y [m]")
        ax.legend(loc="upper right", fontsize=7)
    axes[-1, 0].set_xlabel("x [m] (0: entry of section 1)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
