"""The planner's decisions among candidate manoeuvres as a run records them (summary.json "decisions",
trace.csv's decision columns).

Each planner period's Plan.info["decision"] (ecas.ego_controller.mpc.candidates) names the chosen
candidate and why every other one was rejected. `DecisionRecord` counts the periods per chosen candidate
and per rejection reason, keeps the changes of choice one by one (the first DECISION_LOG_MAX of them), and
gives the trace its codes: the chosen kind (candidates.KINDS), least harm (0/1) and, for the three basic
candidates, the reason code (candidates.REASONS) of this period.
"""

from __future__ import annotations

from typing import Any

from ecas.ego_controller.mpc.candidates import KINDS, REASONS

DECISION_LOG_MAX = 50  # changes of decision listed one by one in summary["decisions"]["log"]
TRACE_KINDS = ("behind", "left", "right")  # the candidates with a why_<kind> trace column
TRACE_COLUMNS = ("decision", "least_harm", *(f"why_{k}" for k in TRACE_KINDS))


class DecisionRecord:
    """Counts and log of the decisions of one ego's run."""

    def __init__(self) -> None:
        self.chosen: dict[str, int] = {}
        self.rejected: dict[str, dict[str, int]] = {}
        self.least_harm_periods = 0
        self.log: list[dict[str, Any]] = []
        self._last: tuple[str, str] | None = None  # (obstacle, chosen) of the last period with a decision
        self.codes: tuple[float, ...] = (0.0,) * len(TRACE_COLUMNS)  # this period's trace values

    def period(self, t_s: float, info: dict[str, Any] | None) -> None:
        """One planner period's Plan.info["decision"] (None: no obstacle to decide on)."""
        if not info:
            self.codes = (0.0,) * len(TRACE_COLUMNS)
            self._last = None
            return
        kind = str(info.get("chosen", "lane"))
        self.chosen[kind] = self.chosen.get(kind, 0) + 1
        rejected = info.get("rejected", {})
        for k, why in rejected.items():
            per = self.rejected.setdefault(k, {})
            per[why] = per.get(why, 0) + 1
        lh = bool(info.get("least_harm", False))
        self.least_harm_periods += lh
        why = {k: REASONS.index(rejected[k]) if rejected.get(k) in REASONS else 0 for k in TRACE_KINDS}
        why[kind] = REASONS.index("chosen") if kind in why else 0
        self.codes = (
            float(KINDS.index(kind)) if kind in KINDS else -1.0,
            float(lh),
            *(float(why[k]) for k in TRACE_KINDS),
        )
        key = (str(info.get("obstacle", "")), kind)
        if key != self._last and len(self.log) < DECISION_LOG_MAX:
            self.log.append(
                {
                    "t_s": round(t_s, 6),
                    "obstacle": key[0],
                    "chosen": kind,
                    "why": info.get("why", ""),
                    "least_harm": lh,
                    "rejected": dict(rejected),
                    "blockers": dict(info.get("blockers", {})),
                }
            )
        self._last = key

    def summary(self) -> dict[str, Any]:
        return {
            "chosen_periods": dict(self.chosen),
            "rejected_periods": {k: dict(v) for k, v in self.rejected.items()},
            "least_harm_periods": self.least_harm_periods,
            "log": list(self.log),
        }
