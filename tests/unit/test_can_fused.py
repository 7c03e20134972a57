"""The fused per-message codecs (bridge/can/fused_codec.py) against the dictionary path (codec.py + e2e.py)
and cantools itself: byte for byte equal frames (signals, counter, CRC), value for value equal decodes,
and None exactly where the dictionary path must decide (out of range, NaN, inf, not a plain number)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ecas.bridge.can import messages as M
from ecas.bridge.can.codec import EncodeRefused, default_codec
from ecas.bridge.can.e2e import counter_of, e2e_crc
from ecas.bridge.can.fused_codec import ProtectedEncoder, SaturatedEncoder, TupleDecoder
from ecas.ego_controller.errors import ConfigError

CODEC = default_codec()
STEER, TORQUE = CODEC[M.STEER_CMD], CODEC[M.TORQUE_CMD]
WS, VD = CODEC[M.WHEEL_SPEEDS], CODEC[M.VEHICLE_DYNAMICS]
STEER_ENC, TORQUE_ENC = ProtectedEncoder(STEER, M.STEER_SIGNALS), ProtectedEncoder(TORQUE, M.TORQUE_SIGNALS)
WS_ENC, VD_ENC = SaturatedEncoder(WS, M.WHEEL_SPEED_SIGNALS), SaturatedEncoder(VD, M.VEHICLE_DYNAMICS_SIGNALS)
WS_DEC, VD_DEC = TupleDecoder(WS, M.WHEEL_SPEED_SIGNALS), TupleDecoder(VD, M.VEHICLE_DYNAMICS_SIGNALS)


def _dict_protected(codec, values: dict, counter: int) -> bytearray:
    """The dictionary path of CommandSender._protected: strict encode, then the CRC into byte 0."""
    data = codec.encode({**values, codec.names[0]: 0, codec.names[1]: counter})
    data[0] = e2e_crc(codec.frame_id, data)
    return data


def _cantools_protected(codec, values: dict, counter: int) -> bytes:
    """cantools' own strict encoding with the counter, the CRC computed over its bytes (the oracle)."""
    raw = bytearray(codec.msg.encode({**values, codec.names[0]: 0, codec.names[1]: counter}, strict=True))
    raw[0] = e2e_crc(codec.frame_id, raw)
    return bytes(raw)


# a little beyond the ranges, so that the refusals are exercised too
angles = st.floats(-0.7, 0.7, allow_nan=False)
rates = st.floats(-3.3, 3.3, allow_nan=False)
torques = st.floats(-4100.0, 4100.0, allow_nan=False)
counters = st.integers(0, 14)


@settings(max_examples=400, deadline=None)
@given(counters, st.sampled_from((0, 1)), angles, rates)
def test_steering_command_equals_the_dictionary_path_and_cantools(counter, req, angle, rate):
    """Equal bytes (signals, counter nibble, CRC) where the value is in range; None where the strict
    dictionary path refuses (it then decides, with cantools' message)."""
    values = dict(zip(M.STEER_SIGNALS, (req, angle, rate), strict=True))
    got = STEER_ENC.encode(counter, (req, angle, rate))
    try:
        want = _dict_protected(STEER, values, counter)
    except EncodeRefused:
        assert got is None
        return
    assert got is not None and bytes(got) == bytes(want) == _cantools_protected(STEER, values, counter)
    assert counter_of(got) == counter and got[0] == e2e_crc(STEER.frame_id, got)


@settings(max_examples=400, deadline=None)
@given(counters, st.tuples(torques, torques, torques, torques))
def test_torque_command_equals_the_dictionary_path_and_cantools(counter, tq):
    values = dict(zip(M.TORQUE_SIGNALS, tq, strict=True))
    got = TORQUE_ENC.encode(counter, tq)
    try:
        want = _dict_protected(TORQUE, values, counter)
    except EncodeRefused:
        assert got is None
        return
    assert got is not None and bytes(got) == bytes(want) == _cantools_protected(TORQUE, values, counter)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf, np.float64(0.1), "0.1", None])
def test_protected_encoder_leaves_the_unusual_to_the_dictionary_path(bad):
    """NaN, inf and anything but a plain int/float give None (the dictionary path raises or asks cantools)."""
    assert STEER_ENC.encode(0, (1, bad, 0.0)) is None
    assert TORQUE_ENC.encode(3, (0.0, bad, 0.0, 0.0)) is None


wheel = st.floats(-400.0, 400.0, allow_nan=False)
small = st.floats(-20.0, 20.0, allow_nan=False)


@settings(max_examples=400, deadline=None)
@given(
    st.tuples(wheel, wheel, wheel, wheel),
    st.floats(-4.0, 4.0),
    small,
    small,
    st.floats(-0.8, 0.8),
    st.integers(0, 2),
    st.integers(0, 1),
    st.integers(0, 1),
)
def test_feedback_encoders_equal_encode_saturated_and_decoders_equal_decode(omega, r, ax, ay, delta, state, f, e):
    """Saturated feedback (clamped into the ranges like a sensor): the same bytes as encode_saturated and
    cantools (strict=False, after the same clamp); decoding gives exactly codec.decode's and cantools'
    values, in the signal order the channel reads."""
    for enc, dec, codec, vals in (
        (WS_ENC, WS_DEC, WS, omega),
        (VD_ENC, VD_DEC, VD, (r, ax, ay, delta, state, f, e)),
    ):
        d = dict(zip(enc.signals, vals, strict=True))
        got = enc.encode(vals)
        want = codec.encode_saturated(d)
        clamped = {k: min(max(v, codec.ranges[k][0]), codec.ranges[k][1]) for k, v in d.items()}
        assert got is not None and bytes(got) == bytes(want)
        assert bytes(got) == bytes(codec.msg.encode(clamped, strict=False))
        values = dec.decode(got)
        ref = codec.decode(got)
        ct = codec.msg.decode(bytes(got), decode_choices=False)
        assert values == tuple(ref[s] for s in dec.signals) == tuple(ct[s] for s in dec.signals)


def test_saturated_encoder_refuses_nan_and_decoder_a_wrong_length():
    assert WS_ENC.encode((0.0, math.nan, 0.0, 0.0)) is None
    with pytest.raises(EncodeRefused):
        WS.encode_saturated(M.wheel_speeds((0.0, math.nan, 0.0, 0.0)))
    assert WS_DEC.decode(b"\x00" * 7) is None


def test_encoders_need_the_messages_they_were_built_for():
    """A signal order that misses a signal, or an unprotected message for the protected encoder, is a
    clear ConfigError at construction, not a wrong frame later."""
    with pytest.raises(ConfigError, match="protected"):
        ProtectedEncoder(WS, M.WHEEL_SPEED_SIGNALS)
    with pytest.raises(ConfigError, match="protected"):
        ProtectedEncoder(STEER, M.STEER_SIGNALS[:2])
    with pytest.raises(ConfigError, match="every signal"):
        SaturatedEncoder(VD, M.VEHICLE_DYNAMICS_SIGNALS[:3])
    with pytest.raises(ConfigError, match="no signal"):
        TupleDecoder(WS, ("WheelSpd_XX",))
