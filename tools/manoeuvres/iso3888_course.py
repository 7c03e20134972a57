"""The ISO 3888-2:2011 double lane change (obstacle avoidance) course and the line through it.

The cone corridor for a vehicle's width (`iso3888_2_course`, `cones`: the cones stand outside the track
limits, which are tangential to their bases, 4.2), the free space around it (`corridor`), the line with
the least peak curvature through it (`best_line`, a linear programme) and the planner's line for a
speed profile (`course_plan`: 0.9 g over section 1's straight first metres, then 0.5 g to the course
speed; `course_line`: the line with the least peak share of friction along that profile whose footprint,
turned by the steady-state side slip, its corners where they are, keeps ISO_CLEARANCE_M from the limits).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from ecas.ego_controller.params import G_MPS2, KMH, TyreParams, VehicleParams

RUN_UP_M = 60.0  # m of straight before section 1 where the closed loop starts
ISO_CLEARANCE_M = 0.02  # best_line's clearance to the track limits for the planner's reference (margin for tracking)
# best_line's curvature rate for the planner: what the steering follows at this rate [rad/s] (below the
# actuator's 0.6 rad/s slew, which also has to carry the corrections), delta' / (L v) per metre at the course speed
ISO_LINE_STEER_RATE_RADPS = 0.45
# brake_in_course (course_plan): from the entry gate brake at ISO_HARD_BRAKE_G mu g over ISO_HARD_BRAKE_M (section
# 1 is straight there), then at ISO_BRAKE_G mu g to the course speed: the highest (5 km/h steps, not below
# ISO_MIN_COURSE_KMH) whose line uses at most ISO_FRICTION_USE of the friction
ISO_HARD_BRAKE_G = 0.9
ISO_HARD_BRAKE_M = 8.0
ISO_BRAKE_G = 0.5
ISO_FRICTION_USE = 0.7
ISO_MIN_COURSE_KMH = 40.0


@dataclass(frozen=True)
class Section:
    x0_m: float
    x1_m: float
    right_m: float  # y of the right cone line
    left_m: float  # y of the left cone line


Course = tuple[Section, ...]  # sections 1, 3 and 5 in driving order
XFunction = Callable[[np.ndarray], np.ndarray]  # a quantity along the course, at the positions x [m]


def iso3888_2_course(vehicle_width_m: float = 1.8) -> Course:
    """The cone corridor of ISO 3888-2:2011 (obstacle avoidance), for a vehicle of width W:
    section 1 (12 m, width 1.1 W + 0.25), gap 13.5 m, section 3 (11 m, width W + 1, its right line
    1 m left of section 1's left line), gap 12.5 m, section 5 (12 m, width 1.3 W + 0.25 but >= 3 m,
    its right line on section 1's right line). x = 0 at the entry of section 1."""
    w1 = 1.1 * vehicle_width_m + 0.25
    w3 = vehicle_width_m + 1.0
    w5 = max(1.3 * vehicle_width_m + 0.25, 3.0)
    r1 = -0.5 * w1
    r3 = 0.5 * w1 + 1.0
    return (Section(0.0, 12.0, r1, r1 + w1), Section(25.5, 36.5, r3, r3 + w3), Section(49.0, 61.0, r1, r1 + w5))


CONE_BASE_RADIUS_M = 0.15  # a >= 500 mm traffic cone (ISO 3888-2:2011, 4.2) has a ~0.3 m base


def cones(course: Course, spacing_m: float = 3.0, radius_m: float = CONE_BASE_RADIUS_M) -> list[tuple[float, float]]:
    """Cone centres (x, y) along both lines of each section (every ~3 m and at both ends). The track
    limits are tangential to the cones' base circles (ISO 3888-2:2011, 4.2): each centre lies one base
    radius outside its line."""
    out = []
    for sec in course:
        n = max(int(round((sec.x1_m - sec.x0_m) / spacing_m)), 1)
        for x in np.linspace(sec.x0_m, sec.x1_m, n + 1):
            out += [(float(x), sec.right_m - radius_m), (float(x), sec.left_m + radius_m)]
    return out


def corridor(course: Course, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(left, right) y of the free space at x: a section's lines inside it, the widest of the sections'
    lines in the gaps between them (no cone there), section 1's before and section 5's after."""
    left = np.full_like(x, max(sec.left_m for sec in course))
    right = np.full_like(x, min(sec.right_m for sec in course))
    for sec in course:
        m = (x >= sec.x0_m) & (x <= sec.x1_m)
        left[m], right[m] = sec.left_m, sec.right_m
    pre, post = x < course[0].x0_m, x > course[-1].x1_m
    left[pre], right[pre] = course[0].left_m, course[0].right_m
    left[post], right[post] = course[-1].left_m, course[-1].right_m
    return left, right


def best_line(
    course: Course,
    front_m: float,
    rear_m: float,
    half_width_m: float,
    clearance_m: float = 0.0,
    step_m: float = 0.25,
    smooth: float = 1e-2,
    max_y3_per_m2: float | XFunction | None = None,
    weight: XFunction | None = None,
    beta_per_kappa: XFunction | None = None,
    end_margin_m: float = 0.0,
    corner_shift: bool = False,
) -> tuple[np.ndarray, np.ndarray, float]:
    """The CG line y(x) through the course with the smallest peak curvature |y''| whose rigid footprint
    stays `clearance_m` inside every section's lines: a linear programme (HiGHS through
    scipy.optimize.linprog). The footprint's sides are y + l theta +/- half_width, l from -rear to front,
    with the body heading theta = y' (small heading angles, no side slip) or, with beta_per_kappa,
    theta = y' - b(x) y'' (the side slip beta = b kappa of steady cornering; b = g_beta L / g_yaw of
    ecas.ego_controller.models.steady_state_gains), so every clearance row is linear in y; the objective is
    max |y''| plus `smooth` times the total third derivative (a small tie-break against wiggles).
    Straight in section 1's centre before the course, in section 5's after it. Returns (x [m], y [m],
    peak |y''| [1/m]).

    kappa_peak v^2 estimates the least peak lateral acceleration of a line through the course at the
    constant speed v; an estimate, not a bound: the small-angle sides (sin ~ tan, cos ~ 1), y'' for the
    curvature (kappa = y'' / (1 + y'^2)^1.5 is up to ~11 % smaller at the line's slopes), a rectangular
    car kept inside the limits over whole sections (not only at the cones), straight exits. The footprint's
    corners lie half_width sin(theta) along x from where the small-angle model puts them: corner_shift
    re-solves twice with the part of each side inside a section taken at the shifted corners (theta from the
    previous solution). end_margin_m widens every section's x range at both ends (a cone's base radius: a
    corner cone reaches beyond its line).

    max_y3_per_m2: a bound on |y'''|, the rate of curvature per metre (None: free, the curvature jumps
    between its extremes): a car at speed v whose steering turns at most delta' follows curvature changes
    of up to delta' / (L v) per metre; a number or a function of x. weight: a function of x, w(x) > 0:
    the peak of w |y''| is minimised instead (e.g. v(x)^2 / available lateral acceleration: the peak share
    of friction along a speed profile)."""
    import scipy.sparse as sp
    from scipy.optimize import linprog

    h = step_m
    x = np.arange(course[0].x0_m - RUN_UP_M - 20.0, course[-1].x1_m + rear_m + 30.0 + h / 2, h)
    n = x.size
    d1 = sp.diags([-1.0, 1.0], [0, 1], shape=(n - 1, n)).tocsr() / h
    d1 = sp.vstack([d1, d1[-1:]]).tocsr()
    d2 = sp.diags([1.0, -2.0, 1.0], [0, 1, 2], shape=(n - 2, n)).tocsr() / h**2
    d2c = sp.vstack([d2[:1], d2, d2[-1:]]).tocsr()  # y'' at every grid point (the ends repeated)
    d3 = sp.diags([-1.0, 3.0, -3.0, 1.0], [0, 1, 2, 3], shape=(n - 3, n)).tocsr() / h**3
    nj = n - 3
    b = np.zeros(n) if beta_per_kappa is None else np.asarray(beta_per_kappa(x), dtype=float) * np.ones(n)
    heading = (d1 - sp.diags(b) @ d2c).tocsr()  # theta = y' - b y''

    def block(a: Any, t_col: float = 0.0, j_part: Any = None) -> Any:  # variables [y (n), t (1), j (nj)]
        return sp.hstack(
            [
                a,
                sp.csr_matrix(np.full((a.shape[0], 1), t_col)),
                j_part if j_part is not None else sp.csr_matrix((a.shape[0], nj)),
            ]
        )

    # minimise t + smooth h sum(j) with |y''| <= t, |y'''| <= j
    j_bounds: list[tuple[float, float | None]]
    if callable(max_y3_per_m2):  # per point of the third difference (its centre)
        j_bounds = [(0.0, float(v)) for v in max_y3_per_m2(x[:nj] + 1.5 * h)]
    else:
        j_bounds = [(0.0, max_y3_per_m2)] * nj
    w_scale = 1.0
    d2w = d2
    if weight is not None:  # |w(x) y''| <= t: e.g. v(x)^2 / (available lateral acceleration) along a speed profile
        w = np.asarray(weight(x[1:-1]), dtype=float)
        w_scale = float(np.max(w))  # t in units of y'' at the heaviest point: the tie-break keeps its scale
        d2w = sp.diags(w / w_scale) @ d2
    base_rows = [block(d2w, -1.0), block(-d2w, -1.0), block(d3, 0.0, -sp.eye(nj)), block(-d3, 0.0, -sp.eye(nj))]
    base_rhs = [np.zeros(n - 2), np.zeros(n - 2), np.zeros(nj), np.zeros(nj)]
    c1, c5 = (0.5 * (course[i].left_m + course[i].right_m) for i in (0, -1))
    fix = np.flatnonzero((x <= course[0].x0_m - rear_m - 1.0) | (x >= course[-1].x1_m + rear_m + 5.0))
    a_eq = sp.csr_matrix((np.ones(fix.size), (np.arange(fix.size), fix)), shape=(fix.size, n + 1 + nj))
    b_eq = np.where(x[fix] < course[0].x0_m, c1, c5)
    cost = np.concatenate([np.zeros(n), [1.0], np.full(nj, smooth * h)])
    theta = np.zeros(n)
    for _ in range(3 if corner_shift else 1):
        rows, rhs = list(base_rows), list(base_rhs)
        # Each side of the footprint is a straight segment y + l theta +/- half_width, l in [-rear, front], so
        # its extremes over the part inside a section are at that part's ends. The left side's point l lies
        # at x + l - half_width sin(theta) along the course, the right side's at x + l + half_width sin(theta).
        for sec in course:
            for sign in (1.0, -1.0):  # left side (<= the left line), right side (>= the right line)
                shift = sign * half_width_m * np.sin(theta)
                lo = np.maximum(-rear_m, sec.x0_m - end_margin_m - x + shift)
                hi = np.minimum(front_m, sec.x1_m + end_margin_m - x + shift)
                idx = np.flatnonzero(lo <= hi)
                for lon in (lo[idx], hi[idx]):
                    e = (
                        sp.csr_matrix((np.ones(idx.size), (np.arange(idx.size), idx)), shape=(idx.size, n))
                        + sp.diags(lon) @ heading[idx]
                    )
                    if sign > 0:
                        rows.append(block(e))
                        rhs.append(np.full(idx.size, sec.left_m - clearance_m - half_width_m))
                    else:
                        rows.append(block(-e))
                        rhs.append(np.full(idx.size, -(sec.right_m + clearance_m + half_width_m)))
        res = linprog(
            cost,
            A_ub=sp.vstack(rows).tocsr(),
            b_ub=np.concatenate(rhs),
            A_eq=a_eq,
            b_eq=b_eq,
            bounds=[(None, None)] * n + [(0.0, None)] + j_bounds,
            method="highs",
        )
        if res.status != 0:
            raise ValueError(f"no line through the course with {clearance_m} m clearance: {res.message}")
        theta = np.arctan(heading @ res.x[:n])
    return x, res.x[:n], float(res.x[n]) * w_scale


