"""The 10 ms frames' codecs with the per-message steps fused: no signal dictionaries on the hot path.

`MessageCodec` (codec.py) takes and returns {signal: value} dictionaries; every cycle the channel would
build one per frame, encode it, and then write the E2E counter and CRC in a second pass. Here each hot
message gets an encoder or decoder for a fixed signal order, precompiled from the same `Layout`:

  ProtectedEncoder  counter + values -> bytes, the strict DBC range check, the counter and the
                    Profile 1 CRC (e2e.py) in one pass (the steering and wheel-torque commands);
  SaturatedEncoder  values -> bytes, clamped into the signal ranges (the sensor feedback);
  TupleDecoder      bytes -> values in that order (the feedback the controller reads).

Each gives byte for byte (and value for value) what the dictionary path gives: the same raw-value
arithmetic (round((v - offset) / scale); raw * scale + offset), tests/unit/test_can_fused.py checks it
against the dictionary path and cantools. Where the dictionary path would refuse or take cantools'
generic route (a value outside its range, NaN, inf, a value that is not a plain int or float), the
encoders return None and the caller takes the dictionary path, so every refusal still carries cantools'
message and the E2E counter advances exactly as before.
"""

from __future__ import annotations

from collections.abc import Sequence

from ecas.ego_controller.errors import ConfigError

from .codec import Layout, MessageCodec
from .e2e import _T, COUNTER_BYTE, CRC8_INIT, CRC8_XOR_OUT, CRC_BYTE


def _layout(codec: MessageCodec) -> Layout:
    if codec.layout is None:
        raise ConfigError(f"DBC: message {codec.name!r} cannot be precompiled (big-endian, float or multiplexed)")
    return codec.layout


def _fields(codec: MessageCodec, signals: Sequence[str], table: tuple[tuple, ...]) -> tuple[tuple, ...]:
    by_name = {f[0]: f for f in table}
    missing = [s for s in signals if s not in by_name]
    if missing:
        raise ConfigError(f"DBC: message {codec.name!r} has no signal(s) {', '.join(missing)}")
    return tuple(by_name[s] for s in signals)


class ProtectedEncoder:
    """One E2E-protected message (CRC in byte 0, counter in byte 1's low nibble): `encode(counter, values)`
    with values in the order of `signals` (every signal but the CRC and the counter)."""

    __slots__ = ("frame_id", "signals", "_fields", "_length", "_crc0")

    def __init__(self, codec: MessageCodec, signals: Sequence[str]):
        lay = _layout(codec)
        others = tuple(n for n in lay.names if not (n.endswith("_CRC") or n.endswith("_Counter")))
        e2e = {f[0].rpartition("_")[2]: (f[1], f[2]) for f in lay.fields if f[0].endswith(("_CRC", "_Counter"))}
        if (
            not codec.protected
            or lay.length != 8
            or sorted(signals) != sorted(others)
            or e2e != {"CRC": (8 * CRC_BYTE, 8), "Counter": (8 * COUNTER_BYTE, 4)}
        ):
            raise ConfigError(
                f"DBC: {codec.name}: a protected 8-byte message (CRC in byte 0, counter in byte 1's low nibble) "
                f"with the signals {', '.join(others)} is needed"
            )
        self.frame_id = codec.frame_id
        self.signals = tuple(signals)
        # (start bit, mask, scale, offset, lo, hi, raw lo, raw hi) per signal: Layout.strict_fields
        self._fields = tuple(f[1:9] for f in _fields(codec, signals, lay.strict_fields))
        self._length = lay.length
        # the CRC state after the two data-ID bytes (e2e.e2e_crc's first two steps)
        fid = codec.frame_id
        self._crc0 = _T[_T[CRC8_INIT ^ (fid & 0xFF)] ^ ((fid >> 8) & 0xFF)]

    def encode(self, counter: int, values: Sequence[float]) -> bytearray | None:
        """The frame's 8 bytes with `counter` (0..14) and the CRC, or None where the dictionary path must
        decide (a value outside its DBC range or not a plain int/float: see the module docstring)."""
        x = counter << (8 * COUNTER_BYTE)
        for (start, mask, scale, offset, lo, hi, rlo, rhi), v in zip(self._fields, values, strict=True):
            if (v.__class__ is not float and v.__class__ is not int) or not lo <= v <= hi:
                return None
            raw = round((v - offset) / scale)  # cantools: numeric_scaled_to_raw
            if not rlo <= raw <= rhi:
                return None
            x |= (raw & mask) << start
        data = bytearray(x.to_bytes(self._length, "little"))
        t = _T
        c = self._crc0
        for i in range(1, self._length):
            c = t[c ^ data[i]]
        data[CRC_BYTE] = c ^ CRC8_XOR_OUT
        return data


class SaturatedEncoder:
    """`encode(values)`: MessageCodec.encode_saturated of {signals[i]: values[i]}, or None for a NaN (the
    dictionary path raises EncodeRefused with the signal's name)."""

    __slots__ = ("frame_id", "signals", "_fields", "_length")

    def __init__(self, codec: MessageCodec, signals: Sequence[str]):
        lay = _layout(codec)
        if sorted(signals) != sorted(lay.names):
            raise ConfigError(f"DBC: {codec.name}: every signal is needed: {', '.join(lay.names)}")
        self.frame_id = codec.frame_id
        self.signals = tuple(signals)
        # (start bit, mask, scale, offset, lo, hi) per signal: Layout.fields
        self._fields = tuple((f[1], f[3], f[5], f[6], f[7], f[8]) for f in _fields(codec, signals, lay.fields))
        self._length = lay.length

    def encode(self, values: Sequence[float]) -> bytearray | None:
        x = 0
        for (start, mask, scale, offset, lo, hi), v in zip(self._fields, values, strict=True):
            if v != v:  # NaN
                return None
            v = lo if v < lo else hi if v > hi else v
            x |= (round((v - offset) / scale) & mask) << start  # cantools: numeric_scaled_to_raw (round)
        return bytearray(x.to_bytes(self._length, "little"))


class TupleDecoder:
    """`decode(data)`: the values of `signals` in that order, as MessageCodec.decode gives them."""

    __slots__ = ("frame_id", "signals", "_fields", "_length")

    def __init__(self, codec: MessageCodec, signals: Sequence[str]):
        lay = _layout(codec)
        self.frame_id = codec.frame_id
        self.signals = tuple(signals)
        # (start bit, mask, signed, scale, offset) per signal: Layout.fields
        self._fields = tuple((f[1], f[3], f[4], f[5], f[6]) for f in _fields(codec, signals, lay.fields))
        self._length = lay.length

    def decode(self, data: bytes | bytearray) -> tuple[float, ...] | None:
        """None when the frame's length is not the message's (the dictionary path decides then)."""
        if len(data) != self._length:
            return None
        x = int.from_bytes(data, "little")
        out = []
        for start, mask, signed, scale, offset in self._fields:
            raw = (x >> start) & mask
            if signed and raw > (mask >> 1):
                raw -= mask + 1
            out.append(raw * scale + offset)  # cantools: LinearConversion.raw_to_scaled
        return tuple(out)
