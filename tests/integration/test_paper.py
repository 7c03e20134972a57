"""`ecas paper --quick`: both tables, claims.md and the figures from a reduced grid."""

from __future__ import annotations

import csv

import pytest

from ecas.ego_controller.mpc.registry import available_planners
from ecas.tools.paper import run_paper

SPEED_COLS = [
    "planner",
    "speed_kmh",
    "iaca_delta_rad",
    "iaca_ax_mps2",
    "max_abs_ey_m",
    "min_gap_m",
    "collision",
    "paper_iaca_delta_rad",
    "paper_iaca_ax_mps2",
]
RADIUS_COLS = [
    "planner",
    "radius_m",
    "torque_vectoring",
    "iaca_mz_nm",
    "ey_max_m",
    "epsi_max_rad",
    "max_abs_beta_rad",
    "collision",
    "paper_iaca_mz_nm",
    "paper_ey_max_m",
    "paper_epsi_max_rad",
]


@pytest.mark.slow
def test_paper_quick_writes_tables_claims_and_figures(tmp_path):
    """The reduced grid (60/80 km/h; R = 500/750 m, TV on/off) runs every registered planner (one that
    fails to build fails its cases, and this test): the tables have their columns (SPEED_COLS, RADIUS_COLS)
    and one row per (planner, speed) / (planner, radius, TV), the paper's values sit beside ours, claims.md
    lists C1..C9 with a verdict each, and C1 (no collision at high friction) holds."""
    res = run_paper(tmp_path, quick=True, workers=2, progress=False)
    planners = available_planners()
    assert planners == ("nominal", "offset_free", "robust")
    assert res["failed"] == 0
    with (tmp_path / "table_speed.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert all(c in rows[0] for c in SPEED_COLS)
    assert len(rows) == 2 * len(planners)
    assert {r["planner"] for r in rows} == set(planners)
    assert all(r["paper_iaca_delta_rad"] and r["iaca_delta_rad"] for r in rows)
    with (tmp_path / "table_radius.csv").open() as f:
        rows_r = list(csv.DictReader(f))
    assert all(c in rows_r[0] for c in RADIUS_COLS)
    assert len(rows_r) == 2 * 2 * len(planners)
    claims = (tmp_path / "claims.md").read_text()
    for cid in ("C1", "C2", "C3", "C4", "C5", "C6", "C7", "C8", "C9"):
        assert f"| {cid} |" in claims
    assert next(c for c in res["claims"] if c["claim"] == "C1")["holds"] is True
    for png in ("trajectories.png", "iaca_speed.png", "radius.png", "speed_heading.png"):
        assert (tmp_path / png).stat().st_size > 10_000
