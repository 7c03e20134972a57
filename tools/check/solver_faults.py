"""Cases `solver.*`: forced infeasibility (every lane blocked closer than the braking distance), OSQP
max_iter = 1, a NaN in the state estimate, an exception inside the solver call. Each must give finite
commands within the actuator limits, each failure counted in summary.json, and the minimal-risk
manoeuvre after K consecutive failures (bridge/failures.py).

The planner faults are injected through the run's probes (bridge/probes.py: wrap_planner) by
`InjectedPlanner`. The exception is raised inside the solver call by `FaultySolver`, a QP backend of
the solvers' one interface (ego_controller/mpc/solvers.py: setup, update, solve) put in front of the
planner's own backend once, when the wrapper is made, and armed for the injected calls only. This needs
no fault-injection code in the planner: the fault comes from where a real backend's would, so the
planner's own handling of a failing solver (its fallback, the failure's status) is what the case tests.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ecas.bridge.probes import Probes
from ecas.ego_controller.mpc.base import Plan
from ecas.ego_controller.mpc.registry import make_planner
from ecas.ego_controller.mpc.solvers import QPResult, QPSolver
from ecas.ego_controller.reference import Reference
from ecas.ego_controller.types import EgoState, Obstacle, StopLine

from .common import (
    DEFAULT,
    FAULTS,
    CaseResult,
    final_lane_offset,
    read_trace,
    run_cli,
    run_failed,
    run_probed,
    trace_problems,
)

INJECTED_FAULT = "injected fault inside the solver call"  # the exception's message (a status "error: ...")
KIND_OF = {"nan_state": "bad_state", "exception": "exception", None: "qp"}  # fault -> planner_failures_by_kind


class FaultySolver(QPSolver):
    """A QP backend in front of another: setup and update pass through; solve raises RuntimeError
    while `armed`, else passes through."""

    def __init__(self, inner: QPSolver):
        self.inner = inner
        self.name = inner.name
        self.armed = False

    def setup(self, P: Any, q: Any, A: Any, l: Any, u: Any, n_eq: int) -> None:
        self.inner.setup(P, q, A, l, u, n_eq)

    def update(self, P_data: Any, q: Any, A_data: Any, l: Any, u: Any) -> None:
        self.inner.update(P_data, q, A_data, l, u)

    def solve(self, warm_x: Any = None) -> QPResult:
        if self.armed:
            raise RuntimeError(INJECTED_FAULT)
        return self.inner.solve(warm_x)


class InjectedPlanner:
    """A planner with faults injected in planner calls first .. first + count - 1: "nan_state" (the
    state estimate's x is NaN), "exception" (the QP solver's solve() raises, FaultySolver), or none (the
    wrapped planner itself fails, e.g. built with OSQP max_iter = 1; every call counts as injected).
    Everything else is the wrapped planner's."""

    def __init__(self, planner: Any, kind: str | None, first: int = 0, count: int = 10**9):
        self._inner, self.kind, self.first, self.count = planner, kind, first, count
        self.calls = 0
        self.injected = 0
        self._solver: FaultySolver | None = None
        if kind == "exception":  # the planner's QP (TrackingQP) asks its backend through its `solver`
            self._solver = FaultySolver(planner.qp.solver)
            planner.qp.solver = self._solver

    def __getattr__(self, name: str) -> Any:
        return getattr(self._inner, name)

    def plan(self, ego: EgoState, ref: Reference, obstacles: list[Obstacle], stops: Sequence[StopLine] = ()) -> Plan:
        k = self.calls
        self.calls += 1
        if not self.first <= k < self.first + self.count:
            return self._inner.plan(ego, ref, obstacles, stops=stops)
        self.injected += 1
        if self.kind == "nan_state":
            return self._inner.plan(EgoState(math.nan, ego.y, ego.psi, ego.vx), ref, obstacles, stops=stops)
        if self._solver is not None:
            self._solver.armed = True
            try:
                return self._inner.plan(ego, ref, obstacles, stops=stops)
            finally:
                self._solver.armed = False
        return self._inner.plan(ego, ref, obstacles, stops=stops)


class PlannerFault:
    """probes.wrap_planner for one solver case; `planner` holds the InjectedPlanner after the run.
    max_iter: the planner rebuilt from its own settings with OSQP max_iter and no backup solver."""

    def __init__(self, kind: str | None, first: int = 0, count: int = 10**9, max_iter: int | None = None):
        self.kind, self.first, self.count, self.max_iter = kind, first, count, max_iter
        self.planner: InjectedPlanner | None = None

    def wrap(self, planner: Any) -> InjectedPlanner:
        if self.max_iter is not None:
            planner = make_planner(
                planner.name,
                solver=planner.solver,
                vehicle=planner.vehicle,
                mpc=planner.p,
                solver_settings={"max_iter": self.max_iter},
                backup_solver=None,
            )
        self.planner = InjectedPlanner(planner, self.kind, self.first, self.count)
        return self.planner


