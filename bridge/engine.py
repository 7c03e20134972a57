"""One ego's stack advanced in 10 ms ticks, planning every planner period: `EgoEngine`.

Rates: the planner every ts (0.1 s); the torque vectoring, the command guard and, with a CAN channel,
the frames to the target ECU every TV_PERIOD_S (0.01 s); the plant its own dt (>= 500 Hz) with the
inputs held over each tick. Within one planner period starting at t:
  1. plan from the plant's state at t, with the obstacles the world reported extrapolated at constant
     velocity to t; judge the plan (bridge/failures.py: PLAN, LANE_HOLD, EBRAKE or the latched MRM);
  2. ticks of 10 ms: the torque vectoring from the held plan (delta* = u_0 held, zero-order hold as the
     MPC's discrete model assumes; a_x* = u_0; v* continuous along the plan, integrated from a_x* without
     a restart from the measured speed each period: speed_loop.SpeedTarget), or the engine's own command
     (lane-keeping steering; with EBRAKE and MRM braking at the believed limit, -mu g under the ego), the
     command guard, the plant advanced 10 ms; KPIs and the trace after each.
Friction: the plant drives on the road's; the planner, the torque vectoring and the engine's own laws work
with what the controller believes, EstimationParams.mu_scale times the road's (the torque vectoring's
`est`).
With a CAN channel (bridge/can/channel.py) each tick's command goes, after the command guard, over the
bus to the target-ECU emulator, the plant gets what the ECU accepted, and the torque vectoring reads the
sensor feedback frames; channel=None is the direct call. Deterministic: nothing depends on wall-clock
time except the timing figures.
"""

from __future__ import annotations

import math
import time
from typing import TYPE_CHECKING, Protocol

import numpy as np

from ecas.ego_controller.angles import wrap_angle
from ecas.ego_controller.kpi import KPIAccumulator, PlanTracker, footprint, rect_gap
from ecas.ego_controller.lane_keeping import lane_keeping_steer, limit_steer
from ecas.ego_controller.mpc.base import Plan, Planner
from ecas.ego_controller.mpc.input_bounds import steer_bound
from ecas.ego_controller.params import G_MPS2, MPCParams, PlantParams, VehicleParams
from ecas.ego_controller.plant import Plant
from ecas.ego_controller.reference import Reference
from ecas.ego_controller.speed_loop import SpeedTarget
from ecas.ego_controller.torque_vectoring import TV_PERIOD_S, TorqueVectoring
from ecas.ego_controller.types import EgoState, Obstacle

from .decisions import DecisionRecord
from .engine_records import (
    HeldCommand,
    Impact,
    ManoeuvreWindow,
    PlanTracking,
    Timings,
    TraceBuffer,
)
from .failures import (
    MRM_AFTER_FAILURES,
    FailureMonitor,
    PeriodMode,
    anti_lock_brake,
    straight_line_steer,
)
from .guard import CommandGuard
from .loss_of_control import LOC_MIN_SPEED_MPS, LocEvent, LossOfControlMonitor, collision_check_note
from .probes import Probes
from .road.driver import RoadDriver, RoadStep
from .summary import RunSummary

if TYPE_CHECKING:
    from .loop import LoopResult

RETURNED_EY_M = 0.5  # m, the manoeuvre ends once the ego is this close to its lane centre again
PROJECT_WINDOW_M = 8.0  # m, projection search window per tick (the ego moves < 0.7 m per 10 ms below 250 km/h)
MRM_STANDSTILL_MPS = 0.05  # m/s, below this the MRM holds the ego (minimal-risk condition reached)


class EnginePlanner(Planner, Protocol):
    """What the engine reads of a planner besides the Planner protocol: its settings (the period ts_s,
    the steering bounds of the lane-keeping law)."""

    p: MPCParams


