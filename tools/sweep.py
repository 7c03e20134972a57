"""`ecas sweep SWEEP --out DIR [--workers N] [--dask ADDRESS | --dask local]`: parameter studies.

A sweep file (TOML) names a base scenario and axes by dotted scenario key:

    base = "../scenarios/paper_r750_stopped.toml"   # relative to the sweep file
    timeout_s = 300                                  # optional, per case
    [axes]
    "ego.speed_kmh" = [60.0, 70.0, 80.0]
    "controller.planner" = ["nominal"]
    "road.friction" = [1.0, 0.4]
    [[case]]                                         # optional: explicit cases, added after the product
    "ego.speed_kmh" = 90.0

The cartesian product of the axes runs (plus any explicit cases), each case in its own process
(libsumo allows one simulation per process): on the local pool a forked child per case, on Dask
a subprocess per case inside the worker, both with the per-case timeout. DIR/results.csv has one
row per case: the case id, a column per axis key, every summary.json KPI (nested objects
flattened with dots, e.g. planner_ms.median), status and error; DIR/cases/<id>/ holds each case's
own run. A failing case is recorded and the sweep goes on; rerunning into the same DIR skips the
cases that finished.

Signals: every worker runs in its own process group and dies with its parent (Linux: a parent-death
signal, SIGKILL, set by prctl; elsewhere a watchdog thread on the parent's pid), so a sweep whose
parent is killed, even with SIGKILL, leaves no worker running. SIGTERM or SIGINT to the parent is
forwarded to every worker's process group (SIGTERM, then SIGKILL after WORKER_GRACE_S); the parent then
exits with 143 / 130, results.csv holding the cases that finished (a rerun resumes with the rest).
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import itertools
import json
import math
import multiprocessing as mp
import os
import signal
import subprocess
import sys
import threading
import time
import tomllib
import traceback
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ecas.ego_controller.errors import ConfigError, EcasError
from ecas.ego_controller.params import nearest
from ecas.tools.outdir import check_out_dir
from ecas.tools.progress import Progress

SWEEP_KEYS = ("base", "axes", "case", "timeout_s", "plots", "can")
RESULT_FILE = "results.csv"
WORKER_GRACE_S = 2.0  # s, after SIGTERM a worker's process group gets SIGKILL when still alive
WATCHDOG_PERIOD_S = 0.5  # s, the watchdog's look at the parent's pid (where prctl is not available)
PR_SET_PDEATHSIG = 1  # linux/prctl.h

_workers: set[int] = set()  # pids (= process-group ids) of the running workers
_workers_lock = threading.Lock()
_stopping = threading.Event()  # set by terminate_workers: no new worker starts


# ------------------------------------------------------------------------------ workers and signals
def _die_with_parent(parent_pid: int) -> None:
    """In a worker: its own process group (a signal to the sweep's terminal group does not reach it
    twice; the parent ends the group), default signal handlers (a forked child inherits the parent's),
    and death when the parent dies: PR_SET_PDEATHSIG on Linux, else a watchdog thread."""
    try:
        os.setpgid(0, 0)
    except OSError:
        pass
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, signal.SIG_DFL)
    armed = False
    if sys.platform.startswith("linux"):
        try:
            import ctypes

            libc = ctypes.CDLL(None, use_errno=True)
            armed = libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0) == 0
        except (OSError, AttributeError):
            armed = False
    if os.getppid() != parent_pid:  # the parent died before the signal was armed
        os._exit(1)
    if not armed:

        def watch() -> None:
            while os.getppid() == parent_pid:
                time.sleep(WATCHDOG_PERIOD_S)
            os._exit(1)

        threading.Thread(target=watch, daemon=True, name="ecas-parent-watchdog").start()


def _register(pid: int, alive: bool) -> None:
    with _workers_lock:
        (_workers.add if alive else _workers.discard)(pid)


def terminate_workers(grace_s: float = WORKER_GRACE_S) -> int:
    """SIGTERM to every running worker's process group, SIGKILL to those still there after grace_s;
    returns how many groups were signalled."""
    _stopping.set()
    with _workers_lock:
        groups = list(_workers)
    for pg in groups:
        try:
            os.killpg(pg, signal.SIGTERM)
        except OSError:
            pass
    t_end = time.monotonic() + grace_s
    left = groups
    while left and time.monotonic() < t_end:
        time.sleep(0.05)
        left = [pg for pg in left if _group_alive(pg)]
    for pg in left:
        try:
            os.killpg(pg, signal.SIGKILL)
        except OSError:
            pass
    return len(groups)


def _group_alive(pg: int) -> bool:
    try:
        os.killpg(pg, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


class _ForwardSignals:
    """While entered (main thread only): SIGTERM / SIGINT end the workers' process groups and raise
    bridge.interrupt.Interrupted in the parent."""

    def __enter__(self) -> _ForwardSignals:
        self._prev: dict[int, Any] = {}
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGTERM, signal.SIGINT):
                self._prev[sig] = signal.signal(sig, self._handler)
        return self

    def _handler(self, signum: int, frame: Any) -> None:
        from ecas.bridge.interrupt import Interrupted

        for sig in self._prev:  # once: a second signal during the grace period is ignored
            signal.signal(sig, signal.SIG_IGN)
        terminate_workers()
        raise Interrupted(signum)

    def __exit__(self, *exc: object) -> None:
        for sig, h in self._prev.items():
            signal.signal(sig, h)


@dataclass(frozen=True)
class Case:
    id: str
    overrides: dict[str, Any]


@dataclass(frozen=True)
class Sweep:
    path: Path
    base: Path
    axes: dict[str, list]
    cases: tuple[Case, ...]
    timeout_s: float = 600.0
    plots: bool = False


def _case_id(index: int, overrides: dict) -> str:
    digest = hashlib.sha1(json.dumps(overrides, sort_keys=True).encode()).hexdigest()[:8]
    return f"{index:05d}-{digest}"


def load_sweep(path: str | Path) -> Sweep:
    """Read a sweep file; every axis key and value is checked against the base scenario here, so a
    typo fails before the first case runs (exit code 2)."""
    from ecas.tools.scenario import load_scenario

    path = Path(path)
    src = str(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise ConfigError(f"{src}: file not found") from None
    except OSError as exc:
        raise ConfigError(f"{src}: cannot read the file ({exc.strerror})") from None
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{src}: TOML syntax error: {exc}") from None
    for key in data:
        if key not in SWEEP_KEYS:
            raise ConfigError(f"{src}: {key}: unknown key{nearest(key, SWEEP_KEYS)}; allowed: {', '.join(SWEEP_KEYS)}")
    if "base" not in data or not isinstance(data["base"], str):
        raise ConfigError(f"{src}: base: missing (the base scenario file, relative to the sweep file)")
    base = (path.resolve().parent / data["base"]).resolve()
    axes = data.get("axes", {})
    if not isinstance(axes, dict):
        raise ConfigError(f"{src}: axes: expected a table of dotted scenario keys -> lists of values")
    for key, values in axes.items():
        if not isinstance(values, list) or not values:
            raise ConfigError(f"{src}: axes.{key}: expected a non-empty list of values, got {values!r}")
    explicit = data.get("case", [])
    if not isinstance(explicit, list) or not all(isinstance(c, dict) for c in explicit):
        raise ConfigError(f"{src}: case: expected [[case]] tables of dotted keys")
    timeout = data.get("timeout_s", 600.0)
    if isinstance(timeout, bool) or not isinstance(timeout, (int, float)) or not timeout > 0:
        raise ConfigError(f"{src}: timeout_s: expected a positive number of seconds, got {timeout!r}")
    plots = data.get("plots", False)
    if not isinstance(plots, bool):
        raise ConfigError(f"{src}: plots: expected true or false, got {plots!r}")
    overrides_list: list[dict] = []
    keys = list(axes)
    for combo in itertools.product(*(axes[k] for k in keys)):
        overrides_list.append(dict(zip(keys, combo, strict=True)))
    overrides_list.extend(dict(c) for c in explicit)
    if not overrides_list:
        raise ConfigError(f"{src}: axes: no cases (give axes or [[case]] tables)")
    # validate every distinct value once against the base scenario (a typo fails before any run)
    try:
        load_scenario(base)
    except ConfigError as exc:
        raise ConfigError(f"{src}: base: {exc}") from None
    seen: set[tuple] = set()
    for ov in overrides_list:
        for key, value in ov.items():
            if (key, json.dumps(value)) in seen:
                continue
            seen.add((key, json.dumps(value)))
            if "." not in key:
                raise ConfigError(f"{src}: axes.{key}: expected a dotted scenario key such as ego.speed_kmh")
            try:
                load_scenario(base, {key: value})
            except ConfigError as exc:
                msg = str(exc).split(": ", 1)[-1]
                raise ConfigError(f"{src}: axes.{key}: {value!r}: {msg}") from None
    cases = tuple(Case(_case_id(i, ov), ov) for i, ov in enumerate(overrides_list))
    return Sweep(path.resolve(), base, dict(axes), cases, float(timeout), plots)


# ------------------------------------------------------------------------------ one case
def run_case(base: str, overrides: dict, out_dir: str, plots: bool = False) -> dict:
    """Run one case in this process; returns {"status": "ok"|"error", "error": str, "summary": {...}}.
    Every exception becomes a string here (libsumo's TraCIException does not pickle)."""
    from ecas.tools.run import run_scenario
    from ecas.tools.scenario import load_scenario

    try:
        sc = load_scenario(base, overrides)
        summary = run_scenario(sc, Path(out_dir), plots=plots, progress=False, quiet=True)
        return {"status": "ok", "error": "", "summary": summary}
    except EcasError as exc:
        return {"status": "error", "error": f"{type(exc).__name__}: {exc}", "summary": {}}
    except Exception as exc:  # an internal error: recorded with its traceback, the sweep goes on
        tb = traceback.format_exc(limit=3).strip().splitlines()[-1]
        return {"status": "error", "error": f"internal {type(exc).__name__}: {exc} ({tb})", "summary": {}}


def _forked_target(conn, fn, args, parent_pid: int) -> None:
    _die_with_parent(parent_pid)
    conn.send(json.loads(json.dumps(fn(*args), default=str)))
    conn.close()


def call_forked(
    fn: Callable, args: tuple, timeout_s: float, daemon: bool = True, join_s: float = 5.0
) -> tuple[Any | None, str]:
    """fn(*args) in a forked child process (its own libsumo), killed after timeout_s. Returns (its
    JSON-able result, "") or (None, why: "timeout after ..." / "worker died (exit code ...)")."""
    if _stopping.is_set():
        return None, "interrupted before it started"
    ctx = mp.get_context("fork")
    parent, child = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_forked_target, args=(child, fn, args, os.getpid()), daemon=daemon)
    with _workers_lock:  # (registered before terminate_workers can look: no worker escapes it)
        proc.start()
        _workers.add(proc.pid)
    child.close()
    res = None
    timed_out = not parent.poll(timeout_s)
    if not timed_out:
        try:
            res = parent.recv()
        except EOFError:  # the child died without answering
            res = None
    proc.join(0.0 if timed_out else join_s)
    if proc.is_alive():
        proc.kill()
        proc.join()
    _register(proc.pid, False)
    parent.close()
    if res is not None:
        return res, ""
    return None, f"timeout after {timeout_s:g} s" if timed_out else f"worker died (exit code {proc.exitcode})"


def run_case_forked(base: str, overrides: dict, out_dir: str, plots: bool, timeout_s: float) -> dict:
    """run_case in a forked child process, killed after timeout_s."""
    res, why = call_forked(run_case, (base, overrides, out_dir, plots), timeout_s)
    return res if res is not None else {"status": "error", "error": why, "summary": {}}


def run_case_subprocess(base: str, overrides: dict, out_dir: str, plots: bool, timeout_s: float) -> dict:
    """run_case in a fresh Python subprocess (for Dask workers, which may not fork children)."""
    payload = json.dumps({"base": base, "overrides": overrides, "out_dir": out_dir, "plots": plots})
    parent_pid = os.getpid()
    proc = subprocess.Popen(
        [sys.executable, "-m", "ecas.tools.sweep", "--worker"],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=lambda: _die_with_parent(parent_pid),
    )
    _register(proc.pid, True)
    try:
        out, err = proc.communicate(payload, timeout=timeout_s)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        return {"status": "error", "error": f"timeout after {timeout_s:g} s", "summary": {}}
    finally:
        _register(proc.pid, False)
    r = subprocess.CompletedProcess(proc.args, proc.returncode, out, err)
    lines = [ln for ln in r.stdout.splitlines() if ln.startswith("{")]
    if r.returncode != 0 or not lines:
        tail = (r.stderr.strip().splitlines() or ["no output"])[-1]
        return {"status": "error", "error": f"worker died (exit code {r.returncode}): {tail}", "summary": {}}
    return json.loads(lines[-1])


# ------------------------------------------------------------------------------ results
def flatten(d: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(flatten(v, key + "."))
        else:
            out[key] = v
    return out


SKIP_COLUMNS = ("min_gap_by_obstacle.", "planner_status.", "timing_s.")


def _row(case: Case, res: dict, axes: list[str]) -> dict:
    row = {"case": case.id}
    for k in axes:
        v = case.overrides.get(k, "")
        row[k] = json.dumps(v) if isinstance(v, (list, dict)) else v
    flat = flatten(res.get("summary", {}))
    for k, v in flat.items():
        if k.startswith(SKIP_COLUMNS) or k == "scenario":
            continue
        if isinstance(v, list):  # short numeric lists (e.g. the manoeuvre window) as JSON; logs stay in the run dir
            if len(v) > 4 or not all(isinstance(x, (int, float)) or x is None for x in v):
                continue
            v = json.dumps(v)
        row[k] = "" if v is None or (isinstance(v, float) and not math.isfinite(v)) else v
    row["status"] = res["status"]
    row["error"] = res.get("error", "")
    return row


def _read_results(path: Path) -> dict[str, dict]:
    if not path.exists():
        return {}
    with path.open(newline="") as f:
        return {r["case"]: r for r in csv.DictReader(f)}


def _write_results(path: Path, rows: dict[str, dict], order: list[str]) -> None:
    cols: list[str] = []
    for r in rows.values():
        for k in r:
            if k not in cols:
                cols.append(k)
    # status and error last, for reading
    cols = [c for c in cols if c not in ("status", "error")] + ["status", "error"]
    tmp = path.with_suffix(".csv.tmp")
    with tmp.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        for cid in order:
            if cid in rows:
                w.writerow(rows[cid])
    os.replace(tmp, path)


# ------------------------------------------------------------------------------ executors
def _local_executor(workers: int):
    from concurrent.futures import ThreadPoolExecutor

    pool = ThreadPoolExecutor(max_workers=workers)  # threads only wait on the forked children

    def submit(case: Case, sweep: Sweep, out: Path):
        return pool.submit(
            run_case_forked, str(sweep.base), case.overrides, str(out / "cases" / case.id), sweep.plots, sweep.timeout_s
        )

    return submit, lambda wait=True: pool.shutdown(wait=wait, cancel_futures=True)


def _dask_executor(address: str, workers: int):
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise ConfigError("--dask: Dask is not installed; install it with: pip install '.[cluster]'") from None
    cluster = None
    if address == "local":
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    else:
        try:
            client = Client(address, timeout=10)
        except OSError as exc:
            raise ConfigError(f"--dask: cannot reach the scheduler at {address!r} ({exc})") from None

    def submit(case: Case, sweep: Sweep, out: Path):
        return client.submit(
            run_case_subprocess,
            str(sweep.base),
            case.overrides,
            str(out / "cases" / case.id),
            sweep.plots,
            sweep.timeout_s,
            key=f"ecas-{case.id}-{time.time_ns()}",
            pure=False,
        )

    def close(wait=True):
        client.close()
        if cluster is not None:
            cluster.close()

    return submit, close


def run_sweep(
    sweep: Sweep,
    out: Path,
    workers: int | None = None,
    dask: str | None = None,
    progress: bool | None = None,
    on_result: Callable[[Case, dict], None] | None = None,
) -> dict:
    """Run every case not finished yet; returns {"cases", "ran", "skipped", "ok", "failed", "wall_s"}."""
    from concurrent.futures import as_completed

    _stopping.clear()
    out.mkdir(parents=True, exist_ok=True)
    res_path = out / RESULT_FILE
    rows = _read_results(res_path)
    order = [c.id for c in sweep.cases]
    todo = [c for c in sweep.cases if rows.get(c.id, {}).get("status") != "ok"]
    axes = sorted({k for c in sweep.cases for k in c.overrides})
    workers = max(1, workers or os.cpu_count() or 1)
    t0 = time.perf_counter()
    bar = Progress(len(todo), f"sweep {sweep.path.stem}", unit="cases", enabled=progress)
    done = ok = 0
    if todo:
        submit, close = _dask_executor(dask, workers) if dask else _local_executor(workers)
        try:
            futures = {submit(c, sweep, out): c for c in todo}
            if dask:
                from distributed import as_completed as dask_completed

                iterator = dask_completed(list(futures))
            else:
                iterator = as_completed(futures)
            for fut in iterator:
                case = futures[fut]
                try:
                    res = fut.result()
                except Exception as exc:  # the executor itself failed for this case
                    res = {"status": "error", "error": f"executor: {type(exc).__name__}: {exc}", "summary": {}}
                rows[case.id] = _row(case, res, axes)
                _write_results(res_path, rows, order)  # after every case: nothing is lost on a crash
                done += 1
                ok += res["status"] == "ok"
                bar(done)
                if on_result is not None:
                    on_result(case, res)
        finally:
            close(wait=True)
    bar.close()
    _write_results(res_path, rows, order)
    return {
        "cases": len(sweep.cases),
        "ran": len(todo),
        "skipped": len(sweep.cases) - len(todo),
        "ok": ok,
        "failed": len(todo) - ok,
        "wall_s": time.perf_counter() - t0,
    }


def _worker_main() -> int:
    job = json.loads(sys.stdin.read())
    res = run_case(job["base"], job["overrides"], job["out_dir"], job.get("plots", False))
    print(json.dumps(res, default=str))
    return 0


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["--worker"]:
        return _worker_main()
    ap = argparse.ArgumentParser(
        prog="ecas sweep", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("sweep", type=Path, help="sweep TOML")
    ap.add_argument("--out", type=Path, required=True, help="output directory (results.csv, cases/)")
    ap.add_argument("--workers", type=int, default=None, help="parallel cases (default: the number of cores)")
    ap.add_argument(
        "--dask",
        metavar="ADDRESS",
        default=None,
        help="run on a Dask scheduler at ADDRESS (tcp://host:8786), or 'local' for a LocalCluster",
    )
    args = ap.parse_args(argv)
    check_out_dir(args.out)
    if args.workers is not None and args.workers < 1:
        raise ConfigError(f"--workers: {args.workers} must be >= 1")
    sweep = load_sweep(args.sweep)
    from ecas.bridge.interrupt import Interrupted

    try:
        with _ForwardSignals():
            stats = run_sweep(sweep, args.out, args.workers, args.dask)
    except Interrupted as exc:
        terminate_workers()  # any worker a pool thread started while the sweep stopped
        done = sum(r.get("status") == "ok" for r in _read_results(args.out / RESULT_FILE).values())
        print(
            f"ecas sweep: {exc}; the workers were ended; {args.out / RESULT_FILE} holds {done} finished "
            f"case(s) of {len(sweep.cases)}: rerun the same command to resume",
            file=sys.stderr,
        )
        return exc.exit_code
    print(
        f"ecas sweep: {stats['cases']} cases ({stats['skipped']} already done), ran {stats['ran']}: "
        f"{stats['ok']} ok, {stats['failed']} failed, in {stats['wall_s']:.1f} s -> {args.out / RESULT_FILE}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
