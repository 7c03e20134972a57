"""The speed loop's pieces outside the torque vectoring's step: the road load it feeds forward and the
continuous speed target it tracks.

* `road_load_n`: the longitudinal resistance of the plant's own parameters (VehicleParams), aerodynamic
  drag c_d v |v| (c_d = 0.5 rho c_w A) plus rolling resistance f_r m g, faded linearly to zero below
  ROLL_FADE_MPS as the plant does (Rajamani 2012, "Vehicle Dynamics and Control", 2nd ed., sec. 4.1-4.2;
  ego_controller/plant.py). Without it the planner pays for the road load with its own a_x and the
  speed settles below its target by T_rl / K_p.
* `SpeedTarget`: v*(t) integrated from the planned acceleration (the plan's own speed profile: the
  model's v' = a_x, zero-order hold), continuous across planner periods instead of restarting from
  the measured speed each period, held within a band of the measured speed so that an acceleration
  the tyres cannot deliver does not wind the target away from the car.
"""

from __future__ import annotations

import math

from .params import G_MPS2, VehicleParams

ROLL_FADE_MPS = 0.1
"""m/s, rolling resistance fades linearly to 0 below this speed: the plant's own regularisation
(plant._V_ROLL_MPS); the feed-forward uses the same so that it matches the plant at standstill too."""


def road_load_n(v_mps: float, vehicle: VehicleParams) -> float:
    """F_rl [N] opposing the motion at body speed v_mps: c_d v |v| + f_r m g sign(v) min(|v| / v_fade, 1)."""
    roll = vehicle.rolling_resistance * vehicle.mass_kg * G_MPS2
    fade = min(abs(v_mps) / ROLL_FADE_MPS, 1.0)
    return vehicle.drag_coef_n_per_mps2 * v_mps * abs(v_mps) + math.copysign(roll * fade, v_mps)


def equivalent_mass_kg(vehicle: VehicleParams) -> float:
    """M + 4 J / R^2 [kg]: the body and the four wheels' rotational inertia seen at the contact patch,
    what a planned acceleration costs in wheel torque, T = R M_eq a (Rajamani 2012 sec. 4.2)."""
    return vehicle.mass_kg + 4.0 * vehicle.wheel_inertia_kgm2 / (vehicle.wheel_radius_m**2)


class SpeedTarget:
    """v* [m/s] at the control rate: v*+ = v* + a_x* dt, within band_mps of the measured speed, >= 0.

    `follow(v)` sets it (the first plan, the engine's own braking laws); `step` continues it."""

    def __init__(self, band_mps: float):
        self.band_mps = band_mps
        self.v_mps = math.nan

    def follow(self, v_mps: float) -> float:
        self.v_mps = max(v_mps, 0.0)
        return self.v_mps

    def step(self, ax_mps2: float, v_meas_mps: float, dt_s: float) -> float:
        v = self.v_mps
        if not math.isfinite(v):
            v = v_meas_mps
        v += ax_mps2 * dt_s
        if math.isfinite(v_meas_mps):
            v = min(max(v, v_meas_mps - self.band_mps), v_meas_mps + self.band_mps)
        self.v_mps = v if v > 0.0 else 0.0
        return self.v_mps
