"""Network facts the road model works from, as plain records (bridge.sumo reads them from SUMO)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class LaneFacts:
    """One lane: id, index on its edge (0 = rightmost; -1 for an internal junction lane), shape (n, 2)
    [m] in SUMO's frame, width [m], SUMO's length [m] (along the 3-D shape: SUMO's lane positions run
    0..length_m), friction [-], speed limit [m/s], and whether it admits the ego's vehicle class."""

    id: str
    index: int
    shape: np.ndarray
    width_m: float
    length_m: float
    friction: float
    max_speed_mps: float
    permitted: bool

    @property
    def edge(self) -> str:
        return self.id.rsplit("_", 1)[0]


@dataclass(frozen=True)
class LinkFacts:
    """A connection from a lane to a lane of the next edge, through the junction's internal lanes
    (libsumo lane.getLinks: approached lane, hasPrio, isOpen, hasFoe, via lane, state, direction)."""

    from_lane: str
    to_lane: str
    to_index: int
    via: tuple[str, ...]  # internal junction lanes, in driving order
    direction: str  # s, r, l, R, L, t (straight, right, left, partly right/left, turnaround)
    has_priority: bool
    state: str  # SUMO link state: G/g green (major/minor), y, r, M major, m minor, s stop, w all-way, ...
