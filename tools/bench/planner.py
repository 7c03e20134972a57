"""`ecas bench planner`: the nominal MPC (N = 14) on a realistic sequence of planner steps.

A closed-loop run on the demo road (R = 750 m, 80 km/h) with three obstacles (a stopped car in the
ego's lane, a slower car ahead in the adjacent lane, a faster car behind in the adjacent lane) is
recorded once as (EgoState, obstacles) per step; every solver's planner then replays that sequence in
the same process, step by step alternating between the planners. One sample = one NominalMPC.plan
call (constraint generation + QP update + solve). The baseline is the same QP written in cvxpy
(cvxpy_baseline.py), fed with exactly the arguments the project's TrackingQP.update receives.
"""

from __future__ import annotations

import gc
import inspect
import math
import time
import warnings
from collections.abc import Sequence
from typing import Any

import numpy as np

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.mpc.base import Plan, Planner
from ecas.ego_controller.params import KMH, MPCParams, VehicleParams
from ecas.ego_controller.reference import Reference
from ecas.ego_controller.types import EgoState, Obstacle, StopLine
from ecas.tools.bench.cvxpy_baseline import CVXPY_HINT, CvxpyMPC, have_cvxpy
from ecas.tools.bench.samples import Series

TARGET_OSQP_MEDIAN_MS = 0.5
TARGET_CVXPY_RATIO = 10.0
TOL_DELTA_RAD = 1e-3
TOL_AX_MPS2 = 1e-2


# ------------------------------------------------------------------------------- the scene
SCENE = (
    "demo road (60 m straight, 60 m clothoid, R = 750 m right), two 5 m lanes; ego at s = 10 m, "
    "80 km/h, right lane; obstacles: stopped car in the ego lane at s = 130 m, car at 50 km/h in the "
    "left lane at s = 90 m, car at 90 km/h in the left lane at s = 0 m (behind)"
)


def _scene_obstacles() -> list:
    from ecas.bridge.world import AnalyticObstacle

    return [
        AnalyticObstacle("stopped", 130.0, 0.0, 0.0),
        AnalyticObstacle("slow_left", 90.0, 5.0, 50.0 * KMH),
        AnalyticObstacle("behind_left", 0.0, 5.0, 90.0 * KMH),
    ]


class _Recorder:
    """A planner wrapper for the closed loop: records (EgoState, obstacles) of every step."""

    def __init__(self, planner: Planner) -> None:
        self._planner = planner
        self.steps: list[tuple[EgoState, list[Obstacle]]] = []

    def __getattr__(self, name: str) -> Any:
        return getattr(self._planner, name)

    def plan(self, ego: EgoState, ref: Reference, obstacles: list[Obstacle], stops: Sequence[StopLine] = ()) -> Plan:
        self.steps.append((ego, list(obstacles)))
        return self._planner.plan(ego, ref, obstacles, stops=stops)


def record_scene(
    steps: int, mpc: MPCParams, vehicle: VehicleParams
) -> tuple[Reference, list[tuple[EgoState, list[Obstacle]]], dict]:
    """Closed loop with the plant (nominal/osqp + torque vectoring) for `steps` planner periods.
    Returns (reference, [(EgoState, [Obstacle])], loop summary)."""
    from ecas.bridge.loop import CoSim
    from ecas.bridge.stack import StackConfig, build_stack
    from ecas.bridge.world import AnalyticWorld
    from ecas.tools.demo import demo_reference

    ref = demo_reference()
    d = ref.sample(10.0)
    cfg = StackConfig(planner="nominal", solver="osqp", torque_vectoring=True, vehicle=vehicle, mpc=mpc)
    pl, tvc, plant = build_stack(cfg, float(d["x"]), float(d["y"]), float(d["psi"]), 80.0 * KMH)
    rec = _Recorder(pl)
    world = AnalyticWorld(ref, _scene_obstacles(), step_s=mpc.ts_s)
    sim = CoSim(world, ref, rec, tvc, plant, cfg.vehicle, cfg.plant)
    result = sim.run(steps * mpc.ts_s + 1e-9)
    return ref, rec.steps, result.summary


