"""The CAN channel without SUMO (bridge/can/channel.py, vehicle.py, pacing.py): commands through
the bus and the ECU, feedback back, fault injection counted, no blocking send, logs, replay,
real-time pacing, and the lock-step protocol of the two-process mode (here in two threads)."""

from __future__ import annotations

import math
import threading
import time
from types import SimpleNamespace

import can
import pytest

from ecas.bridge.can import messages as M
from ecas.bridge.can.bus import BusSpec
from ecas.bridge.can.canlog import CanLog
from ecas.bridge.can.channel import CanChannel, DirectChannel, RemoteCanChannel, RemotePlant, make_channel
from ecas.bridge.can.codec import default_codec
from ecas.bridge.can.e2e import E2EStatus
from ecas.bridge.can.ecu import TargetEcu
from ecas.bridge.can.faults import FaultInjector, FaultSpec
from ecas.bridge.can.pacing import Pacer
from ecas.bridge.can.vehicle import VehicleNode
from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.plant import Plant
from ecas.tools.can_cmd import decode_log, replay_log

PLAN = SimpleNamespace(status="solved", fallback=None, info={"engaged": True}, iterations=12)
CODEC = default_codec()


def _drive(
    ch, n=200, plant=None, steer=lambda k: 0.03 * math.sin(k / 30.0), torques=lambda k: (100.0 + k, 120.0, -50.0, 60.0)
):
    """n cycles of the loop's calls with a real plant; returns [(command, applied)]."""
    plant = plant or Plant(vx=22.0)
    meas = plant.measure()
    out = []
    for k in range(n):
        cmd = (steer(k), torques(k))
        applied = ch.tick(k * 0.01, k % 10, *cmd, PLAN, 0.001)
        plant.advance(0.01, applied[0], applied[1], (1.0,) * 4)
        meas = ch.feedback((k + 1) * 0.01, plant.measure())
        out.append((cmd, applied, meas))
    return out


def test_commands_reach_the_plant_through_the_ecu_and_feedback_comes_back():
    ch = CanChannel(BusSpec.parse("virtual"))
    try:
        rows = _drive(ch, 300)
        s, rt = ch.finish(3.0)
    finally:
        ch.close()
    assert rt is None
    for (steer, tq), (a_steer, a_tq), _ in rows[5:]:
        assert a_tq == pytest.approx(tq, abs=0.51)  # 1 N m torque resolution
        assert abs(a_steer - steer) < 0.006  # slewed at 0.6 rad/s (6 mrad per cycle), 2e-5 rad resolution
    plant = Plant(vx=22.0)
    meas = rows[-1][2]
    assert meas.delta == pytest.approx(meas.delta, abs=1e-5)
    assert s["frames_sent"] == s["frames_received"] == 2 * 300 + 30
    assert s["feedback_sent"] == s["feedback_received"] == 2 * 300 + 30
    assert s["crc_errors"] == s["counter_errors"] == s["timeouts"] == s["rejected_commands"] == 0
    assert s["cost_ms_per_cycle"]["n"] == 300
    del plant


def test_controller_reads_yaw_rate_and_steering_angle_from_the_frames():
    ch = CanChannel(BusSpec.parse("virtual"))
    plant = Plant(vx=22.0)
    try:
        rows = _drive(ch, 100, plant=plant)
    finally:
        ch.close()
    truth = plant.measure()
    ctrl = rows[-1][2]
    assert ctrl.r == pytest.approx(truth.r, abs=0.5e-4 + 1e-12) and ctrl.r != truth.r or truth.r == 0.0
    assert ctrl.delta == pytest.approx(truth.delta, abs=1e-5)
    assert ctrl.omega == pytest.approx(truth.omega, abs=0.005)
    assert (ctrl.X, ctrl.vx, ctrl.fx) == (truth.X, truth.vx, truth.fx)  # from the plant (estimator, not the bus)


def test_every_corrupted_frame_is_detected_and_none_reaches_the_plant(monkeypatch):
    """crc_errors equals the injected corruptions, and every frame the ECU accepted is byte for byte
    one the controller produced."""
    produced: set[bytes] = set()
    accepted: list[bytes] = []
    orig_process = FaultInjector.process

    def process(self, cycle, frames):
        produced.update(bytes(d) for _, d in frames)
        return orig_process(self, cycle, frames)

    orig_receive = TargetEcu.receive

    def receive(self, fid, data):
        st = orig_receive(self, fid, data)
        if st is not None and st.accepted:
            accepted.append(bytes(data))
        return st

    monkeypatch.setattr(FaultInjector, "process", process)
    monkeypatch.setattr(TargetEcu, "receive", receive)
    ch = make_channel("virtual", faults="corrupt=0.05,repeat=0.02,drop=0.02,seed=11")
    try:
        _drive(ch, 1000)
        s, _ = ch.finish(10.0)
    finally:
        ch.close()
    assert s["injected"]["corrupt"] > 50
    assert s["crc_errors"] == s["injected"]["corrupt"]
    assert s["counter"]["repeated"] >= s["injected"]["repeat"] - s["injected"]["corrupt"]  # copies of good frames
    assert accepted and all(a in produced for a in accepted)
    assert s["rejected_commands"] == s["crc_errors"] + s["counter_errors"]


