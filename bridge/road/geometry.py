"""The ego's route as a drivable line: lane centres joined through the junctions, lane changes as
smooth lateral transitions, the drivable corridor at every station, fitted smooth.

`compose_route` walks a LanePlan edge by edge. On an edge the ego's lateral position is a lane
coordinate lambda(u) (u: fraction of the edge's length, lambda: lane index, fractional during a
change): each lane change moves lambda by one lane with a quintic smoothstep
10 t^3 - 15 t^4 + 6 t^5 over its window (zero lateral speed and acceleration at both ends, so the
curvature stays continuous; peak lateral acceleration 5.77 W / T^2 for a lane width W over T
seconds). The point at u is the blend of the two lanes' centres at u (lanes of one edge are offsets
of its shape, so equal fractions lie on one normal). Across a junction the line follows the chosen
connection's internal lanes.

The corridor at a station is what the constraints may use: from the reference point to the outer
edge of the contiguous lanes of the same edge that admit the vehicle class (acceleration lanes and
lanes that end count until they end; other edges, the opposite direction, sidewalks and lanes the
class may not use do not). On internal lanes it is interpolated between the edges it joins.

The composed polyline is then fitted within a tube of a few centimetres (ego_controller.smoothing),
and every attribute is carried to the fitted stations. Positions along SUMO lanes (lane position
0..length, measured along the 3-D shape) map to the reference through the lane's fraction.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.smoothing import fit_centre_line

from .facts import LaneFacts
from .lane_plan import LanePlan

SAMPLE_M = 1.0  # m, sampling step along an edge before the fit
SHAPE_TOL_M = 0.10  # m, tube half width of the fit on lanes (largest distance from SUMO's lane shapes)
JUNCTION_TOL_M = 0.6  # m, on internal junction lanes and on lanes shorter than SHORT_LANE_M (SUMO draws
#                      short ones as chords with kinks; the junction's paved area holds the rounded turn)
SHORT_LANE_M = 5.0  # m, a lane this short is part of its junction's geometry (netconvert's tiny edges)
END_BUFFER_M = 10.0  # m, a change is complete this far before the lane it leaves ends (its latest end)
MIN_CHANGE_M = 15.0  # m, a change is never compressed below this length
_REVERSAL_MAX_M = 0.2  # m, a segment this short that doubles back is a netconvert artefact


def smoothstep5(t):
    """Quintic smoothstep 10 t^3 - 15 t^4 + 6 t^5 on [0, 1] (clamped): C2 at both ends."""
    t = np.clip(t, 0.0, 1.0)
    return t * t * t * (10.0 + t * (-15.0 + 6.0 * t))


@dataclass(frozen=True)
class LaneChange:
    """One lane change of the plan: on `edge`, lane index `from_index` -> `to_index` (neighbours),
    blending over the reference stations [start_s, end_s] [m]; end_s may move up to latest_end_s
    (END_BUFFER_M before the left lane ends) when the target lane has no room yet."""

    number: int  # 0, 1, ... along the route
    edge: str
    from_index: int
    to_index: int
    start_s: float
    end_s: float
    earliest_s: float
    latest_end_s: float

    @property
    def direction(self) -> int:
        """+1: to the left, -1: to the right."""
        return 1 if self.to_index > self.from_index else -1


@dataclass(frozen=True, eq=False)
class RouteGeometry:
    """The ego's route fitted smooth. Per station i (every SAMPLE_M): s[i] [m], xy[i] [m], psi[i]
    [rad], kappa[i] [1/m], left_width_m[i] / right_width_m[i] (reference point to the corridor's left /
    right edge), friction[i], speed_limit_mps[i], lane_ids[i] (the lane the station lies in, ':'-lanes
    inside junctions), edges[i]. changes: the plan's lane changes; max_shape_offset_m: the fit's
    largest distance from the composed lane line."""

    s: np.ndarray
    xy: np.ndarray
    psi: np.ndarray
    kappa: np.ndarray
    left_width_m: np.ndarray
    right_width_m: np.ndarray
    friction: np.ndarray
    speed_limit_mps: np.ndarray
    lane_ids: tuple[str, ...]
    edges: tuple[str, ...]
    changes: tuple[LaneChange, ...]
    max_shape_offset_m: float
    _lane_u: Mapping[str, tuple[np.ndarray, np.ndarray, float]] = field(repr=False, default_factory=dict)

    @property
    def length_m(self) -> float:
        return float(self.s[-1])

    def s_at(self, lane_id: str, pos_m: float) -> float | None:
        """The station [m] of SUMO lane position pos_m on lane_id (any lane of a route edge, or an
        internal lane the route drives), or None when the lane is not on the route."""
        entry = self._lane_u.get(lane_id)
        if entry is None:
            return None
        u_grid, s_grid, length = entry
        u = min(max(pos_m / length, 0.0), 1.0) if length > 0.0 else 0.0
        return float(np.interp(u, u_grid, s_grid))


def _polyline_at(shape: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points and unit tangents of a polyline at fractions u of its 2-D length."""
    seg = np.diff(shape, axis=0)
    sl = np.hypot(seg[:, 0], seg[:, 1])
    t = np.concatenate(([0.0], np.cumsum(sl)))
    total = t[-1] if t[-1] > 0.0 else 1.0
    tq = np.clip(u, 0.0, 1.0) * total
    i = np.clip(np.searchsorted(t, tq, side="right") - 1, 0, len(sl) - 1)
    f = (tq - t[i]) / np.where(sl[i] > 0.0, sl[i], 1.0)
    pts = shape[i] + f[:, None] * seg[i]
    tan = seg[i] / np.where(sl[i] > 0.0, sl[i], 1.0)[:, None]
    return pts, tan


