"""ECAS's in-process bus (bridge/can/inproc.py, `--can inproc`) against python-can's virtual bus: the same
frames give the same decoded signals, E2E counters and CRCs and the same ECU decisions; python-can's
Notifier, Logger and log readers work on it; the target-ECU emulator's lock-step round trip runs over it;
its BusABC semantics (filters, own messages, a full queue, blocking receive, shutdown)."""

from __future__ import annotations

import math
import threading
import time

import can
import pytest

from ecas.bridge.can import messages as M
from ecas.bridge.can.bus import BusSpec, Frame
from ecas.bridge.can.channel import CanChannel, RemoteCanChannel, RemotePlant, make_channel
from ecas.bridge.can.codec import default_codec
from ecas.bridge.can.e2e import counter_of, e2e_crc
from ecas.bridge.can.ecu import TargetEcu
from ecas.bridge.can.faults import FaultSpec
from ecas.bridge.can.inproc import InProcessBus
from ecas.bridge.can.vehicle import VehicleNode
from ecas.ego_controller.plant import Plant

from .test_can_channel import PLAN, _drive

CODEC = default_codec()
_ON_FEEDBACK = CanChannel._on_feedback


def _recorded(kind: str, n: int, faults: str | None, monkeypatch) -> tuple[list, list, dict]:
    """n cycles over `kind`: (every frame the ECU side and the controller side received as
    (id, bytes, timestamp), the per-cycle (applied command, controller measurement), the summary)."""
    frames: list[tuple[int, bytes, float]] = []
    orig = _ON_FEEDBACK

    def on_feedback(self, msg):
        frames.append((msg.arbitration_id, bytes(msg.data), msg.timestamp))
        return orig(self, msg)

    monkeypatch.setattr(CanChannel, "_on_feedback", on_feedback)
    ch = make_channel(kind, faults=faults)
    try:
        rows = _drive(ch, n)
        s, _ = ch.finish(n * 0.01)
    finally:
        ch.close()
    return frames, [(a, m) for _, a, m in rows], s


@pytest.mark.parametrize("faults", [None, "corrupt=0.05,repeat=0.03,drop=0.03,seed=7"])
def test_inproc_and_virtual_carry_the_same_frames_and_decisions(faults, monkeypatch):
    """The same commands over both buses (with the same seeded faults): every received frame equal byte
    for byte with the same simulation timestamp, every applied command and every controller
    measurement equal (exact: the bus must not change a bit), the same E2E counts in the summary."""
    a_frames, a_rows, a_sum = _recorded("inproc", 400, faults, monkeypatch)
    b_frames, b_rows, b_sum = _recorded("virtual", 400, faults, monkeypatch)
    assert len(a_frames) == len(b_frames) == 2 * 400 + 40
    assert a_frames == b_frames
    assert a_rows == b_rows
    keys = (
        "frames_sent",
        "frames_received",
        "feedback_sent",
        "feedback_received",
        "crc_errors",
        "counter_errors",
        "rejected_commands",
        "send_errors",
        "injected",
        "counter",
    )
    assert {k: a_sum.get(k) for k in keys} == {k: b_sum.get(k) for k in keys}
    if faults:
        assert a_sum["crc_errors"] > 0 and a_sum["crc_errors"] == a_sum["injected"]["corrupt"]


def test_command_frames_carry_valid_counters_and_crcs_on_both_buses(monkeypatch):
    """What the target ECU receives: the same bytes on both buses; every protected frame's CRC is the
    Profile 1 CRC of its bytes and its counter steps by one modulo 15 per frame of its ID."""
    got: dict[str, list[tuple[int, bytes]]] = {}
    orig = TargetEcu.receive
    for kind in ("inproc", "virtual"):
        seen: list[tuple[int, bytes]] = []

        def receive(self, fid, data, _seen=seen):
            _seen.append((fid, bytes(data)))
            return orig(self, fid, data)

        monkeypatch.setattr(TargetEcu, "receive", receive)
        ch = make_channel(kind)
        try:
            _drive(ch, 150)
        finally:
            ch.finish(1.5)
        got[kind] = seen
    assert got["inproc"] == got["virtual"] and len(got["inproc"]) == 2 * 150 + 15
    last: dict[int, int] = {}
    for fid, data in got["inproc"]:
        assert data[0] == e2e_crc(fid, data)
        c = counter_of(data)
        if fid in last:
            assert c == (last[fid] + 1) % 15
        last[fid] = c
    assert set(last) == set(M.ids(M.PROTECTED))


