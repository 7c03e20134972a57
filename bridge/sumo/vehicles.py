"""The vehicles ECAS puts on the road, takes over or reads back in one SUMO simulation.

`Fleet` inserts the egos (add_ego) or takes over a vehicle of the user's routes (take_over): SUMO
does not drive them, the plant does, and push_ego moves them every step so that SUMO's traffic
reacts to them. It inserts the scenario's obstacles (a route straight on along the lane's successors,
`route_ahead`, and an optional braking), and reads every road user back as an Obstacle record
(SUMO's front bumper and angle converted to ECAS's centre and heading, see boundary.py).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

import libsumo

from ecas.ego_controller.errors import ConfigError, EcasError
from ecas.ego_controller.params import VEHICLE_LENGTH_M, VEHICLE_SPEED_MPS, VEHICLE_WIDTH_M
from ecas.ego_controller.types import Obstacle

from .boundary import SUMO_ERRORS, Boundary, psi_from_sumo_angle, sumo_angle_from_psi
from .network import SumoNetwork
from .options import check_finite, check_id, check_limit, is_number

# moveToXY keepRoute bitset: 1 = map onto the vehicle's own route only, 2 = keep the exact x, y (may
# leave the network). 3 = both: the pushed pose reads back exactly (keepRoute 1 alone snaps the ego onto
# the lane centre line) and the ego stays on its route edges, so SUMO never replaces its route
# with a single foreign edge (which keepRoute 2 alone may do) and followers on the route see it.
EGO_KEEP_ROUTE = 3
MAX_OBSTACLE_ROUTE_EDGES = 200  # an obstacle's route follows the lane's successors this far at most
_DIRECTION_RANK = {"s": 0, "R": 1, "L": 1, "r": 2, "l": 2}  # straight on first, then slight, then turns
_EGO_COLOR = (255, 0, 0, 255)


class SumoVehicleState(NamedTuple):
    """What SUMO itself reports for a vehicle (SUMO conventions: front bumper, deg clockwise from north)."""

    x_front: float
    y_front: float
    angle_deg: float
    speed_mps: float
    lane_id: str  # "" when off the road network
    lane_pos_m: float
    length_m: float
    width_m: float


class EgoTakeover(NamedTuple):
    """A user's vehicle at the moment ECAS takes it over (SumoWorld.take_over)."""

    route_edges: tuple[str, ...]
    lane: int
    lane_pos_m: float  # front bumper along the lane
    speed_mps: float
    length_m: float
    width_m: float
    edge: str  # where it is now (may be an internal junction edge)


class Dims(NamedTuple):
    """A vehicle's footprint, constant over its life."""

    length_m: float
    width_m: float


@dataclass
class _Brake:
    brake_at_s: float
    decel_mps2: float
    v0: float | None = None  # speed when braking began
    t0: float | None = None


def route_ahead(network: SumoNetwork, edge: str, lane: int) -> list[str]:
    """Edges a vehicle reaches from lane `lane` of `edge` without changing lanes, preferring straight on."""
    edges = [edge]
    seen = {edge}
    lane_id = f"{edge}_{lane}"
    while len(edges) < MAX_OBSTACLE_ROUTE_EDGES:
        links = [lk for lk in network.lane(lane_id).links if lk.direction != "t"]
        if not links:
            break
        link = min(links, key=lambda lk: _DIRECTION_RANK.get(lk.direction, 3))
        nxt = network.edge_of(link.lane)
        if nxt in seen:
            break
        edges.append(nxt)
        seen.add(nxt)
        lane_id = link.lane
    return edges


