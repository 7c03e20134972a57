"""The least-curvature centre line in a tube (ego_controller/smoothing.py): it stays within its tolerance
of the polyline, gives arcs back as arcs, and spreads a vertex bend no sharper than a fillet would."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.smoothing import fit_centre_line


def _dist_to_polyline(p: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Distance of each point of p (n, 2) to the polyline poly (m, 2)."""
    a, b = poly[:-1], poly[1:]
    d = b - a
    l2 = np.maximum(np.einsum("ij,ij->i", d, d), 1e-12)
    t = np.clip(np.einsum("kij,ij->ki", p[:, None, :] - a[None], d) / l2, 0.0, 1.0)
    foot = a[None] + t[..., None] * d[None]
    return np.min(np.hypot(*(p[:, None, :] - foot).transpose(2, 0, 1)), axis=1)


def _chords(radius_m: float, chord_m: float, n: int) -> np.ndarray:
    th = chord_m / radius_m
    ang = np.arange(n) * th
    return np.column_stack([radius_m * np.sin(ang), radius_m * (1.0 - np.cos(ang))])


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.floats(-12.0, 12.0), min_size=2, max_size=12),  # vertex bends [deg]
    st.floats(8.0, 60.0),  # segment length [m]
    st.sampled_from([0.05, 0.1, 0.3]),  # tube [m]
)
def test_the_line_stays_within_its_tube_of_the_polyline(bends_deg, seg_m, tol):
    """Random polylines of bends up to 12 deg at vertices 8..60 m apart: every fitted sample lies within
    2 % of the tube's half width of the polyline (the fit's own acceptance: IRLS stops at 1.02 tol), plus
    1 mm for the offset's first-order geometry."""
    psi = np.concatenate([[0.0], np.cumsum(np.radians(bends_deg))])
    pts = np.vstack([[0.0, 0.0], np.cumsum(seg_m * np.column_stack([np.cos(psi), np.sin(psi)]), axis=0)])
    f = fit_centre_line(pts, tol)
    assert f.max_offset_m <= 1.02 * tol + 1e-9
    assert np.max(_dist_to_polyline(np.column_stack([f.x, f.y]), pts)) <= 1.02 * tol + 1e-3


@pytest.mark.parametrize("radius_m, chord_m", [(860.0, 30.0), (300.0, 10.0), (120.0, 5.0)])
def test_an_arc_drawn_with_chords_comes_back_as_the_arc(radius_m, chord_m):
    """OSM-style chords of an arc: inside the arc the curvature is within 3 % of 1/R (the chords' own
    midpoints lie R (1 - cos(th/2)) inside it; the tube of 0.1 m holds the arc when that sagitta is
    below 2 tol)."""
    pts = _chords(radius_m, chord_m, 60)
    assert radius_m * (1 - math.cos(chord_m / radius_m / 2)) < 0.2
    f = fit_centre_line(pts, 0.1)
    inner = (f.s > 0.2 * f.s[-1]) & (f.s < 0.8 * f.s[-1])
    assert np.allclose(f.kappa[inner], 1.0 / radius_m, rtol=0.03)


@pytest.mark.parametrize("theta_deg", [2.0, 6.0, 10.0])
@pytest.mark.parametrize("tol", [0.05, 0.1])
def test_a_vertex_bend_is_no_sharper_than_the_fillet_of_the_tube(theta_deg, tol):
    """One bend theta between two 200 m straights. The tightest line a tube of half width tol allows is the
    circular fillet through the point tol inside the vertex: kappa = (1/cos(theta/2) - 1) / tol. The fit
    spreads the bend over the whole tube and peaks below that (measured 0.51-0.61x for these cases; the
    bound is the fillet itself), and turns by theta overall (1e-3 rad)."""
    th = math.radians(theta_deg)
    pts = np.array([[-200.0, 0.0], [0.0, 0.0], [200.0 * math.cos(th), 200.0 * math.sin(th)]])
    f = fit_centre_line(pts, tol)
    fillet = (1.0 / math.cos(th / 2) - 1.0) / tol
    assert np.max(np.abs(f.kappa)) <= fillet
    assert abs((f.psi[-1] - f.psi[0]) - th) < 1e-3


def test_a_per_point_tube_is_honoured_point_by_point():
    """A wide tube over the middle (a junction) and a narrow one elsewhere: each part within its own."""
    pts = np.array([[0.0, 0.0], [100.0, 0.0], [105.0, 3.0], [205.0, 3.0]])
    tol = np.array([0.05, 0.6, 0.6, 0.05])
    f = fit_centre_line(pts, tol)
    t_pts = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
    tol_s = np.interp(f.t, t_pts, tol)
    assert np.all(np.abs(f.d) <= 1.02 * tol_s + 1e-9)


def test_bad_polylines_are_config_errors():
    with pytest.raises(ConfigError, match="polyline"):
        fit_centre_line(np.zeros((1, 2)))
    with pytest.raises(ConfigError, match="coincide"):
        fit_centre_line(np.zeros((3, 2)))
    with pytest.raises(ConfigError, match="tol_m"):
        fit_centre_line(np.array([[0.0, 0.0], [1.0, 0.0]]), -1.0)
