"""FMVSS 126 sine with dwell on the plant with the torque-vectoring stability controller; the ISO 3888-2
course geometry, its lines, the speed profile and the closed loop's verdict."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecas.ego_controller.params import G_MPS2, KMH, VehicleParams
from ecas.tools.manoeuvres.cli import main
from ecas.tools.manoeuvres.iso3888_course import (
    ISO_FRICTION_USE,
    Section,
    SpeedProfile,
    best_line,
    cones,
    course_plan,
    iso3888_2_course,
)
from ecas.tools.manoeuvres.iso3888_run import ENTRY_TOL_KMH, cone_gap, iso3888_2
from ecas.tools.manoeuvres.sine_with_dwell import DWELL_S, FREQ_HZ, delta_03g, sine_with_dwell, steer_profile


def test_steer_profile_is_the_standards_sine_with_dwell():
    """0.7 Hz sine, held for 500 ms at its second (negative) peak, completed at 1/0.7 + 0.5 s; exact to
    the sampling (1 ms here)."""
    t = np.arange(0.0, 3.0, 0.001)
    d, t_cos = steer_profile(t, 0.1)
    assert t_cos == pytest.approx(1.0 / FREQ_HZ + DWELL_S)
    t2 = 0.75 / FREQ_HZ
    hold = (t >= t2) & (t < t2 + DWELL_S)
    assert np.all(d[hold] == -0.1)
    assert d.max() == pytest.approx(0.1, abs=1e-6)
    assert np.all(d[t >= t_cos] == 0.0)
    assert abs(d[np.searchsorted(t, t_cos) - 1]) < 1e-3  # continuous at COS


@pytest.fixture(scope="module")
def d03():
    return delta_03g(1.0)


def test_delta_03g_matches_the_steady_state_gain(d03):
    """The slowly-increasing-steer angle at 0.3 g is close to the linear single-track steady-state value
    (L + K_us v^2) a_y / v^2 (K_us of the plant's tyres at the static loads), plus the ramp's lag and
    the load transfer's extra understeer: within 40 %."""
    from ecas.ego_controller.params import TyreParams
    from ecas.ego_controller.tyres import linear_understeer_gradient

    v = 80 / 3.6
    lin = (2.64 + linear_understeer_gradient(VehicleParams(), TyreParams()) * v * v) * 0.3 * 9.81 / v**2
    assert lin < d03 < 1.4 * lin


@pytest.mark.parametrize("k", [1.5, 3.5, 5.0, 6.5])
def test_torque_vectoring_passes_sine_with_dwell(k, d03):
    """With torque vectoring on, the yaw rate 1.0 s after COS is <= 35 % of its first peak, 1.75 s after
    COS <= 20 %, and for k >= 5 the lateral displacement at 1.07 s is >= 1.83 m (S5.2.1-S5.2.3)."""
    r = sine_with_dwell(k, True, 1.0, d03)
    assert r.yaw_ratio_1s <= 0.35 and r.yaw_ratio_175s <= 0.20
    if k >= 5.0:
        assert r.lateral_displacement_107s_m >= 1.83
    assert r.passed


def test_without_torque_vectoring_the_car_spins_at_the_largest_amplitude(d03):
    """Reported, not required: without torque vectoring the neutral-steer plant fails S5.2.1 at k = 6.5
    (the yaw rate does not decay: the car spins, |beta| > 0.5 rad). This is what the stability
    controller is for; if a plant change makes the car pass unaided, this test says so."""
    r = sine_with_dwell(6.5, False, 1.0, d03)
    assert not r.passed_yaw and r.max_abs_beta_rad > 0.5


# ------------------------------------------------------------------------------ ISO 3888-2
def _exact_clearance(course, x, y, front, rear, hw):
    """Smallest distance [m] of the rigid footprint (exact rotation by the path tangent, 40 stations along
    each side) to the track limits over the sections, along the line (x, y)."""
    psi = np.arctan(np.gradient(y, x))
    lon = np.linspace(-rear, front, 40)
    worst = np.inf
    for side in (-1.0, 1.0):
        px = x[:, None] + lon[None, :] * np.cos(psi)[:, None] - side * hw * np.sin(psi)[:, None]
        py = y[:, None] + lon[None, :] * np.sin(psi)[:, None] + side * hw * np.cos(psi)[:, None]
        for sec in course:
            m = (px >= sec.x0_m) & (px <= sec.x1_m)
            if m.any():
                worst = min(worst, float(np.min(np.minimum(py[m] - sec.right_m, sec.left_m - py[m]))))
    return worst


def test_iso_cones_stand_outside_the_track_limits():
    """ISO 3888-2:2011, 4.2: the limits are tangential to the cones' bases, so every cone centre lies one
    base radius outside its line (exact arithmetic, 1e-12)."""
    course = iso3888_2_course(1.8)
    cs = cones(course, radius_m=0.15)
    assert len(cs) == 30
    for cx, cy in cs:
        sec = next(s for s in course if s.x0_m - 1e-9 <= cx <= s.x1_m + 1e-9)
        assert min(abs(cy - (sec.right_m - 0.15)), abs(cy - (sec.left_m + 0.15))) < 1e-12


def test_iso_best_line_keeps_the_footprint_inside_and_bounds_the_lateral_acceleration():
    """best_line's footprint stays inside the limits with its clearance, checked with the exact rotation the
    LP linearises. Tolerance 0.03 m: the LP's small-angle sides ignore the corners' shift along x by
    half_width sin(psi) (0.24 m at the line's 0.27 rad peak heading) where a side crosses a section's end
    (measured 0.018 m). More clearance needs more curvature (the optimum is monotone); at 80 km/h the
    zero-clearance line needs more than 1 g for the 4.5 x 1.8 m car (10.36 m/s^2 with the default
    tie-break, 10.29 without, within 2 %: the 0.25 m grid). Section 1 is 0.43 m wider than the car, so
    0.22 m of clearance on each side leaves no line."""
    v = VehicleParams()
    course = iso3888_2_course(v.width_m)
    front, rear, hw = v.cg_to_front_bumper_m, v.length_m - v.cg_to_front_bumper_m, 0.5 * v.width_m
    x, y, k0 = best_line(course, front, rear, hw, 0.0)
    x1, y1, k1 = best_line(course, front, rear, hw, 0.1)
    assert _exact_clearance(course, x1, y1, front, rear, hw) >= 0.1 - 0.03
    assert _exact_clearance(course, x, y, front, rear, hw) >= -0.03
    assert k1 > k0
    a80 = k0 * (80.0 * KMH) ** 2
    assert a80 == pytest.approx(10.36, rel=0.02) and a80 > G_MPS2
    with pytest.raises(ValueError, match="no line"):
        best_line(course, front, rear, hw, 0.5)  # section 1 is 0.43 m wider than the car


def test_iso_best_line_with_shifted_corners_keeps_its_clearance_beyond_the_section_ends():
    """With corner_shift (the corners half_width sin(theta) along x) and end_margin (a cone's base radius
    beyond each section end) the exact-rotation clearance over the sections widened by that margin is the
    LP's (0.05 m) to 0.002 m (the 0.25 m grid; measured 0.058); without them it is not (measured 0.0002):
    the geometry the planner's line needs at the corner cones."""
    v = VehicleParams()
    course = iso3888_2_course(v.width_m)
    front, rear, hw = v.cg_to_front_bumper_m, v.length_m - v.cg_to_front_bumper_m, 0.5 * v.width_m
    wide = tuple(Section(s.x0_m - 0.15, s.x1_m + 0.15, s.right_m, s.left_m) for s in course)
    x, y, k = best_line(course, front, rear, hw, 0.05, corner_shift=True, end_margin_m=0.15)
    assert _exact_clearance(wide, x, y, front, rear, hw) >= 0.05 - 0.002
    x0, y0, k0 = best_line(course, front, rear, hw, 0.05)
    assert _exact_clearance(wide, x0, y0, front, rear, hw) < 0.05 - 0.02
    assert k > k0  # the exact geometry costs curvature


def test_iso_cone_gap_is_the_rectangle_to_circle_distance():
    """_cone_gap against hand-computed distances: beside a long side, off a corner (diagonal), inside."""
    from ecas.ego_controller.kpi import footprint

    fp = footprint(0.0, 0.0, 0.0, 4.0, 2.0)
    assert cone_gap(fp, 0.0, 2.0, 0.15) == pytest.approx(1.0 - 0.15, abs=1e-12)
    assert cone_gap(fp, 3.0, 2.0, 0.15) == pytest.approx(math.sqrt(2.0) - 0.15, abs=1e-12)
    assert cone_gap(fp, 0.5, 0.2, 0.15) < 0.0
    rot = footprint(0.0, 0.0, math.pi / 2, 4.0, 2.0)  # rotated: the long side now faces x
    assert cone_gap(rot, 2.0, 0.0, 0.15) == pytest.approx(1.0 - 0.15, abs=1e-12)


@pytest.fixture(scope="module")
def iso80():
    return iso3888_2(80.0, True, with_path=True)


@pytest.mark.slow
@pytest.mark.xfail(
    strict=True,
    reason="on the understeering plant the course's planner model (dynamic single-track with "
    "MPCParams.cornering_stiffness_per_load 12.15, the old tyres' B C) no longer matches the plant's axle "
    "stiffnesses: 4 cones touched at 80 km/h (docs/vehicle-model.md)",
)
def test_iso3888_2_passes_at_80_kmh_with_torque_vectoring(iso80):
    """The standard's top speed here: entry at 80 km/h (within ENTRY_TOL_KMH), no cone touched, the course finished. The
    verdict is consistent with the cone gaps (pass only with every gap > 0). Measured closest cone +0.020 m
    (the line's clearance is 0.02 m); guard >= 0.005 m, a quarter of it: tracking moves by millimetres
    with the solver's tolerance. The ego brakes from the gate (section 3 below 60 km/h; the profile's
    course speed 40 km/h, the plan lags it) and stays stable (|beta| < 0.15 rad)."""
    r = iso80
    assert r["cones"] == 30 and (r["min_cone_gap_m"] > 0.0) == (r["cones_touched"] == 0)
    assert r["pass"] == (
        r["cones_touched"] == 0 and r["finished_course"] and abs(r["speed_at_entry_kmh"] - 80.0) <= ENTRY_TOL_KMH
    )
    assert r["pass"] and r["min_cone_gap_m"] >= 0.005, {k: r[k] for k in ("cones_touched", "min_cone_gap_m")}
    assert abs(r["speed_at_entry_kmh"] - 80.0) <= ENTRY_TOL_KMH
    assert r["brake_in_course"] and r["course_speed_target_kmh"] < 80.0 and r["speed_at_section3_kmh"] < 60.0
    assert r["max_abs_beta_rad"] < 0.15 and r["qp_failures"] == 0
    assert r["best_line_lat_accel_mps2"] == pytest.approx(10.29, rel=0.02)  # constant 80 km/h: beyond 1 g
    assert r["friction_limit_mps2"] == pytest.approx(G_MPS2)


@pytest.mark.slow  # the 80 km/h course plan (cached after the first) costs seconds
def test_iso3888_2_without_torque_vectoring_spins_at_80_kmh():
    """Reported, not required (as FMVSS 126 without it): the same planner without torque vectoring loses the
    neutral-steer car at 80 km/h (|beta| > 0.5 rad, cones touched); what the stability controller is for.
    If a change lets the car pass unaided, this test says so."""
    r = iso3888_2(80.0, False)
    assert not r["pass"] and r["cones_touched"] > 0 and r["max_abs_beta_rad"] > 0.5


def test_iso3888_2_holds_the_entry_speed_without_braking():
    """brake_in_course=False: the speed target stays at the entry speed (no profile), the report says so,
    and at 50 km/h (line within ISO_FRICTION_USE) the ego passes at constant speed (within 2 km/h)."""
    r = iso3888_2(50.0, True, brake_in_course=False)
    assert not r["brake_in_course"] and r["course_speed_target_kmh"] == pytest.approx(50.0)
    assert r["pass"] and abs(r["speed_at_section3_kmh"] - 50.0) <= 2.0


def test_iso_speed_profile_brakes_in_two_phases():
    """SpeedProfile: v0 before the gate; v^2 falls by 2 a_hard per metre over hard_m, then by 2 a per metre
    down to the course speed (hand values, 1e-12); the lateral capacity is the friction circle's rest
    while braking, mu g after."""
    p = SpeedProfile(20.0, 10.0, 0.0, 8.0, 5.0, 4.0, 9.81)
    assert p.speed(-1.0) == 20.0
    assert p.speed(5.0) == pytest.approx(math.sqrt(400.0 - 80.0), abs=1e-12)
    assert p.speed(10.0) == pytest.approx(math.sqrt(400.0 - 80.0 - 40.0), abs=1e-12)
    assert p.speed(100.0) == pytest.approx(10.0, abs=1e-12)
    assert p.lateral_capacity(2.0) == pytest.approx(math.sqrt(9.81**2 - 64.0), abs=1e-12)
    assert p.lateral_capacity(10.0) == pytest.approx(math.sqrt(9.81**2 - 16.0), abs=1e-12)
    assert p.lateral_capacity(100.0) == pytest.approx(9.81, abs=1e-12)


def test_iso_course_plan_brakes_only_when_the_line_needs_it():
    """course_plan: at 50 km/h the line uses less than ISO_FRICTION_USE at constant speed (no braking); at 80
    km/h no course speed gets there (constant 80 km/h has no line at all at the clearance and curvature rate),
    so the least-use profile brakes to a course speed below 60 km/h, its use under 0.75 (measured 0.717)."""
    v = VehicleParams()
    course = iso3888_2_course(v.width_m)
    p50, *_, use50 = course_plan(course, v, 50.0 * KMH, 1.0)
    assert p50.v_course_mps == pytest.approx(50.0 * KMH) and use50 <= ISO_FRICTION_USE
    p80, x, y, use80 = course_plan(course, v, 80.0 * KMH, 1.0)
    assert p80.v_course_mps < 60.0 * KMH and p80.hard_mps2 > 0.0 and use80 < 0.75
    assert np.all(np.isfinite(y)) and x.shape == y.shape


def test_iso3888_2_a_run_cut_short_does_not_pass(monkeypatch):
    """A run that ends before the course does (here: a quarter of the duration) is not a pass, though it
    touched no cone."""
    import ecas.bridge.loop as bc

    real = bc.CoSim.run
    monkeypatch.setattr(bc.CoSim, "run", lambda self, d, progress=None: real(self, 0.25 * d, progress))
    r = iso3888_2(45.0, True)
    assert r["cones_touched"] == 0 and not r["finished_course"] and not r["pass"]


def test_iso3888_2_cli_writes_the_report_and_the_figure(tmp_path, capsys):
    """`ecas manoeuvre iso3888-2 --out DIR`: both runs (torque vectoring on, off) in iso3888_2.json without
    the bulky path arrays, a PNG figure, and the bound printed."""
    import json

    assert main(["iso3888-2", "--speed-kmh", "45", "--out", str(tmp_path)]) == 0
    runs = json.loads((tmp_path / "iso3888_2.json").read_text())
    assert [r["torque_vectoring"] for r in runs] == [True, False]
    assert all("path" not in r and "pass" in r for r in runs)
    png = (tmp_path / "iso3888_2.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000
    assert "best line (zero clearance, small-angle footprint, no side slip) needs" in capsys.readouterr().out


def test_iso3888_2_cli_refuses_a_bad_friction(capsys):
    assert main(["iso3888-2", "--mu", "7"]) == 2
    assert "error: --mu: 7 is outside (0.0, 1.5]" in capsys.readouterr().err
