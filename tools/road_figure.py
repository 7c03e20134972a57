"""The road model's figure for docs/road-model.md: SUMO's lanes, the ego's fitted reference and its
corridor on two of the shipped road networks (a motorway merge with a lane drop; an urban grid route
with a forced lane change and a left turn).

    .venv/bin/python -m ecas.tools.road_figure docs/figures/road-model.png
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ecas.bridge.sumo import SumoWorld  # noqa: E402
from ecas.sumo_nets import data_path  # noqa: E402

PANELS = (
    (
        "motorway_ramps/motorway_ramps.net.xml",
        ["ramp_in", "m1", "m2", "m3"],
        0,
        25.0,
        (900.0, 1750.0),
        "on-ramp: the acceleration lane ends, the ego changes left (one change, planned ahead)",
    ),
    (
        "urban_grid/urban_grid.net.xml",
        ["left1A1", "A1B1", "B1C1", "C1C2"],
        1,
        13.9,
        (250.0, 500.0),
        "urban grid: to the left-turn lane, then the turn (equal axes)",
    ),
)


def _panel(ax, net: str, route: list[str], lane: int, v: float, xlim, title: str) -> None:
    with SumoWorld(str(data_path("roads", net)), ()) as sw:
        road = sw.ego_road(route, lane, 0.0, v)
        g = road.geometry
        shapes = []
        for e in sw.network.edges:
            for i in range(sw.network.n_lanes(e)):
                info = sw.network.lane(f"{e}_{i}")
                shapes.append((np.asarray(info.shape), info.allows()))
    for sh, ok in shapes:
        ax.plot(sh[:, 0], sh[:, 1], color="0.80" if ok else "0.90", lw=0.8, zorder=1)
    nx, ny = -np.sin(g.psi), np.cos(g.psi)
    ax.fill(
        np.concatenate([g.xy[:, 0] + g.left_width_m * nx, (g.xy[:, 0] - g.right_width_m * nx)[::-1]]),
        np.concatenate([g.xy[:, 1] + g.left_width_m * ny, (g.xy[:, 1] - g.right_width_m * ny)[::-1]]),
        color="tab:blue",
        alpha=0.12,
        lw=0,
        zorder=0,
        label="corridor (the lanes the constraints may use)",
    )
    ax.plot(g.xy[:, 0], g.xy[:, 1], color="tab:red", lw=1.6, zorder=3, label="the ego's reference")
    for ch in g.changes:
        for s_m, mk in ((ch.start_s, "o"), (ch.end_s, "s")):
            p = g.xy[int(np.searchsorted(g.s, s_m))]
            ax.plot(p[0], p[1], mk, color="tab:red", ms=5, zorder=4)
    if xlim is not None:
        m = (g.xy[:, 0] >= xlim[0]) & (g.xy[:, 0] <= xlim[1])
        ax.set_xlim(*xlim)
        y0, y1 = g.xy[m, 1].min() - 12.0, g.xy[m, 1].max() + 12.0
        ax.set_ylim(y0, y1)
        if y1 - y0 > 0.25 * (xlim[1] - xlim[0]):
            ax.set_aspect("equal")
    else:
        ax.set_xlim(g.xy[:, 0].min() - 15.0, g.xy[:, 0].max() + 15.0)
        ax.set_ylim(g.xy[:, 1].min() - 15.0, g.xy[:, 1].max() + 15.0)
        ax.set_aspect("equal")
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")


def road_figure(path: Path) -> Path:
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.4), gridspec_kw={"width_ratios": [1.5, 1.0]})
    for ax, panel in zip(axes, PANELS, strict=True):
        _panel(ax, *panel)
    axes[0].legend(loc="lower right", fontsize=8)
    fig.suptitle(
        "Lane-level road model: SUMO's lanes (grey), the fitted reference (red; o/s: a lane change's "
        "start and end), the corridor (blue)",
        fontsize=10,
    )
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


if __name__ == "__main__":
    print(road_figure(Path(sys.argv[1] if len(sys.argv) > 1 else "docs/figures/road-model.png")))
