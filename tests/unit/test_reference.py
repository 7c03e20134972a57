"""Reference line (ego_controller/reference.py): spline fit of coarse polylines, projection,
horizon sampling, the analytic clothoid/arc builder, widths and edges, input validation."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ecas.ego_controller.angles import wrap_angle
from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.reference import Reference

R_ARC = 500.0  # m


def circle_points(radius_m: float, chord_m: float, length_m: float, sign: float = 1.0) -> np.ndarray:
    """Points on a circle through the origin, heading +x, every `chord_m` of arc (CCW for sign +1)."""
    n = int(round(length_m / chord_m))
    th = np.arange(n + 1) * chord_m / radius_m
    return np.column_stack([radius_m * np.sin(th), sign * radius_m * (1.0 - np.cos(th))])


# ---------------------------------------------------------------------------------- curvature of a fitted arc


@pytest.mark.parametrize("sign", [1.0, -1.0], ids=["left_turn", "right_turn"])
def test_kappa_of_arc_from_5m_chords(sign):
    """An R = 500 m arc given as points every 5 m over 1000 m: away from the ends the curvature
    is sign/500 within 2 %. 30 m are excluded at each end: the natural spline forces zero
    curvature at its end points and that error decays by a factor (2 - sqrt 3) ~ 0.27 per knot
    interval (5 m here), so it is far below 2 % after 30 m (6 knots). Sign: CCW positive."""
    ref = Reference.from_polyline(circle_points(R_ARC, 5.0, 1000.0, sign))
    inner = (ref.s > 30.0) & (ref.s < ref.length - 30.0)
    assert inner.sum() > 900
    np.testing.assert_allclose(ref.kappa[inner], sign / R_ARC, rtol=0.02)
    # the arc length of the fitted line is the arc's own length (chord sag 5^2/(8*500) = 6 mm per chord
    # changes the length by ~1e-5 relative only)
    assert ref.length == pytest.approx(1000.0, rel=1e-4)


def test_kappa_of_arc_from_coarse_20m_chords():
    """The same arc as points every 20 m (SUMO-like coarse shape): curvature within 2 % of
    1/500 away from the ends. The natural spline's end error decays by (2 - sqrt 3) per knot
    interval, so the zone to exclude scales with the chord: from 100 % at the end to below
    2 % takes ln(50)/ln(3.73) ~ 3 intervals (60 m here, more than the 30 m enough for 5 m
    chords), plus the 6 m curvature smoothing window. We exclude 4 chords (80 m)."""
    ref = Reference.from_polyline(circle_points(R_ARC, 20.0, 1000.0))
    edge = 4 * 20.0
    inner = (ref.s > edge) & (ref.s < ref.length - edge)
    assert inner.sum() > 800
    np.testing.assert_allclose(ref.kappa[inner], 1.0 / R_ARC, rtol=0.02)
    # the end zone really is an end effect: the curvature at the very end is far off (natural
    # spline: zero second derivative there), so the exclusion above is not hiding an interior error
    assert abs(ref.kappa[0]) < 0.5 / R_ARC


# ---------------------------------------------------------------------------------- projection

R_CIRC = 100.0  # m, the projection test's arc (CCW, centre (0, R))
ARC_CIRC = 250.0  # m, 2.5 rad: every point below is closest to a unique point of the arc
REF_CIRC = Reference.from_curvature([(ARC_CIRC, 1.0 / R_CIRC, 1.0 / R_CIRC)])  # ds 0.5 m


@settings(max_examples=150, deadline=None)
@given(
    s=st.floats(5.0, ARC_CIRC - 5.0), e_y=st.floats(-20.0, 20.0), dpsi=st.floats(-3.0, 3.0), turns=st.integers(-2, 2)
)
def test_project_points_at_known_offsets_on_a_circle(s, e_y, dpsi, turns):
    """A point at arc length s and lateral offset e_y (left positive: towards the centre of the CCW
    circle) with heading psi_ref(s) + dpsi (+ whole turns) projects back to (s, e_y, dpsi).

    Tolerances from the discretisation (ds = 0.5 m on R = 100 m):
    * e_y 1e-3 m: chord sag ds^2/(8R) = 3.1e-4 m plus the trapezoidal drift of the stored points
      from the exact circle, <= L ds^2 kappa^2 / 12 = 5.2e-4 m over L = 250 m;
    * s: a point off the polyline by e_y projects onto a chord at a foot shifted by up to
      |e_y|/R * ds/2 from its angular position (0.05 m at e_y = 20 m), plus 1e-3 m as above;
    * e_psi: the s error times kappa, plus 1e-9 rad; and it is wrapped into [-pi, pi).
    The windowed search from an s hint finds the same point."""
    phi = s / R_CIRC
    px = (R_CIRC - e_y) * math.sin(phi)
    py = R_CIRC - (R_CIRC - e_y) * math.cos(phi)
    psi = phi + dpsi + 2.0 * math.pi * turns
    s_tol = abs(e_y) / R_CIRC * 0.5 * REF_CIRC.ds + 1e-3
    for hint in (None, s + 7.0):
        pr = REF_CIRC.project(px, py, psi, s_hint=hint)
        assert pr.s == pytest.approx(s, abs=s_tol)
        assert pr.e_y == pytest.approx(e_y, abs=1e-3)
        assert pr.e_psi == pytest.approx(dpsi, abs=s_tol / R_CIRC + 1e-9)
        assert -math.pi <= pr.e_psi < math.pi


def test_project_sign_and_to_xy_round_trip():
    """e_y is positive to the left of the direction of travel on a straight line along +x, and
    to_xy(s, e_y) is the inverse of project. Tolerance 1e-9 m on the straight line (exact up to
    rounding); on the circle the tolerances of the circle test (s: |e_y|/R * ds/2 + 1e-3 m)."""
    ref = Reference.from_curvature([(100.0, 0.0, 0.0)])
    assert ref.project(30.0, 2.0).e_y == pytest.approx(2.0, abs=1e-9)
    assert ref.project(30.0, -3.0).e_y == pytest.approx(-3.0, abs=1e-9)
    assert ref.project(30.0, -3.0).s == pytest.approx(30.0, abs=1e-9)
    x, y = REF_CIRC.to_xy(120.0, 4.0)
    pr = REF_CIRC.project(x, y)
    assert pr.s == pytest.approx(120.0, abs=4.0 / R_CIRC * 0.5 * REF_CIRC.ds + 1e-3)
    assert pr.e_y == pytest.approx(4.0, abs=1e-3)


def test_wrap_angle_range():
    """wrap_angle maps to [-pi, pi) for scalars and arrays; exact multiples of 2 pi map to ~0
    (tolerance 1e-12: rounding of the modulo)."""
    a = np.array([-7.0, -math.pi, 0.0, math.pi, 4.0 * math.pi, 10.0])
    w = wrap_angle(a)
    assert np.all((w >= -math.pi) & (w < math.pi))
    np.testing.assert_allclose(np.cos(w), np.cos(a), atol=1e-12)
    np.testing.assert_allclose(np.sin(w), np.sin(a), atol=1e-12)
    assert wrap_angle(math.pi) == pytest.approx(-math.pi)
    assert abs(wrap_angle(4.0 * math.pi)) < 1e-12


# ---------------------------------------------------------------------------------- sample_horizon


def test_sample_horizon_arc_lengths():
    """s_k = s0 + ts * sum_{j<k} v_j for N speeds (N + 1 samples); negative speeds count as 0
    (the ego does not move backwards along the road); arc lengths beyond the line are clamped to
    its end. On a straight line along +x, x equals s. Tolerance 1e-9 m (sums of exact decimals)."""
    ref = Reference.from_curvature([(200.0, 0.0, 0.0)], x0=5.0)
    v = np.array([10.0, 20.0, -5.0, 0.0, 15.0])
    d = ref.sample_horizon(50.0, v, 0.1)
    expected = np.array([50.0, 51.0, 53.0, 53.0, 53.0, 54.5])
    assert d["s"].shape == (6,)
    np.testing.assert_allclose(d["s"], expected, atol=1e-9)
    np.testing.assert_allclose(d["x"], 5.0 + expected, atol=1e-9)
    np.testing.assert_allclose(d["y"], 0.0, atol=1e-12)
    # clamped at the end of the line
    d = ref.sample_horizon(195.0, np.full(4, 30.0), 0.1)
    np.testing.assert_allclose(d["s"], [195.0, 198.0, 200.0, 200.0, 200.0], atol=1e-9)


def test_sample_rows_is_sample_without_the_dict():
    """sample_rows (the planner's lookup of many points at once) and sample are linear interpolation of the
    reference's own arrays, clamped to the line: checked against np.interp column by column (1e-12 m:
    the same formula up to rounding); the horizon's arc lengths are s0 + ts * cumulative speeds (>= 0)."""
    ref = Reference.from_curvature(
        [(60.0, 0.0, 0.0), (60.0, 0.0, -1 / 750), (200.0, -1 / 750, -1 / 750)],
        left_width=7.5,
        right_width=2.5,
        friction=0.6,
    )
    s = np.array([-5.0, 0.0, 0.3, 17.77, 59.999, 60.0, 123.4, ref.length, ref.length + 3.0])
    rows, sc = ref.sample_rows(s)
    d = ref.sample(s)
    np.testing.assert_allclose(sc, np.clip(s, ref.s[0], ref.s[-1]), rtol=0, atol=1e-12)
    for k, name in enumerate(Reference._COLUMNS):
        want = np.interp(s, ref.s, getattr(ref, name))
        np.testing.assert_allclose(rows[:, k], want, rtol=0, atol=1e-12)
        np.testing.assert_allclose(d[name], want, rtol=0, atol=1e-12)
    arcs = Reference.horizon_arcs(12.5, np.array([20.0, 21.0, -1.0]), 0.1)
    np.testing.assert_allclose(arcs, [12.5, 14.5, 16.6, 16.6], rtol=0, atol=1e-12)  # a negative speed counts as 0
    np.testing.assert_allclose(
        ref.sample_horizon(12.5, [20.0, 21.0, -1.0], 0.1)["x"], np.interp(arcs, ref.s, ref.x), rtol=0, atol=1e-12
    )


