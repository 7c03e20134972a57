"""`ecas bench versus TREE`: this version's nominal planner against another version's, side by side in one
process.

TREE is a checkout of ECAS (e.g. `git worktree add` or `git archive` of main); its `ego_controller/`
package is loaded under the name BASELINE_PACKAGE (it imports nothing outside itself), so both planners run
in the same interpreter. The sequence of planner steps is `ecas bench planner`'s (record_scene: the demo
road with a stopped car, a slower car ahead in the other lane and a faster one coming from behind,
recorded once in closed loop by this version); both planners replay it every round, alternating at every
step which one goes first, so that the machine's load falls on both alike. One sample = one plan() call.
The figure is the ratio of the medians (this version / the baseline), per round and over all samples.
"""

from __future__ import annotations

import dataclasses
import gc
import importlib.util
import statistics
import sys
import time
from pathlib import Path
from types import ModuleType
from typing import Any

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.mpc.registry import make_planner
from ecas.ego_controller.params import MPCParams, VehicleParams
from ecas.tools.bench.planner import record_scene
from ecas.tools.bench.samples import Series
from ecas.tools.demo import demo_segments

BASELINE_PACKAGE = "ecas_baseline_ego_controller"


def load_baseline(tree: Path) -> ModuleType:
    """The ego_controller package of the checkout at `tree`, imported as BASELINE_PACKAGE (once per
    process: a second tree is an error)."""
    pkg = tree / "ego_controller"
    init = pkg / "__init__.py"
    if not init.is_file():
        raise ConfigError(f"{tree}: not an ECAS checkout (no ego_controller/__init__.py)")
    loaded = sys.modules.get(BASELINE_PACKAGE)
    if loaded is not None:
        if Path(str(loaded.__file__)).resolve() != init.resolve():
            raise ConfigError(f"{tree}: another baseline ({loaded.__file__}) is already loaded in this process")
        return loaded
    spec = importlib.util.spec_from_file_location(BASELINE_PACKAGE, init, submodule_search_locations=[str(pkg)])
    if spec is None or spec.loader is None:
        raise ConfigError(f"{tree}: cannot load {init}")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[BASELINE_PACKAGE] = mod
    spec.loader.exec_module(mod)
    for sub in ("mpc.registry", "params", "reference", "types"):
        importlib.import_module(f"{BASELINE_PACKAGE}.{sub}")
    return mod


def _convert(obj: Any, cls: type) -> Any:
    """A record of this version (EgoState, Obstacle: NamedTuple or dataclass) as the baseline's class, field by
    field (the fields the baseline's class has)."""
    values = obj._asdict() if hasattr(obj, "_asdict") else dataclasses.asdict(obj)
    names = cls._fields if hasattr(cls, "_fields") else [f.name for f in dataclasses.fields(cls)]
    return cls(**{k: values[k] for k in names if k in values})


def bench_versus(tree: Path, steps: int = 150, rounds: int = 5) -> dict:
    """Both nominal planners (OSQP, the paper's kinematic model, as `ecas bench planner`) on the recorded
    sequence; a JSON-able dict with each one's step series and the ratios of the medians."""
    load_baseline(tree)
    b_params = sys.modules[f"{BASELINE_PACKAGE}.params"]
    b_types = sys.modules[f"{BASELINE_PACKAGE}.types"]
    b_ref_mod = sys.modules[f"{BASELINE_PACKAGE}.reference"]
    b_registry = sys.modules[f"{BASELINE_PACKAGE}.mpc.registry"]
    mpc = MPCParams(slip_model="kinematic", ltv_turn_rad=0.0)
    vehicle = VehicleParams()
    ref, seq, loop = record_scene(steps, mpc, vehicle)
    b_mpc = b_params.MPCParams(slip_model="kinematic", ltv_turn_rad=0.0)
    b_ref = b_ref_mod.Reference.from_curvature(demo_segments(), left_width=7.5, right_width=2.5)
    if abs(float(b_ref.s[-1]) - float(ref.s[-1])) > 1e-6:
        raise ConfigError(f"{tree}: the baseline's demo road differs from this version's")
    b_seq = [(_convert(e, b_types.EgoState), [_convert(o, b_types.Obstacle) for o in obs]) for e, obs in seq]
    contenders = {
        "this": (make_planner("nominal", solver="osqp", vehicle=vehicle, mpc=mpc), ref, seq),
        "baseline": (b_registry.make_planner("nominal", solver="osqp", mpc=b_mpc), b_ref, b_seq),
    }
    names = list(contenders)
    series = {n: Series(f"nominal/osqp ({n})") for n in names}
    per_round: dict[str, list[float]] = {n: [] for n in names}
    pc = time.perf_counter
    for rnd in range(rounds + 1):  # round 0: warm-up, untimed
        for pl, _, _ in contenders.values():
            pl.reset()
        gc.collect()
        times: dict[str, list[float]] = {n: [] for n in names}
        for k in range(len(seq)):
            for n in names[k % 2 :] + names[: k % 2]:
                pl, r, sq = contenders[n]
                ego, obs = sq[k]
                t0 = pc()
                plan = pl.plan(ego, r, obs)
                dt = pc() - t0
                if rnd:
                    times[n].append(dt)
                    series[n].add(dt, not_solved=plan.status != "solved", iterations=plan.iterations)
        if rnd:
            for n in names:
                per_round[n].append(statistics.median(times[n]) * 1e3)
    res: dict = {
        "tree": str(tree),
        "steps": len(seq),
        "rounds": rounds,
        "recording": {"collision": loop["collision"], "min_gap_m": loop["min_gap_m"]},
        "contenders": {n: series[n].summary() for n in names},
        "round_median_ms": per_round,
    }
    ratios = [a / b for a, b in zip(per_round["this"], per_round["baseline"], strict=True)]
    med = {n: res["contenders"][n]["step"]["median_ms"] for n in names}
    res["ratio_of_medians"] = med["this"] / med["baseline"]
    res["round_ratios"] = ratios
    return res


def format_versus(res: dict) -> str:
    lines = [
        f"planner step, this version vs {res['tree']} (nominal/osqp, {res['steps']} steps x {res['rounds']} rounds, "
        "alternating per step)",
        f"{'':>10} {'median ms':>10} {'mean ms':>8} {'p99 ms':>8} {'max ms':>8} {'not solved':>10}",
    ]
    for n, c in res["contenders"].items():
        s = c["step"]
        lines.append(
            f"{n:>10} {s['median_ms']:10.3f} {s['mean_ms']:8.3f} {s['p99_ms']:8.3f} {s['max_ms']:8.3f} "
            f"{c.get('not_solved', 0):10d}"
        )
    rr = ", ".join(f"{r:.2f}" for r in res["round_ratios"])
    lines.append(f"ratio of the medians (this / baseline): {res['ratio_of_medians']:.2f}; per round: {rr}")
    return "\n".join(lines)
