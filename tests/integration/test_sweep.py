"""`ecas sweep`: expansion, validation, failures recorded, resume, timeout, pool vs Dask."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import pytest

from ecas.ego_controller.errors import ConfigError
from ecas.tools.sweep import load_sweep, run_sweep

ROOT = Path(__file__).resolve().parents[2]
BASE = ROOT / "sumo_nets" / "scenarios" / "paper_r750_stopped.toml"
KPIS = (
    "collision",
    "min_gap_m",
    "max_abs_ey_m",
    "max_abs_epsi_rad",
    "max_abs_beta_rad",
    "iaca_delta_rad",
    "iaca_ax_mps2",
    "iaca_mz_nm",
    "qp_failures",
    "sim_time_s",
)


def _sweep(tmp_path: Path, body: str) -> Path:
    p = tmp_path / "sweep.toml"
    p.write_text(f'base = "{BASE}"\n' + body)
    return p


def _rows(out: Path) -> dict[str, dict]:
    with (out / "results.csv").open(newline="") as f:
        return {r["case"]: r for r in csv.DictReader(f)}


def test_expansion_is_the_cartesian_product_plus_explicit_cases(tmp_path):
    """3 x 2 axes give 6 cases in product order, explicit [[case]] tables are appended, and case ids
    are stable (index + hash of the overrides) so that a rerun finds them again."""
    p = _sweep(
        tmp_path,
        '[axes]\n"ego.speed_kmh" = [60.0, 70.0, 80.0]\n"road.friction" = [1.0, 0.4]\n'
        '[[case]]\n"ego.speed_kmh" = 90.0\n',
    )
    sw = load_sweep(p)
    assert len(sw.cases) == 7
    assert sw.cases[0].overrides == {"ego.speed_kmh": 60.0, "road.friction": 1.0}
    assert sw.cases[1].overrides == {"ego.speed_kmh": 60.0, "road.friction": 0.4}
    assert sw.cases[6].overrides == {"ego.speed_kmh": 90.0}
    assert [c.id for c in load_sweep(p).cases] == [c.id for c in sw.cases]


@pytest.mark.parametrize(
    "body, expected",
    [
        ('[axes]\n"ego.sped_kmh" = [60.0]\n', 'unknown key (did you mean "speed_kmh"?)'),
        ('[axes]\n"road.friction" = [2.0]\n', "road.friction: 2.0"),
        ('[axes]\n"ego.speed_kmh" = 60.0\n', "expected a non-empty list"),
        ("axis = 1\n", 'axis: unknown key (did you mean "axes"?)'),
    ],
)
def test_malformed_sweep_is_a_config_error_before_any_run(tmp_path, body, expected):
    """A typo or a bad value in a sweep file fails at load, naming the file and the key."""
    with pytest.raises(ConfigError, match=r".*") as exc:
        load_sweep(_sweep(tmp_path, body))
    assert str(tmp_path / "sweep.toml") in str(exc.value) and expected in str(exc.value)


def test_malformed_sweep_exit_code_2(tmp_path):
    """Through the CLI: exit 2 and one `error:` line."""
    p = _sweep(tmp_path, '[axes]\n"ego.sped_kmh" = [60.0]\n')
    r = subprocess.run(
        [sys.executable, "-m", "ecas.tools.cli", "sweep", str(p), "--out", str(tmp_path / "o")],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert r.returncode == 2 and r.stderr.startswith("error: ") and "Traceback" not in r.stderr


def test_failing_case_is_recorded_the_sweep_goes_on_and_resume_skips_finished(tmp_path):
    """One case departs beyond the lane's end (an error found only when SUMO loads the route): it is
    recorded with status error and its message, the other cases run; a rerun into the same DIR runs
    only the failed case again."""
    p = _sweep(tmp_path, '[axes]\n"run.duration" = [2.0]\n"ego.depart_pos" = [60.0, 5000.0, 80.0]\n')
    out = tmp_path / "out"
    stats = run_sweep(load_sweep(p), out, workers=2, progress=False)
    assert stats == {**stats, "cases": 3, "ran": 3, "ok": 2, "failed": 1}
    rows = _rows(out)
    bad = [r for r in rows.values() if r["ego.depart_pos"] == "5000.0"][0]
    assert bad["status"] == "error" and "ego.depart_pos" in bad["error"]
    good = [r for r in rows.values() if r["status"] == "ok"]
    assert len(good) == 2 and all(r["collision"] == "False" and r["planner_ms.median"] for r in good)
    assert all((out / "cases" / r["case"] / "summary.json").exists() for r in good)
    again = run_sweep(load_sweep(p), out, workers=2, progress=False)
    assert again["skipped"] == 2 and again["ran"] == 1


def test_timeout_is_recorded(tmp_path):
    """A case longer than timeout_s is killed and recorded as a timeout; the sweep returns."""
    p = _sweep(tmp_path, 'timeout_s = 0.5\n[axes]\n"run.duration" = [20.0]\n')
    stats = run_sweep(load_sweep(p), tmp_path / "out", workers=1, progress=False)
    assert stats["failed"] == 1
    row = next(iter(_rows(tmp_path / "out").values()))
    assert row["status"] == "error" and "timeout" in row["error"]


@pytest.mark.slow
def test_pool_and_dask_local_cluster_give_identical_kpis(tmp_path):
    """The same two cases on the local pool and on a Dask LocalCluster (one thread per worker):
    every KPI identical to the last digit (the runs are deterministic; timings excluded)."""
    pytest.importorskip("distributed", reason="Dask is an optional extra: pip install '.[cluster]'")
    p = _sweep(tmp_path, '[axes]\n"run.duration" = [4.0]\n"ego.speed_kmh" = [70.0, 80.0]\n')
    run_sweep(load_sweep(p), tmp_path / "pool", workers=2, progress=False)
    run_sweep(load_sweep(p), tmp_path / "dask", workers=2, dask="local", progress=False)
    a, b = _rows(tmp_path / "pool"), _rows(tmp_path / "dask")
    assert a.keys() == b.keys() and len(a) == 2
    for cid in a:
        assert a[cid]["status"] == b[cid]["status"] == "ok"
        for k in KPIS:
            assert a[cid][k] == b[cid][k], (cid, k)


@pytest.mark.slow
def test_results_record_a_loss_of_control(tmp_path):
    """A study keeps the loss-of-control event: a sweep on the ice-patch scenario (torque vectoring off, the
    ego slides off the arc) has the MRM's cause and the first detection's kind, time, place and speed as
    columns of results.csv, equal to the case's own summary.json (exact: csv writes a float's repr, which
    reads back to the same number)."""
    base = ROOT / "sumo_nets" / "scenarios" / "loss_of_control" / "ice_patch.toml"
    p = tmp_path / "sweep.toml"
    p.write_text(f'base = "{base}"\n[axes]\n"controller.torque_vectoring" = [false]\n')
    run_sweep(load_sweep(p), tmp_path / "out", workers=1, progress=False)
    (cid, row), *_ = _rows(tmp_path / "out").items()
    s = json.loads((tmp_path / "out" / "cases" / cid / "summary.json").read_text())
    assert row["status"] == "ok" and row["mrm"] == "True" and row["mrm_cause"] == s["mrm_cause"] != ""
    loc = s["loss_of_control"]
    assert loc is not None and row["loss_of_control.kind"] == loc["kind"]
    for key in ("t_s", "x_m", "y_m", "s_m", "speed_kmh"):
        assert float(row[f"loss_of_control.{key}"]) == loc[key], key
    assert row["loss_of_control.lane"] == loc["lane"] != ""
