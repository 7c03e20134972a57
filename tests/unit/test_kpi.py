"""KPIs (ego_controller/kpi.py): footprint geometry and gaps, IACA, the run accumulator."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.kpi import KPIAccumulator, _convex_gap, footprint, iaca, rect_gap

SQ2 = math.sqrt(2.0)

# ---------------------------------------------------------------------------------- footprint


def test_footprint_corners_and_centre_offset():
    """Axis-aligned 4 x 2 box: corners CCW from the rear right; a centre offset moves the box
    along the heading; a heading of 90 deg swaps the extents. Tolerance 1e-12 (cos/sin rounding)."""
    fp = footprint(1.0, 2.0, 0.0, 4.0, 2.0)
    assert fp.shape == (4, 2)
    np.testing.assert_allclose(fp, [[-1, 1], [3, 1], [3, 3], [-1, 3]], atol=1e-12)
    fp = footprint(0.0, 0.0, 0.0, 4.0, 2.0, centre_offset=0.5)
    np.testing.assert_allclose(fp.mean(axis=0), [0.5, 0.0], atol=1e-12)
    fp = footprint(0.0, 0.0, math.pi / 2, 4.0, 2.0, centre_offset=0.5)
    np.testing.assert_allclose(fp.mean(axis=0), [0.0, 0.5], atol=1e-12)
    np.testing.assert_allclose(fp.max(axis=0) - fp.min(axis=0), [2.0, 4.0], atol=1e-12)


# ---------------------------------------------------------------------------------- rect_gap


@pytest.mark.parametrize("gap", [rect_gap, _convex_gap], ids=["rect_path", "general_path"])
def test_rect_gap_known_cases(gap):
    """Closed-form distances; both the rectangle fast path and the general convex path.
    Tolerance 1e-12 m (rounding of cos/sin/sqrt)."""
    a = footprint(0.0, 0.0, 0.0, 4.0, 2.0)
    # separated along x: faces at x = 2 and x = 8
    assert gap(a, footprint(10.0, 0.0, 0.0, 4.0, 2.0)) == pytest.approx(6.0, abs=1e-12)
    # along a diagonal: corner (2, 1) to corner (8, 4)
    assert gap(a, footprint(10.0, 5.0, 0.0, 4.0, 2.0)) == pytest.approx(math.hypot(6.0, 3.0), abs=1e-12)
    # overlapping, and one inside the other
    assert gap(a, footprint(3.0, 0.5, 0.3, 4.0, 2.0)) == 0.0
    assert gap(a, footprint(0.2, 0.1, 0.7, 1.0, 0.5)) == 0.0
    assert gap(footprint(0.2, 0.1, 0.7, 1.0, 0.5), a) == 0.0
    # touching along a face and at a corner (exact in floating point here)
    assert gap(a, footprint(4.0, 0.0, 0.0, 4.0, 2.0)) == 0.0
    assert gap(a, footprint(4.0, 2.0, 0.0, 4.0, 2.0)) == 0.0
    # crossing without any vertex inside the other ("+" shape)
    assert gap(footprint(0.0, 0.0, 0.0, 10.0, 1.0), footprint(0.0, 0.0, math.pi / 2, 10.0, 1.0)) == 0.0
    # rotated 45 deg: square 2 x 2 next to an axis-aligned one: vertex (5 - sqrt2, 0) to face x = 1
    sq = footprint(0.0, 0.0, 0.0, 2.0, 2.0)
    diamond = footprint(5.0, 0.0, math.pi / 4, 2.0, 2.0)
    assert gap(sq, diamond) == pytest.approx(4.0 - SQ2, abs=1e-12)
    # two diamonds: vertex to vertex, and parallel faces (x + y = sqrt2 and x + y = 6 - sqrt2)
    d0 = footprint(0.0, 0.0, math.pi / 4, 2.0, 2.0)
    assert gap(d0, diamond) == pytest.approx(5.0 - 2 * SQ2, abs=1e-12)
    assert gap(d0, footprint(3.0, 3.0, math.pi / 4, 2.0, 2.0)) == pytest.approx(3 * SQ2 - 2.0, abs=1e-12)


def test_rect_gap_accepts_sequences_and_clockwise_order():
    """Plain lists of pairs work; vertex order (CW or CCW) does not matter. Exact."""
    a = [(0.0, 0.0), (0.0, 1.0), (1.0, 1.0), (1.0, 0.0)]  # clockwise
    b = [(3, 0), (4, 0), (4, 1), (3, 1)]  # ints, counter-clockwise
    assert rect_gap(a, b) == 2.0
    assert _convex_gap(a, b) == 2.0
    tri = [(2.0, 0.0), (3.0, 0.0), (2.0, 3.0)]  # not a rectangle: general path; face x = 2
    assert rect_gap(a, tri) == pytest.approx(1.0, abs=1e-12)


# random rectangles: centres in a 20 m box, any heading, car- to truck-like sizes
rects = st.builds(
    footprint,
    st.floats(-10.0, 10.0),
    st.floats(-10.0, 10.0),
    st.floats(-math.pi, math.pi),
    st.floats(0.5, 8.0),
    st.floats(0.3, 3.0),
    st.floats(-1.0, 1.0),
)


@st.composite
def convex_quads(draw):
    """Convex quadrilaterals: 4 points on an ellipse in angular order (always convex)."""
    cx, cy = draw(st.floats(-8.0, 8.0)), draw(st.floats(-8.0, 8.0))
    ax, by = draw(st.floats(0.5, 4.0)), draw(st.floats(0.3, 3.0))
    rot = draw(st.floats(-math.pi, math.pi))
    gaps = [draw(st.floats(0.3, 1.0)) for _ in range(4)]
    start = draw(st.floats(0.0, 2 * math.pi))
    angles = start + np.cumsum([0.0, *gaps[:3]]) * (2 * math.pi / sum(gaps))
    c, s = math.cos(rot), math.sin(rot)
    pts = []
    for t in angles:
        ex, ey = ax * math.cos(t), by * math.sin(t)
        pts.append((cx + c * ex - s * ey, cy + s * ex + c * ey))
    return pts


def _seg_dist(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Exact distances from points p (n, 2) to the segment a-b."""
    d = b - a
    t = np.clip(((p - a) @ d) / (d @ d), 0.0, 1.0)
    return np.linalg.norm(p - (a + t[:, None] * d), axis=1)


