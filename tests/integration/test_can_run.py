"""`ecas run` over CAN in SUMO (the default scenario): the virtual bus against the direct call, the
log of the run, fault injection, real time, the two-process mode (`ecas ecu`) over UDP multicast,
SocketCAN vcan0 where it exists, and the CLI's errors."""

from __future__ import annotations

import json
import os
import re
import socket
import subprocess
import sys
import time
from pathlib import Path

import can
import cantools
import numpy as np
import pytest
from crccheck.crc import Crc8SaeJ1850

import ecas.bridge.can.channel as channel_mod
from ecas.bridge.can import messages as M
from ecas.bridge.can.bus import msgpack_available, vcan_available
from ecas.bridge.can.codec import DBC_PATH
from ecas.bridge.can.ecu import TargetEcu
from ecas.bridge.can.faults import FaultInjector
from ecas.bridge.engine_records import TRACE_COLUMNS
from ecas.ego_controller.plant import Plant
from ecas.tools import cli
from ecas.tools.can_cmd import decode_log
from ecas.tools.output import read_trace
from ecas.tools.run import run_scenario
from ecas.tools.scenario import DEFAULT_SCENARIO, load_scenario

ROOT = Path(__file__).resolve().parents[2]

# The virtual-bus run differs from the direct call only by what the bus and the ECU do to the
# numbers: the DBC quantisation (steering 2e-5 rad, wheel torque 1 N m, yaw rate 1e-4 rad/s and
# steering angle 2e-5 rad in the feedback the torque vectoring reads) and the ECU's steering slew
# limit of 0.6 rad/s (active for ~14 of the 2000 cycles, when the planner's held steering steps).
# Measured: positions 6 mm, heading 1 mrad, min gap 1.4 mm, max |e_y| 0.7 mm, IACA_Mz 1.8 %.
# Stated tolerances, with margin:
TOL_ABS = {
    "min_gap_m": 0.02,
    "max_abs_ey_m": 0.02,
    "max_abs_epsi_rad": 0.003,
    "max_abs_beta_rad": 0.001,
    "max_abs_ey_after_m": 0.02,
    "max_abs_epsi_after_rad": 0.003,
}
TOL_REL = {"iaca_delta_rad": 0.02, "iaca_ax_mps2": 0.02, "iaca_mz_nm": 0.05}
TOL_PATH_M, TOL_PSI_RAD = 0.05, 0.005
SAME = ("completed", "end_reason", "collision", "road_departure", "sumo_collisions")


@pytest.fixture(scope="module")
def sc():
    return load_scenario(DEFAULT_SCENARIO)


@pytest.fixture(scope="module")
def runs(sc, tmp_path_factory):
    base = tmp_path_factory.mktemp("can_runs")
    log = base / "default.blf"
    virtual = run_scenario(sc, base / "virtual", plots=False, quiet=True, can="virtual", can_log=log)
    none = run_scenario(sc, base / "none", plots=False, quiet=True, can="none")
    return {"virtual": virtual, "none": none, "log": log, "dir": base}


def _trace(d: Path) -> np.ndarray:
    return read_trace(d / "trace.csv")[1]


def _assert_close(a: dict, b: dict, scale: float = 1.0) -> None:
    for k in SAME:
        assert a[k] == b[k], k
    for k, tol in TOL_ABS.items():
        assert abs(a[k] - b[k]) <= tol * scale, (k, a[k], b[k])
    for k, tol in TOL_REL.items():
        assert abs(a[k] - b[k]) <= tol * scale * abs(b[k]), (k, a[k], b[k])


def test_virtual_bus_run_matches_the_direct_call_within_the_quantisation(runs):
    a, b = runs["virtual"], runs["none"]
    assert "can" not in b  # --can none: the direct call, no channel at all
    assert a["completed"] and not a["collision"]
    _assert_close(a, b)
    ta, tb = _trace(runs["dir"] / "virtual"), _trace(runs["dir"] / "none")
    assert ta.shape == tb.shape
    for col, tol in (("x", TOL_PATH_M), ("y", TOL_PATH_M), ("psi", TOL_PSI_RAD)):
        i = TRACE_COLUMNS.index(col)
        assert np.max(np.abs(ta[:, i] - tb[:, i])) <= tol, col


