"""`ecas bench planner | run`: timing benchmarks.

`ecas bench versus TREE [--steps N] [--rounds R] [--out FILE.json]`
  This version's nominal planner against the one of another checkout (e.g. main), both in this process
  on `ecas bench planner`'s recorded sequence, alternating per step: the ratio of the medians
  (tools/bench/versus.py).

`ecas bench planner [--steps N] [--rounds R] [--solvers osqp,piqp] [--no-cvxpy] [--out FILE.json]`
  The nominal MPC (N = 14) on a realistic sequence of planner steps: a closed-loop run on the
  demo road (R = 750 m, 80 km/h) with three obstacles (a stopped car in the ego's lane, a slower
  car ahead in the adjacent lane, a faster car behind in the adjacent lane) is recorded once as
  (EgoState, obstacles) per step; every solver's planner then replays that sequence in the same
  process, step by step alternating between the planners. One sample = one NominalMPC.plan call
  (constraint generation + QP update + solve). The baseline is the same QP written in cvxpy
  (DPP parameters for everything that changes per step, compiled once, OSQP with the project's tolerances and
  warm start), fed with exactly the arguments the project's TrackingQP.update receives.

`ecas bench run [--repeat K] [--out FILE.json]`
  The default SUMO scenario K times: real-time factor and where the wall time goes.

`ecas bench run --against PYTHON [--repeat K] [--modes none,virtual] [--scenario FILE] [--duration S]
[--out FILE.json]`
  Whole-process runs of this checkout and of the one whose venv python is PYTHON, alternating, per
  `--can` mode: real-time factors, process and loop wall times, the components, and the ratios
  (tools/bench/against.py says what the other checkout needs).

`ecas bench can [--cycles N] [--rounds R] [--repeat K] [--no-runs] [--out FILE.json]`
  The CAN layer per 10 ms cycle on both in-process buses, side by side.

`ecas bench road [--repeat K] [--seconds S] [--out FILE.json]`
  The lane-level road model: building it for routes of the road networks, and the road driver's cost
  per planner period at a signalised and a priority junction with traffic (tools/bench/road.py).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from ecas.ego_controller.errors import ConfigError
from ecas.tools.bench.can import bench_can, format_can
from ecas.tools.bench.cvxpy_baseline import CVXPY_HINT, have_cvxpy
from ecas.tools.bench.planner import bench_planner
from ecas.tools.bench.report import format_planner, format_run
from ecas.tools.bench.run import bench_run
from ecas.tools.output import clean_json


def _write_json(path: Path, data: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(clean_json(data), indent=2) + "\n")


def _solvers(text: str) -> tuple[str, ...]:
    from ecas.ego_controller.mpc.solvers import SOLVERS

    out = tuple(s.strip() for s in text.split(",") if s.strip())
    bad = [s for s in out if s not in SOLVERS]
    if bad or not out:
        raise ConfigError(f"--solvers: unknown solver(s) {', '.join(bad) or '(none)'}; allowed: {', '.join(SOLVERS)}")
    return tuple(dict.fromkeys(out))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="ecas bench", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = ap.add_subparsers(dest="what", required=True)
    pp = sub.add_parser("planner", help="planner step time: osqp, piqp and a cvxpy baseline")
    pp.add_argument("--steps", type=int, default=150, help="recorded closed-loop steps (default 150 = 15 s)")
    pp.add_argument("--rounds", type=int, default=5, help="timed replays of the recorded sequence (default 5)")
    pp.add_argument("--solvers", default="osqp,piqp", help="comma-separated (default osqp,piqp)")
    pp.add_argument("--no-cvxpy", action="store_true", help="skip the cvxpy baseline")
    pp.add_argument(
        "--max-obstacles",
        type=int,
        default=None,
        help="obstacle row slots of the QP (default: MPCParams.max_obstacles)",
    )
    pp.add_argument("--out", type=Path, default=None, metavar="FILE.json", help="also write the results as JSON")
    pr = sub.add_parser("run", help="real-time factor of the default SUMO scenario and its time breakdown")
    pr.add_argument("--repeat", type=int, default=None, help="runs (default 3; 5 per mode and side with --against)")
    pr.add_argument(
        "--against",
        default=None,
        metavar="PYTHON",
        help="another checkout's venv python: whole-process runs of both, alternating, with ratios",
    )
    pr.add_argument("--modes", default=None, help="with --against: --can modes, comma-separated (default none,virtual)")
    pr.add_argument("--scenario", type=Path, default=None, help="with --against: the scenario file for both sides")
    pr.add_argument("--duration", type=float, default=None, help="with --against: simulated seconds per run")
    pr.add_argument("--out", type=Path, default=None, metavar="FILE.json", help="also write the results as JSON")
    pc = sub.add_parser(
        "can", help="CAN layer cost per 10 ms cycle; inproc vs virtual; real-time factor --can inproc, virtual, none"
    )
    pc.add_argument("--cycles", type=int, default=3000, help="cycles per round (default 3000)")
    pc.add_argument("--rounds", type=int, default=3, help="rounds (default 3)")
    pc.add_argument("--repeat", type=int, default=1, help="scenario runs per mode (default 1)")
    pc.add_argument("--no-runs", action="store_true", help="skip the scenario runs")
    pc.add_argument("--out", type=Path, default=None, metavar="FILE.json", help="also write the results as JSON")
    pv = sub.add_parser("versus", help="this version's planner step against another checkout's, side by side")
    pv.add_argument("tree", type=Path, help="an ECAS checkout (its ego_controller/ is loaded as the baseline)")
    pv.add_argument("--steps", type=int, default=150, help="recorded closed-loop steps (default 150 = 15 s)")
    pv.add_argument("--rounds", type=int, default=5, help="timed replays of the recorded sequence (default 5)")
    pv.add_argument("--out", type=Path, default=None, metavar="FILE.json", help="also write the results as JSON")
    pd = sub.add_parser("road", help="the lane-level road model: build time per route, cost per planner period")
    pd.add_argument("--repeat", type=int, default=5, help="builds per route (default 5)")
    pd.add_argument("--seconds", type=float, default=30.0, help="simulated seconds per junction (default 30)")
    pd.add_argument("--out", type=Path, default=None, metavar="FILE.json", help="also write the results as JSON")
    args = ap.parse_args(argv)

    if args.what == "planner":
        if args.steps < 1 or args.rounds < 1:
            raise ConfigError("--steps and --rounds must be >= 1")
        solvers = _solvers(args.solvers)
        use_cvxpy = not args.no_cvxpy
        if use_cvxpy and not have_cvxpy():
            print(f"note: cvxpy is not installed, the cvxpy baseline is skipped; install it with: {CVXPY_HINT}")
            use_cvxpy = False
        res = bench_planner(args.steps, args.rounds, solvers, use_cvxpy, args.max_obstacles)
        print(format_planner(res))
    elif args.what == "versus":
        if args.steps < 1 or args.rounds < 1:
            raise ConfigError("--steps and --rounds must be >= 1")
        from ecas.tools.bench.versus import bench_versus, format_versus

        res = bench_versus(args.tree, args.steps, args.rounds)
        print(format_versus(res))
    elif args.what == "road":
        if args.repeat < 1 or not args.seconds > 0:
            raise ConfigError("--repeat must be >= 1 and --seconds > 0")
        from ecas.tools.bench.road import bench_road, format_road

        res = bench_road(args.repeat, args.seconds)
        print(format_road(res))
    elif args.what == "can":
        if args.cycles < 1 or args.rounds < 1 or args.repeat < 1:
            raise ConfigError("--cycles, --rounds and --repeat must be >= 1")
        res = bench_can(args.cycles, args.rounds, args.repeat, not args.no_runs)
        print(format_can(res))
    elif args.against is not None:
        from ecas.tools.bench.against import DEFAULT_MODES, bench_against, format_against

        repeat = 5 if args.repeat is None else args.repeat
        modes = tuple(m.strip() for m in args.modes.split(",") if m.strip()) if args.modes else DEFAULT_MODES
        if repeat < 1 or not modes:
            raise ConfigError("--repeat must be >= 1 and --modes name at least one --can mode")
        if args.duration is not None and not args.duration > 0:
            raise ConfigError(f"--duration: must be > 0, got {args.duration:g}")
        res = bench_against(args.against, repeat, modes, args.scenario, args.duration)
        print(format_against(res))
    else:
        if args.modes or args.scenario or args.duration is not None:
            raise ConfigError("--modes, --scenario and --duration go with --against")
        repeat = 3 if args.repeat is None else args.repeat
        if repeat < 1:
            raise ConfigError("--repeat must be >= 1")
        res = bench_run(repeat)
        print(format_run(res))
    if args.out:
        _write_json(args.out, res)
        print(f"  json: {args.out}")
    return 0
