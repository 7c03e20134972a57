"""The road network of a running SUMO simulation, read through libsumo's lane and edge getters.

`SumoNetwork` turns SUMO's lanes into `LaneInfo` records and their connections (lane.getLinks) into
`Link` records, cached (a running simulation's network is static). It is the home of the lane-level
queries: the lanes of an edge, the lanes a lane leads to and through which internal junction lane,
permissions (lane.getAllowed; the vehicle class is a parameter wherever they are checked), the
drivable width beside a lane, and the checks of edges, lanes, positions and routes whose errors
name the scenario key at fault.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from ecas.ego_controller.errors import ConfigError

from ..road.facts import LaneFacts, LinkFacts
from .boundary import Boundary
from .options import check_finite

PASSENGER = "passenger"  # SUMO's vehicle class of the egos and of the obstacles ECAS inserts
MAX_INTERNAL_CHAIN = 16  # internal lanes followed through one junction at most
_VCLASS_NOUNS = {PASSENGER: "passenger cars"}


class Link(NamedTuple):
    """One connection out of a lane: an entry of libsumo's lane.getLinks, by name."""

    lane: str  # the approached lane (the next lane past the junction)
    has_prio: bool
    is_open: bool
    has_foe: bool
    via: str  # the internal junction lane the connection runs through ("" when none)
    state: str  # SUMO's link state letter (G, g, r, y, s, M, m, =, ...)
    direction: str  # s straight, t turn, l / r left / right, L / R partially left / right
    length_m: float  # length of the connection through the junction

    @classmethod
    def from_sumo(cls, link: Sequence[Any]) -> Link:
        """From lane.getLinks' tuple (approached lane, hasPrio, isOpen, hasFoe, via, state, direction, length)."""
        return cls(link[0], link[1], link[2], link[3], link[4], link[5], link[6], link[7])


@dataclass(frozen=True)
class LaneInfo:
    """One SUMO lane as the network holds it."""

    id: str
    shape: tuple[tuple[float, float], ...]  # m, SUMO's fixed frame, in driving direction
    width_m: float
    length_m: float  # SUMO's lane length (along the 3-D shape)
    friction: float  # SUMO lane friction, 1.0 = dry
    max_speed_mps: float
    allowed: frozenset[str]  # SUMO vehicle classes allowed on the lane
    links: tuple[Link, ...]  # connections to the lanes it leads to

    def allows(self, vclass: str = PASSENGER) -> bool:
        """True when vehicles of class vclass may drive on this lane."""
        return vclass in self.allowed


def lane_index(lane_id: str) -> int:
    """The index of a lane within its edge: "e3_1" -> 1."""
    return int(lane_id.rsplit("_", 1)[1])


def vclass_noun(vclass: str) -> str:
    """How an error message names the vehicles of a SUMO vehicle class."""
    return _VCLASS_NOUNS.get(vclass, f"vehicle class {vclass!r}")


