"""The vehicle side as its own process (`ecas ecu`): target-ECU emulator + plant on a CAN bus.

It receives the controller's command frames, runs the ECU (bridge/can/ecu.py), feeds what the ECU
accepted to the plant and sends the feedback frames back. Two clocks:

  sync (default): lock-step with the co-simulation (`ecas run --ecu remote`). SIM_INIT_POS,
      SIM_INIT_MOTION and SIM_SYNC(init) start a session at the controller's start pose; each
      SIM_SYNC(step, k, mu) runs one 10 ms cycle (ECU cycle on the command frames received
      since the previous one, plant step) and is answered by the feedback frames, the SIM_*
      ground-truth frames (pose, velocities, tyre forces, which a real vehicle's localisation and
      estimator would supply) and SIM_ACK(k); SIM_SYNC(stop) ends the session (TECU_DIAG, SIM_ACK).
  wall: the ECU's own 10 ms task on the wall clock, as in front of a real controller or a replayed
      log (`ecas can replay`); only the feedback and diagnostic frames are sent.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

from ecas.ego_controller.errors import EcasError
from ecas.ego_controller.params import PlantParams
from ecas.ego_controller.plant import Plant

from . import messages as M
from .bus import BusSpec, Frame
from .canlog import CanLog
from .channel import CYCLE_S, FeedbackSender
from .codec import Codec, default_codec
from .ecu import EcuParams, TargetEcu


@dataclass
class _Session:
    """The vehicle of one session: the target ECU in front of the plant."""

    ecu: TargetEcu
    plant: Plant


class VehicleNode:
    def __init__(
        self,
        spec: BusSpec,
        plant_params: PlantParams | None = None,
        *,
        log: CanLog | None = None,
        codec: Codec | None = None,
        plant_factory: Callable[..., Plant] | None = None,
    ):
        self.spec = spec
        self.codec = codec or default_codec()
        self.plant_params = plant_params or PlantParams()
        self.ecu_params = EcuParams.from_plant(self.plant_params)
        self.plant_factory = plant_factory or (
            lambda x, y, psi, vx: Plant(params=self.plant_params, x=x, y=y, psi=psi, vx=vx)
        )
        self.log = log
        self.bus = spec.open(M.ids(M.PROTECTED + M.SIM_FROM_CONTROLLER))
        self.fb = FeedbackSender(self.codec, sim=True)
        self.fb_wall = FeedbackSender(self.codec, sim=False)
        self._protected = set(M.ids(M.PROTECTED))
        self._sync_id = self.codec[M.SIM_SYNC].frame_id
        self._init_pos_id = self.codec[M.SIM_INIT_POS].frame_id
        self._init_motion_id = self.codec[M.SIM_INIT_MOTION].frame_id
        self.sessions: list[dict] = []
        self.session: _Session | None = None
        self.send_errors = 0

    # ------------------------------------------------------------------ bus helpers
    def _send(self, frames, t: float) -> None:
        for fid, data in frames:
            try:
                self.bus.send(Frame.make(t, fid, data), timeout=0.05)
            except Exception:
                self.send_errors += 1
                continue
            if self.log is not None:
                self.log.write(t, fid, data, False)

    def _log_rx(self, msg, t: float) -> None:
        if self.log is not None:
            self.log.write(t, msg.arbitration_id, msg.data, True)

    def _feedback(self, s: _Session, out, t: float, sim: bool, diag: bool, ack: tuple[int, int] | None = None) -> None:
        meas = s.plant.measure()
        sender = self.fb if sim else self.fb_wall
        frames = sender.frames(meas, out, s.ecu.counters if diag else None)
        if ack is not None:
            c = self.codec[M.SIM_ACK]
            frames.append((c.frame_id, c.encode(M.sim_ack(*ack))))
        self._send(frames, t)

    def _session_summary(self, s: _Session, cycles: int) -> dict:
        return {"cycles": cycles, **s.ecu.summary(), "send_errors": self.send_errors}

    # ------------------------------------------------------------------ lock-step (co-simulation)
    def serve(self, sessions: int | None = 1, idle_timeout_s: float | None = None) -> list[dict]:
        """Serve `sessions` lock-step sessions (None: until interrupted). Returns their summaries."""
        init_pos = init_motion = None
        cycles = 0
        t = 0.0
        last_rx = time.monotonic()
        codec = self.codec
        while sessions is None or len(self.sessions) < sessions:
            msg = self.bus.recv(0.2)
            if msg is None:
                if idle_timeout_s is not None and time.monotonic() - last_rx > idle_timeout_s:
                    raise EcasError(f"ecas ecu: no frame on {self.spec} for {idle_timeout_s:g} s")
                continue
            last_rx = time.monotonic()
            fid = msg.arbitration_id
            if fid in self._protected:
                if self.session is not None:
                    self._log_rx(msg, t)
                    self.session.ecu.receive(fid, msg.data)
            elif fid == self._init_pos_id:
                init_pos = codec[M.SIM_INIT_POS].decode(msg.data)
            elif fid == self._init_motion_id:
                init_motion = codec[M.SIM_INIT_MOTION].decode(msg.data)
            elif fid == self._sync_id:
                d = codec[M.SIM_SYNC].decode(msg.data)
                cmd, k, mu = int(d["Sync_Command"]), int(d["Sync_Cycle"]), float(d["Sync_Friction"])
                if cmd == M.SYNC_INIT:
                    if init_pos is None or init_motion is None:
                        continue  # an init without its pose frames (e.g. joined mid-way): ignore
                    plant = self.plant_factory(
                        init_pos["Init_X"], init_pos["Init_Y"], init_motion["Init_Psi"], init_motion["Init_Vx"]
                    )
                    s = self.session = _Session(TargetEcu(self.ecu_params, codec), plant)
                    cycles, t = 0, 0.0
                    out = s.ecu.output()
                    self._feedback(s, out, t, sim=True, diag=False, ack=(M.SYNC_INIT, 0))
                elif self.session is None:
                    continue
                elif cmd == M.SYNC_STEP:
                    s = self.session
                    out = s.ecu.cycle()
                    s.plant.advance(CYCLE_S, out.steer_rad, out.torques_nm, (mu, mu, mu, mu))
                    cycles += 1
                    t = (k + 1) * CYCLE_S
                    self._feedback(s, out, t, sim=True, diag=(k + 1) % M.STATUS_EVERY == 0, ack=(M.SYNC_STEP, k))
                elif cmd == M.SYNC_STOP:
                    c = self.fb.diag_frame(self.session.ecu.counters)
                    ack = codec[M.SIM_ACK]
                    self._send([c, (ack.frame_id, ack.encode(M.sim_ack(M.SYNC_STOP, k)))], t)
                    self.sessions.append(self._session_summary(self.session, cycles))
                    self.session = None
                    init_pos = init_motion = None
        return self.sessions

    # ------------------------------------------------------------------ own wall clock
    def run_wall_clock(
        self,
        duration_s: float | None,
        x: float = 0.0,
        y: float = 0.0,
        psi: float = 0.0,
        vx: float = 0.0,
        mu: float = 1.0,
        start_on_frame: bool = False,
    ) -> dict:
        """The ECU's 10 ms task on the wall clock for `duration_s` (None: until interrupted);
        start_on_frame: the task starts with the first command frame (a replay, a late controller)."""
        plant = self.plant_factory(x, y, psi, vx)
        s = self.session = _Session(TargetEcu(self.ecu_params, self.codec), plant)
        k = 0
        late = 0
        if start_on_frame:
            while True:
                msg = self.bus.recv(0.5)
                if msg is not None and msg.arbitration_id in self._protected:
                    self._log_rx(msg, 0.0)
                    s.ecu.receive(msg.arbitration_id, msg.data)
                    break
        t0 = time.perf_counter()
        try:
            while duration_s is None or k * CYCLE_S < duration_s - 1e-9:
                deadline = t0 + (k + 1) * CYCLE_S
                while True:  # this cycle's frames, until the cycle's end
                    remaining = deadline - time.perf_counter()
                    if remaining <= 0:
                        break
                    msg = self.bus.recv(remaining)
                    if msg is not None and msg.arbitration_id in self._protected:
                        self._log_rx(msg, k * CYCLE_S)
                        s.ecu.receive(msg.arbitration_id, msg.data)
                if time.perf_counter() - deadline > CYCLE_S:
                    late += 1
                out = s.ecu.cycle()
                s.plant.advance(CYCLE_S, out.steer_rad, out.torques_nm, (mu, mu, mu, mu))
                k += 1
                self._feedback(s, out, k * CYCLE_S, sim=False, diag=k % M.STATUS_EVERY == 0)
        except KeyboardInterrupt:
            pass
        summary = self._session_summary(s, k)
        summary["late_cycles"] = late
        self.sessions.append(summary)
        return summary

    def close(self) -> None:
        self.bus.shutdown()
        if self.log is not None:
            self.log.close()
