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
    signal_stop: bool  # approaching on a signal that shows it red (it will stop at its line)


class JunctionQueries:
    """Signal states and foes of the ego's connections, on one running simulation."""

    def __init__(self, api: Any, network: SumoNetwork) -> None:
        self._api = api
        self._network = network
        self._tls_of: dict[tuple[str, str], tuple[str, int]] | None = None
        self._foe_lanes: dict[tuple[str, str], tuple[str, ...]] = {}
        self._internal_foes: dict[str, tuple[str, ...]] = {}
        self._incoming_of_internal: dict[str, str] = {}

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

    def _red_towards(self, lane: str, crossing: set[str], key: tuple[str, str]) -> bool:
        """True when every link of `lane` that crosses the ego's connection shows red now (lane.getLinks'
        state letter is the signal's when a traffic light controls the link)."""
        states = []
        for lk in self._api.lane.getLinks(lane):
            via = self._network.internal_chain(lk[4])
            if crossing.intersection(via) or lane in self._foe_lanes.get(key, ()):
                states.append(lk[5])
        return bool(states) and all(st in "ru" for st in states)

    def foes(self, from_lane: str, to_lane: str, via: Sequence[str], exclude: Iterable[str]) -> list[Foe]:
        """The vehicles at the junction of the connection from_lane -> to_lane (through the internal lanes
        `via`): on the lanes with right of way over it, inside the junction on a crossing internal lane,
        and approaching on the incoming lanes of the crossing internal lanes."""
        api, ex = self._api, set(exclude)
        key = (from_lane, to_lane)
        with Boundary(f" (reading the foes of {from_lane} -> {to_lane})"):
            prio = self._foe_lanes.get(key)
            if prio is None:
                prio = self._foe_lanes[key] = tuple(dict.fromkeys(api.lane.getFoes(from_lane, to_lane)))
            crossing: list[str] = []
            for v in via:
                got = self._internal_foes.get(v)
                if got is None:
                    got = self._internal_foes[v] = tuple(api.lane.getInternalFoes(v))
                crossing.extend(got)
            incoming = self._incoming_map()
            approach = {incoming[c] for c in crossing if c in incoming}
            out: dict[str, Foe] = {}
            V = api.vehicle
            crossing_set = set(crossing)
            for lane in (*prio, *dict.fromkeys(crossing), *approach):
                inside = lane.startswith(":")
                vids = api.lane.getLastStepVehicleIDs(lane)
                if not vids:
                    continue
                length = self._network.lane(lane).length_m
                red = False if inside else self._red_towards(lane, crossing_set, key)
                for vid in vids:
                    if vid in ex or vid in out:
                        continue
                    left = max(length - V.getLanePosition(vid), 0.0)
                    dist, inside_left = (0.0, left) if inside else (left, 0.0)
                    out[vid] = Foe(vid, dist, inside_left, V.getSpeed(vid), lane in prio, V.getLength(vid), red)
        return list(out.values())
