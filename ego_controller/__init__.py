"""ECAS ego stack: reference, constraints, MPC planners, torque vectoring, plant (numpy/scipy only).

from ecas.ego_controller import EgoState, Obstacle, Reference, make_planner
"""

from .errors import ConfigError, EcasError, InfeasibleError, SolverError
from .mpc.base import Plan
from .mpc.registry import make_planner
from .reference import Reference
from .types import EgoState, Obstacle, VehicleMeasurement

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
