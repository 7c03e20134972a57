"""Loss of control and road departures, watched every 10 ms tick: `LossOfControlMonitor`.

Four detectors, each on a physical threshold (not on what today's plant happens to do):

  sideslip        |beta| > beta_max(mu) = atan(0.02 mu g) for LOC_DWELL_S. Rajamani 2012, "Vehicle
                  Dynamics and Control", 2nd ed., sec. 8.5 (the bound of the side-slip angle a yaw-stability
                  controller keeps the car within, at the road's friction mu; beyond it the rear tyres are at
                  their peak lateral force and steering loses its authority over the yaw): 0.194 rad at
                  mu = 1, 0.078 rad at mu = 0.4.
  heading         |e_psi| > HEADING_MODEL_MAX_RAD = arccos(0.95) = 0.318 rad for LOC_DWELL_S: the
                  planner's model predicts in a frame aligned with the road at the ego with small heading
                  angles (paper label eq:Linear_MPC: x' = v, y' = v psi); beyond this angle its speed along
                  the road (v cos e_psi taken as v) is more than 5 % off and the prediction no longer holds
                  the vehicle.
  road_departure  a corner of the footprint beyond the road's left or right edge (the reference's drivable
                  width at the ego's station, the same corridor the road constraints use); every departure
                  is an episode: from the tick a corner leaves the road to the tick all four are back.
  weaving         a sustained lateral oscillation: WEAVE_SWINGS consecutive swings of the lateral offset e_y
                  between turning points, each of at least WEAVE_SWING_M and at most WEAVE_HALF_PERIOD_MAX_S
                  long. A pass and its return are two swings (three with an overshoot of a metre), a
                  deliberate lane change followed by lane keeping is one; four in a row are an oscillation.

The dwell: a threshold crossed for less than two planner periods (a transient, a measurement spike) is
not a loss of control. Below LOC_MIN_SPEED_MPS the side-slip and heading detectors are off (at walking
pace beta = atan(v_y / v_x) is ill-conditioned and a heading error cannot take the car far).

Every detection is an event with its time and place (x, y, station s, lateral offset e_y, the SUMO edge
and lane when the caller gives `lane_at`) and the ego's speed; the first one of the run is returned by
`tick()` once, and the engine starts the minimal-risk manoeuvre with it (bridge/failures.py). Detection
goes on after that: summary.json lists every departure and every onset (`summary()`).
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass

from ecas.ego_controller.params import G_MPS2, VehicleParams
from ecas.ego_controller.reference import Projection, Reference
from ecas.ego_controller.types import VehicleMeasurement

SIDESLIP_BOUND_COEF_S2PM = 0.02  # s^2/m: beta_max = atan(0.02 mu g) (Rajamani 2012, sec. 8.5)
HEADING_MODEL_MAX_RAD = math.acos(0.95)  # rad, 0.318: cos(e_psi) = 0.95, the small-angle model 5 % off
LOC_DWELL_S = 0.2  # s, two planner periods: how long a bound must be exceeded to count
LOC_MIN_SPEED_MPS = 1.0  # m/s, below this the side-slip and heading detectors are off
WEAVE_SWING_M = 1.0  # m, a swing: e_y from one turning point to the next; five times the lateral
#   wander of lane keeping (standard deviation of lateral position of sober drivers ~0.2 m, Verster &
#   Roth 2011, Int. J. Gen. Med. 4), below a lane change (one lane width, 3-5 m)
WEAVE_SWINGS = 4  # consecutive swings: two full periods of an oscillation
WEAVE_HALF_PERIOD_MAX_S = 4.0  # s, a longer swing is a deliberate lane change, not an oscillation
EVENT_LOG_MAX = 50  # events and departures listed one by one (all are counted)
KINDS = ("sideslip", "heading", "road_departure", "weaving")


def sideslip_bound_rad(mu: float) -> float:
    """beta_max(mu) = atan(0.02 mu g) [rad] (Rajamani 2012, sec. 8.5)."""
    return math.atan(SIDESLIP_BOUND_COEF_S2PM * max(mu, 0.0) * G_MPS2)


@dataclass(frozen=True)
class Place:
    """Where the ego was: CG position, station on the reference, lateral offset, SUMO edge and lane."""

    x_m: float
    y_m: float
    s_m: float
    ey_m: float
    edge: str | None
    lane: str | None


@dataclass(frozen=True)
class LocEvent:
    """One detection: its kind (KINDS), the measured value and the bound it crossed (unit), when and
    where (its dwell's start for sideslip and heading), the ego's speed."""

    kind: str
    t_s: float
    value: float
    bound: float
    unit: str
    speed_kmh: float
    place: Place

    def reason(self) -> str:
        """One line for summary.json's mrm_reason."""
        what = {
            "sideslip": f"side slip |beta| {self.value:.3f} rad above {self.bound:.3f} rad",
            "heading": f"heading error |e_psi| {self.value:.3f} rad above {self.bound:.3f} rad",
            "road_departure": f"footprint {self.value:.2f} m over the road edge",
            "weaving": f"weaving, {self.value:.0f} swings of >= {self.bound:g} m",
        }[self.kind]
        p = self.place
        lane = f", lane {p.lane}" if p.lane else ""
        return (
            f"loss of control ({self.kind}): {what} at t {self.t_s:.2f} s, s {p.s_m:.1f} m{lane}, "
            f"e_y {p.ey_m:+.2f} m, {self.speed_kmh:.0f} km/h"
        )

    def as_dict(self) -> dict:
        d = asdict(self)
        d.update(d.pop("place"))
        return d


@dataclass
class Departure:
    """One road departure: from the tick a footprint corner left the road to the tick all were back."""

    t_s: float
    side: str  # "left" or "right"
    speed_kmh: float
    place: Place
    t_end_s: float | None = None  # None: still off the road at the end of the run
    max_over_m: float = 0.0  # the farthest a corner got beyond the edge

    def as_dict(self) -> dict:
        d = asdict(self)
        d.update(d.pop("place"))
        return d


def collision_check_note(unseen: dict[str, float | None], sublane: bool | None) -> str | None:
    """The summary's note when SUMO reported collisions with the ego that the footprint check did not see
    (unseen: the other vehicle -> the smallest footprint gap to it [m], None: never within the
    perception range), or None. SUMO checks collisions per lane: without its sublane model the ego is
    mapped to one lane at a time, so a car in the lane the ego is leaving or entering can be "hit"
    metres away; the footprint check is the project's primary one (ARCHITECTURE)."""
    if not unseen:
        return None
    items = ", ".join(
        f"{vid} (min footprint gap {g:.2f} m)" if g is not None else f"{vid} (never in perception range)"
        for vid, g in unseen.items()
    )
    n = len(unseen)
    head = (
        f"SUMO reported {n} collision{'s' if n > 1 else ''} with the ego that the footprint check did not see: {items}"
    )
    if sublane:
        return f"{head}; SUMO's sublane model was on (its lateral resolution may be coarser than the footprints)"
    return (
        f"{head}; SUMO's collision check is per lane without its sublane model: run with "
        f'[sumo] options = ["--lateral-resolution", "0.8"] (a .sumocfg: <lateral-resolution value="0.8"/>) '
        f"for SUMO to check the lateral overlap"
    )


class LanePlaces:
    """Station -> SUMO lane id along the reference (`lane_at` of the monitor): the lane of the last
    reference point at or before s."""

    def __init__(self, s_m: Sequence[float], lane_ids: Sequence[str]):
        self.s = list(map(float, s_m))
        self.ids = list(lane_ids)

    def __call__(self, s: float) -> str | None:
        i = bisect.bisect_right(self.s, s) - 1
        return self.ids[min(max(i, 0), len(self.ids) - 1)] if self.ids else None


class _Dwell:
    """A bound exceeded continuously: the onset's time, place and the peak value so far."""

    __slots__ = ("t0", "peak", "place", "speed", "reported")

    def __init__(self) -> None:
        self.t0: float | None = None
        self.peak = 0.0
        self.place: Place | None = None
        self.speed = 0.0
        self.reported = False


class LossOfControlMonitor:
    """The four detectors of the module docstring, fed once per 10 ms tick."""

    def __init__(
        self, ref: Reference, vehicle: VehicleParams, lane_at: Callable[[float], str | None] | None = None
    ) -> None:
        self.lane_at = lane_at
        v = vehicle
        front = v.cg_to_front_bumper_m
        rear = v.length_m - front
        hw = 0.5 * v.width_m
        self._corners = ((front, hw), (front, -hw), (-rear, hw), (-rear, -hw))  # body frame, from the CG
        self.set_reference(ref)
        self._beta, self._psi = _Dwell(), _Dwell()
        self.events: list[LocEvent] = []  # onsets of sideslip, heading, weaving (the first EVENT_LOG_MAX)
        self.counts = dict.fromkeys(KINDS, 0)
        self.departures: list[Departure] = []
        self._off: Departure | None = None
        self.first: LocEvent | None = None
        self.max_over_m = 0.0
        # weaving: turning points of e_y with hysteresis WEAVE_SWING_M
        self._dir = 0  # +1 rising, -1 falling, 0 not known yet
        self._hi = self._lo = math.nan
        self._hi_t = self._lo_t = 0.0
        self._turn_t: float | None = None  # the last turning point's time
        self._streak = 0  # consecutive swings within WEAVE_HALF_PERIOD_MAX_S
        self.max_swings = 0
        self.weaving_episodes = 0
        self._weaving = False

    def set_reference(self, ref: Reference) -> None:
        """The reference (its drivable widths) from now on: the road model rebuilds it for a lane change."""
        self.ref = ref
        self._s0, self._ds, self._n = float(ref.s[0]), float(ref.s[1] - ref.s[0]), int(ref.s.size)
        self._lw, self._rw = ref.left_width.tolist(), ref.right_width.tolist()

    # ------------------------------------------------------------------ per tick
    def _place(self, meas: VehicleMeasurement, pr: Projection) -> Place:
        lane = self.lane_at(pr.s) if self.lane_at is not None else None
        edge = lane.rsplit("_", 1)[0] if lane else None
        return Place(meas.X, meas.Y, pr.s, pr.e_y, edge, lane)

    def _widths(self, s: float) -> tuple[float, float]:
        i = int((s - self._s0) / self._ds)
        i = min(max(i, 0), self._n - 1)
        return self._lw[i], self._rw[i]

    def _dwell(
        self, d: _Dwell, kind: str, value: float, bound: float, unit: str, t: float, meas, pr
    ) -> LocEvent | None:
        if not value > bound:
            d.t0, d.reported = None, False
            return None
        if d.t0 is None:
            d.t0, d.peak, d.place, d.speed = t, value, self._place(meas, pr), meas.vx * 3.6
        d.peak = max(d.peak, value)
        if d.reported or t - d.t0 < LOC_DWELL_S - 1e-9:
            return None
        d.reported = True
        assert d.place is not None
        return LocEvent(kind, d.t0, d.peak, bound, unit, d.speed, d.place)

    def _departure(self, t: float, meas: VehicleMeasurement, pr: Projection) -> LocEvent | None:
        lw, rw = self._widths(pr.s)
        se, ce = math.sin(pr.e_psi), math.cos(pr.e_psi)
        ey = pr.e_y
        hi = lo = ey
        for dx, dy in self._corners:  # the corners' lateral offsets from the reference (road frame at s)
            c = ey + dx * se + dy * ce
            hi = c if c > hi else hi
            lo = c if c < lo else lo
        over_l, over_r = hi - lw, -rw - lo
        over = over_l if over_l > over_r else over_r
        off = self._off
        if over <= 0.0:
            if off is not None:
                off.t_end_s = t
                self._off = None
            return None
        if over > self.max_over_m:
            self.max_over_m = over
        if off is not None:
            off.max_over_m = max(off.max_over_m, over)
            return None
        side = "left" if over_l >= over_r else "right"
        place = self._place(meas, pr)
        self._off = dep = Departure(t, side, meas.vx * 3.6, place, None, over)
        self.counts["road_departure"] += 1
        if len(self.departures) < EVENT_LOG_MAX:
            self.departures.append(dep)
        return LocEvent("road_departure", t, over, 0.0, "m", dep.speed_kmh, place)

    def _weave(self, t: float, meas: VehicleMeasurement, pr: Projection) -> LocEvent | None:
        e, h = pr.e_y, WEAVE_SWING_M
        turn_t = None
        if self._dir == 0:
            if not e <= self._hi:  # (NaN at the start)
                self._hi, self._hi_t = e, t
            if not e >= self._lo:
                self._lo, self._lo_t = e, t
            if e - self._lo >= h:
                turn_t, self._dir, self._hi, self._hi_t = self._lo_t, 1, e, t
            elif self._hi - e >= h:
                turn_t, self._dir, self._lo, self._lo_t = self._hi_t, -1, e, t
        elif self._dir == 1:
            if e > self._hi:
                self._hi, self._hi_t = e, t
            if self._hi - e >= h:
                turn_t, self._dir, self._lo, self._lo_t = self._hi_t, -1, e, t
        else:
            if e < self._lo:
                self._lo, self._lo_t = e, t
            if e - self._lo >= h:
                turn_t, self._dir, self._hi, self._hi_t = self._lo_t, 1, e, t
        if turn_t is None:
            if self._turn_t is not None and t - self._turn_t > WEAVE_HALF_PERIOD_MAX_S and self._streak:
                self._streak, self._weaving = 0, False  # no turn for a half period: the oscillation is over
            return None
        prev, self._turn_t = self._turn_t, turn_t
        if prev is None:
            return None
        if turn_t - prev <= WEAVE_HALF_PERIOD_MAX_S:
            self._streak += 1
        else:
            self._streak, self._weaving = 0, False
        self.max_swings = max(self.max_swings, self._streak)
        if self._streak < WEAVE_SWINGS or self._weaving:
            return None
        self._weaving = True
        self.weaving_episodes += 1
        return LocEvent(
            "weaving", t, float(self._streak), WEAVE_SWING_M, "swings", meas.vx * 3.6, self._place(meas, pr)
        )

    def tick(self, t: float, meas: VehicleMeasurement, pr: Projection, mu: float) -> list[LocEvent]:
        """Feed one tick (time t [s], the plant's measurement, its projection on the reference, the road's
        friction under the ego). Returns this tick's new detections (the first of the run starts the MRM,
        bridge/failures.py)."""
        found: list[LocEvent] = []
        if abs(meas.vx) >= LOC_MIN_SPEED_MPS:
            ev = self._dwell(self._beta, "sideslip", abs(meas.beta), sideslip_bound_rad(mu), "rad", t, meas, pr)
            if ev is not None:
                found.append(ev)
            ev = self._dwell(self._psi, "heading", abs(pr.e_psi), HEADING_MODEL_MAX_RAD, "rad", t, meas, pr)
            if ev is not None:
                found.append(ev)
        else:
            self._beta.t0 = self._psi.t0 = None
        dep = self._departure(t, meas, pr)
        if dep is not None:
            found.append(dep)
        ev = self._weave(t, meas, pr)
        if ev is not None:
            found.append(ev)
        for ev in found:
            if ev.kind != "road_departure":
                self.counts[ev.kind] += 1
                if len(self.events) < EVENT_LOG_MAX:
                    self.events.append(ev)
        if found and self.first is None:
            self.first = found[0]
        return found

    # ------------------------------------------------------------------ results
    def summary(self) -> dict:
        """The monitor's part of summary.json (bridge/summary.py: the loss_of_control fields)."""
        return {
            "loss_of_control": self.first.as_dict() if self.first is not None else None,
            "loss_of_control_counts": dict(self.counts),
            "loss_of_control_events": [e.as_dict() for e in self.events],
            "road_departures": [d.as_dict() for d in self.departures],
            "max_road_overshoot_m": self.max_over_m,
            "weaving_episodes": self.weaving_episodes,
            "max_weaving_swings": self.max_swings,
        }
