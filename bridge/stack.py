"""Assembling one ego stack (planner, torque vectoring, plant) from settings."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, NamedTuple

from ecas.ego_controller.mpc.registry import make_planner
from ecas.ego_controller.params import EstimationParams, MPCParams, PlantParams, TVParams, TyreParams, VehicleParams
from ecas.ego_controller.plant import Plant
from ecas.ego_controller.torque_vectoring import TorqueVectoring

from .probes import Probes


@dataclass(frozen=True)
class StackConfig:
    planner: str = "nominal"
    solver: str = "osqp"
    torque_vectoring: bool = True
    vehicle: VehicleParams = field(default_factory=VehicleParams)
    tyre: TyreParams = field(default_factory=TyreParams)
    mpc: MPCParams = field(default_factory=MPCParams)
    tv: TVParams = field(default_factory=TVParams)
    plant: PlantParams = field(default_factory=PlantParams)
    est: EstimationParams = field(default_factory=EstimationParams)  # the controller's belief (friction)


class Stack(NamedTuple):
    planner: Any  # an ecas.ego_controller.mpc planner (or what probes.wrap_planner made of it)
    tv: TorqueVectoring
    plant: Plant


def build_stack(cfg: StackConfig, x: float, y: float, psi: float, v_mps: float, probes: Probes | None = None) -> Stack:
    """(planner, torque vectoring, plant) with the plant at (x, y, psi) rolling at v_mps; the planner
    passed through probes.wrap_planner when given (bridge/probes.py)."""
    planner = make_planner(cfg.planner, solver=cfg.solver, vehicle=cfg.vehicle, mpc=cfg.mpc)
    if probes is not None and probes.wrap_planner is not None:
        planner = probes.wrap_planner(planner)
    tv = TorqueVectoring(cfg.vehicle, cfg.tyre, cfg.tv.with_(enabled=cfg.torque_vectoring), cfg.plant, cfg.est)
    plant = Plant(cfg.vehicle, cfg.tyre, cfg.plant, x=x, y=y, psi=psi, vx=v_mps)
    return Stack(planner, tv, plant)
