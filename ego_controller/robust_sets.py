"""Sets of the tube-based robust MPC (paper section "Trajectory Planning: Robust MPC", labels
RMPC-model .. const:Robsut; Mayne, Seron & Rakovic 2005, "Robust model predictive control of
constrained linear systems with bounded disturbances", Automatica 41; Rakovic, Kerrigan, Kouramas &
Mayne 2005, "Invariant approximations of the minimal robust positively invariant set", IEEE TAC 50).

Everything here is offline: `tube_sets(TubeKey)` computes one parameter set's data once and caches
it (functools.lru_cache on the frozen key); the planner only looks the result up.

1. LPV model (labels RMPC-model, RMPC-dmodel, Pset): the kinematic model's ZOH pair
   (A_d(v), B_d(v)) (`models.lti_discrete`) at J speeds v_j equally spaced over v_c (1 +/- spread);
   the nominal pair is their average (label RMPC-model_nom): A_bar = sum A_j / J, B_bar = sum B_j / J.
2. Disturbance set (labels uncertain-system, w): w = (A_d(v) - A_bar) xi + (B_d(v) - B_bar) u over
   (xi, u) in X x U and v in the range. w is bilinear in the model and in (xi, u), so its convex
   hull is the hull of the images of the vertices of X x U under the J vertex models (vertex
   enumeration: 2^6 box vertices x J). B_d(v) has a v^2 term (entry (y, delta): lr/L ts v +
   ts^2/(2L) v^2), which is not linear between the vertices: the chord error between neighbouring
   vertices is at most ts^2 h^2 / (8 L) per rad of steering (h their spacing) and is added to W
   along y. Only the (y, psi) rows of A_d(v), B_d(v) depend on v, so W lies in the (y, psi) plane.
   W is kept as its vertices (exact support function h_W(a) = max_i a.w_i) and reported as its
   bounding box.
3. Ancillary gain K: the LQR of (A_bar, B_bar) (DARE), u = u_bar + K (xi - xi_bar) (label
   RMPC-controlaction); A_K = A_bar + B_bar K must be Schur (checked). The lateral weights are scaled
   with the band speed (q_y ~ 1/v^2, r_delta ~ v^2), which keeps the lateral poles per step equal in
   every band.
4. mRPI approximation Z (Rakovic et al. 2005, Algorithm 1): the smallest s and alpha = max_i
   h_W((A_K^s)^T f_i) / g_i (W = {w : f_i.w <= g_i}) with alpha <= eps / (eps + M(s)),
   M(s) = max_j max(sum_{i<s} h_W(+-(A_K^i)^T e_j)); then Z = (1 - alpha)^-1 (+)_{i<s} A_K^i W is
   robustly positively invariant (A_K Z (+) W inside Z) and inside F_inf (+) B_inf(eps).
   W is lower-dimensional here, so alpha is computed in the span of W, which A_K leaves invariant
   (checked). h_Z(a) = (1 - alpha)^-1 sum_{i<s} h_W((A_K^i)^T a); Z is also formed explicitly
   (its vertices, in the span of W) for membership tests and plots.
5. Tightening (label const:Robsut) through support functions: X_bar = X (-) Z and U_bar = U (-) K Z;
   for boxes, X_bar_hi,i = X_hi,i - h_Z(e_i), X_bar_lo,i = X_lo,i + h_Z(-e_i), U_bar likewise with
   h_Z(+-K^T e_j). Any half-plane a.xi <= b is tightened to a.xi_bar <= b - h_Z(a). Empty
   tightened sets raise InfeasibleError naming the bound, the values and what to change.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, cast

import numpy as np
import numpy.typing as npt

from .errors import InfeasibleError
from .models import lti_discrete
from .params import MPCParams, VehicleParams
from .planner_params import RobustParams

STATE_NAMES = ("x", "y", "v_x", "psi")
STATE_UNITS = ("m", "m", "m/s", "rad")
INPUT_NAMES = ("delta", "a_x")
INPUT_UNITS = ("rad", "m/s^2")


# ------------------------------------------------------------------------------ geometry helpers
def box_vertices(lo: npt.ArrayLike, hi: npt.ArrayLike) -> np.ndarray:
    """(2^n, n) vertices of the box [lo, hi]."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    n = lo.size
    idx = (np.arange(2**n)[:, None] >> np.arange(n)[None, :]) & 1
    return np.where(idx == 1, hi, lo)


