"""Real-time mode (`--realtime`): simulation time paced to the wall clock, 1x.

Cycle k is scheduled at wall0 + t_k (t_k its simulation time, wall0 fixed at the first cycle).
`Pacer.wait(t_k)` sleeps until then (a coarse sleep, then a short spin for the last
SPIN_S, since time.sleep overshoots by ~0.1 ms) and records the lateness of the release: the
cycle's jitter. A cycle whose frames leave a whole period or more after their scheduled time has
missed its deadline (its slot on the bus was taken by the next cycle).
"""

from __future__ import annotations

import time

import numpy as np

SPIN_S = 0.0005  # s, busy-wait before a release (sleep granularity)


class Pacer:
    def __init__(self, period_s: float = 0.01, clock=time.perf_counter, sleep=time.sleep):
        self.period_s = period_s
        self.clock, self.sleep = clock, sleep
        self.wall0: float | None = None
        self.late_s: list[float] = []
        self.wait_s = 0.0  # total time spent waiting (not work)

    def wait(self, t_sim: float) -> float:
        """Block until cycle time t_sim on the wall clock; returns the lateness [s] (>= 0)."""
        clock = self.clock
        now = clock()
        if self.wall0 is None:
            self.wall0 = now - t_sim
        target = self.wall0 + t_sim
        if now < target:
            if target - now > SPIN_S:
                self.sleep(target - now - SPIN_S)
            while clock() < target:
                pass
        end = clock()
        self.wait_s += end - now
        late = max(end - target, 0.0)
        self.late_s.append(late)
        return late

    def summary(self) -> dict:
        a = np.asarray(self.late_s) * 1e3 if self.late_s else np.zeros(1)
        return {
            "cycles": len(self.late_s),
            "period_ms": self.period_s * 1e3,
            "deadline_misses": int(np.sum(a >= self.period_s * 1e3)),
            "jitter_ms_p99": float(np.percentile(a, 99)),
            "jitter_ms_median": float(np.median(a)),
            "jitter_ms_max": float(a.max()),
        }


def stats_ms(samples_s) -> dict:
    """n, median, p99 and max [ms] of per-cycle costs in seconds (None for no samples): summary["can"]."""
    a = np.asarray(samples_s, dtype=float) * 1e3
    if a.size == 0:
        return {"n": 0, "median": None, "p99": None, "max": None}
    return {"n": int(a.size), "median": float(np.median(a)), "p99": float(np.percentile(a, 99)), "max": float(a.max())}