def test_decoded_signals_agree_with_cantools_after_the_inproc_bus():
    """A frame of every message of the DBC with mid-range values, sent over an inproc bus: cantools
    decodes the received bytes to the sent values within half a resolution step (quantisation)."""
    name = "ecas-test-decode"
    tx, rx = InProcessBus(channel=name), InProcessBus(channel=name)
    try:
        for msg in CODEC.db.messages:
            values = {s.name: (s.minimum + s.maximum) / 2.0 if s.minimum is not None else 0 for s in msg.signals}
            data = msg.encode(values, strict=False)
            tx.send(Frame.make(1.25, msg.frame_id, data))
            got = rx.recv(0.0)
            assert got is not None and got.arbitration_id == msg.frame_id and got.timestamp == 1.25
            assert got.is_rx and got.channel == name and bytes(got.data) == bytes(data)
            dec = msg.decode(bytes(got.data), decode_choices=False)
            for s in msg.signals:
                assert dec[s.name] == pytest.approx(msg.decode(data, decode_choices=False)[s.name])
                assert abs(dec[s.name] - values[s.name]) <= abs(s.scale) / 2 + 1e-9
    finally:
        tx.shutdown()
        rx.shutdown()


@pytest.mark.parametrize("suffix", [".asc", ".blf"])
def test_notifier_and_logger_record_the_inproc_traffic(tmp_path, suffix):
    """python-can's Notifier (its own receive thread, blocking recv) with a Logger and a BufferedReader on
    an inproc bus: the log read back by can.LogReader holds every frame sent, in order, ids and data
    equal, timestamps as sent (ASC writes them to 1 microsecond; BLF to 1 ns)."""
    path = tmp_path / f"bus{suffix}"
    name = "ecas-test-notifier"
    tx = can.Bus(interface="inproc", channel=name)
    rx = can.Bus(interface="inproc", channel=name)
    assert isinstance(rx, InProcessBus)
    logger = can.Logger(str(path))
    reader = can.BufferedReader()
    notifier = can.Notifier(rx, [logger, reader], timeout=0.05)
    sent = [(0x100 + k % 7, bytes([k % 256, (3 * k) % 256, 1, 2]), 0.01 * k) for k in range(300)]
    try:
        for fid, data, t in sent:
            tx.send(Frame.make(t, fid, data))
        deadline = time.monotonic() + 10.0
        got = []
        while len(got) < len(sent) and time.monotonic() < deadline:
            m = reader.get_message(0.1)
            if m is not None:
                got.append(m)
    finally:
        notifier.stop()  # stops (and closes) the logger too
        tx.shutdown()
        rx.shutdown()
    assert [(m.arbitration_id, bytes(m.data)) for m in got] == [(f, d) for f, d, _ in sent]
    logged = list(can.LogReader(str(path)))
    assert [(m.arbitration_id, bytes(m.data)) for m in logged] == [(f, d) for f, d, _ in sent]
    assert [m.timestamp for m in logged] == pytest.approx([t for _, _, t in sent], abs=1e-6)


def test_ecu_emulator_round_trip_over_inproc():
    """The two-process mode's lock-step protocol (SIM_INIT, SIM_SYNC, feedback, SIM_ACK, TECU_DIAG) with
    the vehicle node (target ECU + plant) in a thread on an inproc bus: the remote plant follows the
    commands and the vehicle side's CRC errors equal the injected corruptions."""
    spec = BusSpec.parse("inproc")
    node = VehicleNode(spec)
    summaries: list = []
    th = threading.Thread(target=lambda: summaries.extend(node.serve(1, idle_timeout_s=20.0)), daemon=True)
    th.start()
    ch = RemoteCanChannel(spec, faults=FaultSpec.parse("corrupt=0.05,seed=5"))
    try:
        meas0 = ch.connect(10.0, -5.0, 0.3, 20.0)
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
    assert s["crc_errors"] == s["injected"]["corrupt"] == summaries[0]["crc_errors"] > 0


def test_inproc_is_refused_for_a_remote_ecu():
    with pytest.raises(Exception, match="exists only inside one process"):
        make_channel("inproc", remote=True)


def test_filters_own_messages_and_copies():
    """can_filters select by id/mask; receive_own_messages delivers to the sender too; a plain can.Message
    is copied for each receiver (the sender's object is never handed out), a Frame goes to the last one
    as it is."""
    name = "ecas-test-filters"
    a = InProcessBus(channel=name, receive_own_messages=True)
    b = InProcessBus(channel=name, can_filters=[{"can_id": 0x120, "can_mask": 0x7F0, "extended": False}])
    try:
        m = can.Message(arbitration_id=0x123, data=b"\x01\x02", is_extended_id=False, timestamp=2.0, is_rx=False)
        a.send(m)
        a.send(can.Message(arbitration_id=0x200, data=b"\x03", is_extended_id=False))
        ra, rb = a.recv(0.0), b.recv(0.0)
        assert ra is not m and rb is not m and ra is not rb
        assert (ra.arbitration_id, bytes(ra.data), ra.timestamp) == (0x123, b"\x01\x02", 2.0)
        assert (rb.arbitration_id, bytes(rb.data)) == (0x123, b"\x01\x02")
        assert not m.is_rx and not ra.is_rx and rb.is_rx  # the sender's own copy is a Tx, as on the virtual bus
        assert a.recv(0.0).arbitration_id == 0x200
        assert b.recv(0.0) is None  # 0x200 filtered out
        f = Frame.make(3.0, 0x121, b"\x09")
        a.send(f)
        assert a.recv(0.0) is not f and b.recv(0.0) is f
    finally:
        a.shutdown()
        b.shutdown()


