"""ECAS's in-process CAN bus (`--can inproc`): a python-can `BusABC` without queue locks or frame copies.

Every bus opened on one channel name in a process sees what the others send (like python-can's virtual
interface); each has its own receive queue, a `collections.deque` (append and popleft are atomic under
the GIL, so the sender and a receiving thread need no lock). Differences from python-can's VirtualBus,
which puts a deep copy of every frame into a `queue.Queue` (a lock and a condition per put and get):

  - a `Frame` (bridge/can/bus.py: a can.Message the channel builds per frame and never touches again)
    is handed to the last receiver as it is; every other receiver, and every other Message, gets a copy
    of its own (the same fields, its data copied);
  - a full receive queue (`rx_queue_size`, bounded) never blocks: the frame is not delivered to that
    receiver and send() raises CanOperationError (the channel counts a send error);
  - recv(0) is a poll of the deque; a blocking recv(timeout) (a Notifier's thread, the ECU process's
    loop) waits on a condition that a sender notifies only while someone is waiting.

Timestamps are kept as sent (`preserve_timestamps=True`, the default here: the channel stamps frames
with simulation time); received copies carry the bus's channel name and is_rx=True (False for the
sender's own, with receive_own_messages), as the virtual bus's do. Filters (`can_filters`) work as on
any python-can bus. The bus is registered with python-can as the interface "inproc" (pyproject.toml
entry point "can.interface"), so `can.Bus(interface="inproc", channel=NAME)` opens it, and python-can's
Notifier, Logger and writers work on it unchanged (tests/unit/test_can_inproc.py).
"""

from __future__ import annotations

import threading
import time
from collections import deque
from typing import Any

import can

INPROC_RX_QUEUE = 4096  # frames per receiver; ~400 cycles of the channel's traffic

_channels: dict[Any, list[InProcessBus]] = {}
_channels_lock = threading.Lock()
_new = object.__new__


def copy_message(msg: can.Message, timestamp: float, channel: Any, is_rx: bool = True) -> can.Message:
    """A received copy of msg: every field, its own data, is_rx, the receiving bus's channel."""
    c = _new(can.Message)
    c.timestamp = timestamp
    c.arbitration_id = msg.arbitration_id
    c.is_extended_id = msg.is_extended_id
    c.is_remote_frame = msg.is_remote_frame
    c.is_error_frame = msg.is_error_frame
    c.channel = channel
    c.dlc = msg.dlc
    c.data = bytearray(msg.data)
    c.is_fd = msg.is_fd
    c.is_rx = is_rx
    c.bitrate_switch = msg.bitrate_switch
    c.error_state_indicator = msg.error_state_indicator
    return c


class InProcessBus(can.BusABC):
    """See the module docstring."""

    def __init__(
        self,
        channel: Any = "inproc",
        receive_own_messages: bool = False,
        rx_queue_size: int = INPROC_RX_QUEUE,
        preserve_timestamps: bool = True,
        can_filters: Any = None,
        **kwargs: Any,
    ) -> None:
        if rx_queue_size < 1:
            raise ValueError(f"InProcessBus: rx_queue_size must be >= 1, got {rx_queue_size}")
        self._rx: deque[can.Message] = deque()
        self._max = int(rx_queue_size)
        self._cond = threading.Condition(threading.Lock())
        self._waiting = 0
        self._open = True
        super().__init__(channel=channel, can_filters=can_filters, **kwargs)
        self.channel_id = channel
        self.channel_info = f"ECAS in-process bus {channel!r}"
        self.receive_own_messages = receive_own_messages
        self.preserve_timestamps = preserve_timestamps
        with _channels_lock:
            self._peers = _channels.setdefault(channel, [])
            self._peers.append(self)

    # ------------------------------------------------------------------ sending
    def send(self, msg: can.Message, timeout: float | None = None) -> None:
        """Deliver msg to every other bus on the channel (and to this one with receive_own_messages);
        never blocks (timeout is accepted for the BusABC signature). Raises CanOperationError when the
        bus is closed or a receiver's queue was full."""
        if not self._open:
            raise can.CanOperationError("Cannot operate on a closed bus")
        ts = msg.timestamp if self.preserve_timestamps else time.time()
        targets = [b for b in self._peers if b is not self or self.receive_own_messages]
        full = False
        handover = getattr(msg.__class__, "HANDED_OVER", False)
        last = len(targets) - 1
        for i, bus in enumerate(targets):
            q = bus._rx
            if len(q) >= bus._max:
                full = True
                continue
            if handover and i == last:  # the sender's Frame itself (the copies for the others are made)
                msg.timestamp = ts
                msg.channel = bus.channel_id
                msg.is_rx = bus is not self
                out = msg
            else:
                out = copy_message(msg, ts, bus.channel_id, bus is not self)
            q.append(out)
            if bus._waiting:
                with bus._cond:
                    bus._cond.notify_all()
        if full:
            raise can.CanOperationError("InProcessBus: a receiver's queue is full; the frame was not delivered to it")

    # ------------------------------------------------------------------ receiving
    def recv(self, timeout: float | None = None) -> can.Message | None:
        """The next frame that passes the filters, waiting up to timeout seconds (None: forever, 0: poll)."""
        q = self._rx
        filtered = self._filters is not None
        deadline = None
        while True:
            if not self._open:
                raise can.CanOperationError("Cannot operate on a closed bus")
            if q:
                msg = q.popleft()
                if not filtered or self._matches_filters(msg):
                    return msg
                continue
            if timeout is not None and timeout <= 0.0:
                return None
            if deadline is None and timeout is not None:
                deadline = time.monotonic() + timeout
            with self._cond:
                self._waiting += 1
                try:
                    while not q and self._open:
                        remaining = None if deadline is None else deadline - time.monotonic()
                        if remaining is not None and remaining <= 0.0:
                            break
                        self._cond.wait(remaining)
                finally:
                    self._waiting -= 1
            if not q:
                if not self._open:
                    raise can.CanOperationError("Cannot operate on a closed bus")
                return None

    def _recv_internal(self, timeout: float | None) -> tuple[can.Message | None, bool]:
        return self.recv(timeout), True

    # ------------------------------------------------------------------ closing
    def shutdown(self) -> None:
        super().shutdown()
        if not self._open:
            return
        self._open = False
        with _channels_lock:
            self._peers.remove(self)
            if not self._peers:
                _channels.pop(self.channel_id, None)
        with self._cond:
            self._cond.notify_all()