def forward_points(points: Sequence[Sequence[float]] | np.ndarray, short_m: float = _REVERSAL_MAX_M) -> list[int]:
    """Indices of the points to keep so that the polyline never doubles back on a short segment (a
    centimetre-long internal lane pointing backwards at a joint is a spike in heading and curvature)."""
    pts = np.asarray(points, dtype=float)
    if len(pts) < 3 or np.all(np.hypot(*np.diff(pts, axis=0).T) >= short_m):
        return list(range(len(pts)))  # no short segment: nothing can double back on one
    p = pts.tolist()
    keep = [0]
    for i in range(1, len(p)):
        if len(keep) >= 2:
            (ax, ay), (bx, by), (cx, cy) = p[keep[-2]], p[keep[-1]], p[i]
            abx, aby, bcx, bcy = bx - ax, by - ay, cx - bx, cy - by
            short = min(math.hypot(abx, aby), math.hypot(bcx, bcy)) < short_m
            if short and abx * bcx + aby * bcy < 0.0:
                keep.pop()
        keep.append(i)
    return keep


@dataclass
class _Raw:
    """The composed (unfitted) line, point by point."""

    xy: list[np.ndarray] = field(default_factory=list)
    lw: list[np.ndarray] = field(default_factory=list)
    rw: list[np.ndarray] = field(default_factory=list)
    mu: list[np.ndarray] = field(default_factory=list)
    vmax: list[np.ndarray] = field(default_factory=list)
    lane: list[str] = field(default_factory=list)
    edge: list[str] = field(default_factory=list)

    @property
    def n(self) -> int:
        return len(self.lane)

    def add(self, xy, lw, rw, mu, vmax, lanes: Sequence[str], edge: str) -> None:
        self.xy.append(np.asarray(xy, dtype=float))
        self.lw.append(np.asarray(lw, dtype=float))
        self.rw.append(np.asarray(rw, dtype=float))
        self.mu.append(np.asarray(mu, dtype=float))
        self.vmax.append(np.asarray(vmax, dtype=float))
        self.lane.extend(lanes)
        self.edge.extend([edge] * len(lanes))


def _corridor(lanes: Sequence[LaneFacts], u: np.ndarray, ref_xy: np.ndarray, cur: np.ndarray):
    """(left, right) corridor widths [m] at the points ref_xy of an edge at fractions u, the ego in
    lane index cur[i] (the contiguous permitted lanes around it)."""
    n = len(lanes)
    cen = []
    tangents = []
    for ln in lanes:
        p, tan = _polyline_at(ln.shape, u)
        cen.append(p)
        tangents.append(tan)
    nor = np.column_stack([-tangents[0][:, 1], tangents[0][:, 0]])  # the rightmost lane's normal
    off = np.stack([np.einsum("ij,ij->i", c - ref_xy, nor) for c in cen])  # (n_lanes, n_pts), left positive
    half = np.array([0.5 * ln.width_m for ln in lanes])
    perm = [ln.permitted for ln in lanes]
    top = list(range(n))  # per lane index: the outermost contiguous permitted lane to the left / right
    bot = list(range(n))
    for c in range(n):
        while top[c] + 1 < n and perm[top[c] + 1]:
            top[c] += 1
        while bot[c] - 1 >= 0 and perm[bot[c] - 1]:
            bot[c] -= 1
    cols = np.arange(len(u))
    t_idx, b_idx = np.asarray(top)[cur], np.asarray(bot)[cur]
    left = off[t_idx, cols] + half[t_idx]
    right = -(off[b_idx, cols] - half[b_idx])
    return left, right


