"""Nominal MPC (paper section "Trajectory Planning: Nominal MPC", labels cost:Nom, prob, const:prob).

Each step the QP is set in a road-aligned local frame: origin at the ego's projection on the
reference, x along psi_ref there (ARCHITECTURE "Modelling notes": the paper's LTI model assumes
small headings, which holds in this frame on any curve). The reference, the virtual straight
road and the obstacles are transformed into it and the plan is transformed back.

The LTI model (label eq:Linear_MPC) is linearised at the current speed (clamped below by
MPCParams.v_min_model_mps) and discretised exactly (label Dis:model). The planned input u_0 is
meant to be held for one planner period ts (zero-order hold, as the model assumes).

A step is `_front_end` (shared by the three planners: frame, reference, input bounds, road and
collision half-planes) -> `_qp_args` -> `_customise` (hook: the offset-free and robust planners
change the model, add affine terms, targets, state rows, tightening) -> QP from `_warm_start` ->
`_finish` (hook: the robust planner's ancillary feedback) -> Plan. The hooks of the nominal planner
leave everything as it was (checked bit for bit against the pre-hook code on the benchmark scene).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from ..angles import wrap_angle
from ..constraints import (
    HalfPlane,
    SideDecision,
    _extent,
    choose_side,
    closing_from_behind,
    collision_rows,
    ego_extent,
    safety_radius,
)
from ..errors import ConfigError
from ..lane_keeping import lane_keeping_steer, limit_steer
from ..models import (
    dynamic_ltv_matrices,
    heading_ltv_matrices,
    lti_discrete,
    lti_discrete_delayed,
    steady_state_gains,
    terminal_lqr_weights,
)
from ..params import G_MPS2, LeadVehicleParams, MPCParams, VehicleParams
from ..reference import Reference
from ..types import EgoState, Obstacle
from .base import Plan
from .qp import TrackingQP
from .solvers import SOLVERS


def bound_rows(n: int, a: float, b: float) -> np.ndarray:
    """(n, 2) rows [a, b]: np.tile([a, b], (n, 1)) without the list round trip."""
    out = np.empty((n, 2))
    out[:, 0] = a
    out[:, 1] = b
    return out


# OSQP's iteration cap when a backup solver stands behind it: past ~1000 ADMM iterations (the steps where
# the 1e4 obstacle slack is active; median 120) the interior point (~18 iterations, ~0.6 ms) is cheaper
OSQP_MAX_ITER_WITH_BACKUP = 1000
FOLLOW_BACKOFF_M = 0.5  # m, rule 7: the behind line starts this far ahead of the ego's CG (satisfied now)


class Frame:
    """Road-aligned local frame: origin (ox, oy), x axis at angle th [rad]."""

    def __init__(self, ox: float, oy: float, th: float):
        self.ox, self.oy, self.th = ox, oy, th
        self.c, self.s = math.cos(th), math.sin(th)

    def to_local(self, x, y):
        dx, dy = np.asarray(x) - self.ox, np.asarray(y) - self.oy
        return self.c * dx + self.s * dy, -self.s * dx + self.c * dy

    def to_global(self, x, y):
        x, y = np.asarray(x), np.asarray(y)
        return self.ox + self.c * x - self.s * y, self.oy + self.s * x + self.c * y

    def halfplanes_to_global(self, rows: np.ndarray, active: np.ndarray) -> list[HalfPlane]:
        """The active rows [ax, ay, b] (rows 0, 1: road, the rest: obstacles) as global half-planes:
        a . p_l <= b with p_l = R^T (p - o)  <=>  (R a) . p <= b + (R a) . o."""
        idx = np.flatnonzero(active)
        r = rows[idx]
        gx = self.c * r[:, 0] - self.s * r[:, 1]
        gy = self.s * r[:, 0] + self.c * r[:, 1]
        gb = r[:, 2] + gx * self.ox + gy * self.oy
        return [HalfPlane(gx[i], gy[i], gb[i], "road" if h < 2 else "obstacle") for i, h in enumerate(idx.tolist())]


@dataclass
class Step:
    """One planner step's front-end output (local frame unless said otherwise)."""

    ego: EgoState
    proj: object  # reference.Projection of the ego
    s0: float  # m, the ego's arc length
    frame: Frame
    xi0: np.ndarray  # (4,) [x, y, v_x, psi] of the ego
    pred: np.ndarray  # (N+1, 4) guess of the coming states
    rs: dict  # reference samples at the N+1 predicted arc lengths (fixed frame)
    rx: np.ndarray  # (N+1,) reference points and heading in the local frame
    ry: np.ndarray
    rpsi: np.ndarray
    mu: float  # lowest friction over the horizon
    d_max: float  # rad, steering bound of this step
    a_min: float  # m/s^2
    a_max: float
    hp: np.ndarray  # (N, H, 3) half-planes [ax, ay, b]
    active: np.ndarray  # (N, H) bool
    n_obs: int
    engaged: bool
    v_nom: float  # m/s, linearisation speed


