"""Tyre-force estimation from the sensor feedback: what the torque vectoring works from.

Inputs each control step: the sensor feedback of VehicleMeasurement that a production car has (yaw rate
r, body accelerations a_x, a_y, wheel speeds omega, road-wheel angle delta; the speed v_x as the ESC's
reference speed) and the wheel torques applied over the last step. The plant's own tyre forces
(VehicleMeasurement.fx, fy, fz) are not read.

* Vertical loads (quasi-static load transfer; Rajamani 2012, "Vehicle Dynamics and Control", 2nd ed.,
  sec. 4.3; Kiencke & Nielsen 2005, "Automotive Control Systems", sec. 7.1):
  F_z,axle = m g l_other / L -/+ m a_x h / L (front -, rear +), each axle's share k_axle of the lateral
  transfer m a_y h / t_axle moved to the outer wheel. k_front is EstimationParams.lateral_transfer_front
  (default: the static axle-load share, the rigid body the plant models).
* Longitudinal forces from each wheel's spin equation J omega' = T - R F_x (Rajamani sec. 4.2;
  Kiencke & Nielsen sec. 7.2): F_x,i = (T_i - J omega'_i) / R, omega' the backward difference over the
  last step and T_i the torque applied over it.
* Lateral forces from the body's lateral and yaw equations (the force estimator of Ray 1997,
  "Nonlinear tire force estimation and road friction identification", Automatica 33, in its
  deterministic form): with the front forces rotated by delta,
  m a_y = S_f + sin(delta) (F_x,FL + F_x,FR) + S_r and
  I_z r' = l_f (S_f + sin(delta) (F_x,FL + F_x,FR)) - l_r S_r + (yaw moment of the longitudinal forces),
  S_f = cos(delta) (F_y,FL + F_y,FR) and S_r = F_y,RL + F_y,RR the axles' lateral forces; solved for S_f,
  S_r and split left/right in proportion to the estimated vertical loads. r' is the backward difference
  of the yaw rate. The lateral-force terms of the track half-width times sin(delta) are left out (below
  1 % of the yaw moment at the planner's steering bound, 0.08 rad).

The plant has no sensor noise, so no filter is applied to the differences; a noisy sensor set would
need one (its lag then enters the torque vectoring's yaw loop). Error sources that remain: the one-step
lag of the differences, the load transfer's dynamics (the estimate is quasi-static), an applied torque
that differs from the one reported (actuator dynamics, a locked wheel's brake), the neglected terms.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from .params import G_MPS2, EstimationParams, VehicleParams
from .types import VehicleMeasurement, Wheels4


@dataclass(frozen=True)
class TyreForces:
    """Tyre forces in each wheel's own frame, f_x forward, f_y to the left [N], and vertical loads [N];
    order FL, FR, RL, RR."""

    fx: Wheels4
    fy: Wheels4
    fz: Wheels4


def plant_forces(meas: VehicleMeasurement) -> TyreForces:
    """The plant's own forces as VehicleMeasurement reports them (a perfect estimator)."""
    return TyreForces(meas.fx, meas.fy, meas.fz)


class ForceEstimator:
    """Tyre forces from the sensor feedback (module docstring). Keeps the previous wheel speeds and yaw
    rate for the backward differences; `reset()` forgets them (the first step after it assumes
    omega' = r' = 0)."""

    def __init__(self, vehicle: VehicleParams = VehicleParams(), est: EstimationParams = EstimationParams()):
        self.vehicle, self.est = vehicle, est
        v = vehicle
        L = v.wheelbase_m
        k_f = v.lr_m / L if est.lateral_transfer_front < 0.0 else est.lateral_transfer_front
        self._c = (
            v.mass_kg,
            v.iz_kgm2,
            L,
            v.lf_m,
            v.lr_m,
            0.5 * v.track_front_m,
            0.5 * v.track_rear_m,
            v.h_cg_m,
            v.wheel_radius_m,
            v.wheel_inertia_kgm2,
            k_f,
        )
        self.reset()

    def reset(self) -> None:
        self._omega: Sequence[float] | None = None
        self._r = 0.0

    def vertical_loads(self, ax_mps2: float, ay_mps2: float) -> Wheels4:
        """Quasi-static F_z [N] at body accelerations a_x, a_y (module docstring), floored at 0."""
        m, _iz, L, lf, lr, hf, hr, h, _R, _J, k_f = self._c
        w = m * G_MPS2
        long = m * ax_mps2 * h / L
        front = 0.5 * (w * lr / L - long)
        rear = 0.5 * (w * lf / L + long)
        lat = m * ay_mps2 * h  # total roll moment of the lateral acceleration [N m]
        df = k_f * lat / (2.0 * hf)  # per wheel, from the inner to the outer one
        dr = (1.0 - k_f) * lat / (2.0 * hr)
        # a_y > 0 (turning left) loads the right (outer) wheels
        fz = (front - df, front + df, rear - dr, rear + dr)
        return (max(fz[0], 0.0), max(fz[1], 0.0), max(fz[2], 0.0), max(fz[3], 0.0))

    def update(self, meas: VehicleMeasurement, applied_nm: Sequence[float], dt_s: float) -> TyreForces:
        """The forces now, from this step's feedback and the torques applied over the last dt_s."""
        m, iz, L, lf, lr, hf, hr, _h, R, J, _k_f = self._c
        omega = meas.omega
        prev = self._omega
        fx = [0.0, 0.0, 0.0, 0.0]
        for i in range(4):
            domega = (omega[i] - prev[i]) / dt_s if prev is not None else 0.0
            fx[i] = (applied_nm[i] - J * domega) / R
        dr = (meas.r - self._r) / dt_s if prev is not None else 0.0
        self._omega = tuple(omega)
        self._r = meas.r
        fz = self.vertical_loads(meas.ax, meas.ay)
        c, s = math.cos(meas.delta), math.sin(meas.delta)
        fxf = fx[0] + fx[1]
        # yaw moment of the longitudinal forces (front ones rotated by delta): -hf (fxb_FL - fxb_FR) - hr (..)
        mz_x = -hf * c * (fx[0] - fx[1]) - hr * (fx[2] - fx[3])
        a = m * meas.ay - s * fxf  # = S_f + S_r
        b = iz * dr - mz_x - lf * s * fxf  # = l_f S_f - l_r S_r
        s_f = (lr * a + b) / L
        s_r = (lf * a - b) / L
        fyf = s_f / c if abs(c) > 0.1 else s_f
        zf, zr = fz[0] + fz[1], fz[2] + fz[3]
        qf = fz[0] / zf if zf > 0.0 else 0.5
        qr = fz[2] / zr if zr > 0.0 else 0.5
        fy = (fyf * qf, fyf * (1.0 - qf), s_r * qr, s_r * (1.0 - qr))
        return TyreForces((fx[0], fx[1], fx[2], fx[3]), fy, fz)
