"""The target-ECU emulator: the receiver side in front of the plant.

Per received frame (`TargetEcu.receive`): CRC and alive counter (bridge/can/e2e.py), then the frame's
time slot; a frame that fails any check is rejected and counted, and never
reaches the plant (the time-slot check only counts: see late_frames). What each check counts (the
fault that shows there, bridge/can/faults.py):

  crc_errors              the CRC over the message's data ID and payload fails        (corrupt)
  wrong_data_id           ... but it is the CRC of another protected ECAS message's data ID: a frame
                          of that message under this ID                                (masquerade)
  counter_repeated        the counter of the last accepted frame again                 (repeat)
  counter_stale           a counter behind the last accepted one                       (reorder, delay)
  counter_wrong_sequence  a counter too far ahead (more than max_delta_counter)
  late_frames             valid and in sequence, but from an earlier cycle than its counter's slot:
                          the ECU's time base is (cycle - n counter) mod 15 n for a message sent every
                          n cycles (its DBC cycle time: 1 for the commands, 10 for the planner status),
                          learned from the first frame (and after every timeout); a frame behind it by
                          1..7 n cycles is late (delay); two consecutive frames late by the same amount
                          mean the time base itself moved (a latency change, clock drift) and it is
                          re-learned. A late frame is counted but accepted: in sequence, it is still the
                          newest valid command (rejecting it would turn every latency step into a
                          timeout); an older frame than the last accepted one is rejected as stale
  frames_lost             counter gaps of accepted frames                              (drop)
  timeouts, safe_state_entries  no accepted frame of a command message for timeout_cycles (silence)

Per 10 ms cycle
(`TargetEcu.cycle`), from the frames accepted in that cycle:

  - timeout: a command message (steering, wheel torques) with no accepted frame for
    `timeout_cycles` cycles puts the ECU into its safe state: wheel torques ramp to zero at
    `safe_torque_ramp_nmps`, steering is held at the last applied angle, the fault flag is set.
    The message's E2E checker re-synchronises on its next valid frame (after an outage the counter
    can be anywhere). The ECU leaves the safe state after `recovery_cycles` consecutive cycles in
    which every command message arrived valid. A message missing for fewer cycles holds its last value.
  - actuator limits, as data (EcuParams.from_plant takes them from PlantParams): the steering
    request is clamped to +-max_steer_rad and slewed at most max_steer_rate_radps; each wheel
    torque is clamped to [-max_brake_torque_nm, max_drive_torque_nm]. Clamps are counted.

The ECU's output is the only command the plant receives. `probes` (bridge/probes.py): on_ecu_receive
sees every received frame with its status, on_ecu_output every cycle's output.
"""

from __future__ import annotations

from dataclasses import dataclass

from ecas.bridge.probes import Probes
from ecas.ego_controller.params import PlantParams, Validated, p

from . import messages as M
from .codec import Codec, default_codec
from .e2e import COUNTER_MODULO, E2EChecker, E2EStatus, counter_of, e2e_crc

LATE_MAX_CYCLES = 7  # a frame 1..7 cycles behind its slot is late; 8..14 (mod 15) means ahead: re-learn the base
SAFE_ENTRY_LOG_MAX = 1000  # safe-state entry cycles kept (for the latency check of the hardening campaign)


@dataclass(frozen=True)
class EcuParams(Validated):
    """Target-ECU settings; the actuator limits default to PlantParams' (use `from_plant`)."""

    cycle_s: float = p(0.01, 0.001, 1.0, "s", "ECU task period (the command frames' cycle time)")
    timeout_cycles: int = p(3, 1, 100, "cycles", "no valid command for this many cycles -> safe state")
    recovery_cycles: int = p(2, 1, 100, "cycles", "consecutive valid cycles to leave the safe state")
    max_delta_counter: int = p(
        3,
        1,
        14,
        "-",
        "E2E Profile 1 MaxDeltaCounter: up to two lost frames are new data (three lost frames are a timeout anyway)",
    )
    safe_torque_ramp_nmps: float = p(
        4000.0, 1.0, 1e6, "N m/s", "safe state: wheel torques ramp to zero at this rate (1000 N m in 0.25 s)"
    )
    max_steer_rad: float = p(0.5, 0.01, 1.2, "rad", "road-wheel angle limit (PlantParams.max_steer_rad)")
    max_steer_rate_radps: float = p(0.6, 0.01, 10.0, "rad/s", "steering slew limit (PlantParams)")
    max_drive_torque_nm: float = p(1200.0, 0.0, 1e5, "N m", "per wheel (PlantParams)")
    max_brake_torque_nm: float = p(2500.0, 0.0, 1e5, "N m", "per wheel (PlantParams)")

    @classmethod
    def from_plant(cls, plant: PlantParams, **changes) -> EcuParams:
        return cls(
            max_steer_rad=plant.max_steer_rad,
            max_steer_rate_radps=plant.max_steer_rate_radps,
            max_drive_torque_nm=plant.max_drive_torque_nm,
            max_brake_torque_nm=plant.max_brake_torque_nm,
            **changes,
        )


