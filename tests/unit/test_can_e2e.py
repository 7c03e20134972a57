"""E2E protection (bridge/can/e2e.py): CRC-8 SAE J1850 test vectors, the Profile 1 data-ID CRC,
error detection, and the alive-counter checks (repetition, loss, wrong sequence, re-sync)."""

from __future__ import annotations

import pytest
from crccheck.crc import Crc8SaeJ1850
from hypothesis import given, settings
from hypothesis import strategies as st

from ecas.bridge.can.e2e import (
    COUNTER_MODULO,
    E2EChecker,
    E2ESender,
    E2EStatus,
    counter_of,
    crc8_sae_j1850,
    e2e_crc,
    protect,
)

# CRC-8 SAE J1850 (poly 0x1D, init 0xFF, xor-out 0xFF): the standard check value and the test
# vectors of AUTOSAR SWS CRC Library (Crc_CalculateCRC8), each also computed by crccheck.
VECTORS = [
    (b"123456789", 0x4B),
    (bytes.fromhex("00000000"), 0x59),
    (bytes.fromhex("F20183"), 0x37),
    (bytes.fromhex("0FAA0055"), 0x79),
    (bytes.fromhex("00FF5511"), 0xB8),
    (bytes.fromhex("332255AABBCCDDEEFF"), 0xCB),
    (bytes.fromhex("926B55"), 0x8C),
    (bytes.fromhex("FFFFFFFF"), 0x74),
]


def _crc_bitwise(data: bytes) -> int:
    """Reference implementation, bit by bit, MSB first."""
    c = 0xFF
    for b in data:
        c ^= b
        for _ in range(8):
            c = ((c << 1) ^ 0x1D) & 0xFF if c & 0x80 else (c << 1) & 0xFF
    return c ^ 0xFF


@pytest.mark.parametrize("data,expected", VECTORS, ids=[v[0].hex() for v in VECTORS])
def test_crc8_sae_j1850_vectors(data, expected):
    assert crc8_sae_j1850(data) == expected
    assert Crc8SaeJ1850.calc(data) == expected  # an independent implementation agrees
    assert _crc_bitwise(data) == expected


@settings(max_examples=100)
@given(st.binary(min_size=0, max_size=64))
def test_crc8_table_matches_bitwise_reference(data):
    assert crc8_sae_j1850(data) == _crc_bitwise(data) == Crc8SaeJ1850.calc(data)


def test_profile1_crc_covers_data_id_low_byte_first_then_bytes_1_to_7():
    """Worked example: frame 0x101, payload bytes 1..7 = 05 10 20 30 40 50 60 -> CRC over
    01 01 05 10 20 30 40 50 60 (data ID low byte 0x01, high byte 0x01)."""
    data = bytearray.fromhex("00 05 10 20 30 40 50 60")
    expected = crc8_sae_j1850(bytes.fromhex("01 01 05 10 20 30 40 50 60"))
    assert e2e_crc(0x101, data) == expected
    # byte 0 (the CRC's own place) does not enter the CRC
    data[0] = 0xAB
    assert e2e_crc(0x101, data) == expected
    # the data ID does: the same payload under another ID has another CRC, and low/high order matters
    assert e2e_crc(0x100, data) != expected
    assert e2e_crc(0x110, data) == crc8_sae_j1850(bytes.fromhex("10 01 05 10 20 30 40 50 60"))


def test_protect_writes_counter_nibble_and_crc():
    data = bytearray.fromhex("00 F0 11 22 33 44 55 66")
    protect(0x100, data, 9)
    assert data[1] == 0xF9 and counter_of(data) == 9
    assert data[0] == crc8_sae_j1850(bytes([0x00, 0x01]) + bytes(data[1:]))
    with pytest.raises(ValueError):
        protect(0x100, data, 15)


