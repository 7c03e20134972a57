"""ISO 4138:2021 steady-state circular driving, constant-radius method, on the plant: a path-following
driver holds the car on a circle of RADIUS_M (left turn) while the speed is stepped up; at each speed,
once steady, the means over the last MEASURE_S seconds give one point (speed, path radius, lateral
acceleration, road-wheel angle, side slip, yaw rate). The understeer gradient is the slope of
delta - L / R over a_y in the linear range (ISO 4138 sec. 3 and Annex: K = d delta / d a_y minus the
Ackermann term's slope; at a constant radius the Ackermann angle L / R hardly moves), fitted
by least squares over a_y <= LINEAR_FRAC mu g.

The driver is test equipment, not the project's controllers (ISO 4138 measures the vehicle): the
steering holds the yaw rate at v / R (in a steady state the path's radius is v / r, so that is the
constant radius; where on the ground the circle lies does not matter for the measurement) by a PI law
with the Ackermann angle L / R as feed-forward, and a PI speed loop splits its torque equally to the
four wheels (no torque vectoring). The sweep ends at the first speed the driver cannot hold on the
radius (the maximum steady lateral acceleration is the last steady point's).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from ecas.ego_controller.params import G_MPS2, PlantParams, TyreParams, VehicleParams
from ecas.ego_controller.plant import Plant
from ecas.ego_controller.types import VehicleMeasurement

RADIUS_M = 100.0  # ISO 4138 constant-radius method: 100 m is the standard's preferred radius
TICK_S = 0.01
SETTLE_S = 6.0  # after each speed step, before the first measuring window
MAX_SETTLE_S = 40.0  # measuring windows follow each other until one is steady or this much time has passed
MEASURE_S = 2.0  # averaging window
RAMP_MPS2 = 0.5  # speed change between points (quasi-steady)
LINEAR_FRAC = 0.4  # the understeer gradient is fitted over a_y <= 0.4 mu g (the linear range)

MAX_RADIUS_ERR = 0.01  # a point whose path radius v / r is off R by more than 1 % is not steady
STEADY_R_STD_RADPS = 0.002  # ... nor one whose yaw rate still varies more than this (std over MEASURE_S)

# driver gains (test equipment)
KP_YAW = 0.05  # rad per rad/s
KI_YAW = 0.3  # rad per rad
KP_SPEED = 2000.0  # N m per (m/s), total
KI_SPEED = 800.0  # N m per (m/s s), total


@dataclass(frozen=True)
class SteadyPoint:
    """One ISO 4138 point: means over the measuring window (SI units; delta is the road-wheel angle)."""

    v_mps: float
    radius_m: float
    ay_mps2: float
    delta_rad: float
    beta_rad: float
    r_radps: float
    steady: bool


class CircleDriver:
    """Steering (yaw rate at v / R) and speed of the driver on the circle (module docstring)."""

    def __init__(self, wheelbase_m: float, radius_m: float = RADIUS_M) -> None:
        self.L = wheelbase_m
        self.R = radius_m
        self.steer_i = 0.0
        self.speed_i = 0.0

    def steer(self, r: float, v: float) -> float:
        """Road-wheel angle [rad] from the yaw rate r [rad/s] and the CG speed v [m/s]."""
        err = v / self.R - r
        self.steer_i += KI_YAW * err * TICK_S
        return self.L / self.R + KP_YAW * err + self.steer_i

    def torque(self, v_target: float, v: float) -> float:
        err = v_target - v
        self.speed_i += KI_SPEED * err * TICK_S
        return KP_SPEED * err + self.speed_i


def _ay_targets(mu: float) -> list[float]:
    """Lateral accelerations [m/s^2] of the speed steps: 0.5 apart up to 0.6 mu g, then 0.2 apart up to
    0.75 mu g, then 0.1 apart (the limit needs the finer steps)."""
    out, a = [], 0.5
    while a <= 1.1 * mu * G_MPS2:
        out.append(round(a, 6))
        a += 0.5 if a < 0.6 * mu * G_MPS2 else 0.2 if a < 0.75 * mu * G_MPS2 else 0.1
    return out


def steady_circle(
    mu: float = 1.0,
    vehicle: VehicleParams | None = None,
    tyre: TyreParams | None = None,
    plant_params: PlantParams | None = None,
    radius_m: float = RADIUS_M,
) -> list[SteadyPoint]:
    """The speed sweep on the circle; every point measured (the last one may be the unsteady one that ended it)."""
    vehicle = vehicle or VehicleParams()
    targets = _ay_targets(mu)
    v = math.sqrt(targets[0] * radius_m)
    plant = Plant(vehicle, tyre or TyreParams(), plant_params or PlantParams(), vx=v)
    driver = CircleDriver(vehicle.wheelbase_m, radius_m)
    mus = (mu, mu, mu, mu)
    points: list[SteadyPoint] = []
    v_target = v
    ay_prev = 0.0
    for k, ay_t in enumerate(targets):
        v_goal = math.sqrt(ay_t * radius_m)
        if ay_prev > 0.0:  # the integral holds the understeer share of the steering: scale it to the new a_y
            driver.steer_i *= ay_t / ay_prev
        ay_prev = ay_t
        t_settle = SETTLE_S + (3.0 if k == 0 else 0.0)
        for _ in range(int(round(t_settle / TICK_S))):
            v_target = min(v_goal, v_target + RAMP_MPS2 * TICK_S)
            _drive(plant, driver, v_target, mus)
        n_meas = int(round(MEASURE_S / TICK_S))
        rec = np.zeros((n_meas, 5))
        while True:
            for i in range(n_meas):
                v_target = min(v_goal, v_target + RAMP_MPS2 * TICK_S)
                m = _drive(plant, driver, v_target, mus)
                rec[i] = (math.hypot(m.vx, m.vy), m.ay, m.delta, m.beta, m.r)
            t_settle += MEASURE_S
            vm, ay, delta, beta, r = (float(x) for x in rec.mean(axis=0))
            radius = vm / r if r > 1e-9 else math.inf
            steady = abs(radius / radius_m - 1.0) <= MAX_RADIUS_ERR and float(rec[:, 4].std()) <= STEADY_R_STD_RADPS
            if steady or t_settle >= MAX_SETTLE_S or abs(delta) >= 0.98 * plant.params.max_steer_rad:
                break
        points.append(SteadyPoint(vm, radius, ay, delta, beta, r, steady))
        if not steady:
            break
    return points


def _drive(plant: Plant, driver: CircleDriver, v_target: float, mus: tuple[float, ...]) -> VehicleMeasurement:
    """One driver tick; returns the measurement after it."""
    m = plant.measure()
    delta = driver.steer(m.r, math.hypot(m.vx, m.vy))
    t = 0.25 * driver.torque(v_target, m.vx)
    plant.advance(TICK_S, delta, (t, t, t, t), mus)
    return plant.measure()


def understeer_gradient(points: list[SteadyPoint], wheelbase_m: float, ay_max_mps2: float) -> float:
    """K [deg/g]: least-squares slope of delta - L / R [rad] over a_y [m/s^2] of the steady points with
    a_y <= ay_max_mps2 (module docstring), in degrees of road-wheel angle per g."""
    sel = [p for p in points if p.steady and p.ay_mps2 <= ay_max_mps2]
    if len(sel) < 2:
        raise ValueError(f"fewer than 2 steady points at a_y <= {ay_max_mps2:g} m/s^2")
    ay = np.array([p.ay_mps2 for p in sel])
    y = np.array([p.delta_rad - wheelbase_m / p.radius_m for p in sel])
    slope = float(np.polyfit(ay, y, 1)[0])
    return math.degrees(slope) * G_MPS2


def iso4138(mu: float = 1.0, vehicle: VehicleParams | None = None, tyre: TyreParams | None = None) -> dict:
    """The constant-radius test as the record `ecas manoeuvre iso4138` writes (iso4138.json)."""
    vehicle = vehicle or VehicleParams()
    pts = steady_circle(mu, vehicle, tyre)
    steady = [p for p in pts if p.steady]
    fit_max = LINEAR_FRAC * mu * G_MPS2
    return {
        "manoeuvre": "ISO 4138 steady-state circular driving, constant radius",
        "mu": mu,
        "radius_target_m": RADIUS_M,
        "points": [
            {
                k: v
                for k, v in asdict(p).items()
                if k in ("v_mps", "radius_m", "ay_mps2", "delta_rad", "beta_rad", "r_radps")
            }
            | {"steady": p.steady}
            for p in pts
        ],
        "understeer_gradient_deg_per_g": understeer_gradient(pts, vehicle.wheelbase_m, fit_max),
        "fit_ay_max_mps2": fit_max,
        "max_steady_ay_mps2": max(p.ay_mps2 for p in steady) if steady else None,
        "wheelbase_m": vehicle.wheelbase_m,
    }
