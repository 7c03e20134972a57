"""The obstacle rows of a planner step: which obstacles get rows, their modes, and their half-planes over
the horizon.

The rules are module constraints' (its docstring: the passing-side rules 1..7); this module applies
them to a step: it projects the obstacles on the reference, keeps the nearest MPCParams.max_obstacles
within reach, classifies each one (rule 1 "side", rule 5 "follower", rule 7's follow distances, or an
obstacle in the ego's way that needs a decision: pass it on the left, on the right, or stay behind it),
and fills the QP's obstacle rows with constraints' array builders, all obstacles and steps at once. The
decisions themselves are module candidates': the rows filled here carry its last choice per obstacle
(or the rule's, for an obstacle it has not seen), and `StepObstacles` (kept as `last`) is what it needs
to build and compare the alternatives.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from ..angles import wrap_angle
from ..constraints import (
    Rows,
    SideDecision,
    behind_arcs,
    behind_rows,
    choose_side,
    closing_from_behind,
    collision_rows,
    ego_extent,
    fcc_steps,
    inflated_extents,
    p3_arcs,
    pass_offset,
    safety_radius,
    side_active,
    side_rows,
)
from ..params import LeadVehicleParams, MPCParams, VehicleParams
from ..reference import Projection, Reference
from ..room import RoadUser
from ..types import Obstacle
from .frame import Horizon

FOLLOW_BACKOFF_M = 0.5  # m, rule 7: the behind line starts this far ahead of the ego's CG (satisfied now)
PROJECT_WINDOW_M = 40.0  # m, search window of an obstacle's projection on the reference around its guess
REACH_MARGIN_M = 10.0  # m, obstacles this far beyond R ahead of the horizon or behind the ego get no row
LATERAL_REACH_M = 3.0  # m, ... nor those this far beyond a road edge
MOVING_MPS = 0.5  # m/s, rule 7 follows a lead that moves at least this fast (a stopped car is decided on, also by
#                  an ego at standstill)
CROSSING_HEADING_RAD = math.radians(60.0)  # rad, a road user this far off the road's heading crosses or
#                                            comes the other way: no passing side, "behind" while it is in
#                                            the ego's path (junctions: the road model's yielding keeps the ego
#                                            out of a crossing's way), no row while it is not
ONCOMING_HEADING_RAD = math.radians(150.0)  # rad, one this far off it comes the other way along the road


def follows_road(e_psi_rad: float) -> bool:
    """True for a road user that drives along the road (|e_psi| <= CROSSING_HEADING_RAD) or against it
    (|e_psi| >= ONCOMING_HEADING_RAD), False for one that crosses it. On a turning reference (a junction) a
    crossing car's projection sits on the bend at ~90-150 deg to it: moving it along the reference would
    move it along the ego's path."""
    a = abs(e_psi_rad)
    return a <= CROSSING_HEADING_RAD or a >= ONCOMING_HEADING_RAD


def along_road_speed(v_mps: float, e_psi_rad: float) -> float:
    """Speed [m/s] along the road of a road user at speed v_mps and heading e_psi_rad to the road: v cos(e_psi)
    when it follows the road (either way), 0 when it crosses it (held where it is while it is in the ego's
    path; the next period sees where it went)."""
    return v_mps * math.cos(e_psi_rad) if follows_road(e_psi_rad) else 0.0


class Nearby(NamedTuple):
    """An obstacle within reach of the horizon."""

    dist_m: float  # |s_obs - s_ego| along the road
    obstacle: Obstacle
    proj: Projection
    radius_m: float  # R, `constraints.safety_radius`
    left_width_m: float  # road edges at the obstacle
    right_width_m: float


class Span(NamedTuple):
    """A candidate's lateral interval and motion, for the room check of the passing-side rule."""

    s_m: float
    ey_min_m: float
    ey_max_m: float
    id: str
    v_along_mps: float  # speed along the road
    length_m: float


class Selected(NamedTuple):
    """An obstacle that gets a row: its QP row slot, its projection, R and its decision."""

    row: int
    obstacle: Obstacle
    proj: Projection
    radius_m: float
    decision: SideDecision
    stop_extra_m: float = 0.0  # "behind": the line this much farther back than max(R, h_along) (`start_off_distance`)


