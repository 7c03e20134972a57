"""`ecas bench planner | run`: timing benchmarks.

`ecas bench planner [--steps N] [--rounds R] [--solvers osqp,piqp] [--no-cvxpy] [--json FILE]`
  The nominal MPC (N = 14) on a realistic sequence of planner steps: a closed-loop run on the
  demo road (R = 750 m, 80 km/h) with three obstacles (a stopped car in the ego's lane, a slower
  car ahead in the adjacent lane, a faster car behind in the adjacent lane) is recorded once as
  (EgoState, obstacles) per step; every solver's planner then replays that sequence in the same
  process, step by step alternating between the planners. One sample = one NominalMPC.plan call
  (constraint generation + QP update + solve). The baseline is the same QP written in cvxpy
  (DPP parameters for everything that changes per step, compiled once, OSQP with the project's tolerances and
  warm start), fed with exactly the arguments the project's TrackingQP.update receives.

`ecas bench run [--repeat K] [--json FILE]`
  The default SUMO scenario K times: real-time factor and where the wall time goes.
"""

from __future__ import annotations

import argparse
import gc
import inspect
import json
import math
import statistics
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.mpc.solvers import OSQP_EPS_ABS, OSQP_EPS_REL
from ecas.ego_controller.params import KMH, MPCParams, VehicleParams
from ecas.ego_controller.types import EgoState, Obstacle
from ecas.tools.output import clean_json

TARGET_OSQP_MEDIAN_MS = 0.5
TARGET_CVXPY_RATIO = 10.0
TARGET_RTF = 50.0
TOL_DELTA_RAD = 1e-3
TOL_AX_MPS2 = 1e-2
CVXPY_HINT = "pip install '.[bench]'"


# ------------------------------------------------------------------------------------ helpers
def _ms_stats(samples_s) -> dict:
    a = np.asarray(samples_s, dtype=float) * 1e3
    if a.size == 0:
        return {"n": 0, "median_ms": math.nan, "p99_ms": math.nan, "mean_ms": math.nan, "max_ms": math.nan}
    return {
        "n": int(a.size),
        "median_ms": float(np.median(a)),
        "p99_ms": float(np.percentile(a, 99)),
        "mean_ms": float(a.mean()),
        "max_ms": float(a.max()),
    }


def _write_json(path: Path, data: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(clean_json(data), indent=2) + "\n")


def _have_cvxpy() -> bool:
    try:
        import cvxpy  # noqa: F401
    except ImportError:
        return False
    return True


# ------------------------------------------------------------------------------- the scene
SCENE = (
    "demo road (60 m straight, 60 m clothoid, R = 750 m right), two 5 m lanes; ego at s = 10 m, "
    "80 km/h, right lane; obstacles: stopped car in the ego lane at s = 130 m, car at 50 km/h in the "
    "left lane at s = 90 m, car at 90 km/h in the left lane at s = 0 m (behind)"
)


def _scene_obstacles():
    from ecas.bridge.world import AnalyticObstacle

    return [
        AnalyticObstacle("stopped", 130.0, 0.0, 0.0),
        AnalyticObstacle("slow_left", 90.0, 5.0, 50.0 * KMH),
        AnalyticObstacle("behind_left", 0.0, 5.0, 90.0 * KMH),
    ]


class _Recorder:
    """A planner wrapper for the closed loop: records (EgoState, obstacles) of every step."""

    def __init__(self, planner):
        self._planner = planner
        self.steps: list[tuple[EgoState, list[Obstacle]]] = []

    def __getattr__(self, name):
        return getattr(self._planner, name)

    def plan(self, ego, ref, obstacles):
        self.steps.append((ego, list(obstacles)))
        return self._planner.plan(ego, ref, obstacles)


