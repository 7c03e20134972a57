"""The room check (ego_controller/room.py) on hand-computed cases: a band free or too narrow, cars alongside,
ahead within the window and beyond it, closing from behind or falling back, a car pulling away, a car that
leaves a wide enough slot; bad inputs."""

from __future__ import annotations

import pytest

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.room import EgoOnRoad, LateralBand, RoadUser, RoomMargins, RoomWindow, room_in_band

# the ego: CG at s = 100 m in the middle lane of three 3.5 m lanes, 4.5 m long (CG 2.36 m behind the front
# bumper), 1.8 m wide, at 22 m/s; the target: the left lane, e_y 1.75 .. 5.25 m
EGO = EgoOnRoad(100.0, 0.0, 22.0, 4.5, 1.8, 2.36)
LEFT = LateralBand(1.75, 5.25)
MARGINS = RoomMargins(lateral_margin_m=0.3, headway_s=0.5, min_gap_m=2.0)
WINDOW = RoomWindow(0.5, 4.0)


def car(s: float, v: float, e_y: float = 3.5, cid: str = "c", length: float = 4.5, width: float = 1.8) -> RoadUser:
    return RoadUser(cid, s, e_y, v, length, width)


def test_an_empty_lane_is_free_and_a_narrow_one_is_not():
    """No road user: free. A band of 2.3 m is narrower than the ego's 1.8 m plus 0.3 m each side (2.4 m):
    too narrow, whatever is in it."""
    assert room_in_band(LEFT, [], EGO, WINDOW, MARGINS).free
    v = room_in_band(LateralBand(1.75, 4.05), [], EGO, WINDOW, MARGINS)
    assert not v.free and v.reason == "too_narrow"


def test_a_car_alongside_at_the_ego_speed_blocks():
    """A car beside the ego (same s) at its speed: "alongside", the conflict at t_enter (0.5 s), bumper gap
    negative (they overlap along the road)."""
    v = room_in_band(LEFT, [car(100.0, 22.0, cid="beside")], EGO, WINDOW, MARGINS)
    assert not v.free and v.reason == "alongside" and v.blocker == "beside"
    assert v.t_s == pytest.approx(0.5) and v.gap_m < 0.0


def test_a_car_pulling_away_does_not_block():
    """A car beside the ego now but 30 m/s faster is ahead by the time the ego can be in the band: at
    t_enter = 0.5 s it is 15 m further, its rear 15 - 2.25 - 2.36 = 10.4 m ahead of the ego's front bumper,
    which is less than the ego's 0.5 s x 22 m/s + 2 m = 13 m: still blocking; at 1.0 s (t_enter) the gap is
    25.4 m: free. The same car 30 m/s slower falls behind the ego and needs 0.5 s x 0 + 2 m behind it: at
    1.0 s it is 30 m behind: free too."""
    fast = car(100.0, 52.0)
    assert not room_in_band(LEFT, [fast], EGO, WINDOW, MARGINS).free
    assert room_in_band(LEFT, [fast], EGO, RoomWindow(1.0, 4.0), MARGINS).free
    assert room_in_band(LEFT, [car(100.0, 0.0)], EGO, RoomWindow(1.0, 4.0), MARGINS).free


def test_a_stopped_car_ahead_blocks_within_the_window_only():
    """A stopped car in the band 60 m ahead: the ego at 22 m/s needs its front bumper 13 m (0.5 s + 2 m)
    short of its rear: d(t) = 60 - 22 t < 2.36 + 2.25 + 13 = 17.61 from t = 1.93 s, within a 4 s window
    ("ahead", t = 1.93 s), not within a 1.5 s one."""
    v = room_in_band(LEFT, [car(160.0, 0.0, cid="stopped")], EGO, WINDOW, MARGINS)
    assert not v.free and v.reason == "ahead" and v.blocker == "stopped"
    assert v.t_s == pytest.approx((60.0 - 17.61) / 22.0, abs=1e-9)
    assert room_in_band(LEFT, [car(160.0, 0.0)], EGO, RoomWindow(0.5, 1.5), MARGINS).free


