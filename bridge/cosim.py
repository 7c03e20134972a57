"""The multi-rate closed loop (the only place that knows the rates).

    world (SUMO or analytic) and MPC   every 0.1 s     (planner period ts)
    torque vectoring + command guard   every 0.01 s    (and the CAN frames, when a bus is used)
    plant                              its own dt (>= 500 Hz), inputs held over each 0.01 s

Order within one planner period starting at t:
  1. obstacles from the world at t; plan from the plant's state at t;
  2. ten 10 ms ticks: torque vectoring from the held plan (delta* = u_0 held, zero-order hold as
     the MPC's discrete model assumes; v* interpolated linearly along the planned speed; a_x* = u_0),
     command guard, plant advanced 10 ms; KPIs and the trace sampled after each tick;
  3. the ego's pose at t + ts pushed into the world, the world stepped to t + ts.
Deterministic: nothing here depends on wall-clock time except the timing figures.

With a CAN `channel` (bridge/can/channel.py) the command of each 10 ms tick goes, after the command
guard, over the bus to the target-ECU emulator, and the plant gets what the ECU accepted; the
torque vectoring then reads the sensor feedback frames. channel=None: the direct call, unchanged.

Planner failures and the minimal-risk manoeuvre (MRM). A planner period *fails* when the planner
answers with a fallback (a QP status other than "solved", a non-finite state, an exception: the
planner itself then returns the shifted previous plan or braking in lane), when its plan is not finite
(a broken planner contract: that period gets the MRM's command below, not latched) or when its plan, although
solved, predicts a footprint overlap with an obstacle within the horizon (the constraints are soft, so
"every lane blocked closer than the braking distance" comes back solved with slack: this is the
infeasibility of the hard problem). For such a plan the engine tries one alternative, the plan's
speeds with the lane-keeping steering below: if that clears every obstacle (e.g. the plan swerves into
a car coming up fast in the next lane), this period holds the lane and the failure, though counted,
does not count towards the MRM; if it hits an obstacle ahead too, this period gets the MRM's command:
emergency braking in lane, the least impact speed; if it only meets something from behind or beside
(braking would not help), the plan is kept, counted, and counts towards the MRM only if the plan's own
overlap is ahead of the ego. Every failure is
counted by kind. After MRM_AFTER_FAILURES = K = 7
consecutive failures the engine stops asking the planner and brakes to a stop in the ego's lane:
steering from a lane-keeping law on the reference (curvature feed-forward plus e_y / e_psi feedback, the
law of the planner's own braking fallback, at 100 Hz, within the planner's steering and steering-rate
bounds), a_x at the braking limit of the road (-mu g under the ego; the torque vectoring allocates at
most its friction_use share of each tyre's friction circle). Latched: once engaged it is never left;
at standstill the ego is held there (the minimal-risk condition) until the run ends.
Why K = 7: the planner's shifted previous plan stays valid for N/2 - 1 = 6 periods (N = 14); the 7th
consecutive failure is the first period with neither a fresh nor a still valid plan (the planner is
then braking in lane on its own fallback, which the MRM latches). A single solver hiccup, or a few,
is bridged by the planner's fallback and does not stop the car in a live lane (0.7 s: 16 m at
80 km/h, during which the planner's fallback already brakes whenever no valid plan is left).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from ecas.ego_controller.angles import wrap_angle
from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.kpi import KPIAccumulator, footprint, rect_gap
from ecas.ego_controller.lane_keeping import LANE_HOLD_TAU_S, lane_keeping_steer, limit_steer
from ecas.ego_controller.mpc.base import Plan
from ecas.ego_controller.params import G_MPS2, PlantParams, VehicleParams
from ecas.ego_controller.plant import Plant
from ecas.ego_controller.reference import Reference
from ecas.ego_controller.torque_vectoring import TorqueVectoring
from ecas.ego_controller.types import EgoState, Obstacle

TV_PERIOD_S = 0.01  # s, torque vectoring / CAN cycle (100 Hz)
RETURNED_EY_M = 0.5  # m, the manoeuvre ends once the ego is this close to its lane centre again
PROJECT_WINDOW_M = 8.0  # m, projection search window per tick (the ego moves < 0.7 m per 10 ms below 250 km/h)
FAILURE_LOG_MAX = 50  # failed planner periods listed one by one in summary["planner_failure_log"]
WORLD_EVENT_LOG_MAX = 100  # world events listed one by one in summary["world_events"]["log"] (all are counted)
MRM_AFTER_FAILURES = 7  # K: consecutive failed planner periods that start the minimal-risk manoeuvre (docstring)
MRM_STANDSTILL_MPS = 0.05  # m/s, below this the MRM holds the ego (minimal-risk condition reached)

TRACE_COLUMNS = (
    "t",
    "x",
    "y",
    "psi",
    "vx",
    "vy",
    "r",
    "delta",
    "ax",
    "ey",
    "epsi",
    "beta",
    "mz",
    "T_fl",
    "T_fr",
    "T_rl",
    "T_rr",
    "min_gap_m",
    "delta_cmd",
    "ax_cmd",
    "v_cmd",
    "s",
)


FAILURE_KINDS = ("qp", "bad_state", "exception", "nonfinite_plan", "collision_predicted")  # planner_failures_by_kind


class CommandGuard:
    """Last line before the actuators: a command that is non-finite or outside the actuator limits
    never leaves the controller. Non-finite -> the safe command (steering held at the last good
    value, zero torque) and the event counted; out of range -> clipped and counted."""

    def __init__(self, plant: PlantParams):
        self.max_steer = plant.max_steer_rad
        self.t_hi = plant.max_drive_torque_nm
        self.t_lo = -plant.max_brake_torque_nm
        self.last_steer = 0.0
        self.nonfinite = 0
        self.clipped = 0

    def __call__(self, steer: float, torques) -> tuple[float, tuple[float, float, float, float]]:
        if not (math.isfinite(steer) and all(math.isfinite(t) for t in torques)):
            self.nonfinite += 1
            return self.last_steer, (0.0, 0.0, 0.0, 0.0)
        s = min(max(steer, -self.max_steer), self.max_steer)
        tq = tuple(min(max(t, self.t_lo), self.t_hi) for t in torques)
        if s != steer or tq != tuple(torques):
            self.clipped += 1
        self.last_steer = s
        return s, tq  # type: ignore[return-value]


@dataclass
class LoopResult:
    summary: dict
    trace: np.ndarray  # (n, len(TRACE_COLUMNS))
    obstacle_paths: dict[str, list[tuple[float, float, float, float, float, float]]]  # id -> (t, x, y, psi, L, W)
    plans: list[tuple[float, np.ndarray]] = field(default_factory=list)  # (t, planned states) every period


class EgoEngine:
    """One ego's stack (planner, torque vectoring, command guard, optional CAN channel, plant) advanced
    in 10 ms ticks, planning every ts, with its KPIs, trace and timings. `CoSim` drives it against a
    world period by period; `ecas.bridge.plugin.EgoPlugin` drives it from a user's own SUMO loop, whatever
    the SUMO step length.

    Time: the engine's clock starts at t0_s (the world time at which the ego starts) and advances in
    whole ticks; perceive() hands it the obstacles seen at world time t_obs, and every plan uses them
    extrapolated at constant velocity to the plan's time (zero offset when the world steps at ts)."""

    def __init__(
        self,
        ref: Reference,
        planner,
        tv: TorqueVectoring,
        plant: Plant,
        vehicle: VehicleParams | None = None,
        plant_params: PlantParams | None = None,
        friction_override: float | None = None,
        keep_plans_every: int = 5,
        channel=None,
        t0_s: float = 0.0,
        trace_every: int = 1,
        path_every: int = 1,
        mrm_after_failures: int = MRM_AFTER_FAILURES,
    ):
        self.ref, self.planner, self.tv, self.plant = ref, planner, tv, plant
        self.vehicle = vehicle or VehicleParams()
        self.guard = CommandGuard(plant_params or PlantParams())
        self.mu_override = friction_override
        self.ts = planner.p.ts_s
        self.ticks_per_plan = int(round(self.ts / TV_PERIOD_S))
        self.keep_plans_every = keep_plans_every
        self.channel = channel  # None: direct call; else ecas.bridge.can.channel.CanChannel (or compatible)
        self.trace_every = max(int(trace_every), 1)
        self.path_every = max(int(path_every), 1)  # obstacle paths (plots): every n-th perception
        if isinstance(mrm_after_failures, bool) or not isinstance(mrm_after_failures, int) or mrm_after_failures < 1:
            raise ConfigError(f"mrm_after_failures: expected an integer >= 1, got {mrm_after_failures!r}")
        self.mrm_after = mrm_after_failures
        v = self.vehicle
        self._centre_offset = v.cg_to_front_bumper_m - 0.5 * v.length_m  # geometric centre ahead of CG
        self.t0_s = t0_s
        self.ticks = 0
        self.kpi = KPIAccumulator()
        self._chunks: list[np.ndarray] = []
        self._buf = np.zeros((1024, len(TRACE_COLUMNS)))
        self._row = 0
        self.paths: dict[str, list] = {}
        self.plans: list[tuple[float, np.ndarray]] = []
        self.timings = {"world_s": 0.0, "planner_s": 0.0, "tv_s": 0.0, "plant_s": 0.0, "kpi_s": 0.0}
        self.planner_ms: list[float] = []
        self.statuses: dict[str, int] = {}
        self.end_reason: str | None = None  # set when the ego's own run ends (route end, plant non-finite)
        self._engaged_once = self._returned = False
        self.plan_ey_max = self.plan_epsi_max = 0.0  # m, rad: actual vs planned trajectory
        self._obstacles: list[Obstacle] = []
        self._t_obs = t0_s
        self._plan = None
        self._periods = 0
        self._perceived = 0
        # planner failures and the minimal-risk manoeuvre (module docstring)
        self.failures = dict.fromkeys(FAILURE_KINDS, 0)
        self.failure_log: list[dict] = []  # the first failed periods: t, kind, status, obstacle
        self._streak: list[str] = []  # kinds of the current run of consecutive failed periods
        self.max_fail_streak = 0
        self.mrm: dict | None = None  # {"t_s", "reason", "standstill_t_s"} once engaged (latched)
        self.impact: dict | None = None  # {"t_s", "speed_kmh", "obstacle"}: the first footprint overlap
        # this period gets the MRM's command, not latched: the plan is not finite, or it collides with an
        # obstacle ahead (emergency braking)
        self._lk_brake = False
        self._lk_keep = False  # this period: the plan's speed, lane-keeping steering (a collision beside/behind)
        self.ebrake_periods = 0
        self.lane_hold_periods = 0
        self._delta_cmd = self._ax_cmd = 0.0  # the held commands (set by every plan)
        self.meas = plant.measure()
        self._meas_c = self.meas  # what the controller reads (the CAN feedback frames, with a channel)
        self._pr = ref.project(self.meas.X, self.meas.Y, self.meas.psi)
        self.s_hint = self._pr.s
        self.wall0 = time.perf_counter()

    # ------------------------------------------------------------------ driving
    @property
    def time_s(self) -> float:
        return self.t0_s + self.ticks * TV_PERIOD_S

    def pose(self) -> tuple[float, float, float, float]:
        m = self.meas
        return m.X, m.Y, m.psi, m.vx

    def perceive(self, obstacles: list[Obstacle], t_obs_s: float) -> None:
        """The world's road users at world time t_obs_s (logged for the plots every planner period)."""
        self._obstacles = list(obstacles)
        self._t_obs = t_obs_s
        self._perceived += 1
        if (self._perceived - 1) % self.path_every == 0:
            for ob in self._obstacles:
                self.paths.setdefault(ob.id, []).append((t_obs_s, ob.x, ob.y, ob.psi, ob.length, ob.width))

    def advance(self, t_target_s: float) -> int:
        """Run whole ticks while the engine's clock stays <= t_target_s; returns how many ran. Stops
        early (and sets end_reason) when the ego's run ends."""
        n = 0
        while self.end_reason is None and self.time_s + TV_PERIOD_S <= t_target_s + 1e-9:
            if self.ticks % self.ticks_per_plan == 0:
                self._replan()
            self._tick()
            n += 1
            if self.ticks % self.ticks_per_plan == 0:
                self._periods += 1
                self._check_end()
        return n

    def _mu(self, s: float) -> tuple[float, float, float, float]:
        if self.mu_override is not None:
            m = self.mu_override
        else:
            m = float(np.interp(s, self.ref.s, self.ref.friction))
        return (m, m, m, m)

    def _visible(self, t: float) -> list[Obstacle]:
        dt = t - self._t_obs
        if abs(dt) < 1e-9:
            return self._obstacles
        out = []
        for ob in self._obstacles:
            x, y = ob.at(dt)
            out.append(Obstacle(x, y, ob.psi, ob.v, ob.length, ob.width, ob.id))
        return out

    def _replan(self) -> None:
        t_plan = self.time_s
        m = self.meas
        self._plan_obstacles = self._visible(t_plan)
        self._t_plan = t_plan
        if self.mrm is not None:  # latched: the planner is no longer asked
            self._mrm_plan(t_plan)
            return
        tp = time.perf_counter()
        plan = self.planner.plan(EgoState(m.X, m.Y, m.psi, m.vx, m.vy, m.r), self.ref, self._plan_obstacles)
        dt_plan = time.perf_counter() - tp
        self._dt_plan = dt_plan
        self.timings["planner_s"] += dt_plan
        self.planner_ms.append(dt_plan * 1e3)
        self.statuses[plan.status] = self.statuses.get(plan.status, 0) + 1
        self._lk_brake = self._lk_keep = False
        if self._judge(plan) and len(self._streak) >= self.mrm_after:
            kinds = ", ".join(f"{k} x{self._streak.count(k)}" for k in FAILURE_KINDS if k in self._streak)
            self.mrm = {
                "t_s": t_plan,
                "standstill_t_s": None,
                "reason": f"{len(self._streak)} consecutive planner failures ({kinds}; last status {plan.status!r})",
            }
            self._mrm_plan(t_plan, count=False)  # this period's status is the planner's
            return
        if self._periods % self.keep_plans_every == 0:
            self.plans.append((t_plan, plan.states.copy()))
        self._plan = plan
        if not self._lk_brake:  # (else the MRM's command, and with _lk_keep its steering, in _tick)
            self._ax_cmd = float(plan.u[0, 1])
            self._v0, self._v1 = float(plan.states[0, 2]), float(plan.states[1, 2])
            if not self._lk_keep:
                self._delta_cmd = float(plan.u[0, 0])
        # what the ego will follow this period: the plan, or the engine's own command (MRM law, lane hold)
        ref_states = self._mrm_states() if self._lk_brake else self._lh_states if self._lk_keep else plan.states
        self._p0, self._p1 = ref_states[0].tolist(), ref_states[1].tolist()  # [x, y, v, psi] at k = 0, 1
        # the manoeuvre window (IACA, tracking KPIs): while the planner is engaged with an obstacle,
        # and after that until the ego is back within RETURNED_EY_M of its lane centre
        if plan.info.get("engaged", False):
            self._engaged_once, self._returned = True, False
        self._in_manoeuvre = self._engaged_once and not self._returned

    # ------------------------------------------------------------------ failures and the MRM
    def _judge(self, plan) -> bool:
        """Count this period's plan as failed or not (module docstring); True if it failed."""
        st = plan.status
        kind = hit = None
        counts = True  # towards the MRM
        if not (np.all(np.isfinite(plan.u[0])) and np.all(np.isfinite(plan.states[:2]))):
            kind = "nonfinite_plan"  # a broken planner contract: this period gets the MRM's command
            self._lk_brake = True
        elif plan.fallback is not None or st != "solved":
            kind = "bad_state" if st == "bad_state" else "exception" if st.startswith("error") else "qp"
        else:
            hit = self._collides(plan.states)
            if hit is not None:
                kind = "collision_predicted"
                self._lh_states = self._lane_hold_states(plan)
                lh = self._collides(self._lh_states)
                if lh is None:
                    # the plan's speed with the lane-keeping steering clears every obstacle (e.g. the plan
                    # swerves into a car coming up fast in the next lane): this period holds the lane, a
                    # handled failure that does not count towards the MRM
                    self._lk_keep = True
                    self.lane_hold_periods += 1
                    counts = False
                elif self._ahead(lh):  # the lane ahead is not clear either: emergency braking in lane
                    self._lk_brake = True
                    self.ebrake_periods += 1
                else:  # only something from behind or beside: braking would not help; the plan, counted
                    counts = self._ahead(hit)
        if kind is None:
            self._streak = []
            return False
        if len(self.failure_log) < FAILURE_LOG_MAX:
            self.failure_log.append(
                {
                    "t_s": round(self._t_plan, 6),
                    "kind": kind,
                    "status": st,
                    "obstacle": hit.id if kind == "collision_predicted" else None,
                    "lane_hold": self._lk_keep,
                }
            )
        self.failures[kind] += 1
        if not counts:
            self._streak = []  # handled: the run of failures towards the MRM is broken
            return False
        self._streak.append(kind)
        self.max_fail_streak = max(self.max_fail_streak, len(self._streak))
        return True

    def _ahead(self, ob: Obstacle) -> bool:
        m = self.meas
        return (ob.x - m.X) * math.cos(m.psi) + (ob.y - m.Y) * math.sin(m.psi) > 0.0

    def _lane_hold_states(self, plan) -> np.ndarray:
        """(N+1, 4) predicted states if the ego keeps the plan's speeds but steers by the lane-keeping law:
        along the lane centre, its lateral offset decaying with the law's ~1 s time constant."""
        ts, ref, m = self.ts, self.ref, self.meas
        v = np.maximum(plan.states[:, 2], 0.0)
        tk = ts * np.arange(v.size)
        sk = self._pr.s + np.concatenate(([0.0], np.cumsum(0.5 * ts * (v[1:] + v[:-1]))))
        d = ref.sample(np.minimum(sk, float(ref.s[-1])))
        ey = self._pr.e_y * np.exp(-tk / LANE_HOLD_TAU_S)
        out = np.column_stack([d["x"] - ey * np.sin(d["psi"]), d["y"] + ey * np.cos(d["psi"]), v, d["psi"]])
        out[0] = (m.X, m.Y, v[0], m.psi)
        return out

    def _collides(self, st: np.ndarray) -> Obstacle | None:
        """The first obstacle whose footprint the states (N+1, 4) [x, y, v, psi] overlap (obstacles at
        constant velocity) at some step of the horizon, or None."""
        obs = self._plan_obstacles
        if not obs:
            return None
        v, ts = self.vehicle, self.ts
        n = st.shape[0] - 1
        ego_r = 0.5 * math.hypot(v.length_m, v.width_m)
        co = self._centre_offset
        reach = (abs(float(st[0, 2])) + 1.0) * n * ts
        for ob in obs:
            r = ego_r + 0.5 * math.hypot(ob.length, ob.width)
            if math.hypot(ob.x - st[0, 0], ob.y - st[0, 1]) > reach + abs(ob.v) * n * ts + r + co:
                continue
            for k in range(1, n + 1):
                ox, oy = ob.at(k * ts)
                ex, ey, epsi = float(st[k, 0]), float(st[k, 1]), float(st[k, 3])
                cx, cy = ex + co * math.cos(epsi), ey + co * math.sin(epsi)
                if math.hypot(cx - ox, cy - oy) > r:
                    continue
                fp = footprint(ex, ey, epsi, v.length_m, v.width_m, co)
                if rect_gap(fp, footprint(ox, oy, ob.psi, ob.length, ob.width)) <= 0.0:
                    return ob
        return None

    def _mrm_brake(self) -> float:
        """a_x [m/s^2] of the MRM: the road's braking limit under the ego, zero once at standstill."""
        return -self._mu(self.s_hint)[0] * G_MPS2 if self.meas.vx > MRM_STANDSTILL_MPS else 0.0

    def _mrm_states(self) -> np.ndarray:
        """(N+1, 4) the MRM's predicted states: braking at the road's limit along the lane centre."""
        N, ts, ref = self.planner.horizon, self.ts, self.ref
        a = self._mrm_brake()
        v0 = max(self.meas.vx, 0.0)
        tk = ts * np.arange(N + 1)
        t_stop = v0 / -a if a < 0.0 else 0.0
        tc = np.minimum(tk, t_stop)
        vk = np.maximum(v0 + a * tc, 0.0)
        sk = np.minimum(self.s_hint + v0 * tc + 0.5 * a * tc * tc, float(ref.s[-1]))
        d = ref.sample(sk)
        states = np.column_stack([d["x"], d["y"], vk, d["psi"]])
        states[0] = (self.meas.X, self.meas.Y, v0, self.meas.psi)
        return states

    def _mrm_plan(self, t_plan: float, count: bool = True) -> None:
        """The MRM's plan of this period (for the CAN status frame, the plots and the tracking KPIs); the
        commands themselves are computed every tick."""
        states = self._mrm_states()
        N, a = states.shape[0] - 1, self._mrm_brake()
        self._p0, self._p1 = states[0].tolist(), states[1].tolist()
        u = np.column_stack([np.full(N, self._delta_cmd), np.full(N, a)])
        self._plan = Plan("mrm", u, states, "brake", s0=self.s_hint, info={"engaged": False, "mrm": True})
        self._dt_plan = 0.0
        if count:
            self.statuses["mrm"] = self.statuses.get("mrm", 0) + 1
        if self._periods % self.keep_plans_every == 0:
            self.plans.append((t_plan, states))

    def _lane_keep(self) -> None:
        """The held steering command from the lane-keeping law on the reference (curvature feed-forward plus
        e_y / e_psi feedback: the planner's braking-fallback law), within the planner's steering bound and
        steering rate, from the last command."""
        p, ref, L = self.planner.p, self.ref, self.vehicle.wheelbase_m
        pr = self._pr  # the ego on the reference after the previous tick
        kap = float(np.interp(pr.s, ref.s, ref.kappa))
        mu = self._mu(pr.s)[0]
        v = max(self.meas.vx, 1.0)
        d_max = min(p.max_steer_rad, p.max_lat_accel_frac * mu * G_MPS2 * L / (v * v))
        step = p.max_steer_rate_radps * TV_PERIOD_S
        prev = self._delta_cmd if math.isfinite(self._delta_cmd) else self.guard.last_steer
        self._delta_cmd = limit_steer(lane_keeping_steer(kap, pr.e_y, pr.e_psi, L), prev, step, d_max)

    def _mrm_tick(self, t: float) -> float:
        """This tick's MRM command (sets the held steering and a_x commands); returns v_cmd [m/s]."""
        vx = self.meas.vx
        self._lane_keep()
        a = self._mrm_brake()
        if a == 0.0 and self.mrm is not None and self.mrm["standstill_t_s"] is None:
            self.mrm["standstill_t_s"] = t - TV_PERIOD_S
        self._ax_cmd = a
        return max(vx + a * TV_PERIOD_S, 0.0)

    def _tick(self) -> None:
        plant, ch, plan, v = self.plant, self.channel, self._plan, self.vehicle
        tick = self.ticks % self.ticks_per_plan
        t = self.time_s + TV_PERIOD_S
        if self.mrm is not None or self._lk_brake:
            v_cmd = self._mrm_tick(t)
        else:
            v_cmd = self._v0 + (self._v1 - self._v0) * (tick + 1) / self.ticks_per_plan
            if self._lk_keep:  # the plan's speed, but no lateral move into the vehicle it would hit
                self._lane_keep()
        mu = self._mu(self.s_hint)  # friction under the ego (last tick's s)
        t0 = time.perf_counter()
        cmd = self.tv.step(self._delta_cmd, v_cmd, self._ax_cmd, self._meas_c, mu)
        steer, torques = self.guard(self._delta_cmd, cmd.torques_nm)
        t1 = time.perf_counter()
        if ch is not None:  # over CAN to the target ECU: the plant gets what the ECU accepted
            steer, torques = ch.tick(t - TV_PERIOD_S, tick, steer, torques, plan, self._dt_plan)
        plant.advance(TV_PERIOD_S, steer, torques, mu)
        meas = self.meas = plant.measure()
        self._meas_c = meas if ch is None else ch.feedback(t, meas)
        t2 = time.perf_counter()
        # KPIs at 100 Hz: footprint gaps to the obstacles (predicted at constant velocity between
        # world steps), path errors, sideslip
        ego_fp = footprint(meas.X, meas.Y, meas.psi, v.length_m, v.width_m, self._centre_offset)
        gaps = {}
        dt_ob = t - self._t_plan
        for ob in self._plan_obstacles:
            ox, oy = ob.at(dt_ob)
            if abs(ox - meas.X) + abs(oy - meas.Y) > 60.0:
                continue
            gaps[ob.id] = rect_gap(ego_fp, footprint(ox, oy, ob.psi, ob.length, ob.width))
        # tracking of the planned trajectory (the paper's lateral / heading error between the planned and
        # the actual path): the planned pose interpolated within the period, errors in its own frame
        f = (tick + 1) / self.ticks_per_plan
        p0, p1 = self._p0, self._p1
        xp, yp = p0[0] + f * (p1[0] - p0[0]), p0[1] + f * (p1[1] - p0[1])
        psip = p0[3] + f * (p1[3] - p0[3])
        ey_plan = abs(-math.sin(psip) * (meas.X - xp) + math.cos(psip) * (meas.Y - yp))
        epsi_plan = abs(wrap_angle(meas.psi - psip))
        if not ey_plan <= self.plan_ey_max:  # NaN stays visible
            self.plan_ey_max = ey_plan
        if not epsi_plan <= self.plan_epsi_max:
            self.plan_epsi_max = epsi_plan
        pr = self.ref.project(meas.X, meas.Y, meas.psi, s_hint=self.s_hint, window_m=PROJECT_WINDOW_M)
        self.s_hint = pr.s
        self._pr = pr
        if self._in_manoeuvre and not plan.info.get("engaged", False) and abs(pr.e_y) < RETURNED_EY_M:
            self._returned = True
            self._in_manoeuvre = False
        g = min(gaps.values()) if gaps else math.inf
        if g <= 0.0 and self.impact is None:  # the first footprint overlap: the impact speed
            oid = min(gaps, key=gaps.get)
            ob = next(o for o in self._plan_obstacles if o.id == oid)
            ox, oy = ob.at(dt_ob)
            ahead = (ox - meas.X) * math.cos(meas.psi) + (oy - meas.Y) * math.sin(meas.psi) > 0.0
            self.impact = {"t_s": t, "speed_kmh": meas.vx * 3.6, "obstacle": oid, "ahead": ahead, "ey_m": pr.e_y}
        self.kpi.update(t, steer, self._ax_cmd, cmd.mz_nm, pr.e_y, pr.e_psi, meas.beta, gaps, self._in_manoeuvre)
        self.ticks += 1
        if self.ticks % self.trace_every == 0:
            if self._row == self._buf.shape[0]:
                self._chunks.append(self._buf)
                self._buf = np.zeros_like(self._buf)
                self._row = 0
            self._buf[self._row] = (
                t,
                meas.X,
                meas.Y,
                meas.psi,
                meas.vx,
                meas.vy,
                meas.r,
                meas.delta,
                meas.ax,
                pr.e_y,
                pr.e_psi,
                meas.beta,
                cmd.mz_nm,
                *torques,
                g if math.isfinite(g) else np.nan,
                self._delta_cmd,
                self._ax_cmd,
                v_cmd,
                pr.s,
            )
            self._row += 1
        self.timings["tv_s"] += t1 - t0
        self.timings["plant_s"] += t2 - t1
        self.timings["kpi_s"] += time.perf_counter() - t2

    def _check_end(self) -> None:
        m = self.meas
        if self.s_hint >= self.ref.length - 2.0:
            self.end_reason = "route_end"
        elif not all(math.isfinite(x) for x in (m.X, m.Y, m.vx)):
            self.end_reason = "plant_nonfinite"

    # ------------------------------------------------------------------ results
    def trace(self) -> np.ndarray:
        return np.vstack([*self._chunks, self._buf[: self._row]]) if self._chunks else self._buf[: self._row].copy()

    def result(
        self,
        end_reason: str = "duration",
        world_collisions: int = 0,
        extra_timings: dict | None = None,
        world_events: dict | None = None,
    ) -> LoopResult:
        """The run's LoopResult (summary as `ecas run` writes it). end_reason: the world's, unless the
        ego's own run ended first."""
        ref, planner, tv, v, ch = self.ref, self.planner, self.tv, self.vehicle, self.channel
        timings = dict(self.timings)
        for k, val in (extra_timings or {}).items():
            timings[k] = timings.get(k, 0.0) + val
        end_reason = self.end_reason or end_reason
        wall = time.perf_counter() - self.wall0
        trace = self.trace()
        row = trace.shape[0]
        sim_time = self.ticks * TV_PERIOD_S
        k = self.kpi.summary()
        e_y = trace[:, TRACE_COLUMNS.index("ey")] if row else np.zeros(1)
        road_departure = False
        if row:
            s = trace[:, TRACE_COLUMNS.index("s")]
            lw = np.interp(s, ref.s, ref.left_width)
            rw = np.interp(s, ref.s, ref.right_width)
            half = 0.5 * v.width_m
            road_departure = bool(np.any(e_y + half > lw) or np.any(e_y - half < -rw))
        pm = np.asarray(self.planner_ms) if self.planner_ms else np.zeros(1)
        counters = getattr(planner, "counters", {})
        summary = {
            "completed": end_reason in ("duration", "route_end"),
            "end_reason": end_reason,
            "collision": bool(k["collision"]),
            "world_collisions": world_collisions,
            "min_gap_m": k["min_gap_m"],
            "min_gap_by_obstacle": k.get("min_gap_by_obstacle", {}),
            "road_departure": road_departure,
            "max_abs_ey_m": k["max_abs_ey_m"],
            "max_abs_epsi_rad": k["max_abs_epsi_rad"],
            "max_abs_beta_rad": k["max_abs_beta_rad"],
            "max_abs_plan_ey_m": self.plan_ey_max,
            "max_abs_plan_epsi_rad": self.plan_epsi_max,
            "max_abs_ey_after_m": k["max_abs_ey_after_m"],
            "max_abs_epsi_after_rad": k["max_abs_epsi_after_rad"],
            "manoeuvre_window_s": [k["t_in_s"], k["t_fin_s"]],
            "iaca_delta_rad": k["iaca_delta_rad"],
            "iaca_ax_mps2": k["iaca_ax_mps2"],
            "iaca_mz_nm": k["iaca_mz_nm"],
            "planner": getattr(planner, "name", "?"),
            "solver": getattr(planner, "solver", "?"),
            "torque_vectoring": bool(tv.tv.enabled) if hasattr(tv, "tv") else None,
            "sim_time_s": float(sim_time),
            "wall_time_s": wall,
            "realtime_factor": float(sim_time / wall) if wall > 0 else None,
            "planner_ms": {"median": float(np.median(pm)), "p99": float(np.percentile(pm, 99)), "max": float(pm.max())},
            "planner_status": self.statuses,
            "qp_failures": int(counters.get("qp_failures", 0)),
            "qp_backup_solves": int(counters.get("qp_backup_solves", 0)),  # the backup solver asked ...
            "qp_backup_rescues": int(counters.get("qp_backup_rescues", 0)),  # ... and solved
            "fallbacks": int(counters.get("fallback_shifted", 0) + counters.get("fallback_brake", 0)),
            "fallback_brake": int(counters.get("fallback_brake", 0)),
            "commands_nonfinite": self.guard.nonfinite,
            "commands_clipped": self.guard.clipped,
            "planner_failures": int(sum(self.failures.values())),
            "planner_failures_by_kind": dict(self.failures),
            "max_consecutive_planner_failures": self.max_fail_streak,
            "planner_failure_log": self.failure_log,
            "emergency_braking_periods": self.ebrake_periods,
            "lane_hold_periods": self.lane_hold_periods,
            "mrm": self.mrm is not None,
            "mrm_reason": self.mrm["reason"] if self.mrm else None,
            "mrm_t_s": self.mrm["t_s"] if self.mrm else None,
            "mrm_standstill_t_s": self.mrm["standstill_t_s"] if self.mrm else None,
            "mrm_after_failures": self.mrm_after,
            "impact_speed_kmh": self.impact["speed_kmh"] if self.impact else None,
            "impact_t_s": self.impact["t_s"] if self.impact else None,
            "impact_obstacle": self.impact["obstacle"] if self.impact else None,
            "impact_obstacle_ahead": self.impact["ahead"] if self.impact else None,  # False: hit from behind
            "impact_ey_m": self.impact["ey_m"] if self.impact else None,  # the ego's lateral offset then
            "timing_s": timings,
        }
        if world_events is not None:
            summary["world_events"] = world_events
        if ch is not None:
            summary["can"], rt = ch.finish(float(sim_time))
            timings["can_s"] = ch.total_cost_s
            timings["realtime_wait_s"] = ch.wait_s
            timings["plant_s"] -= timings["can_s"] + timings["realtime_wait_s"]
            if rt is not None:
                summary["realtime"] = rt
        return LoopResult(summary, trace, self.paths, self.plans)