def support(vertices: np.ndarray, directions: npt.ArrayLike) -> np.ndarray:
    """Support function h_P(a) = max_i a.v_i of the polytope co{v_i}, for (..., n) directions."""
    d = np.asarray(directions, float)
    return np.max(d @ vertices.T, axis=-1)


def hull_vertices(points: np.ndarray, tol: float = 1e-12) -> np.ndarray:
    """Extreme points of a point cloud that spans its own space (1-D: the two ends)."""
    pts = np.asarray(points, float)
    if pts.shape[1] == 1:
        return np.array([[pts.min()], [pts.max()]])
    if np.ptp(pts, axis=0).max() <= tol:
        return pts[:1]
    from scipy.spatial import ConvexHull  # here, not at the top: an import that only the tube sets need

    hull = ConvexHull(pts)
    return pts[hull.vertices] if pts.shape[1] == 2 else pts[np.unique(hull.simplices)]


def h_rep(vertices: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(F, g) with P = {x : F x <= g} for a full-dimensional polytope given by its vertices."""
    if vertices.shape[1] == 1:
        return np.array([[1.0], [-1.0]]), np.array([vertices.max(), -vertices.min()])
    from scipy.spatial import ConvexHull

    hull = ConvexHull(vertices)
    eq = hull.equations  # normal . x + offset <= 0, unit normals
    F, g = eq[:, :-1], -eq[:, -1]
    # qhull reports one facet per simplex: merge duplicates (2-D: none; 3-D: coplanar triangles)
    key = np.round(np.hstack([F, g[:, None]]), 12)
    _, first = np.unique(key, axis=0, return_index=True)
    return F[np.sort(first)], g[np.sort(first)]


def minkowski_sum_2d(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Vertices of co(a) (+) co(b) (any dimension: the hull of the pairwise sums)."""
    pts = (a[:, None, :] + b[None, :, :]).reshape(-1, a.shape[1])
    return hull_vertices(pts)


def unit_directions(n: int, count: int, seed: int = 0) -> np.ndarray:
    """`count` directions in R^n: the +-axes, then random unit vectors (deterministic seed)."""
    eye = np.eye(n)
    base = np.vstack([eye, -eye])
    rng = np.random.default_rng(seed)
    extra = rng.normal(size=(max(count - base.shape[0], 0), n))
    extra /= np.linalg.norm(extra, axis=1, keepdims=True)
    return np.vstack([base, extra])[:count] if count >= base.shape[0] else base


# ------------------------------------------------------------------------------ 1. LPV model
def lpv_models(
    v_c_mps: float, ts_s: float, vehicle: VehicleParams, spread: float, n_vertices: int
) -> tuple[np.ndarray, list[tuple[np.ndarray, np.ndarray]], np.ndarray, np.ndarray]:
    """(speeds (J,), [(A_j, B_j)], A_bar, B_bar): paper labels RMPC-dmodel, Pset, RMPC-model_nom."""
    speeds = v_c_mps * np.linspace(1.0 - spread, 1.0 + spread, n_vertices)
    models = [lti_discrete(float(v), ts_s, vehicle) for v in speeds]
    A_bar = cast(np.ndarray, sum(m[0] for m in models)) / n_vertices  # sum of arrays (start 0: an array)
    B_bar = cast(np.ndarray, sum(m[1] for m in models)) / n_vertices
    return speeds, models, A_bar, B_bar


# ------------------------------------------------------------------------------ 2. disturbance set
def disturbance_vertices(
    models: Sequence[tuple[np.ndarray, np.ndarray]],
    A_bar: np.ndarray,
    B_bar: np.ndarray,
    x_lo: np.ndarray,
    x_hi: np.ndarray,
    u_lo: np.ndarray,
    u_hi: np.ndarray,
    chord_y_m: float = 0.0,
) -> np.ndarray:
    """Vertices of W (labels w, W): the images (A_j - A_bar) xi + (B_j - B_bar) u of the vertices of
    X x U under every vertex model, plus +-chord_y_m along y (the v^2 term between the vertices).
    Returned in R^n (n = 4); W's extreme points only."""
    nx = A_bar.shape[0]
    V = box_vertices(np.concatenate([x_lo, u_lo]), np.concatenate([x_hi, u_hi]))
    pts = [V[:, :nx] @ (A - A_bar).T + V[:, nx:] @ (B - B_bar).T for A, B in models]
    P = np.vstack(pts)
    if chord_y_m > 0:
        e = np.zeros(nx)
        e[1] = chord_y_m
        P = np.vstack([P + e, P - e])
    basis = span_basis(P)
    if basis.shape[1] == 0:
        return np.zeros((1, nx))
    return hull_vertices(P @ basis) @ basis.T


def span_basis(points: np.ndarray, tol: float = 1e-12) -> np.ndarray:
    """Orthonormal basis (n, r) of the linear span of the points."""
    if not np.any(points):
        return np.zeros((points.shape[1], 0))
    _, sv, vt = np.linalg.svd(points, full_matrices=False)
    r = int(np.sum(sv > tol * max(sv[0], 1.0)))
    return vt[:r].T


# ------------------------------------------------------------------------------ 3. ancillary gain
def lqr_gain(A: np.ndarray, B: np.ndarray, Q: np.ndarray, R: np.ndarray) -> np.ndarray:
    """K of u = K x minimising sum x'Qx + u'Ru on x+ = A x + B u (DARE). A + B K is Schur (checked)."""
    from scipy.linalg import solve_discrete_are  # here: scipy.linalg loads only when the tube sets are built

    P = solve_discrete_are(A, B, Q, R)
    K = -np.linalg.solve(R + B.T @ P @ B, B.T @ P @ A)
    rho = float(max(abs(np.linalg.eigvals(A + B @ K))))
    if not rho < 1.0:
        raise InfeasibleError(
            f"robust sets: the ancillary LQR gain does not stabilise (A_bar, B_bar): "
            f"spectral radius of A_K = {rho:.4f} >= 1"
        )
    return K


# ------------------------------------------------------------------------------ 4. mRPI approximation
@dataclass(frozen=True)
class MRPI:
    """Outer epsilon-approximation Z = (1 - alpha)^-1 (+)_{i<s} A_K^i W (Rakovic et al. 2005)."""

    alpha: float
    s: int
    epsilon: float  # the requested accuracy [infinity norm, state units]
    m_s: float  # M(s) of Rakovic 2005 (eq. 14): the box bound of F_s
    basis: np.ndarray  # (n, r) orthonormal basis of span(W), A_K-invariant
    A_K: np.ndarray
    W: np.ndarray  # (m, n) vertices of W
    powers: np.ndarray  # (s, n, n): A_K^i, i < s
    vertices: np.ndarray  # (p, n) vertices of Z (computed in span(W))
    F: np.ndarray = field(repr=False)  # (q, r) H-representation of Z in span(W) coordinates
    g: np.ndarray = field(repr=False)

    def support(self, directions: npt.ArrayLike) -> np.ndarray:
        """h_Z(a) for (..., n) directions, from the sum formula (exact for the Minkowski sum)."""
        d = np.asarray(directions, float)
        # h_{A^i W}(a) = h_W((A^i)^T a)
        tot = np.zeros(d.shape[:-1])
        for Ai in self.powers:
            tot = tot + support(self.W, d @ Ai)
        return tot / (1.0 - self.alpha)

    def support_fast(self, directions: npt.ArrayLike) -> np.ndarray:
        """h_Z(a) from Z's vertices (same values as `support`, cheaper: one max over the vertices)."""
        return support(self.vertices, directions)

    def onto(self, e: npt.ArrayLike) -> np.ndarray:
        """e scaled onto Z: e / max(1, gauge_Z(e)) (the gauge max_i f_i.e / g_i of Z's H-representation in
        span(W); the component of e outside span(W) is dropped: Z is {0} there)."""
        e = np.asarray(e, float)
        if self.basis.shape[1] == 0:
            return np.zeros_like(e)
        er = self.basis.T @ e
        gauge = float(np.max(self.F @ er / self.g))
        return self.basis @ (er / max(gauge, 1.0))

    def contains(self, e: npt.ArrayLike, tol: float = 1e-9) -> bool:
        """e in Z (e: (n,)); tol is absolute, in state units."""
        e = np.asarray(e, float)
        er = self.basis.T @ e
        if np.max(np.abs(e - self.basis @ er), initial=0.0) > tol:
            return False
        return bool(np.all(self.F @ er <= self.g + tol))


def mrpi_outer(A_K: np.ndarray, W: np.ndarray, epsilon: float, max_terms: int = 200) -> MRPI:
    """Rakovic et al. 2005, Algorithm 1, with W given by its vertices (containing the origin in its
    relative interior) and possibly lower-dimensional: alpha is computed in span(W)."""
    n = A_K.shape[0]
    basis = span_basis(W)
    r = basis.shape[1]
    if r == 0:  # no disturbance: Z = {0}
        zero = np.zeros((1, n))
        return MRPI(0.0, 1, epsilon, 0.0, basis, A_K, zero, np.eye(n)[None], zero, np.zeros((0, 0)), np.zeros(0))
    resid = A_K @ basis - basis @ (basis.T @ A_K @ basis)
    if np.max(np.abs(resid)) > 1e-9:
        raise InfeasibleError(
            "robust sets: span(W) is not invariant under A_K (the alpha test of Rakovic 2005 "
            "needs W full-dimensional in an A_K-invariant subspace)"
        )
    Ar = basis.T @ A_K @ basis
    Wr = W @ basis
    F, g = h_rep(hull_vertices(Wr))
    if np.min(g) <= 1e-12:
        raise InfeasibleError("robust sets: W does not contain the origin in its (relative) interior")
    eye = np.eye(n)
    dirs = np.vstack([eye, -eye])
    Ms_acc = np.zeros(2 * n)
    powers = [np.eye(n)]
    Ars = np.eye(r)
    s = 0
    while s < max_terms:
        s += 1
        Ms_acc = Ms_acc + support(W, dirs @ powers[-1])  # sum_{i<s} h_W(+-(A^i)^T e_j)
        Ars = Ar @ Ars  # A_r^s
        alpha = float(np.max(support(Wr, F @ Ars) / g))  # h_W((A^s)^T f_i) / g_i
        m_s = float(np.max(Ms_acc))
        if alpha <= epsilon / (epsilon + m_s):
            break
        powers.append(A_K @ powers[-1])
    if not alpha <= epsilon / (epsilon + m_s):
        raise InfeasibleError(
            f"robust sets: the mRPI approximation did not reach epsilon = {epsilon} within "
            f"{max_terms} terms (alpha = {alpha:.3g}); A_K contracts too slowly"
        )
    powers_arr = np.stack(powers[:s])
    # Z's vertices in span(W): successive Minkowski sums of the A_r^i W_r, scaled by 1/(1 - alpha)
    Zr = np.zeros((1, r))
    Ai = np.eye(r)
    for _ in range(s):
        Zr = minkowski_sum_2d(Zr, Wr @ Ai.T)
        Ai = Ar @ Ai
    Zr = Zr / (1.0 - alpha)
    Fz, gz = h_rep(Zr)
    return MRPI(alpha, s, epsilon, m_s, basis, A_K, W, powers_arr, Zr @ basis.T, Fz, gz)


# ------------------------------------------------------------------------------ 5. the cached tube data
@dataclass(frozen=True)
class TubeKey:
    """One parameter set of the tube computation (frozen and hashable: the cache key)."""

    v_c_mps: float
    vehicle: VehicleParams = VehicleParams()
    mpc: MPCParams = MPCParams()
    robust: RobustParams = RobustParams()


@dataclass(frozen=True, eq=False)
class TubeSets:
    """The offline data of one speed band (all arrays in the QP's state order [x, y, v_x, psi] and
    input order [delta, a_x])."""

    key: TubeKey
    speeds: np.ndarray  # (J,) LPV vertex speeds [m/s]
    A_bar: np.ndarray
    B_bar: np.ndarray
    K: np.ndarray  # (2, 4) ancillary gain, u = u_bar + K (xi - xi_bar)
    A_K: np.ndarray
    rho: float  # spectral radius of A_K
    x_lo: np.ndarray  # X (box)
    x_hi: np.ndarray
    u_lo: np.ndarray  # U (box)
    u_hi: np.ndarray
    W: np.ndarray  # (m, 4) vertices of W
    chord_y_m: float
    Z: MRPI
    z_hi: np.ndarray  # (4,) h_Z(e_i)
    z_lo: np.ndarray  # (4,) -h_Z(-e_i)
    kz_hi: np.ndarray  # (2,) h_Z(K^T e_j): U (-) K Z shrinks u_hi by this
    kz_lo: np.ndarray  # (2,) -h_Z(-K^T e_j)
    xbar_lo: np.ndarray  # X_bar = X (-) Z
    xbar_hi: np.ndarray
    ubar_lo: np.ndarray  # U_bar = U (-) K Z
    ubar_hi: np.ndarray

    @property
    def w_lo(self) -> np.ndarray:
        return -support(self.W, -np.eye(4))

    @property
    def w_hi(self) -> np.ndarray:
        return support(self.W, np.eye(4))

    def tighten(self, directions: npt.ArrayLike) -> np.ndarray:
        """h_Z(a) for half-planes a.xi <= b (directions (..., 4)): the tightened bound is b - h_Z(a)."""
        return self.Z.support_fast(directions)

    @functools.cached_property
    def xy_vertices(self) -> np.ndarray:
        """Vertices of Z's projection on the (x, y) plane (here the segment 0 x [-z_y, z_y]): the support
        of Z in a position-only direction (a_x, a_y, 0, 0) is the support of this projection."""
        pts = self.Z.vertices[:, :2]
        if np.ptp(pts[:, 0]) <= 1e-12 or np.ptp(pts[:, 1]) <= 1e-12:
            i, j = np.argmin(pts @ [1.0, 1.0]), np.argmax(pts @ [1.0, 1.0])
            k, m = np.argmin(pts[:, 1]), np.argmax(pts[:, 1])
            return pts[np.unique([i, j, k, m])]
        return hull_vertices(pts)

    def tighten_xy(self, ax: np.ndarray, ay: np.ndarray) -> np.ndarray:
        """h_Z((a_x, a_y, 0, 0)) for arrays of position-only directions (road and collision rows)."""
        v = self.xy_vertices
        return np.max(np.multiply.outer(ax, v[:, 0]) + np.multiply.outer(ay, v[:, 1]), axis=-1)

    def summary(self) -> dict[str, Any]:
        """JSON-able figures of the sets (`ecas sets`)."""

        def lst(a: npt.ArrayLike) -> list[float]:
            return [float(x) for x in np.asarray(a).ravel()]

        return {
            "v_c_mps": self.key.v_c_mps,
            "lpv_speeds_mps": lst(self.speeds),
            "J": int(self.speeds.size),
            "A_bar": np.asarray(self.A_bar).tolist(),
            "B_bar": np.asarray(self.B_bar).tolist(),
            "K": np.asarray(self.K).tolist(),
            "rho_A_K": self.rho,
            "alpha": self.Z.alpha,
            "s": self.Z.s,
            "epsilon": self.Z.epsilon,
            "M_s": self.Z.m_s,
            "states": list(STATE_NAMES),
            "state_units": list(STATE_UNITS),
            "inputs": list(INPUT_NAMES),
            "input_units": list(INPUT_UNITS),
            "X": {"lo": lst(self.x_lo), "hi": lst(self.x_hi)},
            "U": {"lo": lst(self.u_lo), "hi": lst(self.u_hi)},
            "W_box": {"lo": lst(self.w_lo), "hi": lst(self.w_hi)},
            "W_vertices": np.asarray(self.W).tolist(),
            "W_chord_margin_y_m": self.chord_y_m,
            "Z_support": {"+e_i": lst(self.z_hi), "-e_i": lst(-self.z_lo)},
            "KZ_support": {"+e_j": lst(self.kz_hi), "-e_j": lst(-self.kz_lo)},
            "Z_vertices": np.asarray(self.Z.vertices).tolist(),
            "X_bar": {"lo": lst(self.xbar_lo), "hi": lst(self.xbar_hi)},
            "U_bar": {"lo": lst(self.ubar_lo), "hi": lst(self.ubar_hi)},
        }


def steer_bound(v_c_mps: float, mpc: MPCParams, robust: RobustParams, vehicle: VehicleParams) -> float:
    """|delta| bound of U at band centre v_c: the steering that gives max_lat_accel at v_c (steady
    state v^2 delta / L), capped at RobustParams.max_steer_rad and the planner's max_steer_rad."""
    cap = min(mpc.max_steer_rad, robust.max_steer_rad)
    return min(cap, robust.max_lat_accel_mps2 * vehicle.wheelbase_m / (v_c_mps * v_c_mps))


def state_box(v_c_mps: float, mpc: MPCParams, robust: RobustParams) -> tuple[np.ndarray, np.ndarray]:
    """X: x over the horizon's reach (informative: no row of W depends on x), |e_y| <= e_y_max, the
    band's speed range, |e_psi| <= e_psi_max (in the QP: the path's lateral and heading errors; at
    step 0 of the local frame, where the disturbance is realised, y = e_y and psi = e_psi)."""
    s = robust.speed_spread
    reach = v_c_mps * (1.0 + s) * mpc.horizon * mpc.ts_s
    return (
        np.array([-5.0, -robust.e_y_max_m, v_c_mps * (1.0 - s), -robust.e_psi_max_rad]),
        np.array([reach + 5.0, robust.e_y_max_m, v_c_mps * (1.0 + s), robust.e_psi_max_rad]),
    )


@functools.lru_cache(maxsize=256)
def tube_sets(key: TubeKey) -> TubeSets:
    """The tube data of one parameter set, computed once (cached). Raises InfeasibleError when the
    tightened sets are empty (docs/architecture.md: fail loudly)."""
    veh, mpc, rp, v_c = key.vehicle, key.mpc, key.robust, key.v_c_mps
    ts = mpc.ts_s
    speeds, models, A_bar, B_bar = lpv_models(v_c, ts, veh, rp.speed_spread, rp.n_vertices)
    x_lo, x_hi = state_box(v_c, mpc, rp)
    d_u = steer_bound(v_c, mpc, rp, veh)
    u_lo = np.array([-d_u, mpc.min_ax_mps2])
    u_hi = np.array([d_u, mpc.max_ax_mps2])
    h = float(speeds[1] - speeds[0]) if speeds.size > 1 else 0.0
    chord = ts * ts * h * h / (8.0 * veh.wheelbase_m) * d_u  # v^2 term of B_d(v) between vertices
    W = disturbance_vertices(models, A_bar, B_bar, x_lo, x_hi, u_lo, u_hi, chord)
    # speed-scaled lateral weights: (y / v, psi | v delta) is the same system at every speed (up to the
    # ts^2 term), so q_y ~ 1/v^2 and r_delta ~ v^2 keep the lateral closed-loop poles per step the same
    # in every band (the RobustParams weights are those of the band at v_nom)
    sc = v_c / rp.v_nom_mps
    Q = np.diag([rp.q_x, rp.q_y / sc, rp.q_v, rp.q_psi])
    R = np.diag([rp.r_delta * sc, rp.r_ax])
    K = lqr_gain(A_bar, B_bar, Q, R)
    A_K = A_bar + B_bar @ K
    Z = mrpi_outer(A_K, W, rp.epsilon_m, rp.max_terms)
    eye = np.eye(4)
    z_hi = Z.support(eye)
    z_lo = -Z.support(-eye)
    kz_hi = Z.support(K)  # rows of K: h_Z(K^T e_j)
    kz_lo = -Z.support(-K)
    xbar_lo, xbar_hi = x_lo - z_lo, x_hi - z_hi
    ubar_lo, ubar_hi = u_lo - kz_lo, u_hi - kz_hi
    problems = []
    for i, name in enumerate(STATE_NAMES):
        if not xbar_lo[i] < xbar_hi[i]:
            problems.append(
                f"X_bar {name}: [{x_lo[i]:.4g}, {x_hi[i]:.4g}] {STATE_UNITS[i]} minus Z "
                f"[{z_lo[i]:.4g}, {z_hi[i]:.4g}] is empty"
            )
    for j, name in enumerate(INPUT_NAMES):
        if not ubar_lo[j] < ubar_hi[j]:
            problems.append(
                f"U_bar {name}: [{u_lo[j]:.4g}, {u_hi[j]:.4g}] {INPUT_UNITS[j]} minus K Z "
                f"[{kz_lo[j]:.4g}, {kz_hi[j]:.4g}] is empty"
            )
    if problems:
        raise InfeasibleError(
            f"robust sets at v_c = {v_c:.2f} m/s (LPV {speeds[0]:.2f} .. {speeds[-1]:.2f} m/s, |delta| <= "
            f"{d_u:.4f} rad, |e_psi| <= {rp.e_psi_max_rad} rad): "
            + "; ".join(problems)
            + " (the disturbance set grows with RobustParams.speed_spread, e_psi_max_rad and the steering bound "
            "max_lat_accel_mps2: reduce them, or raise r_delta for a smaller K)"
        )
    rho = float(max(abs(np.linalg.eigvals(A_K))))
    return TubeSets(
        key,
        speeds,
        A_bar,
        B_bar,
        K,
        A_K,
        rho,
        x_lo,
        x_hi,
        u_lo,
        u_hi,
        W,
        chord,
        Z,
        z_hi,
        z_lo,
        kz_hi,
        kz_lo,
        xbar_lo,
        xbar_hi,
        ubar_lo,
        ubar_hi,
    )


def band_centres(robust: RobustParams) -> np.ndarray:
    """Band centres v_nom * ratio^j inside [v_band_min, v_band_max] (ascending). A speed below the
    lowest or above the highest band's LPV range uses that band (no guarantee there: the planner
    resets its tube when the error leaves Z)."""
    r = math.log(robust.band_ratio)
    j_lo = math.floor(math.log(robust.v_band_min_mps / robust.v_nom_mps) / r)
    j_hi = math.ceil(math.log(robust.v_band_max_mps / robust.v_nom_mps) / r)
    c = robust.v_nom_mps * robust.band_ratio ** np.arange(j_lo, j_hi + 1)
    keep = (c >= robust.v_band_min_mps * (1 - 1e-9)) & (c <= robust.v_band_max_mps * (1 + 1e-9))
    return c[keep]
