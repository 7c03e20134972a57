"""`ecas demo` end to end (tools/demo.py): the closed loop without SUMO, its summary and files.

The demo: ego at 80 km/h in the right lane of a two-lane road curving right (R = 750 m), a
stopped car in its lane 120 m ahead; 14 s simulated (~1-2 s of wall time per run).
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from ecas.bridge.engine_records import TRACE_COLUMNS
from ecas.tools.demo import run_demo
from ecas.tools.output import read_trace, trace_columns

KPI_KEYS = (
    "collision",
    "min_gap_m",
    "max_abs_ey_m",
    "max_abs_epsi_rad",
    "max_abs_beta_rad",
    "iaca_delta_rad",
    "iaca_ax_mps2",
    "iaca_mz_nm",
)
OBSTACLE_S_M = 130.0  # run_demo's default obstacle position along the road
LANE_WIDTH_M = 5.0


def _check_run(out, summary: dict) -> None:
    """Shared checks of one demo run: the evasive manoeuvre happened and was safe, the files
    are there and summary.json holds what run_demo returned."""
    assert summary["completed"], summary["end_reason"]
    assert summary["collision"] is False
    assert summary["road_departure"] is False
    # 0.3 m: the planner's lateral margin; the demo passes with ~1.2 m, so 0.3 m only fails
    # when the clearance the planner is built to keep is lost
    assert summary["min_gap_m"] > 0.3
    assert "lead" in summary["min_gap_by_obstacle"]
    data = json.loads((out / "summary.json").read_text())
    for key in KPI_KEYS:
        assert key in data, key
        if key != "collision":
            assert isinstance(data[key], float) and np.isfinite(data[key]), (key, data[key])
    assert data["collision"] is False
    assert set(data["planner_ms"]) == {"median", "p99", "max"}
    pm = data["planner_ms"]
    assert 0.0 < pm["median"] <= pm["p99"] <= pm["max"]
    assert data["min_gap_m"] == pytest.approx(summary["min_gap_m"], rel=1e-12)
    # the ego went round the obstacle, not merely stopped behind it: it ends well past it, and it
    # left its lane centre by more than half a lane on the way (passing on the left)
    header, trace = read_trace(out / "trace.csv")
    assert header == trace_columns()
    s = trace[:, TRACE_COLUMNS.index("s")]
    assert s[-1] > OBSTACLE_S_M + 50.0
    assert data["max_abs_ey_m"] > 0.5 * LANE_WIDTH_M
    assert np.max(trace[:, TRACE_COLUMNS.index("ey")]) > 0.5 * LANE_WIDTH_M


@pytest.mark.slow
def test_demo_default_with_plots(tmp_path):
    """The default demo (nominal MPC on OSQP, torque vectoring on) avoids the stopped car
    without collision or road departure, keeps more than the 0.3 m lateral margin, writes
    summary.json with the KPI keys and planner timings, trace.csv, and two non-empty PNG plots."""
    summary = run_demo(tmp_path, plots=True, quiet=True)
    _check_run(tmp_path, summary)
    for name in ("trajectory.png", "timeseries.png"):
        png = tmp_path / "plots" / name
        assert png.is_file(), name
        data = png.read_bytes()
        assert len(data) > 1000 and data[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("kwargs", [{"solver": "piqp"}, {"tv": False}], ids=["piqp", "tv_off"])
def test_demo_variants(tmp_path, kwargs):
    """The same demo on PIQP, and with torque vectoring off (the MPC alone on the plant):
    no collision, no road departure, the manoeuvre done; no plots requested -> no plot folder."""
    summary = run_demo(tmp_path, plots=False, quiet=True, **kwargs)
    _check_run(tmp_path, summary)
    assert not (tmp_path / "plots").exists()
    if "solver" in kwargs:
        assert summary["solver"] == "piqp"
    if kwargs.get("tv") is False:
        assert summary["torque_vectoring"] is False
