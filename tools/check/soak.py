"""Case `soak`: dense looping traffic on long_loop for a few simulated minutes (`--soak-minutes`; the full
length is 30): no exception, no collision caused by the ego, RSS growth below SOAK_GROWTH_MAX from 1/6 of
the run (minute 5 of 30) to its end, at least SOAK_MIN_VEHICLES vehicles seen."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from .common import SOAK, CaseResult, trace_problems
from .sumo_faults import SUMO_DISMISS_GAP_M, sumo_contacts

SOAK_GROWTH_MAX = 0.10  # memory growth below 10 % between minute 5 and minute 30
SOAK_MIN_VEHICLES = 30
SOAK_DETAILS = (
    "collision",
    "sumo_collisions",
    "min_gap_m",
    "mrm",
    "mrm_t_s",
    "mrm_reason",
    "planner_failures",
    "planner_failures_by_kind",
    "planner_failure_log",
    "world_events",
    "wall_time_s",
    "realtime_factor",
    "impact_obstacle",
    "impact_obstacle_ahead",
    "impact_t_s",
    "impact_speed_kmh",
)


def rss_mb() -> float:
    with open("/proc/self/status") as fh:
        for line in fh:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def run_soak(minutes: float, out: Path, scenario: Path = SOAK) -> dict[str, Any]:
    """The soak scenario for `minutes` simulated minutes, with the trace and the obstacle paths decimated
    to 10 Hz and the RSS sampled every simulated minute (and at 1/6 of the run: minute 5 of 30)."""
    from ecas.bridge.loop import CoSim
    from ecas.bridge.road.driver import RoadDriver
    from ecas.bridge.stack import build_stack
    from ecas.bridge.sumo import SumoWorld
    from ecas.bridge.sumo.junctions import JunctionQueries
    from ecas.bridge.world import SumoAdapter
    from ecas.ego_controller.params import KMH
    from ecas.tools.output import write_run
    from ecas.tools.run import stack_config
    from ecas.tools.scenario import load_scenario

    duration = 60.0 * minutes
    sc = load_scenario(scenario, {"run.duration": duration})
    cfg = stack_config(sc)
    v = cfg.vehicle
    t_ref = duration / 6.0
    samples: list[tuple[float, float]] = []
    seen: set[str] = set()
    sw = SumoWorld(sc.net, sc.routes, step_length_s=cfg.mpc.ts_s, extra_options=sc.sumo_options, seed=sc.seed)
    try:
        sw.add_ego(
            sc.ego_id, list(sc.ego_route), sc.ego_lane, sc.ego_depart_pos, sc.ego_speed_kmh * KMH, v.length_m, v.width_m
        )
        # the road model as `ecas run` builds it (tools/run.run_scenario): the lane plan's reference, the CG
        # that far behind SUMO's depart position (the front bumper's), the road driver
        road = sw.ego_road(sc.ego_id, sc.ego_lane, sc.ego_depart_pos, sc.ego_speed_kmh * KMH)
        ref = road.reference()
        s_front = road.geometry.s_at(f"{sc.ego_route[0]}_{sc.ego_lane}", sc.ego_depart_pos)
        d = ref.sample(max((s_front or 0.0) - v.cg_to_front_bumper_m, 0.0))
        planner, tv, plant = build_stack(cfg, float(d["x"]), float(d["y"]), float(d["psi"]), sc.ego_speed_kmh * KMH)
        world = SumoAdapter(sw, sc.ego_id, v.length_m, v.cg_to_front_bumper_m, sc.perception_range_m)
        world.push_ego(float(d["x"]), float(d["y"]), float(d["psi"]), sc.ego_speed_kmh * KMH)
        world.step()
        driver = RoadDriver.for_vehicle(road, JunctionQueries(sw.api, sw.network), sc.ego_id, v, planner.p)
        sim = CoSim(
            world,
            ref,
            planner,
            tv,
            plant,
            v,
            cfg.plant,
            trace_every=10,
            path_every=10,
            keep_plans_every=50,
            friction_override=sc.friction,
            road=driver,
        )
        marks = sorted({t_ref, *(60.0 * k for k in range(1, int(minutes) + 1)), duration})
        nxt = [0]

        def progress(t: float) -> None:
            if nxt[0] < len(marks) and t >= marks[nxt[0]] - 1e-6:
                samples.append((round(t, 1), rss_mb()))
                seen.update(sw.vehicle_ids())
                nxt[0] += 1

        samples.append((0.0, rss_mb()))
        result = sim.run(duration, progress=progress)
        n_vehicles = len(seen - {sc.ego_id})
    finally:
        sw.close()
    write_run(out, result, ref, "soak", plots=False)
    s = result.summary
    s["sumo_collisions"] = s.pop("world_collisions")
    rss_ref = next(m for t, m in samples if t >= t_ref - 1e-6)
    growth = (samples[-1][1] - rss_ref) / rss_ref
    return {"summary": s, "rss_mb": samples, "t_ref_s": t_ref, "growth": growth, "vehicles": n_vehicles}


def case_soak(out: str, minutes: float) -> CaseResult:
    o = Path(out)
    r = run_soak(minutes, o)
    s = r["summary"]
    # caused by the ego: a footprint overlap (the project's primary check) unless the ego was hit from behind
    # while inside its own lane (|e_y| <= 2.5 m - half its width); SUMO's collisions: sumo_contacts
    in_lane = s.get("impact_ey_m") is not None and abs(s["impact_ey_m"]) <= 2.5 - 0.9
    caused = s["collision"] and not (s.get("impact_obstacle_ahead") is False and in_lane)
    ego_sumo, sumo_gaps = sumo_contacts(s)
    problems = []
    if not s["completed"]:
        problems.append(f"run ended early: {s['end_reason']}")
    if caused:
        problems.append(
            f"footprint collision with {s.get('impact_obstacle')} (ahead of the ego, or the ego out of its lane)"
        )
    if any(not g > SUMO_DISMISS_GAP_M for g in sumo_gaps):
        problems.append(f"SUMO collisions with footprint contact (gap <= {SUMO_DISMISS_GAP_M} m): {ego_sumo}")
    if r["growth"] >= SOAK_GROWTH_MAX:
        problems.append(f"RSS grew {100 * r['growth']:.1f} % (limit {100 * SOAK_GROWTH_MAX:.0f} %)")
    if r["vehicles"] < SOAK_MIN_VEHICLES:
        problems.append(f"only {r['vehicles']} vehicles")
    problems += trace_problems(o)
    sumo_note = f" (footprint gap to those cars >= {min(sumo_gaps):.2f} m: no contact)" if ego_sumo else ""
    rss = r["rss_mb"]
    ref_mb = next(m for t, m in rss if t >= r["t_ref_s"] - 1e-6)
    outcome = (
        f"{minutes:g} min, {r['vehicles']} vehicles, RSS {ref_mb:.1f} MB at {r['t_ref_s'] / 60:.1f} min -> "
        f"{rss[-1][1]:.1f} MB at the end ({100 * r['growth']:+.2f} %); collision {s['collision']}"
        f"{' (hit from behind in its lane: not caused by the ego)' if s['collision'] and not caused else ''}"
        f", min footprint gap {s['min_gap_m']:.2f} m; SUMO's per-lane check: {len(ego_sumo)} collisions with "
        f"the ego{sumo_note}; "
        f"MRM {s['mrm']}, planner failures {s['planner_failures']}; real-time factor "
        f"{s['realtime_factor']:.1f}"
    )
    return {
        "injected": f"{minutes:g} min",
        "detected": f"{100 * r['growth']:+.2f} % RSS",
        "holds": not problems,
        "outcome": outcome if not problems else "; ".join(problems),
        "details": {
            "rss_mb": rss,
            "growth": r["growth"],
            "vehicles": r["vehicles"],
            "sumo_collisions_ego": ego_sumo,
            "sumo_collision_footprint_gaps_m": sumo_gaps,
            **{k: s.get(k) for k in SOAK_DETAILS},
        },
    }