_BOUND_CACHE: dict = {}


def best_line_cached(
    course: Course, front_m: float, rear_m: float, half_width_m: float, clearance_m: float, smooth: float = 1e-2
) -> tuple[np.ndarray, np.ndarray, float]:
    """best_line without the options, computed once per argument set."""
    key = (course, front_m, rear_m, half_width_m, clearance_m, smooth)
    if key not in _BOUND_CACHE:
        _BOUND_CACHE[key] = best_line(course, front_m, rear_m, half_width_m, clearance_m, smooth=smooth)
    return _BOUND_CACHE[key]


@dataclass(frozen=True)
class SpeedProfile:
    """The driver's speed target along the course: v0 up to the gate, then braking at hard_mps2 for hard_m
    metres (straight ahead in section 1: nearly all the friction can brake), then at brake_mps2 down to
    v_course [m/s] (v^2 falls by 2 a per metre of each phase), held after. mu g is the friction acceleration."""

    v0_mps: float
    v_course_mps: float
    gate_x_m: float
    hard_mps2: float
    hard_m: float
    brake_mps2: float
    mu_g_mps2: float

    def _decel(self, x: float | np.ndarray) -> np.ndarray:
        d = np.asarray(x, dtype=float) - self.gate_x_m
        return np.where(d < 0.0, 0.0, np.where(d <= self.hard_m, self.hard_mps2, self.brake_mps2))

    def speed(self, x: float | np.ndarray) -> np.ndarray:
        d = np.maximum(np.asarray(x, dtype=float) - self.gate_x_m, 0.0)
        d1 = np.minimum(d, self.hard_m)
        v2 = self.v0_mps**2 - 2.0 * self.hard_mps2 * d1 - 2.0 * self.brake_mps2 * (d - d1)
        return np.sqrt(np.maximum(v2, self.v_course_mps**2))

    def lateral_capacity(self, x: float | np.ndarray) -> np.ndarray:
        """Lateral acceleration [m/s^2] the friction circle leaves at x (less while braking)."""
        a = np.where(self.speed(x) > self.v_course_mps + 1e-9, self._decel(x), 0.0)
        return np.sqrt(np.maximum(self.mu_g_mps2**2 - a * a, 1e-6))