@dataclass(frozen=True)
class EcuOutput:
    steer_rad: float
    torques_nm: tuple[float, float, float, float]
    state: int  # messages.ECU_INIT / ECU_ACTIVE / ECU_SAFE
    fault: bool
    e2e_error: bool  # an E2E check failed in this cycle


COUNTER_KEYS = (
    "frames_received",
    "crc_errors",
    "counter_errors",
    "counter_repeated",
    "counter_wrong_sequence",
    "frames_lost",
    "rejected_commands",
    "timeouts",
    "safe_state_entries",
    "limited_commands",
    "steer_rate_limited_cycles",
    "safe_state_cycles",
    "unknown_frames",
    "counter_stale",
    "wrong_data_id",
    "late_frames",
)


def format_e2e(
    crc: int | None,
    repeated: int | None,
    wrong_sequence: int | None,
    stale: int | None,
    lost: int | None,
    wrong_data_id: int | None,
) -> str:
    """The E2E checks' counts in AUTOSAR E2E Profile 1's words, one vocabulary for the ECU's summary
    (`ecas run`) and `ecas can decode`: WRONGCRC (CRC errors; wrong data ID: the CRC of another
    protected message), REPEATED, WRONGSEQUENCE (stale frames, behind the last accepted one,
    included), and the frames lost in the counter gaps of accepted frames (OKSOMELOST). None: not
    known (a remote ECU reports only its diagnostic frame)."""

    def n(v: int | None) -> str:
        return "n/a" if v is None else str(v)

    seq = None if wrong_sequence is None else wrong_sequence + (stale or 0)
    stale_s = f" (stale {stale})" if stale else ""
    return (
        f"CRC errors {n(crc)}, wrong data ID {n(wrong_data_id)}, repeated {n(repeated)}, "
        f"wrong sequence {n(seq)}{stale_s}, lost {n(lost)}"
    )