@settings(max_examples=200)
@given(st.binary(min_size=8, max_size=8), st.integers(0, 0x7FF), st.integers(0, 14))
def test_every_single_bit_error_is_detected(payload, frame_id, counter):
    """Flipping any one of a protected frame's 64 bits (CRC byte included) fails the CRC."""
    data = protect(frame_id, bytearray(payload), counter)
    for bit in range(64):
        bad = bytearray(data)
        bad[bit // 8] ^= 1 << (bit % 8)
        assert bad[0] != e2e_crc(frame_id, bad), bit


@settings(max_examples=200)
@given(st.binary(min_size=8, max_size=8), st.integers(0, 48), st.integers(1, 255))
def test_every_burst_of_up_to_8_bits_in_the_data_is_detected(payload, start, pattern):
    """A CRC-8 with a non-zero constant term detects every error burst no longer than 8 bits. The
    burst is contiguous in the CRC's bit order: bytes 1..7, each most significant bit first."""
    data = protect(0x100, bytearray(payload), 3)
    x = int.from_bytes(data[1:], "big") ^ (pattern << start)
    bad = bytearray(data[:1]) + bytearray(x.to_bytes(7, "big"))
    assert bad[0] != e2e_crc(0x100, bad)


def _frames(frame_id=0x100, n=40):
    s = E2ESender(frame_id)
    return [bytes(s.protect(bytearray(8))) for _ in range(n)]


def test_sender_counts_0_to_14_and_wraps():
    s = E2ESender(0x100)
    seen = [counter_of(s.protect(bytearray(8))) for _ in range(32)]
    assert seen == [i % COUNTER_MODULO for i in range(32)]
    assert 15 not in seen


def test_checker_in_sequence_repetition_loss_and_wrong_sequence():
    f = _frames()
    c = E2EChecker(0x100, max_delta=3)
    assert c.check(f[0]) is E2EStatus.INITIAL
    assert c.check(f[1]) is E2EStatus.OK
    assert c.check(f[1]) is E2EStatus.REPEATED
    assert c.check(f[3]) is E2EStatus.OK_SOME_LOST  # one lost
    assert c.check(f[6]) is E2EStatus.OK_SOME_LOST  # two lost
    assert c.lost == 3
    assert c.check(f[10]) is E2EStatus.WRONG_SEQUENCE  # three lost: too far
    assert c.check(f[11]) is E2EStatus.OK_SOME_LOST  # ... but f[10], f[11] agree: re-sync
    assert c.check(f[12]) is E2EStatus.OK
    # across the wrap 14 -> 0
    for k in range(13, 32):
        assert c.check(f[k]) is E2EStatus.OK, k


def test_stale_frames_never_drag_the_checker_back():
    """Delayed frames arriving after newer ones are rejected, even two consecutive ones."""
    f = _frames()
    c = E2EChecker(0x100, max_delta=3)
    for k in range(0, 10):
        c.check(f[k])
    assert c.check(f[7]) is E2EStatus.WRONG_SEQUENCE
    assert c.check(f[8]) is E2EStatus.WRONG_SEQUENCE  # in sequence with f[7], but behind: no re-sync
    assert c.check(f[10]) is E2EStatus.OK


def test_a_restarted_sender_is_accepted_again():
    f = _frames()
    c = E2EChecker(0x100, max_delta=3)
    for k in range(0, 8):  # last counter 7
        c.check(f[k])
    g = _frames()  # restart at counter 0: behind by 7 -> outside the stale window, ahead by 8
    assert c.check(g[0]) is E2EStatus.WRONG_SEQUENCE
    assert c.check(g[1]) is E2EStatus.OK_SOME_LOST
    assert c.check(g[2]) is E2EStatus.OK
    # restart right behind the last counter: caught up once the counter passes it
    c2 = E2EChecker(0x100, max_delta=3)
    for k in range(0, 3):  # last counter 2
        c2.check(f[k])
    statuses = [c2.check(g[k]) for k in range(0, 5)]
    assert statuses[:3] == [E2EStatus.WRONG_SEQUENCE, E2EStatus.WRONG_SEQUENCE, E2EStatus.REPEATED]
    assert statuses[3] is E2EStatus.OK


def test_checker_rejects_bad_crc_and_short_frames():
    f = _frames()
    c = E2EChecker(0x100)
    bad = bytearray(f[0])
    bad[5] ^= 0x10
    assert c.check(bad) is E2EStatus.WRONG_CRC
    assert c.check(f[0][:7]) is E2EStatus.WRONG_CRC
    assert c.check(f[0]) is E2EStatus.INITIAL  # a bad frame does not touch the counter state