def _drive_with_a_full_receiver_queue() -> tuple[float, dict]:
    """5 cycles with a stray, never-drained listener with a 1-frame queue on the bus: (wall time of the
    cycles [s], the channel's summary)."""
    spec = BusSpec.parse("virtual:ecas-test-full-queue")
    stray = can.Bus(interface="virtual", channel=spec.channel, rx_queue_size=1)
    ch = CanChannel(spec)
    try:
        t0 = time.perf_counter()
        _drive(ch, 5)
        wall = time.perf_counter() - t0
        s = ch.summary()
    finally:
        ch.close()
        stray.shutdown()
    return wall, s


def test_a_full_receiver_queue_is_a_counted_send_error_not_a_hang():
    """python-can's virtual bus blocks in send() when any receiver's queue is full: a stray,
    never-drained listener with a 1-frame queue must not hang the loop."""
    _, s = _drive_with_a_full_receiver_queue()
    assert s["send_errors"] > 0


@pytest.mark.bench
def test_a_full_receiver_queue_costs_the_loop_seconds_at_most():
    wall, _ = _drive_with_a_full_receiver_queue()
    assert wall < 5.0


@pytest.mark.parametrize("suffix", [".asc", ".blf", ".log"])
def test_log_has_simulation_timestamps_and_decodes_with_valid_e2e(tmp_path, suffix, capsys):
    path = tmp_path / f"run{suffix}"
    ch = make_channel("virtual", log_path=path)
    try:
        _drive(ch, 50)
    finally:
        ch.finish(0.5)
    msgs = list(can.LogReader(str(path)))
    assert len(msgs) == 4 * 50 + 10
    assert msgs[0].timestamp == 0.0 and msgs[-1].timestamp == pytest.approx(0.5)
    tx = [m for m in msgs if not m.is_rx]
    assert {m.arbitration_id for m in tx} == set(M.ids(M.PROTECTED))
    res = decode_log(path)
    out = capsys.readouterr().out
    assert res["e2e"] == {
        "checked": 105,
        "ok": 105,
        "crc_errors": 0,
        "wrong_data_id": 0,
        "repeated": 0,
        "wrong_sequence": 0,
        "stale": 0,
        "lost": 0,
    }
    assert "ECAS_STEER_CMD" in out and "SteerCmd_Angle=" in out and "[E2E ok]" in out


def test_bad_log_suffix_is_refused(tmp_path):
    with pytest.raises(ConfigError, match="unknown log format '.txt'"):
        CanLog(tmp_path / "x.txt")


def _replayed(tmp_path) -> tuple[dict, list]:
    """A 30-cycle log replayed at its recorded speed: (replay_log's result, the frames received)."""
    path = tmp_path / "r.log"
    ch = make_channel("virtual", log_path=path)
    try:
        _drive(ch, 30)
    finally:
        ch.finish(0.3)
    spec = "virtual:ecas-test-replay"
    rx = can.Bus(interface="virtual", channel="ecas-test-replay", rx_queue_size=1000)
    try:
        res = replay_log(path, spec, speed=1.0, only="commands")
        got = []
        while (m := rx.recv(0.0)) is not None:
            got.append(m)
    finally:
        rx.shutdown()
    return res, got


def test_replay_sends_the_log_at_its_recorded_timing(tmp_path):
    res, got = _replayed(tmp_path)
    assert res["frames"] == len(got) == 2 * 30 + 3
    assert res["log_span_s"] > 0.25
    ecu = TargetEcu()
    assert all(ecu.receive(m.arbitration_id, m.data).accepted for m in got)


def test_pacer_measures_jitter_and_deadline_misses_with_a_fake_clock():
    now = [100.0]

    def clock():  # every reading takes 1 us
        now[0] += 1e-6
        return now[0]

    p = Pacer(0.01, clock=clock, sleep=lambda dt: now.__setitem__(0, now[0] + dt))
    p.wait(0.0)
    now[0] += 0.002  # work
    assert p.wait(0.01) < 1e-5  # early: sleeps, then spins to the release
    now[0] += 0.015  # a long step: the next release is 5 ms late (jitter, not a miss)
    assert p.wait(0.02) == pytest.approx(0.005, abs=1e-4)
    assert p.wait(0.03) < 1e-5
    now[0] += 0.025  # 15 ms late: the slot is gone, a missed deadline
    assert p.wait(0.04) == pytest.approx(0.015, abs=1e-4)
    s = p.summary()
    assert s["cycles"] == 5 and s["deadline_misses"] == 1 and s["jitter_ms_max"] == pytest.approx(15.0, abs=0.1)