def course_line(
    course: Course, vehicle: VehicleParams, prof: SpeedProfile, tyre: TyreParams = TyreParams()
) -> tuple[np.ndarray, np.ndarray, float]:
    """The planner's line for a speed profile: `best_line` at ISO_CLEARANCE_M minimising the peak share of
    the friction its lateral acceleration v(x)^2 y'' uses (weight v^2 / lateral capacity), its curvature
    rate bounded by ISO_LINE_STEER_RATE_RADPS / (L v(x)), the footprint turned by the steady-state side slip
    at v(x) (models.steady_state_gains with the axle stiffnesses of the tyres at the static loads,
    tyres.axle_cornering_stiffness: the planner's prediction model's, which friction does not change), its
    corners shifted, the sections widened by the cones' base radius. Returns (x, y, peak share of friction)."""
    from ecas.ego_controller.models import steady_state_gains
    from ecas.ego_controller.tyres import axle_cornering_stiffness

    front = vehicle.cg_to_front_bumper_m
    rear, hw, L = vehicle.length_m - front, 0.5 * vehicle.width_m, vehicle.wheelbase_m
    cf, cr = axle_cornering_stiffness(vehicle, tyre)

    def beta_per_kappa(x: np.ndarray) -> np.ndarray:
        g = [steady_state_gains(float(v), cf, cr, vehicle) for v in prof.speed(x)]
        return np.array([gb * L / gy for gb, gy in g])

    key = (course, vehicle, prof, tyre)
    if key not in _BOUND_CACHE:
        _BOUND_CACHE[key] = best_line(
            course,
            front,
            rear,
            hw,
            ISO_CLEARANCE_M,
            max_y3_per_m2=lambda x: ISO_LINE_STEER_RATE_RADPS / (L * np.maximum(prof.speed(x), 1.0)),
            weight=lambda x: prof.speed(x) ** 2 / prof.lateral_capacity(x),
            beta_per_kappa=beta_per_kappa,
            end_margin_m=CONE_BASE_RADIUS_M,
            corner_shift=True,
        )
    return _BOUND_CACHE[key]


