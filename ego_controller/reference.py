"""Reference line: a lane centre as a function of arc length s.

Paper section "Reference Trajectory Generator" (labels Clothoid_heading, Clothoid_X,
Clothoid_Y): the reference is parametrised by its curvature kappa(s), with
psi_ref(s) = int kappa ds, x_ref = int cos psi_ref ds, y_ref = int sin psi_ref ds.

SUMO hands us lane centres as polylines of possibly coarse points (and with kinks at
junctions). `Reference.from_polyline` fits a cubic spline through the points parametrised by
chord length, samples it densely (every `ds_m`), takes heading and curvature from the spline's
derivatives, smooths the curvature over a short window (kinks become short clothoid-like
transitions instead of curvature spikes) and stores plain arrays; every lookup afterwards is
an `np.interp` on those arrays.

Widths: `left_width` / `right_width` are the distances [m] from the reference line to the
left / right road edge (the whole carriageway, not the lane), scalars or one per input point.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any, cast

import numpy as np
import numpy.typing as npt

from .angles import wrap_angle
from .errors import ConfigError


def _natural_cubic(
    t: np.ndarray, y: np.ndarray, tt: np.ndarray
) -> tuple[tuple[np.ndarray, ...], tuple[np.ndarray, ...], tuple[np.ndarray, ...]]:
    """Natural cubic spline through (t, y) (t increasing, y (n, k) with k curves), evaluated at tt:
    (values, first derivatives, second derivatives), each a tuple of k arrays. The second derivatives
    M at the knots solve the tridiagonal system h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} =
    6 (d_i - d_{i-1}), d_i the slope of segment i, with M_0 = M_{n-1} = 0 (de Boor 2001, "A Practical
    Guide to Splines", ch. IV; Press et al. 2007, "Numerical Recipes", sec. 3.3). The same spline as
    scipy.interpolate.CubicSpline(bc_type="natural"), without importing scipy.interpolate (a large part
    of every process's start-up)."""
    n = t.size
    h = np.diff(t)
    d = np.diff(y, axis=0) / h[:, None]
    m = np.zeros_like(y)
    if n > 2:
        ab = np.zeros((3, n - 2))
        ab[0, 1:] = h[1:-1]  # super-diagonal
        ab[1] = 2.0 * (h[:-1] + h[1:])
        ab[2, :-1] = h[1:-1]  # sub-diagonal
        from scipy.linalg import solve_banded  # here: scipy.linalg loads only when a spline is fitted

        m[1:-1] = solve_banded((1, 1), ab, 6.0 * np.diff(d, axis=0))
    i = np.clip(np.searchsorted(t, tt, side="right") - 1, 0, n - 2)
    hi = h[i][:, None]
    a = (t[i + 1][:, None] - tt[:, None]) / hi
    b = 1.0 - a
    mi, mj = m[i], m[i + 1]
    val = a * y[i] + b * y[i + 1] + ((a**3 - a) * mi + (b**3 - b) * mj) * hi * hi / 6.0
    der = d[i] + ((1.0 - 3.0 * a * a) * mi + (3.0 * b * b - 1.0) * mj) * hi / 6.0
    der2 = a * mi + b * mj
    return tuple(val.T), tuple(der.T), tuple(der2.T)


@dataclass(frozen=True)
class Projection:
    """A point expressed against the reference: arc length s [m], signed lateral error e_y [m]
    (positive to the left), heading error e_psi = psi - psi_ref(s) [rad], wrapped to (-pi, pi]."""

    s: float
    e_y: float
    e_psi: float


def _per_point(value: npt.ArrayLike, n: int, name: str) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 0:
        arr = np.full(n, float(arr))
    if arr.shape != (n,):
        raise ConfigError(f"Reference.{name}: expected a scalar or {n} values (one per point), got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ConfigError(f"Reference.{name}: values must be finite")
    return arr


NO_SPEED_CAP_MPS = 1e3  # m/s, the speed cap where the road sets none (finite: caps are interpolated)


class Reference:
    """Dense arrays s, x, y, psi, kappa, left_width, right_width, friction and speed_cap [m/s] (the
    road's speed limit and curvature speed, planned ahead: ego_controller/speed_profile.py), one per
    `ds_m`."""

    def __init__(
        self,
        s: npt.ArrayLike,
        x: npt.ArrayLike,
        y: npt.ArrayLike,
        psi: npt.ArrayLike,
        kappa: npt.ArrayLike,
        left_width: npt.ArrayLike,
        right_width: npt.ArrayLike,
        friction: npt.ArrayLike | None = None,
        speed_cap: npt.ArrayLike | None = None,
    ):
        self.s = np.asarray(s, dtype=float)
        self.x = np.asarray(x, dtype=float)
        self.y = np.asarray(y, dtype=float)
        self.psi = np.asarray(psi, dtype=float)
        self.kappa = np.asarray(kappa, dtype=float)
        self.left_width = np.asarray(left_width, dtype=float)
        self.right_width = np.asarray(right_width, dtype=float)
        n = self.s.size
        self.friction = np.ones(n) if friction is None else np.asarray(friction, dtype=float)
        self.speed_cap = (
            np.full(n, NO_SPEED_CAP_MPS)
            if speed_cap is None
            else np.minimum(np.asarray(speed_cap, float), NO_SPEED_CAP_MPS)
        )
        for name in self._COLUMNS:
            if getattr(self, name).shape != (n,):
                raise ConfigError(f"Reference.{name}: expected {n} values, got {getattr(self, name).shape}")
        if n < 2 or np.any(np.diff(self.s) <= 0):
            raise ConfigError("Reference.s: needs >= 2 strictly increasing arc lengths")
        # every lookup indexes a uniform grid in s directly (O(1), no search): resample once if needed
        grid = np.linspace(self.s[0], self.s[-1], n)
        if np.max(np.abs(grid - self.s)) > 1e-9:
            for name in self._COLUMNS:
                setattr(self, name, np.interp(grid, self.s, getattr(self, name)))
            self.s = grid
        self.ds = float(self.s[1] - self.s[0])
        self._s0 = float(self.s[0])
        self._n = n
        self._table = np.column_stack([getattr(self, name) for name in self._COLUMNS])
        self._xl, self._yl, self._pl = self.x.tolist(), self.y.tolist(), self.psi.tolist()
        self._xy = np.column_stack([self.x, self.y])

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_polyline(
        cls,
        xy: npt.ArrayLike,
        left_width: float | np.ndarray = 2.5,
        right_width: float | np.ndarray = 2.5,
        friction: float | np.ndarray = 1.0,
        *,
        ds_m: float = 1.0,
        smooth_m: float = 6.0,
    ) -> Reference:
        """Reference from lane-centre points `xy` (n, 2) [m].

        ds_m: sampling step of the dense arrays. smooth_m: length of the moving-average
        window applied to the curvature (0: none); an arc's constant curvature is unchanged by it.
        """
        pts = np.asarray(xy, dtype=float)
        if pts.ndim != 2 or pts.shape[1] != 2 or pts.shape[0] < 2:
            raise ConfigError(f"Reference.xy: expected an (n, 2) array of points with n >= 2, got {pts.shape}")
        if not np.all(np.isfinite(pts)):
            raise ConfigError("Reference.xy: points must be finite")
        n_in = pts.shape[0]
        lw = _per_point(left_width, n_in, "left_width")
        rw = _per_point(right_width, n_in, "right_width")
        mu = _per_point(friction, n_in, "friction")
        if np.any(lw + rw <= 0):
            raise ConfigError("Reference.left_width/right_width: the road must have positive width")
        # drop repeated points (SUMO joins lanes end-to-start)
        seg = np.hypot(*np.diff(pts, axis=0).T)
        keep = np.concatenate([[True], seg > 1e-6])
        pts, lw, rw, mu = pts[keep], lw[keep], rw[keep], mu[keep]
        if pts.shape[0] < 2:
            raise ConfigError("Reference.xy: all points coincide")
        t = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
        length = float(t[-1])
        n = max(int(math.ceil(length / ds_m)), 1) + 1
        tt = np.linspace(0.0, length, n)
        if pts.shape[0] == 2:
            xs = np.interp(tt, t, pts[:, 0])
            ys = np.interp(tt, t, pts[:, 1])
            dx = np.full(n, (pts[1, 0] - pts[0, 0]) / length)
            dy = np.full(n, (pts[1, 1] - pts[0, 1]) / length)
            ddx = ddy = np.zeros(n)
        else:
            (xs, ys), (dx, dy), (ddx, ddy) = _natural_cubic(t, pts, tt)
        speed = np.hypot(dx, dy)
        psi = np.unwrap(np.arctan2(dy, dx))
        kappa = (dx * ddy - dy * ddx) / np.maximum(speed, 1e-9) ** 3
        # arc length of the spline itself (chord length parametrisation is within ~1e-5 of it)
        s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(xs), np.diff(ys)))])
        if smooth_m > 0 and n > 3:
            w = max(int(round(smooth_m / ds_m)), 1) | 1  # odd window
            if w > 1:
                pad = w // 2
                kp = np.pad(kappa, pad, mode="edge")
                kappa = np.convolve(kp, np.ones(w) / w, mode="valid")
        return cls(s, xs, ys, psi, kappa, np.interp(tt, t, lw), np.interp(tt, t, rw), np.interp(tt, t, mu))

    @classmethod
    def from_curvature(
        cls,
        segments: Iterable[tuple[float, float, float]],
        *,
        x0: float = 0.0,
        y0: float = 0.0,
        psi0: float = 0.0,
        left_width: float = 2.5,
        right_width: float = 2.5,
        friction: float = 1.0,
        ds_m: float = 0.5,
    ) -> Reference:
        """Analytic reference from (length_m, kappa_start, kappa_end) segments: curvature linear in s
        within each segment (straight: 0, 0; arc: k, k; clothoid: k0, k1). Integrated with the
        trapezoidal rule on ds_m (paper eqs. Clothoid_heading, Clothoid_X, Clothoid_Y)."""
        kap: list[float] = []
        ss: list[float] = []
        s_start = 0.0
        for length, k0, k1 in segments:
            if not length > 0:
                raise ConfigError(f"Reference segment length: {length} m must be > 0")
            m = max(int(math.ceil(length / ds_m)), 1)
            ks = np.linspace(k0, k1, m + 1)
            sk = s_start + np.linspace(0.0, length, m + 1)
            kap.extend(ks if not kap else ks[1:])  # the joint takes the next segment's start value
            ss.extend(sk if not ss else sk[1:])
            s_start += length
        kappa = np.asarray(kap)
        s = np.asarray(ss)
        h = np.diff(s)
        psi = psi0 + np.concatenate([[0.0], np.cumsum(0.5 * (kappa[1:] + kappa[:-1]) * h)])
        c, sn = np.cos(psi), np.sin(psi)
        x = x0 + np.concatenate([[0.0], np.cumsum(0.5 * (c[1:] + c[:-1]) * h)])
        y = y0 + np.concatenate([[0.0], np.cumsum(0.5 * (sn[1:] + sn[:-1]) * h)])
        n = s.size
        return cls(
            s,
            x,
            y,
            psi,
            kappa,
            np.full(n, float(left_width)),
            np.full(n, float(right_width)),
            np.full(n, float(friction)),
        )

    # ------------------------------------------------------------------ lookups
    @property
    def length(self) -> float:
        return float(self.s[-1])

    _COLUMNS = ("x", "y", "psi", "kappa", "left_width", "right_width", "friction", "speed_cap")

    def sample(self, s: npt.ArrayLike) -> dict[str, Any]:
        """x, y, psi, kappa, left_width, right_width, friction, speed_cap at arc lengths s (clamped to the line),
        linear between the grid points; one gather for all columns."""
        scalar = np.ndim(s) == 0
        rows, sc = self.sample_rows(np.atleast_1d(np.asarray(s, dtype=float)))
        if scalar:
            out = {"s": sc[0]}
            out.update({name: rows[0, k] for k, name in enumerate(self._COLUMNS)})
            return out
        out = {"s": sc}
        out.update({name: rows[:, k] for k, name in enumerate(self._COLUMNS)})
        return out

    def sample_rows(self, sa: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """`sample` without the dict: (rows (n, 8) in the column order of `_COLUMNS`, clamped s (n,)) at
        the arc lengths of the 1-D float array sa. The planner's hot path: one call for many points."""
        u = np.minimum(np.maximum((sa - self._s0) / self.ds, 0.0), self._n - 1.0)  # = np.clip, cheaper
        i = np.minimum(u.astype(np.int64), self._n - 2)
        f = (u - i)[:, None]
        rows = self._table[i] * (1.0 - f) + self._table[i + 1] * f
        return rows, self._s0 + u * self.ds

    def _pose(self, s: float) -> tuple[float, float, float]:
        """(x, y, psi) at s, scalar and fast (plain floats)."""
        u = (s - self._s0) / self.ds
        if u <= 0.0:
            i, f = 0, 0.0
        elif u >= self._n - 1:
            i, f = self._n - 2, 1.0
        else:
            i = int(u)
            f = u - i
        xl, yl, pl = self._xl, self._yl, self._pl
        return (xl[i] + (xl[i + 1] - xl[i]) * f, yl[i] + (yl[i + 1] - yl[i]) * f, pl[i] + (pl[i + 1] - pl[i]) * f)

    def sample_horizon(self, s0: float, speeds_mps: npt.ArrayLike, ts_s: float) -> dict[str, Any]:
        """Reference at the N+1 predicted arc lengths s_k = s0 + ts * sum_{j<k} v_j (speeds: N values)."""
        return self.sample(self.horizon_arcs(s0, speeds_mps, ts_s))

    @staticmethod
    def horizon_arcs(s0: float, speeds_mps: npt.ArrayLike, ts_s: float) -> np.ndarray:
        """The N+1 arc lengths of `sample_horizon` (the first one is s0 itself)."""
        v = np.maximum(np.asarray(speeds_mps, dtype=float), 0.0)
        return s0 + np.concatenate([[0.0], np.cumsum(v) * ts_s])

    def project(
        self, x: float, y: float, psi: float = 0.0, s_hint: float | None = None, window_m: float = 60.0
    ) -> Projection:
        """Closest point of the reference to (x, y): s, e_y (left positive), e_psi.

        With s_hint: first a few Newton steps along the tangent from the hint (a few microseconds);
        if they do not converge inside the line, a window of +/- window_m around the hint is
        searched, and the whole line if the hit lies on the window's border."""
        if s_hint is not None and math.isfinite(s_hint) and math.isfinite(x) and math.isfinite(y):
            s_lo, s_hi = self._s0, float(self.s[-1])
            pose = self._pose
            s = min(max(s_hint, s_lo), s_hi)
            converged = False
            for _ in range(6):
                xr, yr, pr = pose(s)
                step = math.cos(pr) * (x - xr) + math.sin(pr) * (y - yr)
                s_new = min(max(s + step, s_lo), s_hi)
                if abs(s_new - s) < 1e-6:
                    s = s_new
                    converged = True
                    break
                s = s_new
            if converged and s_lo < s < s_hi and abs(s - s_hint) < window_m:
                xr, yr, pr = pose(s)
                e_y = -math.sin(pr) * (x - xr) + math.cos(pr) * (y - yr)
                return Projection(s, e_y, float(wrap_angle(psi - pr)))
        if s_hint is not None and math.isfinite(s_hint):
            i0 = max(int((s_hint - self.s[0] - window_m) / self.ds), 0)
            i1 = min(int((s_hint - self.s[0] + window_m) / self.ds) + 2, self.s.size)
        else:
            i0, i1 = 0, self.s.size
        proj = self._project_range(x, y, i0, i1)
        if proj is None or (proj[2] == 0 and i0 > 0) or (proj[2] == i1 - i0 - 2 and i1 < self.s.size):
            proj = self._project_range(x, y, 0, self.s.size)  # the hit is on the window's border
        s, e_y, _ = cast("tuple[float, float, int]", proj)  # the whole line has >= 2 points
        psi_ref = float(np.interp(s, self.s, self.psi))
        return Projection(s=s, e_y=e_y, e_psi=float(wrap_angle(psi - psi_ref)))

    def _project_range(self, x: float, y: float, i0: int, i1: int) -> tuple[float, float, int] | None:
        xy = self._xy[i0:i1]
        if xy.shape[0] < 2:
            return None
        a = xy[:-1]
        d = xy[1:] - a
        rel = np.array([x, y]) - a
        seg2 = np.einsum("ij,ij->i", d, d)
        tpar = np.clip(np.einsum("ij,ij->i", rel, d) / np.maximum(seg2, 1e-12), 0.0, 1.0)
        foot = a + tpar[:, None] * d
        dist2 = np.einsum("ij,ij->i", np.array([x, y]) - foot, np.array([x, y]) - foot)
        k = int(np.argmin(dist2))
        s = float(self.s[i0 + k] + tpar[k] * math.sqrt(seg2[k]))
        cross = d[k, 0] * rel[k, 1] - d[k, 1] * rel[k, 0]
        e_y = math.copysign(math.sqrt(dist2[k]), cross) if dist2[k] > 0 else 0.0
        return s, e_y, k

    def to_xy(self, s: float, e_y: float) -> tuple[float, float]:
        """Point at arc length s offset e_y to the left."""
        d = self.sample(s)
        return (float(d["x"] - e_y * math.sin(d["psi"])), float(d["y"] + e_y * math.cos(d["psi"])))

    def edges(self, s: npt.ArrayLike | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Left and right road edges as (n, 2) polylines (at the dense samples, or at s)."""
        if s is None:
            x, y, psi, lw, rw = self.x, self.y, self.psi, self.left_width, self.right_width
        else:
            d = self.sample(s)
            x, y, psi, lw, rw = d["x"], d["y"], d["psi"], d["left_width"], d["right_width"]
        nx, ny = -np.sin(psi), np.cos(psi)
        return (np.column_stack([x + lw * nx, y + lw * ny]), np.column_stack([x - rw * nx, y - rw * ny]))
