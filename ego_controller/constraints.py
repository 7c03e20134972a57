"""Convex (affine) constraints on the ego's centre of gravity: the array builders the planner calls.

Every constraint is a half-plane  ax * x + ay * y <= b  in whatever Cartesian frame its
inputs are given in (the planner works in a road-aligned local frame). The paper writes its
lines in slope form (m x - y + c  < 0, labels "equation upper", "equation lower", "equation FCC",
"equation RCC"); the normal form used here is the same line without the singularity at
vertical slopes.

The builders (`road_rows`, `side_rows`, `behind_rows`, `collision_rows`, with `ego_extent`,
`inflated_extents`, `fcc_steps`, `p3_arcs`, `behind_arcs`, `side_active`) work elementwise on arrays:
the planner calls them on (steps) or (obstacles, steps) arrays, and its half-planes are exactly
their results. Lines that follow the road are built in road coordinates (arc length s along the
reference, lateral offset e_y, left positive), so that they bend with the curve. `road_halfplanes`
and `collision_halfplane` are scalar conveniences over the same builders (one step, a straight
road along the obstacle's axis) for tests and plots.

What must stay clear is the ego's footprint, not only its CG: every half-plane is shifted by
the ego's extent (half width, and its length times the sine of its heading relative to the line),
see `ego_extent`.

Passing-side rule (`choose_side`, documented in docs/planner.md): for each obstacle,
1. an obstacle already laterally clear of the ego (lateral offset between them, measured across
   the road, larger than the inflated half-widths) keeps the ego on its own side: a "side"
   half-plane parallel to the road at the ego (`side_rows`) pushes the ego back into its own lane,
   never across the obstacle;
2. an obstacle overlapping the ego laterally (e.g. in the ego's lane) is passed on the side
   with room for the ego's footprint plus margins, left first when both sides have room
   (the paper's overtaking manoeuvre), right otherwise; FCC applies while the ego is behind
   it, RCC once the ego's CG has passed its centre;
3. when neither side has room, the ego must stay behind it ("behind" half-plane at the
   safety distance): the region stays non-empty and the planner brakes in its lane;
4. a decision is sticky per obstacle id (hysteresis), so the side does not chatter;
5. a vehicle behind the ego and overlapping it laterally (a follower in its lane) that the ego is
   not passing adds no constraint: keeping its distance is the follower's duty;
6. the room check of rule 2 counts, besides the vehicles near the obstacle, those coming up from
   behind that would reach the ego while it is beside the obstacle (`closing_from_behind`): swerving
   in front of a faster car in the target lane is not room;
7. a lead in the ego's lane that is not slower than the ego (a faster car cutting in inside the
   safety radius) is followed, not passed: "behind" at the distance it had when this began, never
   closer, growing back to R as it pulls away (the planner keeps that distance per id). Without it
   the plan swerves out of an FCC circle it cannot leave by braking, into the next lane.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal, NamedTuple, TypeVar

import numpy as np
import numpy.typing as npt

Side = Literal[1, -1]  # +1: the ego passes on the obstacle's left, -1: on its right
Mode = Literal["fcc", "rcc", "side", "behind", "follower"]
FloatOrArray = TypeVar("FloatOrArray", float, np.ndarray)  # scalar in, scalar out; array in, array out


@dataclass(frozen=True)
class HalfPlane:
    """ax * x + ay * y <= b [m]; `kind` names its origin for logs and plots."""

    ax: float
    ay: float
    b: float
    kind: str = ""

    def value(self, x: float, y: float) -> float:
        """Signed violation: <= 0 inside the half-plane."""
        return self.ax * x + self.ay * y - self.b

    def contains(self, x: float, y: float, tol: float = 1e-9) -> bool:
        return self.value(x, y) <= tol


class Rows(NamedTuple):
    """Half-planes ax * x + ay * y <= b, elementwise over arrays of one shape (or broadcastable ones)."""

    ax: np.ndarray
    ay: np.ndarray
    b: np.ndarray


# ---------------------------------------------------------------------------------- the ego's footprint


def box_extent(a: float, b: float, th: FloatOrArray) -> FloatOrArray:
    """max over |phi| <= th of a cos(phi) + b sin(phi) (a, b >= 0, th >= 0): the value at th until th
    reaches atan(b / a), where the maximum sqrt(a^2 + b^2) is attained. Works on floats and arrays."""
    phi = np.minimum(th, math.atan2(b, a))
    return a * np.cos(phi) + b * np.sin(phi)


def ego_extent(
    front_m: float, rear_m: float, half_width_m: float, rel_heading_rad: FloatOrArray
) -> tuple[FloatOrArray, FloatOrArray]:
    """Half-extents (along, across) of the axis-aligned box that holds the ego footprint, reflected
    about its CG, for any relative heading up to |rel_heading_rad| [m] (floats or arrays of headings).

    The footprint reaches front_m ahead of and rear_m behind the CG; the box uses the longer of the
    two on both sides (the constraint does not know in advance which end faces the obstacle)."""
    th = np.minimum(np.abs(rel_heading_rad), math.pi / 2)
    reach = max(front_m, rear_m)
    return box_extent(reach, half_width_m, th), box_extent(half_width_m, reach, th)


def inflated_extents(
    half_length_m: FloatOrArray,
    half_width_m: FloatOrArray,
    ego_along_m: FloatOrArray,
    ego_across_m: FloatOrArray,
    lateral_margin_m: float,
) -> tuple[FloatOrArray, FloatOrArray]:
    """(h_along, h_across) [m]: an obstacle's half length plus the ego's along extent, its half width
    plus the ego's across extent and the lateral margin: the box the ego's CG must stay out of."""
    return half_length_m + ego_along_m, half_width_m + ego_across_m + lateral_margin_m


# ---------------------------------------------------------------------------------- road


def road_rows(
    x_ref: np.ndarray,
    y_ref: np.ndarray,
    psi_ref: np.ndarray,
    left_width_m: np.ndarray,
    right_width_m: np.ndarray,
    ego_half_extent_m: np.ndarray,
    margin_m: float,
) -> tuple[Rows, Rows]:
    """The virtual straight road at each prediction step (paper labels "upper", "equation upper",
    "lower", "equation lower"): (left, right) rows. A line through P1 on the left (outer) edge and one
    through P2 on the right (inner) edge, both with the slope psi_ref of the reference at that step,
    moved inwards by the ego's lateral extent and a margin so that the whole footprint stays on the
    road: n.(z - P1) <= 0 and n.(z - P2) >= 0 with n the reference's left normal."""
    nx, ny = -np.sin(psi_ref), np.cos(psi_ref)
    dl = left_width_m - ego_half_extent_m - margin_m
    dr = right_width_m - ego_half_extent_m - margin_m
    left = Rows(nx, ny, nx * (x_ref + dl * nx) + ny * (y_ref + dl * ny))
    right = Rows(-nx, -ny, -(nx * (x_ref - dr * nx) + ny * (y_ref - dr * ny)))
    return left, right