def record_scene(steps: int, mpc: MPCParams, vehicle: VehicleParams):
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

    def __init__(self, planner, capture: bool = False):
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

        def update(*args, **kwargs):
            t0 = pc()
            o_update(*args, **kwargs)
            self.t_update += pc() - t0
            if self.capture:
                bound = self._sig.bind(*args, **kwargs).arguments
                self.captured.append(
                    (self.step, {k: np.array(v) if isinstance(v, np.ndarray) else v for k, v in bound.items()}, None)
                )

        def solve(*args, **kwargs):
            t0 = pc()
            res = o_solve(*args, **kwargs)
            self.t_qpsolve += pc() - t0
            if self.capture and self.captured:
                a, k, _ = self.captured[-1]
                self.captured[-1] = (a, k, None if res.x is None else np.array(res.x))
            return res

        def sv_update(*args, **kwargs):
            t0 = pc()
            o_sv_update(*args, **kwargs)
            self.t_sv_update += pc() - t0

        def sv_solve(*args, **kwargs):
            t0 = pc()
            res = o_sv_solve(*args, **kwargs)
            self.t_sv_solve += pc() - t0
            self.t_internal += res.solve_time_s
            return res

        qp.update, qp.solve, sv.update, sv.solve = update, solve, sv_update, sv_solve

    def reset(self):
        self.t_update = self.t_qpsolve = self.t_sv_update = self.t_sv_solve = self.t_internal = 0.0

    def remove(self):
        qp = self.planner.qp
        for obj, name in ((qp, "update"), (qp, "solve"), (qp.solver, "update"), (qp.solver, "solve")):
            obj.__dict__.pop(name, None)


class _Series:
    """Per-step timing samples of one contender."""

    def __init__(self, label: str):
        self.label = label
        self.total: list[float] = []
        self.phases: dict[str, list[float]] = {}
        self.not_solved = 0
        self.iterations: list[int] = []

    def add(self, total: float, not_solved: bool = False, iterations: int = 0, **phases: float):
        self.total.append(total)
        self.not_solved += int(not_solved)
        self.iterations.append(iterations)
        for k, v in phases.items():
            self.phases.setdefault(k, []).append(v)

    def summary(self) -> dict:
        out = {
            "label": self.label,
            "step": _ms_stats(self.total),
            "not_solved": self.not_solved,
            "iterations_median": float(np.median(self.iterations)) if self.iterations else math.nan,
        }
        tot = float(np.sum(self.total)) or math.nan
        out["phases"] = {k: {**_ms_stats(v), "share": float(np.sum(v)) / tot} for k, v in self.phases.items()}
        return out


class _Agreement:
    """Max first-input differences per comparison, and how many steps exceed the tolerance."""

    def __init__(self):
        self.d: dict[str, list[tuple[float, float]]] = {}

    def add(self, key: str, u0, u0_ref) -> None:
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