# ---------------------------------------------------------------------------------- from_curvature


def test_from_curvature_heading_is_integral_of_kappa():
    """Straight, clothoid, arc, clothoid back (lengths multiples of ds): the heading at the end
    equals psi0 + the integral of kappa, sum of (k0 + k1)/2 * length. The trapezoidal rule is
    exact for a piecewise-linear curvature whose kinks lie on the grid, so tolerance 1e-12 rad
    (rounding). The sampled curvature equals the segments' values at the joints."""
    k = 1.0 / 150.0
    segs = [(40.0, 0.0, 0.0), (30.0, 0.0, k), (100.0, k, k), (25.5, k, -0.5 * k)]
    ref = Reference.from_curvature(segs, psi0=0.3)
    integral = sum(0.5 * (k0 + k1) * length for length, k0, k1 in segs)
    assert ref.psi[-1] == pytest.approx(0.3 + integral, abs=1e-12)
    assert ref.length == pytest.approx(195.5, abs=1e-9)
    np.testing.assert_allclose(
        np.interp([20.0, 55.0, 70.0, 120.0, 195.5], ref.s, ref.kappa), [0.0, 0.5 * k, k, k, -0.5 * k], atol=1e-12
    )
    # an arc of R = 150 m: positions on the exact circle within the trapezoidal drift
    # L ds^2 kappa^2 / 12 (9.3e-5 m over the 100 m arc; the rule's error per step is h^3/12 |f''|)
    arc = Reference.from_curvature([(100.0, k, k)])
    th = arc.s * k
    drift = 100.0 * arc.ds**2 * k * k / 12.0
    np.testing.assert_allclose(arc.x, np.sin(th) / k, rtol=0, atol=drift)
    np.testing.assert_allclose(arc.y, (1.0 - np.cos(th)) / k, rtol=0, atol=drift)


