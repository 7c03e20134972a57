"""`ecas run`: every shipped scenario, determinism, and bad input (exit code 2, one error line)."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from ecas.tools.check.bad_input import BASE_SCENARIO
from ecas.tools.run import run_scenario
from ecas.tools.scenario import DEFAULT_SCENARIO, load_scenario
from ecas.tools.sweep import run_case_forked

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = sorted((ROOT / "sumo_nets" / "scenarios").glob("*.toml"))
KNOWN_FAILING: dict[str, str] = {}  # scenario stem -> reason (strict xfail keeps a known failure visible)


@pytest.mark.slow
@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_shipped_scenario_has_no_collision_and_no_road_departure(path, tmp_path, request):
    """Nominal MPC + torque vectoring (the scenarios' default) drives every shipped scenario with no
    footprint overlap, no SUMO collision and the footprint inside the road edges."""
    if path.stem in KNOWN_FAILING:
        request.applymarker(pytest.mark.xfail(strict=True, reason=KNOWN_FAILING[path.stem]))
    # each scenario in its own process, as `ecas run` and sweeps do (libsumo: one simulation per process;
    # after a route-file vehicle was moved by moveToXY a second start in the same process crashes)
    res = run_case_forked(str(path), {}, str(tmp_path), False, 300.0)
    assert res["status"] == "ok", res["error"]
    s = res["summary"]
    assert s["completed"], s["end_reason"]
    assert not s["collision"] and s["min_gap_m"] > 0.3
    assert s["sumo_collisions"] == 0
    assert not s["road_departure"]


@pytest.mark.slow
def test_default_scenario_outputs_and_rerun_is_identical(tmp_path):
    """The default scenario writes summary.json, trace.csv and the plots; a second run of the same
    scenario gives the same summary (timings aside) and the same trace, bit for bit."""
    sc = load_scenario(DEFAULT_SCENARIO)
    a = run_scenario(sc, tmp_path / "a", plots=True, quiet=True)
    b = run_scenario(sc, tmp_path / "b", plots=False, quiet=True)
    for key in (
        "collision",
        "min_gap_m",
        "max_abs_ey_m",
        "max_abs_epsi_rad",
        "max_abs_beta_rad",
        "iaca_delta_rad",
        "iaca_ax_mps2",
        "iaca_mz_nm",
        "qp_failures",
        "fallbacks",
        "sim_time_s",
        "end_reason",
    ):
        assert a[key] == b[key], key
    assert (tmp_path / "a" / "trace.csv").read_bytes() == (tmp_path / "b" / "trace.csv").read_bytes()
    summary = json.loads((tmp_path / "a" / "summary.json").read_text())
    for key in (
        "completed",
        "end_reason",
        "collision",
        "sumo_collisions",
        "min_gap_m",
        "road_departure",
        "max_abs_ey_m",
        "max_abs_epsi_rad",
        "max_abs_beta_rad",
        "iaca_delta_rad",
        "iaca_ax_mps2",
        "iaca_mz_nm",
        "planner",
        "solver",
        "torque_vectoring",
        "sim_time_s",
        "wall_time_s",
        "realtime_factor",
        "planner_ms",
        "qp_failures",
        "fallbacks",
    ):
        assert key in summary, key
    header = (tmp_path / "a" / "trace.csv").read_text().splitlines()[0].split(",")
    for col in (
        "t",
        "x",
        "y",
        "psi",
        "vx",
        "vy",
        "r",
        "delta",
        "ax",
        "ey",
        "epsi",
        "mz",
        "T_fl",
        "T_fr",
        "T_rl",
        "T_rr",
        "min_gap_m",
    ):
        assert col in header, col
    for png in ("trajectory.png", "timeseries.png"):
        assert (tmp_path / "a" / "plots" / png).stat().st_size > 10_000


def _ecas(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "ecas.tools.cli", *args], capture_output=True, text=True, cwd=cwd, timeout=120
    )


def _scenario(tmp_path: Path, text: str, net: str | None = "curve_r750.net.xml") -> Path:
    if net:
        shutil.copy(ROOT / "sumo_nets" / net, tmp_path / net)
    p = tmp_path / "s.toml"
    p.write_text(text)
    return p


BASE = BASE_SCENARIO  # one minimal valid scenario, shared with `ecas check`

BAD = {
    "unknown_key": (BASE.replace("lane = 0", "lnae = 0"), 'ego.lnae: unknown key (did you mean "lane"?)'),
    "wrong_type": (BASE.replace("speed_kmh = 80.0", 'speed_kmh = "fast"'), "ego.speed_kmh: expected a number"),
    "negative_speed": (
        BASE.replace("speed_kmh = 80.0", "speed_kmh = -5.0"),
        "ego.speed_kmh: -5.0 km/h is out of range",
    ),
    "friction_zero": (BASE + "[road]\nfriction = 0.0\n", "road.friction: 0.0 is out of range"),
    "friction_high": (BASE + "[road]\nfriction = 2.0\n", "road.friction: 2.0 is out of range"),
    "horizon_small": (BASE + "[controller]\nhorizon = 1\n", "controller.horizon: 1 is out of range"),
    "edge_missing": (BASE.replace('"e2"]', '"nope"]'), "ego.route"),
    "lane_missing": (BASE.replace("lane = 0", "lane = 5"), "ego.lane"),
    "route_disconnected": (BASE.replace('["e0", "e1", "e2"]', '["e0", "e2"]'), "ego.route"),
    "obstacle_beyond_lane": (BASE + '[[obstacle]]\nedge = "e1"\npos = 500.0\n', "obstacle[0].pos"),
    "missing_net": (BASE.replace("curve_r750.net.xml", "absent.net.xml"), "sumo.net: file 'absent.net.xml' not found"),
    "toml_syntax": ("[sumo\nnet = 1\n", "TOML syntax error"),
    "mpc_unknown_key": (BASE + "[mpc]\nq_eyy = 1.0\n", 'mpc.q_eyy: unknown key (did you mean "q_ey"?)'),
    "mpc_wrong_type": (BASE + '[mpc]\nq_ey = "x"\n', "mpc.q_ey: expected a number, got 'x'"),
    "mpc_bad_model": (BASE + '[mpc]\nslip_model = "dynamc"\n', "mpc.slip_model: 'dynamc' is not one of"),
    "mpc_twice": (BASE + "[controller]\nhorizon = 10\n[mpc]\nhorizon = 12\n", "mpc.horizon: also given as"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_scenario_gives_exit_2_and_one_error_line(case, tmp_path):
    """Each bad input: exit code 2, and stderr's single line `error: <file>: <key>: <what>` names the key."""
    text, expected = BAD[case]
    p = _scenario(tmp_path, text)
    r = _ecas("run", str(p), "--out", str(tmp_path / "out"), "--no-plots")
    assert r.returncode == 2, r.stderr + r.stdout
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith(f"error: {p}"), r.stderr
    assert expected in lines[0], lines[0]
    assert "Traceback" not in r.stderr


@pytest.mark.parametrize("kind", ["truncated", "not_xml", "not_a_net"])
def test_bad_network_gives_exit_2(kind, tmp_path):
    """A truncated network, a file that is not XML and an XML that is not a SUMO network are refused
    with exit code 2 before libsumo sees them (libsumo can crash on a truncated network)."""
    net = tmp_path / "curve_r750.net.xml"
    src = (ROOT / "sumo_nets" / "curve_r750.net.xml").read_text()
    net.write_text(
        {"truncated": src[: len(src) // 2], "not_xml": "this is not xml\n", "not_a_net": "<routes></routes>\n"}[kind]
    )
    p = _scenario(tmp_path, BASE, net=None)
    r = _ecas("run", str(p), "--out", str(tmp_path / "out"), "--no-plots")
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith("error: "), r.stderr
    assert "Traceback" not in r.stderr


def test_missing_scenario_file(tmp_path):
    """A missing scenario file: exit 2 naming the file."""
    r = _ecas("run", str(tmp_path / "none.toml"))
    assert r.returncode == 2 and "none.toml: file not found" in r.stderr


def test_take_over_id_that_never_departs_is_exit_2(tmp_path):
    """[ego] id of a vehicle that is not in the user's study: the run does not end silently empty; it
    fails at the end with exit 2 naming ego.id."""
    study = ROOT / "sumo_nets" / "scenarios" / "study" / "study.sumocfg"
    p = tmp_path / "s.toml"
    p.write_text(f'[sumo]\nconfig = "{study}"\n[ego]\nid = "nobody"\n[run]\nduration = 2.0\n')
    r = _ecas("run", str(p), "--out", str(tmp_path / "out"), "--no-plots", "--can", "none")
    assert r.returncode == 2 and "ego.id" in r.stderr and "never departed" in r.stderr, r.stderr


def test_config_and_net_together_is_exit_2(tmp_path):
    """sumo.config is an alternative to sumo.net/routes: both at once is refused, naming the key."""
    study = ROOT / "sumo_nets" / "scenarios" / "study" / "study.sumocfg"
    p = _scenario(tmp_path, BASE.replace("[sumo]\n", f'[sumo]\nconfig = "{study}"\n'))
    r = _ecas("run", str(p), "--out", str(tmp_path / "out"), "--no-plots")
    assert r.returncode == 2 and "sumo.config" in r.stderr, r.stderr
