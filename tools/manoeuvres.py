"""Standard manoeuvres with public pass/fail numbers.

FMVSS 126 sine with dwell (49 CFR 571.126, S7.9; NHTSA ESC test procedure TP-126): an open-loop
steering input at 80 km/h, throttle released, applied to the plant with the torque-vectoring
stability controller in the loop (its only inputs: the steering command and the current speed,
so T_ff = 0 and only the yaw-moment corrections act).

  - delta_0.3g: the steady-state road-wheel angle that gives 0.3 g at 80 km/h, found on the plant
    by a slowly increasing steer (S7.6: 13.5 deg/s of steering wheel, here ramped on the road wheel
    through the steering ratio);
  - steer: a 0.7 Hz sine of amplitude A = k * delta_0.3g, held for 500 ms at its second peak, then
    completed (S7.9.1); k from 1.5 upwards in steps of 0.5 up to 6.5 (S7.9.4);
  - pass (S5.2.1, S5.2.2, S5.2.3): yaw rate 1.0 s after the completion of steer (COS) <= 35 % of
    its first peak, 1.75 s after COS <= 20 %; lateral displacement of the CG 1.07 s after the
    beginning of steer (BOS) >= 1.83 m (vehicles up to 3500 kg GVWR) for k >= 5.

The steering ratio only converts the standard's steering-wheel rates to road-wheel rates.

ISO 3888-2:2011 double lane change (obstacle avoidance), `iso3888_2`: the cones stand outside the
track limits (the limits are tangential to their bases, 4.2); pass when no cone is touched, the course
is finished and the entry speed is within ENTRY_TOL_KMH. The automated driver enters at the test
speed and, where the course needs it, brakes from the entry gate along a speed profile (`course_plan`:
0.9 g over section 1's straight first metres, then 0.5 g to the course speed; the standard's driver
releases the throttle at the gate); the planner follows `course_line`, the line with the least peak
share of friction along that profile whose footprint (turned by the steady-state side slip, its
corners where they are) keeps ISO_CLEARANCE_M from the limits, with the nominal MPC's dynamic
single-track prediction (ISO_MPC), the free space around the line as its road.
Measured (`--series`): torque vectoring on, every speed 40 .. 80 km/h passes (80 km/h: closest cone
+0.020 m, braking to 48 km/h at section 3; 75 km/h: +0.007 m); off, up to 75 km/h (at 80 km/h the car
spins). At a
constant 80 km/h the course has no line for this car: `best_line` at zero clearance needs ~10.3 m/s^2,
above mu g = 9.81 m/s^2 (an estimate within the small-angle model's errors).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ecas.ego_controller.params import G_MPS2, KMH, PlantParams, TVParams, TyreParams, VehicleParams
from ecas.ego_controller.plant import Plant
from ecas.ego_controller.torque_vectoring import YAW_RATE_TAU_S, TorqueVectoring

STEERING_RATIO = 16.0  # steering wheel / road wheel, a typical passenger-car rack (conversion only)
SIS_RATE_RADPS = math.radians(13.5) / STEERING_RATIO  # S7.6: 13.5 deg/s at the steering wheel
FREQ_HZ = 0.7  # S7.9.1
DWELL_S = 0.5  # S7.9.1
SPEED_KMH = 80.0  # S7.9.2 (50 mph)
TICK_S = 0.01  # the torque vectoring's 100 Hz


@dataclass(frozen=True)
class SineWithDwellResult:
    amplitude_factor: float
    amplitude_rad: float
    torque_vectoring: bool
    yaw_peak_radps: float
    yaw_ratio_1s: float
    yaw_ratio_175s: float
    lateral_displacement_107s_m: float
    passed_yaw: bool
    passed_lateral: bool | None  # None below k = 5, where S5.2.3 does not apply
    max_abs_beta_rad: float

    @property
    def passed(self) -> bool:
        return self.passed_yaw and self.passed_lateral is not False


def _stack(tv_enabled: bool, mu: float):
    vehicle, tyre, plant_p = VehicleParams(), TyreParams(), PlantParams(max_steer_rate_radps=10.0)
    plant = Plant(vehicle, tyre, plant_p, vx=SPEED_KMH * KMH)
    tv = TorqueVectoring(vehicle, tyre, TVParams(enabled=tv_enabled), plant_p)
    return plant, tv, (mu, mu, mu, mu)


def delta_03g(mu: float = 1.0) -> float:
    """Road-wheel angle [rad] at which the plant reaches 0.3 g in a slowly increasing steer at 80 km/h
    (speed held by the speed controller, as the standard's driver holds it)."""
    plant, tv, mus = _stack(False, mu)
    v0 = SPEED_KMH * KMH
    delta = 0.0
    for _ in range(int(20.0 / TICK_S)):
        delta += SIS_RATE_RADPS * TICK_S
        m = plant.measure()
        cmd = tv.step(delta, v0, 0.0, m, mus)
        plant.advance(TICK_S, delta, cmd.torques_nm, mus)
        if abs(plant.measure().ay) >= 0.3 * G_MPS2:
            return delta
    raise RuntimeError("delta_0.3g not reached within 20 s of steering ramp")


def steer_profile(t: np.ndarray, amplitude_rad: float) -> tuple[np.ndarray, float]:
    """The sine-with-dwell road-wheel angle [rad] at times t (s from BOS); returns (delta, t_cos)."""
    w = 2 * math.pi * FREQ_HZ
    t_peak2 = 0.75 / FREQ_HZ
    t_cos = 1.0 / FREQ_HZ + DWELL_S
    d = np.where(t < t_peak2, amplitude_rad * np.sin(w * t), 0.0)
    d = np.where((t >= t_peak2) & (t < t_peak2 + DWELL_S), -amplitude_rad, d)
    tail = (t >= t_peak2 + DWELL_S) & (t < t_cos)
    d = np.where(tail, amplitude_rad * np.sin(w * (t - DWELL_S)), d)
    d = np.where(t < 0, 0.0, d)
    return d, t_cos


def sine_with_dwell(
    amplitude_factor: float, tv_enabled: bool = True, mu: float = 1.0, d03: float | None = None
) -> SineWithDwellResult:
    d03 = delta_03g(mu) if d03 is None else d03
    amp = amplitude_factor * d03
    plant, tv, mus = _stack(tv_enabled, mu)
    t = np.arange(0.0, 6.0, TICK_S)
    delta, t_cos = steer_profile(t, amp)
    yaw = np.zeros_like(t)
    lat = np.zeros_like(t)
    beta = np.zeros_like(t)
    x0, y0, psi0 = plant.measure().X, plant.measure().Y, plant.measure().psi
    for i in range(t.size):
        m = plant.measure()
        cmd = tv.step(float(delta[i]), m.vx, 0.0, m, mus)  # coasting: speed command = current speed
        plant.advance(TICK_S, float(delta[i]), cmd.torques_nm, mus)
        m = plant.measure()
        yaw[i] = m.r
        # lateral displacement of the CG from the initial path (perpendicular to the initial heading)
        lat[i] = -(m.X - x0) * math.sin(psi0) + (m.Y - y0) * math.cos(psi0)
        beta[i] = m.beta
    t_out = t + TICK_S
    first_peak = float(np.max(np.abs(yaw[t_out <= 0.75 / FREQ_HZ + 0.2])))
    r1 = float(np.interp(t_cos + 1.0, t_out, yaw))
    r175 = float(np.interp(t_cos + 1.75, t_out, yaw))
    ratio1, ratio175 = abs(r1) / first_peak, abs(r175) / first_peak
    lat107 = abs(float(np.interp(1.07, t_out, lat)))
    return SineWithDwellResult(
        amplitude_factor,
        amp,
        tv_enabled,
        first_peak,
        ratio1,
        ratio175,
        lat107,
        ratio1 <= 0.35 and ratio175 <= 0.20,
        (lat107 >= 1.83) if amplitude_factor >= 5.0 else None,
        float(np.max(np.abs(beta))),
    )


def fmvss126(tv_enabled: bool = True, mu: float = 1.0, factors=None) -> dict:
    """The series of S7.9.4 (k = 1.5 .. 6.5 by 0.5); pass when every run passes."""
    d03 = delta_03g(mu)
    factors = factors or [1.5 + 0.5 * i for i in range(11)]
    runs = [sine_with_dwell(k, tv_enabled, mu, d03) for k in factors]
    return {
        "manoeuvre": "FMVSS 126 sine with dwell",
        "torque_vectoring": tv_enabled,
        "mu": mu,
        "delta_03g_rad": d03,
        "pass": all(r.passed for r in runs),
        "runs": [{**r.__dict__, "passed": r.passed} for r in runs],
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="ecas manoeuvre", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("name", choices=("fmvss126", "iso3888-2"))
    ap.add_argument("--speed-kmh", type=float, default=80.0, help="iso3888-2 entry speed")
    ap.add_argument(
        "--series",
        action="store_true",
        help="iso3888-2: the test series 40, 45, .. 80 km/h (torque vectoring on, off), the highest passed",
    )
    ap.add_argument(
        "--out",
        type=Path,
        default=None,
        help="write DIR/fmvss126.json, or DIR/iso3888_2.json and DIR/iso3888_2.png "
        "(with --series: DIR/iso3888_2_series.json)",
    )
    ap.add_argument("--mu", type=float, default=1.0, help="road friction coefficient (0.05 .. 1.5)")
    args = ap.parse_args(argv)
    if not (math.isfinite(args.mu) and 0.05 <= args.mu <= 1.5):
        print(f"error: --mu: {args.mu} is outside 0.05 .. 1.5", file=sys.stderr)
        return 2
    if args.name == "iso3888-2":
        return _iso_cli(args)
    results = [fmvss126(True, args.mu), fmvss126(False, args.mu)]
    for res in results:
        print(
            f"FMVSS 126 sine with dwell, torque vectoring {'on' if res['torque_vectoring'] else 'off'}: "
            f"{'PASS' if res['pass'] else 'FAIL'} (delta_0.3g = {res['delta_03g_rad']:.4f} rad road wheel)"
        )
        print("     k   A [rad]  yaw@1.0s  yaw@1.75s  lat@1.07s [m]  max|beta| [rad]  result")
        for r in res["runs"]:
            lat = "" if r["passed_lateral"] is None else ("ok" if r["passed_lateral"] else "FAIL")
            print(
                f"  {r['amplitude_factor']:4.1f}  {r['amplitude_rad']:.4f}   {r['yaw_ratio_1s'] * 100:5.1f} %   "
                f"{r['yaw_ratio_175s'] * 100:5.1f} %    {r['lateral_displacement_107s_m']:6.2f} {lat:<4}   "
                f"{r['max_abs_beta_rad']:.3f}        {'pass' if r['passed'] else 'FAIL'}"
            )
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "fmvss126.json").write_text(json.dumps(results, indent=2))
    return 0


def _gap(g) -> str:
    return "n/a" if g is None else f"{g:+.3f} m"


def _iso_cli(args) -> int:
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
    if args.series:
        table = {}
        for tv in (True, False):
            print(f"ISO 3888-2 series, torque vectoring {'on' if tv else 'off'}, mu {args.mu:g}:")
            runs, best = iso3888_2_series(tv, args.mu)
            for sp_kmh, r in runs.items():
                keys = ("pass", "cones_touched", "min_cone_gap_m", "finished_course", "speed_at_entry_kmh")
                table[f"{'tv_on' if tv else 'tv_off'}/{sp_kmh:.0f}"] = {k: r[k] for k in keys}
                print(
                    f"  {sp_kmh:4.0f} km/h: {'pass' if r['pass'] else 'FAIL'} ({r['cones_touched']} cones, closest "
                    f"{_gap(r['min_cone_gap_m'])}{'' if r['finished_course'] else ', course not finished'})"
                )
            print(f"  highest entry speed passed: {'none' if best is None else f'{best:.0f} km/h'}")
            table[f"{'tv_on' if tv else 'tv_off'}/highest_passed_kmh"] = best
        if args.out:
            (args.out / "iso3888_2_series.json").write_text(json.dumps(table, indent=2))
            print(f"wrote {args.out / 'iso3888_2_series.json'}")
        return 0
    results = [iso3888_2(args.speed_kmh, tv, with_path=args.out is not None, mu=args.mu) for tv in (True, False)]
    for res in results:
        print(
            f"ISO 3888-2 double lane change at {res['speed_kmh']:.0f} km/h, torque vectoring "
            f"{'on' if res['torque_vectoring'] else 'off'}: {'PASS' if res['pass'] else 'FAIL'} "
            f"({res['cones_touched']} of {res['cones']} cones touched, closest {_gap(res['min_cone_gap_m'])}, "
            f"entry {res['speed_at_entry_kmh']:.1f} km/h, {res['speed_at_section3_kmh']:.1f} km/h at section 3, "
            f"max |beta| {res['max_abs_beta_rad']:.3f} rad"
            f"{'' if res['finished_course'] else ', course not finished'})"
        )
    r0 = results[0]
    vc = r0["course_speed_target_kmh"]
    profile = f"braking from the gate to {vc:.0f} km/h" if vc < r0["speed_kmh"] - 1e-6 else "the entry speed held"
    print(f"speed profile: {profile}; its line uses {100 * r0['line_friction_use']:.0f} % of the friction at its peak")
    print(
        f"best line (zero clearance, small-angle footprint, no side slip) needs "
        f"~{r0['best_line_lat_accel_mps2']:.2f} m/s^2 at {r0['speed_kmh']:.0f} km/h (an estimate); friction limit "
        f"mu g = {r0['friction_limit_mps2']:.2f} m/s^2"
    )
    if args.out:
        from ecas.tools.plots import iso3888_2_plot

        png = iso3888_2_plot(args.out / "iso3888_2.png", results)
        slim = [{k: v for k, v in r.items() if k not in ("path", "line", "cone_xy", "vehicle")} for r in results]
        (args.out / "iso3888_2.json").write_text(json.dumps(slim, indent=2))
        print(f"wrote {args.out / 'iso3888_2.json'} and {png}")
    return 0


# ------------------------------------------------------------------------------ ISO 3888-2
@dataclass(frozen=True)
class Section:
    x0_m: float
    x1_m: float
    right_m: float  # y of the right cone line
    left_m: float  # y of the left cone line


def iso3888_2_course(vehicle_width_m: float = 1.8) -> tuple[Section, ...]:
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


def cones(course, spacing_m: float = 3.0, radius_m: float = CONE_BASE_RADIUS_M) -> list[tuple[float, float]]:
    """Cone centres (x, y) along both lines of each section (every ~3 m and at both ends). The track
    limits are tangential to the cones' base circles (ISO 3888-2:2011, 4.2): each centre lies one base
    radius outside its line."""
    out = []
    for sec in course:
        n = max(int(round((sec.x1_m - sec.x0_m) / spacing_m)), 1)
        for x in np.linspace(sec.x0_m, sec.x1_m, n + 1):
            out += [(float(x), sec.right_m - radius_m), (float(x), sec.left_m + radius_m)]
    return out


def _corridor(course, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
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
    course,
    front_m: float,
    rear_m: float,
    half_width_m: float,
    clearance_m: float = 0.0,
    step_m: float = 0.25,
    smooth: float = 1e-2,
    max_y3_per_m2=None,
    weight=None,
    beta_per_kappa=None,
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
    car kept inside the limits over whole sections (not only at the cones), straight exits. It moves by
    ~0.5 m/s^2 at 80 km/h per 3 cm of clearance. The footprint's corners lie half_width sin(theta) along x
    from where the small-angle model puts them: corner_shift re-solves twice with the part of each side
    inside a section taken at the shifted corners (theta from the previous solution). end_margin_m widens
    every section's x range at both ends (a cone's base radius: a corner cone reaches beyond its line).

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

    def block(a, t_col=0.0, j_part=None):  # variables [y (n), t (1), j (nj)]
        return sp.hstack(
            [
                a,
                sp.csr_matrix(np.full((a.shape[0], 1), t_col)),
                j_part if j_part is not None else sp.csr_matrix((a.shape[0], nj)),
            ]
        )

    # minimise t + smooth h sum(j) with |y''| <= t, |y'''| <= j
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


def _best_line_cached(
    course, front_m: float, rear_m: float, half_width_m: float, clearance_m: float, smooth: float = 1e-2
):
    key = (course, front_m, rear_m, half_width_m, clearance_m, smooth)
    if key not in _BOUND_CACHE:
        _BOUND_CACHE[key] = best_line(course, front_m, rear_m, half_width_m, clearance_m, smooth=smooth)
    return _BOUND_CACHE[key]


# The planner's tuning for the course, a path-following set (the evasive defaults keep the paper's
# gentle lane change): heavy weight on e_y, light steering weights, the planned steering rate at the
# actuator's slew (0.6 rad/s), and the nominal planner's model options: the dynamic single-track
# prediction with the torque vectoring's yaw loop (the kinematic model's side slip has the wrong sign at
# these speeds: models.steady_state_gains), linearised about each step's guessed heading and speed (the
# line turns by ~0.3 rad within the horizon, the speed halves), the road wheels 80 ms late (the
# actuator's 50 ms lag and its slew over a planner step; measured at 75 and 80 km/h: 0.05 .. 0.1 s pass,
# 0.03 s fails). The steering bound at 1.5 mu g of kinematic lateral acceleration (the tyres and the
# yaw-rate cap limit the car; at 1.0 the bound held the plan back while braking, where the tyres need
# larger slip angles); a firm speed weight (q_v 20) so that the plan brakes along the profile.
ISO_MPC = dict(
    q_ey=300.0,
    q_epsi=100.0,
    q_v=20.0,
    r_delta=0.5,
    r_ddelta=100.0,
    max_lat_accel_frac=1.5,
    max_steer_rad=0.3,
    max_steer_rate_radps=0.6,
    road_margin_m=0.0,
    ltv_heading=True,
    slip_model="dynamic",
    steer_delay_s=0.08,
)
RUN_UP_M = 60.0  # m of straight before section 1 where the closed loop starts
ENTRY_TOL_KMH = 2.0  # entry speed at section 1 within this of nominal (the P speed loop settles ~1.3 % low: drag)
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

    def _decel(self, x) -> np.ndarray:
        d = np.asarray(x, dtype=float) - self.gate_x_m
        return np.where(d < 0.0, 0.0, np.where(d <= self.hard_m, self.hard_mps2, self.brake_mps2))

    def speed(self, x):
        d = np.maximum(np.asarray(x, dtype=float) - self.gate_x_m, 0.0)
        d1 = np.minimum(d, self.hard_m)
        v2 = self.v0_mps**2 - 2.0 * self.hard_mps2 * d1 - 2.0 * self.brake_mps2 * (d - d1)
        return np.sqrt(np.maximum(v2, self.v_course_mps**2))

    def lateral_capacity(self, x):
        """Lateral acceleration [m/s^2] the friction circle leaves at x (less while braking)."""
        a = np.where(self.speed(x) > self.v_course_mps + 1e-9, self._decel(x), 0.0)
        return np.sqrt(np.maximum(self.mu_g_mps2**2 - a * a, 1e-6))


def course_line(
    course, vehicle, prof: SpeedProfile, stiffness_per_load: float = 12.15
) -> tuple[np.ndarray, np.ndarray, float]:
    """The planner's line for a speed profile: `best_line` at ISO_CLEARANCE_M minimising the peak share of
    the friction its lateral acceleration v(x)^2 y'' uses (weight v^2 / lateral capacity), its curvature
    rate bounded by ISO_LINE_STEER_RATE_RADPS / (L v(x)), the footprint turned by the steady-state side slip
    at v(x) (models.steady_state_gains, axle stiffness stiffness_per_load * mu * load: MPCParams'
    cornering_stiffness_per_load), its corners shifted, the sections widened by the cones' base radius.
    Returns (x, y, peak share of friction)."""
    from ecas.ego_controller.models import steady_state_gains

    front = vehicle.cg_to_front_bumper_m
    rear, hw, L = vehicle.length_m - front, 0.5 * vehicle.width_m, vehicle.wheelbase_m
    c = stiffness_per_load * prof.mu_g_mps2 * vehicle.mass_kg / L  # per unit of lr, lf: the axle loads

    def beta_per_kappa(x):
        g = [steady_state_gains(float(v), c * vehicle.lr_m, c * vehicle.lf_m, vehicle) for v in prof.speed(x)]
        return np.array([gb * L / gy for gb, gy in g])

    key = (course, vehicle, prof, stiffness_per_load)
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
    course, vehicle, entry_mps: float, mu: float, brake: bool = True, stiffness_per_load: float = 12.15
) -> tuple[SpeedProfile, np.ndarray, np.ndarray, float]:
    """(speed profile, line x, y, the line's peak share of friction). Without `brake` the profile holds the
    entry speed; with it, the course speed is the highest of the entry speed and 5 km/h steps below it
    (down to ISO_MIN_COURSE_KMH) whose line uses at most ISO_FRICTION_USE of the friction, braking from the
    gate at ISO_HARD_BRAKE_G mu g for ISO_HARD_BRAKE_M, then ISO_BRAKE_G mu g (the least-use one if none
    does)."""
    mu_g = mu * G_MPS2

    def plan(v_course):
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
            return (prof, *course_line(course, vehicle, prof, stiffness_per_load))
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


