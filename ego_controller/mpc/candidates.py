"""Candidate manoeuvres, compared every planner step, and least harm when every one of them collides.

For the obstacles in the ego's way that need a decision (module obstacle_rows: an obstacle overlapping the
ego laterally, ahead of it), the planner step solves one QP per candidate manoeuvre (each from its own
TrackingQP, so each keeps its own solver workspace and warm start):
  * "behind": stay behind the nearest one (its "behind" line, braking in lane);
  * "left" / "right": pass it on that side (FCC then RCC, constraints docstring), together with the
    obstacles overlapping it laterally (a queue in one lane is passed on one side);
  * "left+right" / "right+left": pass it on one side and the next obstacle ahead, a stopped one standing
    in that side's band within the pass window, on the other (back into the first one's lane): a slalom.
A pass is only solved when there is room for it (module room: the band beside the obstacle that its
FCC/RCC lines leave, out to the road edge, over the pass window, among every road user near it) and when
the ego can still reach the side it needs before it reaches the obstacle (turning on the steering bound);
otherwise it is rejected with the reason. At most MPCParams.max_candidates QPs are solved (behind first:
it is the least-harm base; then the previous step's choice, the traffic rule's side, the other side).

Choice: among the candidates whose predicted footprints overlap no road user's (module footprints, the
obstacles moving along their lanes as the rows predict them), the lowest QP objective: the paper's cost
(label cost:Nom) plus the L1 penalty of each obstacle's slack (the intrusion into its safety region, the
collision-risk term); the side the traffic rule does not prefer pays MPCParams.off_side_cost, and the
previous step's choice gets MPCParams.decision_hysteresis off (hysteresis, not a lock: a candidate whose
room closes is dropped, one whose room opens competes again). While an obstacle in the ego's way is within
the ego's braking distance (relative speed, the braking bound) no candidate may accelerate (u_hi[a_x] = 0).

Least harm: when every candidate collides, the one that touches no road user other than the obstacles in
the ego's way, and of those the one with the smallest relative speed at the first contact, is solved again
with a_x pinned at the braking bound (the friction limit of the planner's model) for as long as the ego is
still moving; Plan.info["decision"] says so ("least_harm": true, "unavoidable": the obstacles).

The explanation (Plan.info["decision"]): the obstacle decided on, the chosen candidate and why, every
candidate's cost and predicted contacts, and every rejected one's reason (`Reason`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from ..constraints import Side, SideDecision, inflated_extents, pass_offset
from ..params import G_MPS2
from ..room import EgoOnRoad, LateralBand, RoomMargins, RoomWindow, room_in_band
from .footprints import overlaps
from .frame import Frame, Step
from .obstacle_rows import MOVING_MPS, Selected, StepObstacles, along_road_speed
from .qp import TrackingQP
from .solvers import QPResult

if TYPE_CHECKING:
    from .nominal import NominalMPC

# the candidates by kind, in the order of their codes (trace.csv column "decision")
KINDS = ("lane", "behind", "left", "right", "left+right", "right+left")
# why a candidate was not chosen, in the order of their codes (trace.csv columns why_behind, why_left, ...)
REASONS = (
    "",  # not considered this step
    "chosen",
    "costlier",
    "collides",
    "no_room_alongside",
    "no_room_closing",
    "no_room_ahead",
    "no_room_too_narrow",
    "cannot_reach",
    "committed",
    "infeasible",
    "over_limit",
)
MIN_CLOSING_MPS = 1.0  # m/s, the pass window's relative speed floor (a pass of a car at the ego's speed)
REACH_TOL_M = 0.1  # m, the reach test rejects a pass only when even the tightest turn misses by more than this
# a stay-behind QP (a line across the road on the predicted positions, the speeds braking to it) takes OSQP's
# ADMM 1300-1600 iterations from a cold start where a pass takes 100-300 (docs/design-notes.md):
# with a backup (PIQP's interior point, ~18 iterations) it goes there first while the ego moves; held at
# standstill (a_x <= 0 behind its line) OSQP needs 60-90 warm-started iterations and PIQP many more
BEHIND_ON_BACKUP = True
# the rough settings of the candidates ranked against the previous step's choice (OSQP; the planner's own are
# solvers.OSQP_EPS_ABS / _REL): costs differ between candidates by far more than this accuracy
ROUGH_OSQP = dict(eps=1e-3, eps_rel=1e-3, max_iter=100)
ROAD_TOL_M = 0.05  # m, a plan whose road slack exceeds this leaves the road's margin (ranked after those that do not)


@dataclass(frozen=True)
class Manoeuvre:
    """A candidate: its kind and the decision of each obstacle it changes (indices into StepObstacles.sel)."""

    kind: str
    modes: tuple[tuple[int, SideDecision], ...]
    side: int  # the first obstacle's passing side: +1 left, -1 right, 0 behind
    target_ey_m: float | None = None  # a pass starting off slowly: the reference moved to this e_y [m]


@dataclass
class Evaluated:
    """A solved candidate: its QP data and solution, costs and predicted contacts."""

    m: Manoeuvre
    qa: dict[str, Any]
    qp: TrackingQP
    res: QPResult
    cost: float = math.inf  # the QP's objective: tracking + slack penalty
    slack_cost: float = 0.0
    hits: dict[str, int] = field(default_factory=dict)  # obstacle id -> first step of a footprint overlap
    impact_mps: float = 0.0  # relative speed at the first contact with an obstacle in the ego's way
    pinned: bool = False  # a_x pinned at the braking bound (least harm)
    road_m: float = 0.0  # largest road slack of the plan (its footprint beyond the road's margin) [m]
    rough: bool = False  # solved on the rough settings (ranked only: solved again if chosen)

    @property
    def ok(self) -> bool:
        return self.res.status == "solved" and self.res.x is not None


@dataclass
class Chosen:
    """What the planner step goes on with: the QP arguments, the TrackingQP that holds the solution, the
    solver's result and the explanation (Plan.info["decision"], None for a step without a decision)."""

    qa: dict[str, Any]
    qp: TrackingQP
    res: QPResult
    info: dict[str, Any] | None = None


