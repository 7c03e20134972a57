"""An interrupted `ecas run` keeps what it simulated (tools/run.py, bridge/interrupt.py): SIGINT or SIGTERM
during a 60 s real-time HIL-style session (--realtime --can virtual --can-log) ends it with exit 130 / 143
and summary.json (end_reason "interrupted", the simulated time), trace.csv, the plots and a closed CAN log.
Real processes, real SUMO, python-can's virtual bus; and the plugin's finish() in a user's loop stopped
by a KeyboardInterrupt."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import can
import pytest

from ecas.tools.output import read_trace

pytestmark = pytest.mark.slow


@pytest.mark.parametrize("sig,code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_interrupted_run_writes_what_it_simulated(tmp_path, sig, code):
    """The signal comes once the CAN log holds 64 kB (~1000 frames: ~2.5 s simulated at 1x). Checked: the
    exit code; summary.json with end_reason "interrupted", interrupted_by, 0.5 s < sim_time_s < 60 s; a
    trace row per 10 ms tick up to sim_time_s (to the tick); the PNG plots; a CAN log python-can reads to
    its end with 4 frames per 10 ms cycle at least (steering, torques, two feedback frames)."""
    out, log = tmp_path / "run", tmp_path / "run.asc"
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    proc = subprocess.Popen(
        [sys.executable, "-m", "ecas.tools.cli", "run", "--duration", "60", "--realtime", "--can", "virtual"]
        + ["--can-log", str(log), "--out", str(out)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    try:
        t0 = time.monotonic()
        while time.monotonic() - t0 < 120.0 and proc.poll() is None:
            if log.exists() and log.stat().st_size > 64_000:
                break
            time.sleep(0.1)
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=60.0)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == code, err
    assert f"interrupted by {sig.name}" in err and "Traceback" not in err
    s = json.loads((out / "summary.json").read_text())
    assert s["end_reason"] == "interrupted" and s["interrupted_by"] == sig.name and not s["completed"]
    t_sim = s["sim_time_s"]
    assert 0.5 < t_sim < 60.0
    _, tr = read_trace(out / "trace.csv")  # the numeric columns (t first)
    assert tr.shape[0] == round(t_sim / 0.01) and tr[-1, 0] == pytest.approx(t_sim, abs=1e-6)
    assert sorted(p.name for p in (out / "plots").glob("*.png")), "no plots written"
    assert log.read_text().rstrip().endswith("End TriggerBlock")  # the writer was closed
    frames = list(can.LogReader(str(log)))
    assert len(frames) >= 4 * round(t_sim / 0.01)
    assert s["can"]["log"] == str(log)


def test_plugin_finish_after_keyboard_interrupt(tmp_path):
    """A user's libsumo loop stopped by KeyboardInterrupt (raised here after 3 s of SUMO time, as Ctrl-C
    would): finish() in the `finally` block gives end_reason "interrupted" with the time from the take-over
    to 3 s simulated and the trace up to it (to the 10 ms tick); without the interrupt the same loop ends
    at the end of its route."""
    code = """
import json, sys
import libsumo
from ecas.bridge import EgoPlugin
from ecas.sumo_nets import data_path
libsumo.start(["sumo", "-n", str(data_path("curve_r750.net.xml")), "--no-step-log", "true", "--step-length", "0.1"])
libsumo.route.add("r", ["e0", "e1", "e2"])
libsumo.vehicle.add("veh", "r", departSpeed="20")
plugin = EgoPlugin(libsumo, "veh")
try:
    try:
        while libsumo.simulation.getTime() < 30.0 and plugin.end_reason is None:
            libsumo.simulationStep()
            plugin.step()
            if sys.argv[1] == "stop" and libsumo.simulation.getTime() >= 3.0:
                raise KeyboardInterrupt
    finally:
        res = plugin.finish()
        print(json.dumps({k: res.summary[k] for k in ("end_reason", "sim_time_s", "completed", "takeover_time_s")}))
        print(res.loop.trace.shape[0])
except KeyboardInterrupt:
    pass
libsumo.close()
"""
    for arg, reason in (("stop", "interrupted"), ("go", "route_end")):
        r = subprocess.run([sys.executable, "-c", code, arg], capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stderr
        lines = r.stdout.strip().splitlines()
        s, rows = json.loads(lines[-2]), int(lines[-1])
        assert s["end_reason"] == reason, s
        if reason == "interrupted":
            assert not s["completed"] and s["sim_time_s"] == pytest.approx(3.0 - s["takeover_time_s"], abs=0.011)
            assert rows == round(s["sim_time_s"] / 0.01)
