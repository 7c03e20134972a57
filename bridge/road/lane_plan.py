"""The lane-level route: which lane the ego drives on each edge of its route, and where it changes.

SUMO's road semantics live in its connections, not in lane indices (an on-ramp's acceleration
lane becomes the new lane 0, a lane drop removes one, a turn may leave only from another lane).
`plan_lanes` turns an edge route into a lane sequence along SUMO's own connections by dynamic
programming over (edge, entry lane):

    cost(k, n) = min over exit lanes x of edge k and links x -> j of edge k+1 of
                 changes(k, n, x) + cost(k + 1, j),        cost(last, n) = 0

where changes(k, n, x) = |n - x| lane changes on edge k (every lane crossed must admit the vehicle
class), a change on an earlier edge costs slightly more than on a later one (the ego stays in its
lane where it can), and an edge too short for its changes costs a penalty that moves them to an
earlier edge. The result connects every pair of consecutive edges, uses only permitted lanes, and
has the fewest lane changes.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from ecas.ego_controller.errors import ConfigError

from .facts import LaneFacts, LinkFacts

LATE_BONUS = 1e-3  # cost per lane change per remaining edge: of two equal plans, the later change wins
SHORT_EDGE_PENALTY = 1e3  # cost of an edge too short for the changes planned on it


@dataclass(frozen=True)
class EdgeStep:
    """The ego on one route edge: it enters on lane index `entry`, leaves on `exit` (|entry - exit|
    lane changes on this edge), and continues through `link` (None on the last edge)."""

    edge: str
    entry: int
    exit: int
    lanes: tuple[LaneFacts, ...]
    link: LinkFacts | None

    @property
    def changes(self) -> int:
        return abs(self.exit - self.entry)


@dataclass(frozen=True)
class LanePlan:
    steps: tuple[EdgeStep, ...]

    @property
    def changes(self) -> int:
        return sum(st.changes for st in self.steps)

    def lane_ids(self) -> list[str]:
        """Every lane driven, in order (edge lanes and internal lanes; both lanes of a change)."""
        out: list[str] = []
        for st in self.steps:
            rng = range(st.entry, st.exit + 1) if st.exit >= st.entry else range(st.entry, st.exit - 1, -1)
            out.extend(st.lanes[i].id for i in rng)
            if st.link is not None:
                out.extend(st.link.via)
        return out


def _crossable(lanes: Sequence[LaneFacts], a: int, b: int) -> bool:
    lo, hi = min(a, b), max(a, b)
    return all(lanes[i].permitted for i in range(lo, hi + 1))


def plan_lanes(
    edges: Sequence[str],
    lanes_of: Callable[[str], Sequence[LaneFacts]],
    links_of: Callable[[str], Sequence[LinkFacts]],
    depart_lane: int,
    change_length_m: Callable[[int], float],
    junction_of: Callable[[str], str] = lambda e: "?",
    vclass: str = "passenger",
    key: str = "ego.route",
) -> LanePlan:
    """The lane plan of an edge route (module docstring). change_length_m(k): the length one lane change
    needs on edge k [m] (it grows with the speed there); junction_of(edge): the junction the edge ends
    at (for error messages). Raises ConfigError when consecutive edges have no permitted lane sequence."""
    m = len(edges)
    if m == 0:
        raise ConfigError(f"{key}: the route is empty")
    lanes = [tuple(lanes_of(e)) for e in edges]
    if not 0 <= depart_lane < len(lanes[0]):
        raise ConfigError(f"{key}: lane {depart_lane} is not a lane of edge {edges[0]!r} (0..{len(lanes[0]) - 1})")
    if not lanes[0][depart_lane].permitted:
        raise ConfigError(f"{key}: lane {lanes[0][depart_lane].id!r} does not admit vehicle class {vclass}")
    inf = math.inf
    # cost[k][n]: from entering edge k on lane n to the route's end; choice[k][n] = (exit, link)
    cost: list[list[float]] = [[inf] * len(ls) for ls in lanes]
    choice: list[list[tuple[int, LinkFacts | None] | None]] = [[None] * len(ls) for ls in lanes]
    for n, ln in enumerate(lanes[-1]):
        if ln.permitted:
            cost[-1][n] = 0.0
            choice[-1][n] = (n, None)
    for k in range(m - 2, -1, -1):
        nxt = edges[k + 1]
        out_links: list[list[LinkFacts]] = [
            [lk for lk in links_of(ln.id) if lk.to_lane.rsplit("_", 1)[0] == nxt] if ln.permitted else []
            for ln in lanes[k]
        ]
        if not any(out_links):
            raise ConfigError(
                f"{key}: no lane of {edges[k]!r} connects to {nxt!r} at junction {junction_of(edges[k])!r}"
                f" for vehicle class {vclass}"
            )
        room = min(ln.length_m for ln in lanes[k])
        step_len = max(change_length_m(k), 1e-6)
        best_exit: list[tuple[float, LinkFacts | None]] = []
        for lks in out_links:  # the best continuation from leaving edge k on each lane
            c, arg = inf, None
            for lk in lks:
                if 0 <= lk.to_index < len(cost[k + 1]) and cost[k + 1][lk.to_index] < c:
                    c, arg = cost[k + 1][lk.to_index], lk
            best_exit.append((c, arg))
        for n in range(len(lanes[k])):
            if not lanes[k][n].permitted:
                continue
            for x, (c_next, via_link) in enumerate(best_exit):
                if via_link is None or not _crossable(lanes[k], n, x):
                    continue
                n_changes = abs(n - x)
                c = c_next + n_changes * (1.0 + LATE_BONUS * (m - 1 - k))
                if n_changes and n_changes * step_len > room:
                    c += SHORT_EDGE_PENALTY
                if c < cost[k][n]:
                    cost[k][n] = c
                    choice[k][n] = (x, via_link)
        if all(math.isinf(c) for c in cost[k]):
            raise ConfigError(
                f"{key}: no permitted lane sequence leads from {edges[k]!r} to {nxt!r} at junction"
                f" {junction_of(edges[k])!r} and on to the route's end (vehicle class {vclass})"
            )
    if math.isinf(cost[0][depart_lane]):
        # name the junction where the lanes reachable from the departure lane stop connecting
        reach = {depart_lane}
        for k in range(m - 1):
            exits = {x for n in reach for x in range(len(lanes[k])) if _crossable(lanes[k], n, x)}
            entries = {
                lk.to_index
                for x in exits
                for lk in links_of(lanes[k][x].id)
                if lk.to_lane.rsplit("_", 1)[0] == edges[k + 1]
                and 0 <= lk.to_index < len(lanes[k + 1])
                and lanes[k + 1][lk.to_index].permitted
            }
            if not entries:
                raise ConfigError(
                    f"{key}: from lane {lanes[0][depart_lane].id!r} no permitted lane sequence leads from"
                    f" {edges[k]!r} to {edges[k + 1]!r} at junction {junction_of(edges[k])!r}"
                    f" (vehicle class {vclass})"
                )
            reach = entries
        raise ConfigError(
            f"{key}: from lane {lanes[0][depart_lane].id!r} no permitted lane sequence follows the route"
            f" (vehicle class {vclass})"
        )
    steps: list[EdgeStep] = []
    n = depart_lane
    for k in range(m):
        chosen = choice[k][n]
        if chosen is None:  # cannot happen: cost[k][n] is finite along the plan
            raise ConfigError(f"{key}: no lane plan at edge {edges[k]!r}")
        x, step_link = chosen
        steps.append(EdgeStep(edges[k], n, x, lanes[k], step_link))
        if step_link is not None:
            n = step_link.to_index
    return LanePlan(tuple(steps))