def qa_ref_speeds(pl: NominalMPC, st: Step) -> np.ndarray:
    """The speed reference over the horizon [m/s] (v_ref, or the per-step targets a driver model sets)."""
    if pl.v_ref_steps is not None:
        return np.asarray(pl.v_ref_steps, dtype=float)
    return np.array([float(pl.v_ref if pl.v_ref is not None else st.ego.vx)])


def _room_reason(reason: str) -> str:
    return {"alongside": "no_room_alongside", "closing": "no_room_closing", "ahead": "no_room_ahead"}.get(
        reason, "no_room_too_narrow"
    )


class Decider:
    """The candidate manoeuvres of one planner (module docstring): a TrackingQP per kind, the previous
    choice per obstacle, and the comparison."""

    def __init__(
        self,
        make_qp: Callable[[], TrackingQP],
        main: TrackingQP,
        make_rough: Callable[[], TrackingQP] | None = None,
    ):
        """make_rough: a TrackingQP of the same pattern on looser solver settings (None: none), for the
        candidates other than the previous step's choice: they are only ranked against it, and solved again
        at the planner's own settings when one of them wins."""
        self._make_qp = make_qp
        self._make_rough = make_rough
        self._pool: dict[str, TrackingQP] = {"lane": main}
        self.reset()

    def reset(self) -> None:
        self._prev: dict[str, tuple[str, bool]] = {}  # obstacle id -> (kind chosen, was it clean)
        self._step = 0
        self._last: tuple[Step, list[Evaluated], Evaluated] | None = None  # the last decision (candidate_states)
        self._last_z: dict[int, tuple[int, Frame, np.ndarray]] = {}  # id(TrackingQP) -> (step, frame, solution)

    def candidate_states(self) -> dict[str, np.ndarray]:
        """The last step's solved candidates' predicted states, kind -> (N+1, 4) [x, y, v, psi] in the fixed
        frame (their QP solutions; for plots and analysis). Empty after a step without a decision."""
        if self._last is None:
            return {}
        st, done, _ = self._last
        out = {}
        for e in done:
            if not e.ok or e.res.x is None:
                continue
            _, xi, _ = e.qp.unpack(e.res.x)
            gx, gy = st.frame.to_global(xi[:, 0], xi[:, 1])
            states = np.empty((xi.shape[0] + 1, 4))
            states[0] = (st.ego.x, st.ego.y, st.ego.vx, st.ego.psi)
            states[1:, 0], states[1:, 1], states[1:, 2], states[1:, 3] = gx, gy, xi[:, 2], xi[:, 3] + st.frame.th
            out[e.m.kind + (" (pinned braking)" if e.pinned else "")] = states
        return out

    def qp(self, kind: str, rough: bool = False) -> TrackingQP:
        key = kind + "~" if rough else kind
        if key not in self._pool:
            self._pool[key] = self._make_rough() if rough and self._make_rough is not None else self._make_qp()
        return self._pool[key]

    # ------------------------------------------------------------------ the step
    def solve(self, pl: NominalMPC, st: Step, qa: dict[str, Any]) -> Chosen:
        """Solve this step's candidates and choose (module docstring); without an obstacle to decide on,
        the planner's single QP."""
        self._step += 1
        self._last = None
        obs = pl.obstacle_rows.last
        if obs is None or not obs.decide or obs.poses is None:
            return Chosen(qa, *self._run(pl, self._pool["lane"], qa, st))
        p, veh = pl.p, pl.vehicle
        first = obs.sel[obs.decide[0]]
        ob, pr = first.obstacle, first.proj
        key = ob.id or "#0"
        s0, vx, ey0 = st.s0, float(st.xi0[2]), obs.ey0
        reach = max(veh.cg_to_front_bumper_m, veh.length_m - veh.cg_to_front_bumper_m)
        half_w = 0.5 * veh.width_m
        ha0, hc0 = inflated_extents(0.5 * ob.length, 0.5 * ob.width, reach, half_w, p.lateral_margin_m)
        ds = pr.s - s0
        v_ob = along_road_speed(ob.v, pr.e_psi)
        gap = ds - 0.5 * ob.length - veh.cg_to_front_bumper_m  # bumper gap along the road [m]
        closing = max(vx - v_ob, 0.0)
        d_brake = closing * closing / (2.0 * -st.a_min) if st.a_min < 0.0 else math.inf
        no_accel = ds > 0.0 and gap <= d_brake + p.room_min_gap_m
        stop_impossible = ds > 0.0 and gap < d_brake
        # behind: within its stopping distance of the behind line it only brakes (at standstill there it
        # holds; creeping up to the line makes a degenerate QP, every step at OSQP's iteration cap)
        line = pr.s - max(first.radius_m, ha0) - first.stop_extra_m
        hold = line - s0 <= vx * vx / (2.0 * -st.a_min) + p.room_min_gap_m if st.a_min < 0.0 else False
        lane_of = self._lane_group(obs, obs.decide[0])
        unavoidable = {obs.sel[i].obstacle.id for i in lane_of}
        prev_kind, prev_clean = self._prev.get(key, ("", False))

        rejected: dict[str, str] = {}
        blockers: dict[str, str] = {}  # kind -> the road user that left no room
        todo: list[Manoeuvre] = []
        behind = Manoeuvre("behind", tuple((i, SideDecision(1 if ey0 >= pr.e_y else -1, "behind")) for i in lane_of), 0)
        past_line = s0 > pr.s - max(first.radius_m, ha0)
        if prev_kind in ("left", "right", "left+right", "right+left") and prev_clean and past_line:
            rejected["behind"] = "committed"
        else:
            todo.append(behind)
        pref = 1 if p.pass_side == "left" else -1
        order = sorted((pref, -pref), key=lambda sd: 0 if prev_kind.startswith("left" if sd > 0 else "right") else 1)
        w = pass_offset(ha0, hc0, first.radius_m, p.lateral_safety_w_m)
        t_h = pl.horizon * p.ts_s
        window_s = t_h  # the longest pass window screened: the candidates are compared over it
        travel = vx * t_h + 0.5 * st.a_max * t_h * t_h  # how far the horizon reaches at most [m]
        sides: tuple[Side, Side] = (1, -1) if order[0] > 0 else (-1, 1)
        for sd in sides:
            other: Side = -1 if sd > 0 else 1
            kind = "left" if sd > 0 else "right"
            why, blocker, t_end = self._screen(
                pl, st, obs, first, lane_of, sd, ha0, hc0, ds, v_ob, set(), incumbent=prev_kind == kind
            )
            window_s = max(window_s, t_end)
            if why is None:
                # starting off slowly (module docstring): the horizon ends before the ego could turn aside
                # (turning on the steering bound), so the pass aims at its side from the start
                side_need = max(hc0 - sd * (ey0 - pr.e_y), 0.0)
                x_turn = math.sqrt(2.0 * side_need * veh.wheelbase_m / pl.obstacle_rows.steer_bound_rad)
                target = pr.e_y + sd * w if travel < x_turn else None
                modes = tuple((i, SideDecision(sd, "fcc")) for i in lane_of)
                todo.append(Manoeuvre(kind, modes, sd, target))
                continue
            rejected[kind] = why
            if blocker is not None:
                blockers[kind] = blocker
            # a slalom: the stopped car ahead in that side's band is passed on the other side (back into the
            # first one's lane); not a moving one (between a queue in that lane and the first obstacle)
            if why == "no_room_ahead" and blocker is not None:
                j = next((k for k, s in enumerate(obs.sel) if s.obstacle.id == blocker), None)
                if j is not None and j not in lane_of and obs.sel[j].obstacle.v < MOVING_MPS:
                    why2, _, _ = self._screen(pl, st, obs, first, lane_of, sd, ha0, hc0, ds, v_ob, {blocker})
                    slalom = f"{kind}+{'right' if sd > 0 else 'left'}"
                    if why2 is None:
                        modes = tuple((i, SideDecision(sd, "fcc")) for i in lane_of) + (
                            (j, SideDecision(other, "fcc")),
                        )
                        todo.append(Manoeuvre(slalom, modes, sd))
                    else:
                        rejected[slalom] = why2
        if len(todo) > p.max_candidates:
            keep = todo[: p.max_candidates]
            for m in todo[p.max_candidates :]:
                rejected[m.kind] = "over_limit"
            todo = keep

        done: list[Evaluated] = []
        tail = (max(window_s - t_h, 0.0) / p.ts_s, max(v_ob, 0.0))
        # the previous step's choice at the planner's settings, the others roughly (ranked against it)
        rough = self._make_rough is not None and any(m.kind == prev_kind for m in todo)

        def evaluate(m: Manoeuvre, pin: bool, rough_ok: bool) -> Evaluated:
            behind_kind = m.kind == "behind"
            cap = no_accel or (hold and behind_kind)
            return self._evaluate(pl, st, obs, qa, m, cap, pin, tail, rough=rough_ok and not pin)

        for m in todo:
            done.append(evaluate(m, stop_impossible and m.kind == "behind", rough and m.kind != prev_kind))
        clean = [e for e in done if e.ok and not e.hits]
        if not clean and "behind" in rejected and rejected["behind"] == "committed":
            del rejected["behind"]  # the pass failed: the least-harm base after all
            done.append(self._evaluate(pl, st, obs, qa, behind, no_accel or hold, stop_impossible, tail))
        least_harm = False
        while clean:  # the ones that stay on the road first, then by cost
            chosen = min(clean, key=lambda e: (e.road_m > ROAD_TOL_M, self._score(e, pref, prev_kind, p)))
            why_chosen = "only clean candidate" if len(clean) == 1 else "lowest cost"
            if not chosen.rough:
                break
            exact = evaluate(chosen.m, chosen.pinned, False)  # a rough winner: solved again at the settings
            done[done.index(chosen)] = exact
            clean = [e for e in done if e.ok and not e.hits]
        if not clean:
            solved = [e for e in done if e.ok]
            if not solved:
                e0 = done[0]
                self._remember(key, obs, e0.m, False, pl)
                info = self._info(key, e0, done, rejected, "no candidate solved", False, unavoidable, blockers)
                return Chosen(e0.qa, e0.qp, e0.res, info)
            chosen = min(
                solved,
                key=lambda e: (sum(1 for i in e.hits if i not in unavoidable), e.impact_mps, e.cost),
            )
            least_harm = True
            why_chosen = "least harm: every candidate collides"
            if not chosen.pinned:
                again = self._evaluate(pl, st, obs, qa, chosen.m, no_accel, True, tail)
                if not again.ok and chosen.rough:  # (the rough solution is not what the plan is made of)
                    again = evaluate(chosen.m, False, False)
                if again.ok:
                    done[done.index(chosen)] = chosen = again
        for e in done:
            if e is not chosen:
                rejected.setdefault(e.m.kind, "collides" if e.hits or not e.ok else "costlier")
                if not e.ok:
                    rejected[e.m.kind] = "infeasible"
        self._remember(key, obs, chosen.m, not chosen.hits and chosen.road_m <= ROAD_TOL_M, pl)
        self._last = (st, done, chosen)
        info = self._info(key, chosen, done, rejected, why_chosen, least_harm, unavoidable, blockers)
        return Chosen(chosen.qa, chosen.qp, chosen.res, info)

    # ------------------------------------------------------------------ pieces
    @staticmethod
    def _lane_group(obs: StepObstacles, i0: int) -> list[int]:
        """The obstacles to decide on together with sel[i0]: those needing a decision whose lateral spans
        overlap its one (a queue in its lane)."""
        a = obs.sel[i0]
        lo, hi = a.proj.e_y - 0.5 * a.obstacle.width, a.proj.e_y + 0.5 * a.obstacle.width
        out = [i0]
        for i in obs.decide[1:]:
            b = obs.sel[i]
            if b.proj.e_y + 0.5 * b.obstacle.width > lo and b.proj.e_y - 0.5 * b.obstacle.width < hi:
                out.append(i)
        return out

    @staticmethod
    def _screen(
        pl: NominalMPC,
        st: Step,
        obs: StepObstacles,
        first: Selected,
        group: list[int],
        sd: int,
        ha0: float,
        hc0: float,
        ds: float,
        v_ob: float,
        also_skip: set[str],
        incumbent: bool = False,
    ) -> tuple[str | None, str | None, float]:
        """(None, None, t_end) when a pass on side sd is worth a QP, else (reason, blocker id, t_end): can the
        ego still get to that side before it reaches the obstacle, and is there room in the band beside it
        over the pass window (which ends t_end [s] from now)."""
        p, veh = pl.p, pl.vehicle
        pr = first.proj
        vx, ey0 = float(st.xi0[2]), obs.ey0
        half_w = 0.5 * veh.width_m
        # reach: sideways by (h_across - the offset the ego already has) before its CG is h_along from the
        # obstacle's centre, from its heading, turning at the tightest curvature the steering bound allows
        # (small angles)
        t_pass = (ds + first.radius_m + ha0) / max(vx - v_ob, MIN_CLOSING_MPS)
        t_end = min(p.pass_window_max_s, max(t_pass, 0.0))
        need = hc0 - sd * (ey0 - pr.e_y)
        x = ds - ha0
        if need > REACH_TOL_M:
            if x <= 0.0:
                return "cannot_reach", None, t_end
            # the ego's own travel until its CG is there: x against a stopped obstacle, more against one that
            # moves on (none at all when it moves away as fast)
            closing = vx - v_ob
            if v_ob < MOVING_MPS:
                travel = x
            else:
                travel = x * vx / closing if closing > 1e-6 else math.inf
            # sideways over that travel: along the ego's heading relative to the road and its side slip on the
            # steering bound (the kinematic model's beta = lr / L delta), plus the tightest turn
            # (the QP's bound at this speed: the lateral-acceleration cap is far below the planner's
            # low-speed bound at motorway speeds)
            d_max = min(pl.obstacle_rows.steer_bound_rad, st.d_max)
            heading = sd * float(st.xi0[3] - st.rpsi[0]) + veh.lr_m / veh.wheelbase_m * d_max
            reach = travel * heading + 0.5 * travel * travel * d_max / veh.wheelbase_m
            if math.isfinite(travel) and reach < need - REACH_TOL_M:
                return "cannot_reach", None, t_end
        # room: the band beside the obstacle that its FCC/RCC lines leave, out to the road edge
        lw = float(np.interp(pr.s, obs.ref.s, obs.ref.left_width))
        rw = float(np.interp(pr.s, obs.ref.s, obs.ref.right_width))
        w = pass_offset(ha0, hc0, first.radius_m, p.lateral_safety_w_m)
        m = p.lateral_margin_m
        if sd > 0:
            band = LateralBand(pr.e_y + w - half_w - m, lw - p.road_margin_m + m)
            move = band.lo_m + m - (ey0 + half_w)
        else:
            band = LateralBand(-rw + p.road_margin_m - m, pr.e_y - w + half_w + m)
            move = (ey0 - half_w) - (band.hi_m - m)
        a_lat = p.max_lat_accel_frac * st.mu * G_MPS2
        t_enter = math.sqrt(2.0 * max(move, 0.0) / a_lat)
        skip = {obs.sel[i].obstacle.id for i in group} | also_skip
        users = [u for u in obs.users if u.id not in skip]
        # the ego's reach both ways along the road, as the rows' inflated boxes have it (h_along)
        reach = max(veh.cg_to_front_bumper_m, veh.length_m - veh.cg_to_front_bumper_m)
        # against the cars ahead in the band: a pass taken up anew must have room also if the ego speeds up
        # towards v_ref; the one under way keeps it while the ego may slow down behind them and still pass
        # the obstacle (hysteresis: the room check does not chatter at its edge); against those behind: the
        # ego's speed
        v_top = max(min(float(np.max(qa_ref_speeds(pl, st))), vx + st.a_max * t_end), vx)
        v_slow = min(vx, max(v_ob + MIN_CLOSING_MPS, 0.0))
        ego = EgoOnRoad(st.s0, ey0, vx, 2.0 * reach, veh.width_m, reach, v_slow if incumbent else v_top, vx)
        verdict = room_in_band(
            band,
            users,
            ego,
            RoomWindow(t_enter, max(t_enter, t_end), pr.s + first.radius_m + ha0),  # the pass ends R past it
            RoomMargins.of(p),
        )
        if verdict.free:
            return None, None, t_end
        return _room_reason(verdict.reason), verdict.blocker, t_end

    def _evaluate(
        self,
        pl: NominalMPC,
        st: Step,
        obs: StepObstacles,
        qa: dict[str, Any],
        m: Manoeuvre,
        no_accel: bool,
        pin: bool,
        tail: tuple[float, float],
        rough: bool = False,
    ) -> Evaluated:
        """Rows, bounds and QP of candidate m; its solution's costs (`_tail_cost` added) and predicted
        contacts. tail: (steps after the horizon to the end of the pass window, the obstacle's speed)."""
        hp, act = qa["hp"], qa["hp_active"]
        # the rows already hold the decisions of the previous choice: only the others are built anew
        changed = [obs.sel[i]._replace(decision=d) for i, d in m.modes if obs.sel[i].decision != d]
        if changed:
            hp, act = hp.copy(), act.copy()
            tmp, tmp_act = np.zeros_like(st.hp), np.zeros_like(st.active)
            pl.obstacle_rows.halfplanes(obs.hz, obs.ref, changed, tmp, tmp_act)
            # (rows from stop_row0 on hold the step's stop lines when every slot was taken: they stay)
            keep = [j for j, c in enumerate(changed) if c.row < pl.stop_row0]
            rows = [changed[j].row for j in keep]
            r = tmp[:, rows]
            r[..., 2] -= pl._row_tightening(r[..., 0], r[..., 1])
            hp[:, rows], act[:, rows] = r, tmp_act[:, rows]
        qc = dict(qa, hp=hp, hp_active=act)
        if m.target_ey_m is not None:
            ref = qa["ref"].copy()
            rpsi = st.rpsi[1:]
            ref[:, 0] -= m.target_ey_m * np.sin(rpsi)
            ref[:, 1] += m.target_ey_m * np.cos(rpsi)
            qc["ref"] = ref
        if no_accel or pin:
            lo, hi = qa["u_lo"].copy(), qa["u_hi"].copy()
            # a_x <= 0, or the hair that holds the hard row v_k >= 0 against the model's affine speed term
            # (v_k+1 = v_k + ts a_x + c_k: an estimated longitudinal disturbance or a linearisation offset
            # c_k < 0 makes a_x <= 0 infeasible at standstill)
            a_cap = np.zeros(pl.horizon)
            if qa.get("affine") is not None:
                a_cap = np.maximum(-np.asarray(qa["affine"])[:, 2] / pl.p.ts_s, 0.0)
            hi[:, 1] = np.minimum(hi[:, 1], a_cap)
            if pin:
                # a_x at the braking bound while the ego still moves (v_k >= 0 is a hard row): steps k with
                # v_0 + a_min ts (k + 1) >= 0
                a_min = float(lo[0, 1])
                k = int(math.floor(float(st.xi0[2]) / (-a_min * pl.p.ts_s))) if a_min < 0.0 else 0
                k = min(max(k, 0), pl.horizon)
                hi[:k, 1] = lo[:k, 1]
            qc["u_lo"], qc["u_hi"] = lo, hi
        qp = self.qp(m.kind if not pin else m.kind + "!", rough)
        moving = float(st.xi0[2]) > MOVING_MPS  # (at standstill the held stay-behind QP is easy for OSQP)
        _, res = self._run(pl, qp, qc, st, behind=m.side == 0 and not rough and moving)
        if rough and res.status != "solved":  # not within the rough settings: at the planner's own
            rough = False
            qp = self.qp(m.kind if not pin else m.kind + "!")
            _, res = self._run(pl, qp, qc, st, behind=m.side == 0 and moving)
        e = Evaluated(m, qc, qp, res, pinned=pin, rough=rough)
        if not e.ok or res.x is None:
            return e
        track, e.slack_cost = qp.objective(res.x)
        _, xi, slack = qp.unpack(res.x)
        e.road_m = float(max(slack[:, 0].max(), 0.0))
        e.cost = track + e.slack_cost + self._tail_cost(pl, st, qc, m, xi, *tail)
        poses = obs.poses
        if poses is None:
            return e
        veh = pl.vehicle
        J = len(obs.sel)
        hit = overlaps(
            xi[:, 0],
            xi[:, 1],
            xi[:, 3],
            veh.length_m,
            veh.width_m,
            veh.cg_to_front_bumper_m - 0.5 * veh.length_m,
            poses[0],
            poses[1],
            poses[2],
            np.array([s.obstacle.length for s in obs.sel]),
            np.array([s.obstacle.width for s in obs.sel]),
        )
        for j in range(J):
            ks = np.flatnonzero(hit[j])
            if ks.size:
                s = obs.sel[j]
                e.hits[s.obstacle.id] = int(ks[0]) + 1
                if any(obs.sel[i].obstacle.id == s.obstacle.id for i, _ in m.modes) or j in obs.decide:
                    v_along = along_road_speed(s.obstacle.v, s.proj.e_psi)
                    e.impact_mps = max(e.impact_mps, float(xi[ks[0], 2]) - v_along)
        # after the horizon: an obstacle the candidate stays behind that the ego can no longer stop for from
        # its terminal state at the braking bound (the horizon can end before the contact)
        a_brake = -float(qc["u_lo"][-1, 1])
        c, sn = math.cos(st.rpsi[-1]), math.sin(st.rpsi[-1])
        for i, d in m.modes:
            s = obs.sel[i]
            if d.mode != "behind" or s.obstacle.id in e.hits or a_brake <= 0.0:
                continue
            ahead = (poses[0][i, -1] - xi[-1, 0]) * c + (poses[1][i, -1] - xi[-1, 1]) * sn
            gap_n = ahead - 0.5 * s.obstacle.length - veh.cg_to_front_bumper_m
            v_rel = float(xi[-1, 2]) - along_road_speed(s.obstacle.v, s.proj.e_psi)
            if v_rel > 0.0 and gap_n < v_rel * v_rel / (2.0 * a_brake):
                e.hits[s.obstacle.id] = pl.horizon + 1
                e.impact_mps = max(e.impact_mps, math.sqrt(max(v_rel * v_rel - 2.0 * a_brake * max(gap_n, 0.0), 0.0)))
        return e

    @staticmethod
    def _tail_cost(
        pl: NominalMPC, st: Step, qa: dict[str, Any], m: Manoeuvre, xi: np.ndarray, steps: float, v_ob: float
    ) -> float:
        """The stage cost (label cost:Nom, speed and lateral terms) over the steps from the horizon's end to
        the end of the pass window, of how each candidate goes on: the candidates are compared over the
        same time, not only over the horizon, which at low speed ends before "behind" has to stop. Behind:
        at the obstacle's speed (stopped behind a stopped car), in lane; a pass: at its terminal lateral
        offset from the reference, speeding up from its terminal speed to v_ref at the traction bound."""
        if steps <= 0.0:
            return 0.0
        p = pl.p
        v_ref = float(qa["ref"][-1, 2])
        if m.side == 0:
            return steps * p.q_v * (v_ob - v_ref) ** 2
        c, s = math.cos(st.rpsi[-1]), math.sin(st.rpsi[-1])
        e_y = -s * (xi[-1, 0] - st.rx[-1]) + c * (xi[-1, 1] - st.ry[-1])
        # from its terminal speed towards v_ref at the traction bound
        t = p.ts_s * np.arange(1, int(math.ceil(steps)) + 1)
        v = np.minimum(float(xi[-1, 2]) + st.a_max * t, max(v_ref, float(xi[-1, 2])))
        return float(np.sum(p.q_v * (v - v_ref) ** 2)) + steps * p.q_ey * float(e_y) ** 2

    def _warm(self, pl: NominalMPC, qp: TrackingQP, st: Step) -> np.ndarray | None:
        """The QP's own solution of the previous step shifted by one step and moved into this step's frame
        (each candidate starts from its own last plan), else the planner's warm start."""
        last = self._last_z.get(id(qp))
        if last is None or last[0] != self._step - 1:
            return pl._warm_start(st)
        _, frame, z = last
        u, xi, _ = qp.unpack(z)
        gx, gy = frame.to_global(xi[:, 0], xi[:, 1])
        lx, ly = st.frame.to_local(gx, gy)
        xi[:, 0], xi[:, 1], xi[:, 3] = lx, ly, xi[:, 3] + frame.th - st.frame.th
        xi_w = np.empty_like(xi)
        xi_w[:-1] = xi[1:]
        xi_w[-1] = 2.0 * xi[-1] - xi[-2] if xi.shape[0] > 1 else xi[-1]
        u_w = np.empty_like(u)
        u_w[:-1], u_w[-1] = u[1:], u[-1]
        return qp.pack(u_w, xi_w, 0.0)

    def _run(
        self, pl: NominalMPC, qp: TrackingQP, qa: dict[str, Any], st: Step, behind: bool = False
    ) -> tuple[TrackingQP, QPResult]:
        """One QP: update, solve from its warm start (`_warm`); the backup solver's calls counted. behind:
        a stay-behind QP goes to the backup solver first when there is one (BEHIND_ON_BACKUP)."""
        qp.update(**qa)
        b0, r0 = qp.backup_solves, qp.backup_rescues
        warm = self._warm(pl, qp, st) if qp is not self._pool["lane"] else pl._warm_start(st)
        res = qp.solve(warm, backup_first=True) if behind and BEHIND_ON_BACKUP else qp.solve(warm)
        pl.counters["qp_backup_solves"] += qp.backup_solves - b0
        pl.counters["qp_backup_rescues"] += qp.backup_rescues - r0
        pl.counters["qp_solves"] = pl.counters.get("qp_solves", 0) + 1
        if res.status == "solved" and res.x is not None:
            self._last_z[id(qp)] = (self._step, st.frame, res.x)
        return qp, res

    def _score(self, e: Evaluated, pref: int, prev_kind: str, p: Any) -> float:
        s = e.cost
        if e.m.side == -pref:
            s *= 1.0 + p.off_side_cost
        if e.m.kind == prev_kind:
            s *= 1.0 - p.decision_hysteresis
        return s

    def _remember(self, key: str, obs: StepObstacles, m: Manoeuvre, clean: bool, pl: NominalMPC) -> None:
        """The choice per obstacle: the rows of the next step start from it (obstacle_rows.sides)."""
        self._prev[key] = (m.kind, clean)
        for i, d in m.modes:
            ob = obs.sel[i].obstacle
            pl.obstacle_rows.sides[ob.id or f"#{obs.sel[i].row - 2}"] = d

    @staticmethod
    def _info(
        key: str,
        chosen: Evaluated,
        done: list[Evaluated],
        rejected: dict[str, str],
        why: str,
        least_harm: bool,
        unavoidable: set[str],
        blockers: dict[str, str],
    ) -> dict[str, Any]:
        return {
            "obstacle": key,
            "chosen": chosen.m.kind,
            "why": why,
            "least_harm": least_harm,
            "unavoidable": sorted(unavoidable) if least_harm else [],
            "candidates": {
                e.m.kind: {
                    "status": e.res.status,
                    "cost": round(e.cost, 3) if math.isfinite(e.cost) else None,
                    "collides": sorted(e.hits),
                    "pinned_braking": e.pinned,
                    "iterations": e.res.iterations,
                    "road_slack_m": round(e.road_m, 3),
                }
                for e in done
            },
            "rejected": dict(rejected),
            "blockers": dict(blockers),
            "qps": len(done),
        }
