"""The nominal planner's prediction model: which model (module models) a step's QP predicts with, the
guess of the coming states it is linearised about, and the terminal weights.

The paper's LTI kinematic model (label eq:Linear_MPC) is linearised at the current speed (clamped
below by MPCParams.v_min_model_mps) and discretised exactly (label Dis:model); the planned input u_0
is meant to be held for one planner period ts (zero-order hold, as the model assumes). MPCParams'
model options replace it: the single-track steady-state gains (slip_model "steady_state"), a steering
delay, per-step matrices about the guessed speed and heading (ltv_heading), the dynamic single-track
model (slip_model "dynamic").
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from ..angles import wrap_angle
from ..models import (
    dynamic_ltv_matrices,
    heading_ltv_matrices,
    lti_discrete,
    lti_discrete_delayed,
    steady_state_gains,
    terminal_lqr_weights,
)
from ..params import G_MPS2, MPCParams, VehicleParams
from ..types import EgoState
from .base import Plan
from .frame import Frame, Step

TerminalWeights = tuple[float, float, float, float]  # (p_ey, p_ey_psi, p_psi, p_v): models.terminal_lqr_weights


def resolve_model(mpc: MPCParams, model_options: bool) -> MPCParams:
    """The settings with slip_model "auto" resolved: "dynamic" for a planner that has the model options (the
    nominal planner), "kinematic" for one built on the paper's LTI kinematic model (offset-free, robust).

    Why "dynamic" by default: in an evasive lane change the car does not do what the kinematic model
    predicts. Each plan driven open loop through the torque vectoring into the plant (straight road, a
    stopped car ahead, docs/loops.md): the plant leaves the kinematic plans by 1.1-1.6 m at 80 km/h and
    1.3-1.7 m at 100 km/h, the dynamic single-track model's by 0.08 m at 80 km/h and 0.23-0.27 m at 100 km/h
    (tests/integration/test_prediction_limit.py)."""
    if mpc.slip_model != "auto":
        return mpc
    return mpc.with_(slip_model="dynamic" if model_options else "kinematic")


class ModelMatrices(NamedTuple):
    """A step's prediction model: xi_{k+1} = A_d xi_k + B_d u_k (+ b1 delta_{k-1}) (+ affine_k)."""

    Ad: np.ndarray  # (nx, nx), or (N, nx, nx) per step
    Bd: np.ndarray  # (nx, 2), or (N, nx, 2)
    b1: np.ndarray | None  # the delayed steering's column (steer_delay_s > 0), else None
    affine: np.ndarray | None  # (N, nx) offsets of the turned heading, else None


