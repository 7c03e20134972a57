"""summary.json of one ego's run, field by field (`RunSummary`).

`EgoEngine.result()` fills a RunSummary; `to_dict()` is what `ecas run` writes as summary.json (in this
field order; the three optional fields at the end only when present). The writers add a few keys of
their own after it: `ecas run` renames world_collisions to sumo_collisions (world_collisions_unseen to
sumo_collisions_unseen) and adds scenario, friction_override and, when a signal stopped the run,
interrupted_by (SIGINT, SIGTERM); the plugin adds ego_id, takeover_time_s and sumo_step_length_s. Non-finite numbers
are written as null (ecas.tools.output.clean_json).
"""

from __future__ import annotations

from dataclasses import MISSING, Field, dataclass, field, fields
from typing import Any

OPTIONAL = ("world_events", "can", "realtime")  # left out of to_dict() when None


def _f(unit: str, meaning: str, default: Any = MISSING) -> Any:
    return field(default=default, metadata={"unit": unit, "meaning": meaning})


@dataclass(frozen=True)
class RunSummary:
    """One ego's run; the metadata of each field holds its unit and meaning (`describe()`)."""

    # outcome
    completed: bool = _f("-", "the run reached its duration or the end of the ego's route")
    end_reason: str = _f(
        "-",
        "why the run ended: duration, route_end, stuck (standing with nothing ahead that explains it),"
        " plant_nonfinite, ego_removed, world_ended, simulation_end (plugin), interrupted (SIGINT or SIGTERM:"
        " the summary holds what was simulated until then, sim_time_s)",
    )
    collision: bool = _f("-", "the ego's footprint overlapped an obstacle's (the project's primary check)")
    world_collisions: int = _f("-", "collisions with the ego the world reported (SUMO's own per-lane check)")
    world_collisions_unseen: int = _f(
        "-", "of those, the ones the footprint check did not see (the footprints never overlapped that vehicle)"
    )
    collision_check_note: str | None = _f(
        "-", "when the world reported a collision the footprint check did not see: which, and what to do about it"
    )
    min_gap_m: float | None = _f("m", "smallest footprint gap to any obstacle; null when none was ever in range")
    min_gap_by_obstacle: dict[str, float] = _f("m", "smallest footprint gap per obstacle id")
    road_departure: bool = _f("-", "a corner of the ego's footprint crossed the road's left or right edge")
    # tracking
    max_abs_ey_m: float = _f("m", "peak |lateral error| to the reference (lane centre) over the run")
    max_abs_epsi_rad: float = _f("rad", "peak |heading error| to the reference over the run")
    max_abs_beta_rad: float = _f("rad", "peak |sideslip angle| while |v_x| >= 1 m/s (undefined at standstill)")
    max_abs_plan_ey_m: float = _f("m", "peak |lateral error| of the actual path to the planned one (its own frame)")
    max_abs_plan_epsi_rad: float = _f("rad", "peak |heading error| of the actual path to the planned one")
    max_abs_track_ey_m: float = _f(
        "m",
        "the paper's tracking error: peak |lateral error| of the actual path to every plan's prediction over its "
        "whole horizon, within the manoeuvre window (kpi.PlanTracker); 0 without a window",
    )
    max_abs_track_epsi_rad: float = _f("rad", "the same for the heading")
    max_abs_ey_after_m: float | None = _f(
        "m",
        "peak |lateral error| to the lane centre after the manoeuvre, from the first local minimum of |e_y| after "
        "the window on (the last value if it only fell); null without a window or if it never closed",
    )
    max_abs_epsi_after_rad: float | None = _f("rad", "peak |heading error| after the manoeuvre; as above")
    manoeuvre_window_s: list[float | None] = _f(
        "s",
        "[t_in, t_fin]: while the planner is engaged with an obstacle and until the ego is back near its lane "
        "centre (the whole run without an engagement)",
    )
    iaca_delta_rad: float | None = _f("rad", "mean |road-wheel steering command| over the manoeuvre window (IACA)")
    iaca_delta_sw_rad: float | None = _f(
        "rad", "the same as a steering-wheel angle: iaca_delta_rad times VehicleParams.steering_ratio (the paper's)"
    )
    iaca_ax_mps2: float | None = _f("m/s^2", "mean |a_x command| over the manoeuvre window (IACA)")
    iaca_mz_nm: float | None = _f("N m", "mean |yaw moment of the torque vectoring| over the manoeuvre window (IACA)")
    # the stack
    planner: str = _f("-", "planner name (nominal, offset_free, robust)")
    solver: str = _f("-", "QP solver name (osqp, piqp)")
    torque_vectoring: bool | None = _f("-", "torque vectoring on; null for a controller without that switch")
    # time
    sim_time_s: float = _f("s", "simulated time of the ego (whole 10 ms ticks)")
    wall_time_s: float = _f("s", "wall-clock time from the engine's construction to the summary")
    realtime_factor: float | None = _f("-", "sim_time_s / wall_time_s")
    planner_ms: dict[str, float] = _f("ms", "wall-clock time of one planner call: median, p99, max")
    # planner and command path
    planner_status: dict[str, int] = _f("-", "planner periods by plan status (mrm: periods of the latched MRM)")
    qp_failures: int = _f("-", "the planner's QP solves that did not come back solved")
    qp_backup_solves: int = _f("-", "the backup solver was asked ...")
    qp_backup_rescues: int = _f("-", "... and solved")
    fallbacks: int = _f("-", "planner steps answered with a fallback (shifted previous plan or braking in lane)")
    fallback_brake: int = _f("-", "... of those, braking in lane")
    commands_nonfinite: int = _f("-", "non-finite commands the command guard replaced by the safe command")
    commands_clipped: int = _f("-", "commands the command guard clipped to the actuator limits")
    # planner failures and the minimal-risk manoeuvre (bridge/failures.py)
    planner_failures: int = _f("-", "failed planner periods")
    planner_failures_by_kind: dict[str, int] = _f(
        "-", "failed planner periods by kind: qp, bad_state, exception, nonfinite_plan, collision_predicted"
    )
    max_consecutive_planner_failures: int = _f("-", "longest run of failed periods that count towards the MRM")
    planner_failure_log: list[dict] = _f("-", "the first failed periods: t_s, kind, status, obstacle, lane_hold")
    emergency_braking_periods: int = _f("-", "periods braking in lane because the lane ahead was not clear")
    lane_hold_periods: int = _f("-", "periods holding the lane instead of the plan's colliding swerve")
    mrm: bool = _f("-", "the minimal-risk manoeuvre was engaged (latched)")
    mrm_reason: str | None = _f("-", "why it was engaged (the failure kinds of the run that started it)")
    mrm_cause: str | None = _f(
        "-",
        "planner_failures (braking in the lane), or the loss of control: sideslip, heading, road_departure, "
        "weaving (straight-line braking)",
    )
    mrm_t_s: float | None = _f("s", "when it was engaged")
    mrm_standstill_t_s: float | None = _f("s", "when it brought the ego to a stop")
    mrm_after_failures: int = _f("-", "K: consecutive failed periods that engage it")
    impact_speed_kmh: float | None = _f("km/h", "the ego's speed at the first footprint overlap; null without one")
    impact_t_s: float | None = _f("s", "time of the first footprint overlap")
    impact_obstacle: str | None = _f("-", "the obstacle of the first footprint overlap")
    impact_obstacle_ahead: bool | None = _f("-", "that obstacle's centre was ahead of the ego (false: hit from behind)")
    impact_ey_m: float | None = _f("m", "the ego's lateral offset from its lane centre then")
    decisions: dict[str, Any] = _f(
        "-",
        "the planner's decisions among candidate manoeuvres (bridge/decisions.py): chosen_periods per candidate, "
        "rejected_periods per candidate and reason, least_harm_periods, log (the changes of choice: t_s, obstacle, "
        "chosen, why, least_harm, rejected)",
    )
    # loss of control and road departures (bridge/loss_of_control.py)
    loss_of_control: dict | None = _f(
        "-",
        "the first detection (it starts the MRM): kind, t_s, value, bound, unit, speed_kmh, x_m, y_m, s_m, "
        "ey_m, edge, lane; null without one",
    )
    loss_of_control_counts: dict[str, int] = _f(
        "-", "detections by kind: sideslip, heading, weaving (onsets), road_departure (departures)"
    )
    loss_of_control_events: list[dict] = _f(
        "-", "the onsets of sideslip, heading and weaving, one by one (the first 50)"
    )
    road_departures: list[dict] = _f(
        "-",
        "every road departure (the first 50): t_s, t_end_s (null: still off at the end), side, speed_kmh, "
        "max_over_m, x_m, y_m, s_m, ey_m, edge, lane",
    )
    max_road_overshoot_m: float = _f("m", "the farthest a footprint corner got beyond a road edge (0: never off)")
    weaving_episodes: int = _f(
        "-", "sustained lateral oscillations: 4 consecutive swings of e_y >= 1 m, each <= 4 s long"
    )
    max_weaving_swings: int = _f("-", "the longest run of such swings")
    timing_s: dict[str, float] = _f(
        "s", "wall-clock time by part: world_s, planner_s, tv_s, plant_s, kpi_s (+ can_s, realtime_wait_s with CAN)"
    )
    # the road model (lane-level route, signals, right of way)
    road_waits: dict[str, int] = _f(
        "periods", "planner periods with a stop line ahead, by reason (red, yellow, yield, stop sign, gap)"
    )
    lane_changes_planned: int = _f("-", "lane changes the lane-level route needs (the road model's plan)")
    reference_rebuilds: int = _f("-", "times a forced lane change waited for a gap and the reference moved it")
    # optional
    world_events: dict | None = _f(
        "-", "the world's event counts, the first events (log) and end_detected_t_s; CoSim runs only", None
    )
    can: dict | None = _f("-", "the CAN channel's counters (bridge/can/channel.py); runs with a channel only", None)
    realtime: dict | None = _f("-", "real-time pacing: cycles, deadline misses, jitter; --realtime only", None)

    def to_dict(self) -> dict[str, Any]:
        """summary.json's keys and values in field order (the values themselves, not copies)."""
        out = {}
        for f in fields(self):
            value = getattr(self, f.name)
            if value is None and f.name in OPTIONAL:
                continue
            out[f.name] = value
        return out

    @classmethod
    def describe(cls) -> list[tuple[str, str, str]]:
        """(field, unit, meaning) of every field, in order."""
        fs: tuple[Field[Any], ...] = fields(cls)
        return [(f.name, f.metadata["unit"], f.metadata["meaning"]) for f in fs]