def road_halfplanes(
    x_ref: float,
    y_ref: float,
    psi_ref: float,
    left_width_m: float,
    right_width_m: float,
    ego_half_extent_m: float,
    margin_m: float = 0.0,
) -> tuple[HalfPlane, HalfPlane]:
    """`road_rows` at one prediction step, as half-planes."""
    one = np.array
    left, right = road_rows(
        one([x_ref]),
        one([y_ref]),
        one([psi_ref]),
        one([left_width_m]),
        one([right_width_m]),
        one([ego_half_extent_m]),
        margin_m,
    )
    return (
        HalfPlane(float(left.ax[0]), float(left.ay[0]), float(left.b[0]), "road_left"),
        HalfPlane(float(right.ax[0]), float(right.ay[0]), float(right.b[0]), "road_right"),
    )


# ---------------------------------------------------------------------------------- obstacles


def side_rows(
    x_ref: np.ndarray,
    y_ref: np.ndarray,
    psi_ref: np.ndarray,
    obs_ey_m: np.ndarray,
    side: np.ndarray,
    half_across_m: np.ndarray,
) -> Rows:
    """ "side" (the obstacle is laterally clear: keep the ego on its own side), in road coordinates:
    side * (e_y,ego - e_y,obs) >= h_across, linearised at the ego's predicted arc length, i.e. the line
    parallel to the reference there (pose x_ref, y_ref, psi_ref of the reference at the ego's step) at
    the lateral offset e_y,obs + side h_across. The obstacle keeps its e_y over the horizon (it moves
    along its lane); where it is along the road enters through `side_active`."""
    nx, ny = -np.sin(psi_ref), np.cos(psi_ref)
    ms = -side
    off = obs_ey_m + side * half_across_m
    qx, qy = x_ref + off * nx, y_ref + off * ny
    return Rows(ms * nx, ms * ny, ms * (nx * qx + ny * qy))