def test_from_curvature_heading_with_lengths_not_multiple_of_ds():
    """Segments whose lengths are not multiples of ds (0.6 m straight, 20 m clothoid to
    kappa = 0.05, 20 m arc): the end heading must equal the integral of kappa, 1.5 rad. The grid
    cannot hit the kinks exactly, and sampling a kinked piecewise-linear function costs the
    trapezoidal rule at most |slope jump| h^2 / 8 per kink, so the tolerance is
    sum |slope jump| * h^2 / 8 (~1.5e-4 rad here). The curvature at s = 20.6 m (end of the
    clothoid) must be within the slope times h of 0.05."""
    segs = [(0.6, 0.0, 0.0), (20.0, 0.0, 0.05), (20.0, 0.05, 0.05)]
    ref = Reference.from_curvature(segs)
    h = ref.ds
    integral = 0.025 * 20.0 + 0.05 * 20.0
    tol = 2 * (0.05 / 20.0) * h * h / 8.0 + 1e-12
    assert ref.psi[-1] == pytest.approx(integral, abs=tol)
    assert float(np.interp(20.6, ref.s, ref.kappa)) == pytest.approx(0.05, abs=0.05 / 20.0 * h)


# ---------------------------------------------------------------------------------- widths, edges


def test_per_point_widths_are_interpolated_along_s():
    """Widths given per input point are linear in between: on a straight polyline along +x with
    widths linear in x, every dense sample has exactly that width (linear interpolation of a
    linear function; tolerance 1e-9 m); non-linear per-point widths are hit at the input points.
    The friction array behaves the same way."""
    x = np.arange(0.0, 101.0, 10.0)
    pts = np.column_stack([x, np.zeros_like(x)])
    ref = Reference.from_polyline(pts, left_width=2.0 + 0.02 * x, right_width=3.0 - 0.01 * x, friction=1.0 - 0.005 * x)
    np.testing.assert_allclose(ref.left_width, 2.0 + 0.02 * ref.x, atol=1e-9)
    np.testing.assert_allclose(ref.right_width, 3.0 - 0.01 * ref.x, atol=1e-9)
    np.testing.assert_allclose(ref.friction, 1.0 - 0.005 * ref.x, atol=1e-9)
    lw = np.array([2.0, 5.0, 2.5, 4.0, 3.0, 2.0, 6.0, 2.0, 3.5, 2.2, 2.8])
    ref = Reference.from_polyline(pts, left_width=lw, right_width=1.0)
    np.testing.assert_allclose(ref.sample(x)["left_width"], lw, atol=1e-9)
    np.testing.assert_allclose(ref.sample(x)["right_width"], 1.0, atol=1e-12)


