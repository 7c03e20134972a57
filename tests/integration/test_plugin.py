"""Plugin mode: ECAS inside a user's own SUMO simulation (a .sumocfg with two route files and an
additional file), the ego taken over by id, with libsumo and with the TraCI client."""

from __future__ import annotations

import multiprocessing as mp
import os
import shutil
from pathlib import Path

import pytest

from ecas.bridge import EgoPlugin
from ecas.ego_controller.errors import ConfigError
from ecas.tools.output import write_run

DATA = Path(__file__).resolve().parents[1] / "data" / "plugin"
ROOT = Path(__file__).resolve().parents[2]
KPIS = (
    "collision",
    "min_gap_m",
    "max_abs_ey_m",
    "max_abs_epsi_rad",
    "max_abs_beta_rad",
    "iaca_delta_rad",
    "iaca_ax_mps2",
    "iaca_mz_nm",
    "sumo_collisions",
    "road_departure",
)


def _in_child(fn, *args, **kw):
    """Run fn in a forked child and return its result. libsumo 1.28 crashes (segfault, or "This is not a
    string vector-option") at the first step of a second simulation in the same process after a
    vehicle of the route files was moved with moveToXY (measured; vehicles added with vehicle.add, as
    `ecas run` does, are not affected), so each libsumo study of these tests gets its own process, as
    a user's study has."""
    ctx = mp.get_context("fork")
    parent, child = ctx.Pipe(duplex=False)

    def target():
        try:
            child.send(("ok", fn(*args, **kw)))
        except BaseException as exc:  # noqa: BLE001 - re-raised in the parent
            child.send(("error", exc))

    proc = ctx.Process(target=target)
    proc.start()
    kind, value = parent.recv()
    proc.join()
    if kind == "error":
        raise value
    return value


def _run(api, cfg: Path, ego_ids=("veh12",), step_s: float = 0.1, until_s: float = 20.0, start=None, **kw):
    if api.__name__ == "libsumo" and not kw.pop("_child", False):
        return _in_child(_run, api, cfg, ego_ids, step_s, until_s, start, _child=True, **kw)
    start(["-c", str(cfg), "--step-length", repr(step_s)])
    plugins = [EgoPlugin(api, ego_id=e, **kw) for e in ego_ids]
    try:
        while api.simulation.getMinExpectedNumber() > 0 and api.simulation.getTime() < until_s - 1e-9:
            api.simulationStep()
            for p in plugins:
                p.step()
        return [p.finish() for p in plugins]  # PluginResult records: nothing is written
    finally:
        api.close()


def _libsumo():
    import libsumo

    return libsumo, lambda args: libsumo.start(["sumo", *args])


def _traci():
    import sumo
    import traci

    binary = os.path.join(sumo.SUMO_HOME, "bin", "sumo")
    return traci, lambda args: traci.start([binary, *args])


@pytest.fixture(scope="module")
def libsumo_run():
    api, start = _libsumo()
    return _run(api, DATA / "study.sumocfg", start=start)[0].summary


def test_takeover_by_id_avoids_the_users_stopped_car(libsumo_run):
    """veh12 of the user's routes is taken over when it departs (t = 1 s) and evades the user's parked
    car in its lane: no footprint overlap, no SUMO collision, no road departure."""
    s = libsumo_run
    assert s["ego_id"] == "veh12" and s["takeover_time_s"] == pytest.approx(1.1)
    assert not s["collision"] and s["min_gap_m"] > 0.3 and s["sumo_collisions"] == 0 and not s["road_departure"]
    assert s["completed"] and s["max_abs_ey_m"] > 2.0  # it did change lanes


@pytest.mark.slow
def test_traci_gives_the_same_kpis_as_libsumo(libsumo_run):
    """The same study through the TraCI client: every KPI equal to libsumo's within 1e-9 (the same
    simulation, the same ego stack; only the API transport differs)."""
    api, start = _traci()
    s = _run(api, DATA / "study.sumocfg", start=start)[0].summary
    for k in KPIS:
        a, b = libsumo_run[k], s[k]
        assert a == pytest.approx(b, abs=1e-9), k


@pytest.mark.parametrize("step_s", [0.05, 0.2])
def test_any_step_length_gives_the_same_manoeuvre(libsumo_run, step_s):
    """The user's loop at 0.05 s and 0.2 s steps: the plugin sub-steps its own 10 Hz / 100 Hz loops, so
    the manoeuvre matches the 0.1 s run: min gap and max |e_y| within 1 cm, IACA_delta within 1 %
    (the take-over instant differs by up to one SUMO step, which shifts SUMO's traffic slightly)."""
    api, start = _libsumo()
    s = _run(api, DATA / "study.sumocfg", step_s=step_s, start=start)[0].summary
    assert not s["collision"] and s["sumo_collisions"] == 0
    assert s["min_gap_m"] == pytest.approx(libsumo_run["min_gap_m"], abs=0.01)
    assert s["max_abs_ey_m"] == pytest.approx(libsumo_run["max_abs_ey_m"], abs=0.01)
    assert s["iaca_delta_rad"] == pytest.approx(libsumo_run["iaca_delta_rad"], rel=0.01)
    assert s["sumo_step_length_s"] == pytest.approx(step_s)


