"""Convex constraints (ego_controller/constraints.py): road half-planes, footprint inflation,
FCC/RCC/side/behind half-planes against the real footprints, and the passing-side rule. The row
builders tested here are the ones the planner calls (ego_controller/mpc/obstacle_rows.py, nominal.py);
the scalar conveniences (road_halfplanes, collision_halfplane, step_mode) are built on them."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ecas.ego_controller.constraints import (
    SideDecision,
    behind_arcs,
    behind_rows,
    choose_side,
    collision_halfplane,
    collision_rows,
    ego_extent,
    fcc_steps,
    inflate,
    p3_arcs,
    road_halfplanes,
    road_rows,
    safety_radius,
    side_active,
    side_rows,
    step_mode,
)
from ecas.ego_controller.kpi import footprint, rect_gap
from ecas.ego_controller.params import MPCParams, VehicleParams

HEADING_CAP = MPCParams().max_planning_heading_rad  # 0.2 rad: the planner's default inflation heading
# the largest inflation heading MPCParams accepts (1.0 rad): the properties must hold up to it
HEADING_MAX = next(f for f in dataclasses.fields(MPCParams) if f.name == "max_planning_heading_rad").metadata["hi"]

angles = st.floats(-math.pi, math.pi)
coords = st.floats(-200.0, 200.0)


# ---------------------------------------------------------------------------------- road


@settings(max_examples=200, deadline=None)
@given(
    xr=coords,
    yr=coords,
    psi=angles,
    left=st.floats(0.5, 15.0),
    right=st.floats(0.5, 15.0),
    frac=st.floats(0.0, 1.0, exclude_min=True, exclude_max=True),
    along=st.floats(-50.0, 50.0),
)
def test_road_halfplanes_hold_inside_the_road_and_fail_outside(xr, yr, psi, left, right, frac, along):
    """With ego half extent 0 and margin 0, a point at the reference pose's arc length with a
    lateral offset strictly inside (-right, left) satisfies both road half-planes (the current
    ego position on the road is always feasible), and the half-planes are straight lines, so
    moving along the tangent changes nothing. A point beyond the left (right) edge violates the
    left (right) one by its distance beyond the edge. Tolerance 1e-9 m x coordinate magnitude
    (rounding of n . p with |p| <= ~300 m)."""
    e_y = -right + frac * (left + right)
    nx, ny = -math.sin(psi), math.cos(psi)
    tx, ty = math.cos(psi), math.sin(psi)
    px, py = xr + e_y * nx + along * tx, yr + e_y * ny + along * ty
    hl, hr = road_halfplanes(xr, yr, psi, left, right, 0.0, 0.0)
    tol = 1e-9 * 300.0
    dist_in = min(left - e_y, e_y + right)
    assert hl.value(px, py) == pytest.approx(e_y - left, abs=tol)
    assert hr.value(px, py) == pytest.approx(-right - e_y, abs=tol)
    if dist_in > tol:
        assert hl.contains(px, py) and hr.contains(px, py)
    out = 0.5 + frac
    assert hl.value(xr + (left + out) * nx, yr + (left + out) * ny) == pytest.approx(out, abs=tol)
    assert hr.value(xr - (right + out) * nx, yr - (right + out) * ny) == pytest.approx(out, abs=tol)


def test_road_halfplanes_shift_inwards_by_extent_and_margin():
    """The ego's lateral extent and the margin move both lines inwards: on a road along +x with
    left 3 m / right 2 m, extent 0.9 m and margin 0.2 m, y <= 1.9 and y >= -0.9 (tolerance 1e-12)."""
    hl, hr = road_halfplanes(10.0, 0.0, 0.0, 3.0, 2.0, 0.9, 0.2)
    assert hl.value(55.0, 1.9) == pytest.approx(0.0, abs=1e-12)
    assert hr.value(-5.0, -0.9) == pytest.approx(0.0, abs=1e-12)
    assert not hl.contains(0.0, 1.95) and not hr.contains(0.0, -0.95)


def test_road_rows_over_steps_are_road_halfplanes_at_each_step():
    """The planner's road rows over a horizon (arrays of steps) are, step by step, the half-planes of
    road_halfplanes at that step (to 1e-12: math.sin against np.sin)."""
    rng = np.random.default_rng(3)
    n = 14
    xr, yr = rng.uniform(-200.0, 200.0, n), rng.uniform(-200.0, 200.0, n)
    psi = rng.uniform(-math.pi, math.pi, n)
    lw, rw, ext = rng.uniform(0.5, 15.0, n), rng.uniform(0.5, 15.0, n), rng.uniform(0.8, 1.2, n)
    left, right = road_rows(xr, yr, psi, lw, rw, ext, 0.2)
    for k in range(n):
        hl, hr = road_halfplanes(xr[k], yr[k], psi[k], lw[k], rw[k], ext[k], 0.2)
        assert (left.ax[k], left.ay[k], left.b[k]) == pytest.approx((hl.ax, hl.ay, hl.b), abs=1e-12 * 300)
        assert (right.ax[k], right.ay[k], right.b[k]) == pytest.approx((hr.ax, hr.ay, hr.b), abs=1e-12 * 300)


# ---------------------------------------------------------------------------------- obstacle half-planes

# Ego and obstacle dimensions from small cars to buses: the ego's reach (CG to the farther bumper)
# and half width span atan(half_w / reach) from 0.05 to 1.2 rad, so headings up to HEADING_MAX
# cross the point where the along extent stops growing with the heading (ego_extent's corner case).
ego_front = st.floats(0.5, 8.0)
ego_rear = st.floats(0.5, 8.0)
ego_half_w = st.floats(0.4, 1.3)
obs_len = st.floats(1.0, 18.0)
obs_wid = st.floats(0.5, 2.6)


def _line_point(ax, ay, b, cx, cy, t_line, depth):
    """A point of the half-plane ax x + ay y <= b: the foot of (cx, cy) on the boundary, moved
    t_line along the boundary and depth (> 0) into the half-plane."""
    nrm = math.hypot(ax, ay)
    nx, ny, bb = ax / nrm, ay / nrm, b / nrm
    d = nx * cx + ny * cy - bb
    fx, fy = cx - d * nx, cy - d * ny
    return fx - t_line * ny - depth * nx, fy + t_line * nx - depth * ny


def _gap(zx, zy, heading, front, rear, half_w, cx, cy, psi, length, width) -> float:
    ego = footprint(zx, zy, heading, front + rear, 2.0 * half_w, 0.5 * (front - rear))
    return rect_gap(ego, footprint(cx, cy, psi, length, width))


@settings(max_examples=200, deadline=None)
@given(
    cx=coords,
    cy=coords,
    psi=angles,
    length=obs_len,
    width=obs_wid,
    front=ego_front,
    rear=ego_rear,
    half_w=ego_half_w,
    theta=st.floats(0.0, HEADING_MAX),
    margin=st.floats(0.0, 1.0),
    radius=st.floats(0.0, 80.0),
    lat_w=st.floats(0.5, 10.0),
    side=st.sampled_from([1, -1]),
    mode=st.sampled_from(["fcc", "rcc", "side", "behind"]),
    t_line=st.floats(-80.0, 80.0),
    depth=st.floats(1e-6, 5.0),
    phi=st.floats(-1.0, 1.0),
)
def test_collision_halfplane_excludes_the_inflated_footprint(
    cx, cy, psi, length, width, front, rear, half_w, theta, margin, radius, lat_w, side, mode, t_line, depth, phi
):
    """For any obstacle pose and size, ego dimensions, relative heading bound theta <= the
    planner's cap, passing side and mode: every CG point z inside the half-plane (at least 1e-6 m
    inside, anywhere along the boundary, near or far from the obstacle) puts the ego footprint,
    with any heading within theta of the obstacle's, strictly clear of the obstacle's footprint
    (rect_gap > 0; touching only on the boundary itself). The half-plane is built as the planner
    builds it: inflate() with ego_extent(front, rear, half_w, theta) and the lateral margin."""
    along, across = ego_extent(front, rear, half_w, theta)
    geo = inflate(cx, cy, psi, length, width, along, across, margin)
    hp = collision_halfplane(geo, side, mode, radius, lat_w)
    zx, zy = _line_point(hp.ax, hp.ay, hp.b, cx, cy, t_line, depth)
    assert hp.contains(zx, zy, tol=0.0)
    gap = _gap(zx, zy, psi + phi * theta, front, rear, half_w, cx, cy, psi, length, width)
    assert gap > 0.0, (hp, geo, (zx, zy))


@settings(max_examples=200, deadline=None)
@given(
    cx=coords,
    cy=coords,
    psi=angles,
    length=obs_len,
    width=obs_wid,
    front=ego_front,
    rear=ego_rear,
    half_w=ego_half_w,
    theta=st.floats(0.0, HEADING_MAX),
    margin=st.floats(0.0, 1.0),
    radius=st.floats(0.0, 80.0),
    lat_w=st.floats(0.5, 10.0),
    side=st.sampled_from([1, -1]),
    fcc=st.booleans(),
    b3=st.floats(-12.0, 12.0),
    t_line=st.floats(-80.0, 80.0),
    depth=st.floats(1e-6, 5.0),
    phi=st.floats(-1.0, 1.0),
)
def test_collision_rows_with_displaced_p3_exclude_the_footprint(
    cx, cy, psi, length, width, front, rear, half_w, theta, margin, radius, lat_w, side, fcc, b3, t_line, depth, phi
):
    """The vectorised FCC/RCC rows with P3 given explicitly, displaced laterally by b3 from the
    obstacle's axis (the planner puts P3 on the obstacle's lane line along the curve, R^2 / (2 R_c)
    off the axis: 1.4 m for R = 46 m on R_c = 750 m, up to 12 m on tight curves, either side, so
    also beyond h_across towards the passing side), keep the property of the test above: every
    point inside puts the ego footprint strictly clear of the obstacle."""
    along, across = ego_extent(front, rear, half_w, theta)
    geo = inflate(cx, cy, psi, length, width, along, across, margin)
    c, s = math.cos(psi), math.sin(psi)
    r = max(radius, geo.half_along_m + 0.5)
    sign = -1.0 if fcc else 1.0
    p3x, p3y = cx + sign * r * c - b3 * s, cy + sign * r * s + b3 * c
    ax, ay, b = collision_rows(
        np.array([cx]),
        np.array([cy]),
        np.array([psi]),
        np.array([geo.half_along_m]),
        np.array([geo.half_across_m]),
        side,
        np.array([fcc]),
        np.array([radius]),
        lat_w,
        np.array([p3x]),
        np.array([p3y]),
    )
    ax, ay, b = float(ax[0]), float(ay[0]), float(b[0])
    assert ax * p3x + ay * p3y == pytest.approx(b, abs=1e-9 * 300)  # the line passes through P3
    zx, zy = _line_point(ax, ay, b, cx, cy, t_line, depth)
    gap = _gap(zx, zy, psi + phi * theta, front, rear, half_w, cx, cy, psi, length, width)
    assert gap > 0.0


def test_collision_rows_match_collision_halfplane():
    """Without an explicit P3 the vectorised rows equal collision_halfplane's FCC and RCC lines
    (same normal and offset to 1e-12), element by element."""
    geos = [inflate(3.0, -2.0, 0.4, 4.5, 1.8, 2.5, 1.2, 0.3), inflate(-50.0, 10.0, -2.0, 12.0, 2.5, 2.2, 0.9, 0.0)]
    for side in (1, -1):
        for fcc in (True, False):
            ax, ay, b = collision_rows(
                np.array([g.cx for g in geos]),
                np.array([g.cy for g in geos]),
                np.array([g.psi for g in geos]),
                np.array([g.half_along_m for g in geos]),
                np.array([g.half_across_m for g in geos]),
                side,
                np.array([fcc, fcc]),
                np.array([30.0, 5.0]),
                3.0,
            )
            for i, g in enumerate(geos):
                hp = collision_halfplane(g, side, "fcc" if fcc else "rcc", [30.0, 5.0][i], 3.0)
                assert (hp.ax, hp.ay, hp.b) == pytest.approx((ax[i], ay[i], b[i]), abs=1e-12)


def test_collision_rows_p3_displaced_beyond_half_across_towards_passing_side():
    """Minimal case found by the property test above when b3 may exceed h_across (tight curves:
    b3 = R^2 / (2 R_c)): obstacle 3 x 2 m at the origin, ego 4 x 1.5 m with the CG in the middle,
    no heading, no margin; RCC, pass left, P3 4 m ahead and 2 m to the left (h_across = 1.75 m),
    W = 0.5 m. A point 1 m inside the half-plane, level with the obstacle's centre, must put the
    ego clear of the obstacle."""
    front = rear = 2.0
    half_w = 0.75
    along, across = ego_extent(front, rear, half_w, 0.0)
    geo = inflate(0.0, 0.0, 0.0, 3.0, 2.0, along, across, 0.0)
    ax, ay, b = collision_rows(
        np.array([0.0]),
        np.array([0.0]),
        np.array([0.0]),
        np.array([geo.half_along_m]),
        np.array([geo.half_across_m]),
        1,
        np.array([False]),
        np.array([0.0]),
        0.5,
        np.array([4.0]),
        np.array([2.0]),
    )
    zx, zy = _line_point(float(ax[0]), float(ay[0]), float(b[0]), 0.0, 0.0, 0.0, 1.0)
    assert _gap(zx, zy, 0.0, front, rear, half_w, 0.0, 0.0, 0.0, 3.0, 2.0) > 0.0


@settings(max_examples=200, deadline=None)
@given(
    xr=coords,
    yr=coords,
    psi=angles,
    obs_ey=st.floats(-10.0, 10.0),
    side=st.sampled_from([1, -1]),
    hc=st.floats(0.5, 5.0),
    e_y=st.floats(-15.0, 15.0),
    along=st.floats(-50.0, 50.0),
)
def test_side_rows_are_the_lateral_offset_rule_in_road_coordinates(xr, yr, psi, obs_ey, side, hc, e_y, along):
    """The planner's "side" row at a step, for the reference pose (x_ref, y_ref, psi_ref) at the ego's
    predicted arc length: at a point with lateral offset e_y from that reference point (anywhere along
    the tangent) its violation is side (e_y,obs - e_y) + h_across, i.e. the row holds exactly when
    side (e_y - e_y,obs) >= h_across. Two steps at once (the planner's (obstacles, steps) arrays):
    the second one at the mirrored pose, the same property. Tolerance 1e-9 m x 300 m (rounding)."""
    pose = np.array([xr, -xr]), np.array([yr, -yr]), np.array([psi, psi + math.pi])
    r = side_rows(*pose, np.full(2, obs_ey), np.full(2, float(side)), np.full(2, hc))
    for k in range(2):
        x0, y0, p0 = pose[0][k], pose[1][k], pose[2][k]
        px = x0 - e_y * math.sin(p0) + along * math.cos(p0)
        py = y0 + e_y * math.cos(p0) + along * math.sin(p0)
        value = r.ax[k] * px + r.ay[k] * py - r.b[k]
        assert value == pytest.approx(side * (obs_ey - e_y) + hc, abs=1e-9 * 300)
    # active while closer along the road than h_along (4 m) plus the follower's clearance: 2 m with the ego
    # behind (gap < 0), 1 m with the ego ahead
    gap = np.array([-5.9, -6.1, 4.9, 5.1])
    assert side_active(gap, np.full(4, 4.0), 2.0, 1.0).tolist() == [True, False, True, False]


@settings(max_examples=200, deadline=None)
@given(
    s_obs=st.floats(-100.0, 100.0),
    radius=st.floats(0.0, 80.0),
    half_along=st.floats(0.5, 12.0),
    psi=angles,
    lateral=st.floats(-10.0, 10.0),
    ahead=st.floats(-50.0, 50.0),
)
def test_behind_rows_stop_the_ego_max_r_h_along_behind_the_obstacle(s_obs, radius, half_along, psi, lateral, ahead):
    """On a straight road with heading psi: the behind line sits max(R, h_along) behind the obstacle's
    centre along the road, across the road; a point `ahead` metres along the road past the line (any
    lateral offset) violates it by exactly `ahead`. Tolerance 1e-9 m x 300 m."""
    s_line = behind_arcs(np.array([s_obs]), np.array([radius]), np.array([half_along]))
    assert s_line[0] == pytest.approx(s_obs - max(radius, half_along), abs=1e-12)
    c, s = math.cos(psi), math.sin(psi)
    r = behind_rows(s_line * c, s_line * s, np.array([psi]))
    px = (s_line[0] + ahead) * c - lateral * s
    py = (s_line[0] + ahead) * s + lateral * c
    assert r.ax[0] * px + r.ay[0] * py - r.b[0] == pytest.approx(ahead, abs=1e-9 * 300)


def test_planner_p3_on_a_straight_road_is_collision_rows_default_p3():
    """The planner puts P3 at p3_arcs (R behind the obstacle's centre for FCC, ahead for RCC) on the
    obstacle's lane line; on a straight road along the obstacle's axis that is the P3 of collision_rows'
    default (the one the footprint property tests above check) whenever R >= h_along + 0.5: the same
    rows to 1e-9."""
    cx, cy, psi = np.array([30.0, -20.0]), np.array([4.0, 1.0]), np.array([0.3, -2.5])
    ha, hc = np.array([4.75, 8.5]), np.array([2.1, 2.6])
    radius, fcc = np.array([46.0, 9.0]), np.array([True, False])
    for side in (1, -1):
        along = p3_arcs(np.zeros(2), radius, fcc)  # along the axis, from the centre
        p3x, p3y = cx + along * np.cos(psi), cy + along * np.sin(psi)
        explicit = collision_rows(cx, cy, psi, ha, hc, side, fcc, radius, 3.0, p3x, p3y)
        default = collision_rows(cx, cy, psi, ha, hc, side, fcc, radius, 3.0)
        for a, b in zip(explicit, default, strict=True):
            assert a == pytest.approx(b, abs=1e-9)


def test_ego_extent_holds_the_rotated_footprint_within_the_planner_cap():
    """For the default vehicle and every heading |phi| <= theta <= the planner's cap (0.2 rad),
    the footprint rotated about the CG, and reflected (front/rear reach max(front, rear)), lies
    inside the returned (along, across) box. Tolerance 1e-12 m (rounding)."""
    veh = VehicleParams()
    front, rear, half_w = veh.cg_to_front_bumper_m, veh.length_m - veh.cg_to_front_bumper_m, 0.5 * veh.width_m
    for theta in np.linspace(0.0, HEADING_CAP, 9):
        along, across = ego_extent(front, rear, half_w, theta)
        for phi in np.linspace(-theta, theta, 41):
            fp = footprint(0.0, 0.0, phi, front + rear, 2 * half_w, 0.5 * (front - rear))
            assert np.max(np.abs(fp[:, 0])) <= along + 1e-12
            assert np.max(np.abs(fp[:, 1])) <= across + 1e-12
    assert ego_extent(front, rear, half_w, 0.0) == pytest.approx((max(front, rear), half_w), abs=1e-12)


def test_ego_extent_holds_the_rotated_footprint_for_larger_headings():
    """The same box property for the default vehicle at theta = 0.5 rad (allowed by
    MPCParams.max_planning_heading_rad <= 1.0): the corner of the footprint rotated by
    phi = atan(half_w / reach) ~ 0.36 rad reaches sqrt(reach^2 + half_w^2) along."""
    veh = VehicleParams()
    front, rear, half_w = veh.cg_to_front_bumper_m, veh.length_m - veh.cg_to_front_bumper_m, 0.5 * veh.width_m
    theta = 0.5
    along, across = ego_extent(front, rear, half_w, theta)
    for phi in np.linspace(-theta, theta, 101):
        fp = footprint(0.0, 0.0, phi, front + rear, 2 * half_w, 0.5 * (front - rear))
        assert np.max(np.abs(fp[:, 0])) <= along + 1e-12
        assert np.max(np.abs(fp[:, 1])) <= across + 1e-12


def test_step_mode_and_safety_radius():
    """FCC while the ego's CG is behind the obstacle's centre, RCC once past; side/behind kept.
    The safety radius is max(v_ego, v_obs, 0) t + L + l_r (exact arithmetic, 1e-12)."""
    s_obs = 10.0  # along the road; step_mode takes the ego's arc length minus the obstacle's
    assert step_mode(5.0 - s_obs, "fcc") == "fcc"
    assert step_mode(15.0 - s_obs, "fcc") == "rcc"
    assert step_mode(15.0 - s_obs, "side") == "side"
    assert step_mode(15.0 - s_obs, "behind") == "behind"
    assert fcc_steps(np.array([-5.0, -1e-12, 0.0, 5.0])).tolist() == [True, True, False, False]
    assert safety_radius(20.0, 5.0, 1.8, 4.5, 1.7) == pytest.approx(20.0 * 1.8 + 6.2, abs=1e-12)
    assert safety_radius(5.0, 25.0, 1.8, 4.5, 1.7) == pytest.approx(25.0 * 1.8 + 6.2, abs=1e-12)
    assert safety_radius(-3.0, -1.0, 1.8, 4.5, 1.7) == pytest.approx(6.2, abs=1e-12)


# ---------------------------------------------------------------------------------- passing side

# Two 5 m lanes, the ego in the right one at e_y = 0 (the demo's road): edges at +7.5 and -2.5 m.
EGO_W, MARGIN = 1.8, 0.3
HALF_ACROSS = 0.5 * 1.8 + 0.5 * EGO_W + MARGIN  # obstacle half width + ego half width + margin, no heading


def _side(ego_ey, obs_ey, left=7.5, right=-2.5, blocked=(), previous=None, obs_w=1.8):
    return choose_side(ego_ey, obs_ey, obs_w, HALF_ACROSS, left, right, EGO_W, MARGIN, list(blocked), previous)


@pytest.mark.parametrize("ego_ey, obs_ey, side", [(0.0, 5.0, -1), (5.0, 0.0, 1), (0.4, 5.3, -1), (-0.2, -5.0, 1)])
def test_obstacle_in_adjacent_lane_keeps_the_ego_on_its_own_side(ego_ey, obs_ey, side):
    """An obstacle in the adjacent lane (5 m away) is laterally clear: mode "side" with the side
    the ego is already on (never across the obstacle), whatever the room beyond it."""
    dec = _side(ego_ey, obs_ey, left=12.5, right=-7.5)
    assert dec == SideDecision(side, "side")
    # the side half-plane of that decision contains the ego and excludes the obstacle's centre
    geo = inflate(0.0, obs_ey, 0.0, 4.5, 1.8, 2.4, 0.5 * EGO_W, MARGIN)
    hp = collision_halfplane(geo, dec.side, "side", 40.0, 3.0)
    assert hp.contains(0.0, ego_ey) and not hp.contains(0.0, obs_ey)


def test_same_lane_obstacle_passed_on_the_left_when_there_is_room():
    """A same-lane obstacle (lateral overlap) with the left lane free: pass it on the left (fcc),
    also when the right has room too (left first, the paper's overtaking manoeuvre)."""
    assert _side(0.0, 0.3) == SideDecision(1, "fcc")
    assert _side(0.0, -0.3, right=-12.5) == SideDecision(1, "fcc")


def test_left_blocked_picks_right_if_room_else_behind():
    """With the left blocked by another obstacle (interval 1.5 .. 7.5 m), pass on the right if
    the right has the ego width + 2 margins (2.4 m), else stay behind. A gap between the two
    obstacles that fits the ego counts as room (4.1 m blocker edge vs 1.2 m: 2.9 m >= 2.4 m), a
    gap that does not (1.5 m vs 1.2 m) does not."""
    assert _side(0.0, 0.3, right=-7.5, blocked=[(1.5, 7.5)]) == SideDecision(-1, "fcc")
    dec = _side(0.0, 0.3, right=-2.5, blocked=[(1.5, 7.5)])
    assert dec.mode == "behind"
    assert _side(0.0, 0.3, blocked=[(4.1, 5.9)]) == SideDecision(1, "fcc")
    assert _side(0.0, 0.3, blocked=[(1.5, 3.3), (3.5, 7.5)]).mode == "behind"


def test_previous_decision_is_sticky():
    """A pass under way keeps its side: right chosen before, both sides free now -> right; also
    once the ego is laterally clear on that side (it does not switch to "side" half way).
    A previous "side" decision is not sticky: it is re-derived from the geometry."""
    prev = SideDecision(-1, "fcc")
    assert _side(0.0, 0.3, right=-7.5, previous=prev) == prev
    assert _side(-2.5, 0.3, right=-7.5, previous=prev) == prev
    assert _side(0.0, 0.3, previous=SideDecision(-1, "side")) == SideDecision(1, "fcc")


def test_sticky_decision_never_sends_the_ego_across_the_obstacle():
    """The ego was passing on the left (+1, fcc) but the obstacle has moved left past it: the ego
    is now 3 m to the obstacle's right, laterally clear. Rule 1 of the module ("never across the
    obstacle") requires side -1 now; the sticky rule is meant against chatter only."""
    dec = _side(0.0, 3.0, right=-7.5, previous=SideDecision(1, "fcc"))
    assert dec.side == -1


def test_follower_in_the_ego_lane_adds_no_constraint():
    """Rule 5: a vehicle behind the ego and overlapping it laterally, which the ego is not passing, is a
    follower: mode "follower" (no half-plane). The same vehicle ahead is passed ("fcc"), and a pass
    under way stays sticky after the ego has gone by (RCC keeps the ego clear while it returns)."""
    args = dict(
        obs_width_m=1.8, half_across_m=2.1, left_edge_ey_m=7.5, right_edge_ey_m=-2.5, ego_width_m=1.8, margin_m=0.3
    )
    dec = choose_side(0.0, 0.2, obstacle_behind=True, **args)
    assert dec.mode == "follower"
    ahead = choose_side(0.0, 0.2, obstacle_behind=False, **args)
    assert ahead == SideDecision(1, "fcc")
    assert choose_side(1.0, 0.2, previous=ahead, obstacle_behind=True, **args) == ahead
