"""The road's targets of a planner step: the speed reference along the horizon and the stop lines.

Speed (paper label cost:Nom tracks v_xref; here v_xref per step): the smallest of the ego's desired
speed, the road's speed cap at the step's predicted arc length (Reference.speed_cap: lane limits and a
comfortable curvature speed, planned ahead) and the speed from which the ego still stops comfortably
before each stop line ahead (ego_controller/speed_profile.stop_speed).

Stop lines: a half-plane across the road at the line (the reference's tangent there), shifted back by
the ego's reach ahead of its CG and a margin, in every step of the horizon: t . p_k <= t . P(s_stop) -
(front + margin). It takes a free obstacle row of the QP (soft like them: a line the ego cannot stop
before costs slack, it is not infeasible); with no free row, the farthest obstacle's row.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..reference import Reference
from ..speed_profile import stop_speed
from ..types import StopLine
from .frame import Frame

STOP_MARGIN_M = 1.0  # m, the ego's front stops this far before a stop line (its row)
STOP_TARGET_EXTRA_M = 0.3  # m, the speed reference reaches 0 this much earlier still (no creeping up to the row)
HOLD_SLACK_M = 0.05  # m, a row moved to the ego's CG leaves it this much room (feasible at once)
STOP_REACH_M = 30.0  # m, stop lines farther than this beyond the horizon's reach get no row


def speed_targets(
    v_desired: float | np.ndarray, s_steps: np.ndarray, speed_cap: np.ndarray, stops: Sequence[StopLine], front_m: float
) -> np.ndarray:
    """(N,) speed reference [m/s] at the predicted arc lengths s_steps of steps 1..N."""
    v = np.minimum(v_desired, speed_cap)
    for st in stops:
        v = np.minimum(v, stop_speed(s_steps + front_m + STOP_MARGIN_M + STOP_TARGET_EXTRA_M, st.s_m))
    return v


def stop_rows(
    stops: Sequence[StopLine],
    ref: Reference,
    frame: Frame,
    s0: float,
    horizon_m: float,
    front_m: float,
    hp: np.ndarray,
    active: np.ndarray,
    n_obstacle_rows: int,
    ego_xy_local: tuple[float, float] = (0.0, 0.0),
) -> int:
    """Write the rows of the stop lines within reach into hp/active (rows 2 + n_obstacle_rows .. ; the
    last rows when those are taken); returns how many were written. A line the ego's CG has already
    reached (it crept up, or the line appeared late) is moved to where the CG is: the row holds the ego
    there instead of asking it to drive backwards (an infeasible row the solvers fight at standstill)."""
    H = hp.shape[1]
    due = sorted((st for st in stops if s0 < st.s_m <= s0 + horizon_m + STOP_REACH_M), key=lambda st: st.s_m)
    due = due[: max(H - 2, 0)]
    first = min(2 + n_obstacle_rows, H - len(due))  # free rows first, then the farthest obstacles' rows
    for row, st in enumerate(due, start=first):
        d = ref.sample(st.s_m)
        px, py = frame.to_local(d["x"], d["y"])
        th = float(d["psi"]) - frame.th
        tx, ty = np.cos(th), np.sin(th)
        hp[:, row, 0], hp[:, row, 1] = tx, ty
        b = tx * float(px) + ty * float(py) - (front_m + STOP_MARGIN_M)
        hp[:, row, 2] = max(b, tx * ego_xy_local[0] + ty * ego_xy_local[1] + HOLD_SLACK_M)
        active[:, row] = True
    return len(due)
