"""Nominal MPC (paper section "Trajectory Planning: Nominal MPC", labels cost:Nom, prob, const:prob).

Each step the QP is set in a road-aligned local frame (module frame): the reference, the virtual
straight road and the obstacles are transformed into it and the plan is transformed back. The
prediction model (module prediction) is the paper's LTI kinematic model at the current speed unless
MPCParams' model options say otherwise.

A step is `_front_end` (shared by the three planners: frame, reference, input bounds, road rows, the
obstacle rows of module obstacle_rows) -> `_qp_args` -> `_customise` (hook: the offset-free and robust
planners change the model, add affine terms, targets, state rows, tightening) -> the QP from `_warm_start`,
or with an obstacle in the ego's way one QP per candidate manoeuvre and the choice among them (module
candidates; `_row_tightening` is the hook that tightens a candidate's own rows as `_customise` did the
others) -> `_finish` (hook: the robust planner's ancillary feedback) -> Plan. Without a usable solution the
step falls back (module fallback). The hooks of the nominal planner leave everything as it was.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from typing import Any, cast

import numpy as np

from ..angles import wrap_angle
from ..constraints import ego_extent, heading_rows, road_rows
from ..errors import ConfigError
from ..lane_keeping import lane_keeping_steer, limit_steer
from ..params import LeadVehicleParams, MPCParams, PlantParams, TyreParams, VehicleParams
from ..reference import Projection, Reference
from ..types import EgoState, Obstacle, StopLine
from .base import Plan
from .candidates import ROUGH_OSQP, Decider
from .fallback import brake_plan, shifted_plan
from .frame import Frame, Horizon, Step
from .input_bounds import bound_rows, input_bounds, steer_bound, steer_rate_bound
from .obstacle_rows import ObstacleRows
from .prediction import PredictionModel, resolve_model
from .qp import TrackingQP
from .road_targets import speed_targets, stop_rows
from .solvers import SOLVERS

STANDSTILL_STEER_MPS = 0.3  # m/s, steps guessed slower than this hold the lane-keeping steering angle
# OSQP's iteration cap when a backup solver stands behind it: past it, on the hard steps (an obstacle slack
# active), the interior-point backup is cheaper than more ADMM iterations (docs/design-notes.md)
OSQP_MAX_ITER_WITH_BACKUP = 250
HEADING_ROW_SCALE_M_PER_RAD = 10.0  # m/rad: the heading rows' slack is the road slack, 10 m per rad


class NominalMPC:
    """The nominal planner; `OffsetFreeMPC` and `RobustMPC` build on its front end."""

    name = "nominal"
    # rows per step of TrackingQP's state block: the nominal planner's |e_psi| <= max_planning_heading_rad
    # (constraints.heading_rows); the offset-free and robust planners' e_y / e_psi bounds in their place
    STATE_ROWS = 2
    # MPCParams.ltv_heading, slip_model and steer_delay_s are available (the others build on the kinematic LTI model)
    MODEL_OPTIONS = True

    def __init__(
        self,
        solver: str = "osqp",
        vehicle: VehicleParams | None = None,
        mpc: MPCParams | None = None,
        lead: LeadVehicleParams | None = None,
        v_ref_mps: float | None = None,
        solver_settings: dict[str, Any] | None = None,
        backup_solver: str | None = "auto",
        tyre: TyreParams | None = None,
        plant: PlantParams | None = None,
    ):
        """backup_solver: the solver asked when `solver` does not return "solved" ("auto": PIQP behind OSQP,
        none behind PIQP; None: none); its calls and rescues are counted (qp_backup_solves, _rescues).
        tyre: the plant's tyres, whose axle cornering stiffnesses the single-track prediction models use;
        plant: the plant's actuators, whose steering lag is the prediction's default steering delay."""
        self.vehicle = vehicle or VehicleParams()
        self.tyre = tyre or TyreParams()
        self.p = resolve_model(mpc or MPCParams(), self.MODEL_OPTIONS, plant)  # "auto" and -1 resolved
        self.lead = lead or LeadVehicleParams()
        self.solver = solver
        self.horizon = self.p.horizon
        self.rows_per_step = 2 + self.p.max_obstacles
        if not self.MODEL_OPTIONS:
            for key, plain in (("ltv_heading", False), ("slip_model", "kinematic"), ("steer_delay_s", 0.0)):
                if getattr(self.p, key) != plain:
                    raise ConfigError(
                        f"mpc.{key}: {getattr(self.p, key)!r} needs the nominal planner (the "
                        f"{self.name} planner's sets and observer are built on the kinematic LTI model)"
                    )
        if backup_solver == "auto":
            backup_solver = "piqp" if solver == "osqp" else None
        if backup_solver is not None and backup_solver not in SOLVERS:
            raise ConfigError(f"backup_solver: unknown solver {backup_solver!r}; allowed: {', '.join(SOLVERS)}")
        settings = dict(solver_settings or {})
        if backup_solver is not None and solver == "osqp":
            settings.setdefault("max_iter", OSQP_MAX_ITER_WITH_BACKUP)
        self._dynamic = self.p.slip_model == "dynamic"
        # the heading-LTV prediction on the steps that turn or change speed much (MPCParams.ltv_turn_rad);
        # the offset-free and robust planners' observer and sets are built on the LTI model: not for them
        self._ltv_auto = self.MODEL_OPTIONS and self.p.ltv_turn_rad > 0.0 and not self.p.ltv_heading
        self._qp_setup = (backup_solver, settings)
        self.qp = self._new_qp()
        self.decider = Decider(self._new_qp, self.qp, self._new_rough_qp if solver == "osqp" else None)
        self.v_ref_fixed = v_ref_mps
        self.prediction = PredictionModel(self.p, self.vehicle, self.horizon, self.tyre)
        self.obstacle_rows = ObstacleRows(self.p, self.lead, self.vehicle, self.horizon, self._heading_bound())
        self.reset()
        v = self.vehicle
        self._front = v.cg_to_front_bumper_m
        self._rear = v.length_m - self._front
        self._half_w = 0.5 * v.width_m
        self._weights = np.ones(self.horizon)
        self._qw = dict(
            q_ey=self.p.q_ey,
            q_x=self.p.q_x,
            q_v=self.p.q_v,
            q_epsi=self.p.q_epsi,
            r_delta=self.p.r_delta,
            r_ax=self.p.r_ax,
            r_ddelta=self.p.r_ddelta,
            r_dax=self.p.r_dax,
            slack_weight=self.p.slack_weight,
        )

    def _new_qp(self) -> TrackingQP:
        """A TrackingQP of this planner's pattern (the single QP, and one per candidate manoeuvre)."""
        backup_solver, settings = self._qp_setup
        return TrackingQP(
            self.horizon,
            self.rows_per_step,
            self.solver,
            state_rows=self.STATE_ROWS,
            backup=backup_solver,
            ltv=self.p.ltv_heading or self._dynamic or self._ltv_auto,
            steer_delay=self.p.steer_delay_s > 0.0,
            nx=6 if self._dynamic else 4,
            **settings,
        )

    def _new_rough_qp(self) -> TrackingQP:
        """A TrackingQP of this planner's pattern on OSQP at candidates.ROUGH_OSQP, without a backup (the
        candidates ranked against the previous step's choice)."""
        return TrackingQP(
            self.horizon,
            self.rows_per_step,
            "osqp",
            state_rows=self.STATE_ROWS,
            backup=None,
            ltv=self.p.ltv_heading or self._dynamic or self._ltv_auto,
            steer_delay=self.p.steer_delay_s > 0.0,
            nx=6 if self._dynamic else 4,
            **ROUGH_OSQP,
        )

    def reset(self) -> None:
        self.decider.reset()
        self._prev: Plan | None = None
        self._prev_age = 0
        self._u_applied = np.zeros(2)
        self.obstacle_rows.reset()
        self._stops: tuple[StopLine, ...] = ()
        self._s_hint: float | None = None
        self._xi_extra: np.ndarray | None = None  # the dynamic model's v_y, r over the last plan (warm start)
        self.v_ref = self.v_ref_fixed
        self.stop_row0 = self.rows_per_step  # the first QP row of this step's stop lines (set by _front_end)
        # a speed target per predicted step 1..N [m/s] in place of v_ref (set by a driver model each step, e.g.
        # ecas.tools.manoeuvres' speed profile along the course); None: v_ref at every step
        self.v_ref_steps: np.ndarray | None = None
        self.counters = {
            "steps": 0,
            "qp_failures": 0,
            "fallback_shifted": 0,
            "fallback_brake": 0,
            "qp_backup_solves": 0,
            "qp_backup_rescues": 0,
            "qp_solves": 0,  # QPs solved (one per candidate manoeuvre)
        }

    # ------------------------------------------------------------------ public
    def plan(self, ego: EgoState, ref: Reference, obstacles: list[Obstacle], stops: Sequence[StopLine] = ()) -> Plan:
        """One planner step. Never raises: failures come back as a Plan with a fallback. stops: lines
        the ego's front must not pass (module road_targets)."""
        t0 = time.perf_counter()
        self.counters["steps"] += 1
        self._stops = tuple(stops)
        try:
            if not ego.finite or (self._dynamic and not (math.isfinite(ego.vy) and math.isfinite(ego.r))):
                plan = self._fallback(ego, ref, "bad_state")
            else:
                plan = self._plan(ego, ref, list(obstacles))
        except Exception as exc:  # the control loop must survive anything a step can throw
            plan = self._fallback(ego, ref, f"error: {type(exc).__name__}: {exc}")
        plan.solve_time_s = time.perf_counter() - t0
        return plan

    # ------------------------------------------------------------------ a step
    def _fresh(self) -> Plan | None:
        """The previous plan when it was solved at the previous step (its shift is this step's guess)."""
        return self._prev if self._prev is not None and self._prev_age == 0 else None

    def _front_end(self, ego: EgoState, ref: Reference, obstacles: list[Obstacle]) -> Step:
        """Everything of a step before the QP, shared by the three planners: the local frame, the
        reference over the horizon, the input bounds, the road and obstacle half-planes."""
        p, N, ts = self.p, self.horizon, self.p.ts_s
        fresh = self._fresh()
        proj = ref.project(ego.x, ego.y, ego.psi, s_hint=self._s_hint)
        s0 = proj.s
        # the reference at the N+1 predicted arc lengths (Reference.sample_horizon); the first is s0, the
        # frame's origin
        tab, s_pred = ref.sample_rows(ref.horizon_arcs(s0, self.prediction.speeds(fresh, ego), ts))
        rs = {"s": s_pred, **{name: tab[:, k] for k, name in enumerate(Reference._COLUMNS)}}
        frame = Frame(float(tab[0, 0]), float(tab[0, 1]), float(tab[0, 2]))
        lx, ly = frame.to_local(ego.x, ego.y)
        xi0 = np.array(
            [float(lx), float(ly), ego.vx, float(wrap_angle(ego.psi - frame.th))]
            + ([ego.vy, ego.r] if self._dynamic else [])
        )
        if self.v_ref is None:
            self.v_ref = max(ego.vx, 0.0)  # paper: v_xref is the initial speed
        pred = self.prediction.states(fresh, frame, xi0)
        rx, ry = frame.to_local(rs["x"], rs["y"])
        rpsi = rs["psi"] - frame.th
        mu = float(rs["friction"].min())
        d_max, a_min, a_max = input_bounds(ego.vx, mu, p, self.vehicle)

        H = self.rows_per_step
        hp = np.zeros((N, H, 3))
        active = np.zeros((N, H), dtype=bool)
        epsi_pred = pred[:, 3] - rpsi
        th = np.minimum(np.abs(epsi_pred[1:]), p.max_planning_heading_rad)
        _, across = ego_extent(self._front, self._rear, self._half_w, th)
        left, right = road_rows(
            rx[1:], ry[1:], rpsi[1:], rs["left_width"][1:], rs["right_width"][1:], across, p.road_margin_m
        )
        hp[:, 0, 0], hp[:, 0, 1], hp[:, 0, 2] = left
        hp[:, 1, 0], hp[:, 1, 1], hp[:, 1, 2] = right
        active[:, :2] = True
        hz = Horizon(frame, s0, xi0, pred, s_pred, rx, ry, rpsi)
        s_stop = min((st.s_m for st in self._stops), default=math.inf)
        n_obs, engaged = self.obstacle_rows.fill(hz, ref, proj.e_y, obstacles, hp, active, s_stop=s_stop)
        self.stop_row0 = H  # the first row of a stop line (road_targets.stop_rows), H: none
        if self._stops:
            horizon_m = float(s_pred[-1] - s0)
            self.stop_row0 = stop_rows(
                self._stops, ref, frame, s0, horizon_m, self._front, hp, active, n_obs, (float(lx), float(ly))
            )
        return Step(
            ego=ego,
            proj=proj,
            s0=s0,
            frame=frame,
            xi0=xi0,
            pred=pred,
            rs=rs,
            rx=rx,
            ry=ry,
            rpsi=rpsi,
            mu=mu,
            d_max=d_max,
            a_min=a_min,
            a_max=a_max,
            hp=hp,
            active=active,
            n_obs=n_obs,
            engaged=engaged,
            v_nom=max(ego.vx, p.v_min_model_mps),
        )

    def _qp_args(self, st: Step) -> dict[str, Any]:
        """The TrackingQP.update arguments of the nominal planner (the others add hooks to them)."""
        p, N, ts = self.p, self.horizon, self.p.ts_s
        v_nom = st.v_nom
        turning = self._ltv_auto and self.prediction.turning(st)
        Ad, Bd, b1, affine = self.prediction.matrices(st, self._fresh(), per_step=self._ltv_auto, heading=turning)
        refm = np.empty((N, 4))
        v_want = cast(float, self.v_ref) if self.v_ref_steps is None else self.v_ref_steps  # set by _front_end
        v_steps = speed_targets(v_want, st.rs["s"][1:], st.rs["speed_cap"][1:], self._stops, self._front)
        refm[:, 0], refm[:, 1], refm[:, 2], refm[:, 3] = st.rx[1:], st.ry[1:], v_steps, st.rpsi[1:]
        u_lo = bound_rows(N, -st.d_max, st.a_min)
        u_hi = bound_rows(N, st.d_max, st.a_max)
        if p.ltv_heading:  # the steering bound of each step at its guessed speed (braking: the bound opens)
            d_k = np.array([steer_bound(float(vk), st.mu, p, self.vehicle) for vk in st.pred[:N, 2]])
            d_k[0] = st.d_max
            u_lo[:, 0], u_hi[:, 0] = -d_k, d_k
        u_prev = self._u_applied.copy()
        u_prev[0] = min(max(float(u_prev[0]), -st.d_max), st.d_max)  # np.clip on a scalar
        rate_step = steer_rate_bound(st.ego.vx, p) * ts  # rad per step
        held = st.pred[:N, 2] < STANDSTILL_STEER_MPS
        if held.any():
            # (near) standstill: steering has no lateral authority, and the linearised model's floor speed
            # (v_min_model_mps) would grant it some; the wheels turn to the lane-keeping angle instead, so
            # the car starts off along its lane, and the plan steers from the first step that moves
            kappa = float(st.rs["kappa"][0])
            d_hold = limit_steer(
                lane_keeping_steer(kappa, st.proj.e_y, st.proj.e_psi, self.vehicle.wheelbase_m),
                float(u_prev[0]),
                rate_step,
                st.d_max,
            )
            u_lo[held, 0] = u_hi[held, 0] = d_hold
        v_max = max(float(np.max(v_steps)), st.ego.vx) + 5.0
        qa: dict[str, Any] = dict(
            Ad=Ad,
            Bd=Bd,
            xi0=st.xi0,
            ref=refm,
            psi_ref=st.rpsi[1:],
            weights=self._weights,
            hp=st.hp,
            hp_active=st.active,
            u_lo=u_lo,
            u_hi=u_hi,
            rate_max=rate_step,
            u_prev=u_prev,
            v_max=v_max,
            q_w=self._qw,
            terminal=self.prediction.terminal(v_nom),
        )
        if self.STATE_ROWS == 2:  # the footprint inflation's heading bound (ego_extent), soft on the road slack
            qa["state_rows"] = heading_rows(st.rpsi[1:], p.max_planning_heading_rad, HEADING_ROW_SCALE_M_PER_RAD)
            # held while the guessed heading turns away from the road by half the bound (inactive rows on a
            # plain lane keep the QP as it was: OSQP's accuracy on inactive rows of this scale)
            turns = np.max(np.abs(st.pred[:, 3] - st.rpsi)) > 0.5 * p.max_planning_heading_rad
            qa["state_active"] = np.full((N, 2), bool(turns))
        if b1 is not None:  # the delayed steering's column (steer_delay_s > 0)
            qa["b1"] = b1
        if affine is not None:  # the turned heading's offsets
            qa["affine"] = affine
        return qa

    def _customise(self, st: Step, qa: dict[str, Any]) -> None:
        """Hook: change the QP arguments of this step (model, affine terms, targets, extra rows,
        tightening). The nominal planner changes nothing."""

    def _heading_bound(self) -> float:
        """Hook: the largest heading relative to the road [rad] this planner's plans keep (its heading rows):
        the nominal's max_planning_heading_rad (constraints.heading_rows)."""
        return self.p.max_planning_heading_rad

    def _row_tightening(self, ax: np.ndarray, ay: np.ndarray) -> np.ndarray | float:
        """Hook: how much `_customise` tightened half-planes ax x + ay y <= b of this step (b is lowered by
        it), for the rows a candidate manoeuvre builds afterwards. The nominal planner: none."""
        return 0.0

    def _finish(self, st: Step, qa: dict[str, Any], u: np.ndarray, xi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Hook: the applied inputs and the predicted states (local frame, steps 1..N) from the QP's
        solution. Nominal: the solution itself, clipped to the input bounds."""
        return np.clip(u, qa["u_lo"], qa["u_hi"]), xi  # solver tolerance (1e-4) may overshoot a bound by a hair

    def _warm_start(self, st: Step) -> np.ndarray | None:
        """The QP's starting point: the previous plan shifted by one step (inputs and predicted states),
        zero slacks; None without a fresh previous plan."""
        N = self.horizon
        fresh = self._fresh()
        if fresh is not None:
            u_w = np.empty((N, 2))
            u_w[:-1] = fresh.u[1:]
            u_w[-1] = fresh.u[-1]
            xi_w = st.pred[1:]
            if self._dynamic:
                extra = np.zeros((N, 2))
                if self._xi_extra is not None:
                    extra[:-1], extra[-1] = self._xi_extra[1:], self._xi_extra[-1]
                xi_w = np.hstack([xi_w, extra])
            return self.qp.pack(u_w, xi_w, 0.0)
        return None

    def _plan_info(self, st: Step) -> dict[str, Any]:
        """Hook: planner-specific entries of Plan.info."""
        return {}

    def _plan(self, ego: EgoState, ref: Reference, obstacles: list[Obstacle]) -> Plan:
        st = self._front_end(ego, ref, obstacles)
        qa = self._qp_args(st)
        self._customise(st, qa)
        ch = self.decider.solve(self, st, qa)  # one QP, or the candidate manoeuvres and the choice
        qa, res = ch.qa, ch.res
        if res.status != "solved" or res.x is None:
            self.counters["qp_failures"] += 1
            return self._fallback(ego, ref, res.status, proj=st.proj)
        u, xi, slack = ch.qp.unpack(res.x)
        if not np.isfinite(res.x[: self.qp.n_ux]).all():  # u and xi
            self.counters["qp_failures"] += 1
            return self._fallback(ego, ref, "nonfinite_solution", proj=st.proj)
        u, xi = self._finish(st, qa, u, xi)
        if self._dynamic:
            self._xi_extra = xi[:, 4:6].copy()
        frame, hp, active = st.frame, qa["hp"], qa["hp_active"]
        gx, gy = frame.to_global(xi[:, 0], xi[:, 1])
        states = np.empty((self.horizon + 1, 4))
        states[0] = (ego.x, ego.y, ego.vx, ego.psi)
        states[1:, 0], states[1:, 1], states[1:, 2], states[1:, 3] = gx, gy, xi[:, 2], xi[:, 3] + frame.th
        cons = frame.halfplanes_to_global(hp[0], active[0])
        plan = Plan(
            status="solved",
            u=u,
            states=states,
            fallback=None,
            solve_time_s=0.0,
            iterations=res.iterations,
            slack_max_m=float(max(slack.max(), 0.0)),
            s0=st.s0,
            e_y=st.proj.e_y,
            e_psi=st.proj.e_psi,
            constraints=cons,
            active_obstacles=st.n_obs,
            info={
                "mu": st.mu,
                "delta_max": st.d_max,
                "a_min": st.a_min,
                "v_ref": self.v_ref,
                "engaged": st.engaged,
                **({"decision": ch.info} if ch.info is not None else {}),
                **self._plan_info(st),
            },
        )
        self._accept(plan)
        return plan

    def _accept(self, plan: Plan) -> None:
        self._prev = plan
        self._prev_age = 0
        self._u_applied = plan.u[0].copy()
        self._s_hint = plan.s0

    # ------------------------------------------------------------------ fallbacks
    def _fallback(self, ego: EgoState, ref: Reference, status: str, proj: Projection | None = None) -> Plan:
        """The shifted previous plan while it is still valid (fallback.shifted_plan), else braking in lane
        (fallback.brake_plan); counted, and the planner's state follows the plan returned."""
        prev = self._prev
        if prev is not None:
            plan = shifted_plan(prev, self._prev_age, ego, status, self.horizon)
            if plan is not None:
                self._prev_age = plan.info["age"]
                self._u_applied = plan.u[0].copy()
                self.counters["fallback_shifted"] += 1
                return plan
        self.counters["fallback_brake"] += 1
        delta_prev = float(self._u_applied[0]) if np.all(np.isfinite(self._u_applied)) else 0.0
        plan = brake_plan(
            ego,
            ref,
            status,
            prev=prev,
            s_hint=self._s_hint,
            delta_prev=delta_prev,
            e_y=proj.e_y if proj is not None else 0.0,
            mpc=self.p,
            vehicle=self.vehicle,
            horizon=self.horizon,
        )
        self._prev = None
        self._prev_age = 0
        self._u_applied = plan.u[0].copy()
        return plan