class SumoNetwork:
    """Lane and edge queries on the network of one running simulation (libsumo or a TraCI connection).

    net_file only names the network in error messages."""

    def __init__(self, api: Any, net_file: str) -> None:
        self._api = api
        self.net_file = net_file
        self._lanes: dict[str, LaneInfo] = {}
        with Boundary(f" (reading the network {net_file})"):
            self.edges = frozenset(e for e in api.edge.getIDList() if not e.startswith(":"))

    # ------------------------------------------------------------------ lanes and edges
    def lane(self, lane_id: str) -> LaneInfo:
        """The lane's record, cached (the net is static)."""
        info = self._lanes.get(lane_id)
        if info is None:
            ln = self._api.lane
            info = LaneInfo(
                id=lane_id,
                shape=tuple(ln.getShape(lane_id)),
                width_m=ln.getWidth(lane_id),
                length_m=ln.getLength(lane_id),
                friction=ln.getFriction(lane_id),
                max_speed_mps=ln.getMaxSpeed(lane_id),
                allowed=frozenset(ln.getAllowed(lane_id)),
                links=tuple(Link.from_sumo(lk) for lk in ln.getLinks(lane_id)),
            )
            self._lanes[lane_id] = info
        return info

    def lane_pose(self, lane_id: str, pos_m: float) -> tuple[float, float, float]:
        """(x, y, psi) [m, m, rad] of the point at SUMO lane position pos_m along the lane's shape (the 2-D
        polyline scaled to SUMO's lane length), heading along the shape's segment there."""
        info = self.lane(lane_id)
        pts = np.asarray(info.shape, dtype=float)
        seg = np.hypot(*np.diff(pts, axis=0).T)
        cum = np.concatenate([[0.0], np.cumsum(seg)])
        s = min(max(pos_m * cum[-1] / max(info.length_m, 1e-9), 0.0), cum[-1])
        i = min(int(np.searchsorted(cum, s, side="right")) - 1, len(seg) - 1)
        f = (s - cum[i]) / max(seg[i], 1e-12)
        (x0, y0), (x1, y1) = pts[i], pts[i + 1]
        return x0 + f * (x1 - x0), y0 + f * (y1 - y0), math.atan2(y1 - y0, x1 - x0)

    def lane_facts(self, lane_id: str, vclass: str = PASSENGER) -> LaneFacts:
        """The road model's view of a lane (bridge/road/facts.py): its index (-1 inside a junction),
        shape as an array and whether it admits vclass."""
        info = self.lane(lane_id)
        index = -1 if lane_id.startswith(":") else lane_index(lane_id)
        return LaneFacts(
            lane_id,
            index,
            np.asarray(info.shape, dtype=float),
            info.width_m,
            info.length_m,
            info.friction,
            info.max_speed_mps,
            info.allows(vclass),
        )

    def edge_lanes(self, edge: str, vclass: str = PASSENGER) -> list[LaneFacts]:
        """The lanes of an edge, rightmost first."""
        return [self.lane_facts(f"{edge}_{i}", vclass) for i in range(self.n_lanes(edge))]

    def internal_chain(self, via: str) -> tuple[str, ...]:
        """The internal junction lanes a connection runs through, from its first one: an internal lane's
        own link leads to the outgoing lane, and through its `via` to the next internal lane where the
        junction has an internal stop point (e.g. the two parts of a left turn)."""
        chain: list[str] = []
        while via and via.startswith(":") and len(chain) < MAX_INTERNAL_CHAIN:
            chain.append(via)
            nxt = self.lane(via).links
            via = nxt[0].via if nxt else ""
        return tuple(chain)

    def lane_links(self, lane_id: str) -> list[LinkFacts]:
        """The connections out of a lane, with their internal lanes."""
        out = []
        for lk in self.lane(lane_id).links:
            to_index = -1 if lk.lane.startswith(":") else lane_index(lk.lane)
            out.append(
                LinkFacts(
                    lane_id, lk.lane, to_index, self.internal_chain(lk.via), lk.direction, bool(lk.has_prio), lk.state
                )
            )
        return out

    def junction_of(self, edge: str) -> str:
        """The junction an edge ends at."""
        return str(self._api.edge.getToJunction(edge))

    def n_lanes(self, edge: str) -> int:
        """Number of lanes of an edge."""
        return int(self._api.edge.getLaneNumber(edge))

    def edge_of(self, lane_id: str) -> str:
        """The edge a lane belongs to (internal junction edges start with ':')."""
        return str(self._api.lane.getEdgeID(lane_id))

    def successor_edges(self, edge: str) -> set[str]:
        """Edges some lane of `edge` leads to."""
        out = set()
        for i in range(self.n_lanes(edge)):
            for link in self.lane(f"{edge}_{i}").links:
                out.add(self.edge_of(link.lane))
        return out

    def carriageway_widths(self, edge: str, lane: int, vclass: str = PASSENGER) -> tuple[float, float]:
        """(left, right) from the centre of lane `lane` to the carriageway edges: half the lane's width
        plus the adjacent lanes that allow vclass, stopping at the first one that does not."""
        n = self.n_lanes(edge)
        half = 0.5 * self.lane(f"{edge}_{lane}").width_m
        right = half
        for j in range(lane - 1, -1, -1):
            info = self.lane(f"{edge}_{j}")
            if not info.allows(vclass):
                break
            right += info.width_m
        left = half
        for j in range(lane + 1, n):
            info = self.lane(f"{edge}_{j}")
            if not info.allows(vclass):
                break
            left += info.width_m
        return left, right

    # ------------------------------------------------------------------ checks of scenario input
    def check_edge(self, key: str, edge: object) -> str:
        """An edge of the network (not an internal one), else ConfigError naming key."""
        if not isinstance(edge, str) or edge not in self.edges:
            hint = " (internal junction edges cannot be used)" if isinstance(edge, str) and edge.startswith(":") else ""
            raise ConfigError(f"{key}: edge {edge!r} is not in the network {self.net_file}{hint}")
        return edge

    def check_lane_pos(
        self, prefix: str, edge: str, lane: object, pos_m: object, pos_key: str, vclass: str = PASSENGER
    ) -> tuple[int, float]:
        """Lane index valid on `edge` and open to vclass, position within the lane: ConfigError naming
        f"{prefix}.lane" or f"{prefix}.{pos_key}" otherwise."""
        n = self.n_lanes(edge)
        if not isinstance(lane, (int, np.integer)) or isinstance(lane, bool) or not 0 <= lane < n:
            raise ConfigError(f"{prefix}.lane: {lane!r} is not a lane index of edge {edge!r} (0..{n - 1})")
        index = int(lane)
        lane_id = f"{edge}_{index}"
        info = self.lane(lane_id)
        if not info.allows(vclass):
            raise ConfigError(f"{prefix}.lane: lane {lane_id!r} does not allow {vclass_noun(vclass)}")
        pos = check_finite(f"{prefix}.{pos_key}", pos_m, 0.0, info.length_m, " m")
        return index, pos

    def check_route(self, key: str, route_edges: object) -> tuple[str, ...]:
        """A non-empty sequence of network edges, each connected to the next, else ConfigError naming key."""
        if isinstance(route_edges, str) or not isinstance(route_edges, Iterable):
            raise ConfigError(f"{key}: expected a list of edge ids, got {route_edges!r}")
        edges = tuple(route_edges)
        if not edges:
            raise ConfigError(f"{key}: the route is empty")
        for e in edges:
            self.check_edge(key, e)
        with Boundary(f" (checking {key})"):
            for a, b in zip(edges, edges[1:], strict=False):
                if b not in self.successor_edges(a):
                    raise ConfigError(
                        f"{key}: edges {a!r} -> {b!r} are not connected (no lane of {a!r} leads to {b!r})"
                    )
        return edges
