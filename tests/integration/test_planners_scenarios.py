"""The offset-free and robust planners in SUMO: a representative subset of the shipped scenarios (the
paper's case, the tightest paper curve, an overtaking of a moving lead, a braking lead, a 3-lane
S-curve), each with torque vectoring on and off at mu = 1. Every run: no collision (footprints and
SUMO), no road departure, completed. Their results on every shipped scenario: docs/performance.md."""

from __future__ import annotations

from pathlib import Path

import pytest

from ecas.tools.run import run_scenario
from ecas.tools.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]
SUBSET = ["paper_r750_stopped", "curve_r500_mu10", "slow_lead", "braking_lead", "s_curve_3lane"]


@pytest.mark.slow
@pytest.mark.parametrize("tv", [True, False], ids=["tv_on", "tv_off"])
@pytest.mark.parametrize("planner", ["offset_free", "robust"])
@pytest.mark.parametrize("name", SUBSET)
def test_planner_passes_scenario(name, planner, tv, tmp_path):
    sc = load_scenario(
        ROOT / "sumo_nets" / "scenarios" / f"{name}.toml",
        {"controller.planner": planner, "controller.torque_vectoring": tv},
    )
    s = run_scenario(sc, tmp_path, plots=False, quiet=True)
    assert s["planner"] == planner and s["torque_vectoring"] is tv
    assert s["completed"], s["end_reason"]
    assert not s["collision"] and s["min_gap_m"] > 0.3, s["min_gap_m"]
    assert s["sumo_collisions"] == 0
    assert not s["road_departure"], s["max_abs_ey_m"]
    assert s["fallback_brake"] == 0