# -------------------------------------------------------------------------- cvxpy baseline
class CvxpyMPC:
    """The TrackingQP written in cvxpy the way one would for speed: every per-step quantity is
    a cp.Parameter (DPP-compliant: parameters only multiply variables, never each other), the
    problem is compiled once, OSQP solves it warm-started with the project's settings.

    Variables: U (N, 2) [delta, a_x], X (N+1, 4) [x, y, v, psi] with X[0] == xi0, S (N, 2)
    slacks [road, obstacle]. The A_d / B_d entries that the TrackingQP writes are scalar
    parameters; the tracking errors along the reference axes enter as parameterised affine
    forms (weights folded into the coefficients: sqrt(w) n . p - sqrt(w) n . p_ref), the
    terminal (e_y, e_psi) block through a 2x2 factor F with F'F = [[P_ey, P_ey_psi], [., P_psi]]."""

    AD_PAT = ((0, 0), (1, 1), (2, 2), (3, 3), (0, 2), (1, 3))
    BD_PAT = ((0, 1), (1, 0), (2, 1), (3, 0))

    def __init__(
        self,
        horizon: int,
        rows_per_step: int,
        q_w: dict,
        eps: float = OSQP_EPS_ABS,
        eps_rel: float = OSQP_EPS_REL,
        max_iter: int = 4000,
    ):
        import cvxpy as cp

        self.cp = cp
        N, H = horizon, rows_per_step
        self.N, self.H = N, H
        self.q_w = dict(q_w)
        self.opts = dict(
            eps_abs=eps,
            eps_rel=eps_rel,
            max_iter=max_iter,
            polishing=False,
            adaptive_rho=True,
            check_termination=10,
            warm_starting=True,
        )
        U, X, S = cp.Variable((N, 2)), cp.Variable((N + 1, 4)), cp.Variable((N, 2))
        self.U, self.X, self.S = U, X, S
        P = cp.Parameter
        self.ad = {ij: P(name=f"ad{ij[0]}{ij[1]}") for ij in self.AD_PAT}
        self.bd = {ij: P(name=f"bd{ij[0]}{ij[1]}") for ij in self.BD_PAT}
        self.xi0 = P(4, name="xi0")
        self.hax, self.hay, self.hb = P((N, H), name="hax"), P((N, H), name="hay"), P((N, H), name="hb")
        self.u_lo, self.u_hi = P((N, 2), name="u_lo"), P((N, 2), name="u_hi")
        self.rate = P(nonneg=True, name="rate")
        self.u_prev = P(2, name="u_prev")
        self.v_max = P(name="v_max")
        # cost coefficients (weights folded in)
        self.gy_x, self.gy_y, self.gy_0 = P(N, name="gy_x"), P(N, name="gy_y"), P(N, name="gy_0")
        self.gs_x, self.gs_y, self.gs_0 = P(N, name="gs_x"), P(N, name="gs_y"), P(N, name="gs_0")
        self.gv, self.gv_0 = P(N, name="gv"), P(N, name="gv_0")
        self.gp, self.gp_0 = P(N, name="gp"), P(N, name="gp_0")
        self.t_x, self.t_y, self.t_p, self.t_0 = P(2, name="t_x"), P(2, name="t_y"), P(2, name="t_p"), P(2, name="t_0")

        a, b = self.ad, self.bd
        x, y, v, psi = X[:-1, 0], X[:-1, 1], X[:-1, 2], X[:-1, 3]
        d, acc = U[:, 0], U[:, 1]
        cons = [
            X[0] == self.xi0,
            X[1:, 0] == a[0, 0] * x + a[0, 2] * v + b[0, 1] * acc,
            X[1:, 1] == a[1, 1] * y + a[1, 3] * psi + b[1, 0] * d,
            X[1:, 2] == a[2, 2] * v + b[2, 1] * acc,
            X[1:, 3] == a[3, 3] * psi + b[3, 0] * d,
        ]
        for h in range(H):
            col = 0 if h < 2 else 1
            cons.append(
                cp.multiply(self.hax[:, h], X[1:, 0]) + cp.multiply(self.hay[:, h], X[1:, 1]) - S[:, col]
                <= self.hb[:, h]
            )
        cons += [
            cp.abs(d[0] - self.u_prev[0]) <= self.rate,
            cp.abs(cp.diff(d)) <= self.rate,
            U >= self.u_lo,
            U <= self.u_hi,
            S >= 0,
            X[1:, 2] >= 0,
            X[1:, 2] <= self.v_max,
        ]
        xN, yN, psiN = X[N, 0], X[N, 1], X[N, 3]
        qw = self.q_w
        cost = (
            cp.sum_squares(cp.multiply(self.gy_x, X[1:, 0]) + cp.multiply(self.gy_y, X[1:, 1]) - self.gy_0)
            + cp.sum_squares(cp.multiply(self.gs_x, X[1:, 0]) + cp.multiply(self.gs_y, X[1:, 1]) - self.gs_0)
            + cp.sum_squares(cp.multiply(self.gv, X[1:, 2]) - self.gv_0)
            + cp.sum_squares(cp.multiply(self.gp, X[1:, 3]) - self.gp_0)
            + cp.sum_squares(self.t_x * xN + self.t_y * yN + self.t_p * psiN - self.t_0)
            + qw["r_delta"] * cp.sum_squares(d)
            + qw["r_ax"] * cp.sum_squares(acc)
            + qw["r_ddelta"] * (cp.sum_squares(cp.diff(d)) + cp.square(d[0] - self.u_prev[0]))
            + qw["r_dax"] * (cp.sum_squares(cp.diff(acc)) + cp.square(acc[0] - self.u_prev[1]))
            + qw["slack_weight"] * cp.sum(S)
            + cp.sum_squares(S)
        )
        self.prob = cp.Problem(cp.Minimize(cost), cons)
        if not self.prob.is_dpp():
            raise RuntimeError("cvxpy baseline: the problem is not DPP")
        self.compiled = False

    def set_params(
        self,
        Ad,
        Bd,
        xi0,
        ref,
        psi_ref,
        weights,
        hp,
        hp_active,
        u_lo,
        u_hi,
        rate_max,
        u_prev,
        v_max,
        q_w: dict,
        terminal=None,
    ) -> None:
        """The same arguments as TrackingQP.update, written into the parameters."""
        from ecas.ego_controller.mpc.qp import BIG

        if any(q_w[k] != self.q_w[k] for k in self.q_w):
            raise ValueError("cvxpy baseline: the cost weights changed; they are compiled in")
        for ij, par in self.ad.items():
            par.value = float(Ad[ij])
        for ij, par in self.bd.items():
            par.value = float(Bd[ij])
        self.xi0.value = np.asarray(xi0, float)
        self.hax.value = np.where(hp_active, hp[..., 0], 0.0)
        self.hay.value = np.where(hp_active, hp[..., 1], 0.0)
        self.hb.value = np.where(hp_active, hp[..., 2], BIG)
        self.u_lo.value, self.u_hi.value = np.asarray(u_lo, float), np.asarray(u_hi, float)
        self.rate.value = float(rate_max)
        self.u_prev.value = np.asarray(u_prev, float)
        self.v_max.value = float(v_max)

        c, s = np.cos(psi_ref), np.sin(psi_ref)
        xr, yr, vr, pr = ref[:, 0], ref[:, 1], ref[:, 2], ref[:, 3]
        sq_ey = np.sqrt(q_w["q_ey"] * weights)
        sq_x = np.sqrt(q_w["q_x"] * weights)
        sq_v = np.sqrt(q_w["q_v"] * weights)
        sq_p = np.sqrt(q_w["q_epsi"] * weights)
        t_x = t_y = t_p = t_0 = np.zeros(2)
        if terminal is not None:
            p_ey, pep, p_psi, p_v = terminal
            lam, V = np.linalg.eigh(np.array([[p_ey, pep], [pep, p_psi]]))
            F = np.sqrt(np.clip(lam, 0.0, None))[:, None] * V.T  # F'F = the terminal block
            nx, ny = -s[-1], c[-1]
            t_x, t_y, t_p = F[:, 0] * nx, F[:, 0] * ny, F[:, 1]
            t_0 = F[:, 0] * (nx * xr[-1] + ny * yr[-1]) + F[:, 1] * pr[-1]
            sq_ey = sq_ey.copy()
            sq_p = sq_p.copy()
            sq_v = sq_v.copy()
            sq_ey[-1], sq_p[-1], sq_v[-1] = 0.0, 0.0, math.sqrt(p_v)
        gy_x, gy_y = -sq_ey * s, sq_ey * c
        gs_x, gs_y = sq_x * c, sq_x * s
        self.gy_x.value, self.gy_y.value, self.gy_0.value = gy_x, gy_y, gy_x * xr + gy_y * yr
        self.gs_x.value, self.gs_y.value, self.gs_0.value = gs_x, gs_y, gs_x * xr + gs_y * yr
        self.gv.value, self.gv_0.value = sq_v, sq_v * vr
        self.gp.value, self.gp_0.value = sq_p, sq_p * pr
        self.t_x.value, self.t_y.value, self.t_p.value, self.t_0.value = t_x, t_y, t_p, t_0

    def solve(self, **override) -> tuple[str, np.ndarray | None, float]:
        """(status, U or None, OSQP's own run time [s])."""
        cp = self.cp
        self.prob.solve(solver=cp.OSQP, warm_start=True, enforce_dpp=True, **{**self.opts, **override})
        return self._result()

    def solve_exact(self, eps: float = 1e-9) -> tuple[str, np.ndarray | None, float]:
        """The same problem on PIQP (interior point) to eps: for the formulation check only (use a
        separate instance: cvxpy recompiles when the solver changes)."""
        cp = self.cp
        self.prob.solve(solver=cp.PIQP, enforce_dpp=True, eps_abs=eps, eps_rel=eps, max_iter=500)
        return self._result()

    def _result(self) -> tuple[str, np.ndarray | None, float]:
        self.compiled = True
        st = self.prob.status
        u = None if self.U.value is None else np.array(self.U.value)
        return st, u, float(self.prob.solver_stats.solve_time or 0.0)


