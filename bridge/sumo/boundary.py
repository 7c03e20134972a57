"""What crosses the SUMO boundary: libsumo's exceptions and SUMO's angle convention.

Every libsumo exception (TraCIException, a SWIG object that does not pickle) is re-raised as
EcasError(str(e) + context) by `Boundary`, so sweeps in worker processes keep the message.

Conventions at this boundary (see ego_controller/types.py):
  SUMO: vehicle position = FRONT-BUMPER centre, angle = degrees CLOCKWISE FROM NORTH.
  ECAS: ego position = centre of gravity, obstacle position = geometric centre,
        heading psi = radians COUNTER-CLOCKWISE FROM +x (east).
  psi = radians(90 - angle_deg);  angle_deg = (90 - degrees(psi)) mod 360.
"""

from __future__ import annotations

import math
from types import TracebackType
from typing import Literal

import libsumo

from ecas.ego_controller.angles import wrap_angle
from ecas.ego_controller.errors import EcasError

try:  # the TraCI client raises its own classes (plugin mode with a user's TraCI connection)
    import traci.exceptions as _traci_exc

    SUMO_ERRORS: tuple[type[BaseException], ...] = (
        libsumo.TraCIException,
        libsumo.FatalTraCIError,
        _traci_exc.TraCIException,
        _traci_exc.FatalTraCIError,
    )
except ImportError:  # pragma: no cover - traci ships with libsumo
    SUMO_ERRORS = (libsumo.TraCIException, libsumo.FatalTraCIError)


class Boundary:
    """`with Boundary("context"):` turns libsumo exceptions into EcasError(str(e) + context)."""

    __slots__ = ("context",)

    def __init__(self, context: str) -> None:
        self.context = context

    def __enter__(self) -> None:
        return None

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> Literal[False]:
        if exc_type is not None and issubclass(exc_type, SUMO_ERRORS):
            # `from None`: the SWIG exception must not travel along as __cause__ (it does not pickle).
            raise EcasError(f"{exc}{self.context}") from None
        return False


def psi_from_sumo_angle(angle_deg: float) -> float:
    """SUMO angle (deg clockwise from north) -> psi (rad counter-clockwise from east), in [-pi, pi)."""
    psi = math.radians(90.0 - angle_deg)
    # wrap_angle's modulo moves an angle that is already in range by up to an ulp (4e-16 rad, enough to
    # change the planner's result in the last printed digit): only an angle outside the range is wrapped
    return psi if -math.pi <= psi < math.pi else float(wrap_angle(psi))


def sumo_angle_from_psi(psi_rad: float) -> float:
    """psi (rad counter-clockwise from east) -> SUMO angle (deg clockwise from north), in [0, 360)."""
    return (90.0 - math.degrees(psi_rad)) % 360.0