class _CourseSpeed:
    """The planner with the driver's speed targets along the course: once the ego's CG has passed the entry
    gate, the profile's speeds at the positions the ego would reach following the profile, one per
    predicted step (NominalMPC.v_ref_steps) (ISO 3888-2's driver releases the throttle at the entry gate;
    this automated driver also brakes, as an evasive system would). Everything else is the planner's."""

    def __init__(self, planner, prof: SpeedProfile):
        self._planner, self._prof = planner, prof

    def plan(self, ego, ref, obstacles):
        pl, prof = self._planner, self._prof
        if math.isfinite(ego.x) and math.isfinite(ego.vx) and ego.x >= prof.gate_x_m:  # not before the gate
            ts, x, v = pl.p.ts_s, ego.x, min(max(ego.vx, 0.0), float(prof.speed(ego.x)))
            steps = np.empty(pl.horizon)
            for k in range(pl.horizon):
                x += v * ts
                v = steps[k] = float(prof.speed(x))
            pl.v_ref, pl.v_ref_steps = float(steps[-1]), steps
        return pl.plan(ego, ref, obstacles)

    def __getattr__(self, name):
        return getattr(self._planner, name)


def _cone_gap(fp: np.ndarray, cx: float, cy: float, radius_m: float) -> float:
    """Distance [m] from a footprint rectangle (4, 2 corners, counter-clockwise from the rear right) to a
    cone's base circle; <= 0: touched."""
    c = fp.mean(axis=0)
    ex, ey = fp[1] - fp[0], fp[3] - fp[0]  # along and across the rectangle
    la, lc = float(np.hypot(*ex)), float(np.hypot(*ey))
    d = np.array([cx, cy]) - c
    u = abs(float(d @ ex)) / la - 0.5 * la
    w = abs(float(d @ ey)) / lc - 0.5 * lc
    return math.hypot(max(u, 0.0), max(w, 0.0)) + min(max(u, w), 0.0) - radius_m