def test_step_length_not_dividing_10ms_is_carried_over():
    """A 0.125 s step (not a multiple of 10 ms): the ego's clock trails SUMO's by less than 10 ms at
    every call, and the run still avoids the parked car."""
    lags, s = _in_child(_lags_run)
    assert lags and all(-1e-9 <= lag < 0.01 for lag in lags)
    assert not s["collision"]


def _lags_run():
    api, start = _libsumo()
    start(["-c", str(DATA / "study.sumocfg"), "--step-length", "0.125"])
    p = EgoPlugin(api, ego_id="veh12")
    lags = []
    try:
        while api.simulation.getTime() < 15.0:
            api.simulationStep()
            p.step()
            if p.engine is not None:
                lags.append(api.simulation.getTime() - p.engine.time_s)
        s = p.finish().summary
    finally:
        api.close()
    return lags, s


def test_two_egos_each_with_its_own_stack(tmp_path):
    """Two vehicles of the user's routes taken over by two plugins: each has its own summary, each sees
    the other as a road user, and they do not collide with each other or with the parked car."""
    d = tmp_path / "study"
    shutil.copytree(DATA, d)
    veh = (
        (d / "vehicles.rou.xml")
        .read_text()
        .replace(
            "</routes>",
            """    <vehicle id="veh13" type="car" depart="1.0"
        departLane="1" departPos="20" departSpeed="20"><route edges="e0 e1 e2 e3 e4 e5 e6 e7"/></vehicle>
</routes>""",
        )
    )
    (d / "vehicles.rou.xml").write_text(veh)
    cfg = (d / "study.sumocfg").read_text().replace("../../../sumo_nets", str(ROOT / "sumo_nets"))
    (d / "study.sumocfg").write_text(cfg)
    api, start = _libsumo()
    a, b = (r.summary for r in _run(api, d / "study.sumocfg", ego_ids=("veh12", "veh13"), start=start))
    assert a["ego_id"] == "veh12" and b["ego_id"] == "veh13"
    for s, other in ((a, "veh13"), (b, "veh12")):
        assert not s["collision"] and s["sumo_collisions"] == 0
        assert other in s["min_gap_by_obstacle"] and s["min_gap_by_obstacle"][other] > 0.3


def test_vehicle_that_never_departs_is_a_clear_error():
    """An id not in the user's routes: the run is not silently empty, finish() raises ConfigError."""
    _in_child(_never_departs)


def _never_departs():
    api, start = _libsumo()
    start(["-c", str(DATA / "study.sumocfg")])
    try:
        p = EgoPlugin(api, ego_id="nobody")
        for _ in range(20):
            api.simulationStep()
            p.step()
        with pytest.raises(ConfigError, match="never departed"):
            p.finish()
    finally:
        api.close()


def test_outputs_written_by_the_user_with_the_tools_writer(tmp_path, monkeypatch):
    """finish() writes nothing; its result holds what ecas.tools.output.write_run needs to write the same
    files as `ecas run`: summary.json, trace.csv, plots/."""
    api, start = _libsumo()
    monkeypatch.chdir(tmp_path)  # a stray file from the plugin would land here
    (result,) = _run(api, DATA / "study.sumocfg", until_s=8.0, start=start)
    assert list(tmp_path.iterdir()) == []
    assert result.summary["ego_id"] == "veh12" and result.title == "veh12: nominal/osqp"
    assert result.loop.trace.shape[0] > 1 and "lead" in result.loop.obstacle_paths
    write_run(tmp_path / "o", result.loop, result.reference, result.title, plots=True)
    assert (tmp_path / "o" / "summary.json").exists() and (tmp_path / "o" / "trace.csv").exists()
    assert (tmp_path / "o" / "plots" / "trajectory.png").stat().st_size > 10_000


def test_bad_names_and_friction_fail_at_construction():
    """A bad planner or solver name and a friction out of params.FRICTION are refused before the plugin
    touches SUMO (no simulation is needed to see them)."""
    with pytest.raises(ConfigError, match=r"planner: unknown planner 'fancy'; allowed: nominal, offset_free, robust"):
        EgoPlugin(None, "veh12", planner="fancy")
    with pytest.raises(ConfigError, match=r"solver: unknown solver 'gurobi'; allowed: osqp, piqp"):
        EgoPlugin(None, "veh12", solver="gurobi")
    with pytest.raises(ConfigError, match=r"road.friction: 2 is outside \(0.0, 1.5\]"):
        EgoPlugin(None, "veh12", friction=2.0)
    with pytest.raises(ConfigError, match=r"road.friction: 0 is outside \(0.0, 1.5\]"):
        EgoPlugin(None, "veh12", friction=0.0)
