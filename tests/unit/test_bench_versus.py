"""`ecas bench versus` (tools/bench/versus.py): another checkout's ego_controller loaded under its own package
name and run side by side with this version's. The checkout here is this repository itself (the only other
tree a test can count on). No timing is asserted (the figures are the benchmark's, not a test's)."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import pytest

from ecas.ego_controller.errors import ConfigError
from ecas.tools.bench.versus import BASELINE_PACKAGE, bench_versus, load_baseline

ROOT = Path(__file__).resolve().parents[2]


def test_the_baseline_is_the_trees_code_under_its_own_name():
    """The baseline's modules come from TREE/ego_controller and live under BASELINE_PACKAGE; a directory
    without ego_controller/ is a clear error."""
    load_baseline(ROOT)
    reg = sys.modules[f"{BASELINE_PACKAGE}.mpc.registry"]
    assert Path(reg.__file__).resolve() == (ROOT / "ego_controller" / "mpc" / "registry.py").resolve()
    assert reg is not sys.modules["ecas.ego_controller.mpc.registry"]
    with pytest.raises(ConfigError, match="not an ECAS checkout"):
        load_baseline(ROOT / "docs")


def test_both_planners_run_the_recorded_sequence():
    """Five recorded steps, one timed round: both contenders have a sample per step, none unsolved, and a
    finite ratio of the medians."""
    res = bench_versus(ROOT, steps=5, rounds=1)
    for c in res["contenders"].values():
        assert c["step"]["n"] == res["steps"] and c["not_solved"] == 0
    assert math.isfinite(res["ratio_of_medians"]) and len(res["round_ratios"]) == 1
