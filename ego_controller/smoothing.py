"""Smooth centre lines from network polylines: the least-curvature path inside a narrow tube.

SUMO lane shapes are polylines. Where they come from OpenStreetMap or from netconvert's junction
geometry they bend a few degrees at vertices tens of metres apart, or kink at a 0.2 m segment; a
line through the vertices turns every bend into a curvature spike (R ~ 30 m on a motorway).

`fit_centre_line` resamples the polyline every h metres and moves each sample along the polyline's
normal by an offset d_i, |d_i| <= tol, chosen to minimise the curvature energy

    J(d) = h sum_i kappa_i^2 + w h sum_i ((kappa_{i+1} - kappa_i) / h)^2,
    kappa_i = kappa_raw_i + (d_{i-1} - 2 d_i + d_{i+1}) / h^2                       (1)

(kappa_raw: the polyline's turning per sample; (1) is the curvature of the offset path to first order
in d, valid for d << 1 / kappa). The first term spreads each bend over the tube, the second keeps the
curvature continuous (its rate is bounded). This is the discrete "minimum-curvature path in a
corridor" of race-line planning (Braghin et al. 2008, "Race driving car and the optimal path"), with a
corridor of a few centimetres. The box |d| <= tol is met by iteratively reweighted least squares: a
quadratic penalty lambda_i d_i^2 whose weight grows where the offset exceeds the tube
(Lawson's L-infinity IRLS), each iteration one banded solve (O(n)).

A polyline that really is a curve (vertices on an arc) comes back as that arc; an isolated vertex bend
of angle theta within tol gives a peak curvature of about theta^2 / (8 tol) / theta (a fillet).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import ConfigError

DEFAULT_TOL_M = 0.05  # m, largest distance of the fitted line from the polyline (the tube's half width)
DEFAULT_STEP_M = 1.0  # m, sampling step of the fit (the grid of Reference)
DEFAULT_RATE_WEIGHT_M2 = 4.0  # m^2, weight w of the curvature-rate term in (1)
_IRLS_MAX_ITER = 30  # then the last per cent goes by the clip below (measured: the same peak curvature as 80)
_IRLS_SLACK = 1.02  # the tube counts as met within 2 % of tol
_LAMBDA0 = 1e-12  # initial penalty weight, relative to the largest diagonal of the curvature energy
_PIN = 1e6  # relative weight that pins the two end points on the polyline


@dataclass(frozen=True)
class FittedLine:
    """A smooth line through a polyline: per sample i at arc length s[i] [m] of the fitted line, the
    position (x, y) [m], heading psi [rad, unwrapped], curvature kappa [1/m], the parameter t[i] [m] of
    the input polyline (its own arc length) the sample belongs to, and the offset d[i] [m] from the
    polyline (left positive). max_offset_m = max |d|."""

    s: np.ndarray
    x: np.ndarray
    y: np.ndarray
    psi: np.ndarray
    kappa: np.ndarray
    t: np.ndarray
    d: np.ndarray
    max_offset_m: float


def _resample(pts: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    seg = np.hypot(*np.diff(pts, axis=0).T)
    t = np.concatenate(([0.0], np.cumsum(seg)))
    n = max(int(math.ceil(t[-1] / h)), 1) + 1
    tt = np.linspace(0.0, t[-1], n)
    return np.column_stack([np.interp(tt, t, pts[:, 0]), np.interp(tt, t, pts[:, 1])]), tt


def _energy_band(n: int, h: float, w: float) -> np.ndarray:
    """Upper banded form (4, n) of P = h (D2^T D2 + w B^T B), B = D1 D2 (the Hessian of J in d).

    D2 (n-2, n): rows [1, -2, 1] / h^2 at columns i, i+1, i+2; B (n-3, n): rows [-1, 3, -3, 1] / h^3."""
    ab = np.zeros((4, n))
    # each stencil row r with coefficients c at columns j..j+m adds c c^T to P[j:j+m+1, j:j+m+1]
    for coeffs, scale in (((1.0, -2.0, 1.0), h / h**4), ((-1.0, 3.0, -3.0, 1.0), w * h / h**6)):
        c = np.asarray(coeffs)
        m = c.size
        rows = n - m + 1
        for a in range(m):
            for b in range(a, m):
                off = b - a
                # P[j + a, j + b] for j = 0..rows-1, stored at ab[3 - off, j + b]
                ab[3 - off, b : b + rows] += scale * c[a] * c[b]
    return ab


def _energy_linear(kr: np.ndarray, n: int, h: float, w: float) -> np.ndarray:
    """q = h (D2^T kr + w B^T (D1 kr)): the linear term of J in d (kr: kappa_raw at the n-2 interior samples)."""
    q = np.zeros(n)
    c2 = np.array([1.0, -2.0, 1.0]) / h**2
    for a in range(3):
        q[a : a + n - 2] += h * c2[a] * kr
    dk = np.diff(kr) / h  # D1 kr, n-3 values
    c3 = np.array([-1.0, 3.0, -3.0, 1.0]) / h**3
    for a in range(4):
        q[a : a + n - 3] += w * h * c3[a] * dk
    return q


def fit_centre_line(
    xy: np.ndarray,
    tol_m: float | np.ndarray = DEFAULT_TOL_M,
    step_m: float = DEFAULT_STEP_M,
    rate_weight_m2: float = DEFAULT_RATE_WEIGHT_M2,
) -> FittedLine:
    """The least-curvature line within tol_m of the polyline xy (n, 2) [m] (module docstring). tol_m: one
    value, or one per input point (e.g. wider inside junctions, whose internal lanes SUMO draws as chords)."""
    pts = np.asarray(xy, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 2 or pts.shape[0] < 2 or not np.all(np.isfinite(pts)):
        raise ConfigError(f"fit_centre_line.xy: expected a finite (n, 2) polyline with n >= 2, got {pts.shape}")
    tol_pts = np.broadcast_to(np.asarray(tol_m, dtype=float), (pts.shape[0],))
    if not np.all(np.isfinite(tol_pts)) or np.any(tol_pts < 0.0):
        raise ConfigError(f"fit_centre_line.tol_m: expected finite values >= 0, got {tol_m!r}")
    for name, v in (("step_m", step_m), ("rate_weight_m2", rate_weight_m2)):
        if not (math.isfinite(v) and v >= 0.0) or (name == "step_m" and v <= 0.0):
            raise ConfigError(f"fit_centre_line.{name}: {v!r} must be a finite number >= 0 (step_m > 0)")
    keep = np.concatenate(([True], np.hypot(*np.diff(pts, axis=0).T) > 1e-9))
    pts, tol_pts = pts[keep], tol_pts[keep]
    if pts.shape[0] < 2:
        raise ConfigError("fit_centre_line.xy: all points coincide")
    q, t = _resample(pts, step_m)
    n = q.shape[0]
    t_pts = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))))
    tol = np.interp(t, t_pts, tol_pts)
    h = float(t[1] - t[0])
    dq = np.diff(q, axis=0)
    hd = np.unwrap(np.arctan2(dq[:, 1], dq[:, 0]))  # heading of each resampled segment
    hp = np.concatenate(([hd[0]], 0.5 * (hd[1:] + hd[:-1]), [hd[-1]]))  # at the samples
    nx, ny = -np.sin(hp), np.cos(hp)
    d = np.zeros(n)
    if n >= 5 and np.any(tol > 0.0):
        kr = np.diff(hd) / h
        ab0 = _energy_band(n, h, rate_weight_m2)
        lin = _energy_linear(kr, n, h, rate_weight_m2)
        scale = float(ab0[3].max())
        lam = np.full(n, _LAMBDA0 * scale)
        lam[0] = lam[-1] = _PIN * scale
        from scipy.linalg import solveh_banded  # here: scipy.linalg loads only when a path is smoothed

        for _ in range(_IRLS_MAX_ITER):
            ab = ab0.copy()
            ab[3] += lam
            d = solveh_banded(ab, -lin, check_finite=False)
            ratio = np.abs(d) / np.maximum(tol, 1e-9)
            if ratio.max() <= _IRLS_SLACK:
                break
            lam *= np.maximum(ratio, 1.0) ** 2
        # the last few per cent of a slow IRLS tail: onto the tube (a sub-centimetre correction where the
        # iterations stopped short; the heading and curvature below come from the final points)
        d = np.clip(d, -_IRLS_SLACK * tol, _IRLS_SLACK * tol)
    x, y = q[:, 0] + d * nx, q[:, 1] + d * ny
    s = np.concatenate(([0.0], np.cumsum(np.hypot(np.diff(x), np.diff(y)))))
    if n >= 3:
        psi = np.unwrap(np.arctan2(np.gradient(y, s), np.gradient(x, s)))
        kappa = np.gradient(psi, s)
    else:
        psi = np.full(n, hd[0])
        kappa = np.zeros(n)
    return FittedLine(s, x, y, psi, kappa, t, d, float(np.abs(d).max()))
