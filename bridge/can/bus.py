"""Which CAN bus a run uses (`--can`), and opening it through python-can.

  none                          no bus: the plant gets the command by a direct call (fastest sweeps)
  inproc[:NAME]                 ECAS's in-process bus (bridge/can/inproc.py; the default of `ecas run`):
                                a python-can BusABC without queue locks or frame copies; without NAME
                                a channel name unique to this run, so concurrent runs never share a bus
  virtual[:NAME]                python-can's in-process virtual bus (a deep copy of every frame into a
                                locked queue); without NAME a channel name unique to this run
  socketcan:IFACE               Linux SocketCAN, e.g. vcan0 (docs/can.md: how to create it)
  udp_multicast[:GROUP][,port=N]  python-can's UDP multicast bus: the only built-in interface that
                                connects separate processes without vcan (python-can docs,
                                "Virtual Interfaces"); needs msgpack (python-can[multicast])

Traps handled here (docs/architecture.md, "Dependency traps"): the virtual bus's send() blocks
forever when a receiver's queue is full, so its queues are bounded, every send has a timeout (a full
queue is a counted send error, never a hang) and the channel drains every queue every cycle; frames
are checked as Message(check=True) checks them (`Frame.make`), so a malformed frame never reaches the
bus. The virtual bus deep-copies every frame for every receiver; `Frame` (a can.Message) makes that copy
directly (its fields are immutable but the data, which is copied) instead of through the slower
copy.deepcopy (docs/performance.md). The in-process bus hands a Frame over to its receiver without a copy.
"""

from __future__ import annotations

import itertools
import os
import uuid
from dataclasses import dataclass, field
from pathlib import Path

import can

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.params import nearest

KINDS = ("none", "inproc", "virtual", "socketcan", "udp_multicast")
IN_PROCESS = ("inproc", "virtual")  # buses that exist inside one process only
VIRTUAL_RX_QUEUE = 4096  # frames; ~400 cycles of traffic, far more than one cycle ever leaves
UDP_DEFAULT_GROUP = "239.74.163.2"  # python-can's UdpMulticastBus.DEFAULT_GROUP_IPv4 (admin-scoped)
UDP_DEFAULT_PORT = 43113
VCAN_HELP = "sudo modprobe vcan; sudo ip link add dev vcan0 type vcan; sudo ip link set up vcan0"
MAX_STANDARD_ID = 0x7FF  # 11-bit identifiers
MAX_CLASSIC_DLC = 8  # bytes of a classic CAN frame
_seq = itertools.count()
_new = object.__new__


class Frame(can.Message):
    """A can.Message whose deep copy skips copy.deepcopy's generic machinery (same result). The channel
    never touches a Frame after sending it: the in-process bus hands it to its receiver (HANDED_OVER)."""

    __slots__ = ()
    HANDED_OVER = True

    @classmethod
    def make(cls, timestamp: float, arbitration_id: int, data: bytes | bytearray) -> Frame:
        """`Frame(timestamp=, arbitration_id=, data=, is_extended_id=False, check=True)` without the keyword
        machinery: a classic data frame with a standard ID and its own copy of data; raises ValueError on
        an ID outside 0..0x7FF or more than 8 data bytes (the checks Message(check=True) makes of it)."""
        if not 0 <= arbitration_id <= MAX_STANDARD_ID:
            raise ValueError(f"Standard arbitration IDs must be within 0..0x7FF, got {arbitration_id:#x}")
        n = len(data)
        if n > MAX_CLASSIC_DLC:
            raise ValueError(f"DLC was {n} but it should be <= {MAX_CLASSIC_DLC} for normal frames")
        f = _new(cls)
        f.timestamp = timestamp
        f.arbitration_id = arbitration_id
        f.is_extended_id = False
        f.is_remote_frame = False
        f.is_error_frame = False
        f.channel = None
        f.dlc = n
        f.data = bytearray(data)
        f.is_fd = False
        f.is_rx = False
        f.bitrate_switch = False
        f.error_state_indicator = False
        return f

    def __deepcopy__(self, memo):
        return can.Message(
            timestamp=self.timestamp,
            arbitration_id=self.arbitration_id,
            is_extended_id=self.is_extended_id,
            is_remote_frame=self.is_remote_frame,
            is_error_frame=self.is_error_frame,
            channel=self.channel,
            dlc=self.dlc,
            data=bytearray(self.data),
            is_fd=self.is_fd,
            is_rx=self.is_rx,
            bitrate_switch=self.bitrate_switch,
            error_state_indicator=self.error_state_indicator,
        )


def vcan_available(iface: str = "vcan0") -> bool:
    return Path("/sys/class/net", iface).exists()