def test_a_full_queue_raises_at_once_and_spares_the_other_receivers():
    """rx_queue_size bounds a receiver: send() into a full queue returns at once with CanOperationError
    (the channel counts a send error; python-can's virtual bus would block), the others still get it."""
    name = "ecas-test-full"
    tx = InProcessBus(channel=name)
    small = InProcessBus(channel=name, rx_queue_size=1)
    big = InProcessBus(channel=name)
    try:
        tx.send(can.Message(arbitration_id=1, is_extended_id=False))
        t0 = time.perf_counter()
        with pytest.raises(can.CanOperationError, match="full"):
            tx.send(can.Message(arbitration_id=2, is_extended_id=False), timeout=5.0)
        assert time.perf_counter() - t0 < 1.0  # no wait for the 5 s timeout (generous: a loaded machine)
        assert [big.recv(0.0).arbitration_id, big.recv(0.0).arbitration_id] == [1, 2]
        assert small.recv(0.0).arbitration_id == 1 and small.recv(0.0) is None
    finally:
        for b in (tx, small, big):
            b.shutdown()
    with pytest.raises(ValueError, match="rx_queue_size"):
        InProcessBus(channel=name, rx_queue_size=0)


def test_blocking_receive_waits_for_a_sender_thread_and_times_out():
    """recv(timeout) returns a frame another thread sends while it waits, None after the timeout
    (never before it), and a closed bus raises."""
    name = "ecas-test-blocking"
    tx, rx = InProcessBus(channel=name), InProcessBus(channel=name)
    try:
        timer = threading.Timer(0.1, lambda: tx.send(can.Message(arbitration_id=7, is_extended_id=False)))
        timer.start()
        m = rx.recv(5.0)
        timer.join()
        assert m is not None and m.arbitration_id == 7
        t0 = time.monotonic()
        assert rx.recv(0.05) is None
        assert time.monotonic() - t0 >= 0.05
    finally:
        tx.shutdown()
        rx.shutdown()
    with pytest.raises(can.CanOperationError):
        rx.recv(0.0)
    with pytest.raises(can.CanOperationError):
        tx.send(can.Message(arbitration_id=1, is_extended_id=False))


def test_separate_channels_do_not_see_each_other():
    x, y = BusSpec.parse("inproc"), BusSpec.parse("inproc")
    assert x.channel != y.channel and x.synchronous
    bx, by = x.open(), y.open()
    bx2 = InProcessBus(channel=x.channel)
    try:
        bx.send(Frame.make(0.0, 0x10, b""))
        assert by.recv(0.0) is None and bx2.recv(0.0).arbitration_id == 0x10
    finally:
        for b in (bx, by, bx2):
            b.shutdown()


def test_frame_make_checks_like_message_check():
    """Frame.make refuses what can.Message(check=True) refuses for a classic standard frame, and builds
    the same message otherwise (a transmitted one: is_rx False)."""
    f = Frame.make(0.5, 0x7FF, b"\x01" * 8)
    ref = can.Message(
        timestamp=0.5, arbitration_id=0x7FF, data=b"\x01" * 8, is_extended_id=False, is_rx=False, check=True
    )
    assert f.equals(ref, timestamp_delta=0.0)
    for fid, data in ((0x800, b""), (-1, b""), (0x10, b"\x00" * 9)):
        with pytest.raises(ValueError):
            can.Message(arbitration_id=fid, data=data, is_extended_id=False, check=True)
        with pytest.raises(ValueError):
            Frame.make(0.0, fid, data)


def test_a_run_over_inproc_matches_virtual_with_a_real_plant():
    """Closed loop with the plant's own dynamics in the loop (not only a replayed sequence): 300 cycles
    of a steering sine give bit-identical plant states over both buses."""
    states = []
    for kind in ("inproc", "virtual"):
        ch = CanChannel(BusSpec.parse(kind))
        plant = Plant(vx=22.0)
        try:
            _drive(ch, 300, plant=plant, steer=lambda k: 0.05 * math.sin(k / 20.0))
        finally:
            ch.close()
        states.append(plant.measure())
    assert states[0] == states[1]
