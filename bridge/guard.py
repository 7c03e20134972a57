"""The command guard: the last line before the actuators (or the CAN sender).

A command that is non-finite or outside the actuator limits never leaves the controller: a non-finite
command becomes the safe command (steering held at the last good value, zero wheel torque), an
out-of-range one is clipped; both are counted (summary.json `commands_nonfinite`, `commands_clipped`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from ecas.ego_controller.params import PlantParams
from ecas.ego_controller.types import Wheels4


class CommandGuard:
    """Clip (or replace) each 10 ms command to the plant's actuator limits, counting what it did."""

    def __init__(self, plant: PlantParams):
        self.max_steer = plant.max_steer_rad  # rad, road-wheel angle limit
        self.t_hi = plant.max_drive_torque_nm  # N m per wheel
        self.t_lo = -plant.max_brake_torque_nm  # N m per wheel
        self.last_steer = 0.0  # rad, the last command let through
        self.nonfinite = 0  # commands replaced by the safe command
        self.clipped = 0  # commands clipped to the limits

    def __call__(self, steer: float, torques: Sequence[float]) -> tuple[float, Wheels4]:
        if not (math.isfinite(steer) and all(math.isfinite(t) for t in torques)):
            self.nonfinite += 1
            return self.last_steer, (0.0, 0.0, 0.0, 0.0)
        s = min(max(steer, -self.max_steer), self.max_steer)
        tq = tuple(min(max(t, self.t_lo), self.t_hi) for t in torques)
        if s != steer or tq != tuple(torques):
            self.clipped += 1
        self.last_steer = s
        return s, tq  # type: ignore[return-value]
