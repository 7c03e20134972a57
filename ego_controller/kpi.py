"""Key performance indicators of a run: footprint geometry and gaps, IACA, peak errors.

* `footprint`, `rect_gap`: the project's own collision check (primary; SUMO's is per lane, see
  docs/architecture.md). Plain Python floats: called every 10 ms for each nearby obstacle.
* `iaca`: the paper's control-effort indicator (label IACA, after Chatzikomis et al.):
  IACA_u = 1 / (t_fin - t_in) * integral_{t_in}^{t_fin} |u| dt, trapezoidal.
* `KPIAccumulator`: fed once per control step, keeps running integrals and extrema only
  (O(1) memory per step; O(number of obstacles) for the per-obstacle minimum gaps).
* `PlanTracker`: the actual path against the planned trajectories over their whole horizon (the paper's
  tracking error: the generated trajectory against the actual one, over the manoeuvre).
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from .errors import ConfigError

# ---------------------------------------------------------------------------------- geometry


def footprint(x: float, y: float, psi: float, length: float, width: float, centre_offset: float = 0.0) -> np.ndarray:
    """Corners (4, 2) [m] of a length x width rectangle with heading psi [rad], counter-clockwise
    starting at the rear right. The geometric centre is `centre_offset` metres ahead of (x, y)
    along psi (the ego's (x, y) is its CG: offset = (front bumper - rear bumper)/2 measured from
    the CG, i.e. cg_to_front_bumper - length/2; obstacles: 0)."""
    c, s = math.cos(psi), math.sin(psi)
    cx = x + centre_offset * c
    cy = y + centre_offset * s
    hl, hw = 0.5 * length, 0.5 * width
    lx, ly = hl * c, hl * s  # half-length vector
    wx, wy = -hw * s, hw * c  # half-width vector (to the left)
    return np.array(
        (
            (cx - lx - wx, cy - ly - wy),
            (cx + lx - wx, cy + ly - wy),
            (cx + lx + wx, cy + ly + wy),
            (cx - lx + wx, cy - ly + wy),
        )
    )


def _points(poly: Any) -> list[tuple[float, float]]:
    """Vertices as float pairs in counter-clockwise order (a (n, 2) array or pairs)."""
    rows = poly.tolist() if hasattr(poly, "tolist") else poly
    pts = [(float(px), float(py)) for px, py in rows]
    n = len(pts)
    if n < 3:
        raise ConfigError(f"rect_gap: a polygon needs at least 3 vertices, got {n}")
    if n == 4:  # twice the signed area of a quadrilateral: cross product of the diagonals
        (x0, y0), (x1, y1), (x2, y2), (x3, y3) = pts
        area2 = (x2 - x0) * (y3 - y1) - (y2 - y0) * (x3 - x1)
    else:
        area2 = 0.0
        for i in range(n):
            xa, ya = pts[i - 1]
            xb, yb = pts[i]
            area2 += xa * yb - xb * ya
    if area2 < 0.0:
        pts.reverse()
    return pts


def _side(edges_of: list[tuple[float, float]], pts: list[tuple[float, float]]) -> tuple[bool, float]:
    """Edges of the CCW polygon `edges_of` against the vertices `pts` of the other one.

    Returns (separated, d2): separated is True when all of `pts` lie strictly outside one edge's
    line (a separating axis: for convex polygons some edge line of one of them separates them
    whenever they are disjoint); d2 is the smallest squared vertex-to-edge distance. No pair is
    pruned: a pruning by the side of the edge line is exact in exact arithmetic only, and faces
    touching within rounding would lose their ~0 pair."""
    separated = False
    best = math.inf
    x0, y0 = edges_of[-1]
    for x1, y1 in edges_of:
        dx, dy = x1 - x0, y1 - y0
        len2 = dx * dx + dy * dy
        if len2 <= 0.0:
            continue  # repeated vertex: no edge
        inv = 1.0 / math.sqrt(len2)
        nx, ny = dy * inv, -dx * inv  # outward normal of a CCW polygon
        all_out = True
        for px, py in pts:
            rx, ry = px - x0, py - y0
            s = rx * nx + ry * ny  # signed distance of the vertex from the edge's line
            if s <= 0.0:
                all_out = False
            t = rx * dx + ry * dy
            if t <= 0.0:
                d2 = rx * rx + ry * ry
            elif t >= len2:
                qx, qy = px - x1, py - y1
                d2 = qx * qx + qy * qy
            else:
                d2 = s * s
            if d2 < best:
                best = d2
        if all_out:
            separated = True
        x0, y0 = x1, y1
    return separated, best


def _rect_frame(rows: Any) -> tuple[float, float, float, float, float, float] | None:
    """(centre x, centre y, unit axis x, unit axis y, half length, half width) of a 4-vertex
    polygon that is a rectangle (to 1e-9 relative), else None. Vertex order CW or CCW."""
    try:
        (x0, y0), (x1, y1), (x2, y2), (x3, y3) = rows
    except (TypeError, ValueError):
        return None
    ax, ay = x1 - x0, y1 - y0
    bx, by = x3 - x0, y3 - y0
    la2 = ax * ax + ay * ay
    lb2 = bx * bx + by * by
    if la2 <= 0.0 or lb2 <= 0.0:
        return None
    tol = 1e-9 * (la2 + lb2)
    # a parallelogram (the diagonals bisect each other) with a right angle at p0
    px, py = x0 + x2 - x1 - x3, y0 + y2 - y1 - y3
    if px * px + py * py > 1e-9 * tol or abs(ax * bx + ay * by) > tol:
        return None
    la = math.sqrt(la2)
    return (0.5 * (x0 + x2), 0.5 * (y0 + y2), ax / la, ay / la, 0.5 * la, 0.5 * math.sqrt(lb2))


def _rect_side(frame: tuple[float, float, float, float, float, float], rows: Any) -> tuple[bool, float]:
    """The other polygon's vertices in the rectangle's own frame: (separated along one of the
    rectangle's two axes, smallest squared vertex-to-rectangle distance)."""
    cx, cy, ux, uy, hl, hw = frame
    best = math.inf
    lo_x = lo_y = math.inf
    hi_x = hi_y = -math.inf
    for px, py in rows:
        dx, dy = px - cx, py - cy
        lx = dx * ux + dy * uy
        ly = dy * ux - dx * uy
        if lx < lo_x:
            lo_x = lx
        if lx > hi_x:
            hi_x = lx
        if ly < lo_y:
            lo_y = ly
        if ly > hi_y:
            hi_y = ly
        ex = abs(lx) - hl
        ey = abs(ly) - hw
        if ex > 0.0:
            d2 = ex * ex + ey * ey if ey > 0.0 else ex * ex
        else:
            d2 = ey * ey if ey > 0.0 else 0.0
        if d2 < best:
            best = d2
    separated = lo_x > hl or hi_x < -hl or lo_y > hw or hi_y < -hw
    return separated, best


def _convex_gap(a: Any, b: Any) -> float:
    """rect_gap for any two convex polygons (the general path)."""
    pa, pb = _points(a), _points(b)
    sep_ab, d2_ab = _side(pa, pb)
    sep_ba, d2_ba = _side(pb, pa)
    if not (sep_ab or sep_ba):
        return 0.0
    return math.sqrt(min(d2_ab, d2_ba))


def rect_gap(a: Any, b: Any) -> float:
    """Minimum distance [m] between two convex polygons (e.g. `footprint` rectangles, as (n, 2)
    arrays or sequences of pairs), 0.0 when they overlap or touch.

    Separating-axis test on the edge normals of both (Ericson 2005, "Real-Time Collision
    Detection", sec. 5.2.1; for convex polygons an edge line of one of them separates them
    whenever they are disjoint), then the distance as the smallest vertex-to-other-polygon
    distance (the distance of two disjoint convex polygons is attained at a vertex of one of
    them; Ericson sec. 5.1.9). Two rectangles take a fast path in each one's own frame (two
    axes each, box distances); other convex polygons the general vertex-to-edge path."""
    ra = a.tolist() if hasattr(a, "tolist") else a
    rb = b.tolist() if hasattr(b, "tolist") else b
    fa = _rect_frame(ra)
    fb = _rect_frame(rb) if fa is not None else None
    if fa is None or fb is None:
        return _convex_gap(ra, rb)
    sep_ab, d2_ab = _rect_side(fa, rb)
    sep_ba, d2_ba = _rect_side(fb, ra)
    if not (sep_ab or sep_ba):
        return 0.0
    return math.sqrt(min(d2_ab, d2_ba))


# ---------------------------------------------------------------------------------- IACA


def iaca(t: Sequence[float], values: Sequence[float], t_in: float, t_fin: float) -> float:
    """IACA (paper eq. label IACA): (1 / (t_fin - t_in)) * integral_{t_in}^{t_fin} |value| dt.

    Trapezoidal rule on |value| over the samples inside the window, with |value| interpolated
    linearly at t_in and t_fin when they fall between samples. The window must lie within the
    sampled time span."""
    tt = np.asarray(t, dtype=float)
    vv = np.abs(np.asarray(values, dtype=float))
    if tt.ndim != 1 or vv.shape != tt.shape:
        raise ConfigError(f"iaca: t and values must be 1-D of the same length, got shapes {tt.shape} and {vv.shape}")
    if tt.size < 2:
        raise ConfigError(f"iaca: need at least 2 samples, got {tt.size}")
    if not (math.isfinite(t_in) and math.isfinite(t_fin)):
        raise ConfigError(f"iaca: t_in and t_fin must be finite, got {t_in!r} and {t_fin!r}")
    if t_fin <= t_in:
        raise ConfigError(f"iaca: t_fin ({t_fin} s) must be greater than t_in ({t_in} s)")
    if np.any(np.diff(tt) < 0.0):
        raise ConfigError("iaca: t must be non-decreasing")
    if t_in < tt[0] or t_fin > tt[-1]:
        raise ConfigError(f"iaca: window [{t_in}, {t_fin}] s is outside the samples [{tt[0]}, {tt[-1]}] s")
    inside = (tt > t_in) & (tt < t_fin)
    ts = np.concatenate(([t_in], tt[inside], [t_fin]))
    vs = np.concatenate(([np.interp(t_in, tt, vv)], vv[inside], [np.interp(t_fin, tt, vv)]))
    return float(np.trapezoid(vs, ts) / (t_fin - t_in))


# ---------------------------------------------------------------------------------- run KPIs

_IACA_NAMES = ("iaca_delta_rad", "iaca_ax_mps2", "iaca_mz_nm")


class KPIAccumulator:
    """Running KPIs of one run, fed once per control step by `update`.

    IACA of delta [rad], a_x [m/s^2] and M_z [N m] over the manoeuvre window: from the first
    step marked in_manoeuvre=True to the last such step (steps in between count whether marked
    or not); the whole run if no step is marked. IACA of the steering-wheel angle is the road-wheel
    one times `steering_ratio` (VehicleParams.steering_ratio: the paper's 0.09-0.14 rad are
    steering-wheel angles; a road-wheel mean of 0.09 rad at 60-80 km/h would need 12.6-17 m/s^2).
    The peaks |e_y|, |e_psi|, |beta| and the gaps are over the whole run. The peaks after the
    manoeuvre start at the first local minimum of |e_y| after the last marked step (the end of the
    return: the lane-centre crossing, or the closest approach), so that they measure the overshoot
    and the tracking that follow, not the window's own end condition; the final |e_y|, |e_psi| when
    |e_y| only decreased. A non-finite value makes its KPI NaN for the rest of the run (a broken run
    must not look good)."""

    def __init__(self, steering_ratio: float = 1.0) -> None:
        if not (isinstance(steering_ratio, (int, float)) and math.isfinite(steering_ratio) and steering_ratio > 0):
            raise ConfigError(f"KPIAccumulator.steering_ratio: expected a positive number, got {steering_ratio!r}")
        self.steering_ratio = float(steering_ratio)
        self.n_steps = 0
        self._t0 = self._t_prev = math.nan
        self._prev = (0.0, 0.0, 0.0)  # |delta|, |ax|, |mz| at the previous step
        self._int = [0.0, 0.0, 0.0]  # running trapezoidal integrals since the first step
        self._win_t = (math.nan, math.nan)  # t of the first and the last marked step
        self._win_first: tuple[float, float, float] | None = None
        self._win_last = (0.0, 0.0, 0.0)
        self._max = [0.0, 0.0, 0.0]  # |e_y|, |e_psi|, |beta|
        self._after = [0.0, 0.0]  # |e_y|, |e_psi| peaks after the return (tracking after the manoeuvre)
        self._after_started = False  # the first local minimum of |e_y| after the last marked step passed
        self._after_prev = (math.nan, math.nan)  # |e_y|, |e_psi| at the previous unmarked step
        self._last_marked = False
        self._gap_min: dict[Any, float] = {}
        self._collision = False

    def update(
        self,
        t: float,
        delta: float,
        ax: float,
        mz: float,
        e_y: float,
        e_psi: float,
        beta: float,
        gaps: Mapping[Any, float] | None = None,
        in_manoeuvre: bool = False,
    ) -> None:
        """One control step: time t [s] (non-decreasing), road-wheel angle delta [rad], longitudinal
        acceleration ax [m/s^2], torque-vectoring yaw moment mz [N m], lateral and heading errors
        e_y [m], e_psi [rad], sideslip beta [rad], gaps {obstacle id: footprint gap [m]}."""
        if self.n_steps and t < self._t_prev:
            raise ConfigError(f"KPIAccumulator.update: t = {t} s is before the previous step ({self._t_prev} s)")
        cur = (abs(delta), abs(ax), abs(mz))
        if self.n_steps == 0:
            self._t0 = t
        else:
            h = 0.5 * (t - self._t_prev)
            ints = self._int
            prev = self._prev
            ints[0] += h * (prev[0] + cur[0])
            ints[1] += h * (prev[1] + cur[1])
            ints[2] += h * (prev[2] + cur[2])
        self._prev = cur
        self._t_prev = t
        self.n_steps += 1
        self._last_marked = in_manoeuvre
        if in_manoeuvre:
            self._after = [0.0, 0.0]
            self._after_started = False
            self._after_prev = (math.nan, math.nan)
        else:
            cur_after = (abs(e_y), abs(e_psi))
            prev_ey = self._after_prev[0]
            if not self._after_started and (cur_after[0] > prev_ey or cur_after[0] != cur_after[0]):
                self._after_started = True  # |e_y| rises again (or is NaN): the minimum was the previous step
                self._after = [prev_ey, self._after_prev[1]]
            if self._after_started:
                af = self._after
                for k, v in enumerate(cur_after):
                    if af[k] == af[k] and not v <= af[k]:
                        af[k] = v
            self._after_prev = cur_after
        if in_manoeuvre:
            snap = (self._int[0], self._int[1], self._int[2])
            if self._win_first is None:
                self._win_first = snap
                self._win_t = (t, t)
            self._win_last = snap
            self._win_t = (self._win_t[0], t)
        mx = self._max
        for k, v in enumerate((abs(e_y), abs(e_psi), abs(beta))):
            if mx[k] == mx[k] and not v <= mx[k]:  # NaN stays NaN; NaN input sets NaN
                mx[k] = v
        if gaps:
            gm = self._gap_min
            for key, g in gaps.items():
                old = gm.get(key, math.inf)
                if old == old and not g >= old:
                    gm[key] = g
                if g <= 0.0:
                    self._collision = True

    def summary(self) -> dict[str, Any]:
        """KPIs so far. IACA values are None when the window has zero length (fewer than two
        distinct times); min_gap_m is None when no obstacle was ever reported."""
        out: dict[str, Any] = {"n_steps": self.n_steps}
        if self._win_first is not None:
            t_in, t_fin = self._win_t
            ints = [b - a for a, b in zip(self._win_first, self._win_last, strict=True)]
        else:
            t_in, t_fin = self._t0, self._t_prev
            ints = list(self._int)
        out["t_in_s"] = None if self.n_steps == 0 else t_in
        out["t_fin_s"] = None if self.n_steps == 0 else t_fin
        span = t_fin - t_in if self.n_steps else 0.0
        for name, integral in zip(_IACA_NAMES, ints, strict=True):
            out[name] = integral / span if span > 0.0 else None
        d = out["iaca_delta_rad"]
        out["iaca_delta_sw_rad"] = None if d is None else d * self.steering_ratio
        out["max_abs_ey_m"], out["max_abs_epsi_rad"], out["max_abs_beta_rad"] = self._max
        # tracking after the manoeuvre (the paper's "maximum lateral / heading error" after the avoidance):
        # the peaks from the first local minimum of |e_y| after the last marked step on (the last values if
        # |e_y| only fell); None when no step was marked (None as well while the window is still open at the
        # end: the ego never got back to its lane)
        marked = self._win_first is not None and not self._last_marked
        after = self._after if self._after_started else list(self._after_prev)
        out["max_abs_ey_after_m"] = after[0] if marked else None
        out["max_abs_epsi_after_rad"] = after[1] if marked else None
        by_obs = dict(self._gap_min)
        out["min_gap_by_obstacle"] = by_obs
        if by_obs:
            vals = list(by_obs.values())
            out["min_gap_m"] = math.nan if any(v != v for v in vals) else min(vals)
        else:
            out["min_gap_m"] = None
        out["collision"] = self._collision
        return out


class PlanTracker:
    """The actual pose against every live plan's prediction for now: the paper's tracking error between
    the generated (planned) trajectory and the actual one, over the plans' whole horizon, not only the
    first step of each (a plan restarted from the measured state every period is close to the car after
    one step by construction).

    `add(t, states, active)` registers a plan made at t (states (N+1, 4): x, y, v, psi in the fixed frame,
    one row per ts) when active (made within the manoeuvre window: a plan from before the engagement did
    not know of the manoeuvre, and comparing the swerve with it would measure the decision, not the
    tracking); `update(t, x, y, psi, active)` compares the pose at t with state j = (t - t_k) / ts of
    every registered plan made at t_k = t - j ts, j = 1..N: the lateral error in that state's own frame,
    n_j . (p - p_j) with n_j = (-sin psi_j, cos psi_j), and the heading error. Peaks are kept over the
    calls with active True; a non-finite error sets NaN."""

    def __init__(self, ts_s: float, horizon: int):
        self.ts_s = float(ts_s)
        self.horizon = int(horizon)
        self._plans: deque[tuple[float, np.ndarray]] = deque(maxlen=self.horizon)
        self.ey_max = 0.0  # m
        self.epsi_max = 0.0  # rad
        self.n_compared = 0

    def add(self, t_s: float, states: np.ndarray, active: bool = True) -> None:
        if active:
            self._plans.append((t_s, np.asarray(states, dtype=float)))
        else:
            self._plans.clear()

    def update(self, t_s: float, x: float, y: float, psi: float, active: bool) -> None:
        if not active:
            return
        for t_k, st in self._plans:
            j = int(round((t_s - t_k) / self.ts_s))
            if j < 1 or j >= st.shape[0]:
                continue
            px, py, _v, ppsi = st[j]
            e_y = abs(-math.sin(ppsi) * (x - px) + math.cos(ppsi) * (y - py))
            e_psi = abs(math.atan2(math.sin(psi - ppsi), math.cos(psi - ppsi)))
            self.n_compared += 1
            if self.ey_max == self.ey_max and not e_y <= self.ey_max:
                self.ey_max = e_y
            if self.epsi_max == self.epsi_max and not e_psi <= self.epsi_max:
                self.epsi_max = e_psi
