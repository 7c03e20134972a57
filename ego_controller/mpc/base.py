"""What every planner shares: the Planner protocol and the Plan result.

Every planner answers `plan(ego, ref, obstacles, stops=()) -> Plan` and never raises for a solver
failure: the Plan says what went wrong (`status`) and carries a fallback (`fallback`). Stop lines
(signals, yielding, the end of a lane) are lines the ego's front must not pass.
Planners are built by name with `ecas.ego_controller.mpc.registry.make_planner`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from ..constraints import HalfPlane
from ..reference import Reference
from ..types import EgoState, Obstacle, StopLine


@dataclass
class Plan:
    """A planner step's answer.

    status: "solved", or a word for what went wrong ("infeasible", "max_iter", "bad_state",
    "solver_error", "nonfinite_solution"...); fallback: None, "shifted" (previous plan shifted by
    one step, still valid) or "brake" (braking in lane).
    u: (N, 2) [delta rad, a_x m/s^2]; states: (N+1, 4) [x, y, v_x, psi] in the fixed frame.
    """

    status: str
    u: np.ndarray
    states: np.ndarray
    fallback: str | None = None
    solve_time_s: float = 0.0
    iterations: int = 0
    slack_max_m: float = 0.0
    s0: float = 0.0
    e_y: float = 0.0
    e_psi: float = 0.0
    constraints: list[HalfPlane] = field(default_factory=list)  # step-1 half-planes, fixed frame
    active_obstacles: int = 0
    info: dict[str, Any] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.status == "solved"


class Planner(Protocol):
    name: str
    solver: str
    horizon: int

    def plan(
        self, ego: EgoState, ref: Reference, obstacles: list[Obstacle], stops: Sequence[StopLine] = ()
    ) -> Plan: ...

    def reset(self) -> None: ...
