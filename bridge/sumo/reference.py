"""The ego's reference as SUMO's network gives it: one lane's centre line along a route.

`build_route_geometry(network, edges, lane)` joins the lane's shape on every route edge through the
junctions' internal lanes into one polyline, with the drivable width either side, the friction and
the speed limit per point (`RouteGeometry`); ego_controller.reference turns it into the planner's
Reference.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ecas.ego_controller.errors import ConfigError

from .network import Link, SumoNetwork, lane_index

DUPLICATE_TOL_M = 1e-3  # m, consecutive polyline points closer than this are one point
REVERSAL_MAX_M = 0.2  # m, a centre-line segment this short that doubles back is a netconvert artefact
_MAX_INTERNAL_CHAIN = 16  # internal lanes followed through one junction at most


@dataclass(frozen=True, eq=False)
class RouteGeometry:
    """The centre line of one lane along a route, through the junctions' internal lanes.

    Per point i: xy[i] (m, SUMO's fixed frame), s[i] arc length from the first point (m),
    left_width_m[i] / right_width_m[i]: distance from the lane centre to the left / right edge of
    the drivable carriageway (half this lane's width plus the widths of the adjacent lanes that allow
    passenger cars, stopping at the first one that does not: a sidewalk or bike lane is not road),
    friction[i] (SUMO lane friction, 1.0 = dry), speed_limit_mps[i], lane_ids[i] (SUMO lane the
    point belongs to; internal junction lanes start with ':'). On internal lanes the widths are
    interpolated along the junction between the incoming and the outgoing lane.
    Arrays are read-only.
    """

    xy: np.ndarray
    s: np.ndarray
    left_width_m: np.ndarray
    right_width_m: np.ndarray
    friction: np.ndarray
    speed_limit_mps: np.ndarray
    lane_ids: tuple[str, ...]
    length_m: float

    def __post_init__(self) -> None:
        n = len(self.lane_ids)
        if self.xy.shape != (n, 2) or n < 2:
            raise ConfigError(f"RouteGeometry.xy: expected shape ({n}, 2) with n >= 2, got {self.xy.shape}")
        for name in ("s", "left_width_m", "right_width_m", "friction", "speed_limit_mps"):
            a = getattr(self, name)
            if a.shape != (n,):
                raise ConfigError(f"RouteGeometry.{name}: expected shape ({n},), got {a.shape}")
        for name in ("xy", "s", "left_width_m", "right_width_m", "friction", "speed_limit_mps"):
            getattr(self, name).setflags(write=False)

    @property
    def n_points(self) -> int:
        return len(self.lane_ids)


def forward_points(pts: Sequence[tuple[float, float]], short_m: float = REVERSAL_MAX_M) -> list[int]:
    """Indices of the points to keep so that the polyline never doubles back on a short segment.

    At a joint inside a curve netconvert can make an internal lane a centimetre long that points
    backwards; in the centre line that is a spike that ruins heading and curvature. A point is dropped
    when the segment into it or out of it is shorter than short_m and the direction reverses there.
    """
    keep = [0]
    for i in range(1, len(pts)):
        if len(keep) >= 2:
            a, b, c = pts[keep[-2]], pts[keep[-1]], pts[i]
            ab = (b[0] - a[0], b[1] - a[1])
            bc = (c[0] - b[0], c[1] - b[1])
            short = min(math.hypot(*ab), math.hypot(*bc)) < short_m
            if short and ab[0] * bc[0] + ab[1] * bc[1] < 0.0:
                keep.pop()  # b is the tip of a spike
        keep.append(i)
    return keep


def internal_chain(network: SumoNetwork, links: Sequence[Link], next_edge: str, next_lane: str) -> list[str]:
    """Internal (junction) lanes from a lane's link to next_edge, preferring the one to next_lane."""
    cands = [lk for lk in links if network.edge_of(lk.lane) == next_edge]
    if not cands:
        return []
    want = lane_index(next_lane)
    link = min(cands, key=lambda lk: abs(lane_index(lk.lane) - want))
    chain: list[str] = []
    via = link.via
    while via and via.startswith(":") and len(chain) < _MAX_INTERNAL_CHAIN:
        chain.append(via)
        nxt = network.lane(via).links
        via = nxt[0].lane if nxt else ""
        # internal lanes continue into further internal lanes (junctions with internal stop points)
    return chain


def build_route_geometry(
    network: SumoNetwork, edges: Sequence[str], lane: int, max_spacing_m: float | None
) -> RouteGeometry:
    """The centre line of lane index `lane` (clamped to the lanes each edge has) along `edges`.

    Segments longer than max_spacing_m are split evenly (None: SUMO's own points only). Points are
    labelled with the lane of the segment they end, so segment i -> i+1 lies on lane lane_ids[i + 1]."""
    pts: list[tuple[float, float]] = []
    left: list[float] = []
    right: list[float] = []
    fric: list[float] = []
    vmax: list[float] = []
    ids: list[str] = []

    def append(p: tuple[float, float], lw: float, rw: float, mu: float, v: float, lid: str) -> None:
        if pts and math.hypot(p[0] - pts[-1][0], p[1] - pts[-1][1]) < DUPLICATE_TOL_M:
            return
        pts.append((float(p[0]), float(p[1])))
        left.append(lw)
        right.append(rw)
        fric.append(mu)
        vmax.append(v)
        ids.append(lid)

    lane_ids = [f"{e}_{min(lane, network.n_lanes(e) - 1)}" for e in edges]
    for k, (edge, lane_id) in enumerate(zip(edges, lane_ids, strict=True)):
        info = network.lane(lane_id)
        lw, rw = network.carriageway_widths(edge, lane_index(lane_id))
        for p in info.shape:
            append(p, lw, rw, info.friction, info.max_speed_mps, lane_id)
        if k + 1 == len(edges):
            break
        nxt_lane = lane_ids[k + 1]
        chain = internal_chain(network, info.links, edges[k + 1], nxt_lane)
        if not chain:
            continue  # no connection from this lane: the polyline jumps to the next lane's start
        lw2, rw2 = network.carriageway_widths(edges[k + 1], lane_index(nxt_lane))
        ipts: list[tuple[tuple[float, float], str]] = []
        for via in chain:
            for p in network.lane(via).shape:
                ipts.append((p, via))
        # widths interpolated along the junction from the incoming to the outgoing lane
        d = [0.0]
        for (p, _), (q, _) in zip(ipts, ipts[1:], strict=False):
            d.append(d[-1] + math.hypot(q[0] - p[0], q[1] - p[1]))
        total = d[-1] if d[-1] > 0 else 1.0
        for (p, via), dist in zip(ipts, d, strict=True):
            u = dist / total
            vinfo = network.lane(via)
            append(p, lw + u * (lw2 - lw), rw + u * (rw2 - rw), vinfo.friction, vinfo.max_speed_mps, via)

    keep = forward_points(pts)
    if len(keep) < len(pts):
        pts = [pts[i] for i in keep]
        left, right, fric, vmax = ([seq[i] for i in keep] for seq in (left, right, fric, vmax))
        ids = [ids[i] for i in keep]
    xy = np.asarray(pts, dtype=float)
    if len(xy) < 2:
        raise ConfigError(f"ego.route: the route {list(edges)} has a centre line of fewer than 2 points")
    lw_a, rw_a, mu_a, v_a = (np.asarray(a, dtype=float) for a in (left, right, fric, vmax))
    if max_spacing_m is not None:
        seg = np.hypot(*np.diff(xy, axis=0).T)
        n_sub = np.maximum(1, np.ceil(seg / max_spacing_m - 1e-9).astype(int))
        if (n_sub > 1).any():
            # point j of segment i at fraction u = j / n_sub[i]; the segment's end point keeps its values
            seg_idx = np.repeat(np.arange(len(seg)), n_sub)
            frac = np.concatenate([np.arange(1, k + 1) / k for k in n_sub])
            xy = np.vstack([xy[:1], xy[seg_idx] + frac[:, None] * (xy[seg_idx + 1] - xy[seg_idx])])
            lw_a = np.concatenate([lw_a[:1], lw_a[seg_idx] + frac * (lw_a[seg_idx + 1] - lw_a[seg_idx])])
            rw_a = np.concatenate([rw_a[:1], rw_a[seg_idx] + frac * (rw_a[seg_idx + 1] - rw_a[seg_idx])])
            mu_a = np.concatenate([mu_a[:1], mu_a[seg_idx + 1]])
            v_a = np.concatenate([v_a[:1], v_a[seg_idx + 1]])
            ids = [ids[0]] + [ids[i + 1] for i in seg_idx]
    s = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))))
    return RouteGeometry(
        xy=xy,
        s=s,
        left_width_m=lw_a,
        right_width_m=rw_a,
        friction=mu_a,
        speed_limit_mps=v_a,
        lane_ids=tuple(ids),
        length_m=float(s[-1]),
    )