def test_edges_lie_at_the_widths_from_the_reference():
    """The left/right edge polylines lie at +left_width / -right_width from the reference
    (projected back: e_y = +lw, -rw), also with widths varying along the road and on a curve.
    Tolerance 2e-3 m on e_y: projection onto the dense polyline of an R = 500 m arc is exact up to
    the chord sag ds^2/(8R) = 2.5e-4 m and the sub-millimetre spline fit, and the foot point's
    width differs by < 1e-3 m (widths vary by < 0.02 m per metre, foot shifts below). The foot's s
    is off by up to |e_y|/R * ds/2 (a point off the polyline projects onto a chord, see the
    circle test; 4 mm at 4 m), plus 1e-3 m."""
    pts = circle_points(R_ARC, 5.0, 400.0)
    n = pts.shape[0]
    lw = 3.0 + 1.0 * np.sin(np.linspace(0.0, 3.0, n))
    rw = np.linspace(2.0, 4.0, n)
    ref = Reference.from_polyline(pts, left_width=lw, right_width=rw)
    left, right = ref.edges()
    assert left.shape == right.shape == (ref.s.size, 2)
    idx = np.arange(20, ref.s.size - 20, 7)
    for i in idx:
        pl = ref.project(*left[i])
        pr = ref.project(*right[i])
        assert pl.e_y == pytest.approx(ref.left_width[i], abs=2e-3)
        assert pr.e_y == pytest.approx(-ref.right_width[i], abs=2e-3)
        assert pl.s == pytest.approx(ref.s[i], abs=ref.left_width[i] / R_ARC * 0.5 * ref.ds + 1e-3)
        assert pr.s == pytest.approx(ref.s[i], abs=ref.right_width[i] / R_ARC * 0.5 * ref.ds + 1e-3)
    # at given arc lengths: the same points as the dense edges there
    s = np.array([50.0, 123.4, 300.0])
    l2, r2 = ref.edges(s)
    d = ref.sample(s)
    np.testing.assert_allclose(np.hypot(l2[:, 0] - d["x"], l2[:, 1] - d["y"]), d["left_width"], atol=1e-9)
    np.testing.assert_allclose(np.hypot(r2[:, 0] - d["x"], r2[:, 1] - d["y"]), d["right_width"], atol=1e-9)


