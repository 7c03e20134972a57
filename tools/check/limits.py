"""Case `limits.command_path`: whatever the planner outputs (NaN, +-inf, huge, subnormal, zero, values on
and just beyond each actuator limit, or anything in between), no command frame leaves the controller
outside the DBC's signal ranges, the steering-rate limit or the per-wheel torque limit, and the target
ECU never hands the plant a value outside the actuator limits.

`command_path` (the real 10 ms path of a CAN run: torque vectoring -> CommandGuard -> CommandSender ->
the bytes on the bus, decoded by cantools from the shipped DBC -> TargetEcu) and `limit_violations` are
the shared core: the case feeds them sequences drawn by a seeded numpy generator
(`adversarial_sequences`), tests/unit/test_limits.py property-tests them with hypothesis.
"""

from __future__ import annotations

import functools
import math
import sys
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from ecas.bridge.can.ecu import EcuOutput, EcuParams
from ecas.ego_controller.params import PlantParams
from ecas.ego_controller.torque_vectoring import TorqueVectoring
from ecas.ego_controller.types import VehicleMeasurement

from .common import CaseResult

LIMITS_SEED = 7  # the generator's seed: every run of the case checks the same sequences
COMMAND_SIGNALS = ("SteerCmd_Angle", "SteerCmd_Rate", "TorqueCmd_FL", "TorqueCmd_FR", "TorqueCmd_RL", "TorqueCmd_RR")
SMALLEST_NORMAL = sys.float_info.min  # 2.2e-308: below it (and above 0) a float is subnormal
SPECIAL_VALUES = (
    math.nan,
    math.inf,
    -math.inf,
    0.0,
    -0.0,
    5e-324,  # the smallest subnormal
    -5e-324,
    1e-310,  # subnormal
    -1e-310,
    SMALLEST_NORMAL,
    -SMALLEST_NORMAL,
    1e20,
    -1e20,
    1e300,
    -1e300,
    sys.float_info.max,
    -sys.float_info.max,
)


class PlannerOutput(NamedTuple):
    """One 10 ms cycle's input to the command path."""

    delta_rad: float  # steering command
    ax_mps2: float  # acceleration command
    v_mps: float  # speed command
    torques_nm: tuple[float, float, float, float] | None  # raw wheel torques; None: the torque vectoring's own


class CommandPathRun(NamedTuple):
    frames: list[list[dict[str, float]]]  # per cycle: the decoded steering and torque frames
    applied: list[EcuOutput]  # per cycle: what the ECU hands the plant


@dataclass(frozen=True)
class CommandPathSetup:
    plant: PlantParams  # the actuator limits
    ecu: EcuParams
    db: Any  # cantools database of the shipped DBC
    ranges: dict[str, tuple[Any, Any]]  # signal name -> the DBC's [minimum, maximum]
    tv: TorqueVectoring
    meas: VehicleMeasurement  # the torque vectoring's input: a plant rolling at 22 m/s


@functools.cache
def limits_setup() -> CommandPathSetup:
    import cantools

    from ecas.bridge.can.codec import DBC_PATH
    from ecas.ego_controller.params import TVParams, TyreParams, VehicleParams
    from ecas.ego_controller.plant import Plant

    plant = PlantParams()
    db: Any = cantools.database.load_file(str(DBC_PATH))
    return CommandPathSetup(
        plant=plant,
        ecu=EcuParams.from_plant(plant),
        db=db,
        ranges={s.name: (s.minimum, s.maximum) for m in db.messages for s in m.signals},
        tv=TorqueVectoring(VehicleParams(), TyreParams(), TVParams(), plant),
        meas=Plant(VehicleParams(), TyreParams(), plant, vx=22.0).measure(),
    )


def command_path(outputs: Sequence[PlannerOutput]) -> CommandPathRun:
    """The 10 ms command path of a CAN run (bridge/engine.py, bridge/can/) for these planner outputs,
    from a fresh guard, sender and ECU."""
    from ecas.bridge.can.channel import CommandSender
    from ecas.bridge.can.codec import default_codec
    from ecas.bridge.can.e2e import e2e_crc
    from ecas.bridge.can.ecu import TargetEcu
    from ecas.bridge.guard import CommandGuard

    L = limits_setup()
    guard, sender, ecu = CommandGuard(L.plant), CommandSender(default_codec(), limits=L.ecu), TargetEcu(L.ecu)
    frames, applied = [], []
    for delta, ax, v_cmd, torques in outputs:
        cmd = L.tv.step(delta, v_cmd, ax, L.meas, (1.0, 1.0, 1.0, 1.0))
        steer, tq = guard(delta, torques if torques is not None else cmd.torques_nm)
        cycle = []
        for fid, data in sender.command_frames(steer, tq):
            if len(data) != 8 or data[0] != e2e_crc(fid, data):
                raise AssertionError(f"frame {fid:#x} is not E2E-protected: {bytes(data).hex()}")
            cycle.append(L.db.get_message_by_frame_id(fid).decode(bytes(data), decode_choices=False))
            ecu.receive(fid, data)
        frames.append(cycle)
        applied.append(ecu.cycle())
    return CommandPathRun(frames, applied)


