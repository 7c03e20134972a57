"""`ecas ecu --can BUS`: the target-ECU emulator and the plant as their own process.

The controller side runs elsewhere (`ecas run --can BUS --ecu remote`, another process or machine).
The bus must reach across processes: socketcan:vcan0 (Linux; docs/can.md: creating vcan0) or
udp_multicast[:GROUP][,port=N] (python-can's UDP multicast bus; needs msgpack).

  --clock sync (default): lock-step with `ecas run --ecu remote` (SIM_SYNC frames); serves
      --sessions runs (0: until interrupted), then prints one JSON summary line per session.
  --clock wall: the ECU's own 10 ms task on the wall clock for --duration seconds (a real
      controller, or `ecas can replay LOG --only commands`, in front of it).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ecas.bridge.can.bus import IN_PROCESS, BusSpec
from ecas.bridge.can.canlog import open_log
from ecas.bridge.can.vehicle import VehicleNode
from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.params import FRICTION, KMH


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="ecas ecu", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument(
        "--can",
        default="socketcan:vcan0",
        metavar="BUS",
        help="socketcan:IFACE (default socketcan:vcan0) | udp_multicast[:GROUP][,port=N]",
    )
    ap.add_argument("--clock", choices=("sync", "wall"), default="sync")
    ap.add_argument("--sessions", type=int, default=1, help="sync: sessions to serve (0: until interrupted)")
    ap.add_argument(
        "--idle-timeout",
        type=float,
        default=None,
        metavar="S",
        help="sync: exit with an error after S seconds without a frame",
    )
    ap.add_argument(
        "--duration", type=float, default=None, metavar="S", help="wall: seconds to run (default: until interrupted)"
    )
    ap.add_argument(
        "--start-on-frame", action="store_true", help="wall: start the 10 ms task with the first command frame"
    )
    ap.add_argument("--speed-kmh", type=float, default=0.0, help="wall: initial speed of the plant")
    ap.add_argument("--friction", type=float, default=1.0, help="wall: road friction coefficient")
    ap.add_argument("--can-log", type=Path, default=None, metavar="FILE", help="log this side's bus (.asc/.blf/.log)")
    ap.add_argument("--summary", type=Path, default=None, metavar="FILE", help="also write the summaries as JSON")
    args = ap.parse_args(argv)
    spec = BusSpec.parse(args.can)
    if spec.kind == "none" or spec.kind in IN_PROCESS:
        raise ConfigError(
            f"--can {args.can}: the ECU process needs a bus that reaches other processes "
            f"(socketcan:vcan0 or udp_multicast)"
        )
    if args.sessions < 0:
        raise ConfigError(f"--sessions: {args.sessions} must be >= 0")
    FRICTION.check("--friction", args.friction)
    spec.check_available()
    log = open_log(args.can_log)
    try:
        node = VehicleNode(spec, log=log)
    except BaseException:
        if log is not None:
            log.close()
        raise
    try:
        print(f"ecas ecu: listening on {spec} (clock {args.clock})", flush=True)
        if args.clock == "sync":
            summaries = node.serve(args.sessions or None, args.idle_timeout)
        else:
            summaries = [
                node.run_wall_clock(
                    args.duration, vx=args.speed_kmh * KMH, mu=args.friction, start_on_frame=args.start_on_frame
                )
            ]
    finally:
        node.close()
    for s in summaries:
        print(json.dumps(s), flush=True)
    if args.summary:
        args.summary.parent.mkdir(parents=True, exist_ok=True)
        args.summary.write_text(json.dumps(summaries, indent=2) + "\n")
    print(f"ecas ecu: {len(summaries)} session(s) served", file=sys.stderr)
    return 0
