"""Lazy start-up: which modules a command loads, checked in a fresh subprocess (module presence in
sys.modules, not a timing). `ecas run --help` loads neither the stack nor numpy, scipy, SUMO or python-can;
a whole `ecas run --can none` loads SUMO and the solvers but neither python-can, cantools nor
ecas.bridge.can; a run with a bus does load them (so the check can fail); the package's re-exported names
still resolve."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

WATCHED = (
    "numpy",
    "scipy",
    "scipy.linalg",
    "libsumo",
    "can",
    "cantools",
    "matplotlib",
    "ecas.bridge.can",
    "ecas.bridge.loop",
    "ecas.ego_controller.mpc.registry",
)

# runs the `ecas` command in-process and prints which WATCHED modules it loaded, as JSON on the last line
_PROBE = """
import contextlib, io, json, sys
from ecas.tools.cli import main
with contextlib.redirect_stdout(io.StringIO()):
    rc = main(sys.argv[2:])
print(json.dumps({"rc": rc, "loaded": {m: m in sys.modules for m in json.loads(sys.argv[1])}}))
"""


def _loaded(*argv: str) -> tuple[int, dict[str, bool]]:
    p = subprocess.run(
        [sys.executable, "-c", _PROBE, json.dumps(WATCHED), *argv], capture_output=True, text=True, timeout=300
    )
    assert p.returncode == 0, p.stderr[-2000:]
    res = json.loads(p.stdout.strip().splitlines()[-1])
    return res["rc"], res["loaded"]


def test_run_help_loads_no_stack_no_sumo_no_can():
    """`ecas run --help` (argument parsing only) imports none of the heavy modules."""
    rc, loaded = _loaded("run", "--help")
    assert rc == 0
    assert not any(loaded.values()), {m for m, v in loaded.items() if v}


def test_run_with_can_none_imports_neither_python_can_nor_cantools(tmp_path):
    """A real `ecas run --can none` (SUMO, planner, plant, 0.3 s simulated): SUMO and the stack are loaded,
    python-can, cantools and ecas.bridge.can are not (nor matplotlib with --no-plots)."""
    out = tmp_path / "run"
    rc, loaded = _loaded("run", "--can", "none", "--duration", "0.3", "--no-plots", "--out", str(out))
    assert rc == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["sim_time_s"] == pytest.approx(0.3, abs=0.011)  # whole 10 ms steps
    assert loaded["libsumo"] and loaded["ecas.bridge.loop"] and loaded["ecas.ego_controller.mpc.registry"]
    assert not loaded["can"] and not loaded["cantools"] and not loaded["ecas.bridge.can"]
    assert not loaded["matplotlib"]


@pytest.mark.slow
def test_run_with_a_bus_does_import_python_can(tmp_path):
    """The contrast: the same probe sees python-can and cantools loaded when a bus is used."""
    rc, loaded = _loaded("run", "--can", "inproc", "--duration", "0.3", "--no-plots", "--out", str(tmp_path / "r"))
    assert rc == 0
    assert loaded["can"] and loaded["cantools"] and loaded["ecas.bridge.can"]


def test_the_package_names_resolve_lazily():
    """Every name in ecas.ego_controller.__all__ resolves (to the object of its home module), and
    importing a light submodule in a fresh process loads neither scipy nor the planners."""
    import ecas.ego_controller as ec
    from ecas.ego_controller import errors, reference, types
    from ecas.ego_controller.mpc import registry

    assert sorted(ec.__all__) == sorted(ec._WHERE)
    for name in ec.__all__:
        assert getattr(ec, name) is not None
    assert ec.make_planner is registry.make_planner and ec.Reference is reference.Reference
    assert ec.ConfigError is errors.ConfigError and ec.EgoState is types.EgoState
    with pytest.raises(AttributeError):
        _ = ec.no_such_name
    code = (
        "import sys, ecas.ego_controller.params, ecas.ego_controller.errors; "
        "print(any(m in sys.modules for m in ('scipy', 'ecas.ego_controller.mpc.registry')))"
    )
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0 and p.stdout.strip() == "False", p.stderr


def test_run_scenario_still_runs_from_its_module(tmp_path):
    """run_scenario imports the stack when it runs (not at module import): called directly it still works."""
    from ecas.tools.run import run_scenario
    from ecas.tools.scenario import DEFAULT_SCENARIO, load_scenario

    sc = load_scenario(DEFAULT_SCENARIO, {"run.duration": 0.2})
    s = run_scenario(sc, tmp_path / "o", plots=False, quiet=True)
    assert s["sim_time_s"] == pytest.approx(0.2, abs=0.011)
    assert Path(tmp_path / "o" / "summary.json").exists()