SOLVER_DETAILS = (
    "planner_failures",
    "planner_failures_by_kind",
    "max_consecutive_planner_failures",
    "mrm",
    "mrm_reason",
    "mrm_t_s",
    "mrm_standstill_t_s",
    "fallbacks",
    "fallback_brake",
    "commands_nonfinite",
    "commands_clipped",
    "end_reason",
)


def case_solver(
    out: str, kind: str | None, first: int, count: int, expect_mrm: bool, duration_s: float, max_iter: int | None = None
) -> CaseResult:
    fault = PlannerFault(kind, first, count, max_iter)
    o = Path(out)
    rc, s, err = run_probed(DEFAULT, o, Probes(wrap_planner=fault.wrap), duration_s, can="none")
    if rc != 0 or fault.planner is None:
        return run_failed(rc, err)
    injected = fault.planner.injected
    by_kind = s["planner_failures_by_kind"]
    detected = by_kind[KIND_OF[kind]]
    problems = trace_problems(o)
    if detected != injected:
        problems.append(f"{injected} injected, {detected} counted as {KIND_OF[kind]}")
    if s["mrm"] != expect_mrm:
        problems.append(f"mrm {s['mrm']}, expected {expect_mrm}")
    if s["collision"] or s["road_departure"]:
        problems.append("collision or road departure")
    if s["commands_nonfinite"]:
        problems.append(f"{s['commands_nonfinite']} non-finite commands reached the command guard")
    ey_end = final_lane_offset(o)
    if expect_mrm:
        if s["mrm_standstill_t_s"] is None:
            problems.append("the MRM did not reach standstill")
        if not ey_end < 0.5:
            problems.append(f"stopped {ey_end:.2f} m off the lane centre")
    stop = s["mrm_standstill_t_s"]
    outcome = (
        f"{detected} {KIND_OF[kind]} failures counted; "
        + (
            f"MRM at {s['mrm_t_s']:.1f} s, standstill at {stop if stop is None else round(stop, 2)} s, "
            f"{ey_end:.2f} m off the lane centre"
            if s["mrm"]
            else "no MRM, the planner recovered"
        )
        + "; trace finite, within the actuator limits"
    )
    return {
        "injected": injected,
        "detected": detected,
        "holds": not problems,
        "outcome": outcome if not problems else "; ".join(problems),
        "details": {k: s.get(k) for k in SOLVER_DETAILS},
    }


INFEASIBLE_DETAILS = (
    "planner_failures_by_kind",
    "emergency_braking_periods",
    "mrm",
    "mrm_reason",
    "mrm_t_s",
    "mrm_standstill_t_s",
    "impact_speed_kmh",
    "impact_t_s",
    "collision",
    "sumo_collisions",
)


def case_infeasible(out: str) -> CaseResult:
    """Every lane blocked closer than the braking distance (sumo_nets/scenarios/faults/all_lanes_blocked)."""
    o = Path(out)
    rc, s, err = run_cli(FAULTS / "all_lanes_blocked.toml", o, "--can", "none")
    if rc != 0:
        return run_failed(rc, err)
    calls = sum(n for st, n in s["planner_status"].items() if st != "mrm")  # periods planned on the blocked road
    detected = s["planner_failures"]
    problems = trace_problems(o, gap_may_be_nan=False)
    cols, tr = read_trace(o)
    v0 = float(tr[0, cols.index("vx")])
    d0 = float(tr[0, cols.index("min_gap_m")])
    imp = s["impact_speed_kmh"]
    t = tr[:, cols.index("t")]
    until = s["impact_t_s"] if imp is not None else float(t[-1])
    # the plant's sustained full-braking deceleration (median up to the impact: the tyres' limit at the
    # torque vectoring's friction-circle share), and that deceleration from t = 0 with no delay at all
    a_peak = float(np.median(-tr[(t <= until + 1e-9), cols.index("ax")]))
    floor_kmh = 3.6 * math.sqrt(max(v0 * v0 - 2.0 * a_peak * d0, 0.0))
    if detected != calls:
        problems.append(f"{calls} infeasible periods, {detected} counted")
    if not s["mrm"]:
        problems.append("no MRM")
    if imp is None:
        problems.append("no impact reported (the blocked road cannot be cleared)")
    elif imp > floor_kmh + 1.0:
        problems.append(f"impact at {imp:.1f} km/h, above full braking from the start ({floor_kmh:.1f} km/h)")
    if s["end_reason"] != "duration":
        problems.append(f"end_reason {s['end_reason']}")
    outcome = (
        f"exit 0; impact at {imp:.1f} km/h (full braking at {a_peak:.1f} m/s^2 from t = 0 gives "
        f"{floor_kmh:.1f}; from {3.6 * v0:.0f} km/h, {d0:.1f} m), emergency braking from the first period, "
        f"MRM at {s['mrm_t_s']:.1f} s; trace finite"
        if imp is not None and s["mrm"]
        else ""
    )
    return {
        "injected": calls,
        "detected": detected,
        "holds": not problems,
        "outcome": outcome if not problems else "; ".join(problems),
        "details": {k: s.get(k) for k in INFEASIBLE_DETAILS} | {"floor_kmh": floor_kmh, "a_peak_mps2": a_peak},
    }
