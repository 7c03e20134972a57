"""Room in a lateral band of the road over a time window: may the ego move there now?

One pure function, `room_in_band`, for every manoeuvre that puts the ego into another part of the road for a
while: passing an obstacle (the band beside it, for as long as the pass lasts: mpc/candidates.py) and a lane
change of the road model (the target lane, until the change is done: bridge/road/driver.py), both with the
clearances of `RoomMargins.of` the planner's settings. Everything is in road coordinates on the reference:
arc length s (the CG's for the ego, the centre's for the others) and the lateral offset e_y (left positive),
speeds along the road. The road users move at constant speed along the road over the window, the ego at the
manoeuvre's speed (`EgoOnRoad.v_mps`).

A road user blocks the band when both hold:
  * laterally: its footprint [e_y - w/2, e_y + w/2] reaches into the band so that no slot of the band
    left free by the blocking users is wide enough for the ego's width plus the lateral margin on each
    side (`RoomMargins.lateral_margin_m`, the constraints' clearance);
  * longitudinally: at some time t of [t_enter, t_end] (the ego in the band; for a user ahead that the ego
    catches up with before its CG reaches s_end, also later) the bumper gap between the two is below the
    gap the follower needs: `headway_s` times the follower's speed plus `min_gap_m`
    (the car behind must not have to brake for the ego cutting in; the ego must not cut in behind a car
    closer than its own headway). Relative motion is linear in t, so the test is an interval test.
The reason names the kind of conflict (`RoomReason`): a user overlapping the ego longitudinally now is
"alongside"; otherwise one behind is "closing" (coming up, or too close behind), one ahead is "ahead"
(within reach over the window, or too close ahead). A car beside the ego that pulls away so fast that it
is a headway ahead by the time the ego can be in the band (`t_enter_s`) does not block.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

from .errors import ConfigError
from .params import MPCParams

RoomReason = Literal["free", "too_narrow", "alongside", "closing", "ahead"]


@dataclass(frozen=True)
class LateralBand:
    """The part of the road the ego's footprint (with its margins) may use, as e_y bounds on the reference
    [m], lo < hi (for a lane change: the target lane's edges; for a pass: beside the obstacle, out to the
    road edge)."""

    lo_m: float
    hi_m: float

    def __post_init__(self) -> None:
        if not (math.isfinite(self.lo_m) and math.isfinite(self.hi_m)):
            raise ConfigError(f"LateralBand: bounds must be finite, got [{self.lo_m}, {self.hi_m}]")

    @property
    def width_m(self) -> float:
        return self.hi_m - self.lo_m


@dataclass(frozen=True)
class RoadUser:
    """Another road user projected on the reference: centre arc length s_m and offset e_y_m [m], speed
    along the road v_mps [m/s], footprint length and width [m]."""

    id: str
    s_m: float
    e_y_m: float
    v_mps: float
    length_m: float
    width_m: float


@dataclass(frozen=True)
class EgoOnRoad:
    """The ego projected on the reference: CG arc length s_m and offset e_y_m [m]; v_mps the speed it keeps
    over the manoeuvre [m/s], or, against the users ahead of it now, v_ahead_mps (e.g. the fastest it may
    get: a plan speeding up closes in sooner; or the slowest: it may follow a car ahead) and against those
    behind it, v_behind_mps (both tested for a user alongside now); footprint length, width and the CG's
    distance to the front bumper [m]."""

    s_m: float
    e_y_m: float
    v_mps: float
    length_m: float
    width_m: float
    cg_to_front_m: float
    v_ahead_mps: float | None = None  # the speed it closes in on users ahead with (None: v_mps)
    v_behind_mps: float | None = None  # the speed users behind close in on it at (None: v_mps)

    @property
    def rear_m(self) -> float:
        """CG to the rear bumper [m]."""
        return self.length_m - self.cg_to_front_m


@dataclass(frozen=True)
class RoomWindow:
    """When the ego is in the band [s]: from t_enter_s (the earliest it can get there) to t_end_s (the
    manoeuvre is over), both from now; and, optionally, where: until its CG reaches s_end_m [m] (a pass
    ends beyond the obstacle, however long that takes): a user ahead that the ego catches up with before
    then blocks too, also after t_end_s."""

    t_enter_s: float
    t_end_s: float
    s_end_m: float | None = None

    def __post_init__(self) -> None:
        if not (0.0 <= self.t_enter_s <= self.t_end_s and math.isfinite(self.t_end_s)):
            raise ConfigError(f"RoomWindow: need 0 <= t_enter <= t_end < inf, got [{self.t_enter_s}, {self.t_end_s}] s")


@dataclass(frozen=True)
class RoomMargins:
    """The clearances the constraints use: lateral_margin_m beside each footprint (MPCParams.
    lateral_margin_m), headway_s of the follower's speed plus min_gap_m between bumpers along the road."""

    lateral_margin_m: float
    headway_s: float
    min_gap_m: float = 0.0

    @classmethod
    def of(cls, mpc: MPCParams) -> RoomMargins:
        """The clearances of these planner settings (lateral_margin_m, behind_headway_s, room_min_gap_m):
        what a pass and a lane change of the road model both keep."""
        return cls(mpc.lateral_margin_m, mpc.behind_headway_s, mpc.room_min_gap_m)


