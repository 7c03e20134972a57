"""Lower-level controller: speed control, command interpreter and weighted-least-squares torque
vectoring (paper: Taherian et al., section "Torque vectoring", label TV; details after Fallah &
Khajepour 2013 [paper ref. Fallah1997] and Chen et al. 2012, "Tire force-based holistic corner
control" [paper ref. holistic]).

Inputs at 100 Hz: the planner's road-wheel angle delta* [rad], speed v* [m/s] and acceleration
a_x* [m/s^2] (held or interpolated by the loop owner), the plant's measurement and the four
friction coefficients. Output: four wheel torques [N m] (drive > 0, brake < 0; FL, FR, RL, RR).

Pipeline of one step (each stage cites its source beside the code):

1. Speed control (paper eq. T_ff, after Jalali et al. 2012): T_ff = K_p (v* - v_x), total over the
   car, plus three terms the paper does not have:
   * a feed-forward of the planned acceleration, ff_accel * M_eq * a_x* * R_eff (M_eq = M + 4 J / R^2,
     speed_loop.equivalent_mass_kg); with the P term alone the speed lags every planned braking by a
     Kp-dependent error (at K_p = 2000 N m/(m/s), 5 m/s^2 of braking needs ~1 m/s of error);
   * a feed-forward of the road load, ff_road_load * R_eff * F_rl(v_x) (speed_loop.road_load_n, the
     plant's own drag and rolling resistance); without it the planner pays for the road load with its
     own a_x and the speed settles T_rl / K_p below its target (0.55 km/h at 80 km/h);
   * an integral term K_i integral (v* - v_x) dt, bounded by integral_max_nm and not integrated while
     the longitudinal request is cut by the friction or actuator bound (conditional integration against
     wind-up; Astrom & Hagglund 2006, "Advanced PID Control", sec. 3.5), for grade, wind and the
     feed-forward's model errors.
   ff_accel = ff_road_load = K_i = 0 restores the paper's form. v* is continuous along the plan
   (speed_loop.SpeedTarget, owned by the loop). The total is split equally to the four wheels (paper:
   "equally distributed").
2. Command interpreter (CIM, paper eq. F_des): desired CG forces F_des = [F_x*, F_y*, G_z*]:
   * yaw-rate reference: steady-state linear bicycle r_ss = v delta / (L + K_us v^2) (Rajamani
     2012, "Vehicle Dynamics and Control", 2nd ed., sec. 3.5 steady-state cornering and ch. 8,
     the ESC target yaw rate; K_us from the tyres' linear cornering stiffness B C D at the static
     axle loads), bounded by yaw_rate_margin * mu g / v (the yaw rate a friction-limited steady
     turn can hold, |a_y| = |v r| <= mu g; Rajamani ch. 8 uses the same bound with 0.85).
     Note: with the simplified Magic Formula (stiffness proportional to Fz) the static-load
     stiffnesses give K_us = 0 exactly (neutral steer); load transfer and combined slip make the
     plant understeer near the limit, which is what the correction then compensates.
     delta is the road-wheel angle actually applied (the measured one, TVParams.yaw_reference
     "applied"): the held planner command is a 10 Hz staircase the road wheels follow 50 ms late, and a
     reference from it fires a yaw-moment pulse at every planner step ("command", for comparisons).
   * F_y* = M v r_ref (steady-state lateral force of that yaw rate, a_y = v r).
   * G_z* = I_z (r_ref - r) / YAW_RATE_TAU_S. In a steady turn the yaw moment is zero, so the
     only desired moment is the one that brings r to r_ref with a first-order time constant.
   * F_x* = T_ff / R_eff, bounded by what the four tyres can transmit longitudinally (friction
     circle minus the present lateral use, and the actuator limits) so that an infeasible speed
     request does not crowd the yaw moment out of the least-squares compromise.
3. Weighted least squares (paper eq. theta f; Chen et al. 2012):
   theta_f = [W_df + W_f + grad_F^T W_E grad_F]^-1 [grad_F^T W_E E - W_f f],  E = F_des - F(f),
   the minimiser of |theta|^2_Wdf + |f + theta|^2_Wf + |E - grad_F theta|^2_WE.
   f are the tyre forces estimated from the sensor feedback (estimation.ForceEstimator; TVParams.forces
   "ideal": the plant's own, a perfect estimator), grad_F the Jacobian of F = [F_x, F_y, G_z]
   with respect to the tyre forces (front forces rotated by the actual road-wheel angle).
   Only the longitudinal corrections are solved for (a 4x4 system): the lateral tyre forces are
   not actuated (no rear or individual steering), and solving all 8 would let the least squares
   assign part of the needed yaw moment to lateral corrections that never happen, so the
   longitudinal part alone would fall short. Solving for the 4 is the 8-variable problem with the
   lateral corrections fixed at zero (infinite W_df on them).
4. Actuation. The Taylor step F(f + theta) ~= F(f) + grad_F theta means theta is a change of the
   tyre forces the wheels transmit now, so each wheel's longitudinal force request is
   f_x,i + theta_x,i and its torque R_eff (f_x,i + theta_x,i). The corrective torque is that
   minus the equal share: dT_i = R_eff (f_x,i + theta_x,i) - T_ff/4. When a wheel transmits exactly
   its share (f_x,i R_eff = T_ff/4, steady state without a correction) this is the paper's
   dT = R_eff theta. The literal reading, T_ff/4 + R_eff theta computed afresh each step from
   forces that already contain the last correction, cancels its own previous action: with wheels
   that realise a command within a step and the default weights (W_E grad_F^T grad_F >> W_df) it
   alternates between almost the full and almost no correction; in closed loop with the project's
   plant (slower wheel/tyre response) it is a damped oscillation closing only part of the error.
   The form used
   here holds a correction the wheels realise and only adds what is still missing
   (tests/unit/test_torque_vectoring.py, fixed-point test).
   dT_i is bounded by TVParams.max_correction_nm; then each wheel's request is kept inside its
   friction circle, |f_x,i| <= sqrt((friction_use mu_i f_z,i)^2 - f_y,i^2) (0 when the lateral
   force alone already uses the budget), then inside the actuator limits (PlantParams).
5. mz_nm: the direct yaw moment of the commanded longitudinal forces' left/right difference,
   (t_f/2) cos(delta) (F_FR - F_FL) + (t_r/2) (F_RR - F_RL), F_i = T_i / R_eff (exactly 0 for an
   equal split; the common-mode term l_f sin(delta) (F_FL + F_FR) is left out: it is not torque
   vectoring and is present without it).

Tuning note: because the fixed point of the incremental correction is the allocation
argmin |F_des - F(f)|^2_WE + |f|^2_Wf over the longitudinal forces, the F_y row, reachable only
through sin(delta) at the front wheels, makes the front wheels drive and the rear ones brake
whenever the lateral force lags M v r_ref (W_f = 0.01 hardly resists it), at a cost in speed
tracking; hence TVParams.w_error_fy = 0 by default (better yaw tracking with less torque effort). The
F_y row is kept because the paper has it.

With TVParams.enabled False (the paper's "without torque vectoring" runs): T_ff split equally,
actuator limits only, no correction, mz_nm = 0. The CIM's F_des is still reported for logs.

Sign conventions (as the plant's, ego_controller/plant.py): body x forward, y left, yaw
counter-clockwise positive; tyre forces in each wheel's frame, f_x forward, f_y to the left.

Cost: plain Python floats (numpy call overhead would dominate at 4x4), no allocation beyond a
few small lists and the result.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .errors import ConfigError
from .estimation import ForceEstimator, TyreForces, plant_forces
from .params import G_MPS2, EstimationParams, PlantParams, TVParams, TyreParams, VehicleParams
from .speed_loop import equivalent_mass_kg, road_load_n
from .types import VehicleMeasurement, Wheels4
from .tyres import linear_understeer_gradient

TV_PERIOD_S = 0.01
"""s, the lower-level control period (100 Hz): the torque vectoring, the command guard, the CAN cycle."""

YAW_RATE_TAU_S = 0.1
"""s, time constant of the yaw-rate tracking in G_z* = I_z (r_ref - r) / tau. Chosen below the
car's own yaw-response time constant (about I_z v / (C_f l_f^2 + C_r l_r^2) = 0.16 s at 80 km/h
and mu = 1, 0.4 s at mu = 0.4) so the torque vectoring speeds the yaw response up rather than
holding it back, and equal to one planner period (MPC t_s = 0.1 s, paper table "parameters").
Candidate for a TVParams field (`yaw_tau_s`)."""

MU_MIN = 0.05
"""-, floor of the effective friction used in the CIM (K_us / mu and the yaw-rate bound); a
smaller or non-positive estimate would make the reference degenerate, not more cautious."""


@dataclass(frozen=True)
class TVCommand:
    """One lower-level command.

    torques_nm: wheel torques FL, FR, RL, RR [N m], drive > 0, brake < 0, within the actuator limits.
    mz_nm: direct yaw moment of the left/right torque difference about the CG [N m] (CCW > 0).
    t_ff_nm: speed controller's total torque T_ff = K_p (v* - v) + feed-forward [N m] (unbounded).
    f_des: CIM's desired CG forces (F_x* [N], F_y* [N], G_z* [N m]).
    r_ref_radps: the CIM's yaw-rate reference [rad/s] (for logs).
    t_int_nm: the speed loop's integral term [N m] (part of t_ff_nm).
    forces: the tyre forces the step worked from (estimated or ideal), None after a fault.
    """

    torques_nm: Wheels4
    mz_nm: float
    t_ff_nm: float
    f_des: tuple[float, float, float]
    r_ref_radps: float = 0.0
    t_int_nm: float = 0.0
    forces: TyreForces | None = None


def wheel_positions(vehicle: VehicleParams) -> tuple[tuple[float, float], ...]:
    """Wheel-centre positions (x forward, y left) [m] relative to the CG, order FL, FR, RL, RR."""
    hf = 0.5 * vehicle.track_front_m
    hr = 0.5 * vehicle.track_rear_m
    return ((vehicle.lf_m, hf), (vehicle.lf_m, -hf), (-vehicle.lr_m, hr), (-vehicle.lr_m, -hr))


def cg_forces(
    fx: Sequence[float], fy: Sequence[float], delta_rad: float, vehicle: VehicleParams = VehicleParams()
) -> tuple[float, float, float]:
    """F(f) = [F_x [N], F_y [N], G_z [N m]] at the CG from tyre forces in the wheel frames
    (paper eqs. F_x(f), F_y(f), G_z(f) and figure "Force conventions"); the front wheels are
    steered by delta_rad, the rear not. Rajamani 2012 sec. 2.5 / Kiencke & Nielsen sec. 7.1."""
    c, s = math.cos(delta_rad), math.sin(delta_rad)
    big_fx = big_fy = gz = 0.0
    for i, (px, py) in enumerate(wheel_positions(vehicle)):
        if i < 2:
            fxb = fx[i] * c - fy[i] * s
            fyb = fx[i] * s + fy[i] * c
        else:
            fxb, fyb = fx[i], fy[i]
        big_fx += fxb
        big_fy += fyb
        gz += px * fyb - py * fxb
    return big_fx, big_fy, gz


def cg_force_jacobian(delta_rad: float, vehicle: VehicleParams = VehicleParams()) -> np.ndarray:
    """grad_F (3 x 8): d[F_x, F_y, G_z] / d[f_x1..f_x4, f_y1..f_y4] (paper eq. grad F(f)).
    F is linear in the tyre forces, so this is exact and depends on the steering angle only."""
    c, s = math.cos(delta_rad), math.sin(delta_rad)
    jac = np.zeros((3, 8))
    for i, (px, py) in enumerate(wheel_positions(vehicle)):
        ci, si = (c, s) if i < 2 else (1.0, 0.0)
        # f_x,i contributes (c, s) in the body frame; f_y,i contributes (-s, c)
        jac[:, i] = (ci, si, px * si - py * ci)
        jac[:, 4 + i] = (-si, ci, px * ci + py * si)
    return jac


def _solve_spd4(a: list[float], b: list[float]) -> list[float]:
    """Solve the symmetric positive definite 4x4 system a x = b (a row-major, 16 entries) by
    Cholesky, in plain floats (a numpy call costs more than the whole factorisation here).
    Pivots are floored at 1e-15 of the trace: at the extreme allowed weights (W_df = 1e-9 against
    W_E = 1e6 on the rank-3 J^T W_E J) rounding could otherwise make the last one negative."""
    a00, a01, a02, a03 = a[0], a[1], a[2], a[3]
    a11, a12, a13 = a[5], a[6], a[7]
    a22, a23 = a[10], a[11]
    a33 = a[15]
    floor = 1e-15 * (a00 + a11 + a22 + a33)
    l00 = math.sqrt(max(a00, floor))
    l10 = a01 / l00
    l20 = a02 / l00
    l30 = a03 / l00
    l11 = math.sqrt(max(a11 - l10 * l10, floor))
    l21 = (a12 - l20 * l10) / l11
    l31 = (a13 - l30 * l10) / l11
    l22 = math.sqrt(max(a22 - l20 * l20 - l21 * l21, floor))
    l32 = (a23 - l30 * l20 - l31 * l21) / l22
    l33 = math.sqrt(max(a33 - l30 * l30 - l31 * l31 - l32 * l32, floor))
    # forward: L y = b
    y0 = b[0] / l00
    y1 = (b[1] - l10 * y0) / l11
    y2 = (b[2] - l20 * y0 - l21 * y1) / l22
    y3 = (b[3] - l30 * y0 - l31 * y1 - l32 * y2) / l33
    # backward: L^T x = y
    x3 = y3 / l33
    x2 = (y2 - l32 * x3) / l22
    x1 = (y1 - l21 * x2 - l31 * x3) / l11
    x0 = (y0 - l10 * x1 - l20 * x2 - l30 * x3) / l00
    return [x0, x1, x2, x3]


class TorqueVectoring:
    """Speed control + CIM + WLS torque vectoring (module docstring). State between steps: the speed
    loop's integral, the force estimator's previous feedback, the torques of the last step (what was
    applied, unless the owner reports otherwise) and `fault_count`; `reset()` clears the first three."""

    def __init__(
        self,
        vehicle: VehicleParams = VehicleParams(),
        tyre: TyreParams = TyreParams(),
        tv: TVParams = TVParams(),
        plant: PlantParams = PlantParams(),
        est: EstimationParams = EstimationParams(),
        period_s: float = TV_PERIOD_S,
    ) -> None:
        for name, value, cls in (
            ("vehicle", vehicle, VehicleParams),
            ("tyre", tyre, TyreParams),
            ("tv", tv, TVParams),
            ("plant", plant, PlantParams),
            ("est", est, EstimationParams),
        ):
            if not isinstance(value, cls):
                raise ConfigError(f"TorqueVectoring.{name}: expected {cls.__name__}, got {value!r}")
        if not (isinstance(period_s, (int, float)) and 0.0 < period_s <= 1.0):
            raise ConfigError(f"TorqueVectoring.period_s: expected a period in (0, 1] s, got {period_s!r}")
        self.vehicle, self.tyre, self.tv, self.plant, self.est = vehicle, tyre, tv, plant, est
        self.period_s = float(period_s)
        self.estimator = ForceEstimator(vehicle, est)
        self.fault_count = 0
        """Steps with a non-finite input (or an overflow inside), answered with zero torque:
        the loop goes on and the owner can count or log the faults."""
        self._m_eq = equivalent_mass_kg(vehicle)
        self.reset()

        m = vehicle.mass_kg
        length = vehicle.wheelbase_m
        # understeer gradient K_us [rad/(m/s^2)] of the linear single-track model at the static
        # axle loads, K_us = (M / L) (l_r / C_f - l_f / C_r) (Rajamani 2012 sec. 3.5), from the
        # plant's tyres (ego_controller/tyres.py)
        k_us = linear_understeer_gradient(vehicle, tyre)
        self.k_us_mu1 = 0.0 if abs(k_us) < 1e-12 else k_us  # exactly neutral: rounding noise only
        self._c = (
            m,
            vehicle.iz_kgm2,
            length,
            vehicle.wheel_radius_m,
            vehicle.lf_m,
            0.5 * vehicle.track_front_m,
            0.5 * vehicle.track_rear_m,
        )

    def reset(self) -> None:
        """Forget the speed loop's integral, the estimator's history and the last torques."""
        self.t_int_nm = 0.0
        self.estimator.reset()
        self._last_torques: Wheels4 = (0.0, 0.0, 0.0, 0.0)

    # ------------------------------------------------------------------ pieces (also for tests)
    def speed_torque(self, v_cmd_mps: float, ax_cmd_mps2: float, vx_mps: float) -> float:
        """T_ff [N m], total: paper eq. T_ff = K_p (v* - v_x) (Jalali et al. 2012) plus the feed-forwards
        of the planned acceleration, ff_accel * M_eq * a_x* * R_eff, and of the road load,
        ff_road_load * R_eff * F_rl(v_x), plus the integral term as it stands (module docstring, stage 1)."""
        tv = self.tv
        radius = self._c[3]
        return (
            tv.kp_speed_nm_per_mps * (v_cmd_mps - vx_mps)
            + tv.ff_accel * self._m_eq * ax_cmd_mps2 * radius
            + tv.ff_road_load * radius * road_load_n(vx_mps, self.vehicle)
            + self.t_int_nm
        )

    def _integrate(self, err_mps: float, saturated: bool) -> None:
        """T_i += K_i e dt unless the request was cut (conditional integration), within +-integral_max."""
        if saturated:
            return
        tv = self.tv
        lim = tv.integral_max_nm
        t_i = self.t_int_nm + tv.ki_speed_nm_per_m * err_mps * self.period_s
        self.t_int_nm = min(max(t_i, -lim), lim)

    def yaw_rate_reference(self, delta_cmd_rad: float, vx_mps: float, mu_eff: float) -> float:
        """r_ref [rad/s]: steady-state bicycle r_ss = v delta / (L + K_us v^2), bounded by
        yaw_rate_margin * mu g / v (Rajamani 2012 sec. 3.5 and ch. 8).

        r_ss uses the body speed itself (>= 0): a car that does not move has no yaw rate to follow, whatever
        the steering; only the friction bound's 1 / v is regularised (by the plant's min_speed_mps)."""
        _m, _iz, length = self._c[:3]
        v_body = max(vx_mps, 0.0)
        v = max(vx_mps, self.plant.min_speed_mps)
        mu_eff = max(mu_eff, MU_MIN)
        # an oversteering reference has no steady state above its critical speed: keep the
        # denominator positive (the friction bound below caps the result anyway)
        # (the plant's cornering stiffness does not scale with friction: friction caps the peak only, so
        # K_us is the dry one on any road; the friction bound below is what low mu changes)
        den = max(length + self.k_us_mu1 * v_body * v_body, 0.1 * length)
        r_ss = v_body * delta_cmd_rad / den
        r_max = self.tv.yaw_rate_margin * mu_eff * G_MPS2 / v
        return min(max(r_ss, -r_max), r_max)

    # ------------------------------------------------------------------ the 100 Hz step
    def step(
        self,
        delta_cmd_rad: float,
        v_cmd_mps: float,
        ax_cmd_mps2: float,
        meas: VehicleMeasurement,
        mu: Sequence[float],
        applied_nm: Sequence[float] | None = None,
    ) -> TVCommand:
        """One lower-level step (module docstring, stages 1-5). mu: the friction the controller believes
        in (FL, FR, RL, RR); applied_nm: the wheel torques the plant got over the last period (after the
        command guard and the ECU), default the last command."""
        if len(mu) != 4:
            raise ConfigError(
                f"TorqueVectoring.step: mu must hold 4 friction coefficients (FL, FR, RL, RR), got {mu!r}"
            )
        applied = self._last_torques if applied_nm is None else applied_nm
        if self.tv.forces == "ideal":
            forces = plant_forces(meas)
        else:
            forces = self.estimator.update(meas, applied, self.period_s)
        fx, fy, fz = forces.fx, forces.fy, forces.fz
        delta_ref = meas.delta if self.tv.yaw_reference == "applied" else delta_cmd_rad
        # one sum detects any NaN/inf among the inputs (finite values that overflow count too)
        probe = (
            delta_cmd_rad
            + delta_ref
            + v_cmd_mps
            + ax_cmd_mps2
            + meas.vx
            + meas.r
            + meas.delta
            + fx[0]
            + fx[1]
            + fx[2]
            + fx[3]
            + fy[0]
            + fy[1]
            + fy[2]
            + fy[3]
            + fz[0]
            + fz[1]
            + fz[2]
            + fz[3]
            + mu[0]
            + mu[1]
            + mu[2]
            + mu[3]
        )
        if not math.isfinite(probe):
            return self._fault()

        tv, plant = self.tv, self.plant
        m, iz, _length, radius, lf, hf, hr = self._c
        t_drive, t_brake = plant.max_drive_torque_nm, plant.max_brake_torque_nm

        # 1. speed control, split equally (paper eq. T_ff)
        t_ff = self.speed_torque(v_cmd_mps, ax_cmd_mps2, meas.vx)
        share = 0.25 * t_ff

        # friction circle per wheel: longitudinal budget left by the present lateral force
        fu = tv.friction_use
        fx_max = [0.0, 0.0, 0.0, 0.0]
        mu_fz = 0.0
        fz_sum = 0.0
        for i in range(4):
            mui = mu[i] if mu[i] > 0.0 else 0.0
            fzi = fz[i] if fz[i] > 0.0 else 0.0
            cap = fu * mui * fzi
            rem = cap * cap - fy[i] * fy[i]
            fx_max[i] = math.sqrt(rem) if rem > 0.0 else 0.0
            mu_fz += mui * fzi
            fz_sum += fzi
        mu_eff = mu_fz / fz_sum if fz_sum > 0.0 else 0.25 * (mu[0] + mu[1] + mu[2] + mu[3])

        # 2. command interpreter: F_des = [F_x*, F_y*, G_z*] (paper eq. F_des)
        r_ref = self.yaw_rate_reference(delta_ref, meas.vx, mu_eff)
        fy_des = m * max(meas.vx, 0.0) * r_ref  # steady state a_y = v r
        gz_des = iz * (r_ref - meas.r) / YAW_RATE_TAU_S
        fx_hi = fx_lo = 0.0  # what the four wheels can transmit, forward and backward [N]
        for i in range(4):
            fx_hi += min(fx_max[i], t_drive / radius)
            fx_lo -= min(fx_max[i], t_brake / radius)
        fx_des = min(max(t_ff / radius, fx_lo), fx_hi)
        f_des = (fx_des, fy_des, gz_des)
        t_int = self.t_int_nm
        self._integrate(v_cmd_mps - meas.vx, fx_des != t_ff / radius)

        if not tv.enabled:
            t = min(max(share, -t_brake), t_drive)
            if not math.isfinite(t_ff + fx_des + fy_des + gz_des + r_ref):
                return self._fault()
            self._last_torques = (t, t, t, t)
            return TVCommand((t, t, t, t), 0.0, t_ff, f_des, r_ref, t_int, forces)

        # 3. weighted least squares on the 4 longitudinal corrections (paper eq. theta f)
        c, s = math.cos(meas.delta), math.sin(meas.delta)
        # present CG forces F(f) (same algebra as cg_forces, unrolled)
        fxb0 = fx[0] * c - fy[0] * s
        fyb0 = fx[0] * s + fy[0] * c
        fxb1 = fx[1] * c - fy[1] * s
        fyb1 = fx[1] * s + fy[1] * c
        f_x = fxb0 + fxb1 + fx[2] + fx[3]
        f_y = fyb0 + fyb1 + fy[2] + fy[3]
        lr = self.vehicle.lr_m
        g_z = lf * (fyb0 + fyb1) - hf * (fxb0 - fxb1) - lr * (fy[2] + fy[3]) - hr * (fx[2] - fx[3])
        ex, ey, ez = fx_des - f_x, fy_des - f_y, gz_des - g_z
        wx, wy, wz = tv.w_error_fx, tv.w_error_fy, tv.w_error_gz
        # Jacobian columns of the longitudinal forces: (dF_x, dF_y, dG_z)/df_x,i
        # (cg_force_jacobian columns 0..3): front (c, s, lf s -+ hf c), rear (1, 0, -+ hr)
        m0 = lf * s - hf * c
        m1 = lf * s + hf * c
        m2 = -hr
        m3 = hr
        d = tv.w_df + tv.w_f
        wxc, wys = wx * c, wy * s
        # A = (W_df + W_f) I + J^T W_E J  (symmetric; rear columns have no F_y part)
        a_ff = wxc * c + wys * s  # front-front F_x/F_y part (same for 0-0, 0-1, 1-1)
        a_fr = wxc  # front-rear F_x part
        a00 = d + a_ff + wz * m0 * m0
        a01 = a_ff + wz * m0 * m1
        a02 = a_fr + wz * m0 * m2
        a03 = a_fr + wz * m0 * m3
        a11 = d + a_ff + wz * m1 * m1
        a12 = a_fr + wz * m1 * m2
        a13 = a_fr + wz * m1 * m3
        a22 = d + wx + wz * m2 * m2
        a23 = wx + wz * m2 * m3
        a33 = d + wx + wz * m3 * m3
        # b = J^T W_E E - W_f f_x
        wf = tv.w_f
        bf = wxc * ex + wys * ey
        wzez = wz * ez
        b = [
            bf + m0 * wzez - wf * fx[0],
            bf + m1 * wzez - wf * fx[1],
            wx * ex + m2 * wzez - wf * fx[2],
            wx * ex + m3 * wzez - wf * fx[3],
        ]
        theta = _solve_spd4([a00, a01, a02, a03, a01, a11, a12, a13, a02, a12, a22, a23, a03, a13, a23, a33], b)

        # 4. torques: request R (f_x,i + theta_i); correction vs. the equal share bounded;
        #    friction circle; actuator limits
        dmax = tv.max_correction_nm
        out = [0.0, 0.0, 0.0, 0.0]
        for i in range(4):
            dt_i = radius * (fx[i] + theta[i]) - share
            dt_i = min(max(dt_i, -dmax), dmax)
            t_i = share + dt_i
            t_fric = radius * fx_max[i]
            t_i = min(max(t_i, -t_fric), t_fric)
            out[i] = min(max(t_i, -t_brake), t_drive)

        # 5. direct yaw moment of the left/right difference
        mz = (hf * c * (out[1] - out[0]) + hr * (out[3] - out[2])) / radius
        # absurd but finite inputs (e.g. 1e300 N) can overflow on the way: answer as a fault
        if not math.isfinite(mz + out[0] + out[1] + out[2] + out[3] + t_ff + fx_des + fy_des + gz_des + r_ref):
            return self._fault()
        torques = (out[0], out[1], out[2], out[3])
        self._last_torques = torques
        return TVCommand(torques, mz, t_ff, f_des, r_ref, t_int, forces)

    def _fault(self) -> TVCommand:
        """Answer to a non-finite input or intermediate: zero torque (coast), counted; the speed loop's
        integral and the estimator's history are cleared (they may hold the bad value)."""
        self.fault_count += 1
        self.reset()
        return TVCommand((0.0, 0.0, 0.0, 0.0), 0.0, 0.0, (0.0, 0.0, 0.0), 0.0)
