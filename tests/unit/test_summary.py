"""summary.json (bridge/summary.py): every field documented with a unit and a meaning; to_dict keeps the
field order, leaves out the absent optional parts, and is what a run writes."""

from __future__ import annotations

from dataclasses import fields

from ecas.bridge.loop import CoSim
from ecas.bridge.stack import StackConfig, build_stack
from ecas.bridge.summary import OPTIONAL, RunSummary
from ecas.bridge.world import AnalyticWorld
from ecas.ego_controller.params import KMH
from ecas.tools.demo import demo_reference


def test_every_field_has_a_unit_and_a_meaning():
    rows = RunSummary.describe()
    assert [r[0] for r in rows] == [f.name for f in fields(RunSummary)] and len(rows) > 50
    assert all(unit and meaning for _, unit, meaning in rows)


def test_a_run_summary_is_to_dict_in_field_order():
    ref = demo_reference()
    d = ref.sample(100.0)
    cfg = StackConfig()
    pl, tv, plant = build_stack(cfg, float(d["x"]), float(d["y"]), float(d["psi"]), 80.0 * KMH)
    s = CoSim(AnalyticWorld(ref, []), ref, pl, tv, plant, cfg.vehicle, cfg.plant).run(0.3).summary
    names = [f.name for f in fields(RunSummary)]
    assert list(s) == [n for n in names if n not in ("can", "realtime")]  # no channel: no "can", "realtime"
    assert list(s["timing_s"]) == ["world_s", "planner_s", "tv_s", "plant_s", "kpi_s"]
    assert s["sim_time_s"] == 0.3 and s["completed"] and s["mrm"] is False and s["mrm_after_failures"] == 7
    assert set(OPTIONAL) <= set(names)
    kept = RunSummary(**{**s, "world_events": None}).to_dict()
    assert "world_events" not in kept and list(kept) == [n for n in list(s) if n != "world_events"]
