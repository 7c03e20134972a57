"""Soak (the hardening campaign's `soak` case): dense looping traffic on long_loop (36 cars, every one
faster than the ego, so they keep catching up with it, following it, overtaking and cutting back in). CI
runs the 2-minute form; the full 30 minutes: `ECAS_SOAK_MINUTES=30 pytest tests/integration/test_soak.py` or
`ecas check --soak-minutes 30 --only soak` (its figures: docs/performance.md)."""

from __future__ import annotations

import os

import pytest

from ecas.tools.check.common import trace_problems
from ecas.tools.check.soak import SOAK_GROWTH_MAX, SOAK_MIN_VEHICLES, run_soak

MINUTES = float(os.environ.get("ECAS_SOAK_MINUTES", "2"))


@pytest.mark.slow
def test_soak_in_dense_looping_traffic(tmp_path):
    r = run_soak(MINUTES, tmp_path)
    s = r["summary"]
    assert s["completed"] and s["end_reason"] == "duration" and s["sim_time_s"] == 60.0 * MINUTES
    assert r["vehicles"] >= SOAK_MIN_VEHICLES
    assert not s["collision"] and s["sumo_collisions"] == 0 and not s["road_departure"]
    assert s["commands_nonfinite"] == 0 and trace_problems(tmp_path) == []
    # memory: RSS at 1/6 of the run (minute 5 of 30) against the end
    rss = dict(r["rss_mb"])
    assert len(rss) >= MINUTES + 2 and min(rss.values()) > 50.0  # sampled, and plausible
    assert r["growth"] < SOAK_GROWTH_MAX, r["rss_mb"]
    # the world-event detector sees nothing in ordinary traffic (no vehicle vanishes, jumps or pops up)
    assert s["world_events"]["counts"] == {}
    # bounded logging: trace at 10 Hz, obstacle paths at 1 Hz
    assert (tmp_path / "trace.csv").read_text().count("\n") == 1 + 600 * MINUTES
