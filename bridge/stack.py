"""Assembling one ego stack (planner, torque vectoring, plant) from settings."""

from __future__ import annotations

from dataclasses import dataclass, field

from ecas.ego_controller.mpc.registry import make_planner
from ecas.ego_controller.params import MPCParams, PlantParams, TVParams, TyreParams, VehicleParams
from ecas.ego_controller.plant import Plant
from ecas.ego_controller.torque_vectoring import TorqueVectoring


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


def build_stack(cfg: StackConfig, x: float, y: float, psi: float, v_mps: float):
    """(planner, torque vectoring, plant) with the plant at (x, y, psi) rolling at v_mps."""
    planner = make_planner(cfg.planner, solver=cfg.solver, vehicle=cfg.vehicle, mpc=cfg.mpc)
    tv = TorqueVectoring(cfg.vehicle, cfg.tyre, cfg.tv.with_(enabled=cfg.torque_vectoring), cfg.plant)
    plant = Plant(cfg.vehicle, cfg.tyre, cfg.plant, x=x, y=y, psi=psi, vx=v_mps)
    return planner, tv, plant
