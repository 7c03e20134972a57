"""The `ecas` command. Each subcommand lives in its own module under tools/ and exposes
main(argv) -> exit code; this module only dispatches and turns errors into exit codes:
bad input (EcasError) -> `error: ...` on stderr and exit 2; anything else -> exit 1. The
traceback is shown only with --debug."""

from __future__ import annotations

import os

# One BLAS thread per process, set before numpy loads OpenBLAS (the user's setting wins): ECAS's matrices
# are tiny (<= 8 x 8 expm, 14-step QPs), and OpenBLAS's spinning worker threads oversubscribe the cores
# when cases or sweep runs go in parallel.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import importlib  # noqa: E402
import sys  # noqa: E402
import traceback  # noqa: E402

from ecas.ego_controller.errors import ConfigError, EcasError  # noqa: E402

SUBCOMMANDS = {
    "run": ("ecas.tools.run", "run a scenario in SUMO (default: the paper's case)"),
    "demo": ("ecas.tools.demo", "closed loop without SUMO on an analytic R = 750 m road"),
    "sweep": ("ecas.tools.sweep", "parameter sweeps on a local process pool or a Dask cluster"),
    "paper": ("ecas.tools.paper", "the paper's two experiments: tables, claims, figures"),
    "manoeuvre": ("ecas.tools.manoeuvres.cli", "standard manoeuvres: `ecas manoeuvre fmvss126`"),
    "net": ("ecas.tools.net", "road networks: `ecas net build SPEC -o DIR`"),
    "bench": ("ecas.tools.bench.cli", "benchmarks: `ecas bench planner | run`"),
    "sets": ("ecas.tools.sets", "tube MPC sets (X, U, W, Z, tightened): `ecas sets --out DIR`"),
    "can": ("ecas.tools.can_cmd", "CAN logs: `ecas can decode LOG`, `ecas can replay LOG --can BUS`"),
    "check": ("ecas.tools.check", "the hardening campaign: `ecas check --out DIR` -> DIR/reliability.md"),
    "ecu": ("ecas.tools.ecu", "the target-ECU emulator + plant as its own process: `ecas ecu --can BUS`"),
}

USAGE = (
    "usage: ecas [--debug] <command> [args] | ecas --version\n\ncommands:\n"
    + "\n".join(f"  {name:<8} {doc}" for name, (_, doc) in SUBCOMMANDS.items())
    + "\n\n`ecas <command> --help` for a command's options."
)


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    debug = "--debug" in argv
    argv = [a for a in argv if a != "--debug"]
    if not argv or argv[0] in ("-h", "--help"):
        print(USAGE)
        return 0 if argv else 2
    if argv[0] == "--version":  # the installed distribution's version (pyproject.toml [project] version)
        from importlib.metadata import version

        print(f"ecas {version('ecas')}")
        return 0
    name, rest = argv[0], argv[1:]
    if name not in SUBCOMMANDS:
        from ecas.ego_controller.params import nearest

        print(f"error: unknown command {name!r}{nearest(name, SUBCOMMANDS)}\n\n{USAGE}", file=sys.stderr)
        return 2
    try:
        module = importlib.import_module(SUBCOMMANDS[name][0])
        return int(module.main(rest) or 0)
    except (EcasError, ConfigError) as exc:
        if debug:
            traceback.print_exc()
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return 130
    except SystemExit as exc:  # argparse
        return int(exc.code or 0) if isinstance(exc.code, int) else 2
    except Exception as exc:  # an internal error: say so, keep the traceback for --debug
        if debug:
            traceback.print_exc()
        print(f"internal error: {type(exc).__name__}: {exc} (run with --debug for the traceback)", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