def _boundary_samples(poly: np.ndarray, h: float) -> np.ndarray:
    pts = []
    for i in range(len(poly)):
        a, b = poly[i], poly[(i + 1) % len(poly)]
        n = max(2, int(math.ceil(np.linalg.norm(b - a) / h)) + 1)
        pts.append(a + np.linspace(0.0, 1.0, n)[:, None] * (b - a))
    return np.vstack(pts)


def _inside(p: np.ndarray, poly: np.ndarray, margin: float) -> bool:
    """Point within `margin` [m] inside (margin > 0) or at most -margin outside (margin < 0) a
    convex polygon of either orientation."""
    dist = []
    for i in range(len(poly)):
        e, r = poly[(i + 1) % len(poly)] - poly[i], p - poly[i]
        dist.append((e[0] * r[1] - e[1] * r[0]) / np.linalg.norm(e))
    return all(d >= margin for d in dist) or all(d <= -margin for d in dist)


def _brute(a, b, h, margin):
    """(sampled boundary distance, one holds a vertex of the other within `margin`). The
    sampled distance over-estimates the boundary distance by at most h / 2 (points h apart,
    distance 1-Lipschitz along the boundary)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = math.inf
    for p, q in ((a, b), (b, a)):
        samples = _boundary_samples(p, h)
        for i in range(len(q)):
            d = min(d, float(_seg_dist(samples, q[i], q[(i + 1) % len(q)]).min()))
    contained = any(_inside(v, b, margin) for v in a) or any(_inside(v, a, margin) for v in b)
    return d, contained


H = 0.01  # m, boundary sampling step of the brute-force check


EPS = 1e-9  # m, rounding allowance: faces touching in exact arithmetic may come out +-1e-16


def _check_against_brute(a, b):
    g = rect_gap(a, b)
    if g == 0.0:  # intersecting: a vertex inside (or on) the other, or boundaries within H/2
        d_brute, contained = _brute(a, b, H, margin=-EPS)
        assert contained or d_brute <= H / 2 + EPS, (g, d_brute)
    else:  # disjoint: no vertex clearly inside, and the sampled distance agrees
        d_brute, contained = _brute(a, b, H, margin=EPS)
        assert not contained
        assert g - EPS <= d_brute <= g + H / 2 + EPS, (g, d_brute)


@settings(max_examples=200, deadline=None)
@given(rects, rects)
def test_rect_gap_symmetric_and_zero_iff_intersecting(a, b):
    """Symmetric (exactly the same two one-sided minima, tolerance 1e-12); 0 iff the rectangles
    intersect by a dense boundary sampling (tolerance H/2 = 5 mm near touching); otherwise equal
    to the sampled boundary distance within H/2; the fast rectangle path equals the general
    convex path within 1e-9 m (rounding of the frame transform)."""
    g = rect_gap(a, b)
    assert g == pytest.approx(rect_gap(b, a), abs=1e-12)
    assert g == pytest.approx(_convex_gap(a, b), abs=1e-9)
    _check_against_brute(a, b)


@settings(max_examples=100, deadline=None)
@given(convex_quads(), convex_quads())
def test_convex_quadrilateral_gap_against_sampling(a, b):
    """General convex quadrilaterals (not rectangles): same properties as above."""
    assert rect_gap(a, b) == pytest.approx(rect_gap(b, a), abs=1e-12)
    _check_against_brute(a, b)


# ---------------------------------------------------------------------------------- IACA


def test_iaca_of_constant_is_the_constant():
    """Trapezoid of a constant is exact: tolerance 1e-12 (rounding)."""
    t = np.linspace(0.0, 3.0, 31)
    assert iaca(t, np.full_like(t, -0.7), 0.0, 3.0) == pytest.approx(0.7, abs=1e-12)
    assert iaca(t, np.full_like(t, 2.0), 0.45, 2.05) == pytest.approx(2.0, abs=1e-12)


def test_iaca_of_sine_over_a_period():
    """(1/T) int_0^T |A sin(2 pi t / T)| dt = 2 A / pi. 1001 samples: trapezoid error O(h^2),
    ~1e-5 here, well within the 1e-3 asked for."""
    amp, period = 0.05, 2.0
    t = np.linspace(0.0, period, 1001)
    v = amp * np.sin(2 * np.pi * t / period)
    assert iaca(t, v, 0.0, period) == pytest.approx(2 / np.pi * amp, abs=1e-3 * amp)


def test_iaca_window_between_samples_interpolates():
    """|v| = t sampled at integers, window [0.5, 2.5]: the mean of a linear function, 1.5,
    exact for the trapezoid with interpolated end values (tolerance 1e-12)."""
    t = np.arange(0.0, 11.0)
    assert iaca(t, t, 0.5, 2.5) == pytest.approx(1.5, abs=1e-12)


def test_iaca_errors():
    """Clear errors: empty/zero-length window, window outside the data, shape mismatch."""
    t = np.linspace(0.0, 1.0, 11)
    with pytest.raises(ConfigError, match="t_fin .* must be greater than t_in"):
        iaca(t, t, 0.5, 0.5)
    with pytest.raises(ConfigError, match="t_fin .* must be greater than t_in"):
        iaca(t, t, 0.6, 0.5)
    with pytest.raises(ConfigError, match="outside the samples"):
        iaca(t, t, 0.0, 2.0)
    with pytest.raises(ConfigError, match="same length"):
        iaca(t, t[:-1], 0.0, 1.0)


# ---------------------------------------------------------------------------------- accumulator


def _feed(acc, ts, values, marked=None, gaps=None):
    for k, (t, v) in enumerate(zip(ts, values, strict=True)):
        acc.update(
            t,
            v,
            2 * v,
            100 * v,
            0.1 * v,
            0.01 * v,
            0.001 * v,
            gaps=None if gaps is None else gaps(k),
            in_manoeuvre=bool(marked and marked[0] <= k <= marked[1]),
        )


def test_accumulator_whole_run_matches_iaca():
    """Never marked: IACA over the whole run equals iaca() on the same samples (same
    trapezoid, tolerance 1e-9 relative); peaks are the max |.| of the inputs (exact)."""
    rng = np.random.default_rng(3)
    ts = np.cumsum(rng.uniform(0.005, 0.015, 400))
    vals = rng.normal(0.0, 0.02, 400)
    acc = KPIAccumulator()
    _feed(acc, ts, vals)
    s = acc.summary()
    assert s["iaca_delta_rad"] == pytest.approx(iaca(ts, vals, ts[0], ts[-1]), rel=1e-9)
    assert s["iaca_ax_mps2"] == pytest.approx(iaca(ts, 2 * vals, ts[0], ts[-1]), rel=1e-9)
    assert s["iaca_mz_nm"] == pytest.approx(iaca(ts, 100 * vals, ts[0], ts[-1]), rel=1e-9)
    assert s["max_abs_ey_m"] == pytest.approx(0.1 * np.abs(vals).max(), rel=1e-15)
    assert s["max_abs_epsi_rad"] == pytest.approx(0.01 * np.abs(vals).max(), rel=1e-15)
    assert s["max_abs_beta_rad"] == pytest.approx(0.001 * np.abs(vals).max(), rel=1e-15)
    assert s["min_gap_m"] is None and s["min_gap_by_obstacle"] == {} and s["collision"] is False
    assert (s["t_in_s"], s["t_fin_s"]) == (ts[0], ts[-1])


def test_accumulator_manoeuvre_window():
    """IACA over the first-to-last marked step only: the value is 0.5 inside and 3 outside, so
    the window's IACA is exactly 0.5 (tolerance 1e-12); peaks cover the whole run."""
    ts = np.arange(100) * 0.01
    vals = np.where((ts >= 0.3) & (ts <= 0.6 + 1e-9), 0.5, 3.0)
    acc = KPIAccumulator()
    _feed(acc, ts, vals, marked=(30, 60))
    s = acc.summary()
    assert s["iaca_delta_rad"] == pytest.approx(0.5, abs=1e-12)
    assert (s["t_in_s"], s["t_fin_s"]) == (ts[30], ts[60])
    assert s["max_abs_ey_m"] == pytest.approx(0.3, abs=1e-15)


