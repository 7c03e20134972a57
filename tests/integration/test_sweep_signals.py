"""A sweep's parent stopped by a signal leaves no worker running (tools/sweep.py): SIGTERM is forwarded to
the workers' process groups and the parent exits 143; after SIGKILL of the parent (which cannot forward
anything) the workers die by their parent-death signal. Real `ecas sweep` processes, real SUMO runs."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from ecas.sumo_nets import data_path

pytestmark = pytest.mark.slow

DEFAULT = data_path("scenarios", "paper_r750_stopped.toml")


def _children(pid: int) -> set[int]:
    out: set[int] = set()
    for task in Path(f"/proc/{pid}/task").glob("*"):
        try:
            out |= {int(c) for c in (task / "children").read_text().split()}
        except OSError:
            pass
    return out


def _alive(pid: int) -> bool:
    """A process that exists and is not a zombie (a zombie has ended; only its entry waits to be reaped)."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat.rsplit(")", 1)[1].split()[0] != "Z"


def _start_sweep(tmp_path: Path) -> tuple[subprocess.Popen, set[int]]:
    """`ecas sweep` of two 60 s cases on two workers, until both workers run; (the parent, worker pids)."""
    sweep = tmp_path / "sweep.toml"
    sweep.write_text(f'base = "{DEFAULT}"\ntimeout_s = 600\n[axes]\n"run.duration" = [60.0, 61.0]\n')
    parent = subprocess.Popen(
        [sys.executable, "-m", "ecas.tools.cli", "sweep", str(sweep), "--out", str(tmp_path / "out"), "--workers", "2"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,  # the test's own process group stays out of it
    )
    t0 = time.monotonic()
    workers: set[int] = set()
    while time.monotonic() - t0 < 60.0 and len(workers) < 2:
        time.sleep(0.2)
        workers = {c for c in _children(parent.pid) if _alive(c)}
    assert len(workers) == 2, f"the sweep did not start its two workers: {workers}"
    time.sleep(1.0)  # the workers are inside their runs (SUMO started)
    return parent, workers


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL])
def test_no_worker_survives_its_sweep_parent(tmp_path, sig):
    """sig to the sweep's parent while both workers run 60 s cases: 5 s later no worker is alive (a worker
    left alone would run for ~20 s more). SIGTERM: the parent itself exits 143 and says how to resume."""
    parent, workers = _start_sweep(tmp_path)
    try:
        os.kill(parent.pid, sig)
        rc = parent.wait(timeout=10.0)
        time.sleep(5.0)
        left = [w for w in workers if _alive(w)]
        assert not left, f"workers {left} still running 5 s after {sig.name} of the parent"
        if sig == signal.SIGTERM:
            err = parent.stderr.read()
            assert rc == 143, err
            assert "interrupted by SIGTERM" in err and "rerun the same command to resume" in err
        else:
            assert rc == -signal.SIGKILL
    finally:
        for w in workers:
            if _alive(w):
                os.kill(w, signal.SIGKILL)
        if parent.poll() is None:
            parent.kill()
