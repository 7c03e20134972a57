"""CAN faults in front of the target-ECU emulator (the hardening campaign): drop, corrupt, delay, repeat, reorder,
masquerade (wrong data ID) and silence (controller stall), one at a time on a controlled command
stream (the real CommandSender, FaultInjector and TargetEcu, no bus): each is detected by its own
counter, as often as it was injected; nothing that failed a check reaches the plant; the safe state
comes within 3 cycles of a stall. `ecas check` repeats this in SUMO over the virtual bus
(tests/integration/test_check.py)."""

from __future__ import annotations

import math

import pytest

from ecas.bridge.can import messages as M
from ecas.bridge.can.channel import CommandSender
from ecas.bridge.can.codec import default_codec
from ecas.bridge.can.e2e import e2e_crc
from ecas.bridge.can.ecu import EcuParams, TargetEcu
from ecas.bridge.can.faults import FaultInjector, FaultSpec
from ecas.ego_controller.params import PlantParams

CYCLES = 3000
WINDOW = "start_s=1.0,stop_s=28.0"  # faults end 2 s before the stream does: every one can be detected
ECU_P = EcuParams.from_plant(PlantParams())
# the ECU counter each fault must show in, with nothing in the other error counters
DETECTED_BY = {
    "drop=0.03": ("drop", ("frames_lost",)),
    "corrupt=0.03": ("corrupt", ("crc_errors",)),
    "delay_ms=20,delay=0.03": ("delay", ("late_frames", "counter_stale")),
    "delay_ms=50,delay=0.03": ("delay", ("late_frames", "counter_stale")),
    "repeat=0.03": ("repeat", ("counter_repeated",)),
    "reorder=0.03": ("reorder", ("counter_stale",)),
    "masquerade=0.03": ("masquerade", ("wrong_data_id",)),
    "silence=0.003,silence_ms=50": ("silence", ("safe_state_entries",)),
}
ERRORS = (
    "crc_errors",
    "wrong_data_id",
    "counter_repeated",
    "counter_stale",
    "counter_wrong_sequence",
    "late_frames",
    "safe_state_entries",
)


def _command(k: int) -> tuple[float, tuple[float, float, float, float]]:
    """A distinct, slowly varying command per cycle (inside the limits: the sender passes it unchanged)."""
    return 0.05 * math.sin(0.01 * k), (100.0 + (k % 997), -200.0 - (k % 991), 300.0 + (k % 983), -(k % 977))


def stream(spec: str, cycles: int = CYCLES, window: str = WINDOW):
    """The controller's frames of `cycles` 10 ms cycles through the injector to the ECU. Returns the
    injector, the ECU and a record of every frame the ECU saw and every output it gave."""
    sender = CommandSender(default_codec(), limits=ECU_P)
    inj = FaultInjector(FaultSpec.parse(f"{spec},{window},seed=5"))
    ecu = TargetEcu(ECU_P)
    produced, leaks, outputs, applied_from = set(), 0, [], []
    torque_id = M.frame_id(M.TORQUE_CMD)
    last_accepted_torque = None
    for k in range(cycles):
        steer, tq = _command(k)
        frames = sender.command_frames(steer, tq)
        if k % M.STATUS_EVERY == 0:
            frames.append(
                (
                    M.frame_id(M.PLANNER_STATUS),
                    sender._protected(
                        sender.status_c, M.planner_status, "nominal", "solved", None, False, 1.0, 10, None, False
                    ),
                )
            )
        produced.update((fid, bytes(d)) for fid, d in frames)
        for fid, data in inj.process(k, frames):
            before = ecu._fresh.get(fid)
            st = ecu.receive(fid, data)
            if st is not None and not st.accepted and ecu._fresh.get(fid) is not before:
                leaks += 1  # a rejected frame changed what the ECU will apply
            if st is not None and st.accepted:
                assert (fid, bytes(data)) in produced  # only the controller's own frames, under their own ID
                if fid == torque_id:
                    last_accepted_torque = default_codec()[M.TORQUE_CMD].decode(data)
        out = ecu.cycle()
        outputs.append(out)
        applied_from.append(last_accepted_torque)
    return inj, ecu, {"leaks": leaks, "outputs": outputs, "applied_from": applied_from}


@pytest.mark.parametrize("spec", sorted(DETECTED_BY))
def test_each_fault_is_detected_by_its_counter_as_often_as_injected(spec):
    kind, counters = DETECTED_BY[spec]
    inj, ecu, rec = stream(spec)
    c = ecu.counters
    injected = inj.injected[kind]
    assert injected >= (5 if kind == "silence" else 50)
    assert sum(c[k] for k in counters) == injected, (c, inj.injected)
    for other in ERRORS:  # and in no other error counter (frames_lost is the shadow of every rejected frame)
        if other not in counters:
            assert c[other] == 0, (other, c)
    assert sum(v for k, v in inj.injected.items() if k != kind) == 0
    assert rec["leaks"] == 0
    if kind == "silence":
        assert c["timeouts"] == 2 * injected  # both command messages time out in every stall
    else:
        assert c["timeouts"] == 0 and c["safe_state_entries"] == 0


