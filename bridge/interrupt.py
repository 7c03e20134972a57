"""Ending a run on SIGINT (Ctrl-C) or SIGTERM without losing what was simulated: `StopRequest`.

    with StopRequest() as stop:            # SIGINT / SIGTERM now set stop.signum instead of ending the process
        result = sim.run(duration_s, stop=stop)   # the loop ends after the planner period it is in
    if stop:                               # end_reason "interrupted"; write the results, then
        sys.exit(stop.exit_code)           # 130 (SIGINT) or 143 (SIGTERM), the shell's 128 + signal number

The handler only records the signal (no exception can land in the middle of a tick, a solver call or a
CAN frame); the loop asks once per planner period. A second signal while the first is being handled
raises KeyboardInterrupt (the impatient Ctrl-C). Outside the main thread (where Python cannot install
signal handlers) the context does nothing. `Interrupted` is the exception for code that cannot poll a
flag (a sweep's parent waiting on its workers).
"""

from __future__ import annotations

import signal
import threading
from types import FrameType, TracebackType
from typing import Any

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)


def exit_code(signum: int) -> int:
    """The exit code of a process ended by a signal, as a shell reports it: 128 + the signal number."""
    return 128 + int(signum)


def signal_name(signum: int) -> str:
    return signal.Signals(signum).name


class Interrupted(BaseException):
    """A run or a sweep stopped by a signal (a BaseException, like KeyboardInterrupt: nothing that catches
    Exception swallows it)."""

    def __init__(self, signum: int) -> None:
        super().__init__(f"interrupted by {signal_name(signum)}")
        self.signum = int(signum)
        self.exit_code = exit_code(signum)


class StopRequest:
    """SIGINT and SIGTERM recorded as a request to stop (module docstring)."""

    def __init__(self, signals: tuple[int, ...] = STOP_SIGNALS) -> None:
        self.signals = signals
        self.signum: int | None = None
        self._previous: dict[int, Any] = {}

    def _handler(self, signum: int, frame: FrameType | None) -> None:
        if self.signum is not None:  # the second one: do not wait for the loop
            raise KeyboardInterrupt
        self.signum = signum

    def __enter__(self) -> StopRequest:
        if threading.current_thread() is threading.main_thread():
            for s in self.signals:
                self._previous[s] = signal.signal(s, self._handler)
        return self

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        for s, h in self._previous.items():
            signal.signal(s, h)
        self._previous = {}

    def __call__(self) -> bool:
        """True once a stop signal came (what the loop polls)."""
        return self.signum is not None

    def __bool__(self) -> bool:
        return self.signum is not None

    @property
    def exit_code(self) -> int:
        return exit_code(self.signum) if self.signum is not None else 0

    @property
    def name(self) -> str:
        return signal_name(self.signum) if self.signum is not None else ""