class TargetEcu:
    """See the module docstring. `receive` every frame of a cycle, then `cycle()` once."""

    def __init__(
        self,
        params: EcuParams | None = None,
        codec: Codec | None = None,
        initial_steer_rad: float = 0.0,
        probes: Probes | None = None,
    ):
        self.p = params or EcuParams()
        self._on_receive = probes.on_ecu_receive if probes is not None else None
        self._on_output = probes.on_ecu_output if probes is not None else None
        codec = codec or default_codec()
        self._codecs = {codec[n].frame_id: codec[n] for n in M.PROTECTED}
        self._checkers = {fid: E2EChecker(fid, self.p.max_delta_counter) for fid in self._codecs}
        self._steer_id = codec[M.STEER_CMD].frame_id
        self._torque_id = codec[M.TORQUE_CMD].frame_id
        self._planner_id = codec[M.PLANNER_STATUS].frame_id
        self._command_ids = (self._steer_id, self._torque_id)
        self.counters = dict.fromkeys(COUNTER_KEYS, 0)
        self.state = M.ECU_INIT
        self.fault = False
        self.steer = float(initial_steer_rad)  # applied (slewed) road-wheel angle request [rad]
        self.torques = (0.0, 0.0, 0.0, 0.0)
        self._steer_target = self.steer
        self._torque_target = self.torques
        self._fresh: dict[int, dict] = {}  # frame ID -> decoded signals accepted in this cycle
        self._missing = dict.fromkeys(self._command_ids, 0)  # cycles since the last accepted frame
        self._timed_out = dict.fromkeys(self._command_ids, False)
        self._seen = dict.fromkeys(self._command_ids, False)
        self._valid_streak = 0
        self._e2e_error = False
        self.last_planner_status: dict | None = None
        # the minimal-risk manoeuvre as the planner status frames report it (the vehicle side's hazard lights)
        self.hazard_lights = False
        self.mrm_seen: dict = {"hazard_first_cycle": None, "cause": None, "standstill_first_cycle": None}
        self.hazard_cycles = 0
        self._ids = tuple(self._codecs)
        self.protected_ids = frozenset(self._ids)  # the controller's E2E-protected frames this ECU checks
        self.cycles = 0  # ECU cycles run; frames received before cycle() belong to cycle number `cycles`
        # time slots: a message sent every n cycles (its DBC cycle time) with counter c belongs to cycle
        # n c + base (mod 15 n); base learned from its first frame
        self._period = {
            fid: max(int(round((c.cycle_time_ms or 10) / (1000.0 * self.p.cycle_s))), 1)
            for fid, c in self._codecs.items()
        }
        self._base: dict[int, int | None] = dict.fromkeys(self._codecs, None)
        self._late_prev = dict.fromkeys(self._codecs, 0)
        self.safe_entry_cycles: list[int] = []

    # ------------------------------------------------------------------ per frame
    def receive(self, frame_id: int, data: bytes | bytearray) -> E2EStatus | None:
        """Check one received frame. None: not a frame for this ECU (ignored)."""
        if self._on_receive is None:
            return self._check(frame_id, data)
        before = self._fresh.get(frame_id)
        st = self._check(frame_id, data)
        leaked = st is not None and not st.accepted and self._fresh.get(frame_id) is not before
        self._on_receive(frame_id, data, st, leaked)
        return st

    def _check(self, frame_id: int, data: bytes | bytearray) -> E2EStatus | None:
        codec = self._codecs.get(frame_id)
        c = self.counters
        if codec is None:
            c["unknown_frames"] += 1
            return None
        c["frames_received"] += 1
        chk = self._checkers[frame_id]
        lost_before, stale_before = chk.lost, chk.stale
        st = chk.check(data)
        if st is E2EStatus.WRONG_CRC:
            if len(data) == 8 and any(o != frame_id and data[0] == e2e_crc(o, data) for o in self._ids):
                c["wrong_data_id"] += 1  # a valid frame of another message under this ID
            else:
                c["crc_errors"] += 1
        elif st is E2EStatus.REPEATED:
            c["counter_errors"] += 1
            c["counter_repeated"] += 1
        elif st is E2EStatus.WRONG_SEQUENCE:
            c["counter_errors"] += 1
            c["counter_stale" if chk.stale > stale_before else "counter_wrong_sequence"] += 1
        if st.accepted and self._timing(frame_id, data, st) is E2EStatus.LATE:
            c["late_frames"] += 1  # counted, and accepted: it is still the newest valid command (module docstring)
        if not st.accepted:
            c["rejected_commands"] += 1
            self._e2e_error = True
            return st
        c["frames_lost"] += chk.lost - lost_before
        try:
            self._fresh[frame_id] = codec.decode(data)
        except Exception:  # a DLC/layout problem a CRC cannot see (e.g. a foreign sender using our ID)
            c["rejected_commands"] += 1
            self._e2e_error = True
        return st

    def _status_frame(self, ps: dict) -> None:
        """The hazard lights follow the planner status frame (on while the MRM is engaged); the first cycle
        they came on, the MRM's cause and the first cycle at standstill are kept (summary["can"]["mrm"])."""
        self.hazard_lights = ps.get("PlannerSt_Hazard", 0) >= 0.5
        seen = self.mrm_seen
        if self.hazard_lights and seen["hazard_first_cycle"] is None:
            seen["hazard_first_cycle"] = self.cycles
            code = int(ps.get("PlannerSt_MrmCause", 0))
            seen["cause"] = next((k for k, v in M.MRM_CAUSE_CODES.items() if v == code), "other")
        if ps.get("PlannerSt_Standstill", 0) >= 0.5 and seen["standstill_first_cycle"] is None:
            seen["standstill_first_cycle"] = self.cycles

    def mrm_summary(self) -> dict:
        """What the vehicle side saw of the minimal-risk manoeuvre: hazard_first_cycle (None: the lights
        never came on), cause, standstill_first_cycle, hazard_cycles (10 ms cycles with the lights on)."""
        return {**self.mrm_seen, "hazard_cycles": self.hazard_cycles}

    def _timing(self, fid: int, data, st: E2EStatus) -> E2EStatus:
        """The time-slot check of a frame that passed CRC and counter (module docstring)."""
        n = self._period[fid]
        off = (self.cycles - n * counter_of(data)) % (COUNTER_MODULO * n)
        base = self._base[fid]
        late = 0 if base is None or st is E2EStatus.INITIAL else (off - base) % (COUNTER_MODULO * n)
        if late == 0 or late > LATE_MAX_CYCLES * n or late == self._late_prev[fid]:
            # on time; or the first frame (learn the base); or earlier than the base (the base frame itself was
            # late); or late like the previous frame (the time base moved): (re-)learn it, accept
            self._base[fid] = off
            self._late_prev[fid] = 0
            return st
        self._late_prev[fid] = late
        return E2EStatus.LATE

    # ------------------------------------------------------------------ per cycle
    def cycle(self) -> EcuOutput:
        p, c = self.p, self.counters
        fresh = self._fresh
        st = fresh.get(self._steer_id)
        tq = fresh.get(self._torque_id)
        ps = fresh.get(self._planner_id)
        if ps is not None:
            self.last_planner_status = ps
            self._status_frame(ps)
        self.hazard_cycles += self.hazard_lights
        all_fresh = True
        newly_timed_out = 0
        for fid in self._command_ids:
            if fid in fresh:
                self._missing[fid] = 0
                self._seen[fid] = True
                self._timed_out[fid] = False
            else:
                all_fresh = False
                self._missing[fid] += 1
                if self._missing[fid] >= p.timeout_cycles and not self._timed_out[fid]:
                    self._timed_out[fid] = True
                    newly_timed_out += 1
                    self._checkers[fid].reset()  # nothing to compare the next counter with: re-sync on it
                    self._base[fid] = None  # and the time base with it
        c["timeouts"] += newly_timed_out
        self._valid_streak = self._valid_streak + 1 if all_fresh else 0

        # targets from the fresh frames (a message missing for < timeout_cycles holds its value)
        if st is not None:
            if st["SteerCmd_Req"] >= 0.5:
                a = st["SteerCmd_Angle"]
                lim = p.max_steer_rad
                if a > lim or a < -lim:
                    a = lim if a > 0 else -lim
                    c["limited_commands"] += 1
                self._steer_target = a
            else:
                self._steer_target = self.steer  # no steering request: hold
        if tq is not None:
            hi, lo = p.max_drive_torque_nm, -p.max_brake_torque_nm
            raw = (tq["TorqueCmd_FL"], tq["TorqueCmd_FR"], tq["TorqueCmd_RL"], tq["TorqueCmd_RR"])
            clamped = tuple(lo if t < lo else hi if t > hi else t for t in raw)
            if clamped != raw:
                c["limited_commands"] += 1
            self._torque_target = clamped  # type: ignore[assignment]

        # state machine
        if self.state != M.ECU_SAFE and newly_timed_out:
            self.state = M.ECU_SAFE
            self.fault = True
            c["safe_state_entries"] += 1
            if len(self.safe_entry_cycles) < SAFE_ENTRY_LOG_MAX:
                self.safe_entry_cycles.append(self.cycles)
        elif self.state == M.ECU_SAFE and self._valid_streak >= p.recovery_cycles:
            self.state = M.ECU_ACTIVE
            self.fault = False
        elif self.state == M.ECU_INIT and all(self._seen.values()):
            self.state = M.ECU_ACTIVE

        if self.state == M.ECU_ACTIVE:
            d = self._steer_target - self.steer
            step = p.max_steer_rate_radps * p.cycle_s
            if d > step or d < -step:
                d = step if d > 0 else -step
                c["steer_rate_limited_cycles"] += 1
            self.steer += d
            self.torques = self._torque_target
        elif self.state == M.ECU_SAFE:
            c["safe_state_cycles"] += 1
            step = p.safe_torque_ramp_nmps * p.cycle_s  # steering held; torques ramp to zero
            self.torques = tuple(0.0 if abs(t) <= step else t - step if t > 0 else t + step for t in self.torques)  # type: ignore[assignment]
        else:  # INIT: no valid command yet: steering held, no torque
            self.torques = (0.0, 0.0, 0.0, 0.0)
        err = self._e2e_error
        self._e2e_error = False
        self._fresh = {}
        self.cycles += 1
        out = EcuOutput(self.steer, self.torques, self.state, self.fault, err)
        if self._on_output is not None:
            self._on_output(out)
        return out

    def output(self) -> EcuOutput:
        """The current output without running a cycle (e.g. the state before the first one)."""
        return EcuOutput(self.steer, self.torques, self.state, self.fault, False)

    def summary(self) -> dict:
        return dict(self.counters)

    def e2e_text(self) -> str:
        """format_e2e of this ECU's counters."""
        c = self.counters
        return format_e2e(
            c["crc_errors"],
            c["counter_repeated"],
            c["counter_wrong_sequence"],
            c["counter_stale"],
            c["frames_lost"],
            c["wrong_data_id"],
        )