class EgoEngine:
    """One ego's stack (planner, torque vectoring, command guard, optional CAN channel, plant) advanced
    in 10 ms ticks, planning every ts, with its KPIs, trace and timings. `CoSim` drives it against a
    world period by period; `ecas.bridge.plugin.EgoPlugin` drives it from a user's own SUMO loop, whatever
    the SUMO step length.

    Time: the engine's clock starts at t0_s (the world time at which the ego starts) and advances in
    whole ticks; perceive() hands it the obstacles seen at world time t_obs, and every plan uses them
    extrapolated at constant velocity to the plan's time (zero offset when the world steps at ts).
    probes: optional hooks (bridge/probes.py); here on_plant_input."""

    def __init__(
        self,
        ref: Reference,
        planner: EnginePlanner,
        tv: TorqueVectoring,
        plant: Plant,
        vehicle: VehicleParams | None = None,
        plant_params: PlantParams | None = None,
        friction_override: float | None = None,
        keep_plans_every: int = 5,
        channel=None,  # None: direct call; else ecas.bridge.can.channel.CanChannel (or compatible)
        t0_s: float = 0.0,
        trace_every: int = 1,
        path_every: int = 1,
        mrm_after_failures: int = MRM_AFTER_FAILURES,
        probes: Probes | None = None,
        road: RoadDriver | None = None,
    ):
        # the stack and its settings
        self.ref, self.planner, self.tv, self.plant = ref, planner, tv, plant
        self.vehicle = vehicle or VehicleParams()
        self.plant_params = plant_params or PlantParams()
        self.guard = CommandGuard(self.plant_params)
        self.channel = channel
        self.mu_override = friction_override
        est = getattr(tv, "est", None)
        self.mu_scale = float(est.mu_scale) if est is not None else 1.0  # the controller's belief / the road's
        # the planner's reference: the road's friction as the controller believes it
        self._plan_ref = ref if self.mu_scale == 1.0 else _scaled_friction(ref, self.mu_scale, friction_override)
        self._speed = SpeedTarget(tv.tv.speed_target_band_mps if hasattr(tv, "tv") else 0.5)
        self._applied: tuple[float, float, float, float] | None = None  # the plant's torques of the last tick
        self.ts = planner.p.ts_s
        self.ticks_per_plan = int(round(self.ts / TV_PERIOD_S))
        self.keep_plans_every = keep_plans_every
        self.trace_every = max(int(trace_every), 1)
        self.path_every = max(int(path_every), 1)  # obstacle paths (plots): every n-th perception
        self.failures = FailureMonitor(ref, self.vehicle, self.ts, mrm_after_failures)
        self._centre_offset = self.failures.centre_offset_m  # geometric centre ahead of CG
        self._on_plant_input = probes.on_plant_input if probes is not None else None
        self.road = road  # the lane-level road model's decisions (stop lines, lane changes); None: none
        # loss of control and road departures, placed on SUMO's lanes by the road model when there is one
        self.monitor = LossOfControlMonitor(ref, self.vehicle, road.lane_at if road is not None else None)
        self._road_step = RoadStep([])
        self.road_waits: dict[str, int] = {}  # planner periods with a stop line, by reason
        self.labels: dict[str, list[str]] = {"lane": [], "status": []}  # the text of the *_code trace columns
        self._codes: dict[str, dict[str, int]] = {"lane": {}, "status": {}}
        self._status_code = 0
        self.reference_rebuilds = 0
        # the clock
        self.t0_s = t0_s
        self.ticks = 0
        self._periods = 0
        self._perceived = 0
        # what the run records
        self.kpi = KPIAccumulator(self.vehicle.steering_ratio)
        self.tracker = PlanTracker(self.ts, planner.horizon)  # the plans over their horizon, in the window
        self._trace = TraceBuffer()
        self.paths: dict[str, list[tuple[float, float, float, float, float, float]]] = {}
        self.plans: list[tuple[float, np.ndarray]] = []
        self.timings = Timings()
        self.planner_ms: list[float] = []
        self.statuses: dict[str, int] = {}
        self.decisions = DecisionRecord()
        self.impact: Impact | None = None
        self.end_reason: str | None = None  # set when the ego's own run ends (route end, plant non-finite)
        # the world as perceived, and as used by this period's plan (at its time)
        self._obstacles: list[Obstacle] = []
        self._t_obs = t0_s
        self._plan_obstacles: list[Obstacle] = []
        self._t_plan = t0_s
        # this period: its mode, the plan (the planner's, or the MRM's), the held commands
        self._mode = PeriodMode.PLAN
        self._plan: Plan | None = None
        self._dt_plan = 0.0  # s, the planner call's wall-clock time (the CAN status frame)
        self._lh_states: np.ndarray | None = None  # what LANE_HOLD follows
        self._cmd = HeldCommand()
        self._track = PlanTracking()
        self._window = ManoeuvreWindow()
        # the ego
        self.meas = plant.measure()
        self._meas_c = self.meas  # what the controller reads (the CAN feedback frames, with a channel)
        self._pr = ref.project(self.meas.X, self.meas.Y, self.meas.psi)
        self.s_hint = self._pr.s
        self.wall0 = time.perf_counter()

    # ------------------------------------------------------------------ driving
    @property
    def time_s(self) -> float:
        return self.t0_s + self.ticks * TV_PERIOD_S

    @property
    def mode(self) -> PeriodMode:
        """This planner period's mode (bridge/failures.py)."""
        return self._mode

    @property
    def current_plan(self) -> Plan | None:
        """What the ego follows this period: the planner's plan, or the MRM's."""
        return self._plan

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
        """The road's friction at s (what the plant drives on)."""
        if self.mu_override is not None:
            m = self.mu_override
        else:
            m = float(np.interp(s, self.ref.s, self.ref.friction))
        return (m, m, m, m)

    def _mu_ctrl(self, s: float) -> tuple[float, float, float, float]:
        """The friction at s as the controller believes it (mu_scale times the road's)."""
        m = self._mu(s)[0] * self.mu_scale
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

    def set_reference(self, ref: Reference) -> None:
        """Follow a new reference from now on (the road model moved a lane change): the failure monitor's
        lane hold and the KPIs use it too; the ego is projected onto it again."""
        self.ref = ref
        self.failures.ref = ref
        self.monitor.set_reference(ref)
        if self.mu_scale == 1.0:
            self._plan_ref = ref
        else:
            self._plan_ref = _scaled_friction(ref, self.mu_scale, self.mu_override)
        m = self.meas
        self._pr = ref.project(m.X, m.Y, m.psi, s_hint=self.s_hint, window_m=40.0)
        self.s_hint = self._pr.s
        self.reference_rebuilds += 1

    def _replan(self) -> None:
        t_plan = self.time_s
        m = self.meas
        self._plan_obstacles = self._visible(t_plan)
        self._t_plan = t_plan
        if self._mode is PeriodMode.MRM:  # latched: the planner is no longer asked
            self.decisions.period(t_plan, None)
            self._status_code = self._code("status", "mrm")
            self._mrm_plan(t_plan)
            return
        if self.road is not None:
            rs = self._road_step = self.road.period(
                t_plan, self._pr.s, m.vx, self._pr.e_y, self._plan_obstacles, self.ref
            )
            if rs.reference is not None:
                self.set_reference(rs.reference)
            for st in rs.stops:
                self.road_waits[st.reason] = self.road_waits.get(st.reason, 0) + 1
            if rs.stuck:
                self.end_reason = "stuck"
        tp = time.perf_counter()
        plan = self.planner.plan(
            EgoState(m.X, m.Y, m.psi, m.vx, m.vy, m.r),
            self._plan_ref,
            self._plan_obstacles,
            stops=self._road_step.stops,
        )
        dt_plan = time.perf_counter() - tp
        self._dt_plan = dt_plan
        self.timings.planner_s += dt_plan
        self.planner_ms.append(dt_plan * 1e3)
        self.statuses[plan.status] = self.statuses.get(plan.status, 0) + 1
        self.decisions.period(t_plan, plan.info.get("decision"))
        verdict = self.failures.judge(plan, t_plan, self._plan_obstacles, m, self._pr)
        self._mode = mode = verdict.mode
        self._status_code = self._code(
            "status", plan.status if mode is PeriodMode.PLAN else f"{plan.status}/{mode.name.lower()}"
        )
        self._lh_states = verdict.lane_hold_states
        if mode is PeriodMode.MRM:  # engaged by this period's failure
            self._mrm_plan(t_plan, count=False)  # this period's status is the planner's
            return
        if self._periods % self.keep_plans_every == 0:
            self.plans.append((t_plan, plan.states.copy()))
        self._plan = plan
        cmd = self._cmd
        if mode is not PeriodMode.EBRAKE:  # (else the MRM's command, and with LANE_HOLD its steering, in _tick)
            cmd.ax_mps2 = float(plan.u[0, 1])
            if not math.isfinite(self._speed.v_mps):  # the first plan: v* starts at the plan's (measured) speed
                self._speed.follow(float(plan.states[0, 2]))
            if mode is not PeriodMode.LANE_HOLD:
                cmd.delta_rad = float(plan.u[0, 0])
        # what the ego will follow this period: the plan, or the engine's own command (MRM law, lane hold)
        if mode is PeriodMode.EBRAKE:
            ref_states = self._mrm_states()
        elif mode is PeriodMode.LANE_HOLD and self._lh_states is not None:  # (always set with LANE_HOLD)
            ref_states = self._lh_states
        else:
            ref_states = plan.states
        self._track.p0, self._track.p1 = ref_states[0].tolist(), ref_states[1].tolist()  # [x, y, v, psi]
        w = self._window
        if plan.info.get("engaged", False):
            w.engaged_once, w.returned = True, False
        w.active = w.engaged_once and not w.returned
        self.tracker.update(t_plan, m.X, m.Y, m.psi, w.active)
        self.tracker.add(t_plan, ref_states, w.active)

    # ------------------------------------------------------------------ the engine's own commands
    def _mrm_brake(self) -> float:
        """a_x [m/s^2] of the MRM: the road's braking limit under the ego as the controller believes it, zero
        once at standstill (after a loss of control: the speed over ground, a sliding car's too)."""
        m, mrm = self.meas, self.failures.mrm
        moving = (
            math.hypot(m.vx, m.vy) > MRM_STANDSTILL_MPS
            if mrm is not None and mrm.straight
            else m.vx > MRM_STANDSTILL_MPS
        )
        return -self._mu_ctrl(self.s_hint)[0] * G_MPS2 if moving else 0.0

    def _mrm_states(self) -> np.ndarray:
        """(N+1, 4) the MRM's predicted states: braking at the road's limit along the lane centre, or (after
        a loss of control) along the ego's present heading, in a straight line."""
        N, ts, ref, m = self.planner.horizon, self.ts, self.ref, self.meas
        a = self._mrm_brake()
        v0 = max(m.vx, 0.0)
        tk = ts * np.arange(N + 1)
        t_stop = v0 / -a if a < 0.0 else 0.0
        tc = np.minimum(tk, t_stop)
        vk = np.maximum(v0 + a * tc, 0.0)
        dist = v0 * tc + 0.5 * a * tc * tc
        mrm = self.failures.mrm
        if mrm is not None and mrm.straight:
            c, sn = math.cos(m.psi), math.sin(m.psi)
            states = np.column_stack([m.X + c * dist, m.Y + sn * dist, vk, np.full(N + 1, m.psi)])
        else:
            d = ref.sample(np.minimum(self.s_hint + dist, float(ref.s[-1])))
            states = np.column_stack([d["x"], d["y"], vk, d["psi"]])
        states[0] = (m.X, m.Y, v0, m.psi)
        return states

    def _mrm_plan(self, t_plan: float, count: bool = True) -> None:
        """The MRM's plan of this period (for the CAN status frame, the plots and the tracking KPIs); the
        commands themselves are computed every tick."""
        states = self._mrm_states()
        N, a = states.shape[0] - 1, self._mrm_brake()
        self._track.p0, self._track.p1 = states[0].tolist(), states[1].tolist()
        m = self.meas
        self.tracker.update(t_plan, m.X, m.Y, m.psi, self._window.active)
        self.tracker.add(t_plan, states, self._window.active)
        u = np.column_stack([np.full(N, self._cmd.delta_rad), np.full(N, a)])
        mrm = self.failures.mrm
        info = {
            "engaged": False,
            "mrm": True,  # the hazard lights and the MRM state of the CAN status frame
            "mrm_cause": mrm.cause if mrm is not None else "planner_failures",
            "standstill": mrm is not None and mrm.standstill_t_s is not None,
        }
        self._plan = Plan("mrm", u, states, "brake", s0=self.s_hint, info=info)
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
        d_max = steer_bound(self.meas.vx, self._mu_ctrl(pr.s)[0], p, self.vehicle)
        step = p.max_steer_rate_radps * TV_PERIOD_S
        cmd = self._cmd
        prev = cmd.delta_rad if math.isfinite(cmd.delta_rad) else self.guard.last_steer
        cmd.delta_rad = limit_steer(lane_keeping_steer(kap, pr.e_y, pr.e_psi, L), prev, step, d_max)

    def _mrm_tick(self, t: float) -> float:
        """This tick's MRM command (sets the held steering and a_x commands); returns v_cmd [m/s]. After a
        loss of control, braking in a straight line (failures.straight_line_steer, within the actuator's
        steering bound and rate: the planner's bound is a highway comfort bound, too small to catch a
        skid; after any loss of control the wheel torques come from failures.anti_lock_brake in _tick)."""
        m = self.meas
        vx = m.vx
        mrm = self.failures.mrm
        if mrm is not None and mrm.straight:
            cmd, pp = self._cmd, self.plant_params
            prev = cmd.delta_rad if math.isfinite(cmd.delta_rad) else self.guard.last_steer
            target = straight_line_steer(m, self.vehicle) if math.hypot(m.vx, m.vy) > MRM_STANDSTILL_MPS else 0.0
            cmd.delta_rad = limit_steer(target, prev, pp.max_steer_rate_radps * TV_PERIOD_S, pp.max_steer_rad)
        else:
            self._lane_keep()
        a = self._mrm_brake()
        if a == 0.0 and mrm is not None and mrm.standstill_t_s is None:
            mrm.standstill_t_s = t - TV_PERIOD_S
        self._cmd.ax_mps2 = a
        return self._speed.follow(vx + a * TV_PERIOD_S)  # v* continues from here when the plan takes over

    # ------------------------------------------------------------------ one 10 ms tick
    def _tick(self) -> None:
        plant, ch, plan, v, cmd = self.plant, self.channel, self._plan, self.vehicle, self._cmd
        assert plan is not None  # every period starts with _replan
        tick = self.ticks % self.ticks_per_plan
        t = self.time_s + TV_PERIOD_S
        if self._mode is PeriodMode.MRM or self._mode is PeriodMode.EBRAKE:
            v_cmd = self._mrm_tick(t)
        else:
            v_cmd = self._speed.step(cmd.ax_mps2, self._meas_c.vx, TV_PERIOD_S)
            if self._mode is PeriodMode.LANE_HOLD:  # the plan's speed, no lateral move into what it would hit
                self._lane_keep()
        mu = self._mu(self.s_hint)  # friction under the ego (last tick's s)
        t0 = time.perf_counter()
        mu_c = mu if self.mu_scale == 1.0 else self._mu_ctrl(self.s_hint)
        tv_cmd = self.tv.step(cmd.delta_rad, v_cmd, cmd.ax_mps2, self._meas_c, mu_c, self._applied)
        tq_cmd, mz = tv_cmd.torques_nm, tv_cmd.mz_nm
        mrm = self.failures.mrm
        if mrm is not None and mrm.cause != "planner_failures" and self._mode is PeriodMode.MRM:
            sb = anti_lock_brake(self._meas_c, mu_c, self.vehicle)  # the loss-of-control MRM's brakes
            tq_cmd, mz = sb.torques_nm, sb.mz_nm
        steer, torques = self.guard(cmd.delta_rad, tq_cmd)
        t1 = time.perf_counter()
        if ch is not None:  # over CAN to the target ECU: the plant gets what the ECU accepted
            steer, torques = ch.tick(t - TV_PERIOD_S, tick, steer, torques, plan, self._dt_plan)
        if self._on_plant_input is not None:
            self._on_plant_input(steer, torques)
        plant.advance(TV_PERIOD_S, steer, torques, mu)
        self._applied = (torques[0], torques[1], torques[2], torques[3])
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
        tr = self._track
        p0, p1 = tr.p0, tr.p1
        xp, yp = p0[0] + f * (p1[0] - p0[0]), p0[1] + f * (p1[1] - p0[1])
        psip = p0[3] + f * (p1[3] - p0[3])
        ey_plan = abs(-math.sin(psip) * (meas.X - xp) + math.cos(psip) * (meas.Y - yp))
        epsi_plan = abs(wrap_angle(meas.psi - psip))
        if not ey_plan <= tr.ey_max:  # NaN stays visible
            tr.ey_max = ey_plan
        if not epsi_plan <= tr.epsi_max:
            tr.epsi_max = epsi_plan
        pr = self.ref.project(meas.X, meas.Y, meas.psi, s_hint=self.s_hint, window_m=PROJECT_WINDOW_M)
        self.s_hint = pr.s
        self._pr = pr
        for loc in self.monitor.tick(t, meas, pr, mu_c[0]):  # the friction the controller believes
            self._lose_control(t, loc)
        w = self._window
        if w.active and not plan.info.get("engaged", False) and abs(pr.e_y) < RETURNED_EY_M:
            w.returned = True
            w.active = False
        g = min(gaps.values()) if gaps else math.inf
        if g <= 0.0 and self.impact is None:  # the first footprint overlap: the impact speed
            oid = min(gaps, key=gaps.__getitem__)
            ob = next(o for o in self._plan_obstacles if o.id == oid)
            ox, oy = ob.at(dt_ob)
            ahead = (ox - meas.X) * math.cos(meas.psi) + (oy - meas.Y) * math.sin(meas.psi) > 0.0
            self.impact = Impact(t, meas.vx * 3.6, oid, ahead, pr.e_y)
        # the side slip's peak while the car moves: at standstill beta = atan(v_y / v_x) is the angle of
        # millimetres per second (+-0.2 rad after a stop); a non-finite beta still reaches the KPI
        beta = meas.beta if abs(meas.vx) >= LOC_MIN_SPEED_MPS or not math.isfinite(meas.beta) else 0.0
        self.kpi.update(t, steer, cmd.ax_mps2, mz, pr.e_y, pr.e_psi, beta, gaps, w.active)
        self.ticks += 1
        if self.ticks % self.trace_every == 0:
            self._trace.append(
                (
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
                    mz,
                    *torques,
                    g if math.isfinite(g) else np.nan,
                    cmd.delta_rad,
                    cmd.ax_mps2,
                    v_cmd,
                    pr.s,
                    self._road_step.lane_change,
                    self._stop_m(pr.s),
                    self._code("lane", self.road.lane_at(pr.s) if self.road is not None else ""),
                    self._status_code,
                    *self.decisions.codes,
                )
            )
        self.timings.tv_s += t1 - t0
        self.timings.plant_s += t2 - t1
        self.timings.kpi_s += time.perf_counter() - t2

    def _lose_control(self, t: float, ev: LocEvent) -> None:
        """A detection of the monitor: the MRM from the next tick on (or its straight-line form)."""
        self.failures.loss_of_control(t, ev.kind, ev.reason())
        self._mode = PeriodMode.MRM

    def _code(self, table: str, text: str) -> int:
        """The index of text in labels[table] (added on first use)."""
        codes = self._codes[table]
        c = codes.get(text)
        if c is None:
            c = codes[text] = len(self.labels[table])
            self.labels[table].append(text)
        return c

    def _stop_m(self, s_cg: float) -> float:
        """Distance [m] from the ego's front to the nearest stop line of this period (NaN: none)."""
        stops = self._road_step.stops
        if not stops:
            return math.nan
        return min(st.s_m for st in stops) - s_cg - self.vehicle.cg_to_front_bumper_m

    def _check_end(self) -> None:
        m = self.meas
        if self.end_reason is not None:
            return
        if self.s_hint >= self.ref.length - 2.0:
            self.end_reason = "route_end"
        elif not all(math.isfinite(x) for x in (m.X, m.Y, m.vx)):
            self.end_reason = "plant_nonfinite"

    # ------------------------------------------------------------------ results
    def trace(self) -> np.ndarray:
        return self._trace.array()

    def result(
        self,
        end_reason: str = "duration",
        world_collisions: int = 0,
        extra_timings: dict[str, float] | None = None,
        world_events: dict | None = None,
        world_collision_ids: list[str] | None = None,
        world_sublane: bool | None = None,
    ) -> LoopResult:
        """The run's LoopResult (summary as `ecas run` writes it). end_reason: the world's, unless the
        ego's own run ended first. world_collision_ids: the other vehicle of each collision with the ego
        the world reported (SUMO's per-lane check; world_sublane: with its sublane model or not, None: not
        known), compared with the footprint check (summary collision_check_note)."""
        from .loop import LoopResult

        planner, tv, ch = self.planner, self.tv, self.channel
        timings = self.timings.as_dict()
        for name, val in (extra_timings or {}).items():
            timings[name] = timings.get(name, 0.0) + val
        end_reason = self.end_reason or end_reason
        wall = time.perf_counter() - self.wall0
        trace = self.trace()
        sim_time = self.ticks * TV_PERIOD_S
        k = self.kpi.summary()
        loc = self.monitor.summary()
        gaps = k.get("min_gap_by_obstacle", {})
        unseen = {o: gaps.get(o) for o in (world_collision_ids or ()) if not (gaps.get(o, math.inf) <= 0.0)}
        pm = np.asarray(self.planner_ms) if self.planner_ms else np.zeros(1)
        counters = getattr(planner, "counters", {})
        can = rt = None
        if ch is not None:
            can, rt = ch.finish(float(sim_time))
            timings["can_s"] = ch.total_cost_s
            timings["realtime_wait_s"] = ch.wait_s
            timings["plant_s"] -= timings["can_s"] + timings["realtime_wait_s"]
        fm, mrm, imp = self.failures, self.failures.mrm, self.impact
        summary = RunSummary(
            completed=end_reason in ("duration", "route_end"),
            end_reason=end_reason,
            collision=bool(k["collision"]),
            world_collisions=world_collisions,
            world_collisions_unseen=len(unseen),
            collision_check_note=collision_check_note(unseen, world_sublane),
            min_gap_m=k["min_gap_m"],
            min_gap_by_obstacle=k.get("min_gap_by_obstacle", {}),
            road_departure=loc["loss_of_control_counts"]["road_departure"] > 0,
            max_abs_ey_m=k["max_abs_ey_m"],
            max_abs_epsi_rad=k["max_abs_epsi_rad"],
            max_abs_beta_rad=k["max_abs_beta_rad"],
            max_abs_plan_ey_m=self._track.ey_max,
            max_abs_plan_epsi_rad=self._track.epsi_max,
            max_abs_track_ey_m=self.tracker.ey_max,
            max_abs_track_epsi_rad=self.tracker.epsi_max,
            max_abs_ey_after_m=k["max_abs_ey_after_m"],
            max_abs_epsi_after_rad=k["max_abs_epsi_after_rad"],
            manoeuvre_window_s=[k["t_in_s"], k["t_fin_s"]],
            iaca_delta_rad=k["iaca_delta_rad"],
            iaca_delta_sw_rad=k["iaca_delta_sw_rad"],
            iaca_ax_mps2=k["iaca_ax_mps2"],
            iaca_mz_nm=k["iaca_mz_nm"],
            planner=getattr(planner, "name", "?"),
            solver=getattr(planner, "solver", "?"),
            torque_vectoring=bool(tv.tv.enabled) if hasattr(tv, "tv") else None,
            sim_time_s=float(sim_time),
            wall_time_s=wall,
            realtime_factor=float(sim_time / wall) if wall > 0 else None,
            planner_ms={"median": float(np.median(pm)), "p99": float(np.percentile(pm, 99)), "max": float(pm.max())},
            planner_status=self.statuses,
            qp_failures=int(counters.get("qp_failures", 0)),
            qp_backup_solves=int(counters.get("qp_backup_solves", 0)),
            qp_backup_rescues=int(counters.get("qp_backup_rescues", 0)),
            fallbacks=int(counters.get("fallback_shifted", 0) + counters.get("fallback_brake", 0)),
            fallback_brake=int(counters.get("fallback_brake", 0)),
            commands_nonfinite=self.guard.nonfinite,
            commands_clipped=self.guard.clipped,
            planner_failures=int(sum(fm.counts.values())),
            planner_failures_by_kind=dict(fm.counts),
            max_consecutive_planner_failures=fm.max_streak,
            planner_failure_log=fm.log,
            emergency_braking_periods=fm.ebrake_periods,
            lane_hold_periods=fm.lane_hold_periods,
            mrm=mrm is not None,
            mrm_reason=mrm.reason if mrm else None,
            mrm_cause=mrm.cause if mrm else None,
            mrm_t_s=mrm.t_s if mrm else None,
            mrm_standstill_t_s=mrm.standstill_t_s if mrm else None,
            mrm_after_failures=fm.mrm_after,
            impact_speed_kmh=imp.speed_kmh if imp else None,
            impact_t_s=imp.t_s if imp else None,
            impact_obstacle=imp.obstacle if imp else None,
            impact_obstacle_ahead=imp.ahead if imp else None,
            impact_ey_m=imp.ey_m if imp else None,
            decisions=self.decisions.summary(),
            **loc,
            timing_s=timings,
            road_waits=dict(self.road_waits),
            lane_changes_planned=len(self.road.road.geometry.changes) if self.road is not None else 0,
            reference_rebuilds=self.reference_rebuilds,
            world_events=world_events,
            can=can,
            realtime=rt,
        )
        labels = {name: tuple(texts) for name, texts in self.labels.items()}
        return LoopResult(summary.to_dict(), trace, self.paths, self.plans, labels)


def _scaled_friction(ref: Reference, scale: float, override: float | None) -> Reference:
    """A copy of `ref` whose friction is `scale` times the road's (the override's when given)."""
    mu = np.full_like(ref.friction, override) if override is not None else ref.friction
    return Reference(
        ref.s, ref.x, ref.y, ref.psi, ref.kappa, ref.left_width, ref.right_width, mu * scale, speed_cap=ref.speed_cap
    )
