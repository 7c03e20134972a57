"""The planners' fallbacks when a step's QP gives no usable plan: the shifted previous plan while it is
still valid, else braking in lane.

A planner step never raises (docs/architecture.md: the control loop falls back, counts it and goes on); these
build the Plan it returns instead. The planner keeps its own state (previous plan, age, applied input)
and counters; these functions only compute.
"""

from __future__ import annotations

import math

import numpy as np

from ..lane_keeping import lane_keeping_steer, limit_steer
from ..params import MPCParams, VehicleParams
from ..reference import Reference
from ..types import EgoState
from .base import Plan
from .input_bounds import input_bounds, steer_rate_bound

SHIFT_MAX_OFFSET_M = 1.0  # m, the shifted plan is valid while its first state is this close to the ego


def shifted_plan(prev: Plan, age: int, ego: EgoState, status: str, horizon: int) -> Plan | None:
    """The previous plan (`age` steps old) shifted by one more step, its last input and state repeated:
    valid while it is younger than half the horizon and starts within SHIFT_MAX_OFFSET_M of the ego;
    None otherwise. Its info["age"] is the new age."""
    if not (ego.finite and age + 1 < horizon // 2):
        return None
    k = age + 1
    st = prev.states
    if not math.hypot(st[k, 0] - ego.x, st[k, 1] - ego.y) < SHIFT_MAX_OFFSET_M:  # NaN: not valid
        return None
    u = np.vstack([prev.u[k:], np.repeat(prev.u[-1:], k, axis=0)])
    states = np.vstack([st[k:], np.repeat(st[-1:], k, axis=0)])
    return Plan(status, u, states, "shifted", s0=prev.s0, info={"age": k})


def brake_plan(
    ego: EgoState,
    ref: Reference,
    status: str,
    *,
    prev: Plan | None,
    s_hint: float | None,
    delta_prev: float,
    e_y: float,
    mpc: MPCParams,
    vehicle: VehicleParams,
    horizon: int,
) -> Plan:
    """Braking in lane: full planner deceleration (`input_bounds` on the reference's lowest friction),
    steering from the lane-keeping law on the reference (curvature feed-forward plus e_y / e_psi
    feedback) within the steering bound and rate from delta_prev, rolled out on the kinematic model.
    With a non-finite state the rollout starts from the previous plan's first state (prev), or from
    the reference's start at rest. s_hint: the last arc length on the reference; e_y: the Plan's."""
    N, ts = horizon, mpc.ts_s
    L = vehicle.wheelbase_m
    if ego.finite:
        x, y, psi, v = ego.x, ego.y, ego.psi, max(ego.vx, 0.0)
    elif prev is not None:
        x, y, v, psi = (float(c) for c in prev.states[0])
    else:
        x, y, psi, v = float(ref.x[0]), float(ref.y[0]), float(ref.psi[0]), 0.0
    mu = float(np.min(ref.friction))
    d_max, a_min, _ = input_bounds(v, mu, mpc, vehicle)
    u = np.zeros((N, 2))
    states = np.zeros((N + 1, 4))
    states[0] = (x, y, v, psi)
    for k in range(N):
        pr = ref.project(x, y, psi, s_hint=s_hint)
        s_hint = pr.s
        kap = float(np.interp(pr.s, ref.s, ref.kappa))
        step = steer_rate_bound(v, mpc) * ts
        delta = limit_steer(lane_keeping_steer(kap, pr.e_y, pr.e_psi, L), delta_prev, step, d_max)
        delta_prev = delta
        a = a_min if v > 0.0 else 0.0
        u[k] = (delta, a)
        beta = math.atan(vehicle.lr_m / L * math.tan(delta))
        x += v * math.cos(psi + beta) * ts
        y += v * math.sin(psi + beta) * ts
        psi += v * math.cos(beta) * math.tan(delta) / L * ts
        v = max(v + a * ts, 0.0)
        states[k + 1] = (x, y, v, psi)
    return Plan(status, u, states, "brake", s0=s_hint or 0.0, e_y=e_y)
