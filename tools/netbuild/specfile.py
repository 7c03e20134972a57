"""Road spec files (TOML): read, validate and build the RoadSpec (spec.py); every error is a
ConfigError `<file>: <key>: <what is wrong and what is allowed>`.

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
"""

from __future__ import annotations

import math
import os
import re
import tomllib
from pathlib import Path
from typing import Any, cast

import numpy as np

from ecas.ego_controller.angles import wrap_angle
from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.params import FRICTION, Limit, nearest
from ecas.tools.netbuild.geometry import centre_line
from ecas.tools.netbuild.spec import DIRECTIONS, FLOWS, SEGMENT_KINDS, RoadSpec, Segment, SideRoad

MIN_PIECE_M = 5.0  # m, shortest edge a side-road junction may cut off next to another joint
CLOSE_TOL_M = 0.05  # m, a closed road must end this close to its start
CLOSE_TOL_RAD = 1e-3  # rad, ... and with this heading difference (mod 2 pi)
_NAME_RE = re.compile(r"^[A-Za-z0-9_\-]+$")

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

    def __init__(self, source: str, table: Any, prefix: str, allowed: tuple[str, ...]) -> None:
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

    def _check(
        self,
        key: str,
        v: float,
        lo: float | None,
        hi: float | None,
        lo_open: bool,
        hi_open: bool,
        unit: str,
    ) -> float:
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

    def numbers(
        self,
        key: str,
        n: int,
        *,
        lo: float | None = None,
        hi: float | None = None,
        lo_open: bool = False,
        unit: str = "",
    ) -> tuple[float, ...] | None:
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


def _bounds(limit: Limit) -> dict[str, Any]:
    """A shared limit (ecas.ego_controller.params) as the range arguments of _Reader.number."""
    return {"lo": limit.lo, "hi": limit.hi, "lo_open": limit.lo_open, "unit": limit.unit}


def _interval(lo: float | None, hi: float | None, lo_open: bool, hi_open: bool) -> str:
    left = "(" if lo_open or lo is None else "["
    right = ")" if hi_open or hi is None else "]"
    return f"{left}{'-inf' if lo is None else f'{lo:g}'}, {'inf' if hi is None else f'{hi:g}'}{right}"


def _range(lo: float | None, hi: float | None, lo_open: bool, hi_open: bool, unit: str) -> str:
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
    lanes = cast(int, top.integer("lanes", lo=1, hi=8, required=True))  # required: never None
    lane_width = top.number("lane_width_m", lo=1.0, hi=10.0, unit="m", required=True)
    speed = top.number("speed_limit_kmh", lo=0.0, hi=400.0, lo_open=True, unit="km/h", required=True)
    friction = top.number("friction", 1.0, **_bounds(FRICTION))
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
    mu = r.number("friction", **_bounds(FRICTION))
    by_lane = r.numbers("friction_by_lane", lanes, **_bounds(FRICTION))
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
        friction=r.number("friction", **_bounds(FRICTION)),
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
