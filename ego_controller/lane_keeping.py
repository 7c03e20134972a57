"""Lane keeping: the steering law that holds the ego on the reference when no plan is followed.

One law for the planner's braking fallback (mpc/nominal.py), the engine's lane hold and its
minimal-risk manoeuvre (bridge): curvature feed-forward plus lateral and heading feedback,

    delta = L kappa(s) - K_EY e_y - K_EPSI e_psi        [rad]

(the kinematic bicycle's steady-state steering on an arc, Rajamani 2012 eq. 3.21 without slip, plus
a proportional correction), then limited to the steering rate and bound of the planner.
"""

from __future__ import annotations

import math

K_EY_RAD_PER_M = 0.05  # rad/m, lateral-error gain
K_EPSI = 0.5  # rad/rad, heading-error gain
LANE_HOLD_TAU_S = 1.0  # s, time constant of the lateral offset under this law (poles ~3 rad/s, zeta 0.7)


def lane_keeping_steer(kappa_1pm: float, e_y_m: float, e_psi_rad: float, wheelbase_m: float) -> float:
    """The law's steering angle [rad] before the rate and bound limits."""
    return wheelbase_m * kappa_1pm - K_EY_RAD_PER_M * e_y_m - K_EPSI * e_psi_rad


def limit_steer(delta_rad: float, prev_rad: float, max_step_rad: float, max_abs_rad: float) -> float:
    """delta moved at most max_step_rad from prev_rad, then bounded to +/- max_abs_rad; a non-finite
    delta keeps prev_rad."""
    if not math.isfinite(delta_rad):
        return prev_rad
    d = min(max(delta_rad, prev_rad - max_step_rad), prev_rad + max_step_rad)
    return min(max(d, -max_abs_rad), max_abs_rad)