class Fleet:
    """The vehicles of one simulation as ECAS knows them: the egos (id -> route edges), the obstacles'
    brakings, and every vehicle's footprint (read once: it is constant)."""

    def __init__(self, api: Any, network: SumoNetwork) -> None:
        self._api = api
        self.network = network
        self.egos: dict[str, tuple[str, ...]] = {}  # ego id -> route edges
        self._brakes: dict[str, _Brake] = {}
        self._lane_changes: dict[str, tuple[float, int]] = {}  # vehicle id -> (SUMO time, target lane index)
        self._dims: dict[str, Dims] = {}  # vehicle id -> footprint

    def forget(self, vid: str) -> None:
        """A vehicle left the road (arrived or removed)."""
        self._dims.pop(vid, None)
        self._brakes.pop(vid, None)
        self._lane_changes.pop(vid, None)

    # ------------------------------------------------------------------ inserting
    def _new_vehicle_id(self, key: str, vid: object) -> str:
        vid = check_id(key, vid)
        with Boundary(f" (checking {key} {vid!r})"):
            known = vid in self._api.vehicle.getIDList() or vid in self._api.simulation.getPendingVehicles()
        if known or vid in self.egos or vid in self._brakes:
            raise ConfigError(f"{key}: a vehicle {vid!r} already exists")
        return vid

    def _make_type(self, type_id: str, length_m: float, width_m: float, decel: float | None = None) -> None:
        vt = self._api.vehicletype
        vt.copy("DEFAULT_VEHTYPE", type_id)
        vt.setLength(type_id, length_m)
        vt.setWidth(type_id, width_m)
        vt.setSpeedDeviation(type_id, 0.0)  # speedFactor exactly 1: predictable speeds
        vt.setImperfection(type_id, 0.0)  # Krauss sigma 0: no random dawdling
        if decel is not None and decel > vt.getDecel(type_id):
            vt.setDecel(type_id, decel)
            vt.setEmergencyDecel(type_id, max(decel, vt.getEmergencyDecel(type_id)))

    def _insert_at(self, vid: str, edge: str, lane: int, pos_m: float) -> None:
        # A plain vehicle.add waits (forever) when SUMO's insertion checks fail, e.g. an ego departing at
        # 25 m/s 20 m behind a stopped car. moveToXY on the pending vehicle inserts it at the next step
        # exactly there (libsumo 1.28).
        x, y = self._api.simulation.convert2D(edge, pos_m, lane)
        self._api.vehicle.moveToXY(vid, edge, lane, x, y, libsumo.INVALID_DOUBLE_VALUE, 1)

    def _add_vehicle(
        self, vid: str, edges: list[str], lane: int, pos: float, speed: float, dims: Dims, decel: float | None
    ) -> None:
        """Route, type and vehicle of one inserted vehicle; lane changes off (ECAS or the scenario
        decides where it drives)."""
        route_id, type_id = f"ecas_route_{vid}", f"ecas_type_{vid}"
        self._api.route.add(route_id, edges)
        self._make_type(type_id, dims.length_m, dims.width_m, decel)
        self._api.vehicle.add(
            vid, route_id, type_id, depart="now", departLane=str(lane), departPos=repr(pos), departSpeed=repr(speed)
        )
        self._api.vehicle.setLaneChangeMode(vid, 0)

    def add_ego(
        self,
        ego_id: str,
        route_edges: Sequence[str],
        lane: int,
        depart_pos_m: float,
        speed_mps: float,
        length_m: float,
        width_m: float,
    ) -> None:
        """See SumoWorld.add_ego."""
        ego_id = self._new_vehicle_id("ego.id", ego_id)
        edges = self.network.check_route("ego.route", route_edges)
        lane, pos = self.network.check_lane_pos("ego", edges[0], lane, depart_pos_m, "depart_pos")
        speed = check_limit(VEHICLE_SPEED_MPS, "ego.speed", speed_mps)
        dims = Dims(
            check_limit(VEHICLE_LENGTH_M, "ego.length", length_m), check_limit(VEHICLE_WIDTH_M, "ego.width", width_m)
        )
        with Boundary(f" (inserting the ego {ego_id!r} on {edges[0]}_{lane} at {pos:g} m)"):
            self._add_vehicle(ego_id, list(edges), lane, pos, speed, dims, None)
            self._api.vehicle.setSpeedMode(ego_id, 0)
            self._api.vehicle.setColor(ego_id, _EGO_COLOR)
            self._insert_at(ego_id, edges[0], lane, pos)
            self._api.vehicle.setSpeed(ego_id, speed)
        self.egos[ego_id] = edges
        self._dims[ego_id] = dims

    def take_over(self, ego_id: str) -> EgoTakeover:
        """See SumoWorld.take_over."""
        V = self._api.vehicle
        with Boundary(f" (taking over vehicle {ego_id!r})"):
            if ego_id not in V.getIDList():
                raise ConfigError(f"ego.id: vehicle {ego_id!r} is not on the road")
            route = tuple(V.getRoute(ego_id))
            idx = V.getRouteIndex(ego_id)
            edge = V.getRoadID(ego_id)
            lane_index = V.getLaneIndex(ego_id)
            if edge.startswith(":"):  # on a junction: the rest of the route from the next edge
                edges = route[idx + 1 :] if idx + 1 < len(route) else route[idx:]
                lane_pos = 0.0
            else:
                edges = route[idx:]
                lane_pos = V.getLanePosition(ego_id)
            state = EgoTakeover(
                edges, lane_index, lane_pos, V.getSpeed(ego_id), V.getLength(ego_id), V.getWidth(ego_id), edge
            )
            V.setSpeedMode(ego_id, 0)
            V.setLaneChangeMode(ego_id, 0)
            V.setColor(ego_id, _EGO_COLOR)
        self.egos[ego_id] = tuple(edges)
        self._dims[ego_id] = Dims(state.length_m, state.width_m)
        return state

    def add_obstacle(
        self,
        obs_id: str,
        edge: str,
        lane: int,
        pos_m: float,
        speed_mps: float,
        length_m: float,
        width_m: float,
        brake_at_s: float | None,
        brake_decel_mps2: float | None,
        index: int | None,
        lane_change: tuple[float | None, int | None] = (None, None),
    ) -> None:
        """See SumoWorld.add_obstacle."""
        key = f"obstacle[{index}]" if index is not None else f"obstacle[{obs_id!r}]"
        obs_id = self._new_vehicle_id(f"{key}.id", obs_id)
        edge = self.network.check_edge(f"{key}.edge", edge)
        lane, pos = self.network.check_lane_pos(key, edge, lane, pos_m, "pos")
        speed = check_limit(VEHICLE_SPEED_MPS, f"{key}.speed", speed_mps)
        dims = Dims(
            check_limit(VEHICLE_LENGTH_M, f"{key}.length", length_m),
            check_limit(VEHICLE_WIDTH_M, f"{key}.width", width_m),
        )
        if (brake_at_s is None) != (brake_decel_mps2 is None):
            raise ConfigError(f"{key}: brake_at_s and brake_decel_mps2 go together (got one of them)")
        lc_at, lc_lane = lane_change
        if (lc_at is None) != (lc_lane is None):
            raise ConfigError(f"{key}: change_lane_at_s and change_to_lane go together (got one of them)")
        if lc_at is not None and lc_lane is not None:
            t_lc = check_finite(f"{key}.change_lane_at_s", lc_at, 0.0, None, " s")
            n_lanes = self.network.n_lanes(edge)
            if isinstance(lc_lane, bool) or not isinstance(lc_lane, int) or not 0 <= lc_lane < n_lanes:
                raise ConfigError(
                    f"{key}.change_to_lane: {lc_lane!r} is not a lane index of edge {edge!r} (0..{n_lanes - 1})"
                )
        brake = None
        if brake_at_s is not None:
            t_b = check_finite(f"{key}.brake_at_s", brake_at_s, 0.0, None, " s")
            d_b = check_finite(f"{key}.brake_decel_mps2", brake_decel_mps2, 0.1, 15.0, " m/s^2")
            brake = _Brake(t_b, d_b)
        with Boundary(f" (inserting {key} {obs_id!r} on {edge}_{lane} at {pos:g} m)"):
            self._add_vehicle(
                obs_id,
                route_ahead(self.network, edge, lane),
                lane,
                pos,
                speed,
                dims,
                brake.decel_mps2 if brake else None,
            )
            self._insert_at(obs_id, edge, lane, pos)
            self._api.vehicle.setSpeed(obs_id, speed)  # held until changed; speed 0 = stays put
        self._dims[obs_id] = dims
        if brake is not None:
            self._brakes[obs_id] = brake
        if lc_at is not None and lc_lane is not None:
            self._lane_changes[obs_id] = (t_lc, lc_lane)

    def apply_lane_changes(self) -> None:
        """Start the scripted lane changes that are due in the coming step (SUMO time >= their time)."""
        if not self._lane_changes:
            return
        t = self._api.simulation.getTime()
        on_road = set(self._api.vehicle.getIDList())
        for vid, (t_lc, lane) in list(self._lane_changes.items()):
            if t + 1e-9 < t_lc or vid not in on_road:
                continue
            with Boundary(f" (lane change of {vid!r} to lane {lane} at t={t:g} s)"):
                self._api.vehicle.changeLane(vid, lane, 1e6)  # stays there (duration: until the run ends)
            del self._lane_changes[vid]

    def apply_brakes(self, step_length_s: float) -> None:
        """Set each braking obstacle's speed for the coming step of step_length_s."""
        if not self._brakes:
            return
        t = self._api.simulation.getTime()
        on_road = set(self._api.vehicle.getIDList())
        for vid, b in self._brakes.items():
            if t + 1e-9 < b.brake_at_s or vid not in on_road:
                continue
            if b.v0 is None or b.t0 is None:
                b.v0, b.t0 = self._api.vehicle.getSpeed(vid), t
            # speed at the end of this step: v0 - a (t + dt - t0); the vType's decel was raised to allow it
            v = max(0.0, b.v0 - b.decel_mps2 * (t + step_length_s - b.t0))
            self._api.vehicle.setSpeed(vid, v)

    def remove(self, vid: str) -> bool:
        """See SumoWorld.remove_vehicle."""
        with Boundary(f" (removing vehicle {vid!r})"):
            if vid not in self._api.vehicle.getIDList():
                return False
            self._api.vehicle.remove(vid, 2)  # libsumo.constants.REMOVE_ARRIVED (a TraCI connection has no .constants)
        self.forget(vid)
        return True

    # ------------------------------------------------------------------ the egos' poses
    def push_ego(
        self,
        ego_id: str,
        x_cg: float,
        y_cg: float,
        psi_rad: float,
        speed_mps: float,
        length_m: float,
        cg_to_front_m: float,
    ) -> None:
        """See SumoWorld.push_ego."""
        if ego_id not in self.egos:
            raise ConfigError(f"push_ego: {ego_id!r} is not an ego of this world (add_ego it first)")
        inserted = self._dims[ego_id].length_m
        if is_number(length_m) and abs(length_m - inserted) > 1e-6:
            raise ConfigError(
                f"push_ego.length_m: {length_m:g} m differs from the {inserted:g} m the ego "
                f"{ego_id!r} was inserted with (add_ego length_m)"
            )
        for name, v in (
            ("x_cg", x_cg),
            ("y_cg", y_cg),
            ("psi_rad", psi_rad),
            ("speed_mps", speed_mps),
            ("cg_to_front_m", cg_to_front_m),
            ("length_m", length_m),
        ):
            if not is_number(v) or not math.isfinite(v):
                raise ConfigError(f"push_ego.{name}: expected a finite number, got {v!r}")
        c, s = math.cos(psi_rad), math.sin(psi_rad)
        xf = x_cg + cg_to_front_m * c
        yf = y_cg + cg_to_front_m * s
        angle = sumo_angle_from_psi(psi_rad)
        with Boundary(f" (moving the ego {ego_id!r} to front bumper ({xf:.2f}, {yf:.2f}), angle {angle:.1f} deg)"):
            self._api.vehicle.moveToXY(ego_id, "", -1, xf, yf, angle, EGO_KEEP_ROUTE)
            # setSpeed(-1) would hand the ego back to SUMO's driver: never pass a negative speed
            self._api.vehicle.setSpeed(ego_id, speed_mps if speed_mps > 0.0 else 0.0)

    # ------------------------------------------------------------------ observation
    def obstacles(self, ego_xy: Sequence[float], range_m: float, exclude: Iterable[str] | None) -> list[Obstacle]:
        """See SumoWorld.obstacles."""
        ex = set(self.egos) if exclude is None else set(exclude)
        ex_x, ex_y = float(ego_xy[0]), float(ego_xy[1])
        r2 = float(range_m) ** 2
        V = self._api.vehicle
        dims = self._dims
        out: list[Obstacle] = []
        try:
            for vid in V.getIDList():
                if vid in ex:
                    continue
                x, y = V.getPosition(vid)
                if x < -1e9 or y < -1e9:  # INVALID_DOUBLE_VALUE while teleporting / not placed
                    continue
                d = dims.get(vid)
                if d is None:
                    d = dims[vid] = Dims(V.getLength(vid), V.getWidth(vid))
                angle = V.getAngle(vid)
                psi = math.radians(90.0 - angle)
                half = 0.5 * d.length_m
                cx = x - half * math.cos(psi)
                cy = y - half * math.sin(psi)
                if (cx - ex_x) ** 2 + (cy - ex_y) ** 2 > r2:
                    continue
                out.append(Obstacle(cx, cy, psi_from_sumo_angle(angle), V.getSpeed(vid), d.length_m, d.width_m, vid))
        except SUMO_ERRORS as e:
            raise EcasError(f"{e} (reading obstacles at t={self._api.simulation.getTime():g} s)") from None
        return out

    def sumo_state(self, vid: str) -> SumoVehicleState:
        """See SumoWorld.sumo_state."""
        V = self._api.vehicle
        with Boundary(f" (reading vehicle {vid!r})"):
            x, y = V.getPosition(vid)
            return SumoVehicleState(
                x,
                y,
                V.getAngle(vid),
                V.getSpeed(vid),
                V.getLaneID(vid),
                V.getLanePosition(vid),
                V.getLength(vid),
                V.getWidth(vid),
            )
