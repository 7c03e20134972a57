"""The road-aligned local frame of a planner step and the records of a step's front end.

Each step's QP is set in a frame with its origin at the ego's projection on the reference and its x
axis along psi_ref there (docs/architecture.md, "Modelling notes": the paper's LTI model assumes small
headings, which holds in this frame on any curve). `Horizon` is what the obstacle rows need of the
step, `Step` everything the QP assembly and the planners' hooks read.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import numpy.typing as npt

from ..constraints import HalfPlane
from ..reference import Projection
from ..types import EgoState


class Frame:
    """Road-aligned local frame: origin (ox, oy), x axis at angle th [rad]."""

    def __init__(self, ox: float, oy: float, th: float):
        self.ox, self.oy, self.th = ox, oy, th
        self.c, self.s = math.cos(th), math.sin(th)

    def to_local(self, x: npt.ArrayLike, y: npt.ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        dx, dy = np.asarray(x) - self.ox, np.asarray(y) - self.oy
        return self.c * dx + self.s * dy, -self.s * dx + self.c * dy

    def to_global(self, x: npt.ArrayLike, y: npt.ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        xa, ya = np.asarray(x), np.asarray(y)
        return self.ox + self.c * xa - self.s * ya, self.oy + self.s * xa + self.c * ya

    def halfplanes_to_global(self, rows: np.ndarray, active: np.ndarray) -> list[HalfPlane]:
        """The active rows [ax, ay, b] (rows 0, 1: road, the rest: obstacles) as global half-planes:
        a . p_l <= b with p_l = R^T (p - o)  <=>  (R a) . p <= b + (R a) . o."""
        idx = np.flatnonzero(active)
        r = rows[idx]
        gx = self.c * r[:, 0] - self.s * r[:, 1]
        gy = self.s * r[:, 0] + self.c * r[:, 1]
        gb = r[:, 2] + gx * self.ox + gy * self.oy
        return [HalfPlane(gx[i], gy[i], gb[i], "road" if h < 2 else "obstacle") for i, h in enumerate(idx.tolist())]


class Horizon(NamedTuple):
    """The ego and the reference over one step's horizon, in the step's local frame."""

    frame: Frame
    s0: float  # m, the ego's arc length
    xi0: np.ndarray  # (4,) or (6,) the ego's state [x, y, v_x, psi (, v_y, r)]
    pred: np.ndarray  # (N+1, 4) guess of the coming states
    s_pred: np.ndarray  # (N+1,) the reference's arc lengths at the predicted steps
    rx: np.ndarray  # (N+1,) reference points and heading at those arc lengths
    ry: np.ndarray
    rpsi: np.ndarray


@dataclass
class Step:
    """One planner step's front-end output (local frame unless said otherwise)."""

    ego: EgoState
    proj: Projection  # the ego on the reference
    s0: float  # m, the ego's arc length
    frame: Frame
    xi0: np.ndarray  # (4,) [x, y, v_x, psi] of the ego (the dynamic model: (6,), with v_y, r)
    pred: np.ndarray  # (N+1, 4) guess of the coming states
    rs: dict[str, np.ndarray]  # reference samples at the N+1 predicted arc lengths (fixed frame)
    rx: np.ndarray  # (N+1,) reference points and heading in the local frame
    ry: np.ndarray
    rpsi: np.ndarray
    mu: float  # lowest friction over the horizon
    d_max: float  # rad, steering bound of this step
    a_min: float  # m/s^2
    a_max: float
    hp: np.ndarray  # (N, H, 3) half-planes [ax, ay, b]
    active: np.ndarray  # (N, H) bool
    n_obs: int
    engaged: bool
    v_nom: float  # m/s, linearisation speed
