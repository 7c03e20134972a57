"""Fault injection between the controller and the target ECU (`--can-fault`).

`FaultSpec.parse("drop=0.05,corrupt=0.01,delay_ms=20,repeat=0.01,seed=1")`:
  drop=P      a frame is not transmitted, with probability P
  corrupt=P   one bit of the frame (any of its 64) is flipped, with probability P; CRC-8 detects
              every single-bit error, so every corrupted frame must show up as a CRC error
  delay_ms=D  frames are transmitted D ms late (rounded up to whole 10 ms cycles: the ECU reads once
              per cycle)
  delay=P     ... only a fraction P of them (default 1: every frame, a transport latency)
  repeat=P    a frame is transmitted twice, with probability P (the copy follows at once)
  reorder=P   a frame is held back and transmitted right after the next frame of the same message
              (the two swap places on the bus), with probability P
  masquerade=P  a frame is transmitted under the arbitration ID of another protected ECAS message
              (a wrong data ID, as from a masquerading or misconfigured sender), with probability P
  silence=P   the controller stalls: with probability P per 10 ms cycle it stops transmitting for
              silence_ms (default 50 ms, i.e. 5 cycles: longer than the ECU's 3-cycle timeout)
  start_s=T, stop_s=T  faults are injected only in this window of simulation time (default: always)
  seed=N      the RNG's seed (random.Random: the same spec gives the same faults on every run)

Every frame draws the same five random numbers whatever happens to it, so one fault decision
never shifts the others; reorder, masquerade and silence draw theirs from a second generator, so
that a spec without them gives the faults it gave before they existed. `injected` counts what was
actually put on the bus: a dropped frame is not also counted as corrupted, a corrupted frame that is
repeated counts twice, a delayed frame still waiting at the end of the run is not counted as
corrupted, a reordered frame counts when it follows its successor, a stall when it begins (frames
not sent during a stall are not counted as dropped). A frame takes at most one of drop,
masquerade, delay and reorder (in that order); corrupt and repeat combine with masquerade and delay.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.params import Validated, nearest, p

KEYS = (
    "drop",
    "corrupt",
    "delay_ms",
    "delay",
    "repeat",
    "reorder",
    "masquerade",
    "silence",
    "silence_ms",
    "start_s",
    "stop_s",
    "seed",
)
INJECTED_KEYS = ("drop", "corrupt", "delay", "repeat", "reorder", "masquerade", "silence")


@dataclass(frozen=True)
class FaultSpec(Validated):
    drop: float = p(0.0, 0.0, 1.0, "-", "probability that a frame is dropped")
    corrupt: float = p(0.0, 0.0, 1.0, "-", "probability that one bit of a frame is flipped")
    delay_ms: float = p(0.0, 0.0, 10_000.0, "ms", "transmission delay of a delayed frame")
    delay: float = p(1.0, 0.0, 1.0, "-", "probability that a frame is delayed (when delay_ms > 0)")
    repeat: float = p(0.0, 0.0, 1.0, "-", "probability that a frame is transmitted twice")
    reorder: float = p(0.0, 0.0, 1.0, "-", "probability that a frame swaps places with the next of its message")
    masquerade: float = p(0.0, 0.0, 1.0, "-", "probability that a frame is sent under another message's ID")
    silence: float = p(0.0, 0.0, 1.0, "-", "probability per cycle that the controller stalls (stops sending)")
    silence_ms: float = p(50.0, 10.0, 10_000.0, "ms", "duration of a stall")
    start_s: float = p(0.0, 0.0, 1e6, "s", "faults are injected from this simulation time on")
    stop_s: float = p(1e6, 0.0, 1e6, "s", "... and before this one")
    seed: int = p(1, 0, 2**63 - 1, "-", "RNG seed")

    @classmethod
    def parse(cls, text: str) -> FaultSpec:
        where = "--can-fault"
        out: dict = {}
        for item in (s.strip() for s in text.split(",")):
            if not item:
                continue
            key, sep, value = item.partition("=")
            key = key.strip()
            if not sep:
                raise ConfigError(f"{where}: {item!r}: expected key=value; keys: {', '.join(KEYS)}")
            if key not in KEYS:
                raise ConfigError(f"{where}: {key}: unknown key{nearest(key, KEYS)}; allowed: {', '.join(KEYS)}")
            try:
                out[key] = int(value) if key == "seed" else float(value)
            except ValueError:
                raise ConfigError(f"{where}: {key}: expected a number, got {value!r}") from None
        try:
            return cls(**out)
        except ConfigError as exc:
            raise ConfigError(f"{where}: {str(exc).removeprefix('FaultSpec.')}") from None

    @property
    def active(self) -> bool:
        return (
            bool(
                self.drop
                or self.corrupt
                or (self.delay_ms and self.delay)
                or self.repeat
                or self.reorder
                or self.masquerade
                or self.silence
            )
            and self.start_s < self.stop_s
        )


class FaultInjector:
    """Applies a FaultSpec to the frames of each cycle. Frames are (frame_id, bytearray) pairs.
    masquerade_ids: the protected messages' IDs; a masqueraded frame goes out under the next one."""

    def __init__(self, spec: FaultSpec, cycle_s: float = 0.01, masquerade_ids: tuple[int, ...] | None = None):
        self.spec = spec
        self.cycle_s = cycle_s
        self.rng = random.Random(spec.seed)
        self.rng2 = random.Random(f"ecas-faults-2-{spec.seed}")  # reorder, masquerade, silence
        self.delay_cycles = math.ceil(spec.delay_ms / 1000.0 / cycle_s - 1e-9)  # the ECU reads once a cycle
        self.silence_cycles = math.ceil(spec.silence_ms / 1000.0 / cycle_s - 1e-9)
        if masquerade_ids is None:
            from . import messages as M

            masquerade_ids = M.ids(M.PROTECTED)
        self.masquerade_ids = tuple(masquerade_ids)
        self._pending: list[tuple[int, int, bytearray, bool]] = []  # (release cycle, frame_id, data, corrupted)
        self._held: dict[int, bytearray] = {}  # reorder: frame ID -> the frame waiting for its successor
        self._stall_until = -1  # the controller transmits nothing in cycles < this
        self.stall_starts: list[int] = []  # cycle of each stall (the ECU's safe-state latency is measured from it)
        self.injected = dict.fromkeys(INJECTED_KEYS, 0)

    def _masquerade_id(self, fid: int) -> int:
        ids = self.masquerade_ids
        if fid in ids:
            return ids[(ids.index(fid) + 1) % len(ids)]
        return ids[0] if ids[0] != fid else ids[-1]

    def process(self, cycle: int, frames: list[tuple[int, bytearray]]) -> list[tuple[int, bytearray]]:
        """The frames to transmit in `cycle`: earlier delayed frames now due, then this cycle's."""
        s, rng, rng2, inj = self.spec, self.rng, self.rng2, self.injected
        t = cycle * self.cycle_s
        active = s.start_s - 1e-9 <= t < s.stop_s - 1e-9
        out: list[tuple[int, bytearray]] = []
        if self._pending:
            keep = []
            for item in self._pending:
                if item[0] <= cycle:
                    out.append((item[1], item[2]))
                    inj["corrupt"] += item[3]
                else:
                    keep.append(item)
            self._pending = keep
        r_silence = rng2.random()
        if cycle >= self._stall_until and active and r_silence < s.silence:
            self._stall_until = cycle + self.silence_cycles
            inj["silence"] += 1
            self.stall_starts.append(cycle)
        stalled = cycle < self._stall_until
        for fid, data in frames:
            r_drop, r_corrupt, r_delay, r_repeat = rng.random(), rng.random(), rng.random(), rng.random()
            bit = rng.randrange(8 * len(data))
            r_reorder, r_masq = rng2.random(), rng2.random()
            if stalled:  # the controller is not sending: nothing of this cycle goes out
                continue
            if not active:
                out.append((fid, data))
                if fid in self._held:
                    out.append((fid, self._held.pop(fid)))
                    inj["reorder"] += 1
                continue
            if r_drop < s.drop:
                inj["drop"] += 1
                continue
            corrupted = r_corrupt < s.corrupt
            if corrupted:
                data = bytearray(data)
                data[bit // 8] ^= 1 << (bit % 8)
            copies = 2 if r_repeat < s.repeat else 1
            out_id = fid
            if r_masq < s.masquerade:
                out_id = self._masquerade_id(fid)
                inj["masquerade"] += copies
            elif self.delay_cycles > 0 and r_delay < s.delay:
                inj["repeat"] += copies - 1
                inj["delay"] += 1
                for _ in range(copies):
                    self._pending.append((cycle + self.delay_cycles, fid, data, corrupted))
                continue
            elif r_reorder < s.reorder and not corrupted and copies == 1 and fid not in self._held:
                self._held[fid] = data  # goes out after the next frame of this message
                continue
            inj["repeat"] += copies - 1
            for _ in range(copies):
                out.append((out_id, data))
                inj["corrupt"] += corrupted
            if fid in self._held:
                out.append((fid, self._held.pop(fid)))
                inj["reorder"] += 1
        return out
