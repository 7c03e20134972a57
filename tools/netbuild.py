"""Road specs (TOML) -> SUMO networks (`ecas net build SPEC -o DIR`).

A spec describes one one-way carriageway of `lanes` parallel lanes as a chain of segments
(straight, clothoid, arc) and, optionally, straight side roads joining or leaving it:

    name = "curve_r750"
    lanes = 2
    lane_width_m = 5.0
    speed_limit_kmh = 100.0
    friction = 1.0              # default for every segment (and side road)
    start = [0.0, 0.0]          # optional [m], where the reference line starts
    heading_deg = 0.0           # optional, initial direction, CCW from +x
    max_edge_length_m = 300.0   # optional; segments are split into edges no longer than this
    closed = false              # optional; true: the road must end where it starts (a loop)
    description = "..."         # optional, free text
    [[segment]]
    kind = "straight"           # straight | clothoid | arc
    length_m = 200.0
    [[segment]]
    kind = "clothoid"           # curvature linear from the previous segment's end curvature
    length_m = 100.0            #   to 1/radius_m (signed by direction); no radius_m: to 0
    radius_m = 750.0
    direction = "left"          # left | right
    [[segment]]
    kind = "arc"
    length_m = 600.0
    radius_m = 750.0
    direction = "left"
    friction = 0.4              # optional; or friction_by_lane = [0.4, 1.0] (lane 0 = rightmost)
    [[side_road]]               # optional, any number: a straight one-way road at a junction
    at_s_m = 300.0              # where it meets the reference line [m along it]
    side = "right"              # left | right
    flow = "in"                 # in: joins the main road there; out: leaves it there
    angle_deg = 90.0            # optional, angle between the main road's forward direction and
                                #   the side road's direction away from the junction, (0, 180)
    length_m = 150.0
    lanes = 1                   # optional; lane_width_m, speed_limit_kmh, friction optional too

Reference line convention: the spec's geometry (start, heading, curvature) is that of the
CENTRE OF THE WHOLE CARRIAGEWAY. Edges are written with spreadType="center", for which SUMO
takes the edge shape as the centre of all its lanes, so lane i (0 = rightmost) has its centre
at a lateral offset (i - (lanes - 1) / 2) * lane_width_m to the left of the reference line:
for two 5 m lanes, lane 0 at -2.5 m and lane 1 at +2.5 m. (SUMO's default spreadType "right"
would take the shape as the LEFT border of the edge and spread the lanes to its right: lane 0
of two 5 m lanes at -7.5 m. Checked with this netconvert; we never use it.)

Geometry (paper labels Clothoid_heading / Clothoid_X / Clothoid_Y): kappa(s) is piecewise
linear, psi(s) = psi0 + int kappa ds (exact, quadratic per segment), x = int cos psi ds and
y = int sin psi ds by 8-point Gauss-Legendre quadrature over steps of <= SHAPE_STEP_M (error
far below 1e-9 m). Curved edges get a shape point every <= SHAPE_STEP_M; straight edges only
their end points. Main-road edges are named e0, e1, ... in driving order between nodes n0, n1,
...; side road k has edges s<k>e0, s<k>e1, ... (driving order) and nodes s<k>n<j>.

Lane shapes are written explicitly (exact offsets of the reference line, `customShape` in the
net), and each joint between two main-road edges gets a custom 0.1 m junction polygon (see
JOINT_GAP_M); junctions with side roads are left to netconvert (priority junctions, the main
road has the higher edge priority). netconvert (the one in the eclipse-sumo wheel, found
without SUMO_HOME) runs with options that keep the geometry as specified (NETCONVERT_OPTIONS).
Besides <name>.net.xml, a sidecar <name>.friction.json maps every lane id (internal junction
lanes included) to its friction coefficient mu; SUMO 1.28 also stores `friction` on the lanes.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tomllib
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ecas.ego_controller.angles import wrap_angle
from ecas.ego_controller.errors import ConfigError, EcasError
from ecas.ego_controller.params import nearest

SHAPE_STEP_M = 2.0  # m, max spacing of shape points along curves (3-point curvature within 2 %)
JOINT_GAP_M = 0.05  # m, half length of the junction at a joint between two main-road edges:
#   the node gets a custom shape from s - gap to s + gap and the lanes (written with exact
#   shapes) stop there, so each internal lane is a 0.1 m chord pointing forward and a lane's
#   polyline along the route (lane, internal lane, lane, ...) always advances. Left to
#   netconvert, such a junction comes out degenerate: lane ends are offset along the end
#   chords' normals and the internal lanes are 1e-5..1e-2 m long, some pointing BACKWARDS
#   (the chained lane shape reverses: a cusp for any spline/heading estimate). Checked with
#   SUMO 1.28; libsumo's moveToXY maps positions to the right lanes with either.
MIN_PIECE_M = 5.0  # m, shortest edge a side-road junction may cut off next to another joint
CLOSE_TOL_M = 0.05  # m, a closed road must end this close to its start
CLOSE_TOL_RAD = 1e-3  # rad, ... and with this heading difference (mod 2 pi)
MAIN_PRIORITY = 3  # SUMO edge priority: the main road has right of way over side roads
SIDE_PRIORITY = 1
NETCONVERT_OPTIONS = (
    "--no-turnarounds",  # no U-turn connections at the carriageway's joints
    "--offset.disable-normalization",  # coordinates stay as in the spec (no shift to origin)
    "--junctions.corner-detail",
    "0",  # polygonal junction shapes at side-road junctions
    "--precision",
    "6",  # micrometre coordinates: with 2 m point spacing the 2-decimal default
    #                      leaves a 3-point curvature estimate of a R = 750 m lane 40 % noisy
    "--no-warnings",
)
SEGMENT_KINDS = ("straight", "clothoid", "arc")
DIRECTIONS = ("left", "right")
FLOWS = ("in", "out")
FRICTION_RANGE = (0.0, 1.5)  # mu, exclusive lower bound
_NAME_RE = re.compile(r"^[A-Za-z0-9_\-]+$")


# ---------------------------------------------------------------------------------- spec records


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


# ---------------------------------------------------------------------------------- spec parsing

_TOP_KEYS = (
    "name",
    "lanes",
    "lane_width_m",
    "speed_limit_kmh",
    "friction",
    "start",
    "heading_deg",
    "max_edge_length_m",
    "closed",
    "description",
    "segment",
    "side_road",
)
_SEGMENT_KEYS = ("kind", "length_m", "radius_m", "direction", "friction", "friction_by_lane")
_SIDE_KEYS = ("at_s_m", "side", "flow", "angle_deg", "length_m", "lanes", "lane_width_m", "speed_limit_kmh", "friction")


class _Reader:
    """Typed access to one TOML table; every error is `<file>: <key>: <problem>`."""

    def __init__(self, source: str, table: Any, prefix: str, allowed: tuple[str, ...]):
        self.source, self.prefix = source, prefix
        if not isinstance(table, dict):
            raise self.error("", f"expected a table, got {type(table).__name__}")
        self.table = table
        for key in table:
            if key not in allowed:
                raise self.error(key, f"unknown key{nearest(key, allowed)}; allowed: {', '.join(allowed)}")

    def error(self, key: str, what: str) -> ConfigError:
        where = f"{self.prefix}.{key}" if self.prefix and key else (self.prefix or key)
        return ConfigError(f"{self.source}: {where}: {what}")

    def has(self, key: str) -> bool:
        return key in self.table

    def number(
        self,
        key: str,
        default: float | None = None,
        *,
        lo: float | None = None,
        hi: float | None = None,
        lo_open: bool = False,
        hi_open: bool = False,
        unit: str = "",
        required: bool = False,
    ) -> float | None:
        if key not in self.table:
            if required:
                raise self.error(key, f"missing (a number{_range(lo, hi, lo_open, hi_open, unit)})")
            return default
        v = self.table[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise self.error(
                key, f"expected a number{_range(lo, hi, lo_open, hi_open, unit)}, got {type(v).__name__} {v!r}"
            )
        return self._check(key, float(v), lo, hi, lo_open, hi_open, unit)

    def _check(self, key, v, lo, hi, lo_open, hi_open, unit):
        bad = not math.isfinite(v)
        bad |= lo is not None and (v <= lo if lo_open else v < lo)
        bad |= hi is not None and (v >= hi if hi_open else v > hi)
        if bad:
            raise self.error(
                key,
                f"{v:g}{' ' + unit if unit else ''} is out of range; allowed "
                f"{_interval(lo, hi, lo_open, hi_open)}{' ' + unit if unit else ''}",
            )
        return v

    def integer(self, key: str, default: int | None = None, *, lo: int, hi: int, required: bool = False) -> int | None:
        if key not in self.table:
            if required:
                raise self.error(key, f"missing (an integer in [{lo}, {hi}])")
            return default
        v = self.table[key]
        if isinstance(v, bool) or not isinstance(v, int):
            raise self.error(key, f"expected an integer in [{lo}, {hi}], got {type(v).__name__} {v!r}")
        if not lo <= v <= hi:
            raise self.error(key, f"{v} is out of range; allowed [{lo}, {hi}]")
        return v

    def choice(
        self, key: str, options: tuple[str, ...], default: str | None = None, required: bool = False
    ) -> str | None:
        if key not in self.table:
            if required:
                raise self.error(key, f"missing (one of {', '.join(options)})")
            return default
        v = self.table[key]
        if not isinstance(v, str):
            raise self.error(key, f"expected a string, one of {', '.join(options)}; got {v!r}")
        if v not in options:
            raise self.error(key, f"{v!r} is not allowed{nearest(v, options)}; allowed: {', '.join(options)}")
        return v

    def string(self, key: str, default: str = "") -> str:
        v = self.table.get(key, default)
        if not isinstance(v, str):
            raise self.error(key, f"expected a string, got {type(v).__name__} {v!r}")
        return v

    def boolean(self, key: str, default: bool) -> bool:
        v = self.table.get(key, default)
        if not isinstance(v, bool):
            raise self.error(key, f"expected true or false, got {v!r}")
        return v

    def numbers(self, key: str, n: int, *, lo=None, hi=None, lo_open=False, unit="") -> tuple | None:
        if key not in self.table:
            return None
        v = self.table[key]
        if not isinstance(v, list) or len(v) != n:
            raise self.error(key, f"expected a list of {n} numbers, got {v!r}")
        out = []
        for i, item in enumerate(v):
            if isinstance(item, bool) or not isinstance(item, (int, float)):
                raise self.error(f"{key}[{i}]", f"expected a number, got {type(item).__name__} {item!r}")
            out.append(self._check(f"{key}[{i}]", float(item), lo, hi, lo_open, False, unit))
        return tuple(out)

    def forbid(self, key: str, why: str) -> None:
        if key in self.table:
            raise self.error(key, f"not allowed {why}")


def _interval(lo, hi, lo_open, hi_open) -> str:
    left = "(" if lo_open or lo is None else "["
    right = ")" if hi_open or hi is None else "]"
    return f"{left}{'-inf' if lo is None else f'{lo:g}'}, {'inf' if hi is None else f'{hi:g}'}{right}"


def _range(lo, hi, lo_open, hi_open, unit) -> str:
    if lo is None and hi is None:
        return ""
    return f" in {_interval(lo, hi, lo_open, hi_open)}{' ' + unit if unit else ''}"


def parse_spec(data: dict, source: str = "<spec>") -> RoadSpec:
    """Validate a spec mapping (the parsed TOML) and build the RoadSpec. `source` names it in
    error messages."""
    top = _Reader(source, data, "", _TOP_KEYS)
    if "name" not in data:
        raise top.error("name", "missing (a network name: letters, digits, _ and -)")
    name = top.string("name")
    if not _NAME_RE.match(name):
        raise top.error("name", f"{name!r} is not allowed; use letters, digits, _ and - only")
    lanes = top.integer("lanes", lo=1, hi=8, required=True)
    lane_width = top.number("lane_width_m", lo=1.0, hi=10.0, unit="m", required=True)
    speed = top.number("speed_limit_kmh", lo=0.0, hi=400.0, lo_open=True, unit="km/h", required=True)
    friction = top.number("friction", 1.0, lo=FRICTION_RANGE[0], hi=FRICTION_RANGE[1], lo_open=True)
    start = top.numbers("start", 2, unit="m") or (0.0, 0.0)
    heading = top.number("heading_deg", 0.0)
    max_edge = top.number("max_edge_length_m", 300.0, lo=10.0, hi=10000.0, unit="m")
    closed = top.boolean("closed", False)
    description = top.string("description")

    raw_segments = data.get("segment")
    if raw_segments is None:
        raise top.error("segment", "missing: at least one [[segment]] table is needed")
    if not isinstance(raw_segments, list) or not raw_segments:
        raise top.error("segment", "expected an array of [[segment]] tables with at least one entry")
    segments = tuple(_parse_segment(source, i, t, lanes) for i, t in enumerate(raw_segments))

    raw_sides = data.get("side_road", [])
    if not isinstance(raw_sides, list):
        raise top.error("side_road", "expected an array of [[side_road]] tables")
    sides = tuple(_parse_side(source, k, t) for k, t in enumerate(raw_sides))

    spec = RoadSpec(
        name=name,
        lanes=lanes,
        lane_width_m=lane_width,
        speed_limit_kmh=speed,
        segments=segments,
        friction=friction,
        start=start,
        heading_deg=heading,
        max_edge_length_m=max_edge,
        closed=closed,
        side_roads=sides,
        description=description,
        source=source,
    )
    _check_layout(spec)
    return spec


def _parse_segment(source: str, i: int, table: Any, lanes: int) -> Segment:
    r = _Reader(source, table, f"segment[{i}]", _SEGMENT_KEYS)
    kind = r.choice("kind", SEGMENT_KINDS, required=True)
    length = r.number("length_m", lo=1.0, hi=100000.0, unit="m", required=True)  # >> 2 * JOINT_GAP_M
    radius = direction = None
    if kind == "straight":
        r.forbid("radius_m", 'for kind "straight"')
        r.forbid("direction", 'for kind "straight"')
    else:
        need = kind == "arc"
        radius = r.number("radius_m", lo=0.0, lo_open=True, unit="m", required=need)
        if radius is not None:
            direction = r.choice("direction", DIRECTIONS, required=True)
        else:
            r.forbid("direction", "for a clothoid without radius_m (it ends straight)")
    mu = r.number("friction", lo=FRICTION_RANGE[0], hi=FRICTION_RANGE[1], lo_open=True)
    by_lane = r.numbers("friction_by_lane", lanes, lo=FRICTION_RANGE[0], hi=FRICTION_RANGE[1], lo_open=True)
    if mu is not None and by_lane is not None:
        raise r.error("friction_by_lane", "give either friction or friction_by_lane, not both")
    return Segment(
        kind=kind, length_m=length, radius_m=radius, direction=direction, friction=mu, friction_by_lane=by_lane
    )


def _parse_side(source: str, k: int, table: Any) -> SideRoad:
    r = _Reader(source, table, f"side_road[{k}]", _SIDE_KEYS)
    return SideRoad(
        at_s_m=r.number("at_s_m", lo=0.0, lo_open=True, unit="m", required=True),
        side=r.choice("side", DIRECTIONS, required=True),
        flow=r.choice("flow", FLOWS, required=True),
        length_m=r.number("length_m", lo=10.0, hi=10000.0, unit="m", required=True),
        angle_deg=r.number("angle_deg", 90.0, lo=0.0, hi=180.0, lo_open=True, hi_open=True, unit="deg"),
        lanes=r.integer("lanes", 1, lo=1, hi=8),
        lane_width_m=r.number("lane_width_m", lo=1.0, hi=10.0, unit="m"),
        speed_limit_kmh=r.number("speed_limit_kmh", lo=0.0, hi=400.0, lo_open=True, unit="km/h"),
        friction=r.number("friction", lo=FRICTION_RANGE[0], hi=FRICTION_RANGE[1], lo_open=True),
    )


def _check_layout(spec: RoadSpec) -> None:
    """Side roads inside the road and not a sliver away from another joint; loops close."""
    joints = spec.segment_starts()
    total = float(joints[-1])
    for k, side in enumerate(spec.side_roads):
        where = f"{spec.source}: side_road[{k}].at_s_m"
        if not MIN_PIECE_M <= side.at_s_m <= total - MIN_PIECE_M:
            raise ConfigError(
                f"{where}: {side.at_s_m:g} m is out of range; allowed "
                f"[{MIN_PIECE_M:g}, {total - MIN_PIECE_M:g}] m (the road is {total:g} m long)"
            )
        gap = np.abs(joints - side.at_s_m)
        j = int(np.argmin(gap))
        if 1e-6 < gap[j] < MIN_PIECE_M:
            raise ConfigError(
                f"{where}: {side.at_s_m:g} m is {gap[j]:.3g} m from the segment joint at "
                f"{joints[j]:g} m; put it on the joint or >= {MIN_PIECE_M:g} m away"
            )
    if spec.closed:
        line = centre_line(spec)
        dist = math.hypot(line.x[-1] - line.x[0], line.y[-1] - line.y[0])
        dpsi = wrap_angle(line.psi[-1] - line.psi[0])
        if dist > CLOSE_TOL_M or abs(dpsi) > CLOSE_TOL_RAD:
            raise ConfigError(
                f"{spec.source}: closed: the road ends {dist:.3f} m from its start with a "
                f"heading difference of {math.degrees(dpsi):.3f} deg; a closed road must end "
                f"within {CLOSE_TOL_M} m and {math.degrees(CLOSE_TOL_RAD):.3f} deg of its "
                f"start (adjust the segment lengths)"
            )


def load_spec(path: str | os.PathLike) -> RoadSpec:
    """Read and validate a spec TOML file (ConfigError `<file>: <key>: ...` on any problem)."""
    path = Path(path)
    try:
        with path.open("rb") as fh:
            data = tomllib.load(fh)
    except OSError as e:
        raise ConfigError(f"{path}: cannot read ({e.strerror or e})") from e
    except tomllib.TOMLDecodeError as e:
        raise ConfigError(f"{path}: not valid TOML ({e})") from e
    return parse_spec(data, str(path))


# ---------------------------------------------------------------------------------- geometry


@dataclass(frozen=True)
class CentreLine:
    """The reference line sampled at the shape points: arc length s [m], position [m], heading
    psi [rad, CCW from +x, unwrapped] and signed curvature kappa [1/m] (left positive)."""

    s: np.ndarray
    x: np.ndarray
    y: np.ndarray
    psi: np.ndarray
    kappa: np.ndarray

    def offset(self, d: float) -> tuple[np.ndarray, np.ndarray]:
        """The line shifted d [m] to the left (a lane centre: d = spec.lane_offset_m(i))."""
        return self.x - d * np.sin(self.psi), self.y + d * np.cos(self.psi)


@dataclass(frozen=True)
class NodePlan:
    """One node as written to the .nod.xml. `shape`: a custom junction polygon (only at a
    joint between two main-road edges, see JOINT_GAP_M); None: netconvert computes it."""

    id: str
    x: float
    y: float
    shape: tuple[tuple[float, float], ...] | None = None


@dataclass(frozen=True)
class EdgePlan:
    """One edge as written to the .edg.xml (shape: the reference-line polyline, node to node)."""

    id: str
    from_node: str
    to_node: str
    shape: tuple[tuple[float, float], ...]
    lanes: int
    lane_width_m: float
    speed_mps: float
    friction_by_lane: tuple[float, ...]
    priority: int
    s0: float = 0.0  # along the main road's reference line (side roads: along themselves)
    s1: float = 0.0
    lane_shapes: tuple[tuple[tuple[float, float], ...], ...] | None = None  # None: netconvert's

    @property
    def length_m(self) -> float:
        return self.s1 - self.s0


_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)


def _edge_bounds(spec: RoadSpec) -> list[tuple[float, float, int]]:
    """(s0, s1, segment index) of each main-road edge, in driving order: the segments split
    at the side-road junctions and then evenly into pieces <= max_edge_length_m."""
    joints = spec.segment_starts()
    cuts = sorted(set(joints.tolist()) | {side.at_s_m for side in spec.side_roads})
    merged = [cuts[0]]
    for c in cuts[1:]:
        if c - merged[-1] > 1e-6:
            merged.append(c)
    merged[-1] = float(joints[-1])
    out = []
    for a, b in zip(merged[:-1], merged[1:], strict=True):
        seg = int(np.searchsorted(joints, 0.5 * (a + b), side="right") - 1)
        n = max(1, math.ceil((b - a) / spec.max_edge_length_m - 1e-9))
        edges = np.linspace(a, b, n + 1)
        edges[-1] = b
        out.extend((float(edges[i]), float(edges[i + 1]), seg) for i in range(n))
    return out


def _sample_s(spec: RoadSpec, bounds: list[tuple[float, float, int]]) -> list[tuple[np.ndarray, np.ndarray]]:
    """(edge shape, lane shape) arc lengths of each main-road edge. Lane shapes are written
    explicitly and stop JOINT_GAP_M short of every joint with a following/preceding edge, so the
    internal lane netconvert builds there is a 2 * JOINT_GAP_M chord pointing forward (see
    JOINT_GAP_M); the edge shape runs node to node through the same points."""
    out = []
    n_edges = len(bounds)
    for k, (a, b, seg) in enumerate(bounds):
        la = a + JOINT_GAP_M if (k > 0 or spec.closed) else a
        lb = b - JOINT_GAP_M if (k < n_edges - 1 or spec.closed) else b
        if spec.segments[seg].kind == "straight":
            n = 1
        else:
            n = max(1, math.ceil((lb - la) / SHAPE_STEP_M - 1e-9))
        lane_s = np.linspace(la, lb, n + 1)
        lane_s[0], lane_s[-1] = la, lb
        centre_s = np.concatenate(([[a]] if la > a else []) + [lane_s] + ([[b]] if lb < b else []))
        out.append((centre_s, lane_s))
    return out


def _integrate(spec: RoadSpec, s: np.ndarray) -> CentreLine:
    """Reference-line poses at the ascending arc lengths s (must include 0)."""
    joints = spec.segment_starts()
    kap = spec.curvatures()
    psi_start = [math.radians(spec.heading_deg)]
    for seg, (k0, k1) in zip(spec.segments, kap, strict=True):
        psi_start.append(psi_start[-1] + 0.5 * (k0 + k1) * seg.length_m)

    def seg_of(v: float) -> int:
        return min(int(np.searchsorted(joints, v, side="right") - 1), len(spec.segments) - 1)

    def heading(v, i):
        u = v - joints[i]
        k0, k1 = kap[i]
        return psi_start[i] + k0 * u + 0.5 * (k1 - k0) / spec.segments[i].length_m * u * u

    def curvature(v, i):
        k0, k1 = kap[i]
        return k0 + (k1 - k0) * (v - joints[i]) / spec.segments[i].length_m

    n = s.size
    x, y, psi, kappa = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    x[0], y[0] = spec.start
    i0 = seg_of(s[0])
    psi[0], kappa[0] = heading(s[0], i0), curvature(s[0], i0)
    for j in range(1, n):
        a, b = s[j - 1], s[j]
        i = seg_of(0.5 * (a + b))  # sample intervals never straddle a joint
        q = 0.5 * (a + b) + 0.5 * (b - a) * _GL_X
        p = heading(q, i)
        x[j] = x[j - 1] + 0.5 * (b - a) * float(np.dot(_GL_W, np.cos(p)))
        y[j] = y[j - 1] + 0.5 * (b - a) * float(np.dot(_GL_W, np.sin(p)))
        psi[j] = heading(b, i)  # continuous across joints
        kappa[j] = curvature(b, i)  # at a joint: the value at the end of the segment before it
    return CentreLine(s=s.copy(), x=x, y=y, psi=psi, kappa=kappa)


def centre_line(spec: RoadSpec) -> CentreLine:
    """The main road's reference line at every shape point of every edge (edge and lane
    shapes; joint points once)."""
    pieces = _sample_s(spec, _edge_bounds(spec))
    return _integrate(spec, np.unique(np.concatenate([c for c, _ in pieces])))


def plan_edges(spec: RoadSpec) -> tuple[tuple[NodePlan, ...], tuple[EdgePlan, ...]]:
    """Nodes and edges of the network, main road first (n0, n1, ... and e0, e1, ... in driving
    order), then each side road's."""
    bounds = _edge_bounds(spec)
    pieces = _sample_s(spec, bounds)
    line = centre_line(spec)
    index = {float(v): j for j, v in enumerate(line.s)}
    n_edges = len(bounds)
    side_s = [side.at_s_m for side in spec.side_roads]
    nodes: list[NodePlan] = []
    node_at_s: dict[float, str] = {}
    half = 0.5 * spec.lanes * spec.lane_width_m + 0.5  # m, the polygon overlaps the carriageway
    for k in range(n_edges + 1):
        if spec.closed and k == n_edges:
            break
        s_k = bounds[k][0] if k < n_edges else bounds[-1][1]
        j = index[s_k]
        x, y, psi = float(line.x[j]), float(line.y[j]), float(line.psi[j])
        shape = None
        through = (0 < k < n_edges or spec.closed) and not any(abs(s_k - v) < 1e-6 for v in side_s)
        if through:  # a joint: a thin quadrilateral from s - gap to s + gap
            tx, ty, nx, ny = math.cos(psi), math.sin(psi), -math.sin(psi), math.cos(psi)
            g = JOINT_GAP_M
            shape = tuple(
                (x + a * g * tx + b * half * nx, y + a * g * ty + b * half * ny)
                for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1))
            )
        nodes.append(NodePlan(f"n{k}", x, y, shape))
        node_at_s[s_k] = f"n{k}"
    speed = spec.speed_limit_kmh / 3.6
    edges: list[EdgePlan] = []
    for k, ((a, b, seg), (centre_s, lane_s)) in enumerate(zip(bounds, pieces, strict=True)):
        idx = [index[float(v)] for v in centre_s]
        shape = [(float(line.x[j]), float(line.y[j])) for j in idx]
        to_node = "n0" if spec.closed and k == n_edges - 1 else f"n{k + 1}"
        if spec.closed and k == n_edges - 1:
            shape[-1] = (nodes[0].x, nodes[0].y)  # within CLOSE_TOL_M of the integrated end
        lidx = np.array([index[float(v)] for v in lane_s])
        lane_shapes = []
        for lane in range(spec.lanes):
            x, y = line.offset(spec.lane_offset_m(lane))
            lane_shapes.append(tuple(zip(x[lidx].tolist(), y[lidx].tolist(), strict=True)))
        edges.append(
            EdgePlan(
                id=f"e{k}",
                from_node=f"n{k}",
                to_node=to_node,
                shape=tuple(shape),
                lanes=spec.lanes,
                lane_width_m=spec.lane_width_m,
                speed_mps=speed,
                friction_by_lane=spec.lane_frictions(seg),
                priority=MAIN_PRIORITY,
                s0=a,
                s1=b,
                lane_shapes=tuple(lane_shapes),
            )
        )
    for k, side in enumerate(spec.side_roads):
        joint = min(node_at_s, key=lambda v, side=side: abs(v - side.at_s_m))
        jx, jy = next((n.x, n.y) for n in nodes if n.id == node_at_s[joint])
        j = index[joint]
        sign = 1.0 if side.side == "left" else -1.0
        d = float(line.psi[j]) + sign * math.radians(side.angle_deg)
        far = (jx + side.length_m * math.cos(d), jy + side.length_m * math.sin(d))
        n = max(1, math.ceil(side.length_m / spec.max_edge_length_m - 1e-9))
        start, end = (far, (jx, jy)) if side.flow == "in" else ((jx, jy), far)
        pts = [
            (start[0] + (end[0] - start[0]) * t, start[1] + (end[1] - start[1]) * t)
            for t in np.linspace(0.0, 1.0, n + 1)
        ]
        pts[0], pts[-1] = start, end
        ids = [f"s{k}n{m}" for m in range(n)]
        ids = ids + [node_at_s[joint]] if side.flow == "in" else [node_at_s[joint]] + ids
        for m, nid in enumerate(ids):
            if not nid.startswith("n"):
                nodes.append(NodePlan(nid, pts[m][0], pts[m][1]))
        width = side.lane_width_m or spec.lane_width_m
        sp = (side.speed_limit_kmh or spec.speed_limit_kmh) / 3.6
        mu = spec.friction if side.friction is None else side.friction
        for m in range(n):
            edges.append(
                EdgePlan(
                    id=f"s{k}e{m}",
                    from_node=ids[m],
                    to_node=ids[m + 1],
                    shape=(pts[m], pts[m + 1]),
                    lanes=side.lanes,
                    lane_width_m=width,
                    speed_mps=sp,
                    friction_by_lane=(mu,) * side.lanes,
                    priority=SIDE_PRIORITY,
                    s0=side.length_m * m / n,
                    s1=side.length_m * (m + 1) / n,
                )
            )
    return tuple(nodes), tuple(edges)


