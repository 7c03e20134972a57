"""The target-ECU emulator (bridge/can/ecu.py): E2E checks per frame, timeout -> safe state
(torques ramp to zero, steering held, fault flag) and recovery, actuator limits as data."""

from __future__ import annotations

import pytest

from ecas.bridge.can import messages as M
from ecas.bridge.can.channel import CommandSender
from ecas.bridge.can.codec import default_codec
from ecas.bridge.can.ecu import EcuParams, TargetEcu
from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.params import PlantParams

CODEC = default_codec()


class Link:
    """A sender and an ECU connected by a function call (no bus)."""

    def __init__(self, params: EcuParams | None = None):
        self.sender = CommandSender(CODEC)
        self.ecu = TargetEcu(params or EcuParams(), CODEC)

    def frames(self, steer, torques):
        return self.sender.command_frames(steer, torques)

    def cycle(self, steer=0.0, torques=(100.0, 100.0, 100.0, 100.0), deliver=True, frames=None):
        frames = frames if frames is not None else self.frames(steer, torques)
        if deliver:
            for fid, data in frames:
                self.ecu.receive(fid, data)
        return self.ecu.cycle()


def test_valid_commands_pass_within_the_dbc_resolution():
    link = Link()
    for _ in range(3):  # the steering slews at 0.6 rad/s: 6 mrad per cycle
        out = link.cycle(0.0123, (101.4, -250.6, 33.0, 0.2))
    assert out.state == M.ECU_ACTIVE and not out.fault
    assert out.steer_rad == pytest.approx(0.0123, abs=1e-5)  # 2e-5 rad resolution
    assert out.torques_nm == pytest.approx((101.0, -251.0, 33.0, 0.0), abs=0.51)  # 1 N m resolution
    assert link.ecu.counters["crc_errors"] == link.ecu.counters["rejected_commands"] == 0


def test_corrupted_frame_is_rejected_and_never_applied():
    link = Link()
    link.cycle(0.01, (100.0, 100.0, 100.0, 100.0))
    frames = link.frames(0.03, (900.0, 900.0, 900.0, 900.0))
    bad = bytearray(frames[1][1])
    bad[4] ^= 0x04
    out = link.cycle(frames=[frames[0], (frames[1][0], bad)])
    assert link.ecu.counters["crc_errors"] == 1 and link.ecu.counters["rejected_commands"] == 1
    assert out.torques_nm == pytest.approx((100.0,) * 4, abs=0.5)  # the previous torques, held
    assert out.e2e_error


def test_repeated_frame_is_a_counter_error():
    link = Link()
    frames = link.frames(0.0, (10.0,) * 4)
    link.cycle(frames=frames)
    link.cycle(frames=frames)  # the same frames again
    c = link.ecu.counters
    assert c["counter_repeated"] == 2 and c["counter_errors"] == 2 and c["rejected_commands"] == 2


def test_timeout_enters_the_safe_state_ramps_torques_holds_steering_and_recovers():
    p = EcuParams(safe_torque_ramp_nmps=4000.0)
    link = Link(p)
    for _ in range(5):
        out = link.cycle(0.02, (1000.0, 1000.0, -500.0, -500.0))
    held = out.steer_rad
    assert out.state == M.ECU_ACTIVE
    outs = [link.cycle(0.05, (1000.0,) * 4, deliver=False) for _ in range(12)]
    # two missing cycles: last values held, still active
    assert [o.state for o in outs[:2]] == [M.ECU_ACTIVE] * 2
    assert outs[1].torques_nm == pytest.approx((1000.0, 1000.0, -500.0, -500.0))
    # third missing cycle: safe state, fault flag, torques ramp down by 40 N m per cycle, steering held
    assert outs[2].state == M.ECU_SAFE and outs[2].fault
    assert outs[2].torques_nm == pytest.approx((960.0, 960.0, -460.0, -460.0))
    assert outs[3].torques_nm == pytest.approx((920.0, 920.0, -420.0, -420.0))
    assert all(o.steer_rad == held for o in outs)
    assert link.ecu.counters["safe_state_entries"] == 1 and link.ecu.counters["timeouts"] == 2  # both messages
    # long enough: torques reach zero and stay there
    more = [link.cycle(deliver=False) for _ in range(30)]
    assert more[-1].torques_nm == (0.0, 0.0, 0.0, 0.0)
    # valid commands again: recovery after recovery_cycles consecutive valid cycles
    r1 = link.cycle(0.02, (200.0,) * 4)
    r2 = link.cycle(0.02, (200.0,) * 4)
    assert r1.state == M.ECU_SAFE and r2.state == M.ECU_ACTIVE and not r2.fault
    assert r2.torques_nm == pytest.approx((200.0,) * 4)
    assert link.ecu.counters["safe_state_entries"] == 1


