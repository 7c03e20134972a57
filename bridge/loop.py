"""The multi-rate closed loop: one ego's engine against a world, one planner period at a time (`CoSim`).

The loop is the only place that knows the rates:

    world (SUMO or analytic) and MPC   every 0.1 s     (planner period ts)
    torque vectoring + command guard   every 0.01 s    (and the CAN frames, when a bus is used)
    plant                              its own dt (>= 500 Hz), inputs held over each 0.01 s

Order within one planner period starting at t:
  1. the ego's obstacles and the world's events at t (an ego removed or a world that ended stops the run);
  2. the engine (bridge/engine.py) plans from the plant's state at t and runs its ten 10 ms ticks;
  3. the ego's pose at t + ts pushed into the world, the world stepped to t + ts.
Planner failures and the minimal-risk manoeuvre: bridge/failures.py. The run's summary: bridge/summary.py.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from ecas.ego_controller.params import PlantParams, VehicleParams
from ecas.ego_controller.plant import Plant
from ecas.ego_controller.reference import Reference
from ecas.ego_controller.torque_vectoring import TorqueVectoring
from ecas.ego_controller.types import Obstacle

from .engine import EgoEngine, EnginePlanner
from .failures import MRM_AFTER_FAILURES
from .guard import CommandGuard
from .probes import Probes
from .road.driver import RoadDriver
from .world import World

WORLD_EVENT_LOG_MAX = 100  # world events listed one by one in summary["world_events"]["log"] (all are counted)

ObstaclePath = list[tuple[float, float, float, float, float, float]]  # (t, x, y, psi, L, W) per perception


@dataclass
class LoopResult:
    summary: dict  # summary.json (bridge/summary.py: RunSummary.to_dict())
    trace: np.ndarray  # (n, len(TRACE_COLUMNS)), ecas.bridge.engine_records.TRACE_COLUMNS
    obstacle_paths: dict[str, ObstaclePath]  # obstacle id -> its path
    plans: list[tuple[float, np.ndarray]] = field(default_factory=list)  # (t, planned states) every few periods
    labels: dict[str, tuple[str, ...]] = field(default_factory=dict)  # texts of the trace's *_code columns


class CoSim:
    """Runs one ego stack against a world (SUMO or analytic), one planner period at a time."""

    def __init__(
        self,
        world: World,
        ref: Reference,
        planner: EnginePlanner,
        tv: TorqueVectoring,
        plant: Plant,
        vehicle: VehicleParams | None = None,
        plant_params: PlantParams | None = None,
        friction_override: float | None = None,
        keep_plans_every: int = 5,
        channel=None,
        trace_every: int = 1,
        path_every: int = 1,
        mrm_after_failures: int = MRM_AFTER_FAILURES,
        probes: Probes | None = None,
        road: RoadDriver | None = None,
    ):
        self.world = world
        self.engine = EgoEngine(
            ref,
            planner,
            tv,
            plant,
            vehicle,
            plant_params,
            friction_override,
            keep_plans_every,
            channel,
            t0_s=0.0,
            trace_every=trace_every,
            path_every=path_every,
            mrm_after_failures=mrm_after_failures,
            probes=probes,
            road=road,
        )
        self.ts = self.engine.ts

    @property
    def guard(self) -> CommandGuard:
        return self.engine.guard

    def run(
        self,
        duration_s: float,
        progress: Callable[[float], None] | None = None,
        stop: Callable[[], bool] | None = None,
    ) -> LoopResult:
        """The run up to duration_s (or its end). stop: asked before every planner period (e.g. a
        bridge.interrupt.StopRequest); True ends the run there with end_reason "interrupted", and the
        result holds everything simulated until then."""
        eng, world = self.engine, self.world
        n_periods = int(math.floor(duration_s / self.ts + 1e-9))
        end_reason = "duration"
        world_collisions = 0
        ego_hits: list[str] = []  # the other vehicle of each collision with the ego the world reported
        world_s = 0.0
        counts: dict[str, int] = {}  # the world's event counters (e.g. SumoAdapter: vanished, appeared_nearby)
        log: list[dict] = []  # the first events, with the time they were detected
        for period in range(n_periods):
            if stop is not None and stop():
                end_reason = "interrupted"
                break
            t = period * self.ts
            tw = time.perf_counter()
            x, y, _, _ = eng.pose()
            obstacles: list[Obstacle] = world.obstacles(x, y)
            ev = world.events()
            world_s += time.perf_counter() - tw
            for k, n in ev.get("counts", {}).items():
                counts[k] = counts.get(k, 0) + int(n)
            for item in ev.get("log", ()):
                if len(log) < WORLD_EVENT_LOG_MAX:
                    log.append({"t_s": round(t, 6), **item})
            if ev.get("ego_removed"):
                end_reason = "ego_removed"
                break
            if ev.get("ended"):
                end_reason = "world_ended"
                break
            world_collisions += int(ev.get("collisions", 0))
            ego_hits += ev.get("ego_collisions_with", [])
            eng.perceive(obstacles, t)
            eng.advance(t + self.ts)
            tw = time.perf_counter()
            world.push_ego(*eng.pose())
            world.step()
            world_s += time.perf_counter() - tw
            if progress is not None:
                progress((period + 1) * self.ts)
            if eng.end_reason is not None:
                break
        events = {
            "counts": counts,
            "log": log,
            "end_detected_t_s": round(eng.time_s, 6) if end_reason in ("ego_removed", "world_ended") else None,
        }
        return eng.result(
            end_reason,
            world_collisions,
            {"world_s": world_s},
            world_events=events,
            world_collision_ids=ego_hits,
            world_sublane=getattr(world, "sublane_model", None),
        )
