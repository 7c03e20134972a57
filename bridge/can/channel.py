"""The CAN interface of one run, as the co-simulation loop sees it.

`CoSim(..., channel=ch)` calls, in every 10 ms cycle,

    steer, torques = ch.tick(t0, tick, steer, torques, plan, plan_time_s)   # after the CommandGuard
    plant.advance(0.01, steer, torques, mu)                                  # what the ECU accepted
    meas_for_controller = ch.feedback(t1, plant.measure())

and `ch.finish(sim_time)` at the end (summary["can"], summary["realtime"]). `probes` (bridge/probes.py):
on_can_frames sees each cycle's frames before fault injection; the target ECU gets on_ecu_receive and
on_ecu_output.

`CanChannel` (the in-process target ECU): the controller side turns the command into E2E-protected
frames (steering, four wheel torques; the planner status every 100 ms), the fault injector (if
any) sits between it and the bus, the frames travel over the python-can bus to the ECU side's bus,
the target-ECU emulator checks them and decides what the plant gets. After the plant step the
vehicle side sends the sensor feedback (wheel speeds; yaw rate, accelerations, steering angle and
the ECU state; diagnostics every 100 ms), which the controller side decodes: its torque vectoring
reads yaw rate and steering angle from those frames (quantised as on a real bus); pose, speed and
the tyre-force estimates, which a real vehicle's localisation and estimator would supply, come
from the plant directly.

`RemoteCanChannel` + `RemotePlant`: the target ECU and the plant run in another process
(`ecas ecu`); the loop drives them in lock-step with the SIM_* co-simulation frames, and every
input of the controller comes back over the bus. `DirectChannel`: `--can none` with `--realtime`.

Log files (`--can-log`, python-can's writers by extension) hold what was on the wire (after fault
injection) as the controller side sees it (commands Tx, feedback Rx), stamped with simulation time.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import can

from ecas.bridge.probes import Probes
from ecas.ego_controller.errors import ConfigError, EcasError
from ecas.ego_controller.params import PlantParams
from ecas.ego_controller.types import VehicleMeasurement

from . import messages as M
from .bus import IN_PROCESS, BusSpec, Frame
from .canlog import CanLog, open_log
from .codec import Codec, EncodeRefused, default_codec
from .e2e import E2ESender, e2e_crc
from .ecu import EcuOutput, EcuParams, TargetEcu
from .faults import KEYS as FAULT_KEYS
from .faults import FaultInjector, FaultSpec
from .fused_codec import ProtectedEncoder, SaturatedEncoder, TupleDecoder
from .pacing import Pacer, stats_ms

CYCLE_S = 0.01  # s, command and feedback frames (the torque-vectoring rate)
SEND_TIMEOUT_S = 0.05  # s, a send that cannot complete in this time is a counted send error
RX_WAIT_S = 0.05  # s, asynchronous buses: how long a side waits for the frames of one cycle
REMOTE_TIMEOUT_S = 5.0  # s, lock-step: how long the controller waits for the vehicle side's cycle


class CommandSender:
    """Controller side: commands -> E2E-protected frames.

    With `limits` (the ECU's actuator limits, EcuParams), a finite command is first brought inside
    them: the steering angle clamped to +-max_steer_rad and slewed at most max_steer_rate_radps from
    the angle sent in the previous frame, on the DBC signal's own grid (so that the decoded angles of
    two consecutive frames never differ by more than the rate limit allows), each wheel torque clamped
    to [-max_brake_torque_nm, max_drive_torque_nm]; such commands are counted in `limited`. Then
    finiteness and cantools strict encoding (codec.MessageCodec.encode): a command that cannot be
    encoded (NaN, inf, outside the DBC range) is replaced by the safe command (steering held at the
    last angle sent, zero wheel torque) and counted in `replaced`. No frame leaves outside the DBC's
    ranges or the limits (tests/unit/test_limits.py, property-based)."""

    def __init__(
        self, codec: Codec, planner_name: str = "nominal", cycle_s: float = CYCLE_S, limits: EcuParams | None = None
    ):
        self.steer_c, self.torque_c, self.status_c = codec[M.STEER_CMD], codec[M.TORQUE_CMD], codec[M.PLANNER_STATUS]
        self.e2e = {c.frame_id: E2ESender(c.frame_id) for c in (self.steer_c, self.torque_c, self.status_c)}
        # the two 10 ms commands: encode + E2E fused (fused_codec.py), the dictionary path where it must decide
        self._steer_enc = ProtectedEncoder(self.steer_c, M.STEER_SIGNALS)
        self._torque_enc = ProtectedEncoder(self.torque_c, M.TORQUE_SIGNALS)
        self.planner_name = planner_name
        self.cycle_s = cycle_s
        self.rate_lo, self.rate_hi = self.steer_c.ranges["SteerCmd_Rate"]
        self.limits = limits
        self._lsb = self.steer_c.resolution("SteerCmd_Angle")
        if limits is not None:  # whole signal steps: the largest angle and angle change the limits allow
            self._max_q = math.floor(
                min(limits.max_steer_rad, self.steer_c.ranges["SteerCmd_Angle"][1]) / self._lsb + 1e-9
            )
            self._step_q = math.floor(limits.max_steer_rate_radps * cycle_s / self._lsb + 1e-9)
        self.last_angle = 0.0
        self.replaced = 0
        self.limited = 0
        self.status_refused = 0

    def _limit(self, lim: EcuParams, steer: float, torques) -> tuple[float, tuple]:
        out = steer
        if math.isfinite(steer):
            lsb = self._lsb
            last_q = round(self.last_angle / lsb)
            q = min(
                max(round(min(max(steer, -1e3), 1e3) / lsb), last_q - self._step_q, -self._max_q),
                last_q + self._step_q,
                self._max_q,
            )
            out = q * lsb
        lo, hi = -lim.max_brake_torque_nm, lim.max_drive_torque_nm
        tq = tuple(lo if t < lo else hi if t > hi else t for t in torques)  # NaN passes (refused below)
        if (
            math.isfinite(out)
            and all(math.isfinite(t) for t in tq)
            and (abs(out - steer) > 0.5 * self._lsb or tq != tuple(torques))
        ):
            self.limited += 1
        return out, tq

    def _protected(self, codec, builder, *args) -> bytearray:
        sender = self.e2e[codec.frame_id]
        data = codec.encode(builder(*args, sender.counter))  # raises EncodeRefused
        data[0] = e2e_crc(codec.frame_id, data)
        sender.counter = (sender.counter + 1) % 15
        return data

    def _fused(self, enc: ProtectedEncoder, codec, builder, values: tuple, *args) -> bytearray:
        """_protected(codec, builder, *args) through the fused encoder (the same bytes; values are the
        signals in enc.signals' order), the dictionary path where the fused one declines."""
        sender = self.e2e[enc.frame_id]
        data = enc.encode(sender.counter, values)
        if data is None:
            return self._protected(codec, builder, *args)
        sender.counter = (sender.counter + 1) % 15
        return data

    def command_frames(self, steer: float, torques) -> list[tuple[int, bytearray]]:
        if self.limits is not None:
            steer, torques = self._limit(self.limits, steer, torques)
        rate = (steer - self.last_angle) / self.cycle_s
        if rate == rate:  # the rate is informational: saturate it at the signal's range (NaN is left to fail)
            rate = min(max(rate, self.rate_lo), self.rate_hi)
        sc, tc = self.steer_c, self.torque_c
        s_ctr, t_ctr = self.e2e[sc.frame_id].counter, self.e2e[tc.frame_id].counter
        try:
            out = [
                (sc.frame_id, self._fused(self._steer_enc, sc, M.steer_cmd, (1, steer, rate), steer, rate, True)),
                (tc.frame_id, self._fused(self._torque_enc, tc, M.torque_cmd, tuple(torques), torques)),
            ]
        except EncodeRefused:
            self.replaced += 1
            self.e2e[sc.frame_id].counter, self.e2e[tc.frame_id].counter = s_ctr, t_ctr
            steer = self.last_angle
            out = [
                (sc.frame_id, self._protected(sc, M.steer_cmd, steer, 0.0, True)),
                (tc.frame_id, self._protected(tc, M.torque_cmd, (0.0, 0.0, 0.0, 0.0))),
            ]
        self.last_angle = steer
        return out

    def status_frame(self, plan, plan_time_s: float) -> tuple[int, bytearray] | None:
        info = plan.info  # mrm: the engine's minimal-risk manoeuvre (hazard lights, its cause)
        try:
            data = self._protected(
                self.status_c,
                M.planner_status,
                self.planner_name,
                plan.status,
                plan.fallback,
                bool(info.get("engaged", False)),
                plan_time_s * 1e3,
                plan.iterations,
                info.get("mrm_cause", "planner_failures") if info.get("mrm", False) else None,
                bool(info.get("standstill", False)),
            )
        except EncodeRefused:
            self.status_refused += 1
            return None
        return self.status_c.frame_id, data


class FeedbackSender:
    """Vehicle side: sensor values and the ECU state -> feedback frames (saturating, like sensors)."""

    def __init__(self, codec: Codec, sim: bool = False):
        self.ws, self.vd, self.dg = codec[M.WHEEL_SPEEDS], codec[M.VEHICLE_DYNAMICS], codec[M.DIAG]
        self.sim = [codec[n] for n in M.SIM_FEEDBACK] if sim else []
        self._ws_enc = SaturatedEncoder(self.ws, M.WHEEL_SPEED_SIGNALS)
        self._vd_enc = SaturatedEncoder(self.vd, M.VEHICLE_DYNAMICS_SIGNALS)

    def frames(self, meas: VehicleMeasurement, out: EcuOutput, diag: dict | None = None) -> list[tuple[int, bytearray]]:
        ws = self._ws_enc.encode(meas.omega)  # fused (fused_codec.py); None: NaN, the dictionary path refuses it
        if ws is None:
            ws = self.ws.encode_saturated(M.wheel_speeds(meas.omega))
        vd = self._vd_enc.encode((meas.r, meas.ax, meas.ay, meas.delta, out.state, int(out.fault), int(out.e2e_error)))
        if vd is None:
            vd = self.vd.encode_saturated(M.vehicle_dynamics(meas, out.state, out.fault, out.e2e_error))
        fr = [(self.ws.frame_id, ws), (self.vd.frame_id, vd)]
        if diag is not None:
            fr.append(self.diag_frame(diag))
        for codec, values in zip(self.sim, M.sim_feedback(meas) if self.sim else (), strict=False):
            fr.append((codec.frame_id, codec.encode_saturated(values)))
        return fr

    def diag_frame(self, counters: dict) -> tuple[int, bytearray]:
        c = counters
        return self.dg.frame_id, self.dg.encode_saturated(
            M.diag(c["crc_errors"], c["counter_errors"], c["rejected_commands"], c["safe_state_entries"], c["timeouts"])
        )


class _BusSide:
    """One side's python-can bus with the channel's send/drain discipline."""

    def __init__(self, spec: BusSpec, receive_ids, log: CanLog | None, log_as_rx: bool):
        self.bus = spec.open(receive_ids)
        self.sync = spec.synchronous
        self.log, self.log_as_rx = log, log_as_rx
        self.sent = 0
        self.received = 0
        self.send_errors = 0
        self.rx_shortfalls = 0  # cycles in which fewer frames than sent arrived within RX_WAIT_S

    def transmit(self, frames, t: float, count: bool = True) -> int:
        """Send the frames (a full queue or a bus error is a counted send error, never a hang).
        count=False: co-simulation frames, not part of the bus traffic counts."""
        n = 0
        bus, log, make = self.bus, self.log, Frame.make
        for fid, data in frames:
            msg = make(t, fid, data)
            try:
                bus.send(msg, timeout=SEND_TIMEOUT_S)
            except can.CanError:
                self.send_errors += 1
                continue
            n += 1
            if log is not None:
                log.write(t, fid, data, self.log_as_rx)
        if count:
            self.sent += n
        return n

    def drain(self, expected: int, handle, full: bool = True) -> int:
        """Receive everything queued (at least `expected` frames on asynchronous buses, waiting up to
        RX_WAIT_S). On the synchronous virtual bus the `expected` frames are all there is (its channel
        name is unique to the run); `full=False` then spares the final empty poll."""
        bus = self.bus
        got = 0
        deadline = None
        quick = self.sync and not full
        while True:
            if quick and got >= expected:
                break
            msg = bus.recv(0.0)
            if msg is None:
                if self.sync or got >= expected:
                    break
                now = time.perf_counter()
                if deadline is None:
                    deadline = now + RX_WAIT_S
                elif now > deadline:
                    self.rx_shortfalls += 1
                    break
                msg = bus.recv(0.001)
                if msg is None:
                    continue
            handle(msg)
            got += 1
        self.received += got
        return got

    def close(self) -> None:
        self.bus.shutdown()


class CanChannel:
    """Controller, fault injector, bus and the in-process target-ECU emulator (module docstring)."""

    mode = "in_process"

    def __init__(
        self,
        bus: BusSpec,
        plant: PlantParams | None = None,
        *,
        ecu: EcuParams | None = None,
        faults: FaultSpec | None = None,
        log_path: str | Path | None = None,
        realtime: bool = False,
        planner_name: str = "nominal",
        codec: Codec | None = None,
        probes: Probes | None = None,
    ):
        if bus.kind == "none":
            raise ConfigError("--can none has no bus: use DirectChannel (or channel=None)")
        self.spec = bus
        self.codec = codec or default_codec()
        self.plant_params = plant or PlantParams()
        self.ecu_params = ecu or EcuParams.from_plant(self.plant_params)  # actuator limits as data
        self.sender = CommandSender(self.codec, planner_name, limits=self.ecu_params)
        self.injector = FaultInjector(faults) if faults is not None and faults.active else None
        self.faults = faults
        self.pacer = Pacer(CYCLE_S) if realtime else None
        self.log = open_log(log_path)
        self.cycle = 0
        self.cost_s: list[float] = []
        self._tick_cost = 0.0
        self.ctrl_ids = M.ids(M.PROTECTED)
        self.fb_ids = M.ids(M.FEEDBACK + (M.DIAG,))
        self._fb: dict[str, float] = {}
        self._ws_dec = TupleDecoder(self.codec[M.WHEEL_SPEEDS], M.WHEEL_SPEED_SIGNALS)
        self._vd_dec = TupleDecoder(self.codec[M.VEHICLE_DYNAMICS], M.VEHICLE_DYNAMICS_SIGNALS)
        self._ws: tuple[float, ...] | None = None
        self._vd: tuple[float, ...] | None = None
        self.fault_cycles_seen = 0  # cycles the controller saw the ECU's fault flag
        self.feedback_missing = 0
        self.probes = probes
        self._on_frames = probes.on_can_frames if probes is not None else None
        self._setup_sides()

    # ------------------------------------------------------------------ set-up
    def _setup_sides(self) -> None:
        # the log is the controller's view: its transmissions are Tx, the vehicle side's are Rx
        try:
            self.ctrl = _BusSide(self.spec, self.fb_ids, self.log, log_as_rx=False)
            try:
                self.veh = _BusSide(self.spec, self.ctrl_ids, self.log, log_as_rx=True)
            except BaseException:
                self.ctrl.close()
                raise
        except BaseException:
            if self.log is not None:
                self.log.close()
            raise
        self.ecu = TargetEcu(self.ecu_params, self.codec, probes=self.probes)
        self.fb_sender = FeedbackSender(self.codec)
        self._out = EcuOutput(0.0, (0.0, 0.0, 0.0, 0.0), M.ECU_INIT, False, False)

    # ------------------------------------------------------------------ the 10 ms cycle
    def _send_commands(self, t0: float, tick: int, steer: float, torques, plan, plan_time_s: float) -> int:
        if self.pacer is not None:
            self.pacer.wait(t0)
        c0 = time.perf_counter()
        frames = self.sender.command_frames(steer, torques)
        if tick == 0 and plan is not None:
            st = self.sender.status_frame(plan, plan_time_s)
            if st is not None:
                frames.append(st)
        if self._on_frames is not None:
            self._on_frames(self.cycle, frames)
        if self.injector is not None:
            frames = self.injector.process(self.cycle, frames)
        n = self.ctrl.transmit(frames, t0)
        self._tick_cost = time.perf_counter() - c0
        return n

    def tick(self, t0: float, tick: int, steer: float, torques, plan=None, plan_time_s: float = 0.0):
        """Send this cycle's commands; the ECU receives and decides: returns what the plant gets."""
        n = self._send_commands(t0, tick, steer, torques, plan, plan_time_s)
        c0 = time.perf_counter()
        ecu = self.ecu
        self.veh.drain(n, lambda m: ecu.receive(m.arbitration_id, m.data), full=self.cycle % M.STATUS_EVERY == 0)
        self._out = out = ecu.cycle()
        self._tick_cost += time.perf_counter() - c0
        return out.steer_rad, out.torques_nm

    def _on_feedback(self, msg) -> None:
        """The two 10 ms feedback frames decoded to value tuples (fused_codec.TupleDecoder), others to _fb."""
        fid, data = msg.arbitration_id, msg.data
        if fid == self._ws_dec.frame_id:
            v = self._ws_dec.decode(data)
            self._ws = v if v is not None else self._dict_values(fid, data, M.WHEEL_SPEED_SIGNALS)
            return
        if fid == self._vd_dec.frame_id:
            v = self._vd_dec.decode(data)
            self._vd = v if v is not None else self._dict_values(fid, data, M.VEHICLE_DYNAMICS_SIGNALS)
            return
        codec = self.codec.by_id.get(fid)
        if codec is not None:
            self._fb.update(codec.decode(data))

    def _dict_values(self, fid: int, data, signals: tuple[str, ...]) -> tuple[float, ...]:
        d = self.codec.by_id[fid].decode(data)
        self._fb.update(d)
        return tuple(d[name] for name in signals)

    def feedback(self, t1: float, meas: VehicleMeasurement) -> VehicleMeasurement:
        """The vehicle side reports after the plant step; returns the controller's measurement."""
        c0 = time.perf_counter()
        diag = self.ecu.counters if (self.cycle + 1) % M.STATUS_EVERY == 0 else None
        n = self.veh.transmit(self.fb_sender.frames(meas, self._out, diag), t1)
        got = self.ctrl.drain(n, self._on_feedback, full=self.cycle % M.STATUS_EVERY == 0)
        self.cycle += 1
        vd, ws = self._vd, self._ws  # the last decoded values (VEHICLE_DYNAMICS_SIGNALS, WHEEL_SPEED_SIGNALS)
        if got < n or vd is None:
            self.feedback_missing += 1
        self.fault_cycles_seen += int(vd is not None and vd[5] >= 0.5)  # VehDyn_Fault
        out = (
            meas
            if vd is None or ws is None
            else VehicleMeasurement(
                X=meas.X,
                Y=meas.Y,
                psi=meas.psi,
                vx=meas.vx,
                vy=meas.vy,
                r=vd[0],
                ax=vd[1],
                ay=vd[2],
                delta=vd[3],
                omega=(ws[0], ws[1], ws[2], ws[3]),
                fx=meas.fx,
                fy=meas.fy,
                fz=meas.fz,
            )
        )
        self.cost_s.append(self._tick_cost + time.perf_counter() - c0)  # the CAN layer only, not the plant
        return out

    # ------------------------------------------------------------------ end of run
    def _ecu_counts(self) -> dict:
        return dict(self.ecu.counters)

    def summary(self) -> dict:
        e = self._ecu_counts()
        veh: _BusSide | None = getattr(self, "veh", None)  # None: the vehicle side is another process
        inj = dict(self.injector.injected) if self.injector else {"drop": 0, "corrupt": 0, "delay": 0, "repeat": 0}
        return {
            **self._hardening_counts(e),
            "interface": str(self.spec),
            "mode": self.mode,
            "cycles": self.cycle,
            "frames_sent": self.ctrl.sent,
            "frames_received": e.get("frames_received"),
            "feedback_sent": veh.sent if veh else None,
            "feedback_received": self.ctrl.received,
            "crc_errors": e.get("crc_errors"),
            "counter_errors": e.get("counter_errors"),
            "timeouts": e.get("timeouts"),
            "rejected_commands": e.get("rejected_commands"),
            "safe_state_entries": e.get("safe_state_entries"),
            "limited_commands": e.get("limited_commands"),
            "steer_rate_limited_cycles": e.get("steer_rate_limited_cycles"),
            "safe_state_cycles": e.get("safe_state_cycles"),
            "counter": {
                "repeated": e.get("counter_repeated"),
                "wrong_sequence": e.get("counter_wrong_sequence"),
                "stale": e.get("counter_stale"),
                "lost": e.get("frames_lost"),
            },
            "commands_replaced": self.sender.replaced,
            "commands_limited": self.sender.limited,
            "send_errors": self.ctrl.send_errors + (veh.send_errors if veh else 0),
            "rx_shortfalls": self.ctrl.rx_shortfalls + (veh.rx_shortfalls if veh else 0),
            "fault_cycles_seen": self.fault_cycles_seen,
            "feedback_missing": self.feedback_missing,
            "injected": inj,
            "faults": None if self.faults is None else {k: getattr(self.faults, k) for k in FAULT_KEYS},
            "cost_ms_per_cycle": stats_ms(self.cost_s),
            "log": str(self.log.path) if self.log else None,
        }

    def _hardening_counts(self, e: dict) -> dict:
        """The checks of the hardening campaign (`ecas check`): masquerade and late-frame counters, and
        how many ECU cycles each controller stall took to reach the safe state (from the stall's first
        cycle to the ECU cycle that entered it, both counted: 3 with a 3-cycle timeout)."""
        lat = None
        ecu = getattr(self, "ecu", None)
        if self.injector is not None and self.injector.stall_starts and isinstance(ecu, TargetEcu):
            lat = []
            entries = ecu.safe_entry_cycles
            for k in self.injector.stall_starts:
                after = [c for c in entries if c >= k]
                lat.append(after[0] - k + 1 if after else None)
        return {
            "wrong_data_id": e.get("wrong_data_id"),
            "late_frames": e.get("late_frames"),
            "safe_state_latency_cycles": lat,
            "mrm": ecu.mrm_summary() if isinstance(ecu, TargetEcu) else None,  # the hazard lights on the ECU side
        }

    def finish(self, sim_time_s: float) -> tuple[dict, dict | None]:
        """Close the bus and the log; (summary["can"], summary["realtime"] or None)."""
        s = self.summary()
        self.close()
        return s, (self.pacer.summary() if self.pacer else None)

    @property
    def wait_s(self) -> float:
        return self.pacer.wait_s if self.pacer else 0.0

    @property
    def total_cost_s(self) -> float:
        return float(sum(self.cost_s))

    def close(self) -> None:
        for side in (getattr(self, "ctrl", None), getattr(self, "veh", None)):
            if side is not None:
                side.close()
        if self.log is not None:
            self.log.close()
            self.log = None


class DirectChannel:
    """`--can none --realtime`: no bus, the command passes unchanged; only the pacing."""

    mode = "none"

    def __init__(self, realtime: bool = True):
        self.pacer = Pacer(CYCLE_S) if realtime else None
        self.cycle = 0

    def tick(self, t0, tick, steer, torques, plan=None, plan_time_s=0.0):
        if self.pacer is not None:
            self.pacer.wait(t0)
        return steer, torques

    def feedback(self, t1, meas):
        self.cycle += 1
        return meas

    wait_s = property(lambda self: self.pacer.wait_s if self.pacer else 0.0)
    total_cost_s = 0.0

    def finish(self, sim_time_s: float):
        return {"interface": "none", "mode": self.mode, "cycles": self.cycle}, (
            self.pacer.summary() if self.pacer else None
        )

    def close(self) -> None:
        pass


class RemoteCanChannel(CanChannel):
    """The target ECU and the plant in another process (`ecas ecu`), driven in lock-step.

    Per cycle: the command frames (through the fault injector), then SIM_SYNC(step, k, mu); the
    vehicle side runs its ECU cycle and plant step and answers with the feedback frames, the
    SIM_* ground-truth frames and SIM_ACK(k). The ECU's counters come back in TECU_DIAG."""

    mode = "remote"

    def _setup_sides(self) -> None:
        self.fb_ids = M.ids(M.FEEDBACK + (M.DIAG,) + M.SIM_FEEDBACK + (M.SIM_ACK,))
        try:
            self.ctrl = _BusSide(self.spec, self.fb_ids, self.log, log_as_rx=False)
        except BaseException:
            if self.log is not None:
                self.log.close()
            raise
        self._sync_c, self._ack_id = self.codec[M.SIM_SYNC], self.codec[M.SIM_ACK].frame_id
        self._diag_id = self.codec[M.DIAG].frame_id
        self._ack: tuple[int, int] | None = None
        self._diag: dict | None = None
        self._meas: VehicleMeasurement | None = None
        self._mu = 1.0
        self._t = 0.0

    def _on_remote(self, msg) -> None:
        fid = msg.arbitration_id
        codec = self.codec.by_id.get(fid)
        if codec is None:
            return
        d = codec.decode(msg.data)
        if self.log is not None:
            self.log.write(self._t, fid, msg.data, True)
        if fid == self._ack_id:
            self._ack = (int(d["Ack_Command"]), int(d["Ack_Cycle"]))
        elif fid == self._diag_id:
            self._diag = d
        else:
            self._fb.update(d)

    def _await_ack(self, command: int, cycle: int, timeout_s: float) -> None:
        self._ack = None
        deadline = time.perf_counter() + timeout_s
        bus = self.ctrl.bus
        while True:
            remaining = deadline - time.perf_counter()
            if remaining <= 0:
                raise EcasError(
                    f"--can {self.spec}: the vehicle side did not answer cycle {cycle} within "
                    f"{timeout_s:g} s (is `ecas ecu --can {self.spec}` running?)"
                )
            msg = bus.recv(min(remaining, 0.1))
            if msg is None:
                continue
            if msg.arbitration_id != self._ack_id:
                self.ctrl.received += 1
            self._on_remote(msg)
            if self._ack == (command, cycle):
                return

    def _send_sim(self, name: str, values: dict, t: float) -> None:
        c = self.codec[name]
        if self.ctrl.transmit([(c.frame_id, c.encode(values))], t, count=False) != 1:
            raise EcasError(f"--can {self.spec}: cannot send {name}")

    def connect(self, x: float, y: float, psi: float, vx: float, timeout_s: float = REMOTE_TIMEOUT_S):
        """Start a session on the vehicle side at this CG pose and speed; returns its first measurement."""
        pos, motion = M.sim_init(x, y, psi, vx)
        self._send_sim(M.SIM_INIT_POS, pos, 0.0)
        self._send_sim(M.SIM_INIT_MOTION, motion, 0.0)
        self._send_sim(M.SIM_SYNC, M.sim_sync(M.SYNC_INIT, 0, 1.0), 0.0)
        self._await_ack(M.SYNC_INIT, 0, timeout_s)
        self._meas = M.measurement_from(self._fb)
        return self._meas

    def tick(self, t0: float, tick: int, steer: float, torques, plan=None, plan_time_s: float = 0.0):
        self._send_commands(t0, tick, steer, torques, plan, plan_time_s)
        self._t = t0
        return steer, torques  # the vehicle side's ECU decides what its plant gets

    def step_remote(self, mu: float) -> VehicleMeasurement:
        """RemotePlant.advance: run cycle `self.cycle` on the vehicle side and collect its feedback."""
        self._send_sim(M.SIM_SYNC, M.sim_sync(M.SYNC_STEP, self.cycle, mu), self._t)
        self._t = (self.cycle + 1) * CYCLE_S
        self._await_ack(M.SYNC_STEP, self.cycle, REMOTE_TIMEOUT_S)
        self._meas = M.measurement_from(self._fb)
        return self._meas

    def feedback(self, t1: float, meas: VehicleMeasurement) -> VehicleMeasurement:
        fb = self._fb
        self.fault_cycles_seen += int(fb.get("VehDyn_Fault", 0) >= 0.5)
        self.cycle += 1
        self.cost_s.append(self._tick_cost)  # the lock-step round trip is in the plant's time
        return meas

    def _ecu_counts(self) -> dict:
        d = self._diag or {}
        return {
            "frames_received": None,
            "crc_errors": d.get("Diag_CrcErrors"),
            "counter_errors": d.get("Diag_CounterErrors"),
            "rejected_commands": d.get("Diag_Rejected"),
            "safe_state_entries": d.get("Diag_SafeStateEntries"),
            "timeouts": d.get("Diag_Timeouts"),
        }

    def finish(self, sim_time_s: float) -> tuple[dict, dict | None]:
        try:
            self._send_sim(M.SIM_SYNC, M.sim_sync(M.SYNC_STOP, self.cycle, self._mu), self._t)
            self._await_ack(M.SYNC_STOP, self.cycle, REMOTE_TIMEOUT_S)
        except EcasError:
            self._diag = None  # the counters stay unknown; the rest of the summary is still valid
        s = self.summary()
        s["ecu_counters_from"] = "TECU_DIAG" if self._diag is not None else None
        self.close()
        return s, (self.pacer.summary() if self.pacer else None)


class RemotePlant:
    """The loop's plant when the vehicle side is another process: advance() runs one lock-step cycle
    (the inputs are ignored: the remote ECU decides from the frames it received), measure() is
    built from the frames it sent back."""

    def __init__(self, channel: RemoteCanChannel, initial: VehicleMeasurement):
        self.channel = channel
        self._meas = initial
        self.time_s = 0.0

    def advance(self, duration_s: float, steer_cmd_rad: float, torques_nm, mu) -> None:
        if abs(duration_s - CYCLE_S) > 1e-9:
            raise EcasError(f"RemotePlant.advance: the vehicle side steps {CYCLE_S} s cycles, got {duration_s}")
        self._meas = self.channel.step_remote(float(mu[0]))
        self.time_s += duration_s

    def measure(self) -> VehicleMeasurement:
        return self._meas


def make_channel(
    bus: str | BusSpec,
    plant: PlantParams | None = None,
    *,
    faults: str | FaultSpec | None = None,
    log_path=None,
    realtime: bool = False,
    planner_name: str = "nominal",
    remote: bool = False,
    probes: Probes | None = None,
):
    """The channel for `ecas run --can SPEC [--can-fault F] [--can-log FILE] [--realtime] [--ecu remote]`,
    or None for `--can none` without real-time pacing (the loop's direct call, bit-identical)."""
    spec = bus if isinstance(bus, BusSpec) else BusSpec.parse(bus)
    fs = FaultSpec.parse(faults) if isinstance(faults, str) else faults
    if spec.kind == "none":
        if fs is not None and fs.active:
            raise ConfigError("--can-fault needs a bus: with --can none there is nothing to inject faults into")
        if log_path:
            raise ConfigError("--can-log needs a bus: with --can none no frame is sent")
        if remote:
            raise ConfigError("--ecu remote needs a bus that reaches another process (socketcan, udp_multicast)")
        return DirectChannel(realtime) if realtime else None
    if remote and spec.kind in IN_PROCESS:
        raise ConfigError(
            f"--ecu remote: the {spec.kind} bus ({spec}) exists only inside one process; use "
            f"socketcan:vcan0 or udp_multicast"
        )
    cls = RemoteCanChannel if remote else CanChannel
    return cls(spec, plant, faults=fs, log_path=log_path, realtime=realtime, planner_name=planner_name, probes=probes)
