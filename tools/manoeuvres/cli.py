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
At a constant 80 km/h the course has no line for this car within mu g (`best_line` at zero clearance),
hence the braking profile.

ISO 4138 steady-state circular driving, `iso4138` (steady_circle.py): constant radius 100 m, speed
stepped (a_y 0.5 m/s^2 apart, finer towards the limit); the points, the understeer gradient fitted
over a_y <= 0.4 mu g and the maximum steady lateral acceleration; torque vectoring off.
ISO 7401 step steer, `iso7401` (step_steer.py): 80 km/h, a road-wheel step to 4 m/s^2 steady (at most
0.45 mu g); yaw-rate response time, peak response time, overshoot; torque vectoring off.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.params import FRICTION
from ecas.tools.manoeuvres.iso3888_run import iso3888_2, iso3888_2_series
from ecas.tools.manoeuvres.sine_with_dwell import fmvss126
from ecas.tools.outdir import check_out_dir


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="ecas manoeuvre", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("name", choices=("fmvss126", "iso3888-2", "iso4138", "iso7401"))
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
        "(with --series: DIR/iso3888_2_series.json), or DIR/iso4138.json and .png, or DIR/iso7401.json and .png",
    )
    ap.add_argument(
        "--mu", type=float, default=1.0, help=f"road friction coefficient, ({FRICTION.lo:g}, {FRICTION.hi:g}]"
    )
    args = ap.parse_args(argv)
    if args.out is not None:
        check_out_dir(args.out)
    try:
        FRICTION.check("--mu", args.mu)
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if args.name == "iso3888-2":
        return _iso_cli(args)
    if args.name in ("iso4138", "iso7401"):
        return _vehicle_cli(args)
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


def _vehicle_cli(args: argparse.Namespace) -> int:
    """ISO 4138 or ISO 7401 at --mu: print the characteristic values; --out writes the JSON and the figure."""
    from ecas.tools.manoeuvres import figures

    if args.name == "iso4138":
        from ecas.tools.manoeuvres.steady_circle import iso4138

        res = iso4138(args.mu)
        print(
            f"ISO 4138 constant radius {res['radius_target_m']:.0f} m, mu {args.mu:g}: understeer gradient "
            f"{res['understeer_gradient_deg_per_g']:.2f} deg/g (road wheel, fit a_y <= "
            f"{res['fit_ay_max_mps2']:.2f} m/s^2), max steady a_y {res['max_steady_ay_mps2']:.2f} m/s^2 = "
            f"{res['max_steady_ay_mps2'] / (args.mu * 9.81):.2f} mu g"
        )
        print("   v [m/s]  R [m]   a_y [m/s^2]  delta [rad]  beta [rad]  r [rad/s]  steady")
        for p in res["points"]:
            print(
                f"  {p['v_mps']:7.2f}  {p['radius_m']:6.1f}  {p['ay_mps2']:8.3f}    {p['delta_rad']:8.4f}   "
                f"{p['beta_rad']:8.4f}   {p['r_radps']:7.4f}   {'yes' if p['steady'] else 'NO'}"
            )
        if args.out:
            args.out.mkdir(parents=True, exist_ok=True)
            (args.out / "iso4138.json").write_text(json.dumps(res, indent=2))
            png = figures.iso4138_plot(args.out / "iso4138.png", [res])
            print(f"wrote {args.out / 'iso4138.json'} and {png}")
        return 0
    from ecas.tools.manoeuvres.step_steer import iso7401

    res = iso7401(args.mu, with_series=args.out is not None)
    print(
        f"ISO 7401 step steer at {res['speed_kmh']:.0f} km/h, mu {args.mu:g}, a_y {res['steady_ay_mps2']:.2f} m/s^2: "
        f"yaw-rate response time {res['yaw_rate_response_time_s']:.3f} s, peak response time "
        f"{res['yaw_rate_peak_response_time_s']:.3f} s, overshoot {100 * res['yaw_rate_overshoot']:.1f} %, "
        f"a_y response time {res['lateral_acceleration_response_time_s']:.3f} s, yaw-rate gain "
        f"{res['yaw_rate_gain_per_s']:.2f} 1/s"
    )
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        png = figures.iso7401_plot(args.out / "iso7401.png", [res])
        slim = {k: v for k, v in res.items() if k != "series"}
        (args.out / "iso7401.json").write_text(json.dumps(slim, indent=2))
        print(f"wrote {args.out / 'iso7401.json'} and {png}")
    return 0


def _gap(g: float | None) -> str:
    return "n/a" if g is None else f"{g:+.3f} m"


def _iso_cli(args: argparse.Namespace) -> int:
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