class CoSim:
    """Runs one ego stack against a world (SUMO or analytic), one planner period at a time."""

    def __init__(
        self,
        world,
        ref: Reference,
        planner,
        tv: TorqueVectoring,
        plant: Plant,
        vehicle: VehicleParams | None = None,
        plant_params: PlantParams | None = None,
        friction_override: float | None = None,
        keep_plans_every: int = 5,
        channel=None,
        trace_every: int = 1,
        path_every: int = 1,
        mrm_after_failures: int = MRM_AFTER_FAILURES,
    ):
        self.world = world
        self.engine = EgoEngine(
            ref,
            planner,
            tv,
            plant,
            vehicle,
            plant_params,
            friction_override,
            keep_plans_every,
            channel,
            t0_s=0.0,
            trace_every=trace_every,
            path_every=path_every,
            mrm_after_failures=mrm_after_failures,
        )
        self.ts = self.engine.ts

    @property
    def guard(self) -> CommandGuard:
        return self.engine.guard

    def run(self, duration_s: float, progress: Callable[[float], None] | None = None) -> LoopResult:
        eng, world = self.engine, self.world
        n_periods = int(math.floor(duration_s / self.ts + 1e-9))
        end_reason = "duration"
        world_collisions = 0
        world_s = 0.0
        counts: dict[str, int] = {}  # the world's event counters (e.g. SumoAdapter: vanished, appeared_nearby)
        log: list[dict] = []  # the first events, with the time they were detected
        for period in range(n_periods):
            t = period * self.ts
            tw = time.perf_counter()
            x, y, _, _ = eng.pose()
            obstacles: list[Obstacle] = world.obstacles(x, y)
            ev = world.events()
            world_s += time.perf_counter() - tw
            for k, n in ev.get("counts", {}).items():
                counts[k] = counts.get(k, 0) + int(n)
            for item in ev.get("log", ()):
                if len(log) < WORLD_EVENT_LOG_MAX:
                    log.append({"t_s": round(t, 6), **item})
            if ev.get("ego_removed"):
                end_reason = "ego_removed"
                break
            if ev.get("ended"):
                end_reason = "world_ended"
                break
            world_collisions += int(ev.get("collisions", 0))
            eng.perceive(obstacles, t)
            eng.advance(t + self.ts)
            tw = time.perf_counter()
            world.push_ego(*eng.pose())
            world.step()
            world_s += time.perf_counter() - tw
            if progress is not None:
                progress((period + 1) * self.ts)
            if eng.end_reason is not None:
                break
        events = {
            "counts": counts,
            "log": log,
            "end_detected_t_s": round(eng.time_s, 6) if end_reason in ("ego_removed", "world_ended") else None,
        }
        return eng.result(end_reason, world_collisions, {"world_s": world_s}, world_events=events)
