"""Figures of the vehicle-characteristic manoeuvres: ISO 4138 (steering and side slip over lateral
acceleration, with the understeer-gradient fit) and ISO 7401 (the step steer's time histories)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ecas.ego_controller.params import G_MPS2  # noqa: E402


def iso4138_plot(path: Path, runs: list[dict]) -> Path:
    """delta - L / R and beta over a_y, one line per friction (records of steady_circle.iso4138)."""
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    for res in runs:
        pts = [p for p in res["points"] if p["steady"]]
        ay = np.array([p["ay_mps2"] for p in pts])
        d = np.degrees([p["delta_rad"] - res["wheelbase_m"] / p["radius_m"] for p in pts])
        beta = np.degrees([p["beta_rad"] for p in pts])
        k = res["understeer_gradient_deg_per_g"]
        line = ax1.plot(
            ay, d, "o-", ms=3, label=f"mu {res['mu']:g}: K = {k:.2f} deg/g (fit a_y <= {res['fit_ay_max_mps2']:.1f})"
        )
        sel = ay <= res["fit_ay_max_mps2"]
        if sel.sum() >= 2:
            c = np.polyfit(ay[sel], d[sel], 1)
            xs = np.array([0.0, res["fit_ay_max_mps2"]])
            ax1.plot(xs, np.polyval(c, xs), "--", color=line[0].get_color(), lw=0.8)
        ax2.plot(ay, beta, "o-", ms=3, color=line[0].get_color(), label=f"mu {res['mu']:g}")
    ax1.set_xlabel("lateral acceleration a_y [m/s^2]")
    ax1.set_ylabel("road-wheel angle minus Ackermann, delta - L/R [deg]")
    ax1.set_title(f"ISO 4138 constant radius {runs[0]['radius_target_m']:.0f} m: understeer", fontsize=10)
    ax1.grid(alpha=0.3)
    ax1.legend(fontsize=8)
    ax2.set_xlabel("lateral acceleration a_y [m/s^2]")
    ax2.set_ylabel("side slip at the CG beta [deg]")
    ax2.set_title("side slip", fontsize=10)
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=8)
    for ax in (ax1, ax2):
        ax.axvline(0.8 * G_MPS2, color="0.7", lw=0.6)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def iso7401_plot(path: Path, runs: list[dict]) -> Path:
    """Road-wheel angle, yaw rate and lateral acceleration over time from the step (records of
    step_steer.iso7401 with_series=True), normalised by their steady values, with T_r and T_rmax."""
    fig, axes = plt.subplots(1, len(runs), figsize=(5.5 * len(runs), 4.0), squeeze=False)
    for ax, res in zip(axes[0], runs, strict=True):
        s = res["series"]
        t = np.asarray(s["t"]) - res["steer_50pct_time_s"]
        ax.plot(t, np.asarray(s["delta"]) / res["amplitude_rad"], label="road-wheel angle / step")
        ax.plot(t, np.asarray(s["r"]) / res["steady_yaw_rate_radps"], label="yaw rate / steady")
        ax.plot(t, np.asarray(s["ay"]) / res["steady_ay_mps2"], label="a_y / steady")
        ax.axhline(0.9, color="0.7", lw=0.6)
        ax.axvline(res["yaw_rate_response_time_s"], color="tab:orange", ls=":", lw=0.8)
        ax.axvline(res["yaw_rate_peak_response_time_s"], color="tab:orange", ls="--", lw=0.8)
        ax.set_xlim(-0.3, 2.5)
        ax.set_xlabel("time from 50 % steer [s]")
        ax.set_title(
            f"ISO 7401 step steer, {res['speed_kmh']:.0f} km/h, mu {res['mu']:g}, "
            f"a_y {res['steady_ay_mps2']:.2f} m/s^2\n"
            f"T_r {res['yaw_rate_response_time_s']:.3f} s, T_rmax {res['yaw_rate_peak_response_time_s']:.3f} s, "
            f"overshoot {100 * res['yaw_rate_overshoot']:.1f} %",
            fontsize=9,
        )
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