def side_active(gap_s_m: np.ndarray, radius_m: np.ndarray, half_along_m: np.ndarray) -> np.ndarray:
    """The steps at which a "side" row holds: the ego within R + h_along of the obstacle along the road
    (gap_s: the ego's arc length minus the obstacle's)."""
    return np.abs(gap_s_m) <= radius_m + half_along_m


def behind_arcs(s_obs_m: np.ndarray, radius_m: np.ndarray, half_along_m: np.ndarray) -> np.ndarray:
    """Arc lengths of the "behind" lines (no room to pass: stay behind): max(R, h_along) behind the
    obstacle's centre along the road."""
    return s_obs_m - np.maximum(radius_m, half_along_m)


def behind_rows(x_line: np.ndarray, y_line: np.ndarray, psi_line: np.ndarray) -> Rows:
    """ "behind": the line across the road through the reference point (x_line, y_line) at a
    `behind_arcs` arc length, psi_line the reference's heading there: t.(z - p) <= 0, t the tangent."""
    tx, ty = np.cos(psi_line), np.sin(psi_line)
    return Rows(tx, ty, tx * x_line + ty * y_line)


def fcc_steps(gap_s_m: np.ndarray) -> np.ndarray:
    """FCC at the steps where the ego's CG is behind the obstacle's centre along the road (gap_s < 0:
    the ego's arc length minus the obstacle's), RCC once it has passed (paper, section "Collision
    Avoidance Constraints")."""
    return gap_s_m < 0.0


def p3_arcs(s_obs_m: np.ndarray, radius_m: np.ndarray, is_fcc: np.ndarray) -> np.ndarray:
    """Arc lengths of P3 (labels "first-point" ..): R behind the obstacle's centre along the road (FCC),
    R ahead of it (RCC). The planner puts P3 on the obstacle's lane line there (`collision_rows`)."""
    return s_obs_m + np.where(is_fcc, -radius_m, radius_m)


def safety_radius(v_ego_mps: float, v_obs_mps: float, t_gap_s: float, lead_length_m: float, lead_lr_m: float) -> float:
    """Radius of the FCC/RCC circle: L_x + l_rL with L_x = v_x t + L_c (paper, after label
    "first-point"). The speed is the faster of the two so that a vehicle closing in from behind
    gets the same margin as one being approached."""
    return max(v_ego_mps, v_obs_mps, 0.0) * t_gap_s + lead_length_m + lead_lr_m


def closing_from_behind(
    s_other_m: float,
    v_other_mps: float,
    len_other_m: float,
    s_ego_m: float,
    v_ego_mps: float,
    len_ego_m: float,
    s_target_m: float,
    v_target_mps: float,
    radius_m: float,
    headway_s: float,
    window_max_s: float,
    window_min_s: float,
) -> bool:
    """Rule 6: does a vehicle behind the ego (arc length s_other < s_ego) reach it while the ego passes the
    target? The pass lasts until the ego is radius_m past the target, T = (s_target - s_ego + R) /
    (v_ego - v_target), within [window_min_s, window_max_s]; the other vehicle reaches the ego when the
    bumper gap s_ego - s_other - (len_ego + len_other)/2 is at most what it closes in T plus a headway of
    its own speed (it should not have to brake hard for the ego cutting in)."""
    if s_other_m >= s_ego_m:
        return False
    t_pass = (s_target_m - s_ego_m + radius_m) / max(v_ego_mps - v_target_mps, 1.0)
    t_pass = min(max(t_pass, window_min_s), window_max_s)
    gap = s_ego_m - s_other_m - 0.5 * (len_ego_m + len_other_m)
    return gap < max(v_other_mps - v_ego_mps, 0.0) * t_pass + headway_s * max(v_other_mps, 0.0)


