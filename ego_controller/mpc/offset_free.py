"""Offset-free MPC (paper section "Trajectory Planning: Offset-free MPC", labels off:model,
eq:Offset_MPC, off:const, cost:off, prob:off; Pannocchia & Rawlings 2003, "Disturbance models for
offset-free model-predictive control", AIChE J. 49; Maeder, Borrelli & Morari 2009, "Linear
offset-free model predictive control", Automatica 45).

The front end (road-aligned local frame, reference, road and collision half-planes, fallbacks) is
the nominal planner's. What changes:

* Disturbance model (labels off:model, eq:Offset_MPC). In the local frame the reference's curvature
  is known and already bends the reference, the road rows and e_y / e_psi over the horizon (the
  paper's e_y, e_psi are linear in the local states: the QP's road-aligned rows). What the kinematic
  model gets wrong is the rest: the plant's sideslip and yaw response (tyres, steering lag, torque
  vectoring), the small-angle and constant-speed linearisation, and on the longitudinal side what the
  speed loop does not deliver of the planned a_x. It is a constant disturbance on the continuous model
  (OffsetFreeParams.disturbance_model):
  - "lateral_yaw" (default): d_lat = [d_y, d_psi], a lateral-velocity offset [m/s] and a yaw-rate
    offset [rad/s], y' = v psi + lr/L v delta + d_y, psi' = v delta / L + d_psi;
  - "curvature": the paper's one disturbance, a curvature d_kappa [1/m] the model misses,
    psi' = v delta / L + v d_kappa (so d_psi = v d_kappa and d_y = 0: the paper's model is the
    lateral_yaw one without the sideslip offset);
  - with `longitudinal`, d_ax [m/s^2]: v' = a_x + d_ax.
  Its exact ZOH term per step is c = G d (`disturbance_matrix`: d_y -> [0, ts, 0, 0], d_psi ->
  [0, v ts^2/2, 0, ts], d_kappa -> v times that, d_ax -> [ts^2/2, 0, ts, 0]), and the augmented model
  is [xi; d]+ = [[A_d, G], [0, I]] [xi; d] + [B_d; 0] u (eq:Offset_MPC). The prediction carries c as an
  affine term.
* Observer. The state is measured (the QP starts from it); d is estimated from the one-step
  prediction error of the measured state, nu = [y, (v,) psi]_meas - [y, (v,) psi]_pred (in the previous
  step's local frame, the prediction from the previous measured state with the input actually
  applied and the previous estimate): d+ = d + L nu. L is the steady-state Kalman gain of the random
  walk d+ = d + w_d (Cov diag(sigma_w^2)) observed through nu = G_m (d - d_hat) + v (Cov
  diag(sigma_v^2)), G_m the measured rows of G (y, psi; v with the longitudinal disturbance): the
  disturbance part of the Kalman filter of the augmented model when the state itself is measured. The
  estimation error obeys e+ = (I - L G_m) e;
  with the default noise levels its eigenvalues are 0.80 / 0.76 at 80 km/h (`observer_poles`): a time
  constant of ~0.45 s, fast against a curve entry (~3 s) and slow enough not to pass the plant's
  intra-period transients (50 ms steering lag, yaw dynamics) into the steering (much faster poles, and
  a deadbeat gain L = G_lat^-1 more so, make a limit cycle without torque vectoring).
  The detectability condition of Pannocchia & Rawlings (rank [[I - A, -G], [C, 0]] = n + n_d) holds
  because C = I and G has full column rank.
* Target calculation (Maeder et al. 2009, sec. 3, in closed form for this model). Offset-free
  tracking needs the cost to be zero on the steady-state trajectory that the disturbed model can
  hold: per step the steering delta_ss,k that turns the model with the reference, (psi_r,k+1 -
  psi_r,k - ts d_psi) / B_d[psi, delta], and the heading psi_ss,k that keeps y on the reference,
  (y_r,k+1 - y_r,k - B_d[y, delta] delta_ss,k - c_y) / A_d[y, psi]; the acceleration that holds the
  speed against d_ax, a_x,ss = -d_ax. The cost (cost:off) penalises r_delta (delta - delta_ss)^2,
  r_ax (a_x - a_x,ss)^2 and q_epsi (psi - psi_ss)^2 (the nominal penalises delta^2 and
  (psi - psi_r)^2, which is what holds it ~0.2 m off the lane centre on R = 500 m).
* State constraints (label off:const): |e_y| <= 4 m and |e_psi| <= 0.15 rad per step, with
  e_y = n_k . (p_k - p_r,k) and e_psi = psi_k - psi_r,k linear in the QP's states; soft, on the road
  slack (the e_psi rows scaled by psi_row_scale_m_per_rad), like the road rows.

Reset rules of the estimate: zero at reset(); not updated (kept) after a fallback step or when the
prediction error exceeds outlier_y_m / outlier_psi_rad (a restart or a jump of the ego is not a
disturbance); clamped to |d_y| <= d_y_max, |d_psi| <= d_psi_max.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from ..angles import wrap_angle
from ..planner_params import OffsetFreeParams
from ..reference import Projection, Reference
from ..types import EgoState
from .base import Plan
from .frame import Frame, Step
from .nominal import NominalMPC


class StepModel(NamedTuple):
    """A solved step's one-step prediction model, in that step's local frame."""

    frame: Frame
    xi0: np.ndarray
    Ad: np.ndarray
    Bd: np.ndarray
    G: np.ndarray  # disturbance_matrix


class LastStep(NamedTuple):
    """A solved step's model and the input applied: what the next step's observer compares with."""

    model: StepModel
    u0: np.ndarray


def disturbance_matrix(v_nom_mps: float, ts_s: float, of: OffsetFreeParams = OffsetFreeParams()) -> np.ndarray:
    """G (4 x n_d): the ZOH term of a constant d on the kinematic model at v_nom (module docstring;
    continuous: y' += d_y, psi' += d_psi or v d_kappa, v' += d_ax; y' = v psi integrates the psi drift,
    v ts^2 / 2, and x' = v the speed drift, ts^2 / 2). Columns: the lateral part, then d_ax."""
    v, ts = v_nom_mps, ts_s
    yaw = [0.0, 0.5 * v * ts * ts, 0.0, ts]  # d_psi [rad/s]
    if of.disturbance_model == "curvature":
        cols = [[v * c for c in yaw]]  # d_kappa [1/m]
    else:
        cols = [[0.0, ts, 0.0, 0.0], yaw]  # d_y [m/s], d_psi [rad/s]
    if of.longitudinal:
        cols.append([0.5 * ts * ts, 0.0, ts, 0.0])  # d_ax [m/s^2]
    return np.array(cols).T


def measured_rows(of: OffsetFreeParams) -> list[int]:
    """The state rows whose one-step error the observer reads: y, psi (and v with d_ax)."""
    return [1, 2, 3] if of.longitudinal else [1, 3]


def disturbance_bounds(of: OffsetFreeParams) -> np.ndarray:
    """The clamp of each component of d (same order as disturbance_matrix's columns)."""
    lat = [of.d_kappa_max_pm] if of.disturbance_model == "curvature" else [of.d_y_max_mps, of.d_psi_max_radps]
    return np.array(lat + ([of.d_ax_max_mps2] if of.longitudinal else []))


def observer_gain(v_nom_mps: float, ts_s: float, of: OffsetFreeParams) -> np.ndarray:
    """L (n_d x n_m): steady-state Kalman gain of d+ = d + w, nu = G_m d + v (see the module docstring)."""
    C = disturbance_matrix(v_nom_mps, ts_s, of)[measured_rows(of)]
    if of.disturbance_model == "curvature":
        q = [of.sigma_w_dkappa_pm**2]
    else:
        q = [of.sigma_w_dy_mps**2, of.sigma_w_dpsi_radps**2]
    r = [of.sigma_v_y_m**2, of.sigma_v_psi_rad**2]
    if of.longitudinal:
        q.append(of.sigma_w_dax_mps2**2)
        r = [of.sigma_v_y_m**2, of.sigma_v_v_mps**2, of.sigma_v_psi_rad**2]
    Q, R = np.diag(q), np.diag(r)
    from scipy.linalg import solve_discrete_are  # here: scipy.linalg loads only for the offset-free planner

    P = solve_discrete_are(np.eye(len(q)), C.T, Q, R)  # a-priori covariance (filter DARE: A = I)
    return P @ C.T @ np.linalg.inv(C @ P @ C.T + R)


def observer_poles(v_nom_mps: float, ts_s: float, of: OffsetFreeParams) -> np.ndarray:
    """Eigenvalues of the estimation error dynamics I - L G_m (inside the unit circle)."""
    C = disturbance_matrix(v_nom_mps, ts_s, of)[measured_rows(of)]
    L = observer_gain(v_nom_mps, ts_s, of)
    return np.linalg.eigvals(np.eye(L.shape[0]) - L @ C)


class OffsetFreeMPC(NominalMPC):
    name = "offset_free"
    MODEL_OPTIONS = False
    STATE_ROWS = 4  # e_y <= max, -e_y <= max, e_psi <= max, -e_psi <= max (paper off:const)

    def __init__(self, solver: str = "osqp", offset_free: OffsetFreeParams | None = None, **kwargs: Any):
        self.of = offset_free or OffsetFreeParams()
        self._gain_cache: dict[float, np.ndarray] = {}
        super().__init__(solver=solver, **kwargs)
        self._qw["slack_weight"] = self.of.slack_weight

    def reset(self) -> None:
        super().reset()
        self.d_hat = np.zeros(len(disturbance_bounds(self.of)))  # disturbance_matrix's columns
        self._last: LastStep | None = None  # the previous solved step's model and applied input
        self.counters.update(observer_updates=0, observer_outliers=0, observer_held=0)

    # ------------------------------------------------------------------ observer
    def _gain(self, v_nom: float) -> np.ndarray:
        key = round(v_nom * 2.0) / 2.0  # cached per 0.5 m/s, like the terminal weights
        # (the gain reads the disturbance model of self.of, fixed for the planner's life)
        if key not in self._gain_cache:
            self._gain_cache[key] = observer_gain(max(key, self.p.v_min_model_mps), self.p.ts_s, self.of)
        return self._gain_cache[key]

    def _observe(self, st: Step) -> None:
        """d_hat += L nu from the previous step's one-step prediction (module docstring)."""
        last, self._last = self._last, None
        if last is None:
            return
        (frame, xi0, Ad, Bd, G), u0 = last
        of = self.of
        pred = Ad @ xi0 + Bd @ u0 + G @ self.d_hat
        ego = st.ego
        _, ly = frame.to_local(ego.x, ego.y)
        e_y, e_psi, e_v = float(ly) - pred[1], float(wrap_angle(ego.psi - frame.th - pred[3])), ego.vx - pred[2]
        out_v = of.longitudinal and abs(e_v) > of.outlier_v_mps
        if abs(e_y) > of.outlier_y_m or abs(e_psi) > of.outlier_psi_rad or out_v:
            self.counters["observer_outliers"] += 1
            return
        if st.engaged and of.hold_during_manoeuvre:
            self.counters["observer_held"] += 1
            return
        nu = np.array([e_y, e_v, e_psi] if of.longitudinal else [e_y, e_psi])  # measured_rows' order
        bound = disturbance_bounds(of)
        self.d_hat = np.clip(self.d_hat + self._gain(st.v_nom) @ nu, -bound, bound)
        self.counters["observer_updates"] += 1

    # ------------------------------------------------------------------ QP hooks
    def _customise(self, st: Step, qa: dict[str, Any]) -> None:
        self._observe(st)
        N, ts = self.horizon, self.p.ts_s
        Ad, Bd = qa["Ad"], qa["Bd"]
        G = disturbance_matrix(st.v_nom, ts, self.of)
        c = G @ self.d_hat
        qa["affine"] = np.empty((N, 4))
        qa["affine"][:] = c  # eq:Offset_MPC: B_eta,d d(k), d constant over the horizon
        # target calculation: the steady state the disturbed model can hold on the reference
        delta_ss = (np.diff(st.rpsi) - c[3]) / Bd[3, 0]
        psi_ss = (np.diff(st.ry) - Bd[1, 0] * delta_ss - c[1]) / Ad[1, 3]  # k = 0 .. N-1
        psi_t = np.empty(N)
        psi_t[:-1] = psi_ss[1:]
        psi_t[-1] = psi_ss[-1] + (st.rpsi[-1] - st.rpsi[-2])  # k = N: the reference's turn continued
        qa["ref"] = qa["ref"].copy()
        qa["ref"][:, 3] = psi_t
        lo, hi = qa["u_lo"][:, 0], qa["u_hi"][:, 0]
        qa["u_target"] = u_t = np.empty((N, 2))
        ax_ss = -self.d_hat[-1] if self.of.longitudinal else 0.0  # the a_x that holds the speed against d_ax
        u_t[:, 0], u_t[:, 1] = np.clip(delta_ss, lo, hi), np.clip(ax_ss, qa["u_lo"][:, 1], qa["u_hi"][:, 1])
        # off:const as rows on (x, y, psi): |n_k . (p - p_r,k)| <= e_y_max, |psi - psi_r,k| <= e_psi_max
        rpsi = st.rpsi[1:]
        nx, ny = -np.sin(rpsi), np.cos(rpsi)
        ey_r = nx * st.rx[1:] + ny * st.ry[1:]  # e_y = n . p - ey_r
        emax, pmax, sc = self.of.e_y_max_m, self.of.e_psi_max_rad, self.of.psi_row_scale_m_per_rad
        rows = np.zeros((N, 4, 4))
        rows[:, 0, 0], rows[:, 0, 1], rows[:, 0, 3] = nx, ny, emax + ey_r
        rows[:, 1, 0], rows[:, 1, 1], rows[:, 1, 3] = -nx, -ny, emax - ey_r
        rows[:, 2, 2], rows[:, 2, 3] = sc, sc * (pmax + rpsi)
        rows[:, 3, 2], rows[:, 3, 3] = -sc, sc * (pmax - rpsi)
        qa["state_rows"] = rows
        self._step_model = StepModel(st.frame, st.xi0.copy(), Ad, Bd, G)

    def _finish(self, st: Step, qa: dict[str, Any], u: np.ndarray, xi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        u, xi = super()._finish(st, qa, u, xi)
        self._last = LastStep(self._step_model, u[0].copy())
        return u, xi

    def _plan_info(self, st: Step) -> dict[str, Any]:
        return {"d_hat": [float(x) for x in self.d_hat]}

    def _heading_bound(self) -> float:
        """Its |e_psi| rows' bound (paper off:const), where it is tighter than the footprint inflation's."""
        return min(self.of.e_psi_max_rad, self.p.max_planning_heading_rad)

    def _fallback(self, ego: EgoState, ref: Reference, status: str, proj: Projection | None = None) -> Plan:
        self._last = None  # the applied input is not the model's: no prediction to compare with
        return super()._fallback(ego, ref, status, proj)


def _check() -> None:  # pragma: no cover - documentation helper
    """The default observer poles (printed by `python -m ecas.ego_controller.mpc.offset_free`)."""
    of = OffsetFreeParams()
    for v in (10.0, 22.2, 30.0):
        print(
            f"v = {v:5.1f} m/s: L = {observer_gain(v, 0.1, of).round(4).tolist()}, poles = "
            f"{np.round(observer_poles(v, 0.1, of), 3).tolist()}"
        )


if __name__ == "__main__":  # pragma: no cover
    _check()
