"""ISO 7401:2011 step steer (sec. 10, step input) on the plant: at SPEED_KMH straight ahead, the
road-wheel angle is commanded as a step to the amplitude that gives STEADY_AY_MPS2 in the steady
state (the standard's 4 m/s^2; on a road of low friction at most LOW_MU_AY_FRAC mu g, which keeps
the step inside the tyres' near-linear range as 4 m/s^2 is on a dry road), through the plant's own
steering actuator (its lag and slew, about the standard's steering-wheel rate); the wheel torques
are held at their straight-ahead values (the standard holds the throttle). Time zero is the instant
the road-wheel angle passes 50 % of its step (ISO 7401 10.4). Characteristic values (ISO 7401 10.5):

  - response time T_r: from time zero until the yaw rate first reaches 90 % of its steady value
    (likewise for the lateral acceleration, T_ay);
  - peak response time T_rmax: from time zero to the yaw rate's first peak;
  - overshoot: (r_max - r_ss) / r_ss;
  - steady values: means over STEADY_WINDOW_S after time zero.

Torque vectoring off (the passive vehicle, as ISO 7401 measures it).
"""

from __future__ import annotations

import math

import numpy as np

from ecas.ego_controller.params import G_MPS2, KMH, PlantParams, TyreParams, VehicleParams
from ecas.ego_controller.plant import Plant
from ecas.ego_controller.tyres import linear_understeer_gradient

SPEED_KMH = 80.0  # ISO 7401 9.2: 80 km/h
STEADY_AY_MPS2 = 4.0  # ISO 7401 10.2: steady-state lateral acceleration of the step, 4 m/s^2
LOW_MU_AY_FRAC = 0.45  # ... at most 0.45 mu g (4 m/s^2 is 0.41 g: the standard value on a dry road)
TICK_S = 0.01
PRE_S = 1.0  # straight ahead before the step
POST_S = 4.0  # after the step
STEADY_WINDOW_S = (3.0, 4.0)


def _resistance_torque(plant: Plant, v: float) -> float:
    """Per-wheel torque [N m] that balances drag and rolling resistance at v (straight ahead)."""
    veh = plant.vehicle
    f = veh.drag_coef_n_per_mps2 * v * v + veh.rolling_resistance * veh.mass_kg * G_MPS2
    return 0.25 * f * veh.wheel_radius_m


def _run(amplitude_rad: float, mu: float, vehicle: VehicleParams, tyre: TyreParams, params: PlantParams) -> dict:
    v0 = SPEED_KMH * KMH
    plant = Plant(vehicle, tyre, params, vx=v0)
    t_hold = _resistance_torque(plant, v0)
    torques = (t_hold,) * 4
    mus = (mu,) * 4
    n_pre, n_post = round(PRE_S / TICK_S), round(POST_S / TICK_S)
    rows = []
    for k in range(n_pre + n_post):
        cmd = amplitude_rad if k >= n_pre else 0.0
        plant.advance(TICK_S, cmd, torques, mus)
        m = plant.measure()
        rows.append(((k + 1) * TICK_S - PRE_S, cmd, m.delta, m.r, m.ay, m.beta, m.vx))
    a = np.array(rows)
    return {"t": a[:, 0], "cmd": a[:, 1], "delta": a[:, 2], "r": a[:, 3], "ay": a[:, 4], "beta": a[:, 5], "vx": a[:, 6]}


def _cross_time(t: np.ndarray, y: np.ndarray, level: float, t_from: float) -> float:
    """First time >= t_from at which y reaches level (linear interpolation between samples)."""
    idx = np.nonzero((t >= t_from) & (y >= level))[0]
    if idx.size == 0:
        return math.nan
    i = int(idx[0])
    if i == 0 or t[i - 1] < t_from:
        return float(t[i])
    return float(t[i - 1] + (level - y[i - 1]) / (y[i] - y[i - 1]) * (t[i] - t[i - 1]))


def iso7401(
    mu: float = 1.0,
    vehicle: VehicleParams | None = None,
    tyre: TyreParams | None = None,
    params: PlantParams | None = None,
    with_series: bool = False,
) -> dict:
    """The step steer (module docstring); the record `ecas manoeuvre iso7401` writes (iso7401.json).
    The amplitude is found in two runs: a linear single-track guess, then scaled by the measured
    steady a_y (the response is nearly linear at 4 m/s^2)."""
    vehicle = vehicle or VehicleParams()
    tyre = tyre or TyreParams()
    params = params or PlantParams()
    v0 = SPEED_KMH * KMH
    ay_target = min(STEADY_AY_MPS2, LOW_MU_AY_FRAC * mu * G_MPS2)
    amp = (vehicle.wheelbase_m + linear_understeer_gradient(vehicle, tyre) * v0 * v0) * ay_target / (v0 * v0)
    for _ in range(3):
        run = _run(amp, mu, vehicle, tyre, params)
        win = (run["t"] >= STEADY_WINDOW_S[0]) & (run["t"] <= STEADY_WINDOW_S[1])
        ay_ss = float(run["ay"][win].mean())
        if abs(ay_ss / ay_target - 1.0) < 0.01:
            break
        amp *= ay_target / ay_ss
    t, delta, r, ay = run["t"], run["delta"], run["r"], run["ay"]
    t0 = _cross_time(t, delta, 0.5 * amp, 0.0)
    r_ss = float(r[win].mean())
    i_peak = int(np.argmax(r))
    r_max = float(r[i_peak])
    res = {
        "manoeuvre": "ISO 7401 step steer",
        "mu": mu,
        "speed_kmh": SPEED_KMH,
        "target_ay_mps2": ay_target,
        "amplitude_rad": amp,
        "steady_ay_mps2": ay_ss,
        "steady_yaw_rate_radps": r_ss,
        "yaw_rate_gain_per_s": r_ss / amp,
        "yaw_rate_response_time_s": _cross_time(t, r, 0.9 * r_ss, t0) - t0,
        "yaw_rate_peak_response_time_s": float(t[i_peak]) - t0,
        "yaw_rate_overshoot": (r_max - r_ss) / r_ss,
        "lateral_acceleration_response_time_s": _cross_time(t, ay, 0.9 * ay_ss, t0) - t0,
        "steer_50pct_time_s": t0,
    }
    if with_series:
        res["series"] = {k: v.tolist() for k, v in run.items()}
    return res
