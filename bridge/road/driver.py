"""The road's decisions of each planner period: stop lines, forced lane changes waiting for a gap,
and whether the ego is stuck.

Signals: the state of the ego's own connection (bridge.sumo.junctions). Red and red-yellow: a stop
line at the end of the incoming lane. Yellow: a stop line when the ego can still stop comfortably
before it (v^2 / 2b with the comfortable deceleration of ego_controller/speed_profile), else it goes
on, and that decision holds for this junction.

Right of way: where the ego's connection has no priority (SUMO link state m minor, = equal, s stop,
w all-way stop, or a link without hasPrio), it yields to the vehicles on the lanes with right of way
whose arrival falls into the time the ego needs to clear the junction, plus a gap; at a stop sign it
stands at the line first. Where it has priority it still waits for vehicles already crossing, and for
ones approaching the crossing lanes that can no longer stop (SUMO's drivers do not anticipate the
moved ego).

Forced lane changes: before a change of the lane plan starts, the target lane needs room by the rule of a
pass (`lane_change_room`: ecas.ego_controller.room over the change's LANE_CHANGE_TIME_S, with the planner's
clearances: every road user in the target lane, alongside, ahead, behind and closing, at its predicted
position, keeps the follower's headway from the ego's footprint). Without room the change slides ahead with
the ego, up to its latest start; there the ego waits at a stop line in its lane, and the change starts from
where it stands once a gap comes.

Stuck: standing for STUCK_AFTER_S with no stop line, no vehicle close ahead and no change waiting ends
the run ("stuck").
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from ecas.ego_controller.mpc.obstacle_rows import along_road_speed
from ecas.ego_controller.mpc.road_targets import STOP_MARGIN_M
from ecas.ego_controller.params import MPCParams, VehicleParams
from ecas.ego_controller.reference import Reference
from ecas.ego_controller.room import (
    EgoOnRoad,
    LateralBand,
    RoadUser,
    RoomMargins,
    RoomVerdict,
    RoomWindow,
    room_in_band,
)
from ecas.ego_controller.speed_profile import COMFORT_DECEL_MPS2
from ecas.ego_controller.types import Obstacle, StopLine

from .facts import LinkFacts
from .model import LANE_CHANGE_TIME_S, RoadModel

LOOKAHEAD_M = 150.0  # m, junctions and changes this far ahead of the ego's front are considered
YIELD_GAP_S = 1.5  # s, margin between a priority vehicle's arrival and the ego clearing its path
CROSS_ACCEL_MPS2 = 2.0  # m/s^2, the ego's acceleration through a junction it enters from low speed
#                        (MPCParams.max_ax_mps2)
FOE_DECEL_MPS2 = 3.0  # m/s^2, a foe closer to the junction than its stopping distance at this is committed
STOP_SIGN_HOLD_S = 1.0  # s, standing time at a stop sign before the ego may go
INSIDE_M = 1.0  # m, the ego's front this far past a junction's entry has entered it (committed)
FOE_WAITING_S = 5.0  # s, a foe with priority standing at its line this long waits for someone else (the major
#                     road, a pedestrian): the ego no longer waits for it (deadlock breaking, as drivers do)
CHANGE_GATE_S = 3.0  # s, a change's room is checked this long before its start
REPLAN_STEP_M = 10.0  # m, a waiting change slides ahead in steps of at least this
STANDING_MPS = 0.2  # m/s
STUCK_AFTER_S = 20.0  # s
CLOSE_AHEAD_M = 25.0  # m, a vehicle this close ahead in the ego's lane explains standing
NO_PRIORITY_STATES = frozenset("m=sw")


class JunctionView(Protocol):
    """What the driver asks the world about junctions (bridge.sumo.junctions.JunctionQueries)."""

    def signal(self, from_lane: str, to_lane: str) -> tuple[str, int] | None: ...

    def signal_state(self, tls: str, index: int) -> str: ...

    def foes(self, from_lane: str, to_lane: str, via: Sequence[str], exclude: Sequence[str]) -> list: ...

    def prepare(self, from_lane: str, to_lane: str, via: Sequence[str]) -> None: ...


def lane_change_room(
    lane_centre_m: float, lane_width_m: float, users: Sequence[RoadUser], ego: EgoOnRoad, margins: RoomMargins
) -> RoomVerdict:
    """The room for a lane change into the lane whose centre is lane_centre_m (e_y on the reference) [m]:
    the band of that lane (at least the ego's width plus its lateral margins: a lane narrower than that
    still takes the ego) from now until the change is done (LANE_CHANGE_TIME_S), by the rule of a pass
    (ecas.ego_controller.room.room_in_band)."""
    half = 0.5 * max(lane_width_m, ego.width_m + 2.0 * margins.lateral_margin_m)
    band = LateralBand(lane_centre_m - half, lane_centre_m + half)
    return room_in_band(band, users, ego, RoomWindow(0.0, LANE_CHANGE_TIME_S), margins)


@dataclass(frozen=True)
class Junction:
    """A junction of the lane plan: the ego's connection and where it enters and leaves it [m]."""

    step: int
    link: LinkFacts
    s_entry: float
    s_exit: float
    stop_sign: bool
    s_wait: float | None  # the end of the first internal lane of a two-part turn: where SUMO's drivers wait
    #                       inside the junction for a gap in the oncoming flow (a permissive left turn)

    @property
    def has_priority(self) -> bool:
        return self.link.has_priority and self.link.state not in NO_PRIORITY_STATES


