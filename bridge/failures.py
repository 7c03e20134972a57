"""Planner failures and the minimal-risk manoeuvre (MRM): the judgement of each planner period.

A planner period *fails* when
  - the planner answers with a fallback (a QP status other than "solved", a non-finite state, an
    exception: the planner itself then returns the shifted previous plan or braking in lane);
  - its plan is not finite (a broken planner contract): that period gets the MRM's command (EBRAKE),
    not latched;
  - its plan, although solved, predicts a footprint overlap with an obstacle within the horizon (the
    constraints are soft, so "every lane blocked closer than the braking distance" comes back solved
    with slack: this is the infeasibility of the hard problem). For such a plan one alternative is
    tried, the plan's speeds with the lane-keeping steering (`lane_hold_states`):
      * it clears every obstacle (e.g. the plan swerves into a car coming up fast in the next lane):
        this period holds the lane (LANE_HOLD); the failure is counted but does not count towards the MRM;
      * it hits an obstacle ahead too: this period gets the MRM's command (EBRAKE), emergency braking
        in lane, the least impact speed;
      * it only meets something from behind or beside (braking would not help): the plan is kept
        (PLAN), counted, and counts towards the MRM only if the plan's own overlap is ahead of the ego.
    A least-harm plan that passes (Plan.info["decision"]: every candidate manoeuvre of the planner collides,
    and the one chosen meets only the obstacles it names unavoidable, braking at its limit beside them:
    ecas.ego_controller.mpc.candidates) is the planner's decision and is kept (PLAN), counted towards the
    MRM; a least-harm plan that stays in lane goes to EBRAKE as above (the same lane, braking harder).
The obstacles move at constant speed along the reference (their lane), as the planner predicts them; a
straight line along their heading would put a car beside the ego on a curve into the ego's lane within the
horizon (1.5 m of drift in 35 m on R = 400 m).
Every failure is counted by kind (FAILURE_KINDS; the first FAILURE_LOG_MAX one by one).

After MRM_AFTER_FAILURES = K = 7 consecutive failures that count, the engine stops asking the planner
and brakes to a stop in the ego's lane (MRM): steering from the lane-keeping law on the reference, a_x
at the braking limit of the road (-mu g under the ego). Latched: once engaged it is never left; at
standstill the ego is held there (the minimal-risk condition) until the run ends.
Why K = 7: the planner's shifted previous plan stays valid for N/2 - 1 = 6 periods (N = 14); the 7th
consecutive failure is the first period with neither a fresh nor a still valid plan (the planner is
then braking in lane on its own fallback, which the MRM latches). A single solver hiccup, or a few, is
bridged by the planner's fallback and does not stop the car in a live lane (0.7 s: 16 m at 80 km/h,
during which the planner's fallback already brakes whenever no valid plan is left).
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.kpi import footprint, rect_gap
from ecas.ego_controller.lane_keeping import LANE_HOLD_TAU_S
from ecas.ego_controller.mpc.base import Plan
from ecas.ego_controller.mpc.obstacle_rows import follows_road
from ecas.ego_controller.params import VehicleParams
from ecas.ego_controller.reference import Projection, Reference
from ecas.ego_controller.types import Obstacle, VehicleMeasurement

FAILURE_KINDS = ("qp", "bad_state", "exception", "nonfinite_plan", "collision_predicted")  # planner_failures_by_kind
FAILURE_LOG_MAX = 50  # failed planner periods listed one by one in summary["planner_failure_log"]
MRM_AFTER_FAILURES = 7  # K: consecutive failed planner periods that start the minimal-risk manoeuvre (docstring)


class PeriodMode(enum.Enum):
    """What the ego follows during one planner period."""

    PLAN = "plan"  # the planner's plan
    LANE_HOLD = "lane_hold"  # the plan's speeds with the lane-keeping steering (the plan's swerve would hit)
    EBRAKE = "ebrake"  # the MRM's command for this period only: emergency braking in lane
    MRM = "mrm"  # the minimal-risk manoeuvre, latched: the planner is no longer asked


MRM_CAUSES = ("planner_failures", "sideslip", "heading", "road_departure", "weaving")  # mrm_cause
# the causes after which the car no longer follows its wheels or the planner's model: straight-line braking;
# after the others (a footprint over the edge, weaving) it still does, and brakes back into its lane
STRAIGHT_CAUSES = ("sideslip", "heading")
# The MRM's brakes after a loss of control (in the lane or in a straight line), with an anti-lock limit
# of their own (the plant has no ABS; with torque vectoring off nothing else keeps a wheel from locking;
# the planner-failure MRM keeps the torque vectoring's braking): a wheel whose brake slip
# (omega R - v) / v goes below -ABS_SLIP_MAX is released for that 10 ms cycle. A locked wheel has no
# lateral force left, and a locked rear axle spins the car (it is what spun it at mu = 0.4 here); an ABS
# holds the slip near the peak of the friction-slip curve, which for passenger-car tyres lies at a
# brake slip of about 0.1-0.2 (Burckhardt 1993, "Fahrwerktechnik: Radschlupf-Regelsysteme", Vogel:
# ~0.17 on dry asphalt, ~0.13 on wet asphalt).
ABS_SLIP_MAX = 0.15
ABS_MIN_SPEED_MPS = 1.0  # m/s, below this wheel speed over ground the slip is not judged (the car is stopping)


@dataclass
class MrmLatch:
    """The minimal-risk manoeuvre, once engaged (never left). After planner failures, a road departure or
    weaving (bridge/loss_of_control.py) it brakes in the lane: the vehicle still follows its wheels, and
    on a curve a straight line leaves the road (at R = 500 m, 4 m in 60 m). After a side slip or a
    heading error beyond its bound (STRAIGHT_CAUSES: the car no longer follows its wheels, nor the
    planner's model) it brakes in a straight line, the yaw stopped; an MRM in the lane turns into that
    one when such a detection follows."""

    t_s: float  # s, the planner period (or, for a loss of control, the tick) that engaged it
    reason: str  # e.g. "7 consecutive planner failures (qp x7; last status 'max_iter')"
    cause: str = "planner_failures"  # MRM_CAUSES
    straight: bool = False  # straight-line braking (a loss of control), else braking in the lane
    standstill_t_s: float | None = None  # s, when the ego came to a stop (the minimal-risk condition)


@dataclass(frozen=True)
class Verdict:
    """The judgement of one planner period."""

    mode: PeriodMode
    lane_hold_states: np.ndarray | None = None  # (N+1, 4) what LANE_HOLD follows (set for collision_predicted)


@dataclass(frozen=True)
class AntiLockBrake:
    """One 10 ms command of the MRM after a loss of control: four wheel torques [N m] (FL, FR, RL, RR), the direct
    yaw moment of their left/right difference [N m] and the deceleration of the car they give [m/s^2]."""

    torques_nm: tuple[float, float, float, float]
    mz_nm: float
    ax_mps2: float


def straight_line_steer(meas: VehicleMeasurement, vehicle: VehicleParams, v_min_mps: float = 1.0) -> float:
    """The steering [rad] of a driver who catches a skid: the front wheels along the front axle's
    velocity (no front lateral force: delta = beta + l_f r / v, the front slip angle of the single-track
    model at zero, Rajamani 2012, "Vehicle Dynamics and Control", sec. 2.3) minus the kinematic steering
    of the present yaw rate (L r / v, Rajamani eq. 3.21), so that the yaw stops: delta = beta - l_r r / v."""
    v = max(math.hypot(meas.vx, meas.vy), v_min_mps)
    return meas.beta - vehicle.lr_m * meas.r / v


def anti_lock_brake(
    meas: VehicleMeasurement, mu: tuple[float, float, float, float], vehicle: VehicleParams
) -> AntiLockBrake:
    """Every wheel braked at its friction limit mu_i F_z,i (the measured loads: the tyre-force estimator the
    torque vectoring reads too; the ideal brake-force distribution is proportional to the dynamic wheel
    loads, Wong 2008, "Theory of Ground Vehicles", 4th ed., sec. 3.2), released for this cycle while its
    brake slip is beyond ABS_SLIP_MAX; torque = force x the wheel's rolling radius. At standstill the
    same torques hold the car (the plant's friction brake never reverses a wheel)."""
    r = vehicle.wheel_radius_m
    fx = [-max(m_i, 0.0) * max(fz_i, 0.0) for m_i, fz_i in zip(mu, meas.fz, strict=True)]
    # each wheel centre's speed along its own heading (body velocities with the yaw-rate lever arms; the
    # front wheels turned by the road-wheel angle)
    c, sn = math.cos(meas.delta), math.sin(meas.delta)
    htf, htr = 0.5 * vehicle.track_front_m, 0.5 * vehicle.track_rear_m
    vyf = meas.vy + vehicle.lf_m * meas.r
    v_long = (
        (meas.vx - htf * meas.r) * c + vyf * sn,
        (meas.vx + htf * meas.r) * c + vyf * sn,
        meas.vx - htr * meas.r,
        meas.vx + htr * meas.r,
    )
    for i in range(4):
        v = v_long[i]
        if v > ABS_MIN_SPEED_MPS and (meas.omega[i] * r - v) / v < -ABS_SLIP_MAX:
            fx[i] = 0.0  # the anti-lock release
    tq = (fx[0] * r, fx[1] * r, fx[2] * r, fx[3] * r)
    mz = 0.5 * vehicle.track_front_m * c * (fx[1] - fx[0]) + 0.5 * vehicle.track_rear_m * (fx[3] - fx[2])
    return AntiLockBrake(tq, mz, sum(fx) / vehicle.mass_kg)


def ahead(ob: Obstacle, x: float, y: float, psi: float) -> bool:
    """Whether the obstacle's centre is ahead of the point (x, y) heading psi."""
    return (ob.x - x) * math.cos(psi) + (ob.y - y) * math.sin(psi) > 0.0


def lane_hold_states(plan: Plan, ref: Reference, pr: Projection, meas: VehicleMeasurement, ts: float) -> np.ndarray:
    """(N+1, 4) predicted states if the ego keeps the plan's speeds but steers by the lane-keeping law:
    along the lane centre, its lateral offset pr.e_y decaying with the law's ~1 s time constant."""
    v = np.maximum(plan.states[:, 2], 0.0)
    tk = ts * np.arange(v.size)
    sk = pr.s + np.concatenate(([0.0], np.cumsum(0.5 * ts * (v[1:] + v[:-1]))))
    d = ref.sample(np.minimum(sk, float(ref.s[-1])))
    ey = pr.e_y * np.exp(-tk / LANE_HOLD_TAU_S)
    out = np.column_stack([d["x"] - ey * np.sin(d["psi"]), d["y"] + ey * np.cos(d["psi"]), v, d["psi"]])
    out[0] = (meas.X, meas.Y, v[0], meas.psi)
    return out


def first_collision(
    st: np.ndarray,
    obstacles: list[Obstacle],
    vehicle: VehicleParams,
    centre_offset_m: float,
    ts: float,
    ref: Reference | None = None,
) -> Obstacle | None:
    """The first obstacle whose footprint the states (N+1, 4) [x, y, v, psi] overlap at some step of the
    horizon, or None: the obstacles at constant speed along the reference (their lane, keeping their offset
    and heading to it) when ref is given, else at constant velocity. centre_offset_m: the ego's geometric
    centre ahead of its CG. A road user crossing the road (obstacle_rows.follows_road) moves at its own
    velocity."""
    if not obstacles:
        return None
    v = vehicle
    n = st.shape[0] - 1
    ego_r = 0.5 * math.hypot(v.length_m, v.width_m)
    co = centre_offset_m
    reach = (abs(float(st[0, 2])) + 1.0) * n * ts
    for ob in obstacles:
        r = ego_r + 0.5 * math.hypot(ob.length, ob.width)
        if math.hypot(ob.x - st[0, 0], ob.y - st[0, 1]) > reach + abs(ob.v) * n * ts + r + co:
            continue
        path = None
        if ref is not None:
            pr = ref.project(ob.x, ob.y, ob.psi)
            if follows_road(pr.e_psi):  # a crossing road user keeps its own velocity
                path = _along_lane(ref, ob, pr, n, ts)
        for k in range(1, n + 1):
            if path is None:
                ox, oy = ob.at(k * ts)
                opsi = ob.psi
            else:
                ox, oy, opsi = path[0][k - 1], path[1][k - 1], path[2][k - 1]
            ex, ey, epsi = float(st[k, 0]), float(st[k, 1]), float(st[k, 3])
            cx, cy = ex + co * math.cos(epsi), ey + co * math.sin(epsi)
            if math.hypot(cx - ox, cy - oy) > r:
                continue
            fp = footprint(ex, ey, epsi, v.length_m, v.width_m, co)
            if rect_gap(fp, footprint(ox, oy, opsi, ob.length, ob.width)) <= 0.0:
                return ob
    return None


def _along_lane(
    ref: Reference, ob: Obstacle, pr: Projection, n: int, ts: float
) -> tuple[list[float], list[float], list[float]]:
    """(x, y, psi) of the obstacle (projected: pr) at steps 1..n moving at its speed along the reference,
    keeping its e_y and e_psi (as the planner's obstacle rows predict it)."""
    v_along = ob.v * math.cos(pr.e_psi)
    d = ref.sample(np.minimum(pr.s + v_along * ts * np.arange(1, n + 1), float(ref.s[-1])))
    psi = d["psi"]
    xs = d["x"] - pr.e_y * np.sin(psi)
    ys = d["y"] + pr.e_y * np.cos(psi)
    return xs.tolist(), ys.tolist(), (psi + pr.e_psi).tolist()


def overlapping(
    x: float, y: float, psi: float, vehicle: VehicleParams, obstacles: list[Obstacle]
) -> list[tuple[str, float]]:
    """(id, distance [m] between the two footprints' centres) of every obstacle whose footprint overlaps or
    touches the ego's at its CG pose (x, y, psi): at the start of a run such an obstacle is bad input,
    not a collision to report."""
    co = vehicle.cg_to_front_bumper_m - 0.5 * vehicle.length_m
    fp = footprint(x, y, psi, vehicle.length_m, vehicle.width_m, co)
    cx, cy = x + co * math.cos(psi), y + co * math.sin(psi)
    out = []
    for ob in obstacles:
        if rect_gap(fp, footprint(ob.x, ob.y, ob.psi, ob.length, ob.width)) <= 0.0:
            out.append((ob.id, math.hypot(ob.x - cx, ob.y - cy)))
    return out


class FailureMonitor:
    """Judges each planner period (module docstring), counts the failures by kind, keeps the first ones
    in a log and the run of consecutive failures, and latches the MRM after `mrm_after` of them."""

    def __init__(
        self, ref: Reference, vehicle: VehicleParams, ts_s: float, mrm_after: int = MRM_AFTER_FAILURES
    ) -> None:
        if isinstance(mrm_after, bool) or not isinstance(mrm_after, int) or mrm_after < 1:
            raise ConfigError(f"mrm_after_failures: expected an integer >= 1, got {mrm_after!r}")
        self.ref, self.vehicle, self.ts = ref, vehicle, ts_s
        self.mrm_after = mrm_after
        self.centre_offset_m = vehicle.cg_to_front_bumper_m - 0.5 * vehicle.length_m  # geometric centre ahead of CG
        self.counts = dict.fromkeys(FAILURE_KINDS, 0)  # failed periods by kind
        self.log: list[dict] = []  # the first failed periods: t_s, kind, status, obstacle, lane_hold
        self.streak: list[str] = []  # kinds of the current run of consecutive failed periods
        self.max_streak = 0
        self.ebrake_periods = 0
        self.lane_hold_periods = 0
        self.mrm: MrmLatch | None = None

    def loss_of_control(self, t_s: float, cause: str, reason: str) -> MrmLatch:
        """Latch the MRM for a loss-of-control detection (straight-line braking for STRAIGHT_CAUSES, else in
        the lane), or turn an MRM in the lane into straight-line braking (its reason gets this one
        appended)."""
        straight = cause in STRAIGHT_CAUSES
        if self.mrm is None:
            self.mrm = MrmLatch(t_s, reason, cause, straight=straight)
        elif straight and not self.mrm.straight:
            self.mrm.reason += f"; then {reason}"
            self.mrm.straight = True
        return self.mrm

    def collides(self, st: np.ndarray, obstacles: list[Obstacle]) -> Obstacle | None:
        return first_collision(st, obstacles, self.vehicle, self.centre_offset_m, self.ts, self.ref)

    def _least_harm_pass(self, plan: Plan, obstacles: list[Obstacle]) -> bool:
        """The plan is the planner's least-harm pass: its decision says least harm, it leaves the lane
        (not "behind"), and it overlaps no obstacle other than those it names unavoidable."""
        dec = plan.info.get("decision") or {}
        if not dec.get("least_harm") or dec.get("chosen") in (None, "behind"):
            return False
        unavoidable = set(dec.get("unavoidable", []))
        return self.collides(plan.states, [ob for ob in obstacles if ob.id not in unavoidable]) is None

    def judge(
        self, plan: Plan, t_plan: float, obstacles: list[Obstacle], meas: VehicleMeasurement, pr: Projection
    ) -> Verdict:
        """This period's mode for the planner's plan (made at t_plan from the ego's state meas, projected
        on the reference as pr, with the obstacles at t_plan); MRM when this failure latches it."""
        st = plan.status
        kind = hit = lh_states = None
        mode = PeriodMode.PLAN
        counts = True  # towards the MRM
        if not (np.all(np.isfinite(plan.u[0])) and np.all(np.isfinite(plan.states[:2]))):
            kind = "nonfinite_plan"  # a broken planner contract: this period gets the MRM's command
            mode = PeriodMode.EBRAKE
        elif plan.fallback is not None or st != "solved":
            kind = "bad_state" if st == "bad_state" else "exception" if st.startswith("error") else "qp"
        else:
            hit = self.collides(plan.states, obstacles)
            if hit is not None:
                kind = "collision_predicted"
                if not self._least_harm_pass(plan, obstacles):  # (that one: kept, counted; docstring)
                    lh_states = lane_hold_states(plan, self.ref, pr, meas, self.ts)
                    lh = self.collides(lh_states, obstacles)
                    if lh is None:  # the lane is clear: a handled failure that does not count towards the MRM
                        mode = PeriodMode.LANE_HOLD
                        self.lane_hold_periods += 1
                        counts = False
                    elif ahead(lh, meas.X, meas.Y, meas.psi):  # the lane ahead is not clear either
                        mode = PeriodMode.EBRAKE
                        self.ebrake_periods += 1
                    else:  # only something from behind or beside: braking would not help; the plan, counted
                        counts = ahead(hit, meas.X, meas.Y, meas.psi)
        if kind is None:
            self.streak = []
            return Verdict(mode)
        if len(self.log) < FAILURE_LOG_MAX:
            self.log.append(
                {
                    "t_s": round(t_plan, 6),
                    "kind": kind,
                    "status": st,
                    "obstacle": hit.id if hit is not None else None,
                    "lane_hold": mode is PeriodMode.LANE_HOLD,
                }
            )
        self.counts[kind] += 1
        if not counts:
            self.streak = []  # handled: the run of failures towards the MRM is broken
            return Verdict(mode, lh_states)
        self.streak.append(kind)
        self.max_streak = max(self.max_streak, len(self.streak))
        if len(self.streak) >= self.mrm_after:
            kinds = ", ".join(f"{k} x{self.streak.count(k)}" for k in FAILURE_KINDS if k in self.streak)
            reason = f"{len(self.streak)} consecutive planner failures ({kinds}; last status {st!r})"
            self.mrm = MrmLatch(t_plan, reason)
            return Verdict(PeriodMode.MRM, lh_states)
        return Verdict(mode, lh_states)
