"""Speed caps along a reference: lane speed limits, a comfortable curvature speed, stop lines.

The planner's speed reference at each predicted step is the smallest of the ego's desired speed,
the cap of the road ahead, and the speed from which the ego can still stop comfortably before a
stop line (a red light, a yield, the end of its lane):

    v_curve(s) = sqrt(a_lat / |kappa(s)|)                  (steady cornering, a_y = v^2 kappa)
    v_cap(s)   = min(v_limit(s), v_curve(s)), then planned ahead backwards with a comfortable
                 deceleration b:  v_cap(s) <= sqrt(v_cap(s')^2 + 2 b (s' - s)) for every s' > s
    v_stop(s)  = sqrt(2 b (s_stop - s))                     (constant deceleration b to the line)

so the ego slows before a turn or a lower limit instead of at it. The cap is computed once per
reference (`road_speed_cap`); stop lines change every period and are closed-form (`stop_speed`).
"""

from __future__ import annotations

import math

import numpy as np

COMFORT_LAT_ACCEL_MPS2 = 3.0  # m/s^2, lateral acceleration of the curvature speed (comfortable driving)
COMFORT_DECEL_MPS2 = 2.0  # m/s^2, deceleration the cap and the stop speed plan with (comfortable braking)
_KAPPA_FLOOR = 1e-9  # 1/m, below this a line counts as straight


def curvature_speed(kappa_1pm: np.ndarray, a_lat_mps2: float = COMFORT_LAT_ACCEL_MPS2) -> np.ndarray:
    """sqrt(a_lat / |kappa|) [m/s] per sample (inf on straights)."""
    k = np.abs(np.asarray(kappa_1pm, dtype=float))
    with np.errstate(divide="ignore"):
        return np.where(k > _KAPPA_FLOOR, np.sqrt(a_lat_mps2 / np.maximum(k, _KAPPA_FLOOR)), np.inf)


def plan_ahead(s_m: np.ndarray, v_cap_mps: np.ndarray, decel_mps2: float = COMFORT_DECEL_MPS2) -> np.ndarray:
    """The largest profile below v_cap that never needs more than decel_mps2 of braking (a backward
    pass: v_i = min(v_cap_i, sqrt(v_{i+1}^2 + 2 b (s_{i+1} - s_i))))."""
    s = np.asarray(s_m, dtype=float)
    v = np.array(v_cap_mps, dtype=float)
    ds = np.diff(s)
    two_b = 2.0 * decel_mps2
    vl = v.tolist()
    for i in range(v.size - 2, -1, -1):
        nxt = vl[i + 1]
        if nxt < vl[i]:
            lim = math.sqrt(nxt * nxt + two_b * ds[i]) if math.isfinite(nxt) else nxt
            if lim < vl[i]:
                vl[i] = lim
    return np.asarray(vl)


def road_speed_cap(
    s_m: np.ndarray,
    kappa_1pm: np.ndarray,
    limit_mps: np.ndarray,
    a_lat_mps2: float = COMFORT_LAT_ACCEL_MPS2,
    decel_mps2: float = COMFORT_DECEL_MPS2,
) -> np.ndarray:
    """The road's speed cap [m/s] per sample: min(limit, curvature speed), planned ahead."""
    cap = np.minimum(np.asarray(limit_mps, dtype=float), curvature_speed(kappa_1pm, a_lat_mps2))
    return plan_ahead(s_m, cap, decel_mps2)


def stop_speed(s_m: np.ndarray | float, s_stop_m: float, decel_mps2: float = COMFORT_DECEL_MPS2) -> np.ndarray:
    """sqrt(2 b (s_stop - s)) [m/s], 0 at and beyond the stop line."""
    gap = np.maximum(s_stop_m - np.asarray(s_m, dtype=float), 0.0)
    return np.sqrt(2.0 * decel_mps2 * gap)
