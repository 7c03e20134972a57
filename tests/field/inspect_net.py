"""Inspect a road test network with libsumo: a lane table, alignment checks and a plot.

For every lane of the network it prints length, width, speed, allowed classes and its links (to lane,
via internal lane, state, direction); for every connection it checks that the incoming lane's end, the
internal lanes and the outgoing lane's start meet (gap) and how far the heading turns there (a kink).
The plot draws every lane from its shape (centre line and both borders; internal lanes grey), the
edge ids, and optional zoom windows.

Usage: python tests/field/inspect_net.py NET.net.xml [--png OUT.png] [--zoom=x0,y0,x1,y1 ...]
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import libsumo
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def offset(shape: np.ndarray, d: float) -> np.ndarray:
    """The polyline shifted d to the left (per-vertex normals averaged over the adjacent segments)."""
    if len(shape) < 2:
        return shape
    seg = np.diff(shape, axis=0)
    n = np.stack([-seg[:, 1], seg[:, 0]], axis=1)
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    nv = np.vstack([n[:1], 0.5 * (n[:-1] + n[1:]), n[-1:]])
    nv /= np.maximum(np.linalg.norm(nv, axis=1, keepdims=True), 1e-12)
    return shape + d * nv


def heading(p: tuple, q: tuple) -> float:
    return math.atan2(q[1] - p[1], q[0] - p[0])


def wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def allowed_text(allowed: tuple[str, ...]) -> str:
    """Allowed vehicle classes, short: 'all', the list, or 'road' for the motor-vehicle set."""
    if not allowed:
        return "all"
    if "pedestrian" not in allowed and "passenger" in allowed and len(allowed) > 6:
        return f"road ({len(allowed)} classes, passenger included)"
    return ",".join(allowed)


def internal_chain(via: str) -> list[str]:
    """The internal lanes a link runs through: via and the internal lanes after it (internal junctions:
    an internal lane's one link names the outgoing lane first and the next internal lane as its via)."""
    chain: list[str] = []
    while via and via.startswith(":") and len(chain) < 16:
        chain.append(via)
        nxt = libsumo.lane.getLinks(via)
        via = nxt[0][4] if nxt and nxt[0][4].startswith(":") else ""  # the next internal lane is the via
    return chain


def lane_table(out=sys.stdout) -> list[str]:
    """Print lanes and links; return warnings: gaps > 5 cm between the lanes of a link (incoming lane,
    internal lanes, outgoing lane) and heading jumps > 5 deg where the link goes straight on ('s')."""
    warnings: list[str] = []
    for lane in sorted(libsumo.lane.getIDList()):
        if lane.startswith(":"):
            continue
        sh = libsumo.lane.getShape(lane)
        allowed = libsumo.lane.getAllowed(lane)
        print(
            f"{lane:14s} len {libsumo.lane.getLength(lane):8.2f} w {libsumo.lane.getWidth(lane):4.2f} "
            f"v {libsumo.lane.getMaxSpeed(lane) * 3.6:5.1f} km/h pts {len(sh):3d} "
            f"allowed {allowed_text(allowed)}",
            file=out,
        )
        for link in libsumo.lane.getLinks(lane):
            to, via, state, direction = link[0], link[4], link[5], link[6]
            print(f"    -> {to:14s} via {via:18s} state {state} dir {direction}", file=out)
            chain = [lane] + internal_chain(via) + [to]
            for a, b in zip(chain, chain[1:], strict=False):
                sa, sb = libsumo.lane.getShape(a), libsumo.lane.getShape(b)
                gap = math.dist(sa[-1], sb[0])
                turn = math.degrees(wrap(heading(sb[0], sb[1]) - heading(sa[-2], sa[-1])))
                if gap > 0.05 or (abs(turn) > 5.0 and direction == "s"):
                    warnings.append(f"{a} -> {b}: gap {gap:.2f} m, heading jump {turn:+.1f} deg")
    return warnings


def plot(png: Path, title: str, zooms: list[tuple[float, float, float, float]]) -> None:
    n = 1 + len(zooms)
    fig, axes = plt.subplots(n, 1, figsize=(14, 5 * n), squeeze=False)
    for k, ax in enumerate(axes[:, 0]):
        for lane in libsumo.lane.getIDList():
            sh = np.asarray(libsumo.lane.getShape(lane), dtype=float)
            internal = lane.startswith(":")
            w = libsumo.lane.getWidth(lane)
            col = "0.6" if internal else "k"
            ax.plot(*sh.T, color="tab:orange" if internal else "tab:blue", lw=0.6, ls="--")
            if not internal:
                for d in (-0.5 * w, 0.5 * w):
                    ax.plot(*offset(sh, d).T, color=col, lw=0.8)
            else:
                for d in (-0.5 * w, 0.5 * w):
                    ax.plot(*offset(sh, d).T, color=col, lw=0.4)
        if k == 0:
            for edge in libsumo.edge.getIDList():
                if edge.startswith(":"):
                    continue
                sh = np.asarray(libsumo.lane.getShape(f"{edge}_0"), dtype=float)
                mid = sh[len(sh) // 2] if len(sh) > 2 else sh.mean(axis=0)
                ax.annotate(edge, mid, fontsize=7, color="tab:red")
        else:
            x0, y0, x1, y1 = zooms[k - 1]
            ax.set_xlim(x0, x1)
            ax.set_ylim(y0, y1)
            for lane in libsumo.lane.getIDList():
                sh = libsumo.lane.getShape(lane)
                mid = sh[len(sh) // 2]
                if x0 <= mid[0] <= x1 and y0 <= mid[1] <= y1 and not lane.startswith(":"):
                    ax.annotate(lane, mid, fontsize=6)
        ax.set_aspect("equal", adjustable="datalim" if k == 0 else "box")
        ax.grid(True, lw=0.3)
    axes[0, 0].set_title(title)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("net")
    ap.add_argument("--png")
    ap.add_argument("--zoom", action="append", default=[], help="x0,y0,x1,y1: a window for an extra panel (repeatable)")
    args = ap.parse_args(argv)
    libsumo.start(["sumo", "-n", args.net, "--no-step-log", "true", "--no-warnings", "true"])
    try:
        warnings = lane_table()
        print(f"{len(warnings)} alignment warnings")
        for w in warnings:
            print("  " + w)
        if args.png:
            zooms = [tuple(float(v) for v in z.split(",")) for z in args.zoom]
            plot(Path(args.png), Path(args.net).name, zooms)  # type: ignore[arg-type]
    finally:
        libsumo.close()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