def test_one_message_missing_is_enough_for_a_timeout():
    link = Link()
    link.cycle()
    for _ in range(3):
        frames = link.frames(0.0, (100.0,) * 4)
        out = link.cycle(frames=frames[:1])  # steering only
    assert out.state == M.ECU_SAFE and link.ecu.counters["timeouts"] == 1


def test_no_command_at_start_is_a_timeout_too():
    link = Link()
    outs = [link.cycle(deliver=False) for _ in range(3)]
    assert outs[0].state == M.ECU_INIT and outs[0].torques_nm == (0.0,) * 4
    assert outs[2].state == M.ECU_SAFE


def test_actuator_limits_are_data_from_plant_params():
    """A plant with other limits gives an ECU with those limits: angle clamped, torque clamped
    per wheel, the steering slewed at the rate limit; each clamp counted."""
    pp = PlantParams(max_steer_rad=0.1, max_steer_rate_radps=1.0, max_drive_torque_nm=300.0, max_brake_torque_nm=400.0)
    p = EcuParams.from_plant(pp)
    assert (p.max_steer_rad, p.max_steer_rate_radps, p.max_drive_torque_nm, p.max_brake_torque_nm) == (
        0.1,
        1.0,
        300.0,
        400.0,
    )
    link = Link(p)
    outs = [link.cycle(0.3, (500.0, -900.0, 100.0, 299.0)) for _ in range(15)]
    assert outs[0].steer_rad == pytest.approx(0.01)  # 1 rad/s * 10 ms
    assert outs[4].steer_rad == pytest.approx(0.05)
    assert outs[-1].steer_rad == pytest.approx(0.1)  # clamped at the angle limit
    assert outs[-1].torques_nm == pytest.approx((300.0, -400.0, 100.0, 299.0))
    c = link.ecu.counters
    assert c["limited_commands"] == 30 and c["steer_rate_limited_cycles"] == 10


def test_steering_request_off_holds_the_angle():
    link = Link()
    for _ in range(10):
        link.cycle(0.02, (0.0,) * 4)
    held = link.ecu.steer
    sc = CODEC[M.STEER_CMD]
    s_ctr = link.sender.e2e[sc.frame_id]
    data = sc.encode(M.steer_cmd(0.2, 0.0, False, s_ctr.counter))
    data[0] = __import__("ecas.bridge.can.e2e", fromlist=["e2e_crc"]).e2e_crc(sc.frame_id, data)
    link.ecu.receive(sc.frame_id, data)
    frames = link.frames(0.0, (0.0,) * 4)
    link.ecu.receive(*frames[1])
    assert link.ecu.cycle().steer_rad == held


def test_ecu_params_are_validated():
    with pytest.raises(ConfigError, match="timeout_cycles"):
        EcuParams(timeout_cycles=0)
    with pytest.raises(ConfigError, match="unknown key"):
        EcuParams.from_dict({"timeout_cycels": 3})
    with pytest.raises(TypeError):
        EcuParams(bogus=1)  # type: ignore[call-arg]


def test_frames_for_other_ids_are_ignored():
    ecu = TargetEcu()
    assert ecu.receive(0x555, bytes(8)) is None
    assert ecu.counters["unknown_frames"] == 1 and ecu.counters["frames_received"] == 0