def test_accumulator_gaps_and_collision():
    """Minimum gap per obstacle and overall; collision once any gap is 0. Exact."""
    acc = KPIAccumulator()
    seq = [{"lead": 5.0}, {"lead": 3.0, "car2": 7.0}, {"lead": 4.0, "car2": 6.5}, {"car2": 8.0}]
    _feed(acc, [0.0, 0.1, 0.2, 0.3], [0.0] * 4, gaps=lambda k: seq[k])
    s = acc.summary()
    assert s["min_gap_by_obstacle"] == {"lead": 3.0, "car2": 6.5}
    assert s["min_gap_m"] == 3.0 and s["collision"] is False
    acc.update(0.4, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, gaps={"car2": 0.0})
    s = acc.summary()
    assert s["min_gap_m"] == 0.0 and s["collision"] is True


def test_accumulator_edge_cases():
    """One step: IACA undefined (None). Time going backwards: ConfigError. A NaN input makes
    its KPI NaN for good (a broken run must not look good). Memory does not grow with the
    number of steps (pickled size equal after 1000 and 20000 steps with the same obstacles)."""
    acc = KPIAccumulator()
    acc.update(1.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0)
    assert acc.summary()["iaca_delta_rad"] is None
    with pytest.raises(ConfigError, match="before the previous step"):
        acc.update(0.5, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0)
    acc.update(1.1, 0.1, 0.0, 0.0, float("nan"), 0.0, 0.0)
    acc.update(1.2, 0.1, 0.0, 0.0, 5.0, 0.0, 0.0)
    assert math.isnan(acc.summary()["max_abs_ey_m"])

    def run(n):
        a = KPIAccumulator()
        _feed(
            a,
            np.arange(n) * 0.01,
            np.full(n, 0.2),
            marked=(2, n - 2),
            gaps=lambda k: {"lead": 10.0 - k * 1e-3, "car2": 5.0},
        )
        return len(pickle.dumps(a))

    assert run(1000) == run(20000)


