"""Nonlinear two-track (four-wheel) vehicle plant, the "real car" the controllers drive.

States (SI units), in the order of `Plant.state_vector()`:
    X, Y [m]      CG position in the fixed frame
    psi [rad]     heading, counter-clockwise from +x
    vx, vy [m/s]  CG velocity in the body frame (x forward, y to the left)
    r [rad/s]     yaw rate
    omega_FL, omega_FR, omega_RL, omega_RR [rad/s]   wheel spin speeds
    delta [rad]   actual road-wheel steering angle of both front wheels
Inputs per step: road-wheel steering command [rad], four wheel torques [N m] (drive > 0,
brake < 0), four friction coefficients mu [-] (order FL, FR, RL, RR everywhere).

Model (plain Python floats and `math` in the step: at this size numpy call overhead dominates):

References (chapter level): [R] Rajamani, "Vehicle Dynamics and Control", 2nd ed., Springer
2012: ch. 2 (lateral / bicycle dynamics), ch. 4 (longitudinal dynamics: drag, rolling
resistance, slip ratio, wheel dynamics, load transfer), ch. 13 (tyre models). [P] Pacejka,
"Tire and Vehicle Dynamics", 3rd ed., Butterworth-Heinemann 2012: ch. 1 (slip definitions),
ch. 4 (Magic Formula; similarity method for combined slip), relaxation-length transient model.
[KN] Kiencke & Nielsen, "Automotive Control Systems", 2nd ed., Springer 2005 (two-track model,
wheel dynamics).

* Body: planar rigid body with three degrees of freedom, forces of four tyres, aerodynamic drag
  and rolling resistance [R ch. 2, 4; KN two-track model].
* Wheel-centre velocities include the yaw-rate lever arms (track half-widths, lf, lr); slip ratio
  kappa = (omega R - v_long) / |v_long| and slip angle tan(alpha) = -v_lat / |v_long| in each
  wheel's frame [P ch. 1; R ch. 4], the denominator regularised to max(|v_long|, min_speed_mps).
* Tyres: Magic Formula 6.1 with load sensitivity, per axle (ego_controller/tyres.py: the
  published passenger-car parameter set, the road's mu as the MF friction scale that keeps the
  cornering stiffness, combined slip by the similarity method, so sqrt((Fx/Dx)^2 + (Fy/Dy)^2) <= 1
  at every load and friction). The lateral slip is tan(alpha) = -v_lat / |v_long| (MF convention).
  Lateral relaxation [P ch. 7]: the lateral slip the tyre sees follows the kinematic one with the
  time constant sigma / |v| (sigma: the MF 6.1 relaxation length at the axle's static load,
  tyres.relaxation_length_m), integrated exactly per step.
* Vertical loads: static axle loads from lf, lr plus longitudinal and lateral load transfer from
  h_cg, the wheelbase and the track widths, using the previous step's body accelerations; the
  lateral transfer m a_y h (roll axis at the ground) is split between the axles by the
  roll-stiffness distribution (VehicleParams.roll_stiffness_front_share) [Milliken & Milliken
  1995, "Race Car Vehicle Dynamics", ch. 18, lateral load transfer]: with load-sensitive tyres a
  front-biased share takes more grip and cornering stiffness off the front axle, i.e. more
  understeer as a_y grows. Fz is clamped at 0 (wheel lift).
* Steering actuator: command saturated to +-max_steer, first-order lag (exact discretisation),
  slew-rate limit, then saturation of the angle itself.
* Wheel actuators (PlantParams): a command > 0 asks the in-wheel motor for drive torque, < 0 the
  friction brake for brake torque (the other's target is then 0); each follows its target with a
  first-order lag (exact discretisation) and a rate limit, the motor's torque also within its power,
  T |omega| <= max_drive_power_w. The brake torque opposes the wheel's rotation and can stop the
  wheel but never reverse it (Coulomb friction with stiction, resolved inside the implicit update
  below).

Integration: fixed step dt, semi-implicit Euler. The wheel spin is stiff at low speed (its
eigenvalue is about -R^2 C_kappa / (J v), i.e. ~ -5000 1/s at 1 m/s against 1/dt = 500 1/s), and
at the regularisation speed the body's longitudinal slip mode is fast too. So the longitudinal
subsystem (vx and the four wheel speeds) is integrated linearly implicitly (Rosenbrock-Euler):
the tyre forces are linearised in the slip with a stiffness k = dFx/dkappa (the tangent of the
combined-slip curve, floored so that one step cannot overshoot zero slip:
k >= Fx/kappa - v / (dt (R^2/J + 4/m)), and k >= 0), and the resulting arrow-shaped 5x5 linear
system is solved in closed form. Equilibria (T = R Fx) are unchanged by the linearisation. The
friction brake enters as a Coulomb torque with stiction inside that update. Lateral velocity, yaw
rate and pose are explicit (velocities first, then the pose with the new velocities); their
fastest modes at the regularisation speed are ~ -240 1/s (vy) and ~ -280 1/s (r) at the defaults,
so dt * lambda ~ 0.5 at min_speed_mps = 0.5 m/s; lowering min_speed_mps below ~0.3 m/s at
dt = 2 ms would make these explicit modes ring or diverge at standstill.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from .errors import ConfigError, EcasError
from .params import G_MPS2, PlantParams, TyreParams, VehicleParams
from .types import VehicleMeasurement, Wheels4
from .tyres import AxleTyre, combined_forces, relaxation_length_m, static_wheel_loads

_sin = math.sin
_cos = math.cos
_exp = math.exp

_V_ROLL_MPS = 0.1  # rolling resistance fades linearly to 0 below this speed (no chatter at rest)
_OMEGA_POWER_MIN_RADPS = 1.0  # the motor power limit P / |omega| is evaluated at |omega| >= this


@dataclass(frozen=True)
class ActuatorTorques:
    """Applied torques per wheel (FL, FR, RL, RR) [N m]: motor drive torque (>= 0) and brake torque
    magnitude (>= 0, opposing the wheel's rotation)."""

    motor_nm: Wheels4
    brake_nm: Wheels4


def _lag_gain(tau_s: float, dt_s: float) -> float:
    """Per-step gain of a first-order lag x += (u - x) * gain, exact for a held input."""
    return 1.0 if tau_s <= 0.0 else 1.0 - math.exp(-dt_s / tau_s)


class Plant:
    """The nonlinear two-track vehicle. See the module docstring for the model and sources."""

    def __init__(
        self,
        vehicle: VehicleParams = VehicleParams(),
        tyre: TyreParams = TyreParams(),
        params: PlantParams = PlantParams(),
        *,
        x: float = 0.0,
        y: float = 0.0,
        psi: float = 0.0,
        vx: float = 0.0,
    ) -> None:
        for name, v in (("x", x), ("y", y), ("psi", psi), ("vx", vx)):
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ConfigError(f"Plant.{name}: expected a finite number, got {v!r}")
        self.vehicle = vehicle
        self.tyre = tyre
        self.params = params

        m = vehicle.mass_kg
        lf, lr = vehicle.lf_m, vehicle.lr_m
        wb = lf + lr
        h = vehicle.h_cg_m
        self._dt = params.dt_s
        self._m = m
        self._iz = vehicle.iz_kgm2
        self._R = vehicle.wheel_radius_m
        self._J = vehicle.wheel_inertia_kgm2
        self._vmin = params.min_speed_mps
        self._cdrag = vehicle.drag_coef_n_per_mps2
        self._froll = vehicle.rolling_resistance * m * G_MPS2  # N, f_r (Fzf + Fzr) [R ch. 4]
        # wheel positions relative to the CG in the body frame [m], order FL, FR, RL, RR
        hf, hr = 0.5 * vehicle.track_front_m, 0.5 * vehicle.track_rear_m
        self._pos = ((lf, hf), (lf, -hf), (-lr, hr), (-lr, -hr))
        # vertical loads [N] = static -+ kx * ax -+ ky_axle * ay [R ch. 4; Milliken ch. 18]: the
        # lateral transfer per axle is m ay h / track times the axle's roll-stiffness share.
        # Front loses and rear gains under +ax; left loses and right gains under +ay.
        self._fz_f0, self._fz_r0 = static_wheel_loads(vehicle)
        self._kx = 0.5 * m * h / wb  # N per m/s^2, per wheel
        share = vehicle.roll_stiffness_front_share
        self._ky_f = m * h * share / vehicle.track_front_m  # N per m/s^2
        self._ky_r = m * h * (1.0 - share) / vehicle.track_rear_m

        # tyres per wheel (front, front, rear, rear) and the lateral relaxation length per axle
        front = AxleTyre.of(tyre, tyre.lky_front)
        rear = AxleTyre.of(tyre, tyre.lky_rear)
        self._tyres = (front, front, rear, rear)
        sig_f = relaxation_length_m(tyre, self._fz_f0)
        sig_r = relaxation_length_m(tyre, self._fz_r0)
        self._relax = tyre.lsgal > 0.0 and sig_f > 0.0 and sig_r > 0.0
        self._inv_sigma = (1.0 / sig_f, 1.0 / sig_f, 1.0 / sig_r, 1.0 / sig_r) if self._relax else (0.0,) * 4
        # 1 / (dt (R^2 / J + 4 / m)) [N s/m]: bounds the implicit wheel stiffness (module docstring)
        self._inv_h = 1.0 / (self._dt * (self._R**2 / self._J + 4.0 / m))

        # steering actuator
        self._steer_gain = _lag_gain(params.steer_time_constant_s, self._dt)
        self._steer_step = params.max_steer_rate_radps * self._dt  # max change per step [rad]
        self._steer_max = params.max_steer_rad
        # wheel actuators: motor (drive) and friction brake
        self._t_drive = params.max_drive_torque_nm
        self._t_brake = params.max_brake_torque_nm
        self._p_drive = params.max_drive_power_w
        self._motor_gain = _lag_gain(params.motor_time_constant_s, self._dt)
        self._motor_step = params.max_motor_rate_nmps * self._dt
        self._brake_gain = _lag_gain(params.brake_time_constant_s, self._dt)
        self._brake_step = params.max_brake_rate_nmps * self._dt

        w0 = vx / self._R
        # X, Y, psi, vx, vy, r, omega FL, FR, RL, RR, delta
        self._s = [float(x), float(y), float(psi), float(vx), 0.0, 0.0, w0, w0, w0, w0, 0.0]
        self._ax = 0.0  # previous step's body accelerations [m/s^2], for the load transfer
        self._ay = 0.0
        self._slip_y = [0.0, 0.0, 0.0, 0.0]  # relaxed lateral slips tan(alpha) [-] (relaxation on only)
        self._motor = [0.0, 0.0, 0.0, 0.0]  # applied motor torques [N m], >= 0
        self._brake = [0.0, 0.0, 0.0, 0.0]  # applied brake torques [N m], >= 0 (magnitude)
        self._mu = (1.0, 1.0, 1.0, 1.0)  # the last step's friction, for measure()
        self._n = 0

    # ------------------------------------------------------------------ properties
    @property
    def time_s(self) -> float:
        """Simulated time [s] since construction (steps * dt, no accumulated rounding)."""
        return self._n * self._dt

    @property
    def dt_s(self) -> float:
        return self._dt

    def actuator_torques(self) -> ActuatorTorques:
        """The wheel actuators' present torques (what acts on the wheels in the next step's update)."""
        m, b = self._motor, self._brake
        return ActuatorTorques((m[0], m[1], m[2], m[3]), (b[0], b[1], b[2], b[3]))

    def state_vector(self) -> np.ndarray:
        """Copy of the 11 states: X, Y, psi, vx, vy, r, omega FL, FR, RL, RR, delta."""
        return np.array(self._s, dtype=float)

    # ------------------------------------------------------------------ inputs
    def _inputs(
        self, steer_cmd_rad: float, torques_nm: Sequence[float], mu: Sequence[float]
    ) -> tuple[float, float, float, float, float, float, float, float, float]:
        """Floats (numpy scalars would make every later operation several times slower) and checks."""
        try:
            t0, t1, t2, t3 = torques_nm
            m0, m1, m2, m3 = mu
            vals = (
                float(steer_cmd_rad),
                float(t0),
                float(t1),
                float(t2),
                float(t3),
                float(m0),
                float(m1),
                float(m2),
                float(m3),
            )
        except (TypeError, ValueError) as exc:
            raise EcasError(
                f"Plant.step: expected a steering angle and 4 torques and 4 friction "
                f"coefficients (FL, FR, RL, RR), got {steer_cmd_rad!r}, {torques_nm!r}, "
                f"{mu!r}"
            ) from exc
        s = sum(vals)
        if not (s - s == 0.0) or vals[5] < 0.0 or vals[6] < 0.0 or vals[7] < 0.0 or vals[8] < 0.0:
            self._reject(vals)  # slow path: name the bad value (or accept a sum overflow)
        return vals

    @staticmethod
    def _reject(vals: tuple[float, ...]) -> None:
        names = (
            "steer_cmd_rad",
            "torque FL",
            "torque FR",
            "torque RL",
            "torque RR",
            "mu FL",
            "mu FR",
            "mu RL",
            "mu RR",
        )
        for name, v in zip(names, vals, strict=True):
            if not math.isfinite(v):
                raise EcasError(
                    f"Plant.step: non-finite command {name} = {v!r}; the controller must send finite commands"
                )
            if name.startswith("mu") and v < 0.0:
                raise EcasError(f"Plant.step: friction {name} = {v!r} is negative")

    # ------------------------------------------------------------------ model
    def _forces(
        self, s: Any, mu0: float, mu1: float, mu2: float, mu3: float, ax_prev: float, ay_prev: float
    ) -> tuple[Any, ...]:
        """Tyre and body forces at state s (load transfer from ax_prev, ay_prev).

        Returns (FX, FY, MZ, fx, fy, fz, k, vden, slip_kin, dmax): body-frame force sums [N] and
        yaw moment [N m] (tyres + drag + rolling resistance), and per-wheel lists: tyre forces in
        the wheel frame [N], loads [N], the longitudinal stiffness dFx/dkappa [N] used by the
        implicit step (module docstring), regularised wheel speed [m/s], the kinematic lateral
        slip tan(alpha) [-] and the peak longitudinal force D_x [N]."""
        vx, vy, r = s[3], s[4], s[5]
        delta = s[10]
        cd, sd = _cos(delta), _sin(delta)
        R, vmin = self._R, self._vmin
        inv_h = self._inv_h
        relax = self._relax
        slip_y = self._slip_y
        pos = self._pos
        tyres = self._tyres

        dfx = self._kx * ax_prev
        dfy_f = self._ky_f * ay_prev
        dfy_r = self._ky_r * ay_prev
        fzs = (
            self._fz_f0 - dfx - dfy_f,
            self._fz_f0 - dfx + dfy_f,
            self._fz_r0 + dfx - dfy_r,
            self._fz_r0 + dfx + dfy_r,
        )
        mus = (mu0, mu1, mu2, mu3)

        fx_l = [0.0, 0.0, 0.0, 0.0]
        fy_l = [0.0, 0.0, 0.0, 0.0]
        fz_l = [0.0, 0.0, 0.0, 0.0]
        k_l = [0.0, 0.0, 0.0, 0.0]
        vden_l = [0.0, 0.0, 0.0, 0.0]
        skin_l = [0.0, 0.0, 0.0, 0.0]
        dmax_l = [0.0, 0.0, 0.0, 0.0]
        FX = FY = MZ = 0.0
        for i in range(4):
            px, py = pos[i]
            # wheel-centre velocity in the body frame: v + r x p [R ch. 2; KN]
            vxw = vx - r * py
            vyw = vy + r * px
            if i < 2:  # front: rotate into the steered wheel frame
                vl = vxw * cd + vyw * sd
                vt = vyw * cd - vxw * sd
            else:
                vl = vxw
                vt = vyw
            vden = vl if vl >= 0.0 else -vl
            if vden < vmin:
                vden = vmin
            # slip ratio and lateral slip tan(alpha) [P ch. 1, ch. 4], alpha > 0 gives Fy > 0
            kappa = (s[6 + i] * R - vl) / vden
            sy = -vt / vden
            skin_l[i] = sy
            if relax:
                sy = slip_y[i]
            fz = fzs[i]
            if fz < 0.0:
                fz = 0.0
            fx, fy, k, dmax = combined_forces(kappa, sy, fz, mus[i], tyres[i])
            # smallest stiffness with which the implicit step cannot overshoot zero slip
            if kappa != 0.0:
                k_min = fx / kappa - vden * inv_h
                if k < k_min:
                    k = k_min
            if k < 0.0:
                k = 0.0
            fx_l[i] = fx
            fy_l[i] = fy
            fz_l[i] = fz
            k_l[i] = k
            vden_l[i] = vden
            dmax_l[i] = dmax
            if i < 2:  # wheel frame -> body frame
                fxb = fx * cd - fy * sd
                fyb = fx * sd + fy * cd
            else:
                fxb = fx
                fyb = fy
            FX += fxb
            FY += fyb
            MZ += px * fyb - py * fxb
        # aerodynamic drag 0.5 rho cd A vx|vx| and rolling resistance f_r m g [R ch. 4]
        roll = vx / _V_ROLL_MPS
        if roll > 1.0:
            roll = 1.0
        elif roll < -1.0:
            roll = -1.0
        FX -= self._cdrag * vx * (vx if vx >= 0.0 else -vx) + self._froll * roll
        return FX, FY, MZ, fx_l, fy_l, fz_l, k_l, vden_l, skin_l, dmax_l

    def _actuators(self, t0: float, t1: float, t2: float, t3: float) -> None:
        """One step of the motors and brakes towards the commands (module docstring, PlantParams)."""
        tmax, bmax = self._t_drive, self._t_brake
        gm, sm, gb, sb = self._motor_gain, self._motor_step, self._brake_gain, self._brake_step
        p_max = self._p_drive
        motor, brake, s = self._motor, self._brake, self._s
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
            w = s[6 + i]
            w = w if w >= 0.0 else -w
            if w < _OMEGA_POWER_MIN_RADPS:
                w = _OMEGA_POWER_MIN_RADPS
            if m_i * w > p_max:  # power limit of the motor
                m_i = p_max / w
            motor[i] = m_i
            d = (tb - brake[i]) * gb
            if d > sb:
                d = sb
            elif d < -sb:
                d = -sb
            brake[i] += d

    def _step(
        self,
        steer_cmd: float,
        t0: float,
        t1: float,
        t2: float,
        t3: float,
        mu0: float,
        mu1: float,
        mu2: float,
        mu3: float,
    ) -> None:
        s = self._s
        dt = self._dt
        self._actuators(t0, t1, t2, t3)
        FX, FY, MZ, fx_l, _fy, _fz, k_l, vden_l, skin_l, dmax_l = self._forces(
            s, mu0, mu1, mu2, mu3, self._ax, self._ay
        )
        X, Y, psi, vx, vy, r = s[0], s[1], s[2], s[3], s[4], s[5]
        m, R, J = self._m, self._R, self._J
        cd = _cos(s[10])
        motor, brake = self._motor, self._brake

        # Longitudinal subsystem (vx and the four wheel speeds), linearly implicit Euler.
        # Per wheel i with stiffness k_i = dFx/dkappa and g_i = dt k_i / vden_i [kg]:
        #   Fx_i' = Fx_i + (k_i / vden_i) (R dw_i - e_i dvx),  e_i = cos(delta) front, 1 rear
        #   wheel: J dw_i = dt (T_i - R Fx_i')         [R ch. 4; KN]
        #   body:  m dvx  = dt (FX + m r vy) + sum e_i (Fx_i' - Fx_i)
        # so dw_i = (b_i + R g_i e_i dvx) / (J + R^2 g_i), and dvx from the arrow-shaped system.
        # Friction brake: Coulomb torque opposing rotation with stiction; it can stop a wheel but
        # not reverse it. The lock decision uses dvx from a first pass that treats the brake as a
        # plain torque against the present rotation; dvx is then recomputed from the body equation
        # with the final wheel speeds, and a wheel whose linearised force Fx_i' would leave
        # [-D_x, D_x] (e.g. a wheel that locked within the step) enters the body with that clamped
        # force instead.
        gs = [0.0, 0.0, 0.0, 0.0]
        js = [0.0, 0.0, 0.0, 0.0]
        bs = [0.0, 0.0, 0.0, 0.0]
        dws = [0.0, 0.0, 0.0, 0.0]
        b0 = dt * (FX + m * r * vy)
        num = b0
        den = m
        for i in range(4):
            e = cd if i < 2 else 1.0
            g = dt * k_l[i] / vden_l[i]
            ji = J + R * R * g
            b = dt * (motor[i] - R * fx_l[i])  # motor torque and tyre force, without the brake
            gs[i] = g
            js[i] = ji
            bs[i] = b
            tb = brake[i] if s[6 + i] >= 0.0 else -brake[i]
            # eliminate dw_i from the body equation (brake as a plain torque in this first pass)
            num += e * g * R * (b - dt * tb) / ji
            den += e * e * g * J / ji
        dvx = num / den  # first pass
        num = b0
        den = m
        for i in range(4):
            e = cd if i < 2 else 1.0
            g, ji = gs[i], js[i]
            w = s[6 + i]
            w_free = w + (bs[i] + R * g * e * dvx) / ji  # without the brake
            db = dt * brake[i] / ji
            if w_free > db:
                w_n = w_free - db
            elif w_free < -db:
                w_n = w_free + db
            else:
                w_n = 0.0
            s[6 + i] = w_n
            dws[i] = w_n - w
            num += e * g * R * (w_n - w)
            den += e * e * g
        dvx = num / den
        for i in range(4):
            e = cd if i < 2 else 1.0
            g = gs[i]
            f_new = fx_l[i] + g * (R * dws[i] - e * dvx) / dt
            f_max = dmax_l[i]
            if f_new > f_max or f_new < -f_max:
                f_new = f_max if f_new > 0.0 else -f_max
                # replace the wheel's linear term by the clamped force change (same dvx pass)
                num += e * (dt * (f_new - fx_l[i]) - g * R * dws[i])
                den -= e * e * g
                dvx = num / den

        # lateral and yaw: explicit; body: m (vx' - r vy) = FX, m (vy' + r vx) = FY, Iz r' = MZ
        # [R ch. 2; KN], then the pose with the new velocities (semi-implicit Euler)
        vx_n = vx + dvx
        vy_n = vy + dt * (FY / m - r * vx)
        r_n = r + dt * MZ / self._iz
        psi_n = psi + dt * r_n
        c, sn = _cos(psi_n), _sin(psi_n)
        s[0] = X + dt * (vx_n * c - vy_n * sn)
        s[1] = Y + dt * (vx_n * sn + vy_n * c)
        s[2] = psi_n
        s[3] = vx_n
        s[4] = vy_n
        s[5] = r_n
        # body-frame CG accelerations of this step (accelerometer), for the next load transfer
        self._ax = dvx / dt - r * vy
        self._ay = FY / m

        # lateral relaxation: exact first-order lag with time constant sigma / v [P ch. 7]
        if self._relax:
            sl = self._slip_y
            inv_sig = self._inv_sigma
            for i in range(4):
                sl[i] += (skin_l[i] - sl[i]) * (1.0 - _exp(-dt * vden_l[i] * inv_sig[i]))

        # steering actuator: saturate command, first-order lag, slew limit, saturate angle
        smax = self._steer_max
        if steer_cmd > smax:
            steer_cmd = smax
        elif steer_cmd < -smax:
            steer_cmd = -smax
        d = s[10]
        dd = (steer_cmd - d) * self._steer_gain
        lim = self._steer_step
        if dd > lim:
            dd = lim
        elif dd < -lim:
            dd = -lim
        d += dd
        if d > smax:
            d = smax
        elif d < -smax:
            d = -smax
        s[10] = d
        self._n += 1

    # ------------------------------------------------------------------ public API
    def step(self, steer_cmd_rad: float, torques_nm: Sequence[float], mu: Sequence[float]) -> None:
        """Advance one dt with the road-wheel steering command [rad], the wheel torques [N m]
        (FL, FR, RL, RR; drive > 0, brake < 0) and the friction coefficients under each wheel.
        Raises EcasError for a non-finite command or a negative mu."""
        vals = self._inputs(steer_cmd_rad, torques_nm, mu)
        self._mu = vals[5:]
        self._step(*vals)

    def advance(
        self, duration_s: float, steer_cmd_rad: float, torques_nm: Sequence[float], mu: Sequence[float]
    ) -> None:
        """round(duration_s / dt) steps with the inputs held."""
        if (
            isinstance(duration_s, bool)
            or not isinstance(duration_s, (int, float))
            or not math.isfinite(duration_s)
            or duration_s < 0.0
        ):
            raise EcasError(f"Plant.advance: duration_s must be a finite number >= 0, got {duration_s!r}")
        vals = self._inputs(steer_cmd_rad, torques_nm, mu)
        self._mu = vals[5:]
        step = self._step
        for _ in range(round(duration_s / self._dt)):
            step(*vals)

    def measure(self) -> VehicleMeasurement:
        """Sensor values at the current state: pose, body velocities, yaw rate, body-frame CG
        accelerations, road-wheel angle, wheel speeds, tyre forces in each wheel's frame and
        vertical loads (an ideal tyre-force estimator). Forces use the last step's mu and the
        current load transfer, i.e. exactly what the next step will apply for the same mu
        (mu = 1 before the first step)."""
        s = self._s
        FX, FY, _mz, fx, fy, fz, _k, _v, _a, _d = self._forces(s, *self._mu, self._ax, self._ay)
        return VehicleMeasurement(
            X=s[0],
            Y=s[1],
            psi=s[2],
            vx=s[3],
            vy=s[4],
            r=s[5],
            ax=FX / self._m,
            ay=FY / self._m,
            delta=s[10],
            omega=(s[6], s[7], s[8], s[9]),
            fx=tuple(fx),
            fy=tuple(fy),
            fz=tuple(fz),
        )