@dataclass
class RoadStep:
    """The road's answer for one planner period."""

    stops: list[StopLine]
    reference: Reference | None = None  # a new reference (a lane change moved), else None
    stuck: bool = False
    lane_change: int = 0  # the change in progress or due: +1 left, -1 right, 0 none
    waiting: str = ""  # why the ego waits, if it does ("red", "yield", "gap", ...)


@dataclass
class _ChangeState:
    released: bool = False  # the change's room was found (or it started): it is no longer held back
    waiting_stop: bool = False


@dataclass
class RoadDriver:
    """The road decisions of one ego (module docstring). junctions: None for a world without signals
    and foes (the analytic world)."""

    road: RoadModel
    junctions: JunctionView | None
    ego_id: str
    ego_length_m: float
    cg_to_front_m: float
    ego_width_m: float
    margins: RoomMargins  # the clearances of a lane change: the planner's (RoomMargins.of)
    _go_on_yellow: set[int] = field(default_factory=set)
    _stop_sign_since: dict[int, float] = field(default_factory=dict)
    _changes: dict[int, _ChangeState] = field(default_factory=dict)
    _standing_since: float | None = None
    _foe_standing: dict[str, float] = field(default_factory=dict)  # foe id -> since when it stands at its line
    _junctions: list[Junction] = field(default_factory=list)

    @classmethod
    def for_vehicle(
        cls, road: RoadModel, junctions: JunctionView | None, ego_id: str, vehicle: VehicleParams, mpc: MPCParams
    ) -> RoadDriver:
        """The driver of an ego of these dimensions, its lane changes judged with the planner's clearances."""
        return cls(
            road,
            junctions,
            ego_id,
            vehicle.length_m,
            vehicle.cg_to_front_bumper_m,
            vehicle.width_m,
            RoomMargins.of(mpc),
        )

    def __post_init__(self) -> None:
        self._junctions = self._find_junctions()
        if self.junctions is not None:
            for j in self._junctions:
                self.junctions.prepare(j.link.from_lane, j.link.to_lane, j.link.via)

    def _find_junctions(self) -> list[Junction]:
        g = self.road.geometry
        out = []
        steps = self.road.plan.steps
        for k, st in enumerate(steps):
            lk = st.link
            if lk is None:
                continue
            exit_lane = st.lanes[st.exit]
            s_in = g.s_at(exit_lane.id, exit_lane.length_m)
            s_out = g.s_at(lk.to_lane, 0.0)
            if s_in is None or s_out is None:
                continue
            s_wait = None
            if len(lk.via) >= 2:
                first = self.road.internal.get(lk.via[0])
                s_wait = g.s_at(lk.via[0], first.length_m) if first is not None else None
            out.append(Junction(k, lk, s_in, max(s_out, s_in), lk.state == "s" or lk.state == "w", s_wait))
        return out

    def lane_at(self, s_m: float) -> str:
        """The SUMO lane of the road's station s_m (the lane the reference lies in there)."""
        g = self.road.geometry
        i = int(np.clip(np.searchsorted(g.s, s_m), 0, len(g.lane_ids) - 1))
        return g.lane_ids[i]

    # ------------------------------------------------------------------ one period
    def period(
        self, t_s: float, s_cg: float, v_mps: float, ego_ey: float, obstacles: Sequence[Obstacle], ref: Reference
    ) -> RoadStep:
        s_front = s_cg + self.cg_to_front_m
        v = max(v_mps, 0.0)
        stops: list[StopLine] = []
        waiting = ""
        if self.junctions is not None:
            reach = s_front + max(LOOKAHEAD_M, v * v / (2.0 * COMFORT_DECEL_MPS2) + 20.0)
            for j in self._junctions:
                last = j.s_wait if j.s_wait is not None else j.s_entry
                if not (s_front < last and j.s_entry <= reach):
                    continue
                stop = self._junction_stop(j, t_s, s_front, v)
                if stop is not None:
                    stops.append(stop)
                    waiting = waiting or stop.reason
        new_ref, change_dir, gap_stop = self._changes_step(s_cg, v, obstacles, ref)
        if gap_stop is not None:
            stops.append(gap_stop)
            waiting = waiting or "gap"
        stuck = self._stuck(t_s, s_cg, v, ego_ey, obstacles, ref, bool(stops) or bool(waiting))
        return RoadStep(stops, new_ref, stuck, change_dir, waiting)

    # ------------------------------------------------------------------ junctions
    def _junction_stop(self, j: Junction, t_s: float, s_front: float, v: float) -> StopLine | None:
        """The stop line the ego must keep before junction j now (None when it may go on). Inside the
        junction (past its entry, before a two-part turn's waiting point) only yielding applies."""
        assert self.junctions is not None
        inside = s_front >= j.s_entry + INSIDE_M
        d = j.s_entry - s_front
        sig = self.junctions.signal(j.link.from_lane, j.link.to_lane)
        permissive = False
        if sig is not None:
            state = self.junctions.signal_state(*sig)
            committed = inside or j.step in self._go_on_yellow
            if state in "GgoO":
                self._go_on_yellow.discard(j.step)
            elif committed:
                pass  # entered, or went on at yellow: keep going
            elif state in "yY" and v * v / (2.0 * COMFORT_DECEL_MPS2) > d:
                self._go_on_yellow.add(j.step)  # cannot stop comfortably any more: go on
                committed = True
            else:
                return StopLine(j.s_entry, "yellow" if state in "yY" else "red")
            # G: major green; g: green that yields to the major flow (a permissive turn); off: the link's own
            priority = state == "G" or (state in "oO" and j.has_priority)
            permissive = state == "g"
        else:
            priority = j.has_priority
            if j.stop_sign and not inside:
                since = self._stop_sign_since.get(j.step)
                if since is None and v < STANDING_MPS and d < 3.0:
                    self._stop_sign_since[j.step] = since = t_s
                if since is None or t_s - since < STOP_SIGN_HOLD_S:
                    return StopLine(j.s_entry, "stop sign")
        # a permissive turn at a signal waits inside, at its waiting point (SUMO's drivers do, and the
        # oncoming flow stops at the phase's end); everywhere else the ego yields before the junction
        line = j.s_wait if permissive and j.s_wait is not None else j.s_entry
        if line <= s_front - INSIDE_M:
            return None  # past it: committed
        if not self._must_yield(j, max(line - s_front, 0.0), v, priority, t_s):
            return None
        # (an ego that crept up to the line holds where it is)
        return StopLine(max(line, s_front + STOP_MARGIN_M), "yield")

    def _time_to(self, d_m: float, v: float) -> float:
        """Time [s] to cover d_m from speed v, accelerating at CROSS_ACCEL_MPS2 when slower than needed."""
        d = max(d_m, 0.0)
        return (-v + math.sqrt(v * v + 2.0 * CROSS_ACCEL_MPS2 * d)) / CROSS_ACCEL_MPS2

    def _must_yield(self, j: Junction, d: float, v: float, priority: bool, t_s: float) -> bool:
        assert self.junctions is not None
        foes = self.junctions.foes(j.link.from_lane, j.link.to_lane, j.link.via, (self.ego_id,))
        standing = {f.id for f in foes if f.speed_mps < STANDING_MPS and f.dist_m > 0.0}
        for vid in list(self._foe_standing):
            if vid not in standing:
                del self._foe_standing[vid]
        for vid in standing:
            self._foe_standing.setdefault(vid, t_s)
        if not foes:
            return False
        t_in = self._time_to(d, v)
        # the ego has cleared a crossing path once its rear is past it: half-way through the junction on
        # average for a vehicle with right of way, all the way for one that may be anywhere in it
        length_j = j.s_exit - j.s_entry
        t_half = self._time_to(d + 0.5 * length_j + self.ego_length_m, v)
        t_out = self._time_to(d + length_j + self.ego_length_m, v)
        for f in foes:
            if f.dist_m <= 0.0:  # inside the junction on a crossing lane: moving, and not out of it before the
                # ego is in (a stopped one that stands in the ego's path is the planner's obstacle)
                if f.speed_mps > STANDING_MPS and (f.inside_left_m + f.length_m) / f.speed_mps > t_in:
                    return True
                continue
            if t_s - self._foe_standing.get(f.id, t_s) > FOE_WAITING_S:
                continue  # waiting at its line for someone else: it reacts once the ego is in the junction
            eta = f.dist_m / max(f.speed_mps, 0.1)
            committed = f.dist_m < f.speed_mps * f.speed_mps / (2.0 * FOE_DECEL_MPS2) + 3.0 and f.speed_mps > 1.0
            yields_to_it = f.has_priority and not priority
            if yields_to_it or committed:
                clear = (f.dist_m + f.length_m + 10.0) / max(f.speed_mps, 1.0)  # until it has crossed
                # a vehicle with right of way crosses the ego's path somewhere in the junction (half-way on
                # average); one that may not stop for the ego, anywhere in it
                t_clear = t_half if yields_to_it else t_out
                if eta < t_clear + YIELD_GAP_S and clear > t_in - YIELD_GAP_S:
                    return True
        return False

    # ------------------------------------------------------------------ lane changes
    def _room(
        self,
        s_cg: float,
        v: float,
        obstacles: Sequence[Obstacle],
        ref: Reference,
        lane_offset_m: float,
        lane_width_m: float,
    ) -> bool:
        """True when the target lane (its centre lane_offset_m from the reference, the ego's lane) has room
        for the change (`lane_change_room`)."""
        users = []
        for ob in obstacles:
            pr = ref.project(ob.x, ob.y, ob.psi, s_hint=s_cg, window_m=80.0)
            users.append(RoadUser(ob.id, pr.s, pr.e_y, along_road_speed(ob.v, pr.e_psi), ob.length, ob.width))
        ego = EgoOnRoad(s_cg, 0.0, v, self.ego_length_m, self.ego_width_m, self.cg_to_front_m)
        return lane_change_room(lane_offset_m, lane_width_m, users, ego, self.margins).free

    def _changes_step(self, s_cg: float, v: float, obstacles: Sequence[Obstacle], ref: Reference):
        """(new reference or None, direction of the change due, stop line while waiting for a gap)."""
        g = self.road.geometry
        s_front = s_cg + self.cg_to_front_m
        for ch in g.changes:
            if s_cg > ch.end_s:
                continue  # done
            state = self._changes.setdefault(ch.number, _ChangeState())
            if state.released or s_cg >= ch.start_s:
                state.released = True
                return None, ch.direction, None
            gate = ch.start_s - max(CHANGE_GATE_S * v, 10.0)
            if s_cg < gate:
                return None, 0, None
            lanes = self.road.plan.steps[[st.edge for st in self.road.plan.steps].index(ch.edge)].lanes
            w_from, w_to = lanes[ch.from_index].width_m, lanes[ch.to_index].width_m
            offset = ch.direction * 0.5 * (w_from + w_to)
            if self._room(s_cg, v, obstacles, ref, offset, w_to):
                state.released = True
                if state.waiting_stop:  # start from where the ego stands (a short change at low speed)
                    state.waiting_stop = False
                    return self._move(ch.number, s_cg - ch.start_s + 1.0, v), ch.direction, None
                return None, ch.direction, None
            # no room: slide the change ahead with the ego, up to its latest start
            length = ch.end_s - ch.start_s
            latest_start = ch.latest_end_s - length
            want = min(s_cg + max(CHANGE_GATE_S * v, 10.0), latest_start)
            new_ref = None
            if want - ch.start_s >= REPLAN_STEP_M or (want >= latest_start and ch.start_s < latest_start - 0.5):
                new_ref = self._move(ch.number, want - ch.start_s, v)
            if s_front >= latest_start - max(v * v / (2.0 * COMFORT_DECEL_MPS2), 0.0) - 15.0:
                state.waiting_stop = True
                return new_ref, ch.direction, StopLine(latest_start - 1.0, "gap")
            return new_ref, ch.direction, None
        return None, 0, None

    def _move(self, number: int, by_m: float, v: float) -> Reference:
        delays = dict(self.road.delays_m)
        delays[number] = delays.get(number, 0.0) + by_m
        self.road.rebuild(delays)
        self._junctions = self._find_junctions()
        return self.road.reference()

    # ------------------------------------------------------------------ stuck
    def _stuck(
        self,
        t_s: float,
        s_cg: float,
        v: float,
        ego_ey: float,
        obstacles: Sequence[Obstacle],
        ref: Reference,
        explained: bool,
    ) -> bool:
        if v >= STANDING_MPS or explained or self._blocked_ahead(s_cg, ego_ey, obstacles, ref):
            self._standing_since = None
            return False
        if self._standing_since is None:
            self._standing_since = t_s
        return t_s - self._standing_since >= STUCK_AFTER_S

    def _blocked_ahead(self, s_cg: float, ego_ey: float, obstacles: Sequence[Obstacle], ref: Reference) -> bool:
        for ob in obstacles:
            pr = ref.project(ob.x, ob.y, ob.psi, s_hint=s_cg, window_m=40.0)
            if (
                0.0 < pr.s - s_cg <= CLOSE_AHEAD_M + 0.5 * (ob.length + self.ego_length_m)
                and abs(pr.e_y - ego_ey) < 2.0
            ):
                return True
        return False