def test_summary_reports_the_can_counters(runs):
    s = json.loads((runs["dir"] / "virtual" / "summary.json").read_text())["can"]
    for key in (
        "frames_sent",
        "frames_received",
        "crc_errors",
        "counter_errors",
        "timeouts",
        "rejected_commands",
        "safe_state_entries",
        "injected",
    ):
        assert key in s, key
    assert s["frames_sent"] == s["frames_received"] == 2 * 2000 + 200  # 2 commands per 10 ms, status per 100 ms
    assert s["crc_errors"] == s["counter_errors"] == s["timeouts"] == s["rejected_commands"] == 0
    assert s["safe_state_entries"] == 0 and s["commands_replaced"] == 0
    assert s["injected"] == {"drop": 0, "corrupt": 0, "delay": 0, "repeat": 0}
    assert s["interface"].startswith("virtual:ecas-")


def test_log_of_the_default_run_decodes_with_cantools_every_command_with_valid_e2e(runs):
    """Checked independently of the project's E2E code: cantools and the shipped DBC decode every
    frame; every command frame's CRC (crccheck's CRC-8 SAE J1850 over data ID low, high, bytes
    1..7) is valid and its counter advances by one (mod 15); simulation-time stamps at 10/100 ms."""
    db = cantools.database.load_file(str(DBC_PATH))
    msgs = list(can.LogReader(str(runs["log"])))
    assert len(msgs) == 2 * (2 * 2000 + 200)
    last: dict[int, int] = {}
    times: dict[int, list[float]] = {}
    for m in msgs:
        msg = db.get_message_by_frame_id(m.arbitration_id)
        sig = msg.decode(bytes(m.data))
        times.setdefault(m.arbitration_id, []).append(m.timestamp)
        crc_names = [n for n in sig if n.endswith("_CRC")]
        if not crc_names:
            assert m.is_rx
            continue
        assert not m.is_rx
        fid = m.arbitration_id
        assert sig[crc_names[0]] == Crc8SaeJ1850.calc(bytes([fid & 0xFF, fid >> 8]) + bytes(m.data[1:]))
        ctr = next(v for n, v in sig.items() if n.endswith("_Counter"))
        if fid in last:
            assert ctr == (last[fid] + 1) % 15
        last[fid] = ctr
    for name, period in (
        (M.STEER_CMD, 0.01),
        (M.TORQUE_CMD, 0.01),
        (M.WHEEL_SPEEDS, 0.01),
        (M.VEHICLE_DYNAMICS, 0.01),
        (M.PLANNER_STATUS, 0.1),
        (M.DIAG, 0.1),
    ):
        t = np.asarray(times[db.get_message_by_name(name).frame_id])
        assert np.allclose(np.diff(t), period, atol=1e-6), name
    assert times[M.frame_id(M.STEER_CMD)][0] == 0.0 and times[M.frame_id(M.STEER_CMD)][-1] == pytest.approx(19.99)
    # and the project's own decoder agrees
    res = decode_log(runs["log"], summary_only=True)
    assert res["e2e"]["ok"] == res["e2e"]["checked"] == 4200


def test_channel_hook_itself_changes_nothing(sc, runs, tmp_path, monkeypatch):
    """A channel that passes the command unchanged gives the direct call's trace bit for bit: the
    hook in the loop adds nothing of its own (channel=None is the unchanged loop)."""
    monkeypatch.setattr(channel_mod, "make_channel", lambda *a, **k: channel_mod.DirectChannel(realtime=False))
    run_scenario(sc, tmp_path, plots=False, quiet=True, can="none")
    assert (tmp_path / "trace.csv").read_bytes() == (runs["dir"] / "none" / "trace.csv").read_bytes()


def test_injected_faults_are_all_detected_and_no_corrupted_frame_reaches_the_plant(sc, tmp_path, monkeypatch):
    """The example fault spec of docs/can.md (drop, corrupt, delay, repeat): every corrupted frame is a CRC
    error, every frame the ECU accepted is one the controller produced, and the plant got exactly the ECU's
    outputs."""
    produced: set[bytes] = set()
    accepted: list[bytes] = []
    ecu_out: list[tuple] = []
    plant_in: list[tuple] = []
    orig_process, orig_receive, orig_cycle = FaultInjector.process, TargetEcu.receive, TargetEcu.cycle
    orig_advance = Plant.advance

    def process(self, cycle, frames):
        produced.update(bytes(d) for _, d in frames)
        return orig_process(self, cycle, frames)

    def receive(self, fid, data):
        st = orig_receive(self, fid, data)
        if st is not None and st.accepted:
            accepted.append(bytes(data))
        return st

    def cycle(self):
        out = orig_cycle(self)
        ecu_out.append((out.steer_rad, tuple(out.torques_nm)))
        return out

    def advance(self, duration_s, steer, torques, mu):
        plant_in.append((steer, tuple(torques)))
        return orig_advance(self, duration_s, steer, torques, mu)

    for cls, name, fn in (
        (FaultInjector, "process", process),
        (TargetEcu, "receive", receive),
        (TargetEcu, "cycle", cycle),
        (Plant, "advance", advance),
    ):
        monkeypatch.setattr(cls, name, fn)
    s = run_scenario(
        sc,
        tmp_path,
        plots=False,
        quiet=True,
        can="virtual",
        can_fault="drop=0.05,corrupt=0.01,delay_ms=20,repeat=0.01,seed=1",
    )
    c = s["can"]
    inj = c["injected"]
    assert inj["corrupt"] > 20 and inj["drop"] > 100 and inj["repeat"] > 20 and inj["delay"] > 3000
    assert c["crc_errors"] == inj["corrupt"]
    assert c["counter"]["repeated"] > 0 and c["rejected_commands"] == c["crc_errors"] + c["counter_errors"]
    assert accepted and all(a in produced for a in accepted)
    assert plant_in == ecu_out and len(plant_in) == 2000
    assert s["completed"]