def collision_rows(
    cx: np.ndarray,
    cy: np.ndarray,
    psi: np.ndarray,
    half_along: np.ndarray,
    half_across: np.ndarray,
    side: npt.ArrayLike,
    is_fcc: np.ndarray,
    radius_m: np.ndarray,
    lateral_w_m: float,
    p3x: np.ndarray | None = None,
    p3y: np.ndarray | None = None,
) -> Rows:
    """FCC/RCC rows for arrays of obstacle poses (one per prediction step and obstacle).

    FCC (labels "first-point" .. "equation FCC"): the line through P3, at distance radius_m behind the
    obstacle's centre, and P4, on its lateral axis at distance W on the passing side. RCC ("equation
    RCC"): the same with P3 ahead of the centre. The safe side is the one away from the centre, so the
    whole inflated footprint lies on the excluded side.

    p3x, p3y: P3 given explicitly (the planner puts it on the obstacle's lane line, R behind /
    ahead along the curved road (`p3_arcs`), instead of on the obstacle's straight axis, which on a
    curve of radius R_c deviates from the lane by R^2 / (2 R_c): 1.4 m for R = 46 m on R_c = 750 m);
    without them P3 is on the axis at max(R, h_along + 0.5).
    W is raised so that the line clears the inflated box's outer corner: with P3 at (-r3, b3) in
    the obstacle's frame (FCC; RCC mirrored) the line through P3 and (0, side W) passes outside
    (-h_along, side h_across) when side W >= side b3 + (h_across - side b3) r3 / (r3 - h_along), and
    outside (+h_along, side h_across) when side W >= side b3 + (h_across - side b3) r3 / (r3 + h_along)."""
    c, s = np.cos(psi), np.sin(psi)
    if p3x is None or p3y is None:
        sign = np.where(is_fcc, -1.0, 1.0)
        r = np.maximum(radius_m, half_along + 0.5)
        p3x, p3y = cx + sign * r * c, cy + sign * r * s
    dx, dy = p3x - cx, p3y - cy
    r3 = np.maximum(np.abs(c * dx + s * dy), half_along + 0.5)  # distance of P3 along the axis
    b3 = side * (-s * dx + c * dy)  # lateral offset of P3 towards the passing side
    # both outer corners (near and far end of the box) must lie on the excluded side; the far one
    # binds when P3 is already displaced beyond h_across towards the passing side (tight curves)
    t = (half_across - b3) * r3
    w = np.maximum(lateral_w_m, np.maximum(b3 + t / (r3 - half_along), b3 + t / (r3 + half_along)))
    sw = side * w
    p4x, p4y = cx - sw * s, cy + sw * c
    nx, ny = p4y - p3y, -(p4x - p3x)
    # orient the normal towards the centre: flip where n.(c - P3) < 0, i.e. n.(P3 - c) > 0 (exactly the
    # same test: IEEE negation commutes with the products and the sum)
    sgn = np.where(nx * dx + ny * dy > 0.0, -1.0, 1.0)
    nx, ny = nx * sgn, ny * sgn
    norm = np.hypot(nx, ny)
    nx, ny = nx / norm, ny / norm
    return Rows(nx, ny, nx * p3x + ny * p3y)


# ---------------------------------------------------------------------------------- one obstacle, one step


@dataclass(frozen=True)
class ObstacleGeometry:
    """An obstacle's pose at one prediction step and the inflated half-extents around it [m]."""

    cx: float
    cy: float
    psi: float
    half_along_m: float  # obstacle half length + ego reach
    half_across_m: float  # obstacle half width + ego half width (+ heading term) + lateral margin


def inflate(
    cx: float,
    cy: float,
    psi: float,
    length_m: float,
    width_m: float,
    ego_along_m: float,
    ego_across_m: float,
    lateral_margin_m: float,
) -> ObstacleGeometry:
    """The obstacle's pose with `inflated_extents` of its length and width."""
    ha, hc = inflated_extents(0.5 * length_m, 0.5 * width_m, ego_along_m, ego_across_m, lateral_margin_m)
    return ObstacleGeometry(cx, cy, psi, ha, hc)