class PredictionModel:
    """The prediction model of a planner with MPCParams `mpc` and vehicle `vehicle` over `horizon` steps.

    `fresh` arguments: the previous plan when it was solved at the previous step (age 0), else None; the
    guesses shift it by one step."""

    def __init__(self, mpc: MPCParams, vehicle: VehicleParams, horizon: int):
        self.p = mpc
        self.vehicle = vehicle
        self.horizon = horizon
        self.dynamic = mpc.slip_model == "dynamic"
        self._terminal_cache: dict[float, TerminalWeights] = {}

    def terminal(self, v_nom: float) -> TerminalWeights:
        """DARE terminal weights (models.terminal_lqr_weights) times p_terminal_scale, cached per
        0.5 m/s of linearisation speed."""
        key = round(v_nom * 2.0) / 2.0
        if key not in self._terminal_cache:
            p = self.p
            w = terminal_lqr_weights(
                max(key, p.v_min_model_mps), p.ts_s, p.q_ey, p.q_epsi, p.q_v, p.r_delta, p.r_ax, self.vehicle
            )
            s = p.p_terminal_scale
            self._terminal_cache[key] = (s * w[0], s * w[1], s * w[2], s * w[3])
        return self._terminal_cache[key]

    def speeds(self, fresh: Plan | None, ego: EgoState) -> np.ndarray:
        """(N,) speeds of `states`' states 0..N-1, which do not depend on the frame (so the reference
        over the horizon and the frame's origin can come from one lookup before the frame exists)."""
        N = self.horizon
        if fresh is not None:
            v = fresh.states[1 : N + 1, 2].copy()  # state k of the shifted plan is the previous plan's k + 1
            v[0] = ego.vx  # state 0 is xi0
            return v
        return np.full(N, max(ego.vx, 0.0))

    def states(self, fresh: Plan | None, frame: Frame, xi0: np.ndarray) -> np.ndarray:
        """(N+1, 4) guess of the coming states in the local frame: the previous plan shifted by one
        step, or constant speed along the local x axis."""
        N, ts = self.horizon, self.p.ts_s
        if fresh is not None:
            st = fresh.states
            nxt = np.empty_like(st)
            nxt[:-1] = st[1:]
            nxt[-1] = st[-1]
            lx, ly = frame.to_local(nxt[:, 0], nxt[:, 1])  # fresh arrays
            # extrapolate the last step at its speed and heading
            v_last = nxt[-2, 2]
            lx[-1] = lx[-2] + v_last * ts * math.cos(nxt[-2, 3] - frame.th)
            ly[-1] = ly[-2] + v_last * ts * math.sin(nxt[-2, 3] - frame.th)
            out = np.empty((N + 1, 4))
            out[:, 0], out[:, 1], out[:, 2] = lx, ly, nxt[:, 2]
            out[:, 3] = wrap_angle(nxt[:, 3] - frame.th)
            out[0] = xi0[:4]
            return out
        k = np.arange(N + 1)
        v = max(xi0[2], 0.0)
        return np.column_stack([xi0[0] + v * ts * k, np.full(N + 1, xi0[1]), np.full(N + 1, v), np.zeros(N + 1)])

    def turning(self, st: Step) -> bool:
        """True when this step's reference turns by more than MPCParams.ltv_turn_rad within the horizon,
        or its guessed speed changes by more than ltv_speed_change of the present one (the small-heading,
        one-speed LTI model then mispredicts the path: see models.heading_ltv_matrices)."""
        p = self.p
        if p.ltv_turn_rad <= 0.0:
            return False
        turn = float(np.max(np.abs(st.rpsi - st.rpsi[0])))
        v = st.pred[:, 2]
        change = float(np.max(v) - np.min(v)) / max(float(st.xi0[2]), p.v_min_model_mps)
        return turn > p.ltv_turn_rad or change > p.ltv_speed_change

    def matrices(self, st: Step, fresh: Plan | None, per_step: bool = False, heading: bool = False) -> ModelMatrices:
        """This step's prediction: the paper's LTI kinematic model at v_nom (one pair; b1, affine None)
        unless MPCParams' model options say otherwise (module models: steady-state gains, a steering
        delay, per-step matrices about the guessed speed and heading, the dynamic single-track).
        per_step: the QP holds per-step matrices (its pattern is time-varying), so the LTI pair comes
        repeated; heading: linearise about the guessed heading and speed this step (as ltv_heading)."""
        p, N, ts = self.p, self.horizon, self.p.ts_s
        v_nom, delay = st.v_nom, p.steer_delay_s
        heading = heading or p.ltv_heading
        if not (self.dynamic or heading):
            gains = self.gains(v_nom, st.mu)
            if delay > 0.0:
                mm = ModelMatrices(*lti_discrete_delayed(v_nom, ts, delay, self.vehicle, gains), None)
            else:
                mm = ModelMatrices(*lti_discrete(v_nom, ts, self.vehicle, gains), None, None)
            if not per_step:
                return mm
            Ad = np.repeat(mm.Ad[None], N, axis=0)
            Bd = np.repeat(mm.Bd[None], N, axis=0)
            b1 = np.repeat(mm.b1[None], N, axis=0) if mm.b1 is not None else None
            return ModelMatrices(Ad, Bd, b1, np.zeros((N, 4)))
        v_bar, psi_bar = np.full(N, v_nom), np.zeros(N)
        if heading:  # about the guessed speed and heading of steps 0..N-1 (the shifted previous plan)
            v_bar = np.maximum(st.pred[:N, 2], p.v_min_model_mps)
            v_bar[0], psi_bar = v_nom, st.pred[:N, 3]
        if self.dynamic:
            ax_bar = np.zeros(N)  # the guessed acceleration of each step (the shifted previous plan)
            if fresh is not None:
                ax_bar[:-1], ax_bar[-1] = fresh.u[1:, 1], fresh.u[-1, 1]
            stiff = [self.stiffness(st.mu, float(a)) for a in ax_bar]
            Ad, Bd, b1, affine = dynamic_ltv_matrices(
                v_bar, ts, psi_bar, stiff, self.vehicle, p.yaw_control_tau_s, delay
            )
        else:
            Ad, Bd, b1, affine = heading_ltv_matrices(
                v_bar, ts, psi_bar, self.vehicle, [self.gains(float(vk), st.mu) for vk in v_bar], delay
            )
        return ModelMatrices(Ad, Bd, (b1 if delay > 0.0 else None), affine)

    def gains(self, v_nom: float, mu: float) -> tuple[float, float] | None:
        """The steering gains of the prediction model (models.lti_discrete): None for the kinematic model,
        else the single-track steady state at v_nom with cornering stiffnesses for the friction mu."""
        if self.p.slip_model == "kinematic":
            return None
        return steady_state_gains(v_nom, *self.stiffness(mu), self.vehicle)

    def stiffness(self, mu: float, ax_mps2: float = 0.0) -> tuple[float, float]:
        """(C_f, C_r) [N/rad]: axle cornering stiffness = cornering_stiffness_per_load * mu * static axle load,
        scaled by the share of the friction ellipse that a longitudinal acceleration a_x leaves,
        sqrt(1 - (a_x / mu g)^2) (a braking tyre carries less side force per slip angle). The load transfer
        of a_x is left out: with it the linear model turns unstable under hard braking (oversteer beyond the
        critical speed), where the plant's yaw control holds the car."""
        v = self.vehicle
        mu = max(mu, 0.05)
        share = math.sqrt(max(1.0 - (ax_mps2 / (mu * G_MPS2)) ** 2, 0.05))
        c = self.p.cornering_stiffness_per_load * mu * v.mass_kg * G_MPS2 / v.wheelbase_m * share
        return c * v.lr_m, c * v.lf_m
