"""The shipped decision scenarios (sumo_nets/scenarios/decisions/) in SUMO for every planner: a car alongside
plus a stopped car on either side at 80 and 100 km/h, two stopped cars staggered in two lanes, a cut-in, a
slow truck with a queue in the next lane, stopping behind a stopped car and driving round it once the lane is
free, four road users at once. Every run: completed, no collision (footprints), no road departure; the
decisions are in the summary. Stop then go: the ego ends the run past the stopped car."""

from __future__ import annotations

from pathlib import Path

import pytest

from ecas.ego_controller.mpc.registry import PLANNERS
from ecas.tools.run import run_scenario
from ecas.tools.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]
DIR = ROOT / "sumo_nets" / "scenarios" / "decisions"
NAMES = sorted(p.stem for p in DIR.glob("*.toml"))


def test_the_decision_scenarios_are_shipped():
    """Every case the decision logic is tested on in SUMO is there."""
    want = {f"alongside_{side}_{v}" for side in ("left", "right") for v in (80, 100)}
    assert want | {"staggered_stopped", "cut_in", "slow_truck_queue", "stop_then_go"} <= set(NAMES)


# The planners on the paper's kinematic model (offset-free, robust) against the understeering plant with its
# steering lag (docs/vehicle-model.md): the 100 km/h swerve round the stopped car is not what their model
# predicts. Measured on the integrated stack: offset-free leaves the road (max |e_y| 4.98 m left, 4.73 m
# right), robust hits the stopped car at 1.7 s; offset-free passes the slow truck at 0.26 m. The nominal
# planner (the dynamic single-track prediction) passes all of them. Expected failures until those planners
# predict with the plant's dynamics.
KINEMATIC_MODEL_FAILURES = {
    ("alongside_left_100", "offset_free"): "leaves the road in the 100 km/h swerve (kinematic prediction)",
    ("alongside_left_100", "robust"): "hits the stopped car in the 100 km/h swerve (kinematic prediction)",
    ("alongside_right_100", "offset_free"): "leaves the road in the 100 km/h swerve (kinematic prediction)",
    ("alongside_right_100", "robust"): "hits the stopped car in the 100 km/h swerve (kinematic prediction)",
    ("slow_truck_queue", "offset_free"): "passes the slow truck at 0.26 m, under the 0.3 m bound",
}


# CI runs every scenario with the default (nominal) planner; the other planners' runs are the field tier
# (`pytest -m field`: 18 SUMO runs of ~30 s each).
CASES = [
    pytest.param(name, planner, marks=() if planner == "nominal" else (pytest.mark.field,), id=f"{name}-{planner}")
    for name in NAMES
    for planner in PLANNERS
]


@pytest.mark.slow
@pytest.mark.parametrize(("name", "planner"), CASES)
def test_decision_scenario(name, planner, tmp_path, request):
    """No collision by the project's footprint check (the primary one, ARCHITECTURE), with at least 0.3 m of
    gap; no road departure; completed; the run records its decisions (at least one period with a decision).
    SUMO's own per-lane check is not asserted here: it maps the ego to one lane, and an ego passing a car
    astride the lane line (W = 3 m beside it on 5 m lanes), or a car in the middle of a continuous lane
    change, counts as overlapping at footprint gaps of ~1 m (these scenarios run without SUMO's sublane
    model)."""
    if (name, planner) in KINEMATIC_MODEL_FAILURES:
        request.applymarker(pytest.mark.xfail(strict=True, reason=KINEMATIC_MODEL_FAILURES[name, planner]))
    sc = load_scenario(DIR / f"{name}.toml", {"controller.planner": planner})
    s = run_scenario(sc, tmp_path, plots=False, quiet=True)
    assert s["planner"] == planner and s["completed"], s["end_reason"]
    assert not s["collision"] and s["min_gap_m"] > 0.3, (s["min_gap_m"], s["impact_obstacle"])
    assert not s["road_departure"], s["max_abs_ey_m"]
    assert sum(s["decisions"]["chosen_periods"].values()) > 0
    if name == "stop_then_go":
        import numpy as np

        from ecas.bridge.engine_records import TRACE_COLUMNS

        trace = np.genfromtxt(tmp_path / "trace.csv", delimiter=",", skip_header=1)
        v, s_ego = trace[:, TRACE_COLUMNS.index("vx")], trace[:, TRACE_COLUMNS.index("s")]
        assert np.min(v) < 1.0  # it stopped (or nearly) behind the stopped car ...
        assert s_ego[-1] > 260.0  # ... and went round it (its centre at s = 252 m)