def collision_halfplane(
    geo: ObstacleGeometry, side: Side, mode: Mode, radius_m: float, lateral_w_m: float
) -> HalfPlane:
    """FCC / RCC / side / behind half-plane of one obstacle at one prediction step, built by the planner's
    row builders on a straight road along the obstacle's axis through its centre (e_y,obs = 0, the
    obstacle parallel to the road; on such a road the planner's lines are these).

    fcc / rcc: `collision_rows` with P3 on the axis. side: `side_rows`, the line parallel to the axis
    at h_across on the passing side (obstacle laterally clear: keep the ego on its own side). behind:
    `behind_rows` at `behind_arcs`, the line across the axis at max(radius_m, h_along) behind the
    centre (no room to pass: stay behind it).
    """
    one = np.array
    if mode == "side":
        r = side_rows(one([geo.cx]), one([geo.cy]), one([geo.psi]), one([0.0]), one([side]), one([geo.half_across_m]))
    elif mode == "behind":
        back = behind_arcs(one([0.0]), one([radius_m]), one([geo.half_along_m]))
        c, s = math.cos(geo.psi), math.sin(geo.psi)
        r = behind_rows(geo.cx + back * c, geo.cy + back * s, one([geo.psi]))
    else:
        r = collision_rows(
            one([geo.cx]),
            one([geo.cy]),
            one([geo.psi]),
            one([geo.half_along_m]),
            one([geo.half_across_m]),
            side,
            one([mode == "fcc"]),
            one([radius_m]),
            lateral_w_m,
        )
    return HalfPlane(float(r.ax[0]), float(r.ay[0]), float(r.b[0]), mode)


def step_mode(gap_s_m: float, base: Mode) -> Mode:
    """`fcc_steps` for one step: "fcc" while the ego's CG is behind the obstacle's centre along the road
    (gap_s, the ego's arc length minus the obstacle's, < 0), "rcc" once it has passed; side/behind kept."""
    if base in ("side", "behind"):
        return base
    return "fcc" if fcc_steps(np.array([gap_s_m]))[0] else "rcc"


# ---------------------------------------------------------------------------------- passing side


@dataclass(frozen=True)
class SideDecision:
    side: Side
    mode: Mode  # "fcc" (pass, FCC/RCC by position), "side" (stay clear) or "behind" (no room)


def choose_side(
    ego_ey_m: float,
    obs_ey_m: float,
    obs_width_m: float,
    half_across_m: float,
    left_edge_ey_m: float,
    right_edge_ey_m: float,
    ego_width_m: float,
    margin_m: float,
    blocked: Sequence[tuple[float, float]] = (),
    previous: SideDecision | None = None,
    obstacle_behind: bool = False,
) -> SideDecision:
    """The passing-side rule of this module's docstring, in road coordinates (e_y, left positive).

    left_edge_ey_m / right_edge_ey_m: the road edges' e_y at the obstacle (right one negative).
    blocked: (e_y_min, e_y_max) intervals occupied by other obstacles near the same s.
    obstacle_behind: its centre is behind the ego's CG along the road.
    Returns the side and whether to pass (fcc), stay clear (side), stay behind (behind), or nothing
    (follower: a vehicle behind the ego in its lane that the ego is not passing)."""
    need = ego_width_m + 2.0 * margin_m
    d = ego_ey_m - obs_ey_m
    # a pass under way is sticky, unless the ego has ended up clear on the obstacle's other side
    sticky = previous is not None and previous.mode == "fcc" and previous.side * d > -half_across_m
    if obstacle_behind and not sticky and abs(d) < half_across_m:
        # rule 5: a follower in the ego's lane is not the ego's to avoid (it keeps its own distance:
        # SUMO's drivers brake for the ego); an RCC for it would push the ego out of its lane
        return SideDecision(1 if d >= 0 else -1, "follower")
    if not sticky:
        if abs(d) >= half_across_m:
            side: Side = 1 if d > 0 else -1
            return SideDecision(side, "side")

    def room(side: Side) -> float:
        if side > 0:
            lo, hi = obs_ey_m + 0.5 * obs_width_m, left_edge_ey_m
        else:
            lo, hi = right_edge_ey_m, obs_ey_m - 0.5 * obs_width_m
        best, start = 0.0, lo
        for a, b in sorted(blocked):
            if b <= start or a >= hi:
                continue
            best = max(best, a - start)
            start = max(start, b)
        return max(best, hi - start)

    sides: tuple[Side, Side] = (1, -1)
    fits = {sd: room(sd) >= need for sd in sides}
    if previous is not None and sticky and (fits[previous.side] or previous.side * d >= half_across_m):
        return previous  # sticky: an overtaking manoeuvre under way keeps its side
    for sd in sides:
        if fits[sd]:
            return SideDecision(sd, "fcc")
    return SideDecision(1 if room(1) >= room(-1) else -1, "behind")
