"""The wheel actuators of PlantParams: per wheel an in-wheel motor for drive torque and a friction brake.

A wheel's command > 0 asks the motor for drive torque, < 0 the brake for brake torque (the other's target
is then 0). Each follows its target with a first-order lag (exact discretisation for a held target) and a
rate limit; the motor's torque is also bounded by its power, T |omega| <= max_drive_power_w, at the wheel
speed of the step's start. The brake torque is a magnitude: the plant applies it against the wheel's
rotation (Coulomb friction, plant.py).

One home for this model: the plant steps it as the actuators themselves, and the tyre-force estimator
(estimation.py) steps a copy with the commands to know the torques the wheels got, as a motor
controller's torque estimate and a brake-pressure model do in a production car.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from .params import PlantParams

OMEGA_POWER_MIN_RADPS = 1.0  # the motor power limit P / |omega| is evaluated at |omega| >= this


def lag_gain(tau_s: float, dt_s: float) -> float:
    """Per-step gain of a first-order lag x += (u - x) * gain, exact for a held input."""
    return 1.0 if tau_s <= 0.0 else 1.0 - math.exp(-dt_s / tau_s)


class WheelActuators:
    """Motor and brake torques of the four wheels (FL, FR, RL, RR), stepped every dt_s (module docstring).

    `motor` [N m] (>= 0) and `brake` [N m] (>= 0, a magnitude) are the torques acting over the next step."""

    def __init__(self, params: PlantParams, dt_s: float) -> None:
        self._t_drive = params.max_drive_torque_nm
        self._t_brake = params.max_brake_torque_nm
        self._p_drive = params.max_drive_power_w
        self._motor_gain = lag_gain(params.motor_time_constant_s, dt_s)
        self._motor_step = params.max_motor_rate_nmps * dt_s
        self._brake_gain = lag_gain(params.brake_time_constant_s, dt_s)
        self._brake_step = params.max_brake_rate_nmps * dt_s
        self.motor = [0.0, 0.0, 0.0, 0.0]
        self.brake = [0.0, 0.0, 0.0, 0.0]

    def reset(self) -> None:
        """Both actuators of every wheel at zero torque."""
        self.motor = [0.0, 0.0, 0.0, 0.0]
        self.brake = [0.0, 0.0, 0.0, 0.0]

    def step(self, t0: float, t1: float, t2: float, t3: float, omega: Sequence[float]) -> None:
        """One step towards the commands t0..t3 [N m] (drive > 0, brake < 0) at wheel speeds omega [rad/s]."""
        tmax, bmax = self._t_drive, self._t_brake
        gm, sm, gb, sb = self._motor_gain, self._motor_step, self._brake_gain, self._brake_step
        p_max = self._p_drive
        motor, brake = self.motor, self.brake
        cmds = (t0, t1, t2, t3)
        for i in range(4):
            c = cmds[i]
            if c >= 0.0:
                tm = c if c < tmax else tmax
                tb = 0.0
            else:
                tm = 0.0
                tb = -c if -c < bmax else bmax
            d = (tm - motor[i]) * gm
            if d > sm:
                d = sm
            elif d < -sm:
                d = -sm
            m_i = motor[i] + d
            w = omega[i]
            w = w if w >= 0.0 else -w
            if w < OMEGA_POWER_MIN_RADPS:
                w = OMEGA_POWER_MIN_RADPS
            if m_i * w > p_max:  # power limit of the motor
                m_i = p_max / w
            motor[i] = m_i
            d = (tb - brake[i]) * gb
            if d > sb:
                d = sb
            elif d < -sb:
                d = -sb
            brake[i] += d

    def net_nm(self, omega: Sequence[float]) -> tuple[float, float, float, float]:
        """The torque each wheel's spin equation sees [N m]: motor minus the brake against the rotation
        (a wheel at rest counts as rolling forward)."""
        m, b = self.motor, self.brake
        return (
            m[0] - (b[0] if omega[0] >= 0.0 else -b[0]),
            m[1] - (b[1] if omega[1] >= 0.0 else -b[1]),
            m[2] - (b[2] if omega[2] >= 0.0 else -b[2]),
            m[3] - (b[3] if omega[3] >= 0.0 else -b[3]),
        )


def brake_dead_time_s(params: PlantParams, torque_nm: float) -> float:
    """Dead time [s] equivalent to the brake's build-up for a step command to torque_nm per wheel from zero:
    the lag's time constant (a first-order lag delays a ramp by tau) plus half the rate-limited ramp's
    duration, torque_nm / (2 max_brake_rate_nmps) (the centre of a linear ramp). A bound for a stopping
    distance counts it as travel at the initial speed before full braking."""
    torque = min(max(torque_nm, 0.0), params.max_brake_torque_nm)
    return params.brake_time_constant_s + torque / params.max_brake_rate_nmps / 2.0