def _change_windows(
    entry: int,
    exit_: int,
    length_m: float,
    u_from: float,
    change_len: float,
    first_number: int,
    delays_m: Mapping[int, float],
) -> list[tuple[int, float, float, float, float]]:
    """The change windows on one edge as fractions of its length: (number, u_start, u_end, u_earliest,
    u_latest_end). By default the last change ends one change length before its latest end (well
    before the last point); delays_m (change number -> metres) moves a change later, never past its
    latest end. Too little room: the changes share what there is, none shorter than MIN_CHANGE_M."""
    c = abs(exit_ - entry)
    if c == 0:
        return []
    L = max(length_m, 1e-9)
    du = change_len / L
    u_latest = max(u_from, 1.0 - END_BUFFER_M / L)
    u_end = u_latest - du
    if u_end - u_from < c * du:
        u_end = u_latest
        du = max((u_end - u_from) / c, MIN_CHANGE_M / L)
    out = []
    for j in range(c):
        u1 = u_end - (c - 1 - j) * du
        latest = u_latest - (c - 1 - j) * du
        u1 = min(u1 + delays_m.get(first_number + j, 0.0) / L, latest)
        out.append((first_number + j, max(u1 - du, u_from), u1, u_from, latest))
    return out


def _lane_points(lanes: Sequence[LaneFacts], u: np.ndarray, lam: np.ndarray) -> np.ndarray:
    """Points at fractions u between the centres of lanes floor(lam) and floor(lam) + 1."""
    lo = np.clip(np.floor(lam).astype(int), 0, len(lanes) - 1)
    frac = np.clip(lam - lo, 0.0, 1.0)
    pts = np.empty((len(u), 2))
    for idx in np.unique(lo).tolist():
        m = lo == idx
        p, _ = _polyline_at(lanes[idx].shape, u[m])
        if idx + 1 < len(lanes) and np.any(frac[m] > 0.0):
            q, _ = _polyline_at(lanes[idx + 1].shape, u[m])
            p = p + frac[m, None] * (q - p)
        pts[m] = p
    return pts