class NominalMPC:
    """The nominal planner; `OffsetFreeMPC` and `RobustMPC` build on its front end."""

    name = "nominal"
    STATE_ROWS = 0  # rows per step of TrackingQP's state block (offset-free and robust: e_y / e_psi bounds)
    # MPCParams.ltv_heading, slip_model and steer_delay_s are available (the others build on the kinematic LTI model)
    MODEL_OPTIONS = True

    def __init__(
        self,
        solver: str = "osqp",
        vehicle: VehicleParams | None = None,
        mpc: MPCParams | None = None,
        lead: LeadVehicleParams | None = None,
        v_ref_mps: float | None = None,
        solver_settings: dict | None = None,
        backup_solver: str | None = "auto",
    ):
        """backup_solver: the solver asked when `solver` does not return "solved" ("auto": PIQP behind OSQP,
        none behind PIQP; None: none); its calls and rescues are counted (qp_backup_solves, _rescues)."""
        self.vehicle = vehicle or VehicleParams()
        self.p = mpc or MPCParams()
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
        self.qp = TrackingQP(
            self.horizon,
            self.rows_per_step,
            solver,
            state_rows=self.STATE_ROWS,
            backup=backup_solver,
            ltv=self.p.ltv_heading or self._dynamic,
            steer_delay=self.p.steer_delay_s > 0.0,
            nx=6 if self._dynamic else 4,
            **settings,
        )
        self.v_ref_fixed = v_ref_mps
        self.reset()
        v = self.vehicle
        self._front = v.cg_to_front_bumper_m
        self._rear = v.length_m - self._front
        self._half_w = 0.5 * v.width_m
        self._weights = np.ones(self.horizon)
        self._tk = self.p.ts_s * np.arange(1, self.horizon + 1)  # s, prediction times of steps 1..N
        self._terminal_cache: dict[float, tuple[float, float, float, float]] = {}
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

    def reset(self) -> None:
        self._prev: Plan | None = None
        self._prev_age = 0
        self._u_applied = np.zeros(2)
        self._sides: dict[str, SideDecision] = {}
        self._follow_m: dict[str, float] = {}  # rule 7: the behind distance of each followed lead [m]
        self._s_hint: float | None = None
        self._xi_extra: np.ndarray | None = None  # the dynamic model's v_y, r over the last plan (warm start)
        self.v_ref = self.v_ref_fixed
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
        }

    # ------------------------------------------------------------------ public
    def plan(self, ego: EgoState, ref: Reference, obstacles: list[Obstacle]) -> Plan:
        """One planner step. Never raises: failures come back as a Plan with a fallback."""
        t0 = time.perf_counter()
        self.counters["steps"] += 1
        try:
            if not ego.finite or (self._dynamic and not (math.isfinite(ego.vy) and math.isfinite(ego.r))):
                plan = self._fallback(ego, ref, "bad_state")
            else:
                plan = self._plan(ego, ref, list(obstacles))
        except Exception as exc:  # the control loop must survive anything a step can throw
            plan = self._fallback(ego, ref, f"error: {type(exc).__name__}: {exc}")
        plan.solve_time_s = time.perf_counter() - t0
        return plan

    # ------------------------------------------------------------------ helpers
    def _input_bounds(self, vx: float, mu: float) -> tuple[float, float, float]:
        """delta_max [rad], a_min, a_max [m/s^2]: the steering bound keeps the steady-state lateral
        acceleration v^2 delta / L below frac * mu * g, the braking bound below 0.9 mu g."""
        p = self.p
        v = max(vx, 1.0)
        d_max = min(p.max_steer_rad, p.max_lat_accel_frac * mu * G_MPS2 * self.vehicle.wheelbase_m / (v * v))
        a_min = max(p.min_ax_mps2, -0.9 * mu * G_MPS2)
        return d_max, a_min, p.max_ax_mps2

    def _terminal(self, v_nom: float) -> tuple[float, float, float, float]:
        """DARE terminal weights (models.terminal_lqr_weights) times p_terminal_scale, cached per
        0.5 m/s of linearisation speed."""
        key = round(v_nom * 2.0) / 2.0
        if key not in self._terminal_cache:
            p = self.p
            w = terminal_lqr_weights(
                max(key, p.v_min_model_mps), p.ts_s, p.q_ey, p.q_epsi, p.q_v, p.r_delta, p.r_ax, self.vehicle
            )
            self._terminal_cache[key] = tuple(p.p_terminal_scale * x for x in w)  # type: ignore[assignment]
        return self._terminal_cache[key]

    def _predicted_speeds(self, ego: EgoState) -> np.ndarray:
        """(N,) speeds of `_predicted`'s states 0..N-1, which do not depend on the frame (so the reference
        over the horizon and the frame's origin can come from one lookup before the frame exists)."""
        N = self.horizon
        if self._prev is not None and self._prev_age == 0:
            v = self._prev.states[1 : N + 1, 2].copy()  # state k of the shifted plan is the previous plan's k + 1
            v[0] = ego.vx  # state 0 is xi0
            return v
        return np.full(N, max(ego.vx, 0.0))

    def _predicted(self, frame: Frame, xi0: np.ndarray) -> np.ndarray:
        """(N+1, 4) guess of the coming states in the local frame: the previous plan shifted by one
        step, or constant speed along the local x axis."""
        N, ts = self.horizon, self.p.ts_s
        if self._prev is not None and self._prev_age == 0:
            st = self._prev.states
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

    def _obstacle_rows(self, frame, ref, s0, ey0, pred, s_pred, rx, ry, rpsi, xi0, obstacles, hp, active, horizon_m):
        """Fill the obstacle rows of hp/active. Returns (obstacles with rows, engaged): engaged while an
        obstacle is being passed or stayed behind of (FCC/RCC or behind mode, not yet R past it):
        the manoeuvre window of the IACA indicators."""
        p = self.p
        vx = float(xi0[2])
        prs = [
            ref.project(
                ob.x, ob.y, ob.psi, s_hint=s0 + (ob.x - frame.ox) * frame.c + (ob.y - frame.oy) * frame.s, window_m=40.0
            )
            for ob in obstacles
        ]
        if not prs:
            return 0, False
        s_all = np.array([pr.s for pr in prs])
        lws = np.interp(s_all, ref.s, ref.left_width).tolist()
        rws = np.interp(s_all, ref.s, ref.right_width).tolist()
        cand = []
        for ob, pr, lw, rw in zip(obstacles, prs, lws, rws, strict=True):
            ds = pr.s - s0
            R = safety_radius(vx, ob.v, p.t_gap_s, ob.length, self.lead.lr_m)
            if not (-R - ob.length - 10.0 <= ds <= horizon_m + R + 10.0):
                continue
            if not (-rw - 3.0 <= pr.e_y <= lw + 3.0):
                continue
            cand.append((abs(ds), ob, pr, R, lw, rw))
        cand.sort(key=lambda c: c[0])
        cand = cand[: p.max_obstacles]
        if not cand:
            return 0, False
        # lateral intervals of the obstacles, for the room check of the passing-side rule (with their speed
        # along the road and length, for rule 6)
        spans = [
            (
                c[2].s,
                c[2].e_y - 0.5 * c[1].width,
                c[2].e_y + 0.5 * c[1].width,
                c[1].id,
                c[1].v * math.cos(c[2].e_psi),
                c[1].length,
            )
            for c in cand
        ]
        t_min = self.horizon * p.ts_s
        th_now = min(abs(float(xi0[3])), p.max_planning_heading_rad)
        _, across0 = ego_extent(self._front, self._rear, self._half_w, th_now)
        engaged = False
        sel = []  # (QP row, obstacle, projection, R, decision) of the obstacles that get a row
        for j, (_, ob, pr, R, lw, rw) in enumerate(cand):
            hc_now = 0.5 * ob.width + across0 + p.lateral_margin_m
            v_t = spans[j][4]
            key = ob.id or f"#{j}"
            prev = self._sides.get(key)
            ds = pr.s - s0
            if ds > 0.0 and abs(ey0 - pr.e_y) < hc_now and v_t >= vx and not (prev is not None and prev.mode == "fcc"):
                # rule 7 (constraints docstring): a lead in the ego's lane that is not slower than the ego
                # (e.g. a faster car cutting in inside R) is followed, not passed: the "behind" line at the
                # distance it had when the rule began (never closer, up to R as it pulls away), so that
                # the plan keeps the gap instead of swerving out of a circle it cannot leave by braking
                dec = SideDecision(1 if ey0 >= pr.e_y else -1, "behind")
                R = min(R, max(self._follow_m.get(key, -math.inf), ds - FOLLOW_BACKOFF_M))
                self._follow_m[key] = R
            else:
                self._follow_m.pop(key, None)
                blocked = [
                    (a, b)
                    for (s_o, a, b, oid, v_o, l_o) in spans
                    if oid != ob.id
                    and (
                        abs(s_o - pr.s) < R
                        or closing_from_behind(
                            s_o,
                            v_o,
                            l_o,
                            s0,
                            vx,
                            self.vehicle.length_m,
                            pr.s,
                            v_t,
                            R,
                            p.behind_headway_s,
                            p.pass_window_max_s,
                            t_min,
                        )
                    )
                ]
                dec = choose_side(
                    ey0,
                    pr.e_y,
                    ob.width,
                    hc_now,
                    lw,
                    -rw,
                    2 * self._half_w,
                    p.lateral_margin_m,
                    blocked,
                    prev,
                    obstacle_behind=pr.s < s0,
                )
            self._sides[key] = dec
            if dec.mode == "follower":
                continue
            if dec.mode != "side" and pr.s - s0 > -R:
                engaged = True
            sel.append((2 + j, ob, pr, R, dec))
        if sel:
            self._obstacle_halfplanes(frame, ref, pred, s_pred, rx, ry, rpsi, sel, hp, active)
        return len(cand), engaged

    def _obstacle_halfplanes(self, frame, ref, pred, s_pred, rx, ry, rpsi, sel, hp, active) -> None:
        """The half-planes of the obstacles in `sel` over the horizon, all obstacles at once: (J, N) arrays,
        row j for obstacle j, column k for step k + 1 (elementwise the same arithmetic as one obstacle at a
        time). The obstacle moves along its lane (constant speed along the reference); every line below is
        built in road coordinates so that it bends with the curve."""
        p, N = self.p, self.horizon
        J = len(sel)
        # per obstacle: e_y, e_psi, R, side, s, speed along the road, half length, half width, each repeated
        # over the horizon as a (J, N) array (same-shape operands: numpy's fast path, no broadcasting)
        sc = np.array(
            [
                (pr.e_y, pr.e_psi, R, dec.side, pr.s, ob.v * math.cos(pr.e_psi), 0.5 * ob.length, 0.5 * ob.width)
                for _, ob, pr, R, dec in sel
            ]
        ).T
        sc = np.repeat(sc[:, :, None], N, axis=2)
        ey, epsi, R, side = sc[0], sc[1], sc[2], sc[3]
        s_ob = sc[4] + sc[5] * self._tk
        gap_s = s_pred[1:] - s_ob  # ego ahead of the obstacle along the road (> 0: passed)
        modes = [c[4].mode for c in sel]
        groups = {"side": [], "behind": [], "fcc": []}
        for j, m in enumerate(modes):
            groups[m if m in ("side", "behind") else "fcc"].append(j)
        # row selectors of the mode groups (a slice when one group holds every obstacle: views, no copies)
        i_side, i_behind, i_fcc = (
            slice(None) if len(g) == J else (np.array(g) if g else None)
            for g in (groups["side"], groups["behind"], groups["fcc"])
        )
        n_fcc = len(groups["fcc"])
        # FCC while behind the obstacle's centre, RCC once past it (step_mode); P3 on the obstacle's lane
        # line R behind / ahead of it: one reference lookup for those and the obstacles' own points
        if i_fcc is not None:
            fcc = gap_s[i_fcc] < 0.0
            s3 = s_ob[i_fcc] + np.where(fcc, -R[i_fcc], R[i_fcc])
            tab, _ = ref.sample_rows(np.concatenate([s_ob.ravel(), s3.ravel()]))
            ey_pts = np.concatenate([ey.ravel(), ey[i_fcc].ravel()])
        else:
            tab, _ = ref.sample_rows(s_ob.ravel())
            ey_pts = ey.ravel()
        # table columns: Reference._COLUMNS (x, y, psi, ...). The obstacles' centres and the P3 points both
        # lie on the obstacle's lane line (offset e_y from the reference, normal (-sin, cos)): one conversion
        # into the local frame for both
        lx, ly = frame.to_local(tab[:, 0] - ey_pts * np.sin(tab[:, 2]), tab[:, 1] + ey_pts * np.cos(tab[:, 2]))
        cx, cy = lx[: J * N].reshape(J, N), ly[: J * N].reshape(J, N)
        psi_l = tab[: J * N, 2].reshape(J, N) + epsi - frame.th
        rel = np.minimum(np.abs(wrap_angle(pred[1:, 3] - psi_l)), p.max_planning_heading_rad)
        reach = max(self._front, self._rear)
        ha = sc[6] + _extent(reach, self._half_w, rel)  # ego_extent, vectorised
        hc = sc[7] + _extent(self._half_w, reach, rel) + p.lateral_margin_m
        if i_side is not None and i_fcc is None and i_behind is None:
            ax = ay = b = None  # filled below by whole arrays
        else:
            ax, ay, b = np.empty((J, N)), np.empty((J, N)), np.empty((J, N))
        on = np.ones((J, N), dtype=bool)
        if i_side is not None:
            # keep the ego's own side: side * (e_y_ego - e_y_obs) >= hc, linearised at the ego's
            # predicted arc length (normal of the reference there)
            k = i_side
            on[k] = np.abs(gap_s[k]) <= R[k] + ha[k]
            nxl, nyl = -np.sin(rpsi[1:]), np.cos(rpsi[1:])
            ms = -side[k]
            off = ey[k] + side[k] * hc[k]
            qx, qy = rx[1:] + off * nxl, ry[1:] + off * nyl
            rows_s = (ms * nxl, ms * nyl, ms * (nxl * qx + nyl * qy))
            if ax is None:
                ax, ay, b = rows_s
            else:
                ax[k], ay[k], b[k] = rows_s
        if i_behind is not None:
            # stay behind the line across the road at R behind the obstacle
            k = i_behind
            bd, _ = ref.sample_rows((s_ob[k] - np.maximum(R[k], ha[k])).ravel())
            bd = bd.reshape(-1, N, bd.shape[1])
            bx, by = frame.to_local(bd[..., 0], bd[..., 1])
            tx, ty = np.cos(bd[..., 2] - frame.th), np.sin(bd[..., 2] - frame.th)
            ax[k], ay[k], b[k] = tx, ty, tx * bx + ty * by
        if i_fcc is not None:
            k = i_fcc
            p3x, p3y = lx[J * N :].reshape(n_fcc, N), ly[J * N :].reshape(n_fcc, N)
            ax[k], ay[k], b[k] = collision_rows(
                cx[k], cy[k], psi_l[k], ha[k], hc[k], side[k], fcc, R[k], p.lateral_safety_w_m, p3x, p3y
            )
        rows = [c[0] for c in sel]
        if rows == list(range(2, 2 + J)):  # the usual case: consecutive slots from the first one
            hp[:, 2 : 2 + J, 0], hp[:, 2 : 2 + J, 1], hp[:, 2 : 2 + J, 2] = ax.T, ay.T, b.T
            active[:, 2 : 2 + J] = on.T
        else:
            hp[:, rows, 0], hp[:, rows, 1], hp[:, rows, 2] = ax.T, ay.T, b.T
            active[:, rows] = on.T

    def _front_end(self, ego: EgoState, ref: Reference, obstacles: list[Obstacle]) -> Step:
        """Everything of a step before the QP, shared by the three planners: the local frame, the
        reference over the horizon, the input bounds, the road and obstacle half-planes."""
        p, N, ts = self.p, self.horizon, self.p.ts_s
        proj = ref.project(ego.x, ego.y, ego.psi, s_hint=self._s_hint)
        s0 = proj.s
        # the reference at the N+1 predicted arc lengths (Reference.sample_horizon); the first is s0, the
        # frame's origin
        tab, s_pred = ref.sample_rows(ref.horizon_arcs(s0, self._predicted_speeds(ego), ts))
        rs = {"s": s_pred, **{name: tab[:, k] for k, name in enumerate(Reference._COLUMNS)}}
        frame = Frame(float(tab[0, 0]), float(tab[0, 1]), float(tab[0, 2]))
        lx, ly = frame.to_local(ego.x, ego.y)
        xi0 = np.array(
            [float(lx), float(ly), ego.vx, float(wrap_angle(ego.psi - frame.th))]
            + ([ego.vy, ego.r] if self._dynamic else [])
        )
        if self.v_ref is None:
            self.v_ref = max(ego.vx, 0.0)  # paper: v_xref is the initial speed
        pred = self._predicted(frame, xi0)
        rx, ry = frame.to_local(rs["x"], rs["y"])
        rpsi = rs["psi"] - frame.th
        mu = float(rs["friction"].min())
        d_max, a_min, a_max = self._input_bounds(ego.vx, mu)

        H = self.rows_per_step
        hp = np.zeros((N, H, 3))
        active = np.zeros((N, H), dtype=bool)
        epsi_pred = pred[:, 3] - rpsi
        th = np.minimum(np.abs(epsi_pred[1:]), p.max_planning_heading_rad)
        across = _extent(self._half_w, max(self._front, self._rear), th)  # ego_extent, across
        nx, ny = -np.sin(rpsi[1:]), np.cos(rpsi[1:])  # road_halfplanes, vectorised over the steps
        dl = rs["left_width"][1:] - across - p.road_margin_m
        dr = rs["right_width"][1:] - across - p.road_margin_m
        hp[:, 0, 0], hp[:, 0, 1] = nx, ny
        hp[:, 0, 2] = nx * (rx[1:] + dl * nx) + ny * (ry[1:] + dl * ny)
        hp[:, 1, 0], hp[:, 1, 1] = -nx, -ny
        hp[:, 1, 2] = -(nx * (rx[1:] - dr * nx) + ny * (ry[1:] - dr * ny))
        active[:, :2] = True
        horizon_m = float(rs["s"][-1] - s0)
        n_obs, engaged = self._obstacle_rows(
            frame, ref, s0, proj.e_y, pred, rs["s"], rx, ry, rpsi, xi0, obstacles, hp, active, horizon_m
        )
        return Step(
            ego,
            proj,
            s0,
            frame,
            xi0,
            pred,
            rs,
            rx,
            ry,
            rpsi,
            mu,
            d_max,
            a_min,
            a_max,
            hp,
            active,
            n_obs,
            engaged,
            max(ego.vx, p.v_min_model_mps),
        )

    def _qp_args(self, st: Step) -> dict:
        """The TrackingQP.update arguments of the nominal planner (the others add hooks to them)."""
        p, N, ts = self.p, self.horizon, self.p.ts_s
        v_nom = st.v_nom
        Ad, Bd, b1, affine = self._model(st)
        refm = np.empty((N, 4))
        v_steps = self.v_ref if self.v_ref_steps is None else self.v_ref_steps
        refm[:, 0], refm[:, 1], refm[:, 2], refm[:, 3] = st.rx[1:], st.ry[1:], v_steps, st.rpsi[1:]
        u_lo = bound_rows(N, -st.d_max, st.a_min)
        u_hi = bound_rows(N, st.d_max, st.a_max)
        if p.ltv_heading:  # the steering bound of each step at its guessed speed (braking: the bound opens)
            d_k = np.array([self._input_bounds(float(vk), st.mu)[0] for vk in st.pred[:N, 2]])
            d_k[0] = st.d_max
            u_lo[:, 0], u_hi[:, 0] = -d_k, d_k
        u_prev = self._u_applied.copy()
        u_prev[0] = min(max(float(u_prev[0]), -st.d_max), st.d_max)  # np.clip on a scalar
        v_max = max(float(np.max(v_steps)), st.ego.vx) + 5.0
        qa = dict(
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
            rate_max=p.max_steer_rate_radps * ts,
            u_prev=u_prev,
            v_max=v_max,
            q_w=self._qw,
            terminal=self._terminal(v_nom),
        )
        if b1 is not None:  # the delayed steering's column (steer_delay_s > 0)
            qa["b1"] = b1
        if affine is not None:  # the turned heading's offsets
            qa["affine"] = affine
        return qa

    def _model(self, st: Step):
        """(A_d, B_d, b1, affine) of this step's prediction: the paper's LTI kinematic model at v_nom (one pair;
        b1, affine None) unless MPCParams' model options say otherwise (module models: steady-state gains, a
        steering delay, per-step matrices about the guessed speed and heading, the dynamic single-track)."""
        p, N, ts = self.p, self.horizon, self.p.ts_s
        v_nom, delay = st.v_nom, p.steer_delay_s
        if not (self._dynamic or p.ltv_heading):
            gains = self._gains(v_nom, st.mu)
            if delay > 0.0:
                return (*lti_discrete_delayed(v_nom, ts, delay, self.vehicle, gains), None)
            return (*lti_discrete(v_nom, ts, self.vehicle, gains), None, None)
        v_bar, psi_bar = np.full(N, v_nom), np.zeros(N)
        if p.ltv_heading:  # about the guessed speed and heading of steps 0..N-1 (the shifted previous plan)
            v_bar = np.maximum(st.pred[:N, 2], p.v_min_model_mps)
            v_bar[0], psi_bar = v_nom, st.pred[:N, 3]
        if self._dynamic:
            ax_bar = np.zeros(N)  # the guessed acceleration of each step (the shifted previous plan)
            if self._prev is not None and self._prev_age == 0:
                ax_bar[:-1], ax_bar[-1] = self._prev.u[1:, 1], self._prev.u[-1, 1]
            stiff = [self._stiffness(st.mu, float(a)) for a in ax_bar]
            Ad, Bd, b1, affine = dynamic_ltv_matrices(
                v_bar, ts, psi_bar, stiff, self.vehicle, p.yaw_control_tau_s, delay
            )
        else:
            Ad, Bd, b1, affine = heading_ltv_matrices(
                v_bar, ts, psi_bar, self.vehicle, [self._gains(float(vk), st.mu) for vk in v_bar], delay
            )
        return Ad, Bd, (b1 if delay > 0.0 else None), affine

    def _gains(self, v_nom: float, mu: float) -> tuple[float, float] | None:
        """The steering gains of the prediction model (models.lti_discrete): None for the kinematic model,
        else the single-track steady state at v_nom with cornering stiffnesses for the friction mu."""
        if self.p.slip_model == "kinematic":
            return None
        return steady_state_gains(v_nom, *self._stiffness(mu), self.vehicle)

    def _stiffness(self, mu: float, ax_mps2: float = 0.0) -> tuple[float, float]:
        """(C_f, C_r) [N/rad]: axle cornering stiffness = cornering_stiffness_per_load * mu * static axle load,
        scaled by the share of the friction ellipse that a longitudinal acceleration a_x leaves,
        sqrt(1 - (a_x / mu g)^2) (a braking tyre carries less side force per slip angle). The load transfer
        of a_x is left out: with it the linear model turns unstable under hard braking (oversteer beyond the
        critical speed), where the plant's yaw control holds the car (measured on ISO 3888-2 at 80 km/h:
        the plans diverged)."""
        v = self.vehicle
        mu = max(mu, 0.05)
        share = math.sqrt(max(1.0 - (ax_mps2 / (mu * G_MPS2)) ** 2, 0.05))
        c = self.p.cornering_stiffness_per_load * mu * v.mass_kg * G_MPS2 / v.wheelbase_m * share
        return c * v.lr_m, c * v.lf_m

    def _customise(self, st: Step, qa: dict) -> None:
        """Hook: change the QP arguments of this step (model, affine terms, targets, extra rows,
        tightening). The nominal planner changes nothing."""

    def _finish(self, st: Step, qa: dict, u: np.ndarray, xi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Hook: the applied inputs and the predicted states (local frame, steps 1..N) from the QP's
        solution. Nominal: the solution itself, clipped to the input bounds."""
        return np.clip(u, qa["u_lo"], qa["u_hi"]), xi  # solver tolerance (1e-4) may overshoot a bound by a hair

    def _warm_start(self, st: Step) -> np.ndarray | None:
        """The QP's starting point: the previous plan shifted by one step (inputs and predicted states),
        zero slacks; None without a fresh previous plan."""
        N = self.horizon
        if self._prev is not None and self._prev_age == 0:
            u_w = np.empty((N, 2))
            u_w[:-1] = self._prev.u[1:]
            u_w[-1] = self._prev.u[-1]
            xi_w = st.pred[1:]
            if self._dynamic:
                extra = np.zeros((N, 2))
                if self._xi_extra is not None:
                    extra[:-1], extra[-1] = self._xi_extra[1:], self._xi_extra[-1]
                xi_w = np.hstack([xi_w, extra])
            return self.qp.pack(u_w, xi_w, 0.0)
        return None

    def _plan_info(self, st: Step) -> dict:
        """Hook: planner-specific entries of Plan.info."""
        return {}

    def _plan(self, ego: EgoState, ref: Reference, obstacles: list[Obstacle]) -> Plan:
        st = self._front_end(ego, ref, obstacles)
        qa = self._qp_args(st)
        self._customise(st, qa)
        self.qp.update(**qa)
        b0, r0 = self.qp.backup_solves, self.qp.backup_rescues
        res = self.qp.solve(self._warm_start(st))
        self.counters["qp_backup_solves"] += self.qp.backup_solves - b0
        self.counters["qp_backup_rescues"] += self.qp.backup_rescues - r0
        if res.status != "solved" or res.x is None:
            self.counters["qp_failures"] += 1
            return self._fallback(ego, ref, res.status, proj=st.proj)
        u, xi, slack = self.qp.unpack(res.x)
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
            "solved",
            u,
            states,
            None,
            0.0,
            res.iterations,
            float(max(slack.max(), 0.0)),
            st.s0,
            st.proj.e_y,
            st.proj.e_psi,
            cons,
            st.n_obs,
            {
                "mu": st.mu,
                "delta_max": st.d_max,
                "a_min": st.a_min,
                "v_ref": self.v_ref,
                "engaged": st.engaged,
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
    def _fallback(self, ego: EgoState, ref: Reference, status: str, proj=None) -> Plan:
        """The shifted previous plan while it is still valid (not older than half the horizon and
        starting within 1 m of the ego), else braking in lane."""
        N = self.horizon
        prev = self._prev
        if prev is not None and ego.finite and self._prev_age + 1 < N // 2:
            k = self._prev_age + 1
            st = prev.states
            if math.hypot(st[k, 0] - ego.x, st[k, 1] - ego.y) < 1.0:
                u = np.vstack([prev.u[k:], np.repeat(prev.u[-1:], k, axis=0)])
                states = np.vstack([st[k:], np.repeat(st[-1:], k, axis=0)])
                self._prev_age = k
                self._u_applied = u[0].copy()
                self.counters["fallback_shifted"] += 1
                return Plan(status, u, states, "shifted", s0=prev.s0, info={"age": k})
        self.counters["fallback_brake"] += 1
        return self._brake_plan(ego, ref, status, proj)

    def _brake_plan(self, ego: EgoState, ref: Reference, status: str, proj=None) -> Plan:
        """Braking in lane: full planner deceleration, steering from a lane-keeping law on the
        reference (curvature feed-forward plus e_y / e_psi feedback), rolled out on the kinematic
        model. With a non-finite state the previous finite state (or zeros) is used for the rollout."""
        N, ts = self.horizon, self.p.ts_s
        L = self.vehicle.wheelbase_m
        if ego.finite:
            x, y, psi, v = ego.x, ego.y, ego.psi, max(ego.vx, 0.0)
        elif self._prev is not None:
            x, y, v, psi = (float(c) for c in self._prev.states[0])
        else:
            x, y, psi, v = float(ref.x[0]), float(ref.y[0]), float(ref.psi[0]), 0.0
        mu = float(np.min(ref.friction))
        d_max, a_min, _ = self._input_bounds(v, mu)
        u = np.zeros((N, 2))
        states = np.zeros((N + 1, 4))
        states[0] = (x, y, v, psi)
        s_hint = self._s_hint
        delta_prev = float(self._u_applied[0]) if np.all(np.isfinite(self._u_applied)) else 0.0
        for k in range(N):
            pr = ref.project(x, y, psi, s_hint=s_hint)
            s_hint = pr.s
            kap = float(np.interp(pr.s, ref.s, ref.kappa))
            step = self.p.max_steer_rate_radps * ts
            delta = limit_steer(lane_keeping_steer(kap, pr.e_y, pr.e_psi, L), delta_prev, step, d_max)
            delta_prev = delta
            a = a_min if v > 0.0 else 0.0
            u[k] = (delta, a)
            beta = math.atan(self.vehicle.lr_m / L * math.tan(delta))
            x += v * math.cos(psi + beta) * ts
            y += v * math.sin(psi + beta) * ts
            psi += v * math.cos(beta) * math.tan(delta) / L * ts
            v = max(v + a * ts, 0.0)
            states[k + 1] = (x, y, v, psi)
        self._prev = None
        self._prev_age = 0
        self._u_applied = u[0].copy()
        e_y = proj.e_y if proj is not None else 0.0
        return Plan(status, u, states, "brake", s0=s_hint or 0.0, e_y=e_y)