class StepObstacles(NamedTuple):
    """A step's obstacles as the decisions (module candidates) need them: the horizon and reference the rows
    were built on, the ego's e_y, every obstacle within reach as a road user (module room), the selected
    ones with the rows' decisions, the indices into `sel` of those that need a decision, and the
    obstacles' predicted poses over the horizon (local frame, (J, N) arrays in `sel`'s order)."""

    hz: Horizon
    ref: Reference
    ey0: float
    users: list[RoadUser]
    sel: list[Selected]
    decide: list[int]
    poses: tuple[np.ndarray, np.ndarray, np.ndarray] | None  # cx, cy, psi


FCC_SLOPE_SHARE = 0.75  # the FCC line's slope at low speed: this share of the planner's heading bound


def pass_radius(radius_m: float, half_along_m: float, half_across_m: float, heading_bound_rad: float) -> float:
    """The safety radius R of an obstacle's FCC/RCC/behind lines, raised at low speed so that a pass stays
    possible: R >= h_along + h_across / tan(FCC_SLOPE_SHARE heading_bound). The FCC line from P3 (R behind
    the centre) past the inflated box's corner is then less steep than the largest relative heading the
    planner allows itself (its heading rows; the share leaves it room to turn onto the line); below it (at
    R = L_c = 6.2 m at standstill) the line that clears the corner passes ~8 m beside the obstacle
    (collision_rows' W), a pass no road has room for."""
    if heading_bound_rad <= 0.0:
        return radius_m
    return max(radius_m, half_along_m + half_across_m / math.tan(FCC_SLOPE_SHARE * heading_bound_rad))


def start_off_distance(slope: float, wheelbase_m: float, max_steer_rad: float) -> float:
    """How far behind P3 an ego stopped behind an obstacle must stand to start off around it along its FCC
    line of the given slope (lateral per longitudinal metre) [m]: turning from standstill at the steering
    bound (curvature k = delta_max / L, small angles: y = k x^2 / 2) the path touches the line
    y = slope (x - d) when d = slope / (2 k); twice that leaves room for the steering's ramp and lag."""
    return slope * wheelbase_m / max_steer_rad