def compose_route(
    plan: LanePlan,
    internal: Mapping[str, LaneFacts],
    change_length_m: Callable[[int], float],
    *,
    depart_pos_m: float = 0.0,
    change_delays_m: Mapping[int, float] | None = None,
    shape_tol_m: float = SHAPE_TOL_M,
    junction_tol_m: float = JUNCTION_TOL_M,
) -> RouteGeometry:
    """The RouteGeometry of a lane plan (module docstring). internal: the facts of the internal junction
    lanes the plan's links go through; change_length_m(k): a lane change's length on edge k [m];
    depart_pos_m: SUMO lane position of the ego's front bumper at departure (no change before it);
    change_delays_m: change number -> metres to move that change later (the target lane has no room
    yet), up to its latest end."""
    delays = dict(change_delays_m or {})
    raw = _Raw()
    wins_raw: list[tuple[int, str, int, int, int, np.ndarray, float, float, float, float]] = []
    lane_u: dict[str, tuple[np.ndarray, np.ndarray, float]] = {}  # raw point indices, mapped to s below
    number = 0
    steps = plan.steps
    for k, st in enumerate(steps):
        lanes = st.lanes
        base = lanes[st.entry]
        shape_len = float(np.sum(np.hypot(*np.diff(base.shape, axis=0).T)))
        n_pts = max(int(math.ceil(shape_len / SAMPLE_M)), 1) + 1
        u = np.linspace(0.0, 1.0, n_pts)
        u_from = min(max(depart_pos_m / max(base.length_m, 1e-9), 0.0), 1.0) if k == 0 else 0.0
        wins = _change_windows(st.entry, st.exit, shape_len, u_from, change_length_m(k), number, delays)
        step_dir = 1 if st.exit > st.entry else -1
        lam = np.full(n_pts, float(st.entry))
        for _, u0, u1, _, _ in wins:
            lam = lam + step_dir * smoothstep5((u - u0) / max(u1 - u0, 1e-12))
        pts = _lane_points(lanes, u, lam)
        cur = np.clip(np.rint(lam).astype(int), 0, len(lanes) - 1)
        lw, rw = _corridor(lanes, u, pts, cur)
        i0 = raw.n
        raw.add(
            pts,
            lw,
            rw,
            [lanes[c].friction for c in cur],
            [lanes[c].max_speed_mps for c in cur],
            [lanes[c].id for c in cur],
            st.edge,
        )
        idx = np.arange(i0, i0 + n_pts, dtype=float)
        for ln in lanes:
            lane_u[ln.id] = (u, idx, ln.length_m)
        for nb, u0, u1, ue, ul in wins:
            wins_raw.append((nb, st.edge, st.entry, step_dir, i0, u, u0, u1, ue, ul))
        number += len(wins)
        if st.link is None:
            continue
        # through the junction: the connection's internal lanes; widths interpolated to the next edge's
        nxt = steps[k + 1]
        u_next = np.zeros(1)
        p_next = _lane_points(nxt.lanes, u_next, np.array([float(nxt.entry)]))
        nlw, nrw = _corridor(nxt.lanes, u_next, p_next, np.array([nxt.entry]))
        parts = []
        for via in st.link.via:
            f = internal.get(via)
            if f is None:
                raise ConfigError(f"ego.route: internal lane {via!r} of the junction after {st.edge!r} is unknown")
            parts.append(f)
        if parts:
            jp = np.vstack([np.asarray(f.shape, dtype=float) for f in parts])
            d = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(jp, axis=0).T))))
            w = d / d[-1] if d[-1] > 0.0 else np.zeros_like(d)
            labels = [f.id for f in parts for _ in range(len(f.shape))]
            j0 = raw.n
            raw.add(
                jp,
                lw[-1] + w * (nlw[0] - lw[-1]),
                rw[-1] + w * (nrw[0] - rw[-1]),
                [f.friction for f in parts for _ in range(len(f.shape))],
                [f.max_speed_mps for f in parts for _ in range(len(f.shape))],
                labels,
                parts[0].edge,
            )
            for f in parts:
                idx = np.array([j0 + i for i, name in enumerate(labels) if name == f.id], dtype=float)
                lane_u[f.id] = (np.linspace(0.0, 1.0, len(idx)) if len(idx) > 1 else np.zeros(1), idx, f.length_m)
    xy = np.vstack(raw.xy)
    # duplicates (SUMO joins lanes end to start): a point within 1 mm of the one before it
    kept = np.flatnonzero(np.concatenate(([True], np.hypot(*np.diff(xy, axis=0).T) >= 1e-3)))
    kept = kept[np.asarray(forward_points(xy[kept]))]
    if len(kept) < 2:
        raise ConfigError("ego.route: the route's centre line has fewer than 2 distinct points")
    t_kept = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(xy[kept], axis=0).T))))
    # every raw point's parameter: that of the last kept point at or before it
    prev = np.clip(np.searchsorted(kept, np.arange(len(xy)), side="right") - 1, 0, len(kept) - 1)
    t_raw = t_kept[prev]
    short = {lane for lane, (_, _, length) in lane_u.items() if length < SHORT_LANE_M}
    wide = {lane for lane in set(raw.lane) if lane.startswith(":") or lane in short}
    lane_arr = np.asarray(raw.lane, dtype=object)
    tol = np.where(np.isin(lane_arr[kept], list(wide)), junction_tol_m, shape_tol_m)
    fit = fit_centre_line(xy[kept], tol_m=tol, step_m=SAMPLE_M)
    near = kept[np.clip(np.searchsorted(t_kept, fit.t, side="right") - 1, 0, len(kept) - 1)]
    lw_a, rw_a = np.concatenate(raw.lw), np.concatenate(raw.rw)

    def s_of_raw(i_raw: np.ndarray) -> np.ndarray:
        return np.interp(t_raw[np.asarray(i_raw, dtype=int)], fit.t, fit.s)

    changes = []
    for nb, edge, entry, step_dir, i0, u, u0, u1, ue, ul in wins_raw:
        first = min(w[0] for w in wins_raw if w[1] == edge)
        s_edge = s_of_raw(np.arange(i0, i0 + len(u)))
        j = nb - first
        changes.append(
            LaneChange(
                nb,
                edge,
                entry + step_dir * j,
                entry + step_dir * (j + 1),
                *(float(np.interp(x, u, s_edge)) for x in (u0, u1, ue, ul)),
            )
        )
    return RouteGeometry(
        s=fit.s,
        xy=np.column_stack([fit.x, fit.y]),
        psi=fit.psi,
        kappa=fit.kappa,
        left_width_m=np.interp(fit.t, t_kept, lw_a[kept]),
        right_width_m=np.interp(fit.t, t_kept, rw_a[kept]),
        friction=np.concatenate(raw.mu)[near],
        speed_limit_mps=np.concatenate(raw.vmax)[near],
        lane_ids=tuple(raw.lane[i] for i in near),
        edges=tuple(raw.edge[i] for i in near),
        changes=tuple(changes),
        max_shape_offset_m=fit.max_offset_m,
        _lane_u={key: (uu, s_of_raw(ii), ln) for key, (uu, ii, ln) in lane_u.items()},
    )