# ---------------------------------------------------------------------------------- paper-defined KPIs


def test_steering_wheel_iaca_is_the_road_wheel_one_times_the_ratio():
    """A hand-made trace: |delta| = 0.006 rad constant over the window; with the ratio 15 the steering-wheel
    IACA is 0.09 rad (the paper's magnitude) beside the road-wheel 0.006 rad. Exact to rounding (1e-12);
    a non-positive ratio is a ConfigError."""
    acc = KPIAccumulator(steering_ratio=15.0)
    ts = np.arange(200) * 0.01
    _feed(acc, ts, np.full(200, 0.006), marked=(20, 180))
    s = acc.summary()
    assert s["iaca_delta_rad"] == pytest.approx(0.006, rel=1e-12)
    assert s["iaca_delta_sw_rad"] == pytest.approx(0.09, rel=1e-12)
    with pytest.raises(ConfigError, match="steering_ratio"):
        KPIAccumulator(steering_ratio=0.0)


def _after_trace(ey_after):
    """A window marked for 1 s with |e_y| = 3 m, then the given e_y samples unmarked (10 ms apart)."""
    acc = KPIAccumulator()
    t = 0.0
    for _ in range(100):
        acc.update(t, 0.0, 0.0, 0.0, 3.0, 0.05, 0.0, in_manoeuvre=True)
        t += 0.01
    for e in ey_after:
        acc.update(t, 0.0, 0.0, 0.0, float(e), 0.1 * float(e), 0.0)
        t += 0.01
    return acc.summary()


