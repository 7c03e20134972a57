"""The campaign of `ecas check` as data: every case with the function that runs it and its arguments."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from .bad_input import case_bad_input
from .can_faults import CAN_FAULTS, case_can
from .determinism import case_pool_vs_dask, case_two_processes
from .limits import case_limits
from .loss_of_control import (
    case_loc,
    case_robust_low_friction,
    case_steer_off,
    case_sumo_only_collision,
    case_weaving,
)
from .signals import case_interrupt, case_sweep_signal
from .soak import case_soak
from .solver_faults import case_infeasible, case_solver
from .standard_manoeuvres import case_fmvss, case_iso, case_iso4138, case_iso7401
from .sumo_faults import SUMO_CASES, case_sumo


@dataclass(frozen=True)
class Case:
    name: str
    group: str
    what: str  # one line for the report
    fn: Callable[..., dict[str, Any]]  # fn(out_dir, **kwargs) -> its result, in a forked child process
    kwargs: Mapping[str, Any] = field(default_factory=dict)
    timeout_s: float = 300.0
    daemon: bool = True  # False: the case starts processes of its own (Dask's nanny)
    in_parent: bool = False  # fn(out_dir, timeout_s=, **kwargs) runs in the campaign's process, forking its own


@dataclass(frozen=True)
class Result:
    name: str
    group: str
    what: str
    injected: object
    detected: object
    holds: bool | None  # None: skipped (not counted)
    outcome: str
    details: dict
    wall_s: float


SOLVER_CASES: tuple[
    tuple[str, str | None, int, int, bool, str, dict[str, Any]], ...
] = (  # name, fault, first planner call, calls, MRM expected, what, extra arguments
    ("solver.max_iter_1", None, 0, 10**9, True, "OSQP max_iter = 1 from the start", {"max_iter": 1}),
    ("solver.nan_state_short", "nan_state", 10, 3, False, "NaN state estimate for 3 periods at 1 s", {}),
    ("solver.nan_state_long", "nan_state", 10, 30, True, "NaN state estimate from 1 s on", {}),
    ("solver.exception_once", "exception", 10, 1, False, "one exception inside the solver call at 1 s", {}),
    ("solver.exception_persistent", "exception", 10, 10**9, True, "the solver call raises from 1 s on", {}),
)


def campaign(quick: bool = False, soak_minutes: float = 2.0) -> list[Case]:
    """The cases in report order. quick: the CI form (shorter runs, 500 limit sequences, no Dask)."""
    dur = 5.0 if quick else 6.0  # the MRM from 1.6 s stops the ego from 80 km/h by ~4.2 s
    can_dur = 5.0 if quick else 8.0
    cases = [
        Case(
            "bad_input",
            "bad input",
            "malformed scenarios, networks, route files, a sweep, options, CAN logs; the plugin API's misuses",
            case_bad_input,
            timeout_s=240.0,
        ),
        Case(
            "solver.infeasible_all_lanes_blocked", "solver", "every lane blocked 20 m ahead at 80 km/h", case_infeasible
        ),
    ]
    for name, kind, first, count, mrm, what, extra in SOLVER_CASES:
        kw = {"kind": kind, "first": first, "count": count, "expect_mrm": mrm, "duration_s": dur, **extra}
        cases.append(Case(name, "solver", what, case_solver, kw))
    for sc, sumo_fault in SUMO_CASES.items():
        cases.append(Case(f"sumo.{sc}", "SUMO", sumo_fault.what, case_sumo, {"scenario": sc}))
    for name, can_fault in CAN_FAULTS.items():
        what = f"{can_fault.spec} over {can_dur:g} s (virtual bus)"
        cases.append(Case(f"can.{name}", "CAN", what, case_can, {"fault": name, "duration_s": can_dur}))
    what = "60 m of ice (mu 0.05) in a R = 250 m arc at 60 km/h, TV off"
    cases.append(Case("loss_of_control.ice_patch", "loss of control", what, case_loc, {"scenario": "ice_patch"}))
    what = "a planner steering 0.08 rad to the left from 3 s on the free R = 750 m road, TV off"
    cases.append(Case("loss_of_control.steer_off", "loss of control", what, case_steer_off))
    what = "a planner whose steering weaves (0.02 rad, 5 s) on the free R = 750 m road, TV off"
    cases.append(Case("loss_of_control.weaving", "loss of control", what, case_weaving))
    what = "robust MPC's pass on R = 500 m at mu = 0.4, 90 km/h: the return within the road"
    cases.append(Case("robust.low_friction", "robust", what, case_robust_low_friction))
    what = "SUMO without its sublane model reports a collision the footprint check does not see"
    cases.append(Case("collision_check.sumo_only", "collision check", what, case_sumo_only_collision))
    for sig in ("SIGINT", "SIGTERM"):
        what = f"{sig} during a 60 s ecas run --realtime --can virtual --can-log"
        cases.append(Case(f"interrupt.{sig.lower()}", "signals", what, case_interrupt, {"signame": sig}, 180.0))
    for sig in ("SIGTERM", "SIGKILL"):
        what = f"{sig} to a sweep's parent while its two workers run"
        cases.append(Case(f"sweep.{sig.lower()}_parent", "signals", what, case_sweep_signal, {"signame": sig}, 180.0))
    n = 500 if quick else 10_000
    what = f"seeded adversarial planner outputs, {n} sequences"
    cases.append(Case("limits.command_path", "limits", what, case_limits, {"sequences": n}))
    what = f"{soak_minutes:g} min, long_loop, 36 looping cars"
    cases.append(Case("soak", "soak", what, case_soak, {"minutes": soak_minutes}, 120.0 + 30.0 * soak_minutes))
    what = "the default scenario with seeded CAN faults, twice"
    cases.append(
        Case("determinism.two_processes", "determinism", what, case_two_processes, {"duration_s": dur}, in_parent=True)
    )
    if not quick:
        what = "2 sweep cases on the pool and on Dask"
        cases.append(
            Case("determinism.pool_vs_dask", "determinism", what, case_pool_vs_dask, timeout_s=300.0, daemon=False)
        )
    for name, tv, what in (
        ("manoeuvre.fmvss126_tv_on", True, "FMVSS 126 sine with dwell, torque vectoring on"),
        ("manoeuvre.fmvss126_tv_off", False, "the same without torque vectoring (reported)"),
    ):
        cases.append(Case(name, "manoeuvre", what, case_fmvss, {"tv": tv}))
    for name, tv, what in (
        ("manoeuvre.iso3888_2_tv_on", True, "ISO 3888-2 double lane change at 80 km/h, TV on"),
        ("manoeuvre.iso3888_2_tv_off", False, "... TV off"),
    ):
        cases.append(Case(name, "manoeuvre", what, case_iso, {"tv": tv}))
    for mu in (1.0, 0.4):
        what = f"ISO 4138 steady-state circular driving, R 100 m, mu {mu:g}: understeer gradient"
        cases.append(Case(f"manoeuvre.iso4138_mu{mu * 10:02.0f}", "manoeuvre", what, case_iso4138, {"mu": mu}))
        what = f"ISO 7401 step steer at 80 km/h, mu {mu:g}: yaw-rate response time"
        cases.append(Case(f"manoeuvre.iso7401_mu{mu * 10:02.0f}", "manoeuvre", what, case_iso7401, {"mu": mu}))
    return cases
