"""The prediction model at the limit: in an evasive lane change at 100 km/h the plant does what the default
planner plans. Every engaged plan is driven open loop (its whole input sequence, each input held one
planner period, through the speed target and the torque vectoring) into a copy of the plant, and the copy's
path is compared with the plan's states; the closed loop itself goes on with the first input of each plan.
The reason for the default model (mpc/prediction.resolve_model): the kinematic model's plans are not
followed."""

from __future__ import annotations

import copy
import math

import pytest

from ecas.ego_controller.mpc.registry import make_planner
from ecas.ego_controller.params import KMH, MPCParams, VehicleParams
from ecas.ego_controller.plant import Plant
from ecas.ego_controller.reference import Reference
from ecas.ego_controller.speed_loop import SpeedTarget
from ecas.ego_controller.torque_vectoring import TV_PERIOD_S, TorqueVectoring
from ecas.ego_controller.types import EgoState, Obstacle

pytestmark = pytest.mark.slow

VEH = VehicleParams()
MU1 = (1.0, 1.0, 1.0, 1.0)
TICKS = 10  # control periods per planner period (ts 0.1 s)


def _drive(plant: Plant, tv: TorqueVectoring, target: SpeedTarget, delta: float, ax: float) -> None:
    for _ in range(TICKS):
        m = plant.measure()
        cmd = tv.step(delta, target.step(ax, m.vx, TV_PERIOD_S), ax, m, MU1)
        plant.advance(TV_PERIOD_S, delta, cmd.torques_nm, MU1)


def lane_change(mpc: MPCParams, gap_m: float, v_kmh: float = 100.0, seconds: float = 4.0) -> tuple[float, float]:
    """(peak lateral distance of the plant from its own plans driven open loop [m], peak |y| of the closed
    loop [m]) on a straight two-lane road (lane centre y = 0, 5 m lanes, the left edge at y = 7.5 m), a car
    stopped in the ego's lane with gap_m between the bumpers at the start."""
    ref = Reference.from_curvature([(600.0, 0.0, 0.0)], left_width=7.5, right_width=2.5)
    planner = make_planner("nominal", mpc=mpc)
    tv, plant, target = TorqueVectoring(), Plant(x=20.0, vx=v_kmh * KMH), SpeedTarget(0.5)
    target.follow(v_kmh * KMH)
    ob_x = 20.0 + VEH.cg_to_front_bumper_m + gap_m + 2.25
    obstacles = [Obstacle(ob_x, 0.0, 0.0, 0.0, 4.5, 1.8, "stopped")]
    dev = y_max = 0.0
    for _ in range(int(round(seconds / (TICKS * TV_PERIOD_S)))):
        m = plant.measure()
        plan = planner.plan(EgoState(m.X, m.Y, m.psi, m.vx, m.vy, m.r), ref, obstacles)
        if plan.info.get("engaged", False):
            p2, tv2, tg2 = copy.deepcopy(plant), copy.deepcopy(tv), copy.deepcopy(target)
            for j in range(plan.u.shape[0]):
                _drive(p2, tv2, tg2, float(plan.u[j, 0]), float(plan.u[j, 1]))
                mm = p2.measure()
                px, py, _v, pp = plan.states[j + 1]
                dev = max(dev, abs(-math.sin(pp) * (mm.X - px) + math.cos(pp) * (mm.Y - py)))
        _drive(plant, tv, target, float(plan.u[0, 0]), float(plan.u[0, 1]))
        y_max = max(y_max, abs(plant.measure().Y))
    return dev, y_max


def test_emergency_lane_change_at_100_kmh_the_plant_stays_within_0_3_m_of_the_plan():
    """The default planner (slip_model "auto": the dynamic single-track model), a car stopped 70 m ahead at
    100 km/h (2.5 s): the plant stays within 0.3 m of every plan over its whole horizon (1.4 s; measured
    0.26 m) and completes the lane change on the road (|y| < 7.5 m edge - 0.9 m half width; measured 3.0 m)."""
    dev, y_max = lane_change(MPCParams(), 70.0)
    assert dev < 0.3
    assert 2.0 < y_max < 7.5 - 0.5 * VEH.width_m


def test_the_kinematic_models_plans_are_not_followed_at_100_kmh():
    """The reason for the default: the same manoeuvre planned with the paper's kinematic model leaves its
    plans by more than 0.8 m (measured 1.25 m: the model has no side slip and no yaw dynamics, so the plan
    turns faster than the car can), over four times the dynamic model's 0.3 m bound."""
    dev, _ = lane_change(MPCParams(slip_model="kinematic"), 70.0)
    assert dev > 0.8
