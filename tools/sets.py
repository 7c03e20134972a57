"""`ecas sets [--out DIR] [--speed-kmh V] [--spread S]`: the tube MPC's sets (paper figure "poly":
state and input polyhedra and their tightened versions).

Writes, for the speed band whose centre is nearest to V (default: the band at RobustParams.v_nom,
80 km/h):
  DIR/states.png   projections of X (state box) and X_bar = X (-) Z on the pairs of states
                   (x, y), (y, psi), (v_x, psi), with Z centred on X_bar's corner for scale;
  DIR/inputs.png   U and U_bar = U (-) K Z in the (delta, a_x) plane;
  DIR/tube.png     W and Z in the (y, psi) plane (the only plane in which they have extent);
  DIR/sets.json    the band's figures (LPV speeds, K, alpha, s, W box and vertices, support values of
                   Z and K Z in the axis directions, X, X_bar, U, U_bar) and a table of every band.
Bad parameters (e.g. a spread that makes the tightened sets empty) give `error: ...` and exit 2.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np

from ecas.ego_controller.params import KMH, MPCParams, VehicleParams
from ecas.ego_controller.planner_params import RobustParams
from ecas.ego_controller.robust_sets import STATE_NAMES, STATE_UNITS, TubeKey, band_centres, tube_sets
from ecas.tools.outdir import check_out_dir


def compute(robust: RobustParams, mpc: MPCParams, vehicle: VehicleParams, v_mps: float | None = None) -> dict:
    """{"band": the chosen band's TubeSets, "bands": [summary rows of every band]}."""
    bands = band_centres(robust)
    v = robust.v_nom_mps if v_mps is None else v_mps
    vc = float(bands[int(np.argmin(np.abs(np.log(bands) - math.log(max(v, 1e-3)))))])
    rows = []
    for b in bands:
        t = tube_sets(TubeKey(float(b), vehicle, mpc, robust))
        rows.append(
            {
                "v_c_mps": float(b),
                "lpv_mps": [float(t.speeds[0]), float(t.speeds[-1])],
                "alpha": t.Z.alpha,
                "s": t.Z.s,
                "z_y_m": float(t.z_hi[1]),
                "z_psi_rad": float(t.z_hi[3]),
                "delta_max_rad": float(t.u_hi[0]),
                "delta_bar_max_rad": float(t.ubar_hi[0]),
            }
        )
    return {"band": tube_sets(TubeKey(vc, vehicle, mpc, robust)), "bands": rows}


def _box(ax, lo, hi, **kw):
    from matplotlib.patches import Rectangle

    ax.add_patch(Rectangle((lo[0], lo[1]), hi[0] - lo[0], hi[1] - lo[1], **kw))


def _poly(ax, pts, **kw):
    from matplotlib.patches import Polygon

    if len(pts) >= 3:
        c = pts.mean(axis=0)
        order = np.argsort(np.arctan2(pts[:, 1] - c[1], pts[:, 0] - c[0]))
        ax.add_patch(Polygon(pts[order], closed=True, **kw))
    else:
        ax.plot(pts[:, 0], pts[:, 1], **{k: v for k, v in kw.items() if k in ("color", "label")})


def plot(out: Path, ts) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    paths = []
    label = (
        f"band v_c = {ts.key.v_c_mps:.2f} m/s (LPV {ts.speeds[0]:.2f} .. {ts.speeds[-1]:.2f} m/s, J = {ts.speeds.size})"
    )
    pairs = [(0, 1), (1, 3), (2, 3)]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6))
    for ax, (i, j) in zip(axes, pairs, strict=True):
        _box(ax, ts.x_lo[[i, j]], ts.x_hi[[i, j]], fill=False, ec="tab:blue", lw=2, label="X")
        _box(
            ax,
            ts.xbar_lo[[i, j]],
            ts.xbar_hi[[i, j]],
            fc="tab:orange",
            alpha=0.35,
            ec="tab:orange",
            label="X_bar = X (-) Z",
        )
        zv = ts.Z.vertices[:, [i, j]] + ts.xbar_hi[[i, j]]  # Z at X_bar's corner: it fills the gap to X
        _poly(ax, zv, fc="tab:green", alpha=0.5, ec="tab:green", label="Z (at X_bar's corner)")
        ax.set_xlabel(f"{STATE_NAMES[i]} [{STATE_UNITS[i]}]")
        ax.set_ylabel(f"{STATE_NAMES[j]} [{STATE_UNITS[j]}]")
        pad_i = 0.08 * (ts.x_hi[i] - ts.x_lo[i])
        pad_j = 0.08 * (ts.x_hi[j] - ts.x_lo[j])
        ax.set_xlim(ts.x_lo[i] - pad_i, ts.x_hi[i] + pad_i)
        ax.set_ylim(ts.x_lo[j] - pad_j, ts.x_hi[j] + pad_j)
        ax.grid(alpha=0.3)
    axes[0].legend(loc="lower right", fontsize=8)
    fig.suptitle(f"State constraints X and tightened X_bar (paper fig. poly); {label}")
    fig.tight_layout()
    p = out / "states.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    paths.append(p)

    fig, ax = plt.subplots(figsize=(6.5, 5))
    _box(ax, ts.u_lo, ts.u_hi, fill=False, ec="tab:blue", lw=2, label="U")
    _box(ax, ts.ubar_lo, ts.ubar_hi, fc="tab:orange", alpha=0.35, ec="tab:orange", label="U_bar = U (-) K Z")
    kz = ts.Z.vertices @ ts.K.T
    _poly(ax, kz, fc="tab:green", alpha=0.5, ec="tab:green", label="K Z")
    ax.set_xlabel("delta [rad]")
    ax.set_ylabel("a_x [m/s^2]")
    ax.set_xlim(1.15 * ts.u_lo[0], 1.15 * ts.u_hi[0])
    ax.set_ylim(ts.u_lo[1] - 1.0, ts.u_hi[1] + 1.0)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title(f"Inputs U and U_bar\n{label}", fontsize=9)
    fig.tight_layout()
    p = out / "inputs.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    paths.append(p)

    fig, ax = plt.subplots(figsize=(6.5, 5))
    _poly(
        ax,
        ts.Z.vertices[:, [1, 3]],
        fc="tab:green",
        alpha=0.4,
        ec="tab:green",
        label=f"Z (alpha = {ts.Z.alpha:.4f}, s = {ts.Z.s})",
    )
    _poly(ax, ts.W[:, [1, 3]], fc="tab:red", alpha=0.6, ec="tab:red", label="W")
    az = ts.Z.vertices @ ts.A_K.T
    w_pts = (az[:, None, [1, 3]] + ts.W[None, :, [1, 3]]).reshape(-1, 2)
    ax.plot(w_pts[:, 0], w_pts[:, 1], ".", ms=1.5, color="k", alpha=0.3, label="A_K Z (+) W (vertex sums)")
    ax.set_xlabel("e_y [m]")
    ax.set_ylabel("e_psi [rad]")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title(f"Disturbance set W and RPI set Z in the (y, psi) plane\n{label}", fontsize=9)
    fig.tight_layout()
    p = out / "tube.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    paths.append(p)
    return paths


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="ecas sets", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--out", type=Path, default=Path("runs/sets"), help="output directory (default runs/sets)")
    ap.add_argument("--speed-kmh", type=float, default=None, help="speed whose band is plotted (default 80 km/h)")
    ap.add_argument("--spread", type=float, default=None, help="LPV speed spread (default RobustParams: 0.2)")
    args = ap.parse_args(argv)
    check_out_dir(args.out)
    rp = RobustParams()
    if args.spread is not None:
        s = args.spread
        ratio = rp.band_ratio if s <= 0 or s >= 1 else min(rp.band_ratio, max((1 + s) / (1 - s), 1.01))
        rp = RobustParams(speed_spread=s, band_ratio=ratio)
    res = compute(rp, MPCParams(), VehicleParams(), None if args.speed_kmh is None else args.speed_kmh * KMH)
    ts = res["band"]
    paths = plot(args.out, ts)
    data = {
        "robust_params": {k: getattr(rp, k) for k in rp.__dataclass_fields__},
        "band": ts.summary(),
        "bands": res["bands"],
    }
    (args.out / "sets.json").write_text(json.dumps(data, indent=2) + "\n")
    s = ts.summary()
    print(f"ecas sets: {args.out}/sets.json, " + ", ".join(p.name for p in paths))
    print(
        f"  band v_c = {s['v_c_mps']:.2f} m/s, LPV speeds {', '.join(f'{v:.2f}' for v in s['lpv_speeds_mps'])} m/s; "
        f"alpha = {s['alpha']:.4f}, s = {s['s']}, rho(A_K) = {s['rho_A_K']:.3f}"
    )
    print(
        f"  W box: y +-{s['W_box']['hi'][1]:.4f} m, psi +-{s['W_box']['hi'][3]:.5f} rad; "
        f"Z: y +-{s['Z_support']['+e_i'][1]:.3f} m, psi +-{s['Z_support']['+e_i'][3]:.4f} rad; "
        f"K Z: delta +-{s['KZ_support']['+e_j'][0]:.4f} rad"
    )
    print(
        f"  U_bar: |delta| <= {s['U_bar']['hi'][0]:.4f} rad (U: {s['U']['hi'][0]:.4f}); X_bar: |e_y| <= "
        f"{s['X_bar']['hi'][1]:.3f} m, |e_psi| <= {s['X_bar']['hi'][3]:.4f} rad"
    )
    return 0
