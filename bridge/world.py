"""The world the ego drives in, as the co-simulation loop sees it.

`World` is the protocol; `AnalyticWorld` is the SUMO-free one (the demo and unit-level closed
loops): obstacles that move along the reference at constant speed (or brake at a given time).
`ecas.bridge.sumo.SumoWorld` is the SUMO one, wrapped for the loop (ecas.bridge.loop.CoSim) by `SumoAdapter`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.reference import Reference
from ecas.ego_controller.types import Obstacle


class World(Protocol):
    time_s: float

    def step(self) -> None:
        """Advance by one world step (the planner period)."""

    def obstacles(self, x: float, y: float) -> list[Obstacle]:
        """Every other road user within perception range of (x, y)."""

    def push_ego(self, x: float, y: float, psi: float, speed_mps: float) -> None:
        """Tell the world where the ego is now (CG, rad, m/s)."""

    def events(self) -> dict:
        """Counters and flags of this step (collisions seen by the world, ego removed, ended)."""

    def close(self) -> None: ...


@dataclass
class AnalyticObstacle:
    """An obstacle riding on the reference: arc length s [m], lateral offset e_y [m] (left
    positive), speed [m/s]; optionally it brakes at brake_at_s with brake_decel_mps2."""

    id: str
    s: float
    e_y: float
    speed_mps: float
    length_m: float = 4.5
    width_m: float = 1.8
    brake_at_s: float | None = None
    brake_decel_mps2: float = 0.0

    def __post_init__(self) -> None:
        if self.speed_mps < 0:
            raise ConfigError(f"obstacle {self.id}: speed {self.speed_mps} m/s must be >= 0")


class AnalyticWorld:
    """Obstacles on an analytic road, advanced exactly each step."""

    def __init__(
        self, ref: Reference, obstacles: list[AnalyticObstacle], step_s: float = 0.1, perception_range_m: float = 200.0
    ):
        self.ref = ref
        self.items = list(obstacles)
        self.step_s = step_s
        self.range_m = perception_range_m
        self.time_s = 0.0
        for ob in self.items:
            if not (0.0 <= ob.s <= ref.length):
                raise ConfigError(f"obstacle {ob.id}: s = {ob.s} m is beyond the road (0 .. {ref.length:.1f} m)")

    def step(self) -> None:
        dt = self.step_s
        for ob in self.items:
            if ob.brake_at_s is not None and self.time_s >= ob.brake_at_s:
                ob.speed_mps = max(ob.speed_mps - ob.brake_decel_mps2 * dt, 0.0)
            ob.s = min(ob.s + ob.speed_mps * dt, self.ref.length)
        self.time_s += dt

    def obstacles(self, x: float, y: float) -> list[Obstacle]:
        out = []
        for ob in self.items:
            d = self.ref.sample(ob.s)
            psi = float(d["psi"])
            cx = float(d["x"]) - ob.e_y * math.sin(psi)
            cy = float(d["y"]) + ob.e_y * math.cos(psi)
            if math.hypot(cx - x, cy - y) <= self.range_m:
                out.append(Obstacle(cx, cy, psi, ob.speed_mps, ob.length_m, ob.width_m, ob.id))
        return out

    def push_ego(self, x: float, y: float, psi: float, speed_mps: float) -> None:
        pass  # analytic obstacles do not react to the ego

    def events(self) -> dict:
        return {}

    def close(self) -> None:
        pass


APPEAR_RADIUS_M = 50.0  # m: a vehicle first seen this close to the ego did not drive in from the perception
#                        range's border (>= 200 m): SUMO inserted or teleported it there
JUMP_M = 15.0  # m: a vehicle seen in two consecutive steps that moved farther than this plus its speed times
#               the step was teleported (SUMO moves a teleporting vehicle along its route)


@dataclass
class _Scheduled:
    t_s: float  # SUMO time at which it takes effect
    action: str  # "insert" | "remove"
    vid: str
    args: tuple = ()
    done: bool = False


class SumoAdapter:
    """The loop's World protocol over a SumoWorld with one ego.

    events() detects, within one SUMO step, what the world does to the road users the ego sees: a
    vehicle that was in perception range in the previous step and is gone from SUMO (`vanished`:
    arrived at its route's end or removed), a vehicle SUMO started to teleport or that jumped
    (`teleported`), a vehicle first seen within APPEAR_RADIUS_M of the ego (`appeared_nearby`: inserted
    or teleported there), the ego itself removed (`ego_removed`, the loop ends with end_reason
    "ego_removed") or teleported (`ego_teleported`), and the simulation's end (`ended`: SUMO's --end
    reached; end_reason "world_ended"), and each new SUMO collision pair (`sumo_collision_ego` when
    the ego is one of the two, else `sumo_collision_others`). The vehicles present at the first call
    are the initial population, not events.

    Fault injection (scenario keys [[obstacle]] appear_at_s / remove_at_s, ego.remove_at_s):
    schedule_insert / schedule_remove act in the SUMO step that reaches their time, so the change is
    in place when the world is read at that time."""

    def __init__(self, sw, ego_id: str, length_m: float, cg_to_front_m: float, range_m: float):  # sw: SumoWorld
        self.sw, self.ego_id = sw, ego_id
        self.length_m, self.cg_to_front_m, self.range_m = length_m, cg_to_front_m, range_m
        self._pairs_seen: set[tuple[str, str]] = set()
        self._last: list[Obstacle] = []
        self._ego_xy = (math.nan, math.nan)
        self._known: dict[str, tuple[float, float, float]] | None = None  # last step's obstacles: id -> x, y, v
        self._tele_seen: set[str] = set()
        self._schedule: list[_Scheduled] = []
        self.actions: list[dict] = []  # scheduled actions as executed: {"sumo_t_s", "event", "id"}
        self._pending_log: list[dict] = []  # executed since the last events(): reported there (summary)

    @property
    def time_s(self) -> float:
        return self.sw.time_s

    def obstacles(self, x, y):
        self._ego_xy = (x, y)
        self._last = self.sw.obstacles((x, y), self.range_m)
        return self._last

    def push_ego(self, x, y, psi, speed_mps):
        self.sw.push_ego(self.ego_id, x, y, psi, speed_mps, self.length_m, self.cg_to_front_m)

    # ------------------------------------------------------------------ fault injection
    def schedule_insert(
        self,
        t_s: float,
        vid: str,
        edge: str,
        lane: int,
        pos_m: float,
        speed_mps: float,
        length_m: float = 4.5,
        width_m: float = 1.8,
        brake_at_s: float | None = None,
        brake_decel_mps2: float | None = None,
        index: int | None = None,
        lane_change: tuple[float | None, int | None] = (None, None),
    ) -> None:
        """Insert an obstacle (SumoWorld.add_obstacle) at SUMO time t_s; edge, lane and position are
        checked now, so that a bad scenario fails before the run."""
        sw = self.sw
        key = f"obstacle[{index}]" if index is not None else f"obstacle[{vid!r}]"
        sw.network.check_edge(f"{key}.edge", edge)
        sw.network.check_lane_pos(key, edge, lane, pos_m, "pos")
        self._schedule.append(
            _Scheduled(
                float(t_s),
                "insert",
                vid,
                (edge, lane, pos_m, speed_mps, length_m, width_m, brake_at_s, brake_decel_mps2, index, lane_change),
            )
        )

    def schedule_remove(self, t_s: float, vid: str) -> None:
        """Remove a vehicle (SumoWorld.remove_vehicle; the ego too) at SUMO time t_s."""
        self._schedule.append(_Scheduled(float(t_s), "remove", vid))

    def _run_due(self) -> None:
        t_next = self.sw.time_s + self.sw.step_length_s
        for item in self._schedule:
            if item.done or item.t_s > t_next + 1e-9:
                continue
            item.done = True
            if item.action == "insert":
                edge, lane, pos, speed, length, width, b_at, b_dec, index, lc = item.args
                self.sw.add_obstacle(
                    item.vid, edge, lane, pos, speed, length, width, b_at, b_dec, index=index, lane_change=lc
                )
            elif not self.sw.remove_vehicle(item.vid):
                continue  # already gone (arrived): nothing was done
            self.actions.append({"sumo_t_s": round(t_next, 6), "event": f"injected_{item.action}", "id": item.vid})
            self._pending_log.append(self.actions[-1])

    def step(self):
        if self._schedule:
            self._run_due()
        self.sw.step()

    # ------------------------------------------------------------------ events
    def events(self) -> dict:
        sw = self.sw
        new = 0
        t = sw.time_s
        counts: dict[str, int] = {}
        log: list[dict] = []
        ego_hits: list[str] = []  # the other vehicle of each new SUMO collision with the ego
        for c in sw.collisions():
            pair = (c["collider"], c["victim"])
            if pair not in self._pairs_seen:  # SUMO repeats a collision every step the cars overlap
                self._pairs_seen.add(pair)
                new += 1
                if self.ego_id in pair:
                    ego_hits.append(pair[1] if pair[0] == self.ego_id else pair[0])
                kind = "sumo_collision_ego" if self.ego_id in pair else "sumo_collision_others"
                counts[kind] = counts.get(kind, 0) + 1
                log.append({"sumo_t_s": round(t, 6), "event": kind, "id": f"{pair[0]} -> {pair[1]}"})
        on_road = set(sw.vehicle_ids())
        for item in self._pending_log:  # what the fault injection did, beside what was detected
            counts[item["event"]] = counts.get(item["event"], 0) + 1
            log.append(item)
        self._pending_log = []

        def note(kind: str, vid: str) -> None:
            counts[kind] = counts.get(kind, 0) + 1
            log.append({"sumo_t_s": round(t, 6), "event": kind, "id": vid})

        tele = sw.teleported()
        tele_new = tele - self._tele_seen if len(tele) != len(self._tele_seen) else set()
        self._tele_seen |= tele_new
        cur = {ob.id: (ob.x, ob.y, ob.v) for ob in self._last}
        if self._known is not None:
            dt = sw.step_length_s
            for vid, (x, y, v) in self._known.items():
                if vid not in on_road:
                    note("vanished", vid)
                elif vid in tele_new:
                    note("teleported", vid)
                elif vid in cur:
                    x2, y2, _ = cur[vid]
                    if math.hypot(x2 - x, y2 - y) > JUMP_M + abs(v) * dt:
                        note("teleported", vid)
            ex, ey = self._ego_xy
            for vid, (x, y, _) in cur.items():
                if vid not in self._known and math.hypot(x - ex, y - ey) < APPEAR_RADIUS_M:
                    note("appeared_nearby", vid)
        if self.ego_id in tele_new:
            note("ego_teleported", self.ego_id)
        self._known = cur
        ego_removed = self.ego_id not in on_road
        if ego_removed:
            note("ego_removed", self.ego_id)
        end = sw.end_time_s
        ended = end is not None and t >= end - 1e-9
        if ended:
            note("world_ended", "")
        return {
            "collisions": new,
            "ego_collisions_with": ego_hits,
            "ego_removed": ego_removed,
            "ended": ended,
            "counts": counts,
            "log": log,
        }

    @property
    def sublane_model(self) -> bool:
        """SUMO runs its sublane model (--lateral-resolution > 0): its collision check sees lateral overlap."""
        cmd = list(self.sw.command)
        values = [cmd[i + 1] for i, t in enumerate(cmd[:-1]) if t == "--lateral-resolution"]
        values += [t.split("=", 1)[1] for t in cmd if t.startswith("--lateral-resolution=")]
        try:
            return bool(values) and float(values[-1]) > 0.0
        except ValueError:
            return False

    def close(self):
        self.sw.close()