def iso3888_2(
    speed_kmh: float = 80.0,
    tv_enabled: bool = True,
    planner: str = "nominal",
    solver: str = "osqp",
    cone_radius_m: float = CONE_BASE_RADIUS_M,
    mpc=None,
    with_path: bool = False,
    mu: float = 1.0,
    brake_in_course: bool = True,
    tv=None,
) -> dict:
    """The double lane change as a closed loop: the planner's reference is `course_line` through the course
    (ISO_CLEARANCE_M inside the limits, for the speed profile of `course_plan`), its road the free space
    around it (`_corridor`, 1 m wider on each side: the line keeps the footprint inside, the road rows are
    only a safety net); the ego starts RUN_UP_M before section 1 at speed_kmh, friction mu. The speed
    target is speed_kmh up to the entry gate, then (brake_in_course) the profile of `course_plan`, which
    the planner brakes along (`_CourseSpeed`), else speed_kmh throughout. Pass: no cone touched (the
    footprint never reaches a cone's base circle), the ego's rear past section 5's exit, and the entry
    speed at section 1 within ENTRY_TOL_KMH of speed_kmh. Also reported: best_line's peak lateral
    acceleration at speed_kmh with zero clearance (an estimate of the least any line needs at that constant
    speed, see best_line) beside mu g. with_path: also "path" (the ego's x, y, psi over the course, every
    10 ms), "line" (the planner's line x, y), "cone_xy" and "touched" (indices into cone_xy), for
    `plots.iso3888_2_plot`."""
    from ecas.bridge.engine import TRACE_COLUMNS
    from ecas.bridge.loop import CoSim
    from ecas.bridge.stack import StackConfig, build_stack
    from ecas.bridge.world import AnalyticWorld
    from ecas.ego_controller.kpi import footprint
    from ecas.ego_controller.params import MPCParams
    from ecas.ego_controller.reference import Reference

    if mpc is None:  # the model's yaw loop is the torque vectoring's, when it is on
        mpc = MPCParams(**ISO_MPC, yaw_control_tau_s=YAW_RATE_TAU_S if tv_enabled else 0.0)
    cfg = StackConfig(
        planner=planner, solver=solver, torque_vectoring=tv_enabled, mpc=mpc, tv=tv if tv is not None else TVParams()
    )
    v = cfg.vehicle
    course = iso3888_2_course(v.width_m)
    front, rear, hw = v.cg_to_front_bumper_m, v.length_m - v.cg_to_front_bumper_m, 0.5 * v.width_m
    v_entry = speed_kmh * KMH
    prof, x, y, use = course_plan(course, v, v_entry, mu, brake_in_course, cfg.mpc.cornering_stiffness_per_load)
    v_course = prof.v_course_mps
    kappa0 = _best_line_cached(course, front, rear, hw, 0.0, smooth=0.0)[2]
    left, right = _corridor(course, x)
    ref = Reference.from_polyline(
        np.column_stack([x, y]), left - y + 1.0, y - right + 1.0, friction=mu, ds_m=0.5, smooth_m=0.0
    )
    s0 = (course[0].x0_m - RUN_UP_M) - x[0]
    assert s0 >= 0.0, "best_line's grid must start before the run-up"
    d = ref.sample(s0)
    pl, tvc, plant = build_stack(cfg, float(d["x"]), float(d["y"]), float(d["psi"]), v_entry)
    if v_course < v_entry:
        pl = _CourseSpeed(pl, prof)
    world = AnalyticWorld(ref, [], step_s=cfg.mpc.ts_s)
    sim = CoSim(world, ref, pl, tvc, plant, v, cfg.plant)
    result = sim.run(RUN_UP_M / v_entry + (course[-1].x1_m - course[0].x0_m + RUN_UP_M) / v_course)
    tr = result.trace
    cx, cy, cpsi, cvx = (tr[:, TRACE_COLUMNS.index(k)] for k in ("x", "y", "psi", "vx"))
    co = front - 0.5 * v.length_m
    min_gap = math.inf
    cone_list = cones(course, radius_m=cone_radius_m)
    hit = set()
    for i in range(tr.shape[0]):
        if not (course[0].x0_m - 5.0 <= cx[i] <= course[-1].x1_m + 5.0):
            continue
        fp = footprint(cx[i], cy[i], cpsi[i], v.length_m, v.width_m, co)
        for j, (px, py) in enumerate(cone_list):
            if abs(px - cx[i]) > 6.0:
                continue
            g = _cone_gap(fp, px, py, cone_radius_m)
            min_gap = min(min_gap, g)
            if g <= 0.0:
                hit.add(j)
    s = result.summary
    extra = {}
    if with_path:
        on = (cx >= course[0].x0_m - 15.0) & (cx <= course[-1].x1_m + 15.0)
        keep = (x >= course[0].x0_m - 15.0) & (x <= course[-1].x1_m + 15.0)
        extra = {
            "path": {"x": cx[on].tolist(), "y": cy[on].tolist(), "psi": cpsi[on].tolist()},
            "line": {"x": x[keep].tolist(), "y": y[keep].tolist()},
            "cone_xy": cone_list,
            "touched": sorted(hit),
            "cone_radius_m": cone_radius_m,
            "course": [sec.__dict__ for sec in course],
            "vehicle": {"length_m": v.length_m, "width_m": v.width_m, "centre_offset_m": co},
        }
    finished = bool(np.max(cx) - rear >= course[-1].x1_m)
    entry = float(np.interp(course[0].x0_m, cx, cvx)) / KMH if np.max(cx) >= course[0].x0_m else math.nan
    entry_ok = abs(entry - speed_kmh) <= ENTRY_TOL_KMH
    return {
        "manoeuvre": "ISO 3888-2 double lane change",
        "speed_kmh": speed_kmh,
        "torque_vectoring": tv_enabled,
        "planner": planner,
        "mu": mu,
        "cones": len(cone_list),
        "cones_touched": len(hit),
        "min_cone_gap_m": None if not math.isfinite(min_gap) else float(min_gap),
        "pass": not hit and finished and entry_ok,
        "finished_course": finished,
        "speed_at_entry_kmh": entry,
        "road_departure": s["road_departure"],
        "brake_in_course": bool(brake_in_course),
        "course_speed_target_kmh": v_course / KMH,
        "line_friction_use": use,
        "speed_at_section3_kmh": float(np.interp(course[1].x0_m, cx, cvx)) / KMH,
        "best_line_lat_accel_mps2": kappa0 * (speed_kmh * KMH) ** 2,
        "friction_limit_mps2": float(np.min(ref.friction)) * G_MPS2,
        "max_abs_beta_rad": s["max_abs_beta_rad"],
        "qp_failures": s["qp_failures"],
        **extra,
    }


SERIES_KMH = (40.0, 45.0, 50.0, 55.0, 60.0, 65.0, 70.0, 75.0, 80.0)  # `--series`: raised until cones fall


def iso3888_2_series(tv_enabled: bool = True, mu: float = 1.0) -> tuple[dict[float, dict], float | None]:
    """The standard's test series: `iso3888_2` at every speed of SERIES_KMH; (results by speed, the highest
    speed passed or None)."""
    runs = {sp: iso3888_2(sp, tv_enabled, mu=mu) for sp in SERIES_KMH}
    passed = [sp for sp, r in runs.items() if r["pass"]]
    return runs, (max(passed) if passed else None)