@dataclass(frozen=True)
class RoomVerdict:
    """The answer: free, or why not (reason), which road user (blocker), when the conflict starts (t_s [s]
    from now) and the bumper gap then (gap_m [m], negative: overlapping along the road)."""

    free: bool
    reason: RoomReason
    blocker: str | None = None
    t_s: float | None = None
    gap_m: float | None = None


def _conflict(ego: EgoOnRoad, user: RoadUser, win: RoomWindow, mg: RoomMargins) -> tuple[float, float] | None:
    """The earliest `_conflict_at` with the ego's speed against that user: v_ahead for a user ahead of it
    now, v_behind for one behind, both for one alongside now."""
    va = ego.v_mps if ego.v_ahead_mps is None else ego.v_ahead_mps
    vb = ego.v_mps if ego.v_behind_mps is None else ego.v_behind_mps
    d0 = user.s_m - ego.s_m
    alongside = -(ego.rear_m + 0.5 * user.length_m) < d0 < ego.cg_to_front_m + 0.5 * user.length_m
    speeds = {va, vb} if alongside else ({va} if d0 > 0.0 else {vb})
    found = [h for h in (_conflict_at(ego, v, user, win, mg) for v in speeds) if h is not None]
    return min(found) if found else None


def _conflict_at(
    ego: EgoOnRoad, v_ego: float, user: RoadUser, win: RoomWindow, mg: RoomMargins
) -> tuple[float, float] | None:
    """(t, bumper gap at t) of the first time in the window at which `user` is too close to the ego (at
    speed v_ego) along the road, or None. d(t) = s_user - s_ego = d0 + dv t; too close: -(rear + l/2 +
    need_behind) < d < front + l/2 + need_ahead, with need_behind the user's headway (it follows) and
    need_ahead the ego's."""
    half = 0.5 * user.length_m
    lo = -(ego.rear_m + half + mg.headway_s * max(user.v_mps, 0.0) + mg.min_gap_m)
    hi = ego.cg_to_front_m + half + mg.headway_s * max(v_ego, 0.0) + mg.min_gap_m
    d0 = user.s_m - ego.s_m
    dv = user.v_mps - v_ego
    t0, t1 = win.t_enter_s, win.t_end_s
    if win.s_end_m is not None and d0 > 0.0 and dv < 0.0:  # a user ahead it catches up with before s_end
        t_catch = (hi - d0) / dv  # when d falls to hi (later than t1: no conflict within the time window)
        if t_catch > t1 and ego.s_m + v_ego * t_catch <= win.s_end_m:
            return t_catch, hi - ego.cg_to_front_m - half
    da, db = d0 + dv * t0, d0 + dv * t1
    if max(da, db) <= lo or min(da, db) >= hi:
        return None
    if lo < da < hi:
        t = t0
    else:  # enters the interval between t0 and t1: at the bound it crosses first
        bound = hi if da >= hi else lo
        t = t0 + (bound - da) / dv if dv != 0.0 else t0
    d = d0 + dv * t
    gap = d - ego.cg_to_front_m - half if d >= 0.0 else -d - ego.rear_m - half
    return t, gap


def _widest_slot(band: LateralBand, spans: Sequence[tuple[float, float]]) -> float:
    """The widest part of the band [m] that none of the (lo, hi) spans covers."""
    best, start = 0.0, band.lo_m
    for a, b in sorted(spans):
        if b <= start or a >= band.hi_m:
            continue
        best = max(best, a - start)
        start = max(start, b)
    return max(best, band.hi_m - start)


def room_in_band(
    band: LateralBand,
    users: Sequence[RoadUser],
    ego: EgoOnRoad,
    window: RoomWindow,
    margins: RoomMargins,
) -> RoomVerdict:
    """Whether the ego may be in `band` over `window` among `users` (module docstring). The users are
    the other road users near the manoeuvre (the one being passed, if any, left out by the caller)."""
    need = ego.width_m + 2.0 * margins.lateral_margin_m
    if band.width_m < need:
        return RoomVerdict(False, "too_narrow")
    hits: list[tuple[float, RoadUser, float]] = []
    for u in users:
        ulo, uhi = u.e_y_m - 0.5 * u.width_m, u.e_y_m + 0.5 * u.width_m
        if uhi <= band.lo_m or ulo >= band.hi_m:
            continue
        c = _conflict(ego, u, window, margins)
        if c is not None:
            hits.append((c[0], u, c[1]))
    if not hits:
        return RoomVerdict(True, "free")
    spans = [(u.e_y_m - 0.5 * u.width_m, u.e_y_m + 0.5 * u.width_m) for _, u, _ in hits]
    if _widest_slot(band, spans) >= need:
        return RoomVerdict(True, "free")
    t, first, gap = min(hits, key=lambda h: h[0])
    d0 = first.s_m - ego.s_m
    overlapping_now = -(ego.rear_m + 0.5 * first.length_m) < d0 < ego.cg_to_front_m + 0.5 * first.length_m
    reason: RoomReason = "alongside" if overlapping_now else ("closing" if d0 < 0.0 else "ahead")
    return RoomVerdict(False, reason, first.id, t, gap)
