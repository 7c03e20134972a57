"""The planners by name: a plain registry of names to classes, and `make_planner`.

Importing this module imports every planner: a planner module that does not import fails here,
loudly, with its own error.
"""

from __future__ import annotations

from typing import Any

from ..errors import ConfigError
from .nominal import NominalMPC
from .offset_free import OffsetFreeMPC
from .robust import RobustMPC
from .solvers import SOLVERS

PLANNERS: dict[str, type[NominalMPC]] = {
    "nominal": NominalMPC,
    "offset_free": OffsetFreeMPC,
    "robust": RobustMPC,
}


def available_planners() -> tuple[str, ...]:
    """The names of the planners (the registry's keys, in its order)."""
    return tuple(PLANNERS)


def make_planner(name: str = "nominal", solver: str = "osqp", **kwargs: Any) -> NominalMPC:
    """A planner by name ("nominal", "offset_free", "robust") on a solver by name ("osqp", "piqp").
    kwargs go to the planner's constructor (vehicle=, mpc=, lead=, solver_settings=, ...; offset_free=
    OffsetFreeParams for "offset_free", robust=RobustParams for "robust", whose construction computes
    the tube sets and raises InfeasibleError when a parameter set makes them empty)."""
    if solver not in SOLVERS:
        raise ConfigError(f"solver: unknown solver {solver!r}; allowed: {', '.join(SOLVERS)}")
    if name not in PLANNERS:
        raise ConfigError(f"planner: unknown planner {name!r}; allowed: {', '.join(PLANNERS)}")
    return PLANNERS[name](solver=solver, **kwargs)
