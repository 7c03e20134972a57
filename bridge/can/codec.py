"""The shipped DBC (bridge/can/ecas.dbc) through cantools: strict encoding, decoding, signal ranges.

Encoding a command never sends a NaN, an inf or an out-of-range value: `MessageCodec.encode`
checks finiteness first (cantools raises ValueError/OverflowError, not EncodeError, on NaN/inf)
and then encodes with cantools `strict=True` (which refuses a value outside the signal's DBC
minimum/maximum; `strict=False` would silently encode it). Both failures become `EncodeRefused`,
naming the signal, the message, the limit and the value, for the caller to replace the frame by
its safe command.

Sensor feedback is encoded with `encode_saturated`: like a real sensor, a value beyond the
signal's range is sent at the range's end (NaN is still refused).

Hot path: decoding, the saturated encoding and the strict encoding of in-range values use a layout
precompiled from the DBC (`Layout`: one 64-bit little-endian integer, shift, mask, two's complement,
raw * scale + offset with cantools' own rounding), faster than cantools' generic per-call path
(docs/performance.md) and equal to it byte for byte (tests/unit/test_can_codec.py checks it against
cantools). The strict path accepts exactly what cantools' strict=True accepts (the same range test,
minimum - |scale| 1e-6 <= value <= maximum + |scale| 1e-6, skipped for a raw value in the signal's value
table); anything else it hands to cantools, so every refusal carries cantools' own message. A message
the layout cannot express (big-endian or float signals, multiplexing) always goes through cantools.
"""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path

import cantools
from cantools.database.errors import EncodeError

from ecas.ego_controller.errors import ConfigError, EcasError

DBC_PATH = Path(__file__).with_name("ecas.dbc")


class EncodeRefused(EcasError):
    """A value that must not go on the bus (non-finite or outside the DBC range)."""


@lru_cache(maxsize=8)
def load_database(path: str | None = None):
    """The cantools database of `path` (default: the shipped ecas.dbc), parsed strictly once."""
    p = Path(path) if path else DBC_PATH
    try:
        return cantools.database.load_file(str(p), strict=True)
    except FileNotFoundError:
        raise ConfigError(f"{p}: DBC file not found") from None
    except Exception as exc:  # cantools raises several parse error types
        raise ConfigError(f"{p}: not a valid DBC file: {exc}") from None


class Layout:
    """Precompiled little-endian integer signals of one message (see the module docstring)."""

    __slots__ = ("length", "fields", "names", "strict_fields")

    def __init__(self, msg):
        self.length = msg.length
        self.fields = tuple(
            (
                s.name,
                s.start,
                s.length,
                (1 << s.length) - 1,
                s.is_signed,
                s.scale,
                s.offset,
                float(s.minimum),
                float(s.maximum),
            )
            for s in msg.signals
        )
        self.names = tuple(f[0] for f in self.fields)
        # strict encoding: the range with cantools' tolerance, the raw range the bit field holds, the value
        # table's raw values (their range test is skipped, as in cantools)
        self.strict_fields = tuple(
            (
                s.name,
                s.start,
                (1 << s.length) - 1,
                s.scale,
                s.offset,
                float(s.minimum) - abs(s.scale) * 1e-6,
                float(s.maximum) + abs(s.scale) * 1e-6,
                -(1 << (s.length - 1)) if s.is_signed else 0,
                (1 << (s.length - 1)) - 1 if s.is_signed else (1 << s.length) - 1,
                frozenset(s.conversion.choices or ()),
            )
            for s in msg.signals
        )

    @staticmethod
    def supports(msg) -> bool:
        return (
            not msg.is_multiplexed()
            and msg.length <= 8
            and not msg.is_container
            and all(
                s.byte_order == "little_endian"
                and not s.is_float
                and s.scale != 0
                and s.minimum is not None
                and s.maximum is not None
                for s in msg.signals
            )
        )

    def decode(self, data) -> dict[str, float]:
        x = int.from_bytes(data, "little")
        out = {}
        for name, start, _n, mask, signed, scale, offset, _lo, _hi in self.fields:
            raw = (x >> start) & mask
            if signed and raw > (mask >> 1):
                raw -= mask + 1
            out[name] = raw * scale + offset  # cantools: LinearConversion.raw_to_scaled
        return out

    def encode_strict(self, values: dict[str, float]) -> bytearray | None:
        """The bytes cantools' strict=True encoding gives, or None where it would refuse (or the values are
        not plain numbers of exactly this message's signals): the caller then asks cantools."""
        if len(values) != len(self.strict_fields):
            return None
        x = 0
        for name, start, mask, scale, offset, lo, hi, rlo, rhi, choices in self.strict_fields:
            v = values.get(name)
            if v.__class__ is not float and v.__class__ is not int:
                return None
            raw = round((v - offset) / scale)  # cantools: numeric_scaled_to_raw
            if not (lo <= v <= hi or raw in choices) or not rlo <= raw <= rhi:
                return None
            x |= (raw & mask) << start
        return bytearray(x.to_bytes(self.length, "little"))

    def encode_saturated(self, values: dict[str, float]) -> bytearray:
        x = 0
        for name, start, _n, mask, _signed, scale, offset, lo, hi in self.fields:
            v = values[name]
            v = lo if v < lo else hi if v > hi else v
            x |= (round((v - offset) / scale) & mask) << start  # cantools: numeric_scaled_to_raw (round)
        return bytearray(x.to_bytes(self.length, "little"))


