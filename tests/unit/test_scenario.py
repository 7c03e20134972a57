"""tools/scenario.py without SUMO: the scenario keys read the shared limits of ecas.ego_controller.params
(one home per limit), at both ends of each range, with the `<file>: <key>: <what>` error form."""

from __future__ import annotations

import pytest

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.params import (
    BRAKE_DECEL_MPS2,
    FRICTION,
    KMH,
    VEHICLE_LENGTH_M,
    VEHICLE_SPEED_KMH,
    VEHICLE_SPEED_MPS,
    VEHICLE_WIDTH_M,
)
from ecas.tools.scenario import load_scenario

BASE = """[sumo]
net = "net.xml"
[ego]
route = ["e0"]
[[obstacle]]
edge = "e0"
"""


@pytest.fixture
def scenario(tmp_path):
    (tmp_path / "net.xml").write_text("<net/>\n")  # load_scenario only checks that the file exists
    p = tmp_path / "s.toml"
    p.write_text(BASE)
    return p


def test_the_km_h_speed_limit_is_the_m_s_one():
    assert VEHICLE_SPEED_KMH.lo == VEHICLE_SPEED_MPS.lo
    assert VEHICLE_SPEED_KMH.hi == pytest.approx(VEHICLE_SPEED_MPS.hi / KMH, rel=1e-12)


SHARED = {  # scenario key (an override; obstacle.*: the first [[obstacle]]) -> its limit
    "obstacle.length": VEHICLE_LENGTH_M,
    "obstacle.width": VEHICLE_WIDTH_M,
    "obstacle.speed_kmh": VEHICLE_SPEED_KMH,
    "obstacle.brake_decel_mps2": BRAKE_DECEL_MPS2,
    "ego.speed_kmh": VEHICLE_SPEED_KMH,
    "road.friction": FRICTION,
}


@pytest.mark.parametrize("key", sorted(SHARED))
def test_scenario_keys_take_the_shared_limits(scenario, key):
    """The bounds themselves pass (the lower one unless it is open); just beyond them fails, naming the
    key and the bound."""
    limit = SHARED[key]
    named = key.replace("obstacle.", "obstacle[0].")
    load_scenario(scenario, {key: limit.hi})
    load_scenario(scenario, {key: limit.lo + (1e-3 if limit.lo_open else 0.0)})
    below = limit.lo if limit.lo_open else limit.lo - 1e-3
    for value, bound in ((below, limit.lo), (limit.hi + 1e-3, limit.hi)):
        with pytest.raises(ConfigError) as exc:
            load_scenario(scenario, {key: value})
        msg = str(exc.value)
        assert msg.startswith(f"{scenario}: {named}: {value}") and "is out of range: must be" in msg, msg
        assert msg.split("must be ")[1].split()[1] == f"{bound:g}", msg


def test_obstacle_length_error_names_the_range(scenario):
    with pytest.raises(ConfigError, match=r"obstacle\[0\]\.length: 60\.0 m is out of range: must be <= 50 m$"):
        load_scenario(scenario, {"obstacle.length": 60.0})
    with pytest.raises(ConfigError, match=r"obstacle\[0\]\.length: 0\.05 m is out of range: must be >= 0\.1 m$"):
        load_scenario(scenario, {"obstacle.length": 0.05})


def test_indexed_obstacle_overrides_and_the_obstacle_count(tmp_path):
    """obstacle[i].key sets the i-th [[obstacle]] table's key, obstacle.count keeps the first n (after the
    other overrides); an index beyond the tables, a count beyond them and an index on a single table are
    ConfigErrors naming the key."""
    (tmp_path / "net.xml").write_text("<net/>")
    path = tmp_path / "s.toml"
    path.write_text(BASE + '[[obstacle]]\nedge = "e0"\n[[obstacle]]\nedge = "e0"\n')
    sc = load_scenario(path, {"obstacle[2].pos": 33.0, "obstacle[1].speed_kmh": 50.0})
    assert [o.pos for o in sc.obstacles] == [0.0, 0.0, 33.0] and sc.obstacles[1].speed_kmh == 50.0
    assert len(load_scenario(path, {"obstacle.count": 1, "obstacle[2].pos": 5.0}).obstacles) == 1
    for bad, key in (({"obstacle[3].pos": 1.0}, "obstacle\\[3\\].pos"), ({"obstacle.count": 4}, "obstacle.count")):
        with pytest.raises(ConfigError, match=key):
            load_scenario(path, bad)
    with pytest.raises(ConfigError, match="one table"):
        load_scenario(path, {"ego[1].lane": 1})


def test_a_scripted_lane_change_needs_both_keys(tmp_path):
    """change_lane_at_s and change_to_lane go together; each is range-checked like the other keys."""
    (tmp_path / "net.xml").write_text("<net/>")
    path = tmp_path / "s.toml"
    path.write_text(BASE + "change_lane_at_s = 1.0\nchange_to_lane = 1\n")
    ob = load_scenario(path).obstacles[0]
    assert (ob.change_lane_at_s, ob.change_to_lane) == (1.0, 1)
    path.write_text(BASE + "change_lane_at_s = 1.0\n")
    with pytest.raises(ConfigError, match="go together"):
        load_scenario(path)
    path.write_text(BASE + "change_lane_at_s = -1.0\nchange_to_lane = 1\n")
    with pytest.raises(ConfigError, match="change_lane_at_s"):
        load_scenario(path)
