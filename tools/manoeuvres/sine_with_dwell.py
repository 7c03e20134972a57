"""FMVSS 126 sine with dwell (49 CFR 571.126, S7.9; NHTSA ESC test procedure TP-126): an open-loop
steering input at 80 km/h, throttle released, applied to the plant with the torque-vectoring
stability controller in the loop (its only inputs: the steering command and the current speed,
so T_ff = 0 and only the yaw-moment corrections act).

  - delta_0.3g: the steady-state road-wheel angle that gives 0.3 g at 80 km/h, found on the plant
    by a slowly increasing steer (S7.6: 13.5 deg/s of steering wheel, here ramped on the road wheel
    through the steering ratio);
  - steer: a 0.7 Hz sine of amplitude A = k * delta_0.3g, held for 500 ms at its second peak, then
    completed (S7.9.1); k from 1.5 upwards in steps of 0.5 up to 6.5 (S7.9.4);
  - pass (S5.2.1, S5.2.2, S5.2.3): yaw rate 1.0 s after the completion of steer (COS) <= 35 % of
    its first peak, 1.75 s after COS <= 20 %; lateral displacement of the CG 1.07 s after the
    beginning of steer (BOS) >= 1.83 m (vehicles up to 3500 kg GVWR) for k >= 5.

The steering ratio only converts the standard's steering-wheel rates to road-wheel rates.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ecas.ego_controller.params import G_MPS2, KMH, PlantParams, TVParams, TyreParams, VehicleParams
from ecas.ego_controller.plant import Plant
from ecas.ego_controller.torque_vectoring import TorqueVectoring

STEERING_RATIO = 16.0  # steering wheel / road wheel, a typical passenger-car rack (conversion only)
SIS_RATE_RADPS = math.radians(13.5) / STEERING_RATIO  # S7.6: 13.5 deg/s at the steering wheel
FREQ_HZ = 0.7  # S7.9.1
DWELL_S = 0.5  # S7.9.1
SPEED_KMH = 80.0  # S7.9.2 (50 mph)
TICK_S = 0.01  # the torque vectoring's 100 Hz


@dataclass(frozen=True)
class SineWithDwellResult:
    amplitude_factor: float
    amplitude_rad: float
    torque_vectoring: bool
    yaw_peak_radps: float
    yaw_ratio_1s: float
    yaw_ratio_175s: float
    lateral_displacement_107s_m: float
    passed_yaw: bool
    passed_lateral: bool | None  # None below k = 5, where S5.2.3 does not apply
    max_abs_beta_rad: float

    @property
    def passed(self) -> bool:
        return self.passed_yaw and self.passed_lateral is not False


def _stack(tv_enabled: bool, mu: float) -> tuple[Plant, TorqueVectoring, tuple[float, float, float, float]]:
    vehicle, tyre, plant_p = VehicleParams(), TyreParams(), PlantParams(max_steer_rate_radps=10.0)
    plant = Plant(vehicle, tyre, plant_p, vx=SPEED_KMH * KMH)
    tv = TorqueVectoring(vehicle, tyre, TVParams(enabled=tv_enabled), plant_p)
    return plant, tv, (mu, mu, mu, mu)


def delta_03g(mu: float = 1.0) -> float:
    """Road-wheel angle [rad] at which the plant reaches 0.3 g in a slowly increasing steer at 80 km/h
    (speed held by the speed controller, as the standard's driver holds it)."""
    plant, tv, mus = _stack(False, mu)
    v0 = SPEED_KMH * KMH
    delta = 0.0
    for _ in range(int(20.0 / TICK_S)):
        delta += SIS_RATE_RADPS * TICK_S
        m = plant.measure()
        cmd = tv.step(delta, v0, 0.0, m, mus)
        plant.advance(TICK_S, delta, cmd.torques_nm, mus)
        if abs(plant.measure().ay) >= 0.3 * G_MPS2:
            return delta
    raise RuntimeError("delta_0.3g not reached within 20 s of steering ramp")


def steer_profile(t: np.ndarray, amplitude_rad: float) -> tuple[np.ndarray, float]:
    """The sine-with-dwell road-wheel angle [rad] at times t (s from BOS); returns (delta, t_cos)."""
    w = 2 * math.pi * FREQ_HZ
    t_peak2 = 0.75 / FREQ_HZ
    t_cos = 1.0 / FREQ_HZ + DWELL_S
    d = np.where(t < t_peak2, amplitude_rad * np.sin(w * t), 0.0)
    d = np.where((t >= t_peak2) & (t < t_peak2 + DWELL_S), -amplitude_rad, d)
    tail = (t >= t_peak2 + DWELL_S) & (t < t_cos)
    d = np.where(tail, amplitude_rad * np.sin(w * (t - DWELL_S)), d)
    d = np.where(t < 0, 0.0, d)
    return d, t_cos


def sine_with_dwell(
    amplitude_factor: float, tv_enabled: bool = True, mu: float = 1.0, d03: float | None = None
) -> SineWithDwellResult:
    d03 = delta_03g(mu) if d03 is None else d03
    amp = amplitude_factor * d03
    plant, tv, mus = _stack(tv_enabled, mu)
    t = np.arange(0.0, 6.0, TICK_S)
    delta, t_cos = steer_profile(t, amp)
    yaw = np.zeros_like(t)
    lat = np.zeros_like(t)
    beta = np.zeros_like(t)
    x0, y0, psi0 = plant.measure().X, plant.measure().Y, plant.measure().psi
    for i in range(t.size):
        m = plant.measure()
        cmd = tv.step(float(delta[i]), m.vx, 0.0, m, mus)  # coasting: speed command = current speed
        plant.advance(TICK_S, float(delta[i]), cmd.torques_nm, mus)
        m = plant.measure()
        yaw[i] = m.r
        # lateral displacement of the CG from the initial path (perpendicular to the initial heading)
        lat[i] = -(m.X - x0) * math.sin(psi0) + (m.Y - y0) * math.cos(psi0)
        beta[i] = m.beta
    t_out = t + TICK_S
    first_peak = float(np.max(np.abs(yaw[t_out <= 0.75 / FREQ_HZ + 0.2])))
    r1 = float(np.interp(t_cos + 1.0, t_out, yaw))
    r175 = float(np.interp(t_cos + 1.75, t_out, yaw))
    ratio1, ratio175 = abs(r1) / first_peak, abs(r175) / first_peak
    lat107 = abs(float(np.interp(1.07, t_out, lat)))
    return SineWithDwellResult(
        amplitude_factor,
        amp,
        tv_enabled,
        first_peak,
        ratio1,
        ratio175,
        lat107,
        ratio1 <= 0.35 and ratio175 <= 0.20,
        (lat107 >= 1.83) if amplitude_factor >= 5.0 else None,
        float(np.max(np.abs(beta))),
    )


def fmvss126(tv_enabled: bool = True, mu: float = 1.0, factors: list[float] | None = None) -> dict:
    """The series of S7.9.4 (k = 1.5 .. 6.5 by 0.5); pass when every run passes."""
    d03 = delta_03g(mu)
    factors = factors or [1.5 + 0.5 * i for i in range(11)]
    runs = [sine_with_dwell(k, tv_enabled, mu, d03) for k in factors]
    return {
        "manoeuvre": "FMVSS 126 sine with dwell",
        "torque_vectoring": tv_enabled,
        "mu": mu,
        "delta_03g_rad": d03,
        "pass": all(r.passed for r in runs),
        "runs": [{**r.__dict__, "passed": r.passed} for r in runs],
    }