def test_a_car_closing_from_behind_blocks_and_a_slower_one_does_not():
    """A car 40 m behind at 30 m/s closes 8 m/s; it needs 0.5 s x 30 + 2 = 17 m to the ego's rear bumper:
    d(t) = -40 + 8 t > -(2.14 + 2.25 + 17) = -21.39 from t = 2.33 s: "closing". The same car at 22 m/s
    never closes in (40 m > 21.39 m - it keeps its gap): free."""
    v = room_in_band(LEFT, [car(60.0, 30.0, cid="fast")], EGO, WINDOW, MARGINS)
    assert not v.free and v.reason == "closing" and v.blocker == "fast"
    assert v.t_s == pytest.approx((40.0 - 21.39) / 8.0, abs=1e-9)
    assert room_in_band(LEFT, [car(60.0, 22.0)], EGO, WINDOW, MARGINS).free


def test_a_car_that_leaves_a_wide_enough_slot_does_not_block():
    """A band 6 m wide (1.75 .. 7.75) with a car alongside at e_y 6.5 (its footprint 5.6 .. 7.4): the slot
    1.75 .. 5.6 (3.85 m) fits the ego's 2.4 m: free. At e_y 4.5 (3.6 .. 5.4) the slots are 1.85 m and 2.35 m:
    blocked."""
    wide = LateralBand(1.75, 7.75)
    assert room_in_band(wide, [car(100.0, 22.0, e_y=6.5)], EGO, WINDOW, MARGINS).free
    assert not room_in_band(wide, [car(100.0, 22.0, e_y=4.5)], EGO, WINDOW, MARGINS).free


def test_a_car_outside_the_band_does_not_count():
    """A car alongside in the right lane (e_y -3.5) does not touch the left band."""
    assert room_in_band(LEFT, [car(100.0, 22.0, e_y=-3.5)], EGO, WINDOW, MARGINS).free


def test_the_ego_speeds_against_cars_ahead_and_behind():
    """v_ahead_mps: the speed the ego closes in on a car ahead with. A car 30 m ahead at 20 m/s: at the ego's
    22 m/s the gap shrinks 2 m/s to 30 - 8 = 22 m > 17.61 m by 4 s: free; at 25 m/s (speeding up) it shrinks
    5 m/s: blocked from (30 - 18.61) / 5 s (the headway at 25 m/s is 14.5 m). v_behind_mps does not
    change that test (the car is ahead)."""
    ahead = car(130.0, 20.0)
    assert room_in_band(LEFT, [ahead], EGO, WINDOW, MARGINS).free
    fast = EgoOnRoad(100.0, 0.0, 22.0, 4.5, 1.8, 2.36, v_ahead_mps=25.0)
    v = room_in_band(LEFT, [ahead], fast, WINDOW, MARGINS)
    assert not v.free and v.reason == "ahead"
    assert v.t_s == pytest.approx((30.0 - (2.36 + 2.25 + 14.5)) / 5.0, abs=1e-9)
    only_behind = EgoOnRoad(100.0, 0.0, 22.0, 4.5, 1.8, 2.36, v_behind_mps=10.0)
    assert room_in_band(LEFT, [ahead], only_behind, WINDOW, MARGINS).free


def test_bad_bands_and_windows_are_refused():
    """A non-finite band edge and a window with t_enter > t_end raise ConfigError naming the record."""
    with pytest.raises(ConfigError, match="LateralBand"):
        LateralBand(float("nan"), 1.0)
    with pytest.raises(ConfigError, match="RoomWindow"):
        RoomWindow(2.0, 1.0)


def test_a_stopped_car_before_the_end_of_the_pass_blocks_after_the_time_window():
    """The stopped car 60 m ahead of the first test, with a window of 1.5 s that does not reach it: free;
    with the pass ending at s = 200 m (the ego's CG there), the ego catches up with it (at 1.93 s, its CG at
    142 m) before the end: "ahead"; with the pass ending at s = 130 m it does not."""
    stopped = [car(160.0, 0.0, cid="stopped")]
    assert room_in_band(LEFT, stopped, EGO, RoomWindow(0.5, 1.5), MARGINS).free
    v = room_in_band(LEFT, stopped, EGO, RoomWindow(0.5, 1.5, 200.0), MARGINS)
    assert not v.free and v.reason == "ahead" and v.t_s == pytest.approx((60.0 - 17.61) / 22.0, abs=1e-9)
    assert room_in_band(LEFT, stopped, EGO, RoomWindow(0.5, 1.5, 130.0), MARGINS).free