# ------------------------------------------------------------------------------ the probe
class _Probe:
    """Times the phases of a NominalMPC step by wrapping (as instance attributes) its
    TrackingQP's update/solve and the solver backend's update/solve. With `capture`, keeps a copy
    of every TrackingQP.update argument list and the QP solution (the cvxpy baseline's input)."""

    def __init__(self, planner: Any, capture: bool = False) -> None:
        self.planner = planner
        self.capture = capture
        self.captured: list[tuple[int, dict, np.ndarray | None]] = []  # (step, update arguments, QP solution)
        self.step = -1  # set by the caller before each plan call
        self.t_update = self.t_qpsolve = self.t_sv_update = self.t_sv_solve = self.t_internal = 0.0
        qp = planner.qp
        sv = qp.solver
        self._sig = inspect.signature(qp.update)
        self._orig = (qp.update, qp.solve, sv.update, sv.solve)
        o_update, o_solve, o_sv_update, o_sv_solve = self._orig
        pc = time.perf_counter

        def update(*args: Any, **kwargs: Any) -> None:
            t0 = pc()
            o_update(*args, **kwargs)
            self.t_update += pc() - t0
            if self.capture:
                bound = self._sig.bind(*args, **kwargs).arguments
                self.captured.append(
                    (self.step, {k: np.array(v) if isinstance(v, np.ndarray) else v for k, v in bound.items()}, None)
                )

        def solve(*args: Any, **kwargs: Any) -> Any:
            t0 = pc()
            res = o_solve(*args, **kwargs)
            self.t_qpsolve += pc() - t0
            if self.capture and self.captured:
                a, k, _ = self.captured[-1]
                self.captured[-1] = (a, k, None if res.x is None else np.array(res.x))
            return res

        def sv_update(*args: Any, **kwargs: Any) -> None:
            t0 = pc()
            o_sv_update(*args, **kwargs)
            self.t_sv_update += pc() - t0

        def sv_solve(*args: Any, **kwargs: Any) -> Any:
            t0 = pc()
            res = o_sv_solve(*args, **kwargs)
            self.t_sv_solve += pc() - t0
            self.t_internal += res.solve_time_s
            return res

        qp.update, qp.solve, sv.update, sv.solve = update, solve, sv_update, sv_solve

    def reset(self) -> None:
        self.t_update = self.t_qpsolve = self.t_sv_update = self.t_sv_solve = self.t_internal = 0.0

    def remove(self) -> None:
        qp = self.planner.qp
        for obj, name in ((qp, "update"), (qp, "solve"), (qp.solver, "update"), (qp.solver, "solve")):
            obj.__dict__.pop(name, None)


class _Agreement:
    """Max first-input differences per comparison, and how many steps exceed the tolerance."""

    def __init__(self) -> None:
        self.d: dict[str, list[tuple[float, float]]] = {}

    def add(self, key: str, u0: np.ndarray, u0_ref: np.ndarray) -> None:
        self.d.setdefault(key, []).append((abs(float(u0[0] - u0_ref[0])), abs(float(u0[1] - u0_ref[1]))))

    def summary(self) -> dict:
        out = {}
        for key, v in self.d.items():
            a = np.asarray(v)
            over = (a[:, 0] > TOL_DELTA_RAD) | (a[:, 1] > TOL_AX_MPS2)
            out[key] = {
                "n": len(v),
                "max_abs_d_delta0_rad": float(a[:, 0].max()),
                "max_abs_d_ax0_mps2": float(a[:, 1].max()),
                "p99_abs_d_ax0_mps2": float(np.percentile(a[:, 1], 99)),
                "n_over_tol": int(over.sum()),
            }
        return out


# ------------------------------------------------------------------------ bench planner
def _make(name: str, solver: str, vehicle: VehicleParams, mpc: MPCParams) -> Any:
    from ecas.ego_controller.mpc.registry import make_planner

    return make_planner(name, solver=solver, vehicle=vehicle, mpc=mpc)


def bench_planner(
    steps: int = 150,
    rounds: int = 5,
    solvers: tuple[str, ...] | list[str] = ("osqp", "piqp"),
    use_cvxpy: bool = True,
    max_obstacles: int | None = None,
    others: bool = True,
) -> dict:
    """Records the scene once, then replays it `rounds` times (plus one untimed warm-up round)
    for each solver's nominal MPC (and the cvxpy baseline), alternating the contenders at every
    step. Returns a JSON-able dict of the results."""
    with warnings.catch_warnings():
        # cvxpy warns on every "optimal_inaccurate" solve; those are counted in the table instead
        warnings.filterwarnings("ignore", message="Solution may be inaccurate")
        return _bench_planner(steps, rounds, tuple(solvers), use_cvxpy, max_obstacles, others)