def course_plan(
    course: Course,
    vehicle: VehicleParams,
    entry_mps: float,
    mu: float,
    brake: bool = True,
    tyre: TyreParams = TyreParams(),
) -> tuple[SpeedProfile, np.ndarray, np.ndarray, float]:
    """(speed profile, line x, y, the line's peak share of friction). Without `brake` the profile holds the
    entry speed; with it, the course speed is the highest of the entry speed and 5 km/h steps below it
    (down to ISO_MIN_COURSE_KMH) whose line uses at most ISO_FRICTION_USE of the friction, braking from the
    gate at ISO_HARD_BRAKE_G mu g for ISO_HARD_BRAKE_M, then ISO_BRAKE_G mu g (the least-use one if none
    does)."""
    mu_g = mu * G_MPS2

    def plan(v_course: float) -> tuple[SpeedProfile, np.ndarray, np.ndarray, float] | None:
        slower = v_course < entry_mps
        prof = SpeedProfile(
            entry_mps,
            v_course,
            course[0].x0_m,
            ISO_HARD_BRAKE_G * mu_g if slower else 0.0,
            ISO_HARD_BRAKE_M,
            ISO_BRAKE_G * mu_g if slower else 0.0,
            mu_g,
        )
        try:
            return (prof, *course_line(course, vehicle, prof, tyre))
        except ValueError:  # no line at this clearance and curvature rate
            return None

    cands = [entry_mps] + (
        [v * KMH for v in np.arange(math.ceil(entry_mps / KMH / 5.0) * 5.0 - 5.0, ISO_MIN_COURSE_KMH - 1e-9, -5.0)]
        if brake
        else []
    )
    tried = []
    for vc in cands:
        res = plan(vc)
        if res is not None and res[3] <= ISO_FRICTION_USE:
            return res
        if res is not None:
            tried.append(res)
    if not tried:
        raise ValueError(
            f"no line through the course with {ISO_CLEARANCE_M} m clearance at {entry_mps / KMH:.0f} km/h entry"
        )
    return min(tried, key=lambda r: r[3])