def test_five_percent_frame_loss_still_completes_without_collision(sc, tmp_path):
    s = run_scenario(sc, tmp_path, plots=False, quiet=True, can="virtual", can_fault="drop=0.05,seed=1")
    assert s["completed"] and not s["collision"] and s["sumo_collisions"] == 0 and not s["road_departure"]
    c = s["can"]
    assert 0.04 < c["injected"]["drop"] / (2 * 2000 + 200) < 0.06
    assert c["frames_received"] == c["frames_sent"] == 2 * 2000 + 200 - c["injected"]["drop"]
    assert c["crc_errors"] == 0 and c["counter"]["lost"] > 0
    assert s["min_gap_m"] > 0.3


def _realtime_run(tmp_path) -> dict:
    """0.5 s of the default scenario over the virtual bus in real time: the run's summary."""
    return run_scenario(
        load_scenario(DEFAULT_SCENARIO, {"run.duration": 0.5}),
        tmp_path,
        plots=False,
        quiet=True,
        can="virtual",
        realtime=True,
    )


def test_realtime_mode_reports_its_pacing(tmp_path):
    r = _realtime_run(tmp_path)["realtime"]
    assert r["cycles"] == 50 and set(r) >= {"cycles", "deadline_misses", "jitter_ms_p99"}


@pytest.mark.bench
def test_realtime_mode_paces_to_the_wall_clock(tmp_path):
    s = _realtime_run(tmp_path)
    assert s["wall_time_s"] >= 0.48 and 0.8 <= s["realtime_factor"] <= 1.05
    assert s["timing_s"]["realtime_wait_s"] > 0.2


def _free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("", 0))
        return s.getsockname()[1]


def _start_ecu(*args) -> subprocess.Popen:
    p = subprocess.Popen(
        [sys.executable, "-m", "ecas.tools.cli", "ecu", *args],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env={**os.environ, "PYTHONUNBUFFERED": "1"},
    )
    line = p.stdout.readline()  # "ecas ecu: listening on ..." once its bus is open
    if "listening" not in line:
        p.kill()
        raise AssertionError(f"ecas ecu did not start: {line!r} {p.stderr.read()}")
    return p


needs_msgpack = pytest.mark.skipif(
    not msgpack_available(), reason="python-can's udp_multicast bus needs msgpack (pip install 'python-can[multicast]')"
)


@pytest.mark.slow
@needs_msgpack
def test_two_processes_over_udp_multicast(sc, runs, tmp_path):
    """`ecas ecu` (ECU emulator + plant) in its own process, the controller in this one, over
    python-can's UDP multicast bus (the built-in interface that crosses processes without vcan).
    Every input of the controller comes back over the bus (pose and tyre forces in the SIM_*
    frames); corrupted frames are counted by the ECU process and reported back in TECU_DIAG."""
    bus = f"udp_multicast,port={_free_udp_port()}"
    p = _start_ecu("--can", bus, "--idle-timeout", "60", "--summary", str(tmp_path / "ecu.json"))
    try:
        s = run_scenario(
            sc, tmp_path / "out", plots=False, quiet=True, can=bus, ecu="remote", can_fault="corrupt=0.01,seed=2"
        )
        out, err = p.communicate(timeout=30)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 0, err
    ecu = json.loads((tmp_path / "ecu.json").read_text())[0]
    c = s["can"]
    assert c["mode"] == "remote" and c["ecu_counters_from"] == "TECU_DIAG"
    assert c["injected"]["corrupt"] > 20
    assert c["crc_errors"] == c["injected"]["corrupt"] == ecu["crc_errors"]
    assert ecu["cycles"] == 2000 and ecu["frames_received"] == c["frames_sent"]
    # the same run as in-process within the quantisation (plus 1 % corrupted frames held for a cycle)
    _assert_close(s, runs["virtual"], scale=2.0)


