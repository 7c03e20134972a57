"""The judging rules of `ecas check` that need no run: SUMO's per-lane collision reports against the
footprint gaps (ecas.tools.check.sumo_faults.sumo_contacts)."""

from __future__ import annotations

import math

from ecas.tools.check.sumo_faults import SUMO_DISMISS_GAP_M, sumo_contacts


def _summary(events, gaps):
    return {"world_events": {"log": [{"event": k, "id": i} for k, i in events]}, "min_gap_by_obstacle": gaps}


def test_sumo_contacts_pairs_each_ego_report_with_the_other_cars_footprint_gap():
    """Ego reports in either order of the pair get the other car's gap; reports between other cars are not
    ego contacts; an unknown car gets NaN (counted as contact by the callers: NaN > margin is False)."""
    s = _summary(
        [
            ("sumo_collision_ego", "ego -> obstacle0"),
            ("sumo_collision_ego", "car7 -> ego"),
            ("sumo_collision_others", "car1 -> car2"),
            ("sumo_collision_ego", "ego -> ghost"),
        ],
        {"obstacle0": 0.77, "car7": 0.05},
    )
    ids, gaps = sumo_contacts(s)
    assert ids == ["ego -> obstacle0", "car7 -> ego", "ego -> ghost"]
    assert gaps[:2] == [0.77, 0.05] and math.isnan(gaps[2])
    counted = [not g > SUMO_DISMISS_GAP_M for g in gaps]
    assert counted == [False, True, True]  # 0.77 m apart all run: SUMO's lane mapping; 0.05 m: too close


def test_sumo_contacts_without_reports_or_gaps():
    assert sumo_contacts(_summary([], {})) == ([], [])
    ids, gaps = sumo_contacts(
        {"world_events": {"log": [{"event": "sumo_collision_ego", "id": "ego -> a"}]}, "min_gap_by_obstacle": None}
    )
    assert ids == ["ego -> a"] and math.isnan(gaps[0])  # no gaps recorded: counted as contact