def test_nothing_that_failed_a_check_reaches_the_plant():
    """Every fault at once: whenever the ECU is active, the wheel torques it outputs are exactly those of
    the last torque frame it accepted; a rejected frame never changed its targets."""
    inj, ecu, rec = stream(
        "drop=0.02,corrupt=0.02,delay_ms=20,delay=0.02,repeat=0.02,reorder=0.02,masquerade=0.02,silence=0.002"
    )
    assert all(v > 0 for v in inj.injected.values()), inj.injected
    assert rec["leaks"] == 0
    active = 0
    for out, src in zip(rec["outputs"], rec["applied_from"], strict=True):
        if out.state == M.ECU_ACTIVE and src is not None:
            active += 1
            assert out.torques_nm == tuple(src[f"TorqueCmd_{w}"] for w in M.WHEELS)
    assert active > 2500


def test_safe_state_within_three_cycles_of_a_stall_torques_ramp_steering_held():
    inj, ecu, rec = stream("silence=0.003,silence_ms=80")
    outs = rec["outputs"]
    assert len(inj.stall_starts) >= 5 and ecu.safe_entry_cycles
    ramp = ECU_P.safe_torque_ramp_nmps * ECU_P.cycle_s
    for k in inj.stall_starts:
        entry = next(c for c in ecu.safe_entry_cycles if c >= k)
        assert entry - k + 1 == ECU_P.timeout_cycles == 3  # the 3rd cycle without a command
        assert outs[entry].state == M.ECU_SAFE and outs[entry].fault
        assert outs[entry - 1].state == M.ECU_ACTIVE
        for j in range(entry, k + 8):  # the stall's cycles in the safe state: steering held, torques ramp down
            assert outs[j].steer_rad == outs[entry - 1].steer_rad
            for a, b in zip(outs[j].torques_nm, outs[j - 1].torques_nm, strict=True):
                assert abs(a) <= max(abs(b) - ramp, 0.0) + 1e-9
        assert any(o.state == M.ECU_ACTIVE for o in outs[k + 8 : k + 12])  # recovers after the stall


def test_a_constant_transport_latency_is_not_a_fault():
    """Every frame 20 ms late (delay=1) from the start: in order, on a constant time base, nothing is late
    or stale. The same latency switched on at 1 s is a step of the time base: the first frame of each
    message after it is late (3: steering, torque, planner status; counted, not rejected: no timeout), then
    the time base follows."""
    inj, ecu, rec = stream("delay_ms=20,delay=1.0", cycles=500, window="start_s=0")
    assert inj.injected["delay"] > 1000
    c = ecu.counters
    assert c["late_frames"] == c["counter_stale"] == c["rejected_commands"] == c["timeouts"] == 0
    inj, ecu, rec = stream("delay_ms=20,delay=1.0", cycles=500, window="start_s=1")
    c = ecu.counters
    assert c["late_frames"] == 3 and c["rejected_commands"] == c["timeouts"] == c["counter_stale"] == 0


def test_a_single_bit_error_never_looks_like_a_masquerade():
    """wrong_data_id must count masquerades only: the CRC-8 over (data ID, payload) is linear, so whether a
    single flipped bit turns a frame's CRC into another protected message's depends only on the bit's
    position and the two data IDs; none of the 3 x 2 x 64 combinations does (so a corrupt frame is always a
    crc_error)."""
    ids = M.ids(M.PROTECTED)
    data = bytearray(8)
    for fid in ids:
        data[0] = e2e_crc(fid, data)
        for bit in range(64):
            d = bytearray(data)
            d[bit // 8] ^= 1 << (bit % 8)
            assert all(d[0] != e2e_crc(o, d) for o in ids if o != fid), (hex(fid), bit)
        assert all(data[0] == e2e_crc(fid, data) != e2e_crc(o, data) for o in ids if o != fid)


def test_new_fault_kinds_leave_the_old_ones_unchanged():
    """reorder, masquerade and silence draw from their own generator: adding them to a spec does not move
    the frames the old kinds drop or corrupt (a seeded campaign stays comparable)."""
    a, _, _ = stream("drop=0.05,corrupt=0.05", cycles=600)
    b, _, _ = stream("drop=0.05,corrupt=0.05,reorder=0.05,masquerade=0.05", cycles=600)
    assert (a.injected["drop"], a.injected["corrupt"]) == (b.injected["drop"], b.injected["corrupt"])
    assert b.injected["reorder"] > 0 and b.injected["masquerade"] > 0


@pytest.mark.parametrize(
    "text,msg",
    [("reordr=0.1", 'did you mean "reorder"?'), ("silence_ms=5", "silence_ms"), ("masquerade=1.5", "masquerade")],
)
def test_new_fault_keys_are_validated(text, msg):
    from ecas.ego_controller.errors import ConfigError

    with pytest.raises(ConfigError, match=msg):
        FaultSpec.parse(text)