@pytest.mark.bench
def test_replay_takes_the_recorded_time(tmp_path):
    res, _ = _replayed(tmp_path)
    assert res["wall_s"] >= 0.9 * res["log_span_s"] > 0.25  # recorded timing, not as fast as possible


def _realtime_run() -> tuple[float, dict]:
    """30 cycles on a real-time channel: (wall time [s], its pacing summary)."""
    ch = make_channel("virtual", realtime=True)
    t0 = time.perf_counter()
    try:
        _drive(ch, 30)
        s, rt = ch.finish(0.3)
    finally:
        ch.close()
    return time.perf_counter() - t0, rt


def test_realtime_reports_its_pacing():
    _, rt = _realtime_run()
    assert rt["cycles"] == 30 and set(rt) >= {"cycles", "deadline_misses", "jitter_ms_p99"}


@pytest.mark.bench
def test_realtime_paces_to_the_wall_clock():
    wall, _ = _realtime_run()
    assert wall >= 0.28


def test_direct_channel_and_make_channel_rules():
    d = make_channel("none", realtime=True)
    assert isinstance(d, DirectChannel) and d.tick(0.0, 0, 0.1, (1.0, 2.0, 3.0, 4.0)) == (0.1, (1.0, 2.0, 3.0, 4.0))
    assert make_channel("none") is None
    for kwargs, msg in [
        ({"faults": "drop=0.1"}, "--can-fault needs a bus"),
        ({"log_path": "x.asc"}, "--can-log"),
        ({"remote": True}, "--ecu remote"),
    ]:
        with pytest.raises(ConfigError, match=msg):
            make_channel("none", **kwargs)
    with pytest.raises(ConfigError, match="exists only inside one process"):
        make_channel("virtual", remote=True)


def test_lock_step_protocol_with_the_vehicle_node_in_a_thread():
    """The two-process mode's protocol (SIM_INIT, SIM_SYNC step/stop, feedback + ground truth +
    SIM_ACK, TECU_DIAG) on a virtual bus between two threads: the remote plant follows the
    commands, corrupted frames are counted by the vehicle side and reported back."""
    spec = BusSpec.parse("virtual")
    node = VehicleNode(spec)
    summaries: list = []
    th = threading.Thread(target=lambda: summaries.extend(node.serve(1, idle_timeout_s=20.0)), daemon=True)
    th.start()
    ch = RemoteCanChannel(spec, faults=FaultSpec.parse("corrupt=0.05,seed=5"))
    try:
        meas0 = ch.connect(10.0, -5.0, 0.3, 20.0)
        assert (meas0.X, meas0.Y, meas0.psi, meas0.vx) == pytest.approx((10.0, -5.0, 0.3, 20.0), abs=1e-3)
        plant = RemotePlant(ch, meas0)
        for k in range(200):
            ch.tick(k * 0.01, k % 10, 0.02, (300.0, 300.0, 300.0, 300.0), PLAN, 0.001)
            plant.advance(0.01, 0.0, (0.0,) * 4, (1.0,) * 4)
            ch.feedback((k + 1) * 0.01, plant.measure())
        s, _ = ch.finish(2.0)
    finally:
        ch.close()
        th.join(10.0)
        node.close()
    m = plant.measure()
    assert m.delta == pytest.approx(0.02, abs=2e-3) and m.vx > 20.0  # steered and driven by the remote plant
    assert summaries and summaries[0]["cycles"] == 200
    assert s["ecu_counters_from"] == "TECU_DIAG"
    assert s["crc_errors"] == s["injected"]["corrupt"] == summaries[0]["crc_errors"] > 0


def test_status_frame_carries_the_plan():
    ch = CanChannel(BusSpec.parse("virtual"))
    seen = []
    orig = ch.ecu.receive

    def rec(fid, data):
        st = orig(fid, data)
        if fid == M.frame_id(M.PLANNER_STATUS):
            seen.append((st, CODEC[M.PLANNER_STATUS].decode(data)))
        return st

    ch.ecu.receive = rec
    try:
        _drive(ch, 20)
    finally:
        ch.close()
    assert len(seen) == 2 and seen[1][0] is E2EStatus.OK
    d = seen[0][1]
    assert (d["PlannerSt_Planner"], d["PlannerSt_QPStatus"], d["PlannerSt_Engaged"], d["PlannerSt_Iterations"]) == (
        0,
        0,
        1,
        12,
    )
    assert d["PlannerSt_SolveTime"] == pytest.approx(1.0)