class ObstacleRows:
    """The obstacle rows of a planner with these parameters; keeps the sticky decisions between steps."""

    def __init__(
        self,
        mpc: MPCParams,
        lead: LeadVehicleParams,
        vehicle: VehicleParams,
        horizon: int,
        heading_bound_rad: float | None = None,
    ):
        """heading_bound_rad: the largest heading relative to the road the planner's plans keep (its heading
        rows; None: MPCParams.max_planning_heading_rad), for `pass_radius`."""
        self.p = mpc
        self.heading_bound = mpc.max_planning_heading_rad if heading_bound_rad is None else heading_bound_rad
        # how sharply a pass can start off [rad] (start_off_distance, module candidates' reach and start-off
        # target): the planner's low-speed steering bound, at most MPCParams.start_off_steer_rad (a planner
        # that tightens its bound sets its own)
        self.steer_bound_rad = min(mpc.max_steer_rad, mpc.start_off_steer_rad)
        self.lead = lead
        self.vehicle = vehicle
        self.horizon = horizon
        self.front = vehicle.cg_to_front_bumper_m
        self.rear = vehicle.length_m - self.front
        self.half_w = 0.5 * vehicle.width_m
        self.tk = mpc.ts_s * np.arange(1, horizon + 1)  # s, prediction times of steps 1..N
        self.reset()

    def reset(self) -> None:
        self.sides: dict[str, SideDecision] = {}  # the last decision per obstacle id
        self.follow_m: dict[str, float] = {}  # rule 7: the behind distance of each followed lead [m]
        self.last: StepObstacles | None = None  # this step's obstacles (set by fill)
        self._poses: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None

    def _stop_extra(self, ob: Obstacle) -> float:
        """How much farther back than max(R, h_along) the "behind" line of this obstacle stands: the room to
        start off round it from standstill (`start_off_distance` along its FCC line at standstill)."""
        p = self.p
        ha0, hc0 = inflated_extents(
            0.5 * ob.length, 0.5 * ob.width, max(self.front, self.rear), self.half_w, p.lateral_margin_m
        )
        R0 = pass_radius(0.0, ha0, hc0, self.heading_bound)
        w0 = pass_offset(ha0, hc0, R0, p.lateral_safety_w_m)
        return start_off_distance(w0 / R0, self.vehicle.wheelbase_m, self.steer_bound_rad)

    def fill(
        self,
        hz: Horizon,
        ref: Reference,
        ey0: float,
        obstacles: list[Obstacle],
        hp: np.ndarray,
        active: np.ndarray,
        s_stop: float = math.inf,
    ) -> tuple[int, bool]:
        """Fill the obstacle rows of hp (N, H, 3) / active (N, H) (rows 2..). Returns (obstacles with rows,
        engaged): engaged while an obstacle is being passed or stayed behind of (FCC/RCC or behind mode,
        not yet R past it): the manoeuvre window of the IACA indicators. ey0: the ego's e_y. s_stop: the
        nearest stop line [m]: road users wholly beyond it get no row (the ego stops before them)."""
        p, frame, s0 = self.p, hz.frame, hz.s0
        self.last = None
        self._poses = None
        vx = float(hz.xi0[2])
        horizon_m = float(hz.s_pred[-1] - s0)
        prs = [
            ref.project(
                ob.x,
                ob.y,
                ob.psi,
                s_hint=s0 + (ob.x - frame.ox) * frame.c + (ob.y - frame.oy) * frame.s,
                window_m=PROJECT_WINDOW_M,
            )
            for ob in obstacles
        ]
        if not prs:
            return 0, False
        s_all = np.array([pr.s for pr in prs])
        lws = np.interp(s_all, ref.s, ref.left_width).tolist()
        rws = np.interp(s_all, ref.s, ref.right_width).tolist()
        cand: list[Nearby] = []
        reach = max(self.front, self.rear)
        for ob, pr, lw, rw in zip(obstacles, prs, lws, rws, strict=True):
            ds = pr.s - s0
            ha0, hc0 = inflated_extents(0.5 * ob.length, 0.5 * ob.width, reach, self.half_w, p.lateral_margin_m)
            R = pass_radius(safety_radius(vx, ob.v, p.t_gap_s, ob.length, self.lead.lr_m), ha0, hc0, self.heading_bound)
            # ahead: out to where a "behind" line of it can be (R and the start-off room behind it)
            if not (-R - ob.length - REACH_MARGIN_M <= ds <= horizon_m + R + self._stop_extra(ob) + REACH_MARGIN_M):
                continue
            if not (-rw - LATERAL_REACH_M <= pr.e_y <= lw + LATERAL_REACH_M):
                continue
            if pr.s - 0.5 * ob.length > s_stop:
                continue
            cand.append(Nearby(abs(ds), ob, pr, R, lw, rw))
        cand.sort(key=lambda c: c.dist_m)
        cand = cand[: p.max_obstacles]
        if not cand:
            return 0, False
        spans = [
            Span(
                c.proj.s,
                c.proj.e_y - 0.5 * c.obstacle.width,
                c.proj.e_y + 0.5 * c.obstacle.width,
                c.obstacle.id,
                along_road_speed(c.obstacle.v, c.proj.e_psi),
                c.obstacle.length,
            )
            for c in cand
        ]
        t_min = self.horizon * p.ts_s
        th_now = min(abs(float(hz.xi0[3])), p.max_planning_heading_rad)
        _, across0 = ego_extent(self.front, self.rear, self.half_w, th_now)
        engaged = False
        sel: list[Selected] = []
        decide: list[int] = []
        for j, (_, ob, pr, R, lw, rw) in enumerate(cand):
            hc_now = 0.5 * ob.width + across0 + p.lateral_margin_m
            v_t = spans[j].v_along_mps
            key = ob.id or f"#{j}"
            prev = self.sides.get(key)
            ds = pr.s - s0
            if abs(pr.e_psi) > CROSSING_HEADING_RAD:
                # across the road (its length spans the lateral direction) or oncoming
                reach = 0.5 * (ob.length * abs(math.sin(pr.e_psi)) + ob.width * abs(math.cos(pr.e_psi)))
                if abs(ey0 - pr.e_y) >= reach + across0 + p.lateral_margin_m:
                    continue
                dec = SideDecision(1 if ey0 >= pr.e_y else -1, "behind")
                self.sides[key] = dec
                if ds > -R:
                    engaged = True
                sel.append(Selected(2 + j, ob, pr, R, dec))
                continue
            lead = ds > 0.0 and abs(ey0 - pr.e_y) < hc_now and v_t >= vx and v_t > MOVING_MPS
            if lead and not (prev is not None and prev.mode == "fcc"):
                # rule 7 (constraints docstring): a lead in the ego's lane that is not slower than the ego
                # (e.g. a faster car cutting in inside R) is followed, not passed: the "behind" line at the
                # distance it had when the rule began (never closer, up to R as it pulls away), so that
                # the plan keeps the gap instead of swerving out of a circle it cannot leave by braking
                dec = SideDecision(1 if ey0 >= pr.e_y else -1, "behind")
                R = min(R, max(self.follow_m.get(key, -math.inf), ds - FOLLOW_BACKOFF_M))
                self.follow_m[key] = R
            else:
                self.follow_m.pop(key, None)
                blocked = [
                    (o.ey_min_m, o.ey_max_m)
                    for o in spans
                    if o.id != ob.id
                    and (
                        abs(o.s_m - pr.s) < R
                        or closing_from_behind(
                            o.s_m,
                            o.v_along_mps,
                            o.length_m,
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
                    2 * self.half_w,
                    p.lateral_margin_m,
                    blocked,
                    prev,
                    obstacle_behind=pr.s < s0,
                    preferred_side=1 if p.pass_side == "left" else -1,
                )
                if dec.mode in ("fcc", "behind") and (pr.s >= s0 or (prev is not None and prev.mode == "behind")):
                    # in the ego's way (or being passed): the decision is module candidates'; the rows carry
                    # its last choice for this obstacle while that choice is still a pass or "behind"
                    decide.append(len(sel))
                    if prev is not None and prev.mode in ("fcc", "behind"):
                        dec = prev
            self.sides[key] = dec
            if dec.mode == "follower":
                continue
            if dec.mode != "side" and pr.s - s0 > -R:
                engaged = True
            # an obstacle it may stop behind: room to start off again
            extra = self._stop_extra(ob) if decide and decide[-1] == len(sel) else 0.0
            sel.append(Selected(2 + j, ob, pr, R, dec, extra))
        if sel:
            self.halfplanes(hz, ref, sel, hp, active)
        users = [
            RoadUser(sp.id, sp.s_m, c.proj.e_y, sp.v_along_mps, c.obstacle.length, c.obstacle.width)
            for sp, c in zip(spans, cand, strict=True)
        ]
        self.last = StepObstacles(hz, ref, ey0, users, sel, decide, self._poses)
        return len(cand), engaged

    def halfplanes(self, hz: Horizon, ref: Reference, sel: list[Selected], hp: np.ndarray, active: np.ndarray) -> None:
        """The half-planes of the obstacles in `sel` over the horizon, all obstacles at once: (J, N) arrays,
        row j for obstacle j, column k for step k + 1 (elementwise the same arithmetic as one obstacle at a
        time). The obstacle moves along its lane (constant speed along the reference); every line below is
        built in road coordinates so that it bends with the curve."""
        p, N, frame = self.p, self.horizon, hz.frame
        J = len(sel)
        # per obstacle: e_y, e_psi, R, side, s, speed along the road, half length, half width, stop extra, each repeated
        # over the horizon as a (J, N) array (same-shape operands: numpy's fast path, no broadcasting)
        sc = np.array(
            [
                (
                    c.proj.e_y,
                    c.proj.e_psi,
                    c.radius_m,
                    c.decision.side,
                    c.proj.s,
                    along_road_speed(c.obstacle.v, c.proj.e_psi),
                    0.5 * c.obstacle.length,
                    0.5 * c.obstacle.width,
                    c.stop_extra_m,
                )
                for c in sel
            ]
        ).T
        sc = np.repeat(sc[:, :, None], N, axis=2)
        ey, epsi, R, side = sc[0], sc[1], sc[2], sc[3]
        s_ob = sc[4] + sc[5] * self.tk
        gap_s = hz.s_pred[1:] - s_ob  # ego ahead of the obstacle along the road (> 0: passed)
        groups: dict[str, list[int]] = {"side": [], "behind": [], "fcc": []}
        for j, c in enumerate(sel):
            m = c.decision.mode
            groups[m if m in ("side", "behind") else "fcc"].append(j)
        # row selectors of the mode groups (a slice when one group holds every obstacle: views, no copies)
        i_side, i_behind, i_fcc = (
            slice(None) if len(g) == J else (np.array(g) if g else None)
            for g in (groups["side"], groups["behind"], groups["fcc"])
        )
        n_fcc = len(groups["fcc"])
        # FCC while behind the obstacle's centre, RCC once past it; P3 on the obstacle's lane line R behind /
        # ahead of it: one reference lookup for those and the obstacles' own points
        if i_fcc is not None:
            fcc = fcc_steps(gap_s[i_fcc])
            s3 = p3_arcs(s_ob[i_fcc], R[i_fcc], fcc)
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
        self._poses = (cx, cy, psi_l)
        rel = np.minimum(np.abs(wrap_angle(hz.pred[1:, 3] - psi_l)), p.max_planning_heading_rad)
        along, across = ego_extent(self.front, self.rear, self.half_w, rel)
        ha, hc = inflated_extents(sc[6], sc[7], along, across, p.lateral_margin_m)
        # "side" rows: the follower's headway along the road (module room's clearances)
        clear_ahead = p.behind_headway_s * np.maximum(hz.pred[1:, 2], 0.0) + p.room_min_gap_m  # (N,) the ego's
        clear_behind = p.behind_headway_s * np.maximum(sc[5], 0.0) + p.room_min_gap_m  # (J, N) the obstacle's
        if i_side is not None and i_fcc is None and i_behind is None:  # every obstacle laterally clear
            on = side_active(gap_s, ha, clear_ahead, clear_behind)
            ax, ay, b = side_rows(hz.rx[1:], hz.ry[1:], hz.rpsi[1:], ey, side, hc)
        else:
            ax, ay, b = np.empty((J, N)), np.empty((J, N)), np.empty((J, N))
            on = np.ones((J, N), dtype=bool)
            if i_side is not None:  # keep the ego's own side
                k = i_side
                on[k] = side_active(gap_s[k], ha[k], clear_ahead, clear_behind[k])
                ax[k], ay[k], b[k] = side_rows(hz.rx[1:], hz.ry[1:], hz.rpsi[1:], ey[k], side[k], hc[k])
            if i_behind is not None:  # stay behind the line across the road at R behind the obstacle
                k = i_behind
                bd, _ = ref.sample_rows((behind_arcs(s_ob[k], R[k], ha[k]) - sc[8][k]).ravel())
                bd = bd.reshape(-1, N, bd.shape[1])
                bx, by = frame.to_local(bd[..., 0], bd[..., 1])
                ax[k], ay[k], b[k] = behind_rows(bx, by, bd[..., 2] - frame.th)
            if i_fcc is not None:
                k = i_fcc
                p3x, p3y = lx[J * N :].reshape(n_fcc, N), ly[J * N :].reshape(n_fcc, N)
                ax[k], ay[k], b[k] = collision_rows(
                    cx[k], cy[k], psi_l[k], ha[k], hc[k], side[k], fcc, R[k], p.lateral_safety_w_m, p3x, p3y
                )
        _put(hp, active, [c.row for c in sel], Rows(ax, ay, b), on)


def _put(hp: np.ndarray, active: np.ndarray, rows: list[int], r: Rows, on: np.ndarray) -> None:
    """Write (J, N) rows into the QP's (N, H, 3) half-planes and (N, H) activity at the row slots `rows`."""
    J = len(rows)
    if rows == list(range(2, 2 + J)):  # the usual case: consecutive slots from the first one
        hp[:, 2 : 2 + J, 0], hp[:, 2 : 2 + J, 1], hp[:, 2 : 2 + J, 2] = r.ax.T, r.ay.T, r.b.T
        active[:, 2 : 2 + J] = on.T
    else:
        hp[:, rows, 0], hp[:, rows, 1], hp[:, rows, 2] = r.ax.T, r.ay.T, r.b.T
        active[:, rows] = on.T
