"""`ecas demo`: the closed loop without SUMO.

Analytic road: a 60 m straight, a 60 m clothoid into an arc of R = 750 m curving right (the left
edge is the outer one, as in the paper), two 5 m lanes; the ego in the right lane at 80 km/h; a
stopped vehicle in the ego's lane 120 m ahead. Nominal MPC + torque vectoring on the plant.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ecas.bridge.loop import CoSim
from ecas.bridge.stack import StackConfig, build_stack
from ecas.bridge.world import AnalyticObstacle, AnalyticWorld
from ecas.ego_controller.params import KMH
from ecas.ego_controller.reference import Reference
from ecas.tools.output import check_out_dir, format_summary, write_run
from ecas.tools.progress import Progress


def demo_segments(radius_m: float = 750.0) -> list[tuple[float, float, float]]:
    """The demo road's (length m, curvature at its start 1/m, at its end 1/m) segments (Reference.from_curvature)."""
    k = -1.0 / radius_m  # curving right
    return [(60.0, 0.0, 0.0), (60.0, 0.0, k), (700.0, k, k)]


def demo_reference(radius_m: float = 750.0, lane_width_m: float = 5.0) -> Reference:
    return Reference.from_curvature(
        demo_segments(radius_m), left_width=1.5 * lane_width_m, right_width=0.5 * lane_width_m
    )


def run_demo(
    out: Path,
    planner: str = "nominal",
    solver: str = "osqp",
    tv: bool = True,
    speed_kmh: float = 80.0,
    duration_s: float = 14.0,
    obstacle_s_m: float = 130.0,
    plots: bool = True,
    quiet: bool = False,
) -> dict:
    ref = demo_reference()
    s0 = 10.0
    d = ref.sample(s0)
    cfg = StackConfig(planner=planner, solver=solver, torque_vectoring=tv)
    pl, tvc, plant = build_stack(cfg, float(d["x"]), float(d["y"]), float(d["psi"]), speed_kmh * KMH)
    world = AnalyticWorld(ref, [AnalyticObstacle("lead", obstacle_s_m, 0.0, 0.0)])
    sim = CoSim(world, ref, pl, tvc, plant, cfg.vehicle, cfg.plant)
    bar = Progress(duration_s, "demo", enabled=None if not quiet else False)
    result = sim.run(duration_s, progress=bar)
    bar.close()
    write_run(out, result, ref, f"demo: {planner}/{solver}, TV {'on' if tv else 'off'}", plots=plots)
    return result.summary


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="ecas demo", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--out", type=Path, default=Path("runs/demo"), help="output directory (default runs/demo)")
    ap.add_argument("--planner", default="nominal")
    ap.add_argument("--solver", default="osqp", choices=("osqp", "piqp"))
    ap.add_argument("--tv", dest="tv", action="store_true", default=True, help="torque vectoring on (default)")
    ap.add_argument("--no-tv", dest="tv", action="store_false", help="torque vectoring off")
    ap.add_argument("--speed-kmh", type=float, default=80.0)
    ap.add_argument("--duration", type=float, default=14.0)
    ap.add_argument("--no-plots", action="store_true")
    args = ap.parse_args(argv)
    check_out_dir(args.out)
    s = run_demo(args.out, args.planner, args.solver, args.tv, args.speed_kmh, args.duration, plots=not args.no_plots)
    print(f"ecas demo: {args.out}/summary.json")
    print(format_summary(s))
    return 0