# ------------------------------------------------------------------------ bench planner
def _make(name: str, solver: str, vehicle: VehicleParams, mpc: MPCParams):
    from ecas.ego_controller.mpc.base import make_planner

    return make_planner(name, solver=solver, vehicle=vehicle, mpc=mpc)


def bench_planner(
    steps: int = 150,
    rounds: int = 5,
    solvers=("osqp", "piqp"),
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


def _bench_planner(steps, rounds, solvers, use_cvxpy, max_obstacles, others) -> dict:
    mpc = MPCParams() if max_obstacles is None else MPCParams(max_obstacles=max_obstacles)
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
    series = {s: _Series(f"nominal/{s}") for s in solvers}

    cvx = None
    cvx_series = None
    if use_cvxpy and not _have_cvxpy():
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
            cvx_series = _Series("cvxpy/osqp (baseline)")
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
            if cvx is not None and k in cap:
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
                ser = _Series(f"{name}/osqp")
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


def _f(v, fmt="{:.3f}"):
    return "n/a" if v is None or (isinstance(v, float) and not math.isfinite(v)) else fmt.format(v)


def format_planner(res: dict) -> str:
    L = []
    L.append(
        f"ecas bench planner: nominal MPC, N = {res['horizon']}, {res['obstacles_in_scene']} obstacles in the "
        f"scene ({res['rows_per_step']} half-plane rows/step: 2 road + {res['max_obstacles']} obstacle slots)"
    )
    L.append(f"  scene: {res['scene']}")
    rec = res["recording"]
    L.append(
        f"  recorded closed loop: {res['steps']} steps ({rec['wall_s']:.2f} s wall), collision "
        f"{rec['collision']}, min gap {_f(rec['min_gap_m'], '{:.2f}')} m, status {rec['planner_status']}"
    )
    L.append(
        f"  replayed {res['rounds']} rounds (+1 untimed warm-up), contenders alternating at every step; "
        "times in ms per planner step"
    )
    L.append("")
    hdr = (
        f"  {'contender':<24}{'median':>8}{'p99':>8}{'mean':>8}{'max':>8}  {'front-end':>9}{'qp.upd':>8}"
        f"{'sv.upd':>8}{'sv.solve':>9}{'internal':>9}{'solver%':>8}{'iters':>6}{'fail':>5}"
    )
    L.append(hdr)
    L.append("  " + "-" * (len(hdr) - 2))
    for key, c in res["contenders"].items():
        st, ph = c["step"], c["phases"]

        def med(name, ph=ph):
            if name not in ph or (name == "solver_internal" and ph[name]["max_ms"] == 0.0):
                return "-"  # PIQP reports no run time unless its compute_timings setting is on
            return _f(ph[name]["median_ms"])

        if key.startswith("cvxpy"):
            fe, qpu, svu, svs = "-", med("param_update"), "-", med("solve_call")
            share = ph["solve_call"]["share"]
            label = "cvxpy/osqp (baseline)"
        else:
            fe, qpu, svu, svs = med("front_end"), med("qp_update"), med("solver_update"), med("solver_solve")
            share = ph["solver_solve"]["share"]
            label = key
        iters = _f(c.get("iterations_median"), "{:.0f}") if not key.startswith("cvxpy") else "-"
        L.append(
            f"  {label:<24}{_f(st['median_ms']):>8}{_f(st['p99_ms']):>8}{_f(st['mean_ms']):>8}"
            f"{_f(st['max_ms']):>8}  {fe:>9}{qpu:>8}{svu:>8}{svs:>9}{med('solver_internal'):>9}"
            f"{100 * share:>7.1f}%{iters:>6}{c['not_solved']:>5}"
        )
    L.append("")
    L.append(
        "  front-end = constraint generation etc. (plan - qp.update - qp.solve); qp.upd = TrackingQP.update "
        "(cvxpy: parameter values); sv.upd = data into the solver; sv.solve = the solver call (cvxpy: "
        "prob.solve); internal = the solver's own timer (QPResult.solve_time_s; OSQP: update + solve; '-': "
        "not reported); solver% = sum(sv.solve) / sum(step)"
    )
    for n in res.get("notes", []):
        L.append(f"  note: {n}")
    t = res["targets"]
    L.append("")
    L.append("  targets:")
    L.append(
        f"    osqp median <= {t['osqp_median_target_ms']} ms       {_f(t['osqp_median_ms'])} ms   "
        f"{'PASS' if t['osqp_median_ok'] else 'FAIL'}"
    )
    if "cvxpy_ratio" in t:
        L.append(
            f"    cvxpy / osqp median >= {t['cvxpy_ratio_target']:.0f}x   {t['cvxpy_ratio']:.1f}x   "
            f"{'PASS' if t['cvxpy_ratio_ok'] else 'FAIL'}   (cvxpy step vs full osqp planner step; "
            f"vs the osqp QP part only: {t['cvxpy_ratio_qp_only']:.1f}x)"
        )
    else:
        L.append(f"    cvxpy / osqp median >= {TARGET_CVXPY_RATIO:.0f}x   skipped (no baseline)")
    ag = res.get("agreement")
    if ag:
        L.append(
            f"  first-input agreement (|d delta_0| tol {TOL_DELTA_RAD:.0e} rad, |d a_x0| tol {TOL_AX_MPS2:.0e} "
            "m/s^2; exact = the captured QP on PIQP at eps 1e-9):"
        )
        labels = {
            "same_settings": "cvxpy vs project, both OSQP at the project's eps",
            "formulation": "cvxpy on PIQP eps 1e-9 vs exact",
            "project_vs_exact": "project OSQP vs exact",
            "cvxpy_vs_exact": "cvxpy OSQP vs exact",
        }
        for key in ("same_settings", "formulation", "project_vs_exact", "cvxpy_vs_exact"):
            if key not in ag:
                continue
            a = ag[key]
            L.append(
                f"    {labels[key]:<40} max {a['max_abs_d_delta0_rad']:.2e} rad  {a['max_abs_d_ax0_mps2']:.2e} "
                f"m/s^2   over tol {a['n_over_tol']}/{a['n']} steps"
            )
        if "cvxpy_agreement_ok" in res:
            L.append(
                f"    cvxpy baseline = the project's QP: {'OK' if res['cvxpy_agreement_ok'] else 'MISMATCH'} "
                "(formulation check); differences are OSQP's tolerance, see 'vs exact'"
            )
    if "cvxpy_compile_and_warmup_s" in res:
        L.append(f"  cvxpy compile + warm-up pass: {res['cvxpy_compile_and_warmup_s']:.2f} s")
    if res.get("others"):
        L.append("  other planners (osqp):")
        for name, o in res["others"].items():
            if "skipped" in o:
                L.append(f"    {name:<12} skipped: {o['skipped']}")
            else:
                L.append(
                    f"    {name:<12} median {_f(o['step']['median_ms'])} ms   p99 {_f(o['step']['p99_ms'])} ms"
                    f"   not solved {o['not_solved']}"
                )
    return "\n".join(L)


# ---------------------------------------------------------------------------- bench run
RUN_PARTS = (
    ("world_s", "SUMO/world"),
    ("planner_s", "planner"),
    ("tv_s", "torque vectoring"),
    ("plant_s", "plant"),
    ("kpi_s", "KPI/trace"),
    ("io_s", "I/O (output)"),
    ("other_loop_s", "other: in loop"),
    ("other_setup_s", "other: setup/teardown"),
)


def bench_run(repeat: int = 3, scenario: Path | None = None) -> dict:
    """run_scenario on the default scenario `repeat` times; the loop's own timing figures plus
    the output writing time (measured around write_run) and the rest of the wall time."""
    import ecas.tools.run as run_mod
    from ecas.tools.scenario import DEFAULT_SCENARIO, load_scenario

    sc = load_scenario(scenario or DEFAULT_SCENARIO)
    runs = []
    orig_write = run_mod.write_run
    io = {"s": 0.0}

    def timed_write(*args, **kwargs):
        t0 = time.perf_counter()
        try:
            return orig_write(*args, **kwargs)
        finally:
            io["s"] += time.perf_counter() - t0

    run_mod.write_run = timed_write
    try:
        for _ in range(repeat):
            io["s"] = 0.0
            with tempfile.TemporaryDirectory(prefix="ecas_bench_") as tmp:
                t0 = time.perf_counter()
                s = run_mod.run_scenario(sc, Path(tmp) / "out", plots=False, quiet=True)
                wall = time.perf_counter() - t0
            tm = s["timing_s"]
            loop = s["wall_time_s"]
            r = {k: float(tm.get(k, 0.0)) for k in ("world_s", "planner_s", "tv_s", "plant_s", "kpi_s")}
            r["io_s"] = io["s"]
            r["other_loop_s"] = loop - sum(tm.get(k, 0.0) for k in ("world_s", "planner_s", "tv_s", "plant_s", "kpi_s"))
            r["other_setup_s"] = wall - loop - io["s"]
            r.update(
                wall_s=wall,
                loop_wall_s=loop,
                sim_time_s=s["sim_time_s"],
                realtime_factor=s["realtime_factor"],
                realtime_factor_end_to_end=s["sim_time_s"] / wall if wall > 0 else math.nan,
                end_reason=s["end_reason"],
                collision=s["collision"],
                planner_ms_median=s["planner_ms"]["median"],
            )
            runs.append(r)
    finally:
        run_mod.write_run = orig_write
    med = {k: statistics.median(r[k] for r in runs) for k in runs[0] if isinstance(runs[0][k], float)}
    return {
        "scenario": str(sc.path),
        "repeat": repeat,
        "runs": runs,
        "median": med,
        "target_realtime_factor": TARGET_RTF,
        "realtime_factor_ok": bool(med["realtime_factor"] >= TARGET_RTF),
    }


def format_run(res: dict) -> str:
    runs, med = res["runs"], res["median"]
    L = [
        f"ecas bench run: {Path(res['scenario']).name} x {res['repeat']} "
        f"({runs[0]['sim_time_s']:.1f} s simulated per run, {runs[0]['end_reason']}, "
        f"collision {runs[0]['collision']})",
        "",
    ]
    cols = [f"run {i + 1}" for i in range(len(runs))] + ["median"]
    hdr = f"  {'':<24}" + "".join(f"{c:>18}" for c in cols)
    L.append(hdr)
    L.append("  " + "-" * (len(hdr) - 2))
    allr = runs + [med]
    for key, label in RUN_PARTS:
        cells = "".join(f"{r[key]:>9.3f} s {100 * r[key] / r['wall_s']:>5.1f}%" for r in allr)
        L.append(f"  {label:<24}{cells}")
    L.append("  " + "-" * (len(hdr) - 2))
    L.append(f"  {'wall (run_scenario)':<24}" + "".join(f"{r['wall_s']:>9.3f} s {100.0:>5.1f}%" for r in allr))
    L.append(
        f"  {'  of which the loop':<24}"
        + "".join(f"{r['loop_wall_s']:>9.3f} s {100 * r['loop_wall_s'] / r['wall_s']:>5.1f}%" for r in allr)
    )
    L.append(f"  {'planner step median':<24}" + "".join(f"{r['planner_ms_median']:>15.3f} ms" for r in allr))
    L.append(f"  {'real-time factor':<24}" + "".join(f"{r['realtime_factor']:>17.1f}x" for r in allr))
    L.append(f"  {'  end to end':<24}" + "".join(f"{r['realtime_factor_end_to_end']:>17.1f}x" for r in allr))
    L.append("")
    L.append(
        "  real-time factor = simulated time / loop wall time (LoopResult.summary); end to end = over the whole "
        "run_scenario call (SUMO start-up, reference, output writing included)"
    )
    L.append(
        f"  target: real-time factor >= {res['target_realtime_factor']:.0f}   median {med['realtime_factor']:.1f}x"
        f"   {'PASS' if res['realtime_factor_ok'] else 'FAIL'}"
    )
    return "\n".join(L)


# ---------------------------------------------------------------------------- bench can
def bench_can(cycles: int = 3000, rounds: int = 3, repeat: int = 1, with_runs: bool = True) -> dict:
    """`ecas bench can`: the CAN layer's cost per 10 ms cycle and the default scenario's real-time factor
    with --can virtual against --can none (the implementation lives in tools/can_bench.py)."""
    from ecas.tools import can_bench

    res = can_bench.bench_can(cycles, rounds, repeat, with_runs)
    res["text"] = can_bench.format_can(res)
    return res


# --------------------------------------------------------------------------------- main
def _solvers(text: str) -> tuple[str, ...]:
    from ecas.ego_controller.mpc.solvers import SOLVERS

    out = tuple(s.strip() for s in text.split(",") if s.strip())
    bad = [s for s in out if s not in SOLVERS]
    if bad or not out:
        raise ConfigError(f"--solvers: unknown solver(s) {', '.join(bad) or '(none)'}; allowed: {', '.join(SOLVERS)}")
    return tuple(dict.fromkeys(out))


def main(argv=None) -> int:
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
    pp.add_argument("--json", type=Path, default=None, metavar="FILE", help="also write the results as JSON")
    pr = sub.add_parser("run", help="real-time factor of the default SUMO scenario and its time breakdown")
    pr.add_argument("--repeat", type=int, default=3, help="runs (default 3)")
    pr.add_argument("--json", type=Path, default=None, metavar="FILE", help="also write the results as JSON")
    pc = sub.add_parser("can", help="CAN layer cost per 10 ms cycle; real-time factor --can virtual vs none")
    pc.add_argument("--cycles", type=int, default=3000, help="cycles per round (default 3000)")
    pc.add_argument("--rounds", type=int, default=3, help="rounds (default 3)")
    pc.add_argument("--repeat", type=int, default=1, help="scenario runs per mode (default 1)")
    pc.add_argument("--no-runs", action="store_true", help="skip the two scenario runs")
    pc.add_argument("--json", type=Path, default=None, metavar="FILE", help="also write the results as JSON")
    args = ap.parse_args(argv)

    if args.what == "planner":
        if args.steps < 1 or args.rounds < 1:
            raise ConfigError("--steps and --rounds must be >= 1")
        solvers = _solvers(args.solvers)
        use_cvxpy = not args.no_cvxpy
        if use_cvxpy and not _have_cvxpy():
            print(f"note: cvxpy is not installed, the cvxpy baseline is skipped; install it with: {CVXPY_HINT}")
            use_cvxpy = False
        res = bench_planner(args.steps, args.rounds, solvers, use_cvxpy, args.max_obstacles)
        print(format_planner(res))
    elif args.what == "can":
        if args.cycles < 1 or args.rounds < 1 or args.repeat < 1:
            raise ConfigError("--cycles, --rounds and --repeat must be >= 1")
        res = bench_can(args.cycles, args.rounds, args.repeat, not args.no_runs)
        print(res.pop("text"))
    else:
        if args.repeat < 1:
            raise ConfigError("--repeat must be >= 1")
        res = bench_run(args.repeat)
        print(format_run(res))
    if args.json:
        _write_json(args.json, res)
        print(f"  json: {args.json}")
    return 0
