"""The ego's road model along its route: the lane plan, its geometry and the planner's Reference.

`RoadModel` is built once per ego from the network's facts (any provider of `RoadFacts`, e.g.
bridge.sumo.network.SumoNetwork): the lane plan along SUMO's connections (lane_plan.py), the
composed and fitted line with its corridor (geometry.py), and the Reference the planner tracks, with
the road's speed cap (ego_controller/speed_profile.py). When a forced lane change has to wait for a
gap, `rebuild` moves it later and gives the new geometry (the rest of the route is unchanged).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Protocol

from ecas.ego_controller.reference import Reference
from ecas.ego_controller.speed_profile import road_speed_cap

from .facts import LaneFacts, LinkFacts
from .geometry import MIN_CHANGE_M, RouteGeometry, compose_route
from .lane_plan import LanePlan, plan_lanes

LANE_CHANGE_TIME_S = 4.0  # s, duration of a planned lane change (peak lateral acceleration 5.77 W / T^2:
#                           1.2 m/s^2 for a 3.2 m lane, comfortable)
SPEED_CAP_MAX_MPS = 1e3  # m/s, the cap where nothing limits the speed (finite: the Reference interpolates it)


class RoadFacts(Protocol):
    """What the road model reads of a network."""

    def edge_lanes(self, edge: str, vclass: str = ...) -> list[LaneFacts]: ...

    def lane_links(self, lane_id: str) -> list[LinkFacts]: ...

    def lane_facts(self, lane_id: str, vclass: str = ...) -> LaneFacts: ...

    def junction_of(self, edge: str) -> str: ...


class RoadModel:
    """The lane plan and geometry of one ego's route (module docstring).

    edges: the route; depart_lane: lane index on the first edge; depart_pos_m: SUMO lane position of the
    front bumper; v_desired_mps: the ego's desired speed (a lane change takes LANE_CHANGE_TIME_S at the
    lower of it and the lane's speed limit)."""

    def __init__(
        self,
        facts: RoadFacts,
        edges: Sequence[str],
        depart_lane: int,
        depart_pos_m: float,
        v_desired_mps: float,
        vclass: str = "passenger",
    ) -> None:
        self.edges = tuple(edges)
        self.vclass = vclass
        self.depart_pos_m = float(depart_pos_m)
        self.v_desired_mps = float(v_desired_mps)
        lanes = {e: facts.edge_lanes(e, vclass) for e in self.edges}
        self._limits = [max((ln.max_speed_mps for ln in lanes[e]), default=v_desired_mps) for e in self.edges]
        self.plan: LanePlan = plan_lanes(
            self.edges,
            lambda e: lanes[e],
            facts.lane_links,
            depart_lane,
            self.change_length_m,
            junction_of=facts.junction_of,
            vclass=vclass,
        )
        self.internal: dict[str, LaneFacts] = {}
        for st in self.plan.steps:
            if st.link is not None:
                for via in st.link.via:
                    self.internal[via] = facts.lane_facts(via, vclass)
        self.delays_m: dict[int, float] = {}
        self.geometry: RouteGeometry = self._compose()

    def change_length_m(self, k: int) -> float:
        """A lane change's length on route edge k [m]: LANE_CHANGE_TIME_S at the speed there."""
        v = min(self.v_desired_mps, self._limits[k]) if k < len(self._limits) else self.v_desired_mps
        return max(MIN_CHANGE_M, LANE_CHANGE_TIME_S * v)

    def _compose(self) -> RouteGeometry:
        return compose_route(
            self.plan,
            self.internal,
            self.change_length_m,
            depart_pos_m=self.depart_pos_m,
            change_delays_m=self.delays_m,
        )

    def rebuild(self, delays_m: Mapping[int, float]) -> RouteGeometry:
        """The geometry with lane change `number` moved delays_m[number] metres later than planned (up to
        its latest end); becomes the model's geometry."""
        self.delays_m = {int(k): float(v) for k, v in delays_m.items()}
        self.geometry = self._compose()
        return self.geometry

    def reference(self) -> Reference:
        """The planner's Reference of the current geometry, with the road's speed cap (lane limits and a
        comfortable curvature speed, planned ahead)."""
        g = self.geometry
        cap = road_speed_cap(g.s, g.kappa, g.speed_limit_mps)
        cap[~(cap < SPEED_CAP_MAX_MPS)] = SPEED_CAP_MAX_MPS
        return Reference(
            g.s, g.xy[:, 0], g.xy[:, 1], g.psi, g.kappa, g.left_width_m, g.right_width_m, g.friction, speed_cap=cap
        )
