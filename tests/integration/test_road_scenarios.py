"""The road scenarios of sumo_nets/roads/scenarios/ in SUMO, judged independently of ECAS's own logic
(tests/field/field_test.py): the signal state of the ego's link when it leaves each approach lane comes
from the network's fixed-time program (sumolib) at that time and SUMO's record of the ego's lane
(--fcd-output), not from the road model; the route counts as finished when SUMO last saw the ego on the
route's last edge and the run ended at the route's end.

Each scenario: exit code 0, no collision (ECAS's footprint check and SUMO's own), no road departure,
|e_psi| below 0.3 rad (the road model's reference is continuous everywhere), no red-light violation, the
route finished. CI runs one scenario per kind of road the road model must drive (marked slow); the
others run with `pytest -m field` (they take minutes: long waits at signals and junctions)."""

from __future__ import annotations

import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

from tests.field.field_test import SCENARIOS, FieldResult, run_one

ECAS = str(Path(sys.executable).parent / "ecas")
MAX_ABS_EPSI_RAD = 0.3  # the road model's bound where the reference is continuous (it is everywhere)

CI_SET = {
    "mr_ramp_merge": "motorway on-ramp: the acceleration lane ends, traffic in the main lanes",
    "mr_lane_drop": "a lane drop 3 -> 2 with the ego in the lane that ends",
    "mr_off_ramp": "an off-ramp route: lane changes to the right through traffic",
    "grid_turns": "netgenerate grid: right and left turns, a turn that needs a lane change, signals",
    "sj_red_straight": "a signalised junction reached at red, cross traffic on its green",
    "pj_minor_straight": "an unsignalised priority junction: the ego on the minor road yields",
    "om_exit": "an OpenStreetMap motorway: vertex bends, a 2 -> 3 -> 2 lane count change, an off-ramp",
    "ke_same_node": "netconvert's degenerate geometry: a 0.2 m edge at 45 deg between nodes at one point",
}
FIELD_SET = sorted(p.stem for p in SCENARIOS.glob("*.toml") if p.stem not in CI_SET)


@pytest.fixture(scope="module")
def ci_results(tmp_path_factory) -> dict[str, FieldResult]:
    out = tmp_path_factory.mktemp("roads")
    with ThreadPoolExecutor(max_workers=2) as pool:  # each run is its own process (libsumo: one per process)
        futures = {name: pool.submit(run_one, ECAS, SCENARIOS / f"{name}.toml", out) for name in CI_SET}
        return {name: f.result() for name, f in futures.items()}


def _check(r: FieldResult) -> None:
    where = f"{r.name}: {r.error or r.end_reason}; worst e_y {r.worst_ey}; impact {r.impact}; stops {r.stops}"
    assert r.rc == 0, where
    assert not r.collision and r.sumo_collisions == 0, where
    assert not r.road_departure, where
    assert r.max_abs_epsi_rad < MAX_ABS_EPSI_RAD, where
    assert r.red_violations == 0, [p for p in r.signals if p.state in "rR"]
    assert r.route_finished, where


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(CI_SET))
def test_road_scenario_runs_clean(ci_results, name):
    _check(ci_results[name])


@pytest.mark.field
@pytest.mark.parametrize("name", FIELD_SET)
def test_road_scenario_runs_clean_field(tmp_path, name):
    _check(run_one(ECAS, SCENARIOS / f"{name}.toml", tmp_path))
