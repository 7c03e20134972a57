"""Running one case function in a forked child process (libsumo allows one simulation per process)."""

from __future__ import annotations

import sys
import traceback
from collections.abc import Callable
from contextlib import redirect_stdout
from pathlib import Path
from typing import Any

from .common import CaseResult

CaseFn = Callable[..., CaseResult]  # fn(out_dir: str, **kwargs) -> its result


def _case_in_child(fn: CaseFn, out: str, kwargs: dict[str, Any]) -> CaseResult:
    try:
        with redirect_stdout(sys.stderr):
            res = fn(out, **kwargs)
    except Exception as exc:
        tb = traceback.format_exc(limit=4).strip().splitlines()
        res = {
            "holds": False,
            "injected": None,
            "detected": None,
            "details": {"traceback": tb},
            "outcome": f"internal error: {type(exc).__name__}: {exc}",
        }
    from ecas.tools.output import clean_json

    return clean_json(res)


def in_child(fn: CaseFn, out: Path, kwargs: dict[str, Any], timeout_s: float, daemon: bool = True) -> CaseResult:
    """fn(str(out), **kwargs) in a forked child process, killed after timeout_s."""
    from ecas.tools.sweep import call_forked

    res, why = call_forked(_case_in_child, (fn, str(out), kwargs), timeout_s, daemon, join_s=10.0)
    if res is None:
        why = why.replace("worker died", "the case's process died")
        res = {"holds": False, "injected": None, "detected": None, "outcome": why, "details": {}}
    return res
