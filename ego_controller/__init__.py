"""ECAS ego stack: reference, constraints, MPC planners, torque vectoring, plant (numpy/scipy only).

from ecas.ego_controller import EgoState, Obstacle, Reference, make_planner

The names below are loaded on first use (PEP 562 module __getattr__), so that importing a light
submodule (errors, params, types) does not load the planners, scipy and the solvers with it: the
start-up of a command pays only for what it uses.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

_WHERE = {
    "ConfigError": ".errors",
    "EcasError": ".errors",
    "InfeasibleError": ".errors",
    "SolverError": ".errors",
    "Plan": ".mpc.base",
    "make_planner": ".mpc.registry",
    "Reference": ".reference",
    "EgoState": ".types",
    "Obstacle": ".types",
    "VehicleMeasurement": ".types",
}

__all__ = [
    "ConfigError",
    "EcasError",
    "EgoState",
    "InfeasibleError",
    "Obstacle",
    "Plan",
    "Reference",
    "SolverError",
    "VehicleMeasurement",
    "make_planner",
]

if TYPE_CHECKING:
    from .errors import ConfigError, EcasError, InfeasibleError, SolverError
    from .mpc.base import Plan
    from .mpc.registry import make_planner
    from .reference import Reference
    from .types import EgoState, Obstacle, VehicleMeasurement


def __getattr__(name: str) -> object:
    where = _WHERE.get(name)
    if where is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(where, __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_WHERE))