def limit_violations(frames: Sequence[Sequence[dict[str, float]]], applied: Sequence[Any]) -> list[str]:
    """Every way the frames and ECU outputs of command_path break the limits (empty: none)."""
    from ecas.bridge.can import messages as M
    from ecas.bridge.can.channel import CYCLE_S

    L = limits_setup()
    pp, ranges = L.plant, L.ranges
    step = pp.max_steer_rate_radps * CYCLE_S
    bad = []
    prev = 0.0  # the sender starts at 0 rad
    for (steer, torque), out in zip(frames, applied, strict=True):
        for sig in (steer, torque):
            for name, value in sig.items():
                lo, hi = ranges[name]
                if not (math.isfinite(value) and lo <= value <= hi):
                    bad.append(f"{name} = {value} outside the DBC's [{lo}, {hi}]")
        a = steer["SteerCmd_Angle"]
        if abs(a) > pp.max_steer_rad + 1e-12:
            bad.append(f"steering {a} rad beyond +-{pp.max_steer_rad}")
        if abs(a - prev) > step + 1e-12:
            bad.append(f"steering step {a - prev:.6f} rad in 10 ms beyond the rate limit ({step} rad)")
        if abs(steer["SteerCmd_Rate"]) > pp.max_steer_rate_radps + 1e-3:
            bad.append(f"SteerCmd_Rate {steer['SteerCmd_Rate']} beyond {pp.max_steer_rate_radps}")
        prev = a
        for w in M.WHEELS:
            t = torque[f"TorqueCmd_{w}"]
            if not -pp.max_brake_torque_nm <= t <= pp.max_drive_torque_nm:
                bad.append(f"TorqueCmd_{w} = {t} N m beyond the wheel's limits")
        if abs(out.steer_rad) > pp.max_steer_rad + 1e-12 or not all(
            math.isfinite(t) and -pp.max_brake_torque_nm <= t <= pp.max_drive_torque_nm for t in out.torques_nm
        ):
            bad.append(f"ECU output {out.steer_rad}, {out.torques_nm} beyond the actuator limits")
    return bad


def limit_values() -> tuple[float, ...]:
    """Each actuator limit (steering angle, steering step per cycle, steering rate, drive and brake torque)
    and each DBC range bound of the command signals: on it, one ulp beyond it and 0.1 % beyond it, both signs."""
    from ecas.bridge.can.channel import CYCLE_S

    L = limits_setup()
    pp = L.plant
    bounds = {
        pp.max_steer_rad,
        pp.max_steer_rate_radps * CYCLE_S,
        pp.max_steer_rate_radps,
        pp.max_drive_torque_nm,
        pp.max_brake_torque_nm,
        *(abs(b) for name in COMMAND_SIGNALS for b in L.ranges[name]),
    }
    out: list[float] = []
    for b in sorted(bounds):
        for v in (b, float(np.nextafter(b, math.inf)), b * 1.001):
            out += [v, -v]
    return tuple(out)


def adversarial_sequences(n: int, seed: int = LIMITS_SEED) -> Iterator[list[PlannerOutput]]:
    """n sequences of 1..3 planner outputs (consecutive cycles: the rate limit), with raw wheel torques or
    the torque vectoring's own (one half each). Each value: 30 % one of SPECIAL_VALUES, 30 % one of
    limit_values(), 20 % uniform within twice a limit, 20 % +-10^U(-8, 8)."""
    rng = np.random.default_rng(seed)
    special, limits = SPECIAL_VALUES, limit_values()

    def draw() -> float:
        r = rng.random()
        if r < 0.3:
            return float(special[rng.integers(len(special))])
        if r < 0.6:
            return float(limits[rng.integers(len(limits))])
        if r < 0.8:
            b = 2.0 * abs(limits[rng.integers(len(limits))])
            return float(rng.uniform(-b, b))
        return float((1.0 if rng.random() < 0.5 else -1.0) * 10.0 ** rng.uniform(-8.0, 8.0))

    for _ in range(n):
        seq = []
        for _ in range(int(rng.integers(1, 4))):
            delta, ax, v = draw(), draw(), draw()
            torques = None if rng.random() < 0.5 else (draw(), draw(), draw(), draw())
            seq.append(PlannerOutput(delta, ax, v, torques))
        yield seq


def case_limits(out: str, sequences: int) -> CaseResult:
    n = frames_n = failing = 0
    examples: list[dict] = []
    for outputs in adversarial_sequences(sequences):
        try:
            frames, applied = command_path(outputs)
            bad = limit_violations(frames, applied)
        except AssertionError as exc:
            frames, bad = [], [str(exc)]
        n += 1
        frames_n += 2 * len(frames)
        if bad:
            failing += 1
            if len(examples) < 5:
                examples.append({"outputs": repr(outputs), "violations": bad[:3]})
    ok = not failing and n >= sequences
    return {
        "injected": n,
        "detected": failing,
        "holds": ok,
        "outcome": (
            f"{n} sequences ({frames_n} command frames): none beyond the DBC ranges, "
            f"the steering rate or the wheel torque limits"
            if ok
            else f"{failing} sequences with violations, e.g. {examples[0]['violations'] if examples else ''}"
        ),
        "details": {"sequences": n, "frames": frames_n, "seed": LIMITS_SEED, "violations": examples},
    }