def msgpack_available() -> bool:
    try:
        import msgpack  # noqa: F401
    except ImportError:
        return False
    return True


@dataclass(frozen=True)
class BusSpec:
    kind: str
    channel: str | None = None
    options: dict = field(default_factory=dict)

    @classmethod
    def parse(cls, text: str, where: str = "--can") -> BusSpec:
        text = text.strip()
        kind, _, rest = text.partition(":")
        kind, _, opts0 = kind.partition(",")
        parts = [s for s in ((rest.split(",") if rest else []) + ([opts0] if opts0 else [])) if s]
        if kind not in KINDS:
            raise ConfigError(
                f"{where}: unknown bus {kind!r}{nearest(kind, KINDS)}; allowed: none, inproc[:NAME], virtual[:NAME], "
                f"socketcan:IFACE, udp_multicast[:GROUP][,port=N]"
            )
        channel = None
        options: dict = {}
        for part in parts:
            k, sep, v = part.partition("=")
            if sep:
                if kind != "udp_multicast" or k != "port":
                    raise ConfigError(f"{where}: {text}: unknown option {k!r} (only udp_multicast takes port=N)")
                try:
                    port = int(v)
                except ValueError:
                    raise ConfigError(f"{where}: {text}: port must be an integer, got {v!r}") from None
                if not 1 <= port <= 65535:
                    raise ConfigError(f"{where}: {text}: port {port} is outside 1..65535")
                options["port"] = port
            elif channel is None:
                channel = part
            else:
                raise ConfigError(f"{where}: {text}: more than one channel")
        if kind == "none" and (channel or options):
            raise ConfigError(f"{where}: {text}: 'none' takes no channel")
        if kind == "socketcan" and not channel:
            raise ConfigError(f"{where}: socketcan needs an interface, e.g. socketcan:vcan0")
        if kind in IN_PROCESS and not channel:
            channel = f"ecas-{os.getpid()}-{next(_seq)}-{uuid.uuid4().hex[:8]}"
        if kind == "udp_multicast":
            channel = channel or UDP_DEFAULT_GROUP
            options.setdefault("port", UDP_DEFAULT_PORT)
        return cls(kind, channel, options)

    def __str__(self) -> str:
        if self.kind == "none":
            return "none"
        s = f"{self.kind}:{self.channel}"
        if self.kind == "udp_multicast":
            s += f",port={self.options['port']}"
        return s

    @property
    def synchronous(self) -> bool:
        """A frame sent is in the receiver's queue when send() returns (the in-process buses)."""
        return self.kind in IN_PROCESS

    def check_available(self, where: str = "--can") -> None:
        """ConfigError "<where> <spec>: ..." when the bus cannot exist here (a missing SocketCAN interface,
        udp_multicast without msgpack), before anything runs."""
        if self.kind == "socketcan" and not vcan_available(self.channel or ""):
            raise ConfigError(
                f"{where} {self}: network interface {self.channel!r} not found; a virtual one is "
                f"created with: {VCAN_HELP}"
            )
        if self.kind == "udp_multicast" and not msgpack_available():
            raise ConfigError(
                f"{where} {self}: the udp_multicast interface needs msgpack: pip install 'python-can[multicast]'"
            )

    def open(self, receive_ids=None) -> can.BusABC:
        """A python-can bus on this spec that receives only `receive_ids` (standard 11-bit IDs)."""
        if self.kind == "none":
            raise ConfigError("--can none: there is no bus to open")
        self.check_available()
        filters = (
            None
            if receive_ids is None
            else [{"can_id": int(i), "can_mask": 0x7FF, "extended": False} for i in receive_ids]
        )
        try:
            if self.kind == "inproc":  # one bus per side on a channel unique to the run: no filters needed
                from .inproc import InProcessBus

                return InProcessBus(channel=self.channel, rx_queue_size=VIRTUAL_RX_QUEUE)
            if self.kind == "virtual":
                # the in-process channel has exactly one bus per side: filtering would only cost time
                return can.Bus(
                    interface="virtual",
                    channel=self.channel,
                    receive_own_messages=False,
                    preserve_timestamps=True,
                    rx_queue_size=VIRTUAL_RX_QUEUE,
                )
            if self.kind == "socketcan":
                return can.Bus(
                    interface="socketcan", channel=self.channel, receive_own_messages=False, can_filters=filters
                )
            # udp_multicast delivers a process's own datagrams back to it (multicast loop): the
            # filters keep each side to the other side's frames
            return can.Bus(
                interface="udp_multicast",
                channel=self.channel,
                port=self.options["port"],
                fd=False,
                can_filters=filters,
            )
        except (OSError, can.CanError) as exc:
            raise ConfigError(f"--can {self}: cannot open the bus: {exc}") from None
