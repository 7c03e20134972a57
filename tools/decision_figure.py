"""The figure of docs/decisions.md: one planner step's candidate manoeuvres and the chosen plan.

`python -m ecas.tools.decision_figure OUT.png`: three 3.5 m lanes, the ego in the middle one at 80 km/h, a
stopped car 40 m ahead (bumper to bumper), a car closing from behind in the left lane and the right lane
free. The nominal planner solves its candidates (stay behind, pass left, pass right); the panels show each
candidate's predicted footprints over the horizon with its cost or why it was rejected, the chosen one
highlighted. matplotlib lives only in tools/.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from ecas.ego_controller.kpi import footprint  # noqa: E402
from ecas.ego_controller.mpc.registry import make_planner  # noqa: E402
from ecas.ego_controller.params import KMH, MPCParams, VehicleParams  # noqa: E402
from ecas.ego_controller.reference import Reference  # noqa: E402
from ecas.ego_controller.types import EgoState, Obstacle  # noqa: E402

LANE_M = 3.5


def _scene() -> tuple[Reference, EgoState, list[Obstacle]]:
    ref = Reference.from_curvature([(600.0, 0.0, 0.0)], left_width=1.5 * LANE_M, right_width=1.5 * LANE_M)
    v = 80.0 * KMH
    veh = VehicleParams()
    s0 = 100.0

    def at(s: float, e_y: float, speed: float, oid: str) -> Obstacle:
        d = ref.sample(s)
        psi = float(d["psi"])
        return Obstacle(
            float(d["x"]) - e_y * math.sin(psi), float(d["y"]) + e_y * math.cos(psi), psi, speed, 4.5, 1.8, oid
        )

    stopped = at(s0 + veh.cg_to_front_bumper_m + 40.0 + 2.25, 0.0, 0.0, "stopped car")
    closing = at(s0 - 12.0, LANE_M, v + 6.0, "closing car")
    d = ref.sample(s0)
    return ref, EgoState(float(d["x"]), float(d["y"]), float(d["psi"]), v), [stopped, closing]


def decision_figure(out: Path) -> Path:
    """Draw the figure to `out` (PNG) and return the path."""
    ref, ego, obstacles = _scene()
    veh, ts = VehicleParams(), MPCParams().ts_s
    pl = make_planner("nominal")
    plan = pl.plan(ego, ref, obstacles)
    dec = plan.info.get("decision", {})
    cands = pl.decider.candidate_states()
    kinds = ["behind", "left", "right"]
    fig, axes = plt.subplots(len(kinds), 1, figsize=(11, 8.5), sharex=True)
    off = veh.cg_to_front_bumper_m - 0.5 * veh.length_m
    x0 = ego.x
    for ax, kind in zip(axes, kinds, strict=True):
        for e in (-1.5, -0.5, 0.5, 1.5):
            ax.axhline(e * LANE_M, color="k", lw=1.5 if abs(e) == 1.5 else 0.6, ls="-" if abs(e) == 1.5 else "--")
        for ob in obstacles:
            for k in range(0, 15, 2):
                ox, oy = ob.at(k * ts)
                fp = footprint(ox, oy, ob.psi, ob.length, ob.width)
                fp[:, 0] -= x0
                ax.add_patch(Polygon(fp, closed=True, fc="tab:red", ec="darkred", alpha=0.15 + 0.05 * (k == 0)))
            ax.annotate(ob.id, (ob.x - x0, ob.y + 1.2), color="darkred", fontsize=8, ha="center")
        states = next((v for k, v in cands.items() if k.split(" ")[0] == kind), None)
        chosen = kind == dec.get("chosen")
        if states is not None:
            colour = "tab:green" if chosen else "tab:blue"
            for k in range(0, states.shape[0], 2):
                x, y, _, psi = states[k]
                fp = footprint(x, y, psi, veh.length_m, veh.width_m, off)
                fp[:, 0] -= x0
                ax.add_patch(Polygon(fp, closed=True, fc=colour, ec=colour, alpha=0.35))
            ax.plot(states[:, 0] - x0, states[:, 1], color=colour, lw=2)
            c = dec.get("candidates", {}).get(kind, {})
            label = f"{kind}: cost {c.get('cost', float('nan')):.0f}" + ("  <- chosen" if chosen else "")
        else:
            label = f"{kind}: rejected ({dec.get('rejected', {}).get(kind, '?')})"
            fp = footprint(ego.x, ego.y, ego.psi, veh.length_m, veh.width_m, off)
            fp[:, 0] -= x0
            ax.add_patch(Polygon(fp, closed=True, fc="grey", ec="k", alpha=0.5))
        ax.set_title(label, fontsize=10, loc="left", color="tab:green" if chosen else "k")
        ax.set_ylim(-6.5, 6.5)
        ax.set_aspect(2.0)
        ax.set_ylabel("y [m]")
    axes[-1].set_xlabel("x from the ego [m] (lateral exaggerated x2)")
    axes[0].set_xlim(-20.0, 70.0)
    fig.suptitle(
        "Candidate manoeuvres of one planner step (nominal/osqp, 80 km/h): "
        "footprints every 0.2 s over the 1.4 s horizon",
        fontsize=11,
    )
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m ecas.tools.decision_figure", description=__doc__)
    ap.add_argument("out", type=Path, help="PNG file to write")
    args = ap.parse_args(argv)
    print(decision_figure(args.out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
