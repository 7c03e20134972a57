"""CAN log files (`--can-log FILE`): python-can's writers chosen by the file's extension (.asc, .blf,
.log), every frame stamped with simulation time. The channel (channel.py) and the vehicle node
(vehicle.py) write what was on the wire, as the controller side sees it (commands Tx, feedback Rx)."""

from __future__ import annotations

from pathlib import Path

import can

from ecas.ego_controller.errors import ConfigError

LOG_WRITERS = {".asc": can.ASCWriter, ".blf": can.BLFWriter, ".log": can.CanutilsLogWriter}


class CanLog:
    """A python-can log file (.asc, .blf or .log by extension) with simulation-time stamps."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        writer = LOG_WRITERS.get(self.path.suffix.lower())
        if writer is None:
            raise ConfigError(
                f"--can-log {self.path}: unknown log format {self.path.suffix!r}; allowed: {', '.join(LOG_WRITERS)}"
            )
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._w = writer(str(self.path))
        self.frames = 0

    def write(self, t: float, frame_id: int, data, is_rx: bool) -> None:
        self._w.on_message_received(
            can.Message(
                timestamp=t, arbitration_id=frame_id, data=bytes(data), is_extended_id=False, is_rx=is_rx, channel=0
            )
        )
        self.frames += 1

    def close(self) -> None:
        self._w.stop()


def open_log(path) -> CanLog | None:
    return CanLog(path) if path else None
