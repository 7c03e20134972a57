"""`ecas bench` (tools/bench/): the planner, run and CAN benchmarks end to end on short inputs, and
the cvxpy baseline against the project's QP (when cvxpy is installed)."""

from __future__ import annotations

import json
import re
import sys

import pytest

from ecas.tools.bench import cli
from ecas.tools.bench.planner import TOL_AX_MPS2, TOL_DELTA_RAD, bench_planner


def test_bench_planner_prints_osqp_and_piqp_rows(capsys, tmp_path):
    """20 recorded steps, no cvxpy: exit code 0, a row per solver with finite median and p99,
    the targets block, and the JSON file with both contenders."""
    out_json = tmp_path / "planner.json"
    rc = cli.main(["planner", "--steps", "20", "--rounds", "1", "--no-cvxpy", "--out", str(out_json)])
    out = capsys.readouterr().out
    assert rc == 0
    for solver in ("osqp", "piqp"):
        m = re.search(rf"^\s*nominal/{solver}\s+([0-9.]+)\s+([0-9.]+)", out, re.MULTILINE)
        assert m, out
        median, p99 = float(m.group(1)), float(m.group(2))
        assert 0.0 < median <= p99
    assert "osqp median <= 0.5 ms" in out
    assert "cvxpy" in out  # the ratio line says the baseline was skipped
    data = json.loads(out_json.read_text())
    assert set(data["contenders"]) == {"nominal/osqp", "nominal/piqp"}
    assert data["steps"] == 20
    assert data["obstacles_in_scene"] == 3
    for c in data["contenders"].values():
        assert c["step"]["n"] == 20
        assert c["not_solved"] == 0


def test_bench_planner_rejects_unknown_solver():
    from ecas.ego_controller.errors import ConfigError

    with pytest.raises(ConfigError, match="unknown solver"):
        cli.main(["planner", "--steps", "2", "--solvers", "osqp,gurobi", "--no-cvxpy"])


def test_bench_run_prints_realtime_factor(capsys):
    """One run of the default SUMO scenario: exit code 0, a real-time factor and the breakdown."""
    rc = cli.main(["run", "--repeat", "1"])
    out = capsys.readouterr().out
    assert rc == 0
    m = re.search(r"^\s*real-time factor\s+([0-9.]+)x", out, re.MULTILINE)
    assert m, out
    assert float(m.group(1)) > 0.0
    for label in ("SUMO/world", "planner", "torque vectoring", "plant", "KPI/trace", "I/O (output)", "other"):
        assert label in out


def test_cvxpy_baseline_agrees_with_the_project_qp():
    """On a few recorded steps the cvxpy formulation is the project's QP: solved to eps 1e-9 its
    first input equals the exact optimum of the captured TrackingQP data within 1e-3 rad and
    1e-2 m/s^2 (in practice ~1e-7); at the benchmark settings (both OSQP, eps 1e-4) the steering
    agrees within 1e-3 rad on these early, obstacle-free steps. (a_x is loosely determined at
    eps 1e-4 by either solver, so it is only checked against the exact optimum.)"""
    pytest.importorskip("cvxpy", reason="cvxpy is not installed (pip install '.[bench]')")
    res = bench_planner(steps=8, rounds=1, solvers=("osqp",), use_cvxpy=True, others=False)
    ag = res["agreement"]
    assert ag["formulation"]["n"] == 8
    assert ag["formulation"]["max_abs_d_delta0_rad"] <= TOL_DELTA_RAD
    assert ag["formulation"]["max_abs_d_ax0_mps2"] <= TOL_AX_MPS2
    assert res["cvxpy_agreement_ok"]
    assert ag["same_settings"]["n"] == 8
    assert ag["same_settings"]["max_abs_d_delta0_rad"] <= TOL_DELTA_RAD
    assert res["contenders"]["cvxpy/osqp"]["not_solved"] == 0


