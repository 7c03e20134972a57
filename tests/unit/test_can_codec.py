"""The shipped DBC and the codec (bridge/can/ecas.dbc, codec.py, messages.py): the file's
properties, encode/decode round trips within the DBC resolution, the precompiled layout against
cantools, strict encoding, and the sender's safe command."""

from __future__ import annotations

import math

import cantools
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ecas.bridge.can import messages as M
from ecas.bridge.can.channel import CommandSender
from ecas.bridge.can.codec import DBC_PATH, Codec, EncodeRefused, default_codec
from ecas.bridge.can.e2e import E2EChecker, E2EStatus
from ecas.ego_controller.params import PlantParams

CODEC = default_codec()
ALL = sorted(CODEC.by_name)


def test_dbc_is_read_strictly_and_every_signal_is_specified():
    """Standard 11-bit IDs, 8-byte payloads, a unit, a scale and a min/max on every signal, a
    cycle time on every cyclic message; the file survives a cantools round trip (DBC dump)."""
    db = cantools.database.load_file(str(DBC_PATH), strict=True)
    assert len(db.messages) == 15
    for m in db.messages:
        assert not m.is_extended_frame and 0 <= m.frame_id <= 0x7FF, m.name
        assert m.length == 8, m.name
        for s in m.signals:
            assert s.unit, (m.name, s.name)
            assert s.minimum is not None and s.maximum is not None and s.minimum < s.maximum, s.name
            assert s.scale > 0, s.name
            # the range fits the bits: what the DBC allows is encodable
            raw_lo = -(1 << (s.length - 1)) if s.is_signed else 0
            raw_hi = (1 << (s.length - 1)) - 1 if s.is_signed else (1 << s.length) - 1
            assert raw_lo * s.scale + s.offset <= s.minimum + 1e-9 and s.maximum <= raw_hi * s.scale + s.offset + 1e-9
    again = cantools.database.load_string(db.as_dbc_string(), "dbc", strict=True)
    assert [m.name for m in again.messages] == [m.name for m in db.messages]
    cyc = {m.name: m.cycle_time for m in db.messages}
    assert cyc[M.STEER_CMD] == cyc[M.TORQUE_CMD] == cyc[M.WHEEL_SPEEDS] == cyc[M.VEHICLE_DYNAMICS] == 10
    assert cyc[M.PLANNER_STATUS] == cyc[M.DIAG] == 100


@pytest.mark.parametrize("name", M.PROTECTED)
def test_command_frames_carry_profile1_signals(name):
    """CRC in byte 0 (one whole byte), the alive counter 0..14 in byte 1's low nibble, named *_CRC
    and *_Counter."""
    c = CODEC[name]
    assert c.protected
    crc = [s for s in c.msg.signals if s.name.endswith("_CRC")]
    ctr = [s for s in c.msg.signals if s.name.endswith("_Counter")]
    assert len(crc) == len(ctr) == 1
    assert (crc[0].start, crc[0].length, crc[0].is_signed) == (0, 8, False)
    assert (ctr[0].start, ctr[0].length, ctr[0].minimum, ctr[0].maximum) == (8, 4, 0, 14)
    assert not any(n.endswith("_CRC") for n in CODEC[M.WHEEL_SPEEDS].names)


def test_dbc_ranges_hold_the_plant_limits():
    """The ECU's limits come from PlantParams (data); the DBC must be able to carry them."""
    pp = PlantParams()
    steer = CODEC[M.STEER_CMD].ranges["SteerCmd_Angle"]
    assert steer[0] <= -pp.max_steer_rad and pp.max_steer_rad <= steer[1]
    for w in M.WHEELS:
        lo, hi = CODEC[M.TORQUE_CMD].ranges[f"TorqueCmd_{w}"]
        assert lo <= -pp.max_brake_torque_nm and pp.max_drive_torque_nm <= hi


def _values(name):
    """A strategy: every signal of a message at a value within its DBC range."""
    c = CODEC[name]
    return st.fixed_dictionaries({n: st.floats(lo, hi, allow_nan=False) for n, (lo, hi) in c.ranges.items()})


@pytest.mark.parametrize("name", ALL)
@settings(max_examples=60, deadline=None)
@given(data=st.data())
def test_round_trip_within_resolution(name, data):
    """decode(encode(v)) == v within half the signal's resolution, for any in-range value, through
    cantools' strict encoder and through the precompiled layout; both give the same bytes."""
    c = CODEC[name]
    v = data.draw(_values(name))
    a = c.encode(v)
    b = c.encode_saturated(v)
    assert a == b
    for d in (c.decode(a), c.msg.decode(bytes(a), decode_choices=False)):
        for k, x in v.items():
            assert abs(d[k] - x) <= 0.5 * c.resolution(k) * (1 + 1e-9) + 1e-12, (k, x, d[k])


@pytest.mark.parametrize("name", ALL)
@settings(max_examples=60, deadline=None)
@given(raw=st.binary(min_size=8, max_size=8))
def test_layout_decodes_like_cantools(name, raw):
    c = CODEC[name]
    assert c.layout is not None
    assert c.decode(raw) == c.msg.decode(raw, decode_choices=False, scaling=True)