def main_route(spec: RoadSpec) -> tuple[str, ...]:
    """Edge ids of the main road in driving order (the ego route)."""
    return tuple(f"e{k}" for k in range(len(_edge_bounds(spec))))


# ---------------------------------------------------------------------------------- writing


def _fmt(v: float) -> str:
    return f"{v:.6f}".rstrip("0").rstrip(".") if v != 0 else "0"


def _write_xml(root: ET.Element, path: Path) -> None:
    ET.indent(root, space="    ")
    path.write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n", encoding="utf-8"
    )


def write_plain_xml(spec: RoadSpec, out_dir: str | os.PathLike) -> tuple[Path, Path]:
    """Write <name>.nod.xml and <name>.edg.xml (netconvert's plain-XML input)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    nodes, edges = plan_edges(spec)
    nod = ET.Element("nodes")
    nod.append(ET.Comment(f" built by tools/netbuild.py from {Path(spec.source).name} "))
    for n in nodes:
        el = ET.SubElement(nod, "node", id=n.id, x=_fmt(n.x), y=_fmt(n.y), type="priority")
        if n.shape is not None:
            el.set("shape", " ".join(f"{_fmt(x)},{_fmt(y)}" for x, y in n.shape))
    edg = ET.Element("edges")
    edg.append(ET.Comment(" shapes: centre of the carriageway (spreadType center) "))
    for e in edges:
        el = ET.SubElement(
            edg,
            "edge",
            id=e.id,
            attrib={"from": e.from_node, "to": e.to_node},
            priority=str(e.priority),
            numLanes=str(e.lanes),
            speed=_fmt(e.speed_mps),
            spreadType="center",
            shape=" ".join(f"{_fmt(x)},{_fmt(y)}" for x, y in e.shape),
        )
        for i, mu in enumerate(e.friction_by_lane):
            lane = ET.SubElement(el, "lane", index=str(i), width=_fmt(e.lane_width_m), friction=_fmt(mu))
            if e.lane_shapes is not None:
                lane.set("shape", " ".join(f"{_fmt(x)},{_fmt(y)}" for x, y in e.lane_shapes[i]))
    nod_path, edg_path = out / f"{spec.name}.nod.xml", out / f"{spec.name}.edg.xml"
    _write_xml(nod, nod_path)
    _write_xml(edg, edg_path)
    return nod_path, edg_path


def netconvert_binary() -> str:
    """Path of netconvert: the eclipse-sumo wheel's (no SUMO_HOME needed), else $SUMO_HOME/bin,
    else PATH."""
    candidates = []
    try:
        import sumo  # the eclipse-sumo wheel

        candidates.append(Path(sumo.SUMO_HOME) / "bin" / "netconvert")
    except ImportError:
        pass
    if os.environ.get("SUMO_HOME"):
        candidates.append(Path(os.environ["SUMO_HOME"]) / "bin" / "netconvert")
    for c in candidates:
        for name in (c, c.with_suffix(".exe")):
            if name.is_file():
                return str(name)
    found = shutil.which("netconvert")
    if found:
        return found
    raise EcasError("netconvert not found: install eclipse-sumo (pip install eclipse-sumo) or set SUMO_HOME")


def _sumo_env() -> dict[str, str]:
    env = dict(os.environ)
    if "SUMO_HOME" not in env:
        try:
            import sumo

            env["SUMO_HOME"] = str(sumo.SUMO_HOME)
        except ImportError:
            pass
    return env


def build_network(spec_or_path: RoadSpec | str | os.PathLike, out_dir: str | os.PathLike) -> Path:
    """Write <name>.nod.xml, <name>.edg.xml, <name>.net.xml and <name>.friction.json into
    out_dir; return the .net.xml path. EcasError with netconvert's stderr if it fails."""
    spec = spec_or_path if isinstance(spec_or_path, RoadSpec) else load_spec(spec_or_path)
    out = Path(out_dir)
    nod_path, edg_path = write_plain_xml(spec, out)
    net_path = out / f"{spec.name}.net.xml"
    cmd = [
        netconvert_binary(),
        "--node-files",
        nod_path.name,
        "--edge-files",
        edg_path.name,
        "--output-file",
        net_path.name,
        *NETCONVERT_OPTIONS,
    ]
    try:
        proc = subprocess.run(cmd, cwd=out, env=_sumo_env(), capture_output=True, text=True, timeout=300)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise EcasError(f"{spec.source}: netconvert could not run ({e})") from e
    if proc.returncode != 0:
        detail = (proc.stderr or proc.stdout).strip()
        raise EcasError(f"{spec.source}: netconvert failed with exit code {proc.returncode}:\n{detail}")
    # the header comment carries a timestamp: drop it so a rebuild is byte-identical
    text = net_path.read_text(encoding="utf-8")
    net_path.write_text(re.sub(r"<!-- generated on \S+ by", "<!-- generated by", text, count=1), encoding="utf-8")
    root = validate_net(net_path)
    frictions = _lane_frictions(root)
    _check_frictions(spec, frictions, net_path)
    friction_path = out / f"{spec.name}.friction.json"
    friction_path.write_text(json.dumps(frictions, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    return net_path


def _lane_frictions(root: ET.Element) -> dict[str, float]:
    """lane id -> mu for every lane of the net (internal lanes included; SUMO's default 1)."""
    return {lane.get("id"): float(lane.get("friction", "1")) for lane in root.iter("lane")}


def _check_frictions(spec: RoadSpec, frictions: dict[str, float], net_path: Path) -> None:
    _, edges = plan_edges(spec)
    for e in edges:
        for i, mu in enumerate(e.friction_by_lane):
            got = frictions.get(f"{e.id}_{i}")
            if got is None or abs(got - mu) > 1e-6:
                raise EcasError(f"{net_path}: lane {e.id}_{i}: expected friction {mu:g}, netconvert wrote {got}")


def written_paths(spec: RoadSpec, out_dir: str | os.PathLike) -> tuple[Path, ...]:
    out = Path(out_dir)
    return tuple(out / f"{spec.name}{ext}" for ext in (".nod.xml", ".edg.xml", ".net.xml", ".friction.json"))


# ---------------------------------------------------------------------------------- validation


def validate_net(path: str | os.PathLike) -> ET.Element:
    """Check that `path` is a complete SUMO network XML before anything hands it to libsumo
    (which segfaults on a truncated network). Returns the parsed root element."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as e:
        raise ConfigError(f"{path}: cannot read ({e.strerror or e})") from e
    head = data.lstrip(b"\xef\xbb\xbf \t\r\n")
    if not head.startswith(b"<"):
        raise ConfigError(f"{path}: not XML (the file does not start with '<': {head[:20]!r})")
    try:
        root = ET.fromstring(data)
    except ET.ParseError as e:
        line = e.position[0] if e.position else "?"
        raise ConfigError(f"{path}: truncated or malformed XML at line {line} ({e})") from e
    if root.tag != "net":
        raise ConfigError(f"{path}: not a SUMO network (root element is <{root.tag}>)")
    if not any(e.get("function") != "internal" and e.find("lane") is not None for e in root.iter("edge")):
        raise ConfigError(f"{path}: not a usable SUMO network (no edge with lanes)")
    return root


# ---------------------------------------------------------------------------------- CLI


def main_net_build(argv: list[str] | None = None) -> int:
    """`ecas net build SPEC [SPEC ...] -o DIR`: build each spec, print the written paths.
    Errors propagate as EcasError (the ecas CLI prints `error: ...`, exit code 2)."""
    parser = argparse.ArgumentParser(
        prog="ecas net build", description="Build SUMO networks from road spec TOML files."
    )
    parser.add_argument("spec", nargs="+", help="road spec TOML file(s)")
    parser.add_argument("-o", "--out-dir", default=None, help="output directory (default: the directory of each spec)")
    args = parser.parse_args(argv)
    for spec_path in args.spec:
        spec = load_spec(spec_path)
        out_dir = Path(args.out_dir) if args.out_dir else Path(spec_path).parent
        build_network(spec, out_dir)
        for p in written_paths(spec, out_dir):
            print(p)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main_net_build())
    except EcasError as err:
        print(f"error: {err}", file=sys.stderr)
        sys.exit(2)
