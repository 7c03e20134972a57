"""The records of a road spec (see specfile.py for the TOML format): the carriageway, its chain of
segments (straight, clothoid, arc) and the straight side roads joining or leaving it. Plain data with
the few derived quantities every stage needs (segment curvatures, lane frictions, lane offsets)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SEGMENT_KINDS = ("straight", "clothoid", "arc")
DIRECTIONS = ("left", "right")
FLOWS = ("in", "out")


@dataclass(frozen=True)
class Segment:
    """One piece of the reference line. `radius_m`/`direction` give the END curvature of a
    clothoid (None: it ends straight) and the constant curvature of an arc."""

    kind: str
    length_m: float
    radius_m: float | None = None
    direction: str | None = None
    friction: float | None = None
    friction_by_lane: tuple[float, ...] | None = None

    def end_curvature(self, start_curvature: float) -> float:
        """Signed curvature [1/m] at the segment's end (left = positive)."""
        if self.kind == "straight":
            return 0.0
        if self.radius_m is None:  # clothoid back to straight
            return 0.0
        sign = 1.0 if self.direction == "left" else -1.0
        return sign / self.radius_m

    def start_curvature(self, previous_end: float) -> float:
        """Signed curvature [1/m] at the segment's start, given the previous segment's end."""
        if self.kind == "clothoid":
            return previous_end
        return self.end_curvature(previous_end)


@dataclass(frozen=True)
class SideRoad:
    """A straight one-way road meeting the reference line at `at_s_m`."""

    at_s_m: float
    side: str
    flow: str
    length_m: float
    angle_deg: float = 90.0
    lanes: int = 1
    lane_width_m: float | None = None
    speed_limit_kmh: float | None = None
    friction: float | None = None


@dataclass(frozen=True)
class RoadSpec:
    name: str
    lanes: int
    lane_width_m: float
    speed_limit_kmh: float
    segments: tuple[Segment, ...]
    friction: float = 1.0
    start: tuple[float, float] = (0.0, 0.0)
    heading_deg: float = 0.0
    max_edge_length_m: float = 300.0
    closed: bool = False
    side_roads: tuple[SideRoad, ...] = ()
    description: str = ""
    source: str = "<spec>"

    @property
    def length_m(self) -> float:
        return float(sum(seg.length_m for seg in self.segments))

    def segment_starts(self) -> np.ndarray:
        """s [m] at the start of each segment, plus the total length at the end."""
        return np.concatenate([[0.0], np.cumsum([seg.length_m for seg in self.segments])])

    def curvatures(self) -> list[tuple[float, float]]:
        """(start, end) signed curvature [1/m] of each segment."""
        out, k = [], 0.0
        for seg in self.segments:
            k0 = seg.start_curvature(k)
            k = seg.end_curvature(k)
            out.append((k0, k))
        return out

    def lane_frictions(self, segment_index: int) -> tuple[float, ...]:
        seg = self.segments[segment_index]
        if seg.friction_by_lane is not None:
            return seg.friction_by_lane
        mu = self.friction if seg.friction is None else seg.friction
        return (mu,) * self.lanes

    def lane_offset_m(self, lane: int) -> float:
        """Lateral offset [m] (left positive) of lane `lane`'s centre from the reference line."""
        return (lane - (self.lanes - 1) / 2.0) * self.lane_width_m