def test_after_manoeuvre_peak_starts_at_the_end_of_the_return():
    """Hand-made return: e_y falls from 0.5 m (the window's end condition) through the lane centre to an
    overshoot of -0.2 m, then settles at 0.05 m. The peak after is the overshoot, 0.2 m (exact), not the
    0.5 m the window ended at. A return that only approaches (0.5 -> 0.1 m, monotone) gives the last value,
    0.1 m; a second bump after the minimum (0.5 -> 0.1 -> 0.3 -> 0.2) gives 0.3 m. The heading peak is
    taken over the same steps (here 0.1 e_y)."""
    dip = np.concatenate([np.linspace(0.5, -0.2, 71), np.linspace(-0.2, 0.05, 51)[1:]])
    s = _after_trace(dip)
    assert s["max_abs_ey_after_m"] == pytest.approx(0.2, abs=1e-12)
    assert s["max_abs_epsi_after_rad"] == pytest.approx(0.02, abs=1e-12)
    s = _after_trace(np.linspace(0.5, 0.1, 41))
    assert s["max_abs_ey_after_m"] == pytest.approx(0.1, abs=1e-12)
    bump = np.concatenate([np.linspace(0.5, 0.1, 41), np.linspace(0.1, 0.3, 21)[1:], np.linspace(0.3, 0.2, 11)[1:]])
    s = _after_trace(bump)
    assert s["max_abs_ey_after_m"] == pytest.approx(0.3, abs=1e-12)


def test_plan_tracker_measures_the_whole_horizon():
    """Hand-made plans heading +x, one per 0.1 s, 10 steps each; the actual path drifts sideways with
    y = 0.05 t^2 from t = 0. (a) Plans along y = 0: the error at t is y(t), peak y(2 s) = 0.2 m. (b) Plans
    restarted at the measured y(t_k): the peak is against the oldest live plan (1 s ahead),
    y(2) - y(1) = 0.15 m, where a one-step comparison sees only y(2) - y(1.9) = 0.0195 m (the issue's
    "small by construction"). Exact to 1e-12. Calls with active False are not counted."""
    from ecas.ego_controller.kpi import PlanTracker

    for restart, expected in ((False, 0.2), (True, 0.05 * (2.0**2 - 1.0**2))):
        tr = PlanTracker(0.1, 10)
        for k in range(21):
            t = 0.1 * k
            y = 0.05 * t * t
            tr.update(t, 20.0 * t, y, 0.0, active=True)
            y0 = y if restart else 0.0
            tr.add(
                t, np.column_stack([20.0 * (t + 0.1 * np.arange(11)), np.full(11, y0), np.full(11, 20.0), np.zeros(11)])
            )
        assert tr.ey_max == pytest.approx(expected, abs=1e-12)
        assert tr.epsi_max == 0.0
    idle = PlanTracker(0.1, 10)
    idle.add(0.0, np.zeros((11, 4)))
    idle.update(0.1, 0.0, 5.0, 0.0, active=False)
    assert idle.ey_max == 0.0 and idle.n_compared == 0
