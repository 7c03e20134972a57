"""Cases `interrupt.*` and `sweep.*`: a run or a sweep stopped by a signal.

interrupt.sigint / interrupt.sigterm: a 60 s real-time `ecas run --realtime --can virtual --can-log`
session (HIL-style) gets the signal once ~2.5 s are simulated; it must exit 130 / 143 with summary.json
(end_reason "interrupted", the simulated time), trace.csv up to that time, the plots and a closed CAN log.
sweep.sigterm_parent / sweep.sigkill_parent: a sweep of two 60 s cases on two workers; the signal goes to
its parent while both workers run; 5 s later no worker may be alive (tools/sweep.py: the workers' process
groups are ended on SIGTERM; they die with their parent on SIGKILL).
Real processes (`python -m ecas.tools.cli`), real SUMO, python-can's virtual bus.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from ecas.tools.output import read_trace

from .common import DEFAULT, CaseResult

LOG_BYTES_BEFORE_SIGNAL = 64_000  # ~1000 frames of the ASC log: ~2.5 s simulated at 1x
WORKER_GONE_WITHIN_S = 5.0  # s, after the signal to the sweep's parent


def _cli(*args: str, **kw) -> subprocess.Popen:
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    return subprocess.Popen(
        [sys.executable, "-m", "ecas.tools.cli", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
        **kw,
    )


def case_interrupt(out: str, signame: str) -> CaseResult:
    sig = signal.Signals[signame]
    o = Path(out)
    run, log = o / "run", o / "run.asc"
    proc = _cli("run", "--duration", "60", "--realtime", "--can", "virtual", "--can-log", str(log), "--out", str(run))
    try:
        t0 = time.monotonic()
        while time.monotonic() - t0 < 120.0 and proc.poll() is None:
            if log.exists() and log.stat().st_size > LOG_BYTES_BEFORE_SIGNAL:
                break
            time.sleep(0.1)
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=60.0)
    finally:
        if proc.poll() is None:
            proc.kill()
    problems = []
    expect = 128 + int(sig)
    if proc.returncode != expect:
        problems.append(f"exit {proc.returncode}, expected {expect}")
    if "Traceback" in err:
        problems.append("a traceback on stderr")
    s = json.loads((run / "summary.json").read_text()) if (run / "summary.json").exists() else {}
    t_sim = s.get("sim_time_s")
    if s.get("end_reason") != "interrupted" or s.get("interrupted_by") != sig.name:
        problems.append(f"summary end_reason {s.get('end_reason')!r}, interrupted_by {s.get('interrupted_by')!r}")
    rows = 0
    if (run / "trace.csv").exists():
        rows = read_trace(run / "trace.csv")[1].shape[0]
    if t_sim is None or rows != round(t_sim / 0.01) or not t_sim > 0.5:
        problems.append(f"trace rows {rows} for sim_time_s {t_sim}")
    plots = sorted(p.name for p in (run / "plots").glob("*.png")) if (run / "plots").exists() else []
    if not plots:
        problems.append("no plots")
    closed = log.exists() and log.read_text().rstrip().endswith("End TriggerBlock")
    if not closed:
        problems.append("the CAN log is not closed")
    return {
        "injected": sig.name,
        "detected": s.get("end_reason"),
        "holds": not problems,
        "outcome": (
            f"exit {proc.returncode}; {t_sim:.2f} s simulated: summary, {rows} trace rows, {len(plots)} plots, "
            f"closed CAN log"
            if not problems
            else "; ".join(problems)
        ),
        "details": {"exit": proc.returncode, "sim_time_s": t_sim, "plots": plots, "stderr": err.strip()[-300:]},
    }


def _children(pid: int) -> set[int]:
    out: set[int] = set()
    for task in Path(f"/proc/{pid}/task").glob("*"):
        try:
            out |= {int(c) for c in (task / "children").read_text().split()}
        except OSError:
            pass
    return out


def _alive(pid: int) -> bool:
    """Exists and is not a zombie."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat.rsplit(")", 1)[1].split()[0] != "Z"


def case_sweep_signal(out: str, signame: str) -> CaseResult:
    sig = signal.Signals[signame]
    o = Path(out)
    sweep = o / "sweep.toml"
    sweep.write_text(f'base = "{DEFAULT}"\ntimeout_s = 600\n[axes]\n"run.duration" = [60.0, 61.0]\n')
    parent = _cli("sweep", str(sweep), "--out", str(o / "out"), "--workers", "2", start_new_session=True)
    workers: set[int] = set()
    try:
        t0 = time.monotonic()
        while time.monotonic() - t0 < 60.0 and len(workers) < 2:
            time.sleep(0.2)
            workers = {c for c in _children(parent.pid) if _alive(c)}
        if len(workers) < 2:
            return {"injected": None, "detected": None, "holds": False, "outcome": "the workers did not start"}
        time.sleep(1.0)
        os.kill(parent.pid, sig)
        rc = parent.wait(timeout=10.0)
        time.sleep(WORKER_GONE_WITHIN_S)
        left = sorted(w for w in workers if _alive(w))
    finally:
        for w in workers:
            if _alive(w):
                os.kill(w, signal.SIGKILL)
        if parent.poll() is None:
            parent.kill()
    expect = 143 if sig == signal.SIGTERM else -int(signal.SIGKILL)
    holds = not left and rc == expect
    return {
        "injected": f"{sig.name} to the parent, 2 workers",
        "detected": f"{2 - len(left)} workers gone",
        "holds": holds,
        "outcome": (
            f"parent exit {rc}; no worker left {WORKER_GONE_WITHIN_S:g} s later"
            if holds
            else f"parent exit {rc} (expected {expect}); workers still alive: {left}"
        ),
        "details": {"workers": sorted(workers), "left": left, "exit": rc},
    }