def test_cvxpy_missing_is_a_note_not_an_error(capsys, monkeypatch):
    """Without cvxpy the planner benchmark still runs and tells how to install it."""
    monkeypatch.setattr(cli, "have_cvxpy", lambda: False)
    rc = cli.main(["planner", "--steps", "3", "--rounds", "1", "--solvers", "osqp"])
    out = capsys.readouterr().out
    assert rc == 0
    assert "pip install '.[bench]'" in out
    assert "skipped" in out


def _bench_can(tmp_path, capsys) -> tuple[float, str, dict]:
    """`ecas bench can` on a short sequence (no scenario runs): (the per-cycle median [ms], the report,
    the JSON)."""
    out_json = tmp_path / "can.json"
    assert cli.main(["can", "--cycles", "200", "--rounds", "1", "--no-runs", "--out", str(out_json)]) == 0
    out = capsys.readouterr().out
    m = re.search(r"--can inproc: cycle \(CanChannel.tick \+ feedback\)\s+median ([0-9.]+) ms", out)
    assert m, out
    return float(m.group(1)), out, json.loads(out_json.read_text())


def test_bench_can_prints_the_cycle_cost(capsys, tmp_path):
    """The per-cycle median and its stages on both in-process buses, their ratio, and the JSON."""
    median, out, data = _bench_can(tmp_path, capsys)
    assert 0.0 < median, out
    assert "encode commands (strict DBC ranges, E2E)" in out and "target: median <= 0.2 ms" in out
    assert "--can virtual: cycle" in out and "virtual / inproc" in out
    c = data["cycle"]
    assert c["buses"]["inproc"]["cycle"]["n"] == c["buses"]["virtual"]["cycle"]["n"] == 200
    assert c["frames_per_cycle"] == pytest.approx(4.2) and c["virtual_over_inproc"] > 0.0


@pytest.mark.bench
def test_bench_can_cycle_costs_less_than_50_ms(capsys, tmp_path):
    median, out, _ = _bench_can(tmp_path, capsys)
    assert median < 50.0, out


def test_bench_run_against_refuses_what_is_not_a_python(tmp_path, capsys):
    """A missing --against interpreter is a one-line error and exit 2; --modes without --against too."""
    from ecas.tools import cli as top

    assert top.main(["bench", "run", "--against", str(tmp_path / "nope")]) == 2
    err = capsys.readouterr().err
    assert (
        err.startswith(f"error: --against {tmp_path / 'nope'}: not an executable file") and len(err.splitlines()) == 1
    )
    assert top.main(["bench", "run", "--modes", "none"]) == 2
    assert "go with --against" in capsys.readouterr().err


@pytest.mark.slow
def test_bench_run_against_itself_runs_both_sides_as_processes(tmp_path, capsys):
    """This checkout against itself (the same venv python as the other side), one 0.3 s run per side:
    both sides ran (a summary each, the same KPIs: the same code on the same scenario), the ratios are
    formed, and the JSON holds the medians per mode."""
    out_json = tmp_path / "against.json"
    rc = cli.main(
        [
            "run",
            "--against",
            sys.executable,
            "--repeat",
            "1",
            "--modes",
            "none",
            "--duration",
            "0.3",
            "--out",
            str(out_json),
        ]
    )
    assert rc == 0
    out = capsys.readouterr().out
    assert "--can none" in out and "this / against" in out
    data = json.loads(out_json.read_text())
    this, other = data["contenders"]["this"], data["contenders"]["against"]
    assert len(this["runs"]["none"]) == len(other["runs"]["none"]) == 1
    a, b = this["runs"]["none"][0], other["runs"]["none"][0]
    assert {k: a[k] for k in ("collision", "min_gap_m", "max_abs_ey_m")} == {
        k: b[k] for k in ("collision", "min_gap_m", "max_abs_ey_m")
    }
    assert a["process_wall_s"] > a["loop_wall_s"] > 0.0 and a["realtime_factor"] > 0.0
    assert data["ratios"]["none"]["realtime_factor_this_over_against"] > 0.0
