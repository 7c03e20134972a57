"""The figures of docs/decisions.md: one planner step's candidate manoeuvres and the chosen plan.

`python -m ecas.tools.decision_figure OUT.png [--case NAME]` draws one scene; `--case all OUT_DIR` draws
every case of CASES as OUT_DIR/decisions_<name>.png. The scenes (three 3.5 m lanes, the ego in the middle
one, the planner API; the cases of tests/unit/test_decisions.py):
  closing        80 km/h, a stopped car 40 m ahead, a car closing from behind in the left lane, the right
                 lane free (docs/figures/decisions.png);
  boxed_in       80 km/h, a stopped car 9 m ahead, cars alongside in both other lanes at the ego's speed;
  alongside_left 80 km/h, a car alongside on the left, the right lane free, a stopped car 25 m ahead;
  alongside_right_9m  80 km/h, a car alongside on the right, the left lane free, a stopped car 9 m ahead;
  standstill     the ego stopped 24 m behind a stopped car (two 5 m lanes), the other lane free.
The nominal planner solves its candidates (stay behind, pass left, pass right); the panels show each
candidate's predicted footprints over the horizon with its cost or why it was rejected, the chosen one
highlighted. matplotlib lives only in tools/.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable
from pathlib import Path
from typing import NamedTuple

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


def _at(ref: Reference, s: float, e_y: float, speed: float, oid: str) -> Obstacle:
    d = ref.sample(s)
    psi = float(d["psi"])
    return Obstacle(float(d["x"]) - e_y * math.sin(psi), float(d["y"]) + e_y * math.cos(psi), psi, speed, 4.5, 1.8, oid)


class Scene(NamedTuple):
    ref: Reference
    ego: EgoState
    obstacles: list[Obstacle]
    title: str
    lane_m: float = LANE_M
    lanes: int = 3
    v_ref_mps: float | None = None  # the planner's speed reference (None: the ego's speed, the paper's)


def _three_lanes(kmh: float, gap_m: float, others: list[tuple[float, float, float, str]], title: str) -> Scene:
    """The ego in the middle lane at kmh, a stopped car gap_m ahead (bumper to bumper), and others as
    (s from the ego's CG m, e_y m, speed above the ego's m/s, id)."""
    ref = Reference.from_curvature([(600.0, 0.0, 0.0)], left_width=1.5 * LANE_M, right_width=1.5 * LANE_M)
    v, veh, s0 = kmh * KMH, VehicleParams(), 100.0
    obs = [_at(ref, s0 + veh.cg_to_front_bumper_m + gap_m + 2.25, 0.0, 0.0, "stopped car")]
    obs += [_at(ref, s0 + ds, ey, v + dv, oid) for ds, ey, dv, oid in others]
    d = ref.sample(s0)
    return Scene(ref, EgoState(float(d["x"]), float(d["y"]), float(d["psi"]), v), obs, title)


def _standstill() -> Scene:
    """The ego at standstill 24 m behind a stopped car on two 5 m lanes (ego in the right one), the left lane
    free (where tests/unit/test_decisions.py's ego comes to a stop behind it)."""
    ref = Reference.from_curvature([(600.0, 0.0, 0.0)], left_width=7.5, right_width=2.5)
    veh, s0 = VehicleParams(), 100.0
    stopped = _at(ref, s0 + veh.cg_to_front_bumper_m + 24.0 + 2.25, 0.0, 0.0, "stopped car")
    d = ref.sample(s0)
    ego = EgoState(float(d["x"]), float(d["y"]), float(d["psi"]), 0.0)
    return Scene(ref, ego, [stopped], "at standstill behind a stopped car, the left lane free", 5.0, 2, 50.0 * KMH)


CASES: dict[str, Callable[[], Scene]] = {
    "closing": lambda: _three_lanes(
        80.0, 40.0, [(-12.0, LANE_M, 6.0, "closing car")], "80 km/h, stopped car 40 m ahead, a car closing on the left"
    ),
    "boxed_in": lambda: _three_lanes(
        80.0,
        9.0,
        [(0.0, LANE_M, 0.0, "alongside left"), (0.0, -LANE_M, 0.0, "alongside right")],
        "boxed in at 80 km/h: stopped car 9 m ahead, cars alongside on both sides",
    ),
    "alongside_left": lambda: _three_lanes(
        80.0, 25.0, [(0.0, LANE_M, 0.0, "alongside left")], "80 km/h, car alongside left, stopped car 25 m ahead"
    ),
    "alongside_right_9m": lambda: _three_lanes(
        80.0, 9.0, [(0.0, -LANE_M, 0.0, "alongside right")], "80 km/h, car alongside right, stopped car 9 m ahead"
    ),
    "standstill": _standstill,
}


def decision_figure(out: Path, case: str = "closing") -> Path:
    """Draw the figure of CASES[case] to `out` (PNG) and return the path."""
    sc = CASES[case]()
    ref, ego, obstacles = sc.ref, sc.ego, sc.obstacles
    veh, ts = VehicleParams(), MPCParams().ts_s
    pl = make_planner("nominal", v_ref_mps=sc.v_ref_mps)
    for _ in range(3 if ego.vx == 0.0 else 1):  # at standstill: the steps after the stop (warm-started)
        plan = pl.plan(ego, ref, obstacles)
    dec = plan.info.get("decision", {})
    cands = pl.decider.candidate_states()
    kinds = ["behind", "left", "right"]
    fig, axes = plt.subplots(len(kinds), 1, figsize=(11, 8.5), sharex=True)
    off = veh.cg_to_front_bumper_m - 0.5 * veh.length_m
    x0 = ego.x
    for ax, kind in zip(axes, kinds, strict=True):
        right = -(0.5 if sc.lanes == 2 else 1.5) * sc.lane_m
        for i in range(sc.lanes + 1):
            edge = i in (0, sc.lanes)
            ax.axhline(right + i * sc.lane_m, color="k", lw=1.5 if edge else 0.6, ls="-" if edge else "--")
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
        ax.set_ylim(right - 1.0, right + sc.lanes * sc.lane_m + 1.0)
        ax.set_aspect(2.0)
        ax.set_ylabel("y [m]")
    axes[-1].set_xlabel("x from the ego [m] (lateral exaggerated x2)")
    axes[0].set_xlim(-20.0, 70.0)
    why = dec.get("why", "")
    fig.suptitle(
        f"Candidate manoeuvres of one planner step (nominal/osqp), {sc.title}\n"
        f"footprints every 0.2 s over the 1.4 s horizon; chosen: {dec.get('chosen', '-')} ({why})",
        fontsize=10,
    )
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m ecas.tools.decision_figure", description=__doc__)
    ap.add_argument("out", type=Path, help="PNG file to write (with --case all: a directory)")
    ap.add_argument("--case", default="closing", choices=[*CASES, "all"], help="the scene (default closing)")
    args = ap.parse_args(argv)
    if args.case == "all":
        for name in CASES:
            print(decision_figure(args.out / f"decisions_{name}.png", name))
    else:
        print(decision_figure(args.out, args.case))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
