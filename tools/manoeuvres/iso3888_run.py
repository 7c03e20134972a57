"""The ISO 3888-2 double lane change as a closed loop (`iso3888_2`) and the standard's test series of
entry speeds (`iso3888_2_series`): the planner follows the course's line (iso3888_course.py) with its
own tuning (ISO_MPC), braking along the speed profile from the entry gate (`_CourseSpeed`); pass when
no cone is touched, the course is finished and the entry speed is within ENTRY_TOL_KMH.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from ecas.ego_controller.mpc.base import Plan
from ecas.ego_controller.params import G_MPS2, KMH, MPCParams, TVParams
from ecas.ego_controller.reference import Reference
from ecas.ego_controller.torque_vectoring import YAW_RATE_TAU_S
from ecas.ego_controller.types import EgoState, Obstacle, StopLine
from ecas.tools.manoeuvres.iso3888_course import (
    CONE_BASE_RADIUS_M,
    RUN_UP_M,
    SpeedProfile,
    best_line_cached,
    cones,
    corridor,
    course_plan,
    iso3888_2_course,
)

# The planner's tuning for the course, a path-following set (the evasive defaults keep the paper's
# gentle lane change): heavy weight on e_y, light steering weights, the planned steering rate at the
# actuator's slew (0.6 rad/s), and the nominal planner's model options: the dynamic single-track
# prediction with the torque vectoring's yaw loop (the kinematic model's side slip has the wrong sign at
# these speeds: models.steady_state_gains), linearised about each step's guessed heading and speed (the
# line turns by ~0.3 rad within the horizon, the speed halves), the road wheels 80 ms late (the
# actuator's 50 ms lag and its slew over a planner step). The steering bound at 1.5 mu g of kinematic
# lateral acceleration (the tyres and the yaw-rate cap limit the car, and braking needs larger slip
# angles); a firm speed weight (q_v 20) so that the plan brakes along the profile; the tyres' secant cornering
# stiffness at each step's lateral acceleration (the course works them at up to 0.7 g, beyond their linear range).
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
    secant_stiffness=True,
)
ENTRY_TOL_KMH = 2.0  # entry speed at section 1 within this of nominal (the P speed loop settles ~1.3 % low: drag)


class _CourseSpeed:
    """The planner with the driver's speed targets along the course: once the ego's CG has passed the entry
    gate, the profile's speeds at the positions the ego would reach following the profile, one per
    predicted step (NominalMPC.v_ref_steps) (ISO 3888-2's driver releases the throttle at the entry gate;
    this automated driver also brakes, as an evasive system would). Everything else is the planner's."""

    def __init__(self, planner: Any, prof: SpeedProfile) -> None:
        self._planner, self._prof = planner, prof

    def plan(self, ego: EgoState, ref: Reference, obstacles: list[Obstacle], stops: Sequence[StopLine] = ()) -> Plan:
        pl, prof = self._planner, self._prof
        if math.isfinite(ego.x) and math.isfinite(ego.vx) and ego.x >= prof.gate_x_m:  # not before the gate
            ts, x, v = pl.p.ts_s, ego.x, min(max(ego.vx, 0.0), float(prof.speed(ego.x)))
            steps = np.empty(pl.horizon)
            for k in range(pl.horizon):
                x += v * ts
                v = steps[k] = float(prof.speed(x))
            pl.v_ref, pl.v_ref_steps = float(steps[-1]), steps
        return pl.plan(ego, ref, obstacles, stops=stops)

    def __getattr__(self, name: str) -> Any:
        return getattr(self._planner, name)


def cone_gap(fp: np.ndarray, cx: float, cy: float, radius_m: float) -> float:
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
    mpc: MPCParams | None = None,
    with_path: bool = False,
    mu: float = 1.0,
    brake_in_course: bool = True,
    tv: TVParams | None = None,
) -> dict:
    """The double lane change as a closed loop: the planner's reference is `course_line` through the course
    (ISO_CLEARANCE_M inside the limits, for the speed profile of `course_plan`), its road the free space
    around it (`corridor`, 1 m wider on each side: the line keeps the footprint inside, the road rows are
    only a safety net); the ego starts RUN_UP_M before section 1 at speed_kmh, friction mu. The speed
    target is speed_kmh up to the entry gate, then (brake_in_course) the profile of `course_plan`, which
    the planner brakes along (`_CourseSpeed`), else speed_kmh throughout. Pass: no cone touched (the
    footprint never reaches a cone's base circle), the ego's rear past section 5's exit, and the entry
    speed at section 1 within ENTRY_TOL_KMH of speed_kmh. Also reported: best_line's peak lateral
    acceleration at speed_kmh with zero clearance (an estimate of the least any line needs at that constant
    speed, see best_line) beside mu g. with_path: also "path" (the ego's x, y, psi over the course, every
    10 ms), "line" (the planner's line x, y), "cone_xy" and "touched" (indices into cone_xy), for
    `plots.iso3888_2_plot`."""
    from ecas.bridge.engine_records import TRACE_COLUMNS
    from ecas.bridge.loop import CoSim
    from ecas.bridge.stack import StackConfig, build_stack
    from ecas.bridge.world import AnalyticWorld
    from ecas.ego_controller.kpi import footprint

    if mpc is None:  # the model's yaw loop is the torque vectoring's, when it is on
        mpc = MPCParams(**ISO_MPC, yaw_control_tau_s=YAW_RATE_TAU_S if tv_enabled else 0.0)
    cfg = StackConfig(
        planner=planner, solver=solver, torque_vectoring=tv_enabled, mpc=mpc, tv=tv if tv is not None else TVParams()
    )
    v = cfg.vehicle
    course = iso3888_2_course(v.width_m)
    front, rear, hw = v.cg_to_front_bumper_m, v.length_m - v.cg_to_front_bumper_m, 0.5 * v.width_m
    v_entry = speed_kmh * KMH
    prof, x, y, use = course_plan(course, v, v_entry, mu, brake_in_course, cfg.tyre)
    v_course = prof.v_course_mps
    kappa0 = best_line_cached(course, front, rear, hw, 0.0, smooth=0.0)[2]
    left, right = corridor(course, x)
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
            g = cone_gap(fp, px, py, cone_radius_m)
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
