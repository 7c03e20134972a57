"""The road model's room for a forced lane change (bridge/road/driver.lane_change_room): the rule of a pass
(ecas.ego_controller.room) in the target lane over the change. The ego drives at 25 m/s on the reference
(its lane, e_y = 0); the target lane is the 3.5 m lane to its left (centre e_y = 3.5 m); the clearances are
the planner's defaults (RoomMargins.of(MPCParams())): 0.3 m beside, 0.5 s of the follower's speed plus 2 m
between bumpers. The thresholds below are the rule's own arithmetic, checked 1 m either side of them."""

from __future__ import annotations

import pytest

from ecas.bridge.road.driver import lane_change_room
from ecas.bridge.road.model import LANE_CHANGE_TIME_S
from ecas.ego_controller.params import MPCParams, VehicleParams
from ecas.ego_controller.room import EgoOnRoad, LateralBand, RoadUser, RoomMargins, RoomWindow, room_in_band

VEH = VehicleParams()
MPC = MPCParams()
MARGINS = RoomMargins.of(MPC)
V = 25.0  # m/s, the ego's speed
LANE = 3.5  # m
EGO = EgoOnRoad(100.0, 0.0, V, VEH.length_m, VEH.width_m, VEH.cg_to_front_bumper_m)
FRONT, REAR = VEH.cg_to_front_bumper_m, VEH.length_m - VEH.cg_to_front_bumper_m


def car(s_m: float, e_y_m: float = LANE, v_mps: float = V, oid: str = "car") -> RoadUser:
    return RoadUser(oid, s_m, e_y_m, v_mps, 4.5, 1.8)


def verdict(*users: RoadUser, lane_width_m: float = LANE):
    return lane_change_room(LANE, lane_width_m, list(users), EGO, MARGINS)


def test_margins_are_the_planners():
    """The lane change keeps the clearances the pass keeps: MPCParams' lateral margin, headway and gap."""
    assert (MARGINS.lateral_margin_m, MARGINS.headway_s, MARGINS.min_gap_m) == (
        MPC.lateral_margin_m,
        MPC.behind_headway_s,
        MPC.room_min_gap_m,
    )


def test_empty_lane_and_cars_outside_it_leave_room():
    """No road user, or cars only in the ego's own lane and in the lane beyond the target one: room."""
    assert verdict().free
    assert verdict(car(100.0, 0.0, oid="own_lane"), car(100.0, 2 * LANE, oid="beyond")).free


def test_a_car_alongside_in_the_target_lane_blocks():
    """A car beside the ego in the target lane at its speed: no room, "alongside", that car named."""
    v = verdict(car(100.0))
    assert not v.free and v.reason == "alongside" and v.blocker == "car"


def test_a_car_ahead_blocks_within_the_egos_headway():
    """At the same speed a car ahead keeps its distance; it blocks when the bumper gap is below the ego's
    headway (0.5 s x 25 m/s + 2 m = 14.5 m): free at 15.5 m, blocked ("ahead") at 13.5 m."""
    need = MARGINS.headway_s * V + MARGINS.min_gap_m
    centre = 100.0 + FRONT + 2.25  # the car's centre at a zero bumper gap
    assert verdict(car(centre + need + 1.0)).free
    v = verdict(car(centre + need - 1.0))
    assert not v.free and v.reason == "ahead"


def test_a_car_closing_from_behind_blocks_when_it_reaches_the_gap_within_the_change():
    """A car 30 m behind (bumper to bumper) 5 m/s faster: over the change's 4 s it closes 20 m; it needs its
    own headway (0.5 s x 30 m/s + 2 m = 17 m), so it blocks ("closing") from 37 m back and not from 38 m."""
    assert LANE_CHANGE_TIME_S == 4.0
    v_car = V + 5.0
    need = MARGINS.headway_s * v_car + MARGINS.min_gap_m + 5.0 * LANE_CHANGE_TIME_S  # 37 m
    centre = 100.0 - REAR - 2.25  # the car's centre at a zero bumper gap
    assert verdict(car(centre - need - 1.0, v_mps=v_car)).free
    v = verdict(car(centre - need + 1.0, v_mps=v_car))
    assert not v.free and v.reason == "closing"


def test_a_car_already_well_ahead_and_pulling_away_does_not_block():
    """A car 16 m ahead (bumper gap, above the 14.5 m headway) and faster than the ego stays clear over the
    whole change; the same car 5 m/s slower is caught up with ("ahead")."""
    centre = 100.0 + FRONT + 2.25 + 16.0
    assert verdict(car(centre, v_mps=V + 5.0)).free
    v = verdict(car(centre, v_mps=V - 5.0))
    assert not v.free and v.reason == "ahead"


def test_a_lane_narrower_than_the_ego_with_its_margins_still_takes_it():
    """A 2.2 m lane (below the ego's 1.8 m plus 2 x 0.3 m): the band is widened to that, not "too_narrow"."""
    assert verdict(lane_width_m=2.2).free


@pytest.mark.parametrize("s_m", [60.0, 80.0, 100.0, 115.0, 130.0])
def test_the_same_verdict_as_room_in_band_over_the_change(s_m):
    """lane_change_room is room_in_band on the target lane over [0, LANE_CHANGE_TIME_S]: the same answer
    for cars at several distances, 3 m/s faster than the ego."""
    users = [car(s_m, v_mps=V + 3.0)]
    band = LateralBand(LANE - 0.5 * LANE, LANE + 0.5 * LANE)
    want = room_in_band(band, users, EGO, RoomWindow(0.0, LANE_CHANGE_TIME_S), MARGINS)
    assert verdict(*users) == want
