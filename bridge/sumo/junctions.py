"""What the ego's road model asks SUMO about the junctions ahead: signal states and the vehicles it
must yield to (or watch) there.

Signals: a traffic light controls links by index (trafficlight.getControlledLinks: per index the
(incoming lane, outgoing lane, internal lane) it switches); the state of the ego's own connection is
the letter at that index of trafficlight.getRedYellowGreenState (G/g green, y/Y yellow, r red, u
red-yellow, o/O off). The lane-level route knows the ego's connection at every junction, so the state
is read for that link, not for the lane SUMO currently maps the ego to.

Foes: vehicle.getJunctionFoes gives nothing for a vehicle moved with moveToXY (the ego registers no
approach at SUMO's junctions), so they are found from the network: lane.getFoes(from, to) names the
lanes with right of way over the ego's connection, lane.getInternalFoes(via) the junction's internal
lanes that cross it. SUMO's own vehicles do not anticipate the moved ego either (they react once it
occupies the junction), so the road model also watches the vehicles approaching the crossing lanes.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any, NamedTuple

from .boundary import Boundary
from .network import SumoNetwork

GREEN_STATES = frozenset("GgoO")  # go (o/O: the signal is off, the link's own priority applies)


class Foe(NamedTuple):
    """A vehicle at a junction the ego is about to cross."""

    id: str
    dist_m: float  # to the junction along its lane (0: inside the junction)
    inside_left_m: float  # inside: what is left of its internal lane (0 when approaching)
    speed_mps: float
    has_priority: bool  # on a lane with right of way over the ego's connection
    length_m: float


class _ScanLane(NamedTuple):
    """A lane scanned for a connection's foes, with what is static about it."""

    lane: str
    inside: bool  # an internal junction lane
    priority: bool  # it has right of way over the connection
    length_m: float
    links: tuple[int, ...]  # its links that cross the connection (incoming lanes only)
    signals: tuple[tuple[str, int], ...] | None  # (traffic light, index) of each of those links; None: not
    # all of them are signalised (a vehicle there is then never held by a red)