def test_saturated_encoding_clamps_like_a_sensor_and_refuses_nan():
    c = CODEC[M.VEHICLE_DYNAMICS]
    v = {n: 0.0 for n in c.names}
    v["VehDyn_YawRate"] = 9.0  # beyond the 3.2 rad/s range
    assert c.decode(c.encode_saturated(v))["VehDyn_YawRate"] == pytest.approx(3.2)
    v["VehDyn_YawRate"] = math.nan
    with pytest.raises(EncodeRefused, match="VehDyn_YawRate"):
        c.encode_saturated(v)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf, 0.7, -0.66])
def test_strict_encode_refuses_nonfinite_and_out_of_range(bad):
    """The error names the signal and the message (cantools' strict=True wording)."""
    with pytest.raises(EncodeRefused, match=r'"SteerCmd_Angle".*"ECAS_STEER_CMD"'):
        CODEC[M.STEER_CMD].encode(M.steer_cmd(bad, 0.0, True, 0))


@pytest.mark.parametrize(
    "steer,torques",
    [
        (math.nan, (0.0, 0.0, 0.0, 0.0)),
        (0.01, (math.inf, 0.0, 0.0, 0.0)),
        (0.9, (0.0, 0.0, 0.0, 0.0)),
        (0.01, (0.0, 0.0, -5000.0, 0.0)),
    ],
)
def test_sender_replaces_an_unencodable_command_by_the_safe_command(steer, torques):
    """NaN, inf or out-of-range never leave the controller: both frames carry the safe command
    (steering held at the last angle sent, zero torque), with valid E2E, and the event is counted."""
    s = CommandSender(CODEC)
    s.command_frames(0.02, (100.0, 100.0, 100.0, 100.0))
    frames = s.command_frames(steer, torques)
    assert s.replaced == 1
    chk = {fid: E2EChecker(fid) for fid, _ in frames}
    st_ = CODEC[M.STEER_CMD].decode(frames[0][1])
    tq = CODEC[M.TORQUE_CMD].decode(frames[1][1])
    assert st_["SteerCmd_Angle"] == pytest.approx(0.02, abs=1e-5) and st_["SteerCmd_Rate"] == 0.0
    assert all(tq[f"TorqueCmd_{w}"] == 0 for w in M.WHEELS)
    for fid, data in frames:
        assert chk[fid].check(data) is E2EStatus.INITIAL  # CRC valid
    assert [st_["SteerCmd_Counter"], tq["TorqueCmd_Counter"]] == [1, 1]  # the counters advanced once


def test_steering_rate_signal_saturates_instead_of_refusing():
    """A planner step of 0.05 rad in 10 ms is 5 rad/s: the informational rate saturates at 3.2."""
    s = CommandSender(CODEC)
    frames = s.command_frames(0.05, (0.0, 0.0, 0.0, 0.0))
    assert s.replaced == 0
    assert CODEC[M.STEER_CMD].decode(frames[0][1])["SteerCmd_Rate"] == pytest.approx(3.2)


def test_qp_status_words_map_to_the_dbc_enumeration():
    choices = CODEC[M.PLANNER_STATUS].msg.get_signal_by_name("PlannerSt_QPStatus").choices
    for word, code in M.QP_STATUS_CODES.items():
        assert str(choices[code]) == word
    assert M.qp_status_code("error: osqp status 7") == M.QP_STATUS_CODES["solver_error"]
    assert M.qp_status_code("primal infeasible") == M.QP_STATUS_CODES["infeasible"]
    assert M.qp_status_code("something new") == 15


def test_codec_names_an_unknown_message_and_a_missing_file(tmp_path):
    from ecas.ego_controller.errors import ConfigError

    with pytest.raises(ConfigError, match="no message 'NOPE'"):
        CODEC["NOPE"]
    with pytest.raises(ConfigError, match="DBC file not found"):
        Codec(tmp_path / "absent.dbc")


def _near_range(name):
    """A strategy: every signal of a message at a value in its DBC range widened by 10 % (some out of range),
    sometimes exactly at a limit or one cantools tolerance (|scale| 1e-6) beyond it, sometimes an int."""
    c = CODEC[name]

    def sig(n):
        lo, hi = c.ranges[n]
        w = 0.1 * (hi - lo)
        tol = abs(c.resolution(n)) * 1e-6
        return st.one_of(
            st.floats(lo - w, hi + w, allow_nan=False),
            st.sampled_from([lo, hi, lo - 2 * tol, hi + 2 * tol, lo - 0.5 * tol, hi + 0.5 * tol]),
            st.integers(int(math.ceil(lo)), int(math.floor(hi))) if hi - lo >= 1 else st.just(lo),
        )

    return st.fixed_dictionaries({n: sig(n) for n in c.names})


@pytest.mark.parametrize("name", ALL)
@settings(max_examples=200, deadline=None)
@given(data=st.data())
def test_layout_strict_encoding_is_cantools_strict_encoding(name, data):
    """MessageCodec.encode (the layout's strict path) gives cantools' strict=True bytes for every value set
    cantools accepts and refuses every set cantools refuses (exact: the same bytes, the same verdict)."""
    c = CODEC[name]
    v = data.draw(_near_range(name))
    try:
        want = bytes(c.msg.encode(v, scaling=True, padding=False, strict=True))
    except Exception:
        want = None
    if want is None:
        with pytest.raises(EncodeRefused):
            c.encode(v)
    else:
        assert bytes(c.encode(v)) == want
    assert c.layout.encode_strict({**v, "not_a_signal": 0.0}) is None  # unknown names: cantools decides