class MessageCodec:
    """One DBC message: frame ID, signal names and ranges, strict encode, decode."""

    __slots__ = ("msg", "frame_id", "name", "length", "cycle_time_ms", "names", "ranges", "protected", "layout")

    def __init__(self, msg):
        self.msg = msg
        self.frame_id: int = msg.frame_id
        self.name: str = msg.name
        self.length: int = msg.length
        self.cycle_time_ms: int | None = msg.cycle_time
        self.names = tuple(s.name for s in msg.signals)
        self.ranges = {s.name: (float(s.minimum), float(s.maximum)) for s in msg.signals}
        self.protected = any(n.endswith("_CRC") for n in self.names) and any(n.endswith("_Counter") for n in self.names)
        self.layout = Layout(msg) if Layout.supports(msg) else None

    def encode(self, values: dict[str, float]) -> bytearray:
        """Finiteness check, then strict encoding (the layout's, else cantools'). Raises EncodeRefused."""
        for k, v in values.items():
            if not math.isfinite(v):  # cantools would raise ValueError/OverflowError here
                raise EncodeRefused(
                    f'Expected signal "{k}" value to be finite in message "{self.name}", but got {v!r}.'
                )
        if self.layout is not None:
            out = self.layout.encode_strict(values)
            if out is not None:
                return out
        try:
            return bytearray(self.msg.encode(values, scaling=True, padding=False, strict=True))
        except (EncodeError, ValueError, OverflowError, KeyError) as exc:
            raise EncodeRefused(str(exc)) from None

    def encode_saturated(self, values: dict[str, float]) -> bytearray:
        """Clamp every value into its signal range (a saturating sensor), then encode. NaN is refused."""
        for k, v in values.items():
            if v != v:  # NaN
                raise EncodeRefused(
                    f'Expected signal "{k}" value to be a number in message "{self.name}", but got nan.'
                )
        if self.layout is not None:
            return self.layout.encode_saturated(values)
        out = {}
        r = self.ranges
        for k, v in values.items():
            lo, hi = r[k]
            out[k] = lo if v < lo else hi if v > hi else v
        return bytearray(self.msg.encode(out, scaling=True, padding=False, strict=False))

    def decode(self, data: bytes | bytearray) -> dict[str, float]:
        """Physical values of every signal (numbers, enumerations as their integer values)."""
        if self.layout is not None and len(data) == self.layout.length:
            return self.layout.decode(data)
        return self.msg.decode(bytes(data), decode_choices=False, scaling=True)

    def resolution(self, signal: str) -> float:
        return float(self.msg.get_signal_by_name(signal).scale)


class Codec:
    """Every message of a DBC by name and by frame ID."""

    def __init__(self, path: str | Path | None = None):
        self.db = load_database(str(path) if path else None)
        self.by_name = {m.name: MessageCodec(m) for m in self.db.messages}
        self.by_id = {c.frame_id: c for c in self.by_name.values()}

    def __getitem__(self, name: str) -> MessageCodec:
        try:
            return self.by_name[name]
        except KeyError:
            raise ConfigError(f"DBC: no message {name!r}; messages: {', '.join(sorted(self.by_name))}") from None

    def name_of(self, frame_id: int) -> str | None:
        c = self.by_id.get(frame_id)
        return c.name if c else None


@lru_cache(maxsize=1)
def default_codec() -> Codec:
    return Codec()
