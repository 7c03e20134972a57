"""The planner's input bounds: the steering bound from the lateral-acceleration limit, the braking bound.

One home for the arithmetic, so that whatever else steers or brakes within the planner's limits (its
braking fallback, the engine's lane keeping) uses the planner's own bounds.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..params import G_MPS2, MPCParams, VehicleParams


class InputBounds(NamedTuple):
    """One step's input box: |delta| <= delta_max [rad], a_min <= a_x <= a_max [m/s^2]."""

    delta_max: float
    a_min: float
    a_max: float


def steer_bound(vx_mps: float, mu: float, mpc: MPCParams, vehicle: VehicleParams) -> float:
    """delta_max [rad]: MPCParams.max_steer_rad, and low enough that the steady-state lateral acceleration
    v^2 delta / L stays below max_lat_accel_frac * mu * g (v floored at 1 m/s)."""
    v = max(vx_mps, 1.0)
    return min(mpc.max_steer_rad, mpc.max_lat_accel_frac * mu * G_MPS2 * vehicle.wheelbase_m / (v * v))


def steer_rate_bound(vx_mps: float, mpc: MPCParams) -> float:
    """Planned steering rate bound [rad/s] at speed vx_mps: max_steer_rate_radps at and above
    steer_rate_speed_mps (v_r); below it the rate whose lateral jerk v^2 delta' / L (steady state) equals the
    bound's at v_r, max_steer_rate_radps (v_r / v)^2, up to low_speed_steer_rate_radps. A 90 deg urban turn
    (R ~ 6 m, ~0.45 rad of road-wheel angle) needs the wheels turned within ~1 s; at motorway speed the
    nominal bound is unchanged."""
    base = mpc.max_steer_rate_radps
    v = max(vx_mps, 0.1)
    if v >= mpc.steer_rate_speed_mps:
        return base
    return max(base, min(mpc.low_speed_steer_rate_radps, base * (mpc.steer_rate_speed_mps / v) ** 2))


def input_bounds(vx_mps: float, mu: float, mpc: MPCParams, vehicle: VehicleParams) -> InputBounds:
    """The planner's input bounds at speed vx_mps on friction mu: `steer_bound`; braking down to
    MPCParams.min_ax_mps2 but not beyond 0.9 mu g; traction up to max_ax_mps2."""
    return InputBounds(steer_bound(vx_mps, mu, mpc, vehicle), max(mpc.min_ax_mps2, -0.9 * mu * G_MPS2), mpc.max_ax_mps2)


def bound_rows(n: int, a: float, b: float) -> np.ndarray:
    """(n, 2) rows [a, b] of the QP's input bounds: np.tile([a, b], (n, 1)) without the list round trip."""
    out = np.empty((n, 2))
    out[:, 0] = a
    out[:, 1] = b
    return out
