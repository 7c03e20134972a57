"""The engine's small records (the held command, the plan tracking, the manoeuvre window, timings, the
first impact) and its trace: the columns of trace.csv and the buffer that collects them."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .decisions import TRACE_COLUMNS as DECISION_COLUMNS

TRACE_CHUNK_ROWS = 1024  # rows per block of the trace buffer

TRACE_COLUMNS = (
    "t",
    "x",
    "y",
    "psi",
    "vx",
    "vy",
    "r",
    "delta",
    "ax",
    "ey",
    "epsi",
    "beta",
    "mz",
    "T_fl",
    "T_fr",
    "T_rl",
    "T_rr",
    "min_gap_m",
    "delta_cmd",
    "ax_cmd",
    "v_cmd",
    "s",
    "lane_change",  # the road model's lane change in progress or due: +1 left, -1 right, 0 none
    "stop_m",  # m, from the ego's front to the nearest stop line of this period (NaN: none)
    "lane_code",  # index into LoopResult.labels["lane"]: the SUMO lane of the ego's station on its road
    "status_code",  # index into LoopResult.labels["status"]: this period's plan status and mode
    *DECISION_COLUMNS,  # the planner's decision this period (bridge/decisions.py: codes of candidates.KINDS, REASONS)
)


@dataclass
class HeldCommand:
    """The commands held over a planner period (set by every plan; the engine's own law overwrites
    delta_rad and ax_mps2 every tick in LANE_HOLD, EBRAKE and MRM)."""

    delta_rad: float = 0.0  # steering command
    ax_mps2: float = 0.0  # longitudinal acceleration command (v* integrates it: speed_loop.SpeedTarget)


@dataclass
class PlanTracking:
    """The actual path against what the ego follows this period (the paper's tracking of the planned
    trajectory): its poses at k = 0, 1 and the peak errors so far."""

    p0: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0, 0.0])  # [x, y, v, psi] at k = 0
    p1: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0, 0.0])  # ... at k = 1
    ey_max: float = 0.0  # m
    epsi_max: float = 0.0  # rad


@dataclass
class ManoeuvreWindow:
    """The manoeuvre window (IACA, tracking KPIs): while the planner is engaged with an obstacle, and
    after that until the ego is back within RETURNED_EY_M of its lane centre."""

    engaged_once: bool = False
    returned: bool = False
    active: bool = False


@dataclass
class Timings:
    """Wall-clock seconds by part of the loop (summary.json timing_s)."""

    world_s: float = 0.0
    planner_s: float = 0.0
    tv_s: float = 0.0
    plant_s: float = 0.0
    kpi_s: float = 0.0

    def as_dict(self) -> dict[str, float]:
        return {
            "world_s": self.world_s,
            "planner_s": self.planner_s,
            "tv_s": self.tv_s,
            "plant_s": self.plant_s,
            "kpi_s": self.kpi_s,
        }


@dataclass(frozen=True)
class Impact:
    """The first footprint overlap of the run."""

    t_s: float
    speed_kmh: float  # the ego's speed then
    obstacle: str
    ahead: bool  # the obstacle's centre ahead of the ego (False: hit from behind)
    ey_m: float  # the ego's lateral offset from its lane centre then


class TraceBuffer:
    """Rows of TRACE_COLUMNS, collected in blocks of TRACE_CHUNK_ROWS."""

    def __init__(self) -> None:
        self._chunks: list[np.ndarray] = []
        self._buf = np.zeros((TRACE_CHUNK_ROWS, len(TRACE_COLUMNS)))
        self._row = 0

    def append(self, row: tuple[float, ...]) -> None:
        if self._row == self._buf.shape[0]:
            self._chunks.append(self._buf)
            self._buf = np.zeros_like(self._buf)
            self._row = 0
        self._buf[self._row] = row
        self._row += 1

    def array(self) -> np.ndarray:
        if self._chunks:
            return np.vstack([*self._chunks, self._buf[: self._row]])
        return self._buf[: self._row].copy()
