"""Cases `can.*`: drop, corrupt, delay, repeat, reorder, masquerade (wrong data ID), silence (controller
stall), one at a time over the virtual bus: the ECU's counter for it equals the injected count, nothing
that failed a check reaches the plant, the safe state within 3 cycles.

`CanRecord` watches the run through its probes (bridge/probes.py): the controller's frames before fault
injection, every frame the target ECU received with its verdict, the ECU's outputs and the plant's inputs.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple

from ecas.bridge.can.e2e import E2EStatus
from ecas.bridge.can.ecu import EcuOutput
from ecas.bridge.probes import CanFrames, Probes

from .common import DEFAULT, CaseResult, run_failed, run_probed, trace_problems


class CanFault(NamedTuple):
    spec: str  # --can-fault, without the window and the seed
    counters: tuple[str, ...]  # the ECU counters that detect it (summed)


CAN_FAULTS = {  # one fault at a time; the window [1 s, duration - 1 s) keeps every injected fault detectable
    "drop": CanFault("drop=0.02", ("frames_lost",)),
    "corrupt": CanFault("corrupt=0.02", ("crc_errors",)),
    "delay": CanFault("delay_ms=20,delay=0.02", ("late_frames", "counter_stale")),
    "repeat": CanFault("repeat=0.02", ("counter_repeated",)),
    "reorder": CanFault("reorder=0.02", ("counter_stale",)),
    "masquerade": CanFault("masquerade=0.02", ("wrong_data_id",)),
    "silence": CanFault("silence=0.005,silence_ms=50", ("safe_state_entries",)),
}
COUNTER_NAMES = {
    "frames_lost": "counter_lost",
    "counter_stale": "counter_stale",
    "counter_repeated": "counter_repeated",
}
CAN_DETAILS = (
    "frames_sent",
    "frames_received",
    "crc_errors",
    "wrong_data_id",
    "counter",
    "late_frames",
    "timeouts",
    "safe_state_entries",
    "rejected_commands",
    "safe_state_latency_cycles",
    "injected",
)


@dataclass
class CanRecord:
    """What the ECU accepted or rejected and what the plant got, over one run."""

    produced: set[tuple[int, bytes]] = field(default_factory=set)  # (ID, data) the controller sent
    rejected: int = 0  # frames the ECU rejected
    leaked: int = 0  # ... whose values reached the ECU's targets all the same
    accepted_foreign: int = 0  # accepted, but not a frame the controller produced for this ID
    ecu_out: list[tuple[float, tuple[float, ...]]] = field(default_factory=list)
    plant_in: list[tuple[float, tuple[float, ...]]] = field(default_factory=list)

    def on_frames(self, cycle: int, frames: CanFrames) -> None:
        self.produced.update((fid, bytes(d)) for fid, d in frames)

    def on_receive(self, fid: int, data: Any, st: E2EStatus | None, leaked: bool) -> None:
        if st is not None and not st.accepted:
            self.rejected += 1
            self.leaked += leaked
        elif st is not None and (fid, bytes(data)) not in self.produced:
            self.accepted_foreign += 1

    def on_output(self, out: EcuOutput) -> None:
        self.ecu_out.append((out.steer_rad, tuple(out.torques_nm)))

    def on_plant_input(self, steer: float, torques: Sequence[float]) -> None:
        self.plant_in.append((steer, tuple(torques)))

    def probes(self) -> Probes:
        return Probes(
            on_plant_input=self.on_plant_input,
            on_can_frames=self.on_frames,
            on_ecu_receive=self.on_receive,
            on_ecu_output=self.on_output,
        )


def case_can(out: str, fault: str, duration_s: float) -> CaseResult:
    spec, counters = CAN_FAULTS[fault]
    rec = CanRecord()
    o = Path(out)
    full = f"{spec},start_s=1.0,stop_s={duration_s - 1.0:g},seed=7"
    rc, s, err = run_probed(DEFAULT, o, rec.probes(), duration_s, can="virtual", can_fault=full)
    if rc != 0:
        return run_failed(rc, err)
    c = s["can"]
    flat = {**c, **{f"counter_{k}": v for k, v in c["counter"].items()}}
    detected = sum(int(flat[COUNTER_NAMES.get(k, k)] or 0) for k in counters)
    injected = c["injected"][fault]
    problems = []
    if injected == 0:
        problems.append("nothing injected")
    if detected != injected:
        problems.append(f"{injected} injected, {detected} detected")
    if rec.leaked or rec.accepted_foreign:
        problems.append(
            f"{rec.leaked} rejected frames reached the ECU's targets, {rec.accepted_foreign} foreign frames accepted"
        )
    if rec.plant_in != rec.ecu_out:
        problems.append("the plant got something else than the ECU's output")
    lat = c.get("safe_state_latency_cycles")
    if fault == "silence" and (not lat or any(x is None or x > 3 for x in lat)):
        problems.append(f"safe-state latency {lat} cycles (at most 3 required)")
    if not s["completed"] or s["collision"]:
        problems.append(f"run {s['end_reason']}, collision {s['collision']}")
    problems += trace_problems(o)
    outcome = f"{' + '.join(counters)} = {detected}; {rec.rejected} frames rejected, none reached the plant" + (
        f"; safe state {max(lat)} cycles after each stall" if fault == "silence" and lat else ""
    )
    return {
        "injected": injected,
        "detected": detected,
        "holds": not problems,
        "outcome": outcome if not problems else "; ".join(problems),
        "details": {"spec": full, "can": {k: c.get(k) for k in CAN_DETAILS}},
    }
