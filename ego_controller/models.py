"""Prediction models of the planners, as pure functions (python-control style f(x, u, p)).

State xi = [x, y, v_x, psi] (paper label "model"), input u = [delta_f, a_x].
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence

import numpy as np

from .params import VehicleParams


def kinematic_bicycle(xi: Sequence[float], u: Sequence[float], vehicle: VehicleParams = VehicleParams()) -> np.ndarray:
    """Paper eq. (label system_model), the small-angle kinematic single-track model:
    x' = v_x, y' = v_x psi + lr/(lf+lr) v_x delta, v_x' = a_x, psi' = v_x delta / (lf+lr)."""
    x, y, vx, psi = xi
    delta, ax = u
    L = vehicle.wheelbase_m
    return np.array([vx, vx * psi + vehicle.lr_m / L * vx * delta, ax, vx * delta / L])


def kinematic_bicycle_exact(
    xi: Sequence[float], u: Sequence[float], vehicle: VehicleParams = VehicleParams()
) -> np.ndarray:
    """The same model without the small-angle approximation (slip angle beta = atan(lr tan(delta)/L)),
    used by tests and for rolling plans forward in the fixed frame."""
    x, y, vx, psi = xi
    delta, ax = u
    L = vehicle.wheelbase_m
    beta = math.atan(vehicle.lr_m / L * math.tan(delta))
    return np.array(
        [vx * math.cos(psi + beta), vx * math.sin(psi + beta), ax, vx * math.cos(beta) * math.tan(delta) / L]
    )


def lti_matrices(v_nom_mps: float, vehicle: VehicleParams = VehicleParams()) -> tuple[np.ndarray, np.ndarray]:
    """Continuous A, B at v_nom (paper eq. label eq:Linear_MPC)."""
    L = vehicle.wheelbase_m
    A = np.zeros((4, 4))
    A[0, 2] = 1.0
    A[1, 3] = v_nom_mps
    B = np.zeros((4, 2))
    B[1, 0] = v_nom_mps * vehicle.lr_m / L
    B[2, 1] = 1.0
    B[3, 0] = v_nom_mps / L
    return A, B


def zoh(A: np.ndarray, B: np.ndarray, ts_s: float) -> tuple[np.ndarray, np.ndarray]:
    """Exact zero-order-hold discretisation (paper label Dis:model): the matrix exponential of
    [[A, B], [0, 0]] ts gives [[A_d, B_d], [0, I]] (Van Loan 1978)."""
    n, m = B.shape
    M = np.zeros((n + m, n + m))
    M[:n, :n] = A
    M[:n, n:] = B
    from scipy.linalg import expm  # here: scipy.linalg loads when a model is discretised, not on import

    E = expm(M * ts_s)
    return E[:n, :n], E[:n, n:]


def lti_discrete(
    v_nom_mps: float, ts_s: float, vehicle: VehicleParams = VehicleParams(), gains: tuple[float, float] | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """A_d, B_d of the kinematic model at v_nom, in closed form.

    The model is nilpotent (A^3 = 0), so the ZOH integrals are finite polynomials in ts: this is
    `zoh(lti_matrices(v), ts)` exactly (tested), without an expm per planner step.
    gains: (beta / delta, L psi' / (v delta)) in place of the kinematic (lr / L, 1), e.g. the linear
    single-track model's steady state (`steady_state_gains`); None: the paper's kinematic model."""
    L = vehicle.wheelbase_m
    v, t = v_nom_mps, ts_s
    Ad = np.eye(4)
    Ad[0, 2] = t
    Ad[1, 3] = v * t
    Bd = np.zeros((4, 2))
    Bd[0, 1] = 0.5 * t * t
    if gains is None:
        Bd[1, 0] = v * vehicle.lr_m / L * t + v * v / L * 0.5 * t * t
        Bd[3, 0] = v / L * t
    else:
        g_beta, g_yaw = gains
        Bd[1, 0] = v * g_beta * t + v * v * g_yaw / L * 0.5 * t * t
        Bd[3, 0] = v * g_yaw / L * t
    Bd[2, 1] = t
    return Ad, Bd


def lti_discrete_delayed(
    v_nom_mps: float,
    ts_s: float,
    delay_s: float,
    vehicle: VehicleParams = VehicleParams(),
    gains: tuple[float, float] | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """`lti_discrete` with the steering acting delay_s (0 <= delay <= ts) late: over step k the road wheels
    hold delta_{k-1} for the first delay_s, then delta_k (a zero-order hold with a fractional input delay;
    Franklin, Powell & Workman, "Digital Control of Dynamic Systems", 3rd ed., sec. 4.3.4):

        xi_{k+1} = A_d(ts) xi_k + B_0 u_k + b_1 delta_{k-1}
        B_0 = [B_d(ts - delay)[:, delta], B_d(ts)[:, a_x]],   b_1 = A_d(ts - delay) B_d(delay)[:, delta]

    Returns (A_d, B_0, b_1); delay 0 gives lti_discrete and b_1 = 0. The steering actuator's slew over a
    planner step and its lag make the wheels follow a step of the command about 0.1 s late."""
    if not 0.0 <= delay_s <= ts_s + 1e-12:
        raise ValueError(f"steering delay {delay_s} s must be within [0, ts = {ts_s}] s")
    Ad, Bd = lti_discrete(v_nom_mps, ts_s, vehicle, gains)
    if delay_s <= 0.0:
        return Ad, Bd, np.zeros(4)
    A_rest, B_rest = lti_discrete(v_nom_mps, ts_s - delay_s, vehicle, gains)
    B0 = Bd.copy()
    B0[:, 0] = B_rest[:, 0]
    b1 = A_rest @ lti_discrete(v_nom_mps, delay_s, vehicle, gains)[1][:, 0]
    return Ad, B0, b1


def steady_state_gains(
    v_mps: float, front_stiffness_npr: float, rear_stiffness_npr: float, vehicle: VehicleParams = VehicleParams()
) -> tuple[float, float]:
    """(beta / delta, L psi' / (v delta)) of the linear single-track model in steady cornering at v, axle
    cornering stiffnesses C_f, C_r [N/rad] (Rajamani 2012, "Vehicle Dynamics and Control", sec. 3.3:
    delta = L / R + K_v a_y with K_v = m (lr / C_f - lf / C_r) / L, beta = lr / R - lf m v^2 / (C_r L R)):

        beta / delta = (lr - m lf v^2 / (C_r L)) / (L + K_v v^2),   L psi' / (v delta) = L / (L + K_v v^2)

    At v -> 0 both are the kinematic model's (lr / L, 1). With speed the rear axle needs a slip angle to
    carry the lateral force, so the CG's side slip turns negative: at 60 km/h ~ -0.43 delta for the paper's
    car on dry road, where the kinematic model says +0.46 delta (the car moves sideways the wrong way in
    the prediction)."""
    m, lf, lr, L = vehicle.mass_kg, vehicle.lf_m, vehicle.lr_m, vehicle.wheelbase_m
    v2 = v_mps * v_mps
    k_v = m * (lr / front_stiffness_npr - lf / rear_stiffness_npr) / L
    den = L + k_v * v2
    return (lr - m * lf * v2 / (rear_stiffness_npr * L)) / den, L / den


def heading_ltv_matrices(
    v_bar_mps: np.ndarray,
    ts_s: float,
    psi_bar_rad: np.ndarray,
    vehicle: VehicleParams = VehicleParams(),
    gains: Sequence[tuple[float, float] | None] | None = None,
    delay_s: float = 0.0,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The kinematic model linearised about a guessed speed v_bar_k and heading psi_bar_k per step instead
    of the frame's one speed and psi = 0 (a linear time-varying prediction, as in Falcone et al. 2007,
    "Predictive active steering control for autonomous vehicle systems", IEEE TCST 15(3)): over step k
    the exact ZOH model of `lti_discrete_delayed` at v_bar_k holds in axes turned by psi_bar_k, with the
    heading error psi - psi_bar_k small there. Turned back (R: the rotation by psi_bar_k),

        p_{k+1} = p_k + R [t v_k + t^2/2 a_k,  v_bar_k t (psi_k - psi_bar_k) + b_y,k delta_k + b1_y,k delta_{k-1}]
        v_{k+1}, psi_{k+1} as in lti_discrete_delayed at v_bar_k

    so xi_{k+1} = A_k xi_k + B_k u_k + b1_k delta_{k-1} + c_k with
    c_k = v_bar_k t psi_bar_k (sin psi_bar_k, -cos psi_bar_k, 0, 0). psi_bar = 0 and one speed give
    lti_discrete_delayed (with the same gains and delay) exactly. gains: per step, as for lti_discrete, or
    None. Returns (A (n, 4, 4), B (n, 4, 2), b1 (n, 4), c (n, 4)). Needed where the heading turns by
    tenths of a radian within the horizon (ISO 3888-2's lane changes: ~0.4 rad; the small-angle model's
    x' = v then runs ~8 % ahead of the car and reads as a lateral error of ~0.4 m against the turned
    reference) or the speed changes much (braking through the course)."""
    psi_bar = np.asarray(psi_bar_rad, dtype=float)
    v = np.broadcast_to(np.asarray(v_bar_mps, dtype=float), psi_bar.shape)
    n = psi_bar.size
    Ad = np.empty((n, 4, 4))
    Bd = np.empty((n, 4, 2))
    b1 = np.empty((n, 4))
    for k in range(n):
        Ad[k], Bd[k], b1[k] = lti_discrete_delayed(
            float(v[k]), ts_s, delay_s, vehicle, None if gains is None else gains[k]
        )
    return _turned_back(Ad, Bd, b1, psi_bar)


def _turned_back(
    Ad: np.ndarray, Bd: np.ndarray, b1: np.ndarray, psi_bar: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per-step models (n, nx, nx) / (n, nx, 2) / (n, nx) in axes turned by psi_bar_k, with state
    [x, y, v, phi = psi - psi_bar, ...], written in the frame's axes with psi (in place): the position rows
    through R(psi_bar_k) (positions feed nothing back, so A[0:2, 0:2] stays I), and the affine term
    c_k = -R A_d[0:2, phi] psi_bar_k. Returns (A, B, b1, c)."""
    c, s = np.cos(psi_bar), np.sin(psi_bar)
    R = np.stack([np.stack([c, -s], axis=-1), np.stack([s, c], axis=-1)], axis=-2)  # (n, 2, 2)
    Ad[:, 0:2, 2:] = R @ Ad[:, 0:2, 2:]
    Bd[:, 0:2] = R @ Bd[:, 0:2]
    b1[:, 0:2] = (R @ b1[:, 0:2, None])[..., 0]
    aff = np.zeros(b1.shape)
    aff[:, 0:2] = -Ad[:, 0:2, 3] * psi_bar[:, None]
    return Ad, Bd, b1, aff


def single_track_matrices(
    v_mps: float,
    front_stiffness_npr: float,
    rear_stiffness_npr: float,
    vehicle: VehicleParams = VehicleParams(),
    yaw_tau_s: float = 0.0,
    yaw_loop_column: bool = False,
) -> tuple[np.ndarray, np.ndarray]:
    """Continuous A, B of the linear dynamic single-track model at speed v in axes along a heading psi_bar
    (Rajamani 2012, "Vehicle Dynamics and Control", sec. 2.3, eq. 2.31 with axle stiffnesses C_f, C_r):
    state [x, y, v, phi = psi - psi_bar, v_y (body lateral velocity), r (yaw rate)], input [delta, a_x],

        x' = v,  y' = v phi + v_y,  v' = a_x,  phi' = r
        v_y' = -(C_f + C_r) / (m v) v_y + ((C_r lr - C_f lf) / (m v) - v) r + C_f / m delta
        r'   = (C_r lr - C_f lf) / (I_z v) v_y - (C_f lf^2 + C_r lr^2) / (I_z v) r + C_f lf / I_z delta
               + (v delta / (L + K_v v^2) - r) / yaw_tau      (yaw_tau > 0)

    The last term is the torque vectoring's yaw-rate loop (torque_vectoring: G_z* = I_z (r_ref - r) / tau,
    r_ref the steady-state yaw rate; K_v as in `steady_state_gains`); yaw_tau 0: the passive car.
    yaw_loop_column: B gets a third column with the loop's term alone (column 0 then the tyres' part), for a
    loop that reads another steering angle than the tyres (TVParams.yaw_reference "command": the held
    command, where the tyres see the road-wheel angle)."""
    m, lf, lr, iz, L = vehicle.mass_kg, vehicle.lf_m, vehicle.lr_m, vehicle.iz_kgm2, vehicle.wheelbase_m
    cf, cr = front_stiffness_npr, rear_stiffness_npr
    v = max(v_mps, 0.5)
    A = np.zeros((6, 6))
    B = np.zeros((6, 2))
    A[0, 2] = 1.0
    A[1, 3], A[1, 4] = v, 1.0
    A[3, 5] = 1.0
    A[4, 4] = -(cf + cr) / (m * v)
    A[4, 5] = (cr * lr - cf * lf) / (m * v) - v
    A[5, 4] = (cr * lr - cf * lf) / (iz * v)
    A[5, 5] = -(cf * lf * lf + cr * lr * lr) / (iz * v)
    B[2, 1] = 1.0
    B[4, 0] = cf / m
    B[5, 0] = cf * lf / iz
    if yaw_loop_column:
        B = np.hstack([B, np.zeros((6, 1))])
    if yaw_tau_s > 0.0:
        k_v = m * (lr / cf - lf / cr) / L
        A[5, 5] -= 1.0 / yaw_tau_s
        B[5, 2 if yaw_loop_column else 0] += v / (L + k_v * v * v) / yaw_tau_s
    return A, B


def dynamic_ltv_matrices(
    v_bar_mps: np.ndarray,
    ts_s: float,
    psi_bar_rad: np.ndarray,
    stiffness_npr: Sequence[tuple[float, float]],
    vehicle: VehicleParams = VehicleParams(),
    yaw_tau_s: float = 0.0,
    delay_s: float = 0.0,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """`single_track_matrices` per step k at v_bar_k, discretised by ZOH with the road wheels delay_s late (as
    `lti_discrete_delayed`: B_0 from the hold over ts - delay, b_1 = A_d(ts - delay) B_d(delay); the torque
    vectoring's yaw loop reads the road-wheel angle actually applied (TVParams.yaw_reference "applied", the
    default), so its term is delayed with the tyres'), in axes
    turned by psi_bar_k, then turned back into the frame like `heading_ltv_matrices`: the position rows
    through R(psi_bar_k), the heading column on psi with the affine term -R A_d[0:2, phi] psi_bar_k.
    State [x, y, v, psi, v_y, r]; stiffness_npr: per step (C_f, C_r) [N/rad]. Returns
    (A (n, 6, 6), B (n, 6, 2), b1 (n, 6), c (n, 6))."""
    psi_bar = np.asarray(psi_bar_rad, dtype=float)
    v = np.broadcast_to(np.asarray(v_bar_mps, dtype=float), psi_bar.shape)
    n = psi_bar.size
    Ad = np.empty((n, 6, 6))
    Bd = np.empty((n, 6, 2))
    b1 = np.zeros((n, 6))
    for k in range(n):
        if delay_s > 0.0:
            # two holds composed, [0, delay] then [delay, ts] (two 8 x 8 expm): the road wheels (tyres and the
            # yaw loop) see delta_{k-1} then delta_k; a_x acts over the whole step
            A, B = single_track_matrices(float(v[k]), *stiffness_npr[k], vehicle, yaw_tau_s)
            a_d, b_d = zoh(A, B, delay_s)
            a_rest, b_rest = zoh(A, B, ts_s - delay_s)
            a_k = a_rest @ a_d
            whole = a_rest @ b_d + b_rest
            b1[k] = a_rest @ b_d[:, 0]
            b_k = np.column_stack([b_rest[:, 0], whole[:, 1]])
        else:
            a_k, b_k = zoh(*single_track_matrices(float(v[k]), *stiffness_npr[k], vehicle, yaw_tau_s), ts_s)
        Ad[k], Bd[k] = a_k, b_k
    return _turned_back(Ad, Bd, b1, psi_bar)


def path_error_matrices(
    v_nom_mps: float, ts_s: float, vehicle: VehicleParams = VehicleParams()
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Path-error model (paper label off:model) eta = [x, v_x, y, psi, e_y, e_psi] with the
    reference curvature kappa as the disturbance d:

        e_y'   = v_x e_psi + lr/L v_x delta        (linearised at v_nom, small e_psi)
        e_psi' = v_x delta / L - v_x kappa

    (Rajamani 2012, sec. 2.5, kinematic form; the paper's e_psi line, `v_x kappa - psi`, is the
    rate of the heading error up to sign.) Returns A_eta, B_eta, B_eta_d, discretised by ZOH."""
    L = vehicle.wheelbase_m
    v = v_nom_mps
    A = np.zeros((6, 6))
    A[0, 1] = 1.0  # x' = v_x
    A[2, 3] = v  # y' = v psi (fixed frame, small angles)
    A[4, 5] = v  # e_y' = v e_psi
    B = np.zeros((6, 2))
    B[1, 1] = 1.0
    B[2, 0] = v * vehicle.lr_m / L
    B[3, 0] = v / L
    B[4, 0] = v * vehicle.lr_m / L
    B[5, 0] = v / L
    Bd = np.zeros((6, 1))
    Bd[5, 0] = -v
    Ad, BBd = zoh(A, np.hstack([B, Bd]), ts_s)
    return Ad, BBd[:, :2], BBd[:, 2:]


def augmented_matrices(
    v_nom_mps: float, ts_s: float, vehicle: VehicleParams = VehicleParams()
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Curvature-augmented model (paper label eq:Offset_MPC): Xi = [eta; d] with d(k+1) = d(k),
    A~ = [[A_eta, B_eta_d], [0, I]], B~ = [B_eta; 0], C~ = blockdiag(C_eta, C_eta_d) with the
    measured outputs y = [x, v_x, y, psi, e_y, e_psi] (C_eta = I) and d estimated (C_eta_d = 1)."""
    A_eta, B_eta, B_d = path_error_matrices(v_nom_mps, ts_s, vehicle)
    At = np.zeros((7, 7))
    At[:6, :6] = A_eta
    At[:6, 6:] = B_d
    At[6, 6] = 1.0
    Bt = np.vstack([B_eta, np.zeros((1, 2))])
    Ct = np.eye(7)
    return At, Bt, Ct


@functools.lru_cache(maxsize=4096)  # a DARE per call: shared by every planner of the process
def terminal_lqr_weights(
    v_nom_mps: float,
    ts_s: float,
    q_ey: float,
    q_epsi: float,
    q_v: float,
    r_delta: float,
    r_ax: float,
    vehicle: VehicleParams = VehicleParams(),
) -> tuple[float, float, float, float]:
    """Infinite-horizon LQR cost-to-go of the kinematic model's lateral subsystem ([y, psi] | delta,
    from `lti_discrete`) and speed subsystem (v | a_x): the stabilising DARE solutions
    P_lat = [[p_ey, p_ey_psi], [p_ey_psi, p_psi]] and p_v. Returns (p_ey, p_ey_psi, p_psi, p_v)."""
    from scipy.linalg import solve_discrete_are

    Ad, Bd = lti_discrete(max(v_nom_mps, 0.1), ts_s, vehicle)
    A = Ad[np.ix_([1, 3], [1, 3])]
    B = Bd[[1, 3], 0:1]
    P = solve_discrete_are(A, B, np.diag([max(q_ey, 1e-6), max(q_epsi, 1e-6)]), np.array([[max(r_delta, 1e-9)]]))
    # speed: v+ = v + ts a, scalar DARE p = q + p - p^2 ts^2 / (r + p ts^2)  ->  p = (q + sqrt(q^2 + 4 q r/ts^2))/2
    q, r = max(q_v, 1e-9), max(r_ax, 1e-9)
    p_v = 0.5 * (q + math.sqrt(q * q + 4.0 * q * r / (ts_s * ts_s)))
    return float(P[0, 0]), float(P[0, 1]), float(P[1, 1]), p_v
