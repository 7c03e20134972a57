"""Probe hooks: explicit points where a caller observes one run, or injects a planner fault.

`Probes` is handed down explicitly: `ecas.tools.run.run_scenario(..., probes=)` -> `build_stack`
(wrap_planner) and `CoSim` / `EgoEngine` (on_plant_input) -> `make_channel` / `CanChannel`
(on_can_frames) -> `TargetEcu` (on_ecu_receive, on_ecu_output). Every hook is optional; without
probes (None, the default) each site costs one `is not None` test. The hardening campaign
(`ecas check`, tools/check/) records with them what the ECU accepted or rejected and what the plant
got, and wraps the planner to inject its faults; nothing in a run depends on them otherwise.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from ecas.bridge.can.e2e import E2EStatus
    from ecas.bridge.can.ecu import EcuOutput

CanFrames = Sequence[tuple[int, Any]]  # (frame ID, data: bytes or bytearray) of one 10 ms cycle


@dataclass(frozen=True)
class Probes:
    """Optional hooks of one run (module docstring); each is called synchronously, in the loop's order."""

    # build_stack: planner -> the planner the loop uses (a wrapper that injects faults, or a replacement)
    wrap_planner: Callable[[Any], Any] | None = None
    # EgoEngine, every 10 ms: (steering [rad], four wheel torques [N m]) just before the plant advances
    on_plant_input: Callable[[float, Sequence[float]], None] | None = None
    # CanChannel, every 10 ms: (cycle, the controller's frames) before fault injection and the bus
    on_can_frames: Callable[[int, CanFrames], None] | None = None
    # TargetEcu, every received frame: (frame ID, data, E2E status or None for a foreign ID, leaked:
    # the frame was rejected and yet its values reached the ECU's targets; must never be True)
    on_ecu_receive: Callable[[int, Any, E2EStatus | None, bool], None] | None = None
    # TargetEcu, every cycle: the output the ECU hands the plant
    on_ecu_output: Callable[[EcuOutput], None] | None = None