class JunctionQueries:
    """Signal states and foes of the ego's connections, on one running simulation."""

    def __init__(self, api: Any, network: SumoNetwork) -> None:
        self._api = api
        self._network = network
        self._tls_of: dict[tuple[str, str], tuple[str, int]] | None = None
        self._scan: dict[tuple[str, str, tuple[str, ...]], tuple[_ScanLane, ...]] = {}
        self._incoming_of_internal: dict[str, str] = {}
        self._length_m: dict[str, float] = {}  # vehicle id -> length (SUMO's vehicle types keep it)

    def _tls_map(self) -> dict[tuple[str, str], tuple[str, int]]:
        if self._tls_of is None:
            out: dict[tuple[str, str], tuple[str, int]] = {}
            tl = self._api.trafficlight
            with Boundary(" (reading the traffic lights' controlled links)"):
                for tls in tl.getIDList():
                    for index, links in enumerate(tl.getControlledLinks(tls)):
                        for link in links:
                            if link:
                                out.setdefault((link[0], link[1]), (tls, index))
            self._tls_of = out
        return self._tls_of

    def signal(self, from_lane: str, to_lane: str) -> tuple[str, int] | None:
        """(traffic light id, link index) controlling the connection from_lane -> to_lane, or None."""
        return self._tls_map().get((from_lane, to_lane))

    def signal_state(self, tls: str, index: int) -> str:
        """The state letter of link `index` of traffic light `tls` now."""
        with Boundary(f" (reading traffic light {tls!r})"):
            state = self._api.trafficlight.getRedYellowGreenState(tls)
        return state[index] if 0 <= index < len(state) else "O"

    def _incoming_map(self) -> dict[str, str]:
        """internal lane -> the incoming lane whose connection runs through it (built once, lazily)."""
        if not self._incoming_of_internal:
            net = self._network
            for edge in net.edges:
                for i in range(net.n_lanes(edge)):
                    lane = f"{edge}_{i}"
                    for lk in net.lane(lane).links:
                        for via in net.internal_chain(lk.via):
                            self._incoming_of_internal.setdefault(via, lane)
        return self._incoming_of_internal

    def _scan_plan(self, from_lane: str, to_lane: str, via: Sequence[str]) -> tuple[_ScanLane, ...]:
        """The lanes to scan for the foes of a connection, with what is static about each (cached: the
        network does not change): the lanes with right of way (lane.getFoes), the crossing internal lanes
        (lane.getInternalFoes of the connection's internal lanes) and the incoming lanes feeding those;
        per incoming lane, the indices of its links that cross the connection (their signal decides
        whether a vehicle there stops)."""
        key = (from_lane, to_lane, tuple(via))
        plan = self._scan.get(key)
        if plan is not None:
            return plan
        api, net = self._api, self._network
        prio = tuple(dict.fromkeys(api.lane.getFoes(from_lane, to_lane)))
        crossing: list[str] = []
        for v in via:
            crossing.extend(api.lane.getInternalFoes(v))
        crossing_set = set(crossing)
        incoming = self._incoming_map()
        approach = tuple(dict.fromkeys(incoming[c] for c in crossing if c in incoming))
        out: list[_ScanLane] = []
        for lane in dict.fromkeys((*prio, *dict.fromkeys(crossing), *approach)):
            inside = lane.startswith(":")
            links: tuple[int, ...] = ()
            signals: tuple[tuple[str, int], ...] | None = None
            if not inside:
                lane_links = net.lane(lane).links
                links = tuple(
                    i
                    for i, lk in enumerate(lane_links)
                    if lane in prio or crossing_set.intersection(net.internal_chain(lk.via))
                )
                tls = [self.signal(lane, lane_links[i].lane) for i in links]
                if links and all(t is not None for t in tls):
                    signals = tuple(t for t in tls if t is not None)
            out.append(_ScanLane(lane, inside, lane in prio, net.lane(lane).length_m, links, signals))
        plan = self._scan[key] = tuple(out)
        return plan

    def prepare(self, from_lane: str, to_lane: str, via: Sequence[str]) -> None:
        """Build what is static about a connection's foes now (at the road model's start, not in the loop)."""
        with Boundary(f" (reading the junction of {from_lane} -> {to_lane})"):
            self._scan_plan(from_lane, to_lane, via)

    def foes(self, from_lane: str, to_lane: str, via: Sequence[str], exclude: Iterable[str]) -> list[Foe]:
        """The vehicles at the junction of the connection from_lane -> to_lane (through the internal lanes
        `via`): on the lanes with right of way over it, inside the junction on a crossing internal lane,
        and approaching on the incoming lanes of the crossing internal lanes, except lanes whose crossing
        links all show red."""
        api, ex = self._api, set(exclude)
        out: dict[str, Foe] = {}
        states: dict[str, str] = {}  # traffic light -> its state string, read once per call
        lengths = self._length_m
        with Boundary(f" (reading the foes of {from_lane} -> {to_lane})"):
            V, lane_api, tl = api.vehicle, api.lane, api.trafficlight
            for sl in self._scan_plan(from_lane, to_lane, via):
                vids = lane_api.getLastStepVehicleIDs(sl.lane)
                if not vids:
                    continue
                if sl.signals:  # every crossing link of the lane is signalised: all red, its vehicles stop
                    for tls, _ in sl.signals:  # at their line (SUMO's drivers keep red) and are no foes
                        if tls not in states:
                            states[tls] = tl.getRedYellowGreenState(tls)
                    if all(idx < len(states[tls]) and states[tls][idx] in "ru" for tls, idx in sl.signals):
                        continue
                for vid in vids:
                    if vid in ex or vid in out:
                        continue
                    left = max(sl.length_m - V.getLanePosition(vid), 0.0)
                    dist, inside_left = (0.0, left) if sl.inside else (left, 0.0)
                    length = lengths.get(vid)
                    if length is None:
                        length = lengths[vid] = V.getLength(vid)
                    out[vid] = Foe(vid, dist, inside_left, V.getSpeed(vid), sl.priority, length)
        return list(out.values())