def _bench_planner(
    steps: int,
    rounds: int,
    solvers: tuple[str, ...],
    use_cvxpy: bool,
    max_obstacles: int | None,
    others: bool,
) -> dict:
    # the paper's kinematic model: the cvxpy baseline and the exact-optimum replica build its 4-state QP
    # (the nominal planner's default, slip_model "auto", predicts with the dynamic single-track model) with
    # one (A_d, B_d) pair: no per-step (turning) matrices either (the bench's road does not turn by
    # ltv_turn_rad within a horizon anyway)
    mpc = MPCParams(slip_model="kinematic", ltv_turn_rad=0.0)
    if max_obstacles is not None:
        mpc = mpc.with_(max_obstacles=max_obstacles)
    vehicle = VehicleParams()
    t0 = time.perf_counter()
    ref, seq, loop = record_scene(steps, mpc, vehicle)
    t_rec = time.perf_counter() - t0
    n_obs_seen = [len(obs) for _, obs in seq]
    res: dict = {
        "scene": SCENE,
        "steps": len(seq),
        "rounds": rounds,
        "horizon": mpc.horizon,
        "rows_per_step": 2 + mpc.max_obstacles,
        "max_obstacles": mpc.max_obstacles,
        "obstacles_in_scene": max(n_obs_seen) if n_obs_seen else 0,
        "recording": {
            "wall_s": t_rec,
            "collision": loop["collision"],
            "min_gap_m": loop["min_gap_m"],
            "planner_status": loop["planner_status"],
        },
        "contenders": {},
        "notes": [],
    }

    planners = {s: _make("nominal", s, vehicle, mpc) for s in solvers}
    probes = {s: _Probe(p, capture=(s == "osqp")) for s, p in planners.items()}
    series = {s: Series(f"nominal/{s}") for s in solvers}

    cvx = None
    cvx_series = None
    if use_cvxpy and not have_cvxpy():
        res["notes"].append(f"cvxpy is not installed: baseline skipped ({CVXPY_HINT})")
        use_cvxpy = False
    ref_probe = probes.get("osqp")
    if use_cvxpy and ref_probe is None:
        res["notes"].append("cvxpy baseline needs the osqp planner (its TrackingQP data): skipped")
        use_cvxpy = False

    # warm-up round (untimed): sets the solvers up, fills caches, captures the QP data for cvxpy
    for s, p in planners.items():
        p.reset()
        for k, (ego, obs) in enumerate(seq):
            probes[s].step = k
            p.plan(ego, ref, obs)
    # step index -> (TrackingQP.update arguments, the project's QP solution) of the warm-up round
    cap: dict[int, tuple[dict, np.ndarray | None]] = {}
    if ref_probe is not None:
        ref_probe.capture = False
        cap = {k: (kw, x) for k, kw, x in ref_probe.captured}
    # the exact optimum of every captured QP (the project's TrackingQP on PIQP at eps 1e-9): tells
    # solver tolerance (the project's OSQP tolerances in both runs) apart from a difference in the formulation
    exact: dict[int, np.ndarray] = {}
    if cap:
        from ecas.ego_controller.mpc.qp import TrackingQP

        pl0 = planners["osqp"]
        tq = TrackingQP(pl0.horizon, pl0.rows_per_step, "piqp", eps=1e-9, max_iter=500)
        for k, (kw, _) in cap.items():
            tq.update(**kw)
            r = tq.solve()
            if r.status == "solved":
                exact[k] = tq.unpack(r.x)[0][0]
    agree = _Agreement()
    if ref_probe is not None:
        for k, (_, x) in cap.items():
            if x is not None and k in exact:
                agree.add("project_vs_exact", planners["osqp"].qp.unpack(x)[0][0], exact[k])
    if use_cvxpy:
        if len(cap) != len(seq):
            res["notes"].append(
                f"cvxpy: {len(seq) - len(cap)} step(s) without a QP (planner fallback) are not part of the baseline"
            )
        if cap:
            first = next(iter(cap.values()))[0]
            hz, H = planners["osqp"].horizon, planners["osqp"].rows_per_step
            check = CvxpyMPC(hz, H, first["q_w"])
            for k, (kw, _) in cap.items():  # formulation check: cvxpy's problem solved to eps 1e-9
                check.set_params(**kw)
                st, u, _ = check.solve_exact()
                if st == "optimal" and k in exact:
                    agree.add("formulation", u[0], exact[k])
            cvx = CvxpyMPC(hz, H, first["q_w"])
            tc = time.perf_counter()
            for kw, _ in cap.values():  # compile + warm-up pass at the benchmark settings
                cvx.set_params(**kw)
                cvx.solve()
            res["cvxpy_compile_and_warmup_s"] = time.perf_counter() - tc
            cvx_series = Series("cvxpy/osqp (baseline)")
        else:
            use_cvxpy = False
    pc = time.perf_counter

    names = list(planners)
    for _rnd in range(rounds):
        for p in planners.values():
            p.reset()
        gc.collect()
        for k, (ego, obs) in enumerate(seq):
            order = names[k % len(names) :] + names[: k % len(names)] if names else []
            for s in order:
                p, pr = planners[s], probes[s]
                pr.reset()
                t0 = pc()
                plan = p.plan(ego, ref, obs)
                dt = pc() - t0
                qp_t = pr.t_update + pr.t_qpsolve
                series[s].add(
                    dt,
                    not_solved=not plan.ok,
                    iterations=plan.iterations,
                    front_end=dt - qp_t,
                    qp_update=pr.t_update,
                    solver_update=pr.t_sv_update,
                    solver_solve=pr.t_sv_solve,
                    solver_internal=pr.t_internal,
                )
            if cvx is not None and cvx_series is not None and k in cap:
                kw, x_ref = cap[k]
                t0 = pc()
                cvx.set_params(**kw)
                t1 = pc()
                st, u, t_int = cvx.solve()
                t2 = pc()
                ok = st == "optimal" and u is not None
                cvx_series.add(
                    t2 - t0, not_solved=not ok, param_update=t1 - t0, solve_call=t2 - t1, solver_internal=t_int
                )
                if ok and x_ref is not None:
                    agree.add("same_settings", u[0], planners["osqp"].qp.unpack(x_ref)[0][0])
                if ok and k in exact:
                    agree.add("cvxpy_vs_exact", u[0], exact[k])

    for pr in probes.values():
        pr.remove()
    for s in solvers:
        res["contenders"][f"nominal/{s}"] = series[s].summary()
    if cap:
        res["agreement"] = agree.summary()
    if cvx_series is not None:
        res["contenders"]["cvxpy/osqp"] = cvx_series.summary()
        f = res["agreement"].get("formulation", {})
        res["cvxpy_agreement_ok"] = bool(f and f["n_over_tol"] == 0)
    osqp_med = res["contenders"].get("nominal/osqp", {}).get("step", {}).get("median_ms", math.nan)
    targets = {
        "osqp_median_ms": osqp_med,
        "osqp_median_target_ms": TARGET_OSQP_MEDIAN_MS,
        "osqp_median_ok": bool(osqp_med <= TARGET_OSQP_MEDIAN_MS),
    }
    if cvx_series is not None:
        c = res["contenders"]["cvxpy/osqp"]
        ratio = c["step"]["median_ms"] / osqp_med
        o = res["contenders"]["nominal/osqp"]["phases"]
        qp_part = o["qp_update"]["median_ms"] + o["solver_update"]["median_ms"] + o["solver_solve"]["median_ms"]
        targets.update(
            cvxpy_ratio=ratio,
            cvxpy_ratio_target=TARGET_CVXPY_RATIO,
            cvxpy_ratio_ok=bool(ratio >= TARGET_CVXPY_RATIO),
            cvxpy_ratio_qp_only=c["step"]["median_ms"] / qp_part,
        )
    res["targets"] = targets

    # the other planners, if this version has them
    res["others"] = {}
    if others:
        for name in ("offset_free", "robust"):
            try:
                p = _make(name, "osqp", vehicle, mpc)
            except ConfigError as exc:
                res["others"][name] = {"skipped": str(exc)}
                continue
            except Exception as exc:  # a planner under construction must not break the benchmark
                res["others"][name] = {"skipped": f"{type(exc).__name__}: {exc}"}
                continue
            try:
                ser = Series(f"{name}/osqp")
                for rnd in range(rounds + 1):
                    p.reset()
                    for ego, obs in seq:
                        t0 = pc()
                        plan = p.plan(ego, ref, obs)
                        if rnd:
                            ser.add(pc() - t0, not_solved=not plan.ok, iterations=plan.iterations)
                res["others"][name] = ser.summary()
            except Exception as exc:
                res["others"][name] = {"skipped": f"{type(exc).__name__}: {exc}"}
    return res
