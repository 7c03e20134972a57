"""`ecas check`'s command line: select the cases of the campaign, run each in its own forked process
(two at a time by default), print one line per case, write the report."""

from __future__ import annotations

import argparse
import fnmatch
import math
import os
import re
import shutil
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from ecas.ego_controller.errors import ConfigError
from ecas.tools.outdir import check_out_dir

from . import __doc__ as CAMPAIGN_DOC
from .child import in_child
from .registry import Case, Result, campaign
from .report import CampaignOptions, write_check_json, write_report


def run_case(case: Case, out: Path) -> Result:
    """One case, its runs under out/cases/<name>/."""
    t0 = time.perf_counter()
    d = out / "cases" / case.name
    if d.exists():
        shutil.rmtree(d)
    d.mkdir(parents=True)
    if case.in_parent:
        res = case.fn(d, timeout_s=case.timeout_s, **case.kwargs)
    else:
        res = in_child(case.fn, d, dict(case.kwargs), case.timeout_s, case.daemon)
    return Result(
        case.name,
        case.group,
        case.what,
        res.get("injected"),
        res.get("detected"),
        res.get("holds"),
        res.get("outcome", ""),
        res.get("details", {}),
        time.perf_counter() - t0,
    )


def select(cases: list[Case], only: str | None, skip: str | None) -> list[Case]:
    """The cases --only and --skip leave (comma-separated names or globs); a pattern that matches no case
    is a ConfigError."""
    names = ", ".join(c.name for c in cases)
    out = cases
    for flag, text, keep in (("--only", only, True), ("--skip", skip, False)):
        if not text:
            continue
        pats = [p.strip() for p in text.split(",") if p.strip()]
        for p in pats:
            if not any(fnmatch.fnmatch(c.name, p) for c in cases):
                raise ConfigError(f"{flag}: {p!r} matches no case; cases: {names}")
        out = [c for c in out if any(fnmatch.fnmatch(c.name, p) for p in pats) == keep]
    if not out:
        raise ConfigError(f"--only/--skip: no case left; cases: {names}")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="ecas check", description=CAMPAIGN_DOC, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--out", type=Path, required=True, help="output directory (DIR/reliability.md)")
    ap.add_argument("--quick", action="store_true", help="the CI form: shorter runs, 500 limit sequences, no Dask")
    ap.add_argument(
        "--soak-minutes",
        type=float,
        default=float(os.environ.get("ECAS_SOAK_MINUTES", 2.0)),
        metavar="M",
        help="simulated minutes of the soak (default 2, or $ECAS_SOAK_MINUTES; the full length: 30)",
    )
    ap.add_argument(
        "--only", default=None, metavar="PATTERNS", help="comma-separated case names or globs (e.g. 'can.*,soak')"
    )
    ap.add_argument("--skip", default=None, metavar="PATTERNS", help="comma-separated case names or globs to leave out")
    ap.add_argument("--workers", type=int, default=2, help="cases run in parallel (default 2)")
    args = ap.parse_args(argv)
    check_out_dir(args.out)
    if not args.soak_minutes > 0 or not math.isfinite(args.soak_minutes):
        raise ConfigError(f"--soak-minutes: expected a positive number, got {args.soak_minutes}")
    if args.workers < 1:
        raise ConfigError(f"--workers: expected >= 1, got {args.workers}")
    opts = CampaignOptions(args.quick, args.soak_minutes, args.only, args.skip)
    cases = select(campaign(opts.quick, opts.soak_minutes), opts.only, opts.skip)
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    results: dict[str, Result] = {}
    with ThreadPoolExecutor(max_workers=args.workers) as pool:  # the threads only wait for forked children
        futs = {pool.submit(run_case, c, out): c for c in cases}
        for fut in futs:
            r = fut.result()
            results[r.name] = r
            mark = {True: "ok  ", False: "FAIL", None: "skip"}[r.holds]
            line = re.sub(r"\s+", " ", r.outcome)[:110]
            print(f"  {mark} {r.name:<38} {r.wall_s:5.1f} s  {line}", flush=True)
    ordered = [results[c.name] for c in cases]
    code = 0 if all(r.holds is not False for r in ordered) else 1
    wall = time.perf_counter() - t0
    write_check_json(out, ordered)
    p = write_report(out, ordered, wall, opts, code)
    n_fail = sum(r.holds is False for r in ordered)
    print(f"ecas check: {len(ordered)} cases, {n_fail} do not hold, {wall:.0f} s -> {p} (exit {code})")
    return code