@pytest.mark.slow
@needs_msgpack
def test_ecu_on_its_own_clock_accepts_a_replayed_log(runs, tmp_path, capsys):
    """HIL style: `ecas ecu --clock wall` in front of `ecas can replay LOG --only commands`."""
    bus = f"udp_multicast,port={_free_udp_port()}"
    short = tmp_path / "short.asc"
    w = can.ASCWriter(str(short))
    for m in can.LogReader(str(runs["log"])):
        if m.timestamp > 1.0:
            break
        w.on_message_received(m)
    w.stop()
    p = _start_ecu(
        "--can",
        bus,
        "--clock",
        "wall",
        "--start-on-frame",
        "--duration",
        "2.5",
        "--speed-kmh",
        "80",
        "--summary",
        str(tmp_path / "ecu.json"),
    )
    try:
        rc = cli.main(["can", "replay", str(short), "--can", bus, "--only", "commands"])
        out = capsys.readouterr().out
        p.communicate(timeout=30)
    finally:
        if p.poll() is None:
            p.kill()
    assert rc == 0, out
    n = int(re.search(r"replay: (\d+) frames", out).group(1))
    assert n == 2 * 101 + 11
    ecu = json.loads((tmp_path / "ecu.json").read_text())[0]
    assert ecu["frames_received"] == n and ecu["crc_errors"] == 0 and ecu["cycles"] == 250


@pytest.mark.skipif(
    not vcan_available("vcan0"),
    reason="no SocketCAN interface vcan0 (this kernel may lack the vcan module); create it with: "
    "sudo modprobe vcan; sudo ip link add dev vcan0 type vcan; sudo ip link set up vcan0",
)
def test_socketcan_vcan0_in_process_and_two_processes(sc, tmp_path):
    short = load_scenario(DEFAULT_SCENARIO, {"run.duration": 3.0})
    s = run_scenario(short, tmp_path / "a", plots=False, quiet=True, can="socketcan:vcan0")
    assert s["can"]["frames_received"] == s["can"]["frames_sent"] and s["can"]["crc_errors"] == 0
    p = _start_ecu("--can", "socketcan:vcan0", "--idle-timeout", "60")
    try:
        r = run_scenario(short, tmp_path / "b", plots=False, quiet=True, can="socketcan:vcan0", ecu="remote")
        p.communicate(timeout=30)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 0 and r["completed"]


BAD_CAN_OPTIONS = [
    (["--can", "bogus"], "error: --can: unknown bus 'bogus'"),
    (["--can-log", "x.txt"], "error: --can-log x.txt: unknown log format '.txt'"),
    (
        ["--can-fault", "drop=0.5,dealy_ms=3"],
        'error: --can-fault: dealy_ms: unknown key (did you mean "delay_ms"?)',
    ),
    (["--ecu", "remote"], "error: --ecu remote: the inproc bus"),  # the default bus exists in one process
    (["--can", "none", "--can-fault", "drop=0.1"], "error: --can-fault needs a bus"),
]


@pytest.mark.parametrize("args,msg", BAD_CAN_OPTIONS)
def test_bad_can_options_exit_2_with_one_error_line(args, msg, capsys, tmp_path):
    rc = cli.main(["run", "--no-plots", "--out", str(tmp_path), *args])
    err = capsys.readouterr().err
    assert rc == 2 and err.startswith(msg) and len(err.strip().splitlines()) == 1, err


@pytest.mark.bench
@pytest.mark.parametrize("args,msg", BAD_CAN_OPTIONS)
def test_bad_can_options_are_refused_before_sumo_runs(args, msg, capsys, tmp_path):
    t0 = time.perf_counter()
    rc = cli.main(["run", "--no-plots", "--out", str(tmp_path), *args])
    assert rc == 2 and capsys.readouterr().err.startswith(msg)
    assert time.perf_counter() - t0 < 5.0  # refused before SUMO runs the scenario


def test_can_decode_cli(runs, capsys):
    assert cli.main(["can", "decode", str(runs["log"]), "--id", "ECAS_PLANNER_STATUS"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert len(out) == 200 + 1 and "PlannerSt_QPStatus=solved" in out[0] and "[E2E initial]" in out[0]
    assert (
        "E2E: 200 protected frames, 200 ok; CRC errors 0, wrong data ID 0, repeated 0, wrong sequence 0, lost 0"
        in (out[-1])
    )
