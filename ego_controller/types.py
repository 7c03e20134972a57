"""State and obstacle records exchanged between the planner, the plant and the bridge.

Conventions (everywhere in ECAS): positions are the centre of gravity (ego) or the
geometric centre (obstacles) in metres in a fixed Cartesian frame; headings psi in radians,
counter-clockwise from +x; speeds in m/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .errors import ConfigError
from .params import VEHICLE_LENGTH_M, VEHICLE_WIDTH_M


def _finite(owner: str, **values: float) -> None:
    for name, v in values.items():
        if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v):
            raise ConfigError(f"{owner}.{name}: expected a finite number, got {v!r}")


@dataclass(frozen=True)
class EgoState:
    """Planner input: ego CG pose and longitudinal speed (vx [m/s]); the body lateral velocity vy [m/s] and
    yaw rate r [rad/s] (0 when not given) are read by the dynamic prediction model only
    (MPCParams.slip_model "dynamic")."""

    x: float
    y: float
    psi: float
    vx: float
    vy: float = 0.0
    r: float = 0.0

    def __post_init__(self) -> None:
        # NaN is accepted here on purpose: the planner must detect a bad estimate and fall back
        # (a NaN in the state estimate is a fault the loop survives), so only types are checked.
        for name in ("x", "y", "psi", "vx", "vy", "r"):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or isinstance(v, bool):
                raise ConfigError(f"EgoState.{name}: expected a number, got {v!r}")

    @property
    def finite(self) -> bool:
        """Pose and speed finite (what every planner reads; the dynamic model checks vy and r itself)."""
        return all(math.isfinite(v) for v in (self.x, self.y, self.psi, self.vx))


@dataclass(frozen=True)
class Obstacle:
    """Another road user: geometric centre (x, y) [m], heading psi [rad], speed v [m/s],
    footprint length and width [m]; `id` keeps planner decisions (passing side) sticky."""

    x: float
    y: float
    psi: float
    v: float
    length: float = 4.5
    width: float = 1.8
    id: str = ""

    def __post_init__(self) -> None:
        _finite("Obstacle", x=self.x, y=self.y, psi=self.psi, v=self.v)
        VEHICLE_LENGTH_M.check("Obstacle.length", self.length)  # any road user's size (params: one home)
        VEHICLE_WIDTH_M.check("Obstacle.width", self.width)

    def at(self, t_s: float) -> tuple[float, float]:
        """Constant-velocity prediction of the centre after t_s seconds."""
        return (self.x + self.v * math.cos(self.psi) * t_s, self.y + self.v * math.sin(self.psi) * t_s)


@dataclass(frozen=True)
class StopLine:
    """A line across the road the ego's front must not pass: at arc length s_m [m] of the reference (a
    red or yellow signal's stop line, the entry of a junction where the ego yields, the end of a lane it
    cannot leave yet); reason says which, for logs and the summary."""

    s_m: float
    reason: str = ""

    def __post_init__(self) -> None:
        _finite("StopLine", s_m=self.s_m)


Wheels4 = tuple[float, float, float, float]  # order everywhere: front-left, front-right, rear-left, rear-right


@dataclass(frozen=True)
class VehicleMeasurement:
    """What the plant's sensors (and a tyre-force estimator) report to the lower-level controller.

    Pose X, Y [m] of the CG, psi [rad]; body-frame velocities vx, vy [m/s]; yaw rate r [rad/s];
    body-frame CG accelerations ax, ay [m/s^2]; actual road-wheel angle delta [rad]; wheel speeds
    omega [rad/s]; tyre forces in each wheel's own frame fx, fy [N] and vertical loads fz [N].
    The torque vectoring uses fx, fy, fz as an ideal tyre-force estimator would give them.
    """

    X: float
    Y: float
    psi: float
    vx: float
    vy: float
    r: float
    ax: float
    ay: float
    delta: float
    omega: Wheels4
    fx: Wheels4
    fy: Wheels4
    fz: Wheels4

    @property
    def beta(self) -> float:
        """Sideslip angle at the CG [rad]."""
        return math.atan2(self.vy, max(abs(self.vx), 0.1))
