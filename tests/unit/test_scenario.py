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
