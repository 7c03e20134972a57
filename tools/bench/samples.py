"""Timing samples -> statistics in milliseconds (median, p99, mean, max), and the per-step samples of
one benchmark contender with its phases."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np


def ms_stats(samples_s: Sequence[float] | np.ndarray) -> dict:
    """n, median, p99, mean and max [ms] of samples in seconds (NaN for no samples)."""
    a = np.asarray(samples_s, dtype=float) * 1e3
    if a.size == 0:
        return {"n": 0, "median_ms": math.nan, "p99_ms": math.nan, "mean_ms": math.nan, "max_ms": math.nan}
    return {
        "n": int(a.size),
        "median_ms": float(np.median(a)),
        "p99_ms": float(np.percentile(a, 99)),
        "mean_ms": float(a.mean()),
        "max_ms": float(a.max()),
    }


class Series:
    """Per-step timing samples of one contender."""

    def __init__(self, label: str) -> None:
        self.label = label
        self.total: list[float] = []
        self.phases: dict[str, list[float]] = {}
        self.not_solved = 0
        self.iterations: list[int] = []

    def add(self, total: float, not_solved: bool = False, iterations: int = 0, **phases: float) -> None:
        self.total.append(total)
        self.not_solved += int(not_solved)
        self.iterations.append(iterations)
        for k, v in phases.items():
            self.phases.setdefault(k, []).append(v)

    def summary(self) -> dict:
        out = {
            "label": self.label,
            "step": ms_stats(self.total),
            "not_solved": self.not_solved,
            "iterations_median": float(np.median(self.iterations)) if self.iterations else math.nan,
        }
        tot = float(np.sum(self.total)) or math.nan
        out["phases"] = {k: {**ms_stats(v), "share": float(np.sum(v)) / tot} for k, v in self.phases.items()}
        return out