# ---------------------------------------------------------------------------------- validation


@pytest.mark.parametrize(
    "xy, words",
    [
        ([[0.0, 0.0], [np.nan, 1.0], [2.0, 0.0]], "finite"),
        ([[0.0, 0.0], [1.0, np.inf]], "finite"),
        ([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], "(n, 2)"),
        ([0.0, 1.0, 2.0], "(n, 2)"),
        ([[1.0, 2.0]], "n >= 2"),
        ([[1.0, 2.0], [1.0, 2.0], [1.0, 2.0]], "coincide"),
    ],
    ids=["nan", "inf", "three_columns", "flat", "single_point", "coincident"],
)
def test_from_polyline_rejects_bad_points(xy, words):
    """Bad point sets raise ConfigError with a message saying what is wrong."""
    with pytest.raises(ConfigError, match="Reference.xy") as exc:
        Reference.from_polyline(np.asarray(xy, dtype=float))
    assert words in str(exc.value)


def test_from_polyline_rejects_bad_widths():
    """Per-point widths of the wrong length, non-finite widths or a road of zero width raise
    ConfigError naming the argument."""
    pts = circle_points(R_ARC, 5.0, 50.0)
    n = pts.shape[0]
    with pytest.raises(ConfigError, match="left_width"):
        Reference.from_polyline(pts, left_width=np.ones(n - 1))
    with pytest.raises(ConfigError, match="right_width"):
        Reference.from_polyline(pts, right_width=np.full(n, np.nan))
    with pytest.raises(ConfigError, match="friction"):
        Reference.from_polyline(pts, friction=np.ones((n, 2)))
    with pytest.raises(ConfigError, match="positive width"):
        Reference.from_polyline(pts, left_width=1.0, right_width=-1.0)


def test_constructor_and_from_curvature_reject_bad_input():
    """Mismatched array lengths, non-increasing s and non-positive segment lengths raise ConfigError."""
    s = np.arange(5.0)
    z = np.zeros(5)
    with pytest.raises(ConfigError, match="Reference.kappa"):
        Reference(s, z, z, z, np.zeros(4), z + 1, z + 1)
    with pytest.raises(ConfigError, match="strictly increasing"):
        Reference(np.array([0.0, 1.0, 1.0, 2.0, 3.0]), z, z, z, z, z + 1, z + 1)
    with pytest.raises(ConfigError, match="strictly increasing"):
        Reference(np.zeros(1), np.zeros(1), np.zeros(1), np.zeros(1), np.zeros(1), np.ones(1), np.ones(1))
    with pytest.raises(ConfigError, match="segment length"):
        Reference.from_curvature([(10.0, 0.0, 0.0), (0.0, 0.0, 0.0)])
    with pytest.raises(ConfigError, match="segment length"):
        Reference.from_curvature([(float("nan"), 0.0, 0.0)])


@pytest.mark.parametrize("n", [3, 4, 25, 400])
def test_natural_cubic_is_scipys_natural_cubicspline(n):
    """reference._natural_cubic solves the same tridiagonal system as scipy's CubicSpline(bc_type="natural"):
    values and both derivatives agree to 1e-10 relative to the data's scale (rounding only; measured
    ~1e-15), on random uneven knots."""
    from scipy.interpolate import CubicSpline

    from ecas.ego_controller.reference import _natural_cubic

    rng = np.random.default_rng(n)
    t = np.concatenate([[0.0], np.cumsum(rng.uniform(0.2, 4.0, n - 1))])
    y = rng.normal(scale=50.0, size=(n, 2))
    tt = np.concatenate([np.linspace(0.0, t[-1], 1001), t])
    vals, d1, d2 = _natural_cubic(t, y, tt)
    for k in range(2):
        sp = CubicSpline(t, y[:, k], bc_type="natural")
        for order, got in enumerate((vals[k], d1[k], d2[k])):
            np.testing.assert_allclose(got, sp(tt, order), rtol=0, atol=1e-10 * 50.0)
