"""`ecas can decode LOG` and `ecas can replay LOG --can BUS`: CAN log files (.asc, .blf, .log).

decode: every frame with its decoded signals (the shipped DBC, or --dbc FILE), and for every
  E2E-protected frame its check: the frames go, in their 10 ms cycles, through the target-ECU
  emulator's own checks (bridge/can/ecu.py: CRC, alive counter, the same MaxDeltaCounter), so the
  closing line counts what the ECU counts, in the same words (AUTOSAR E2E: repeated, wrong
  sequence, lost). A file python-can cannot read as a log, or an empty one, is an error.
replay: the log's frames sent on a bus at their recorded timing (--speed 2: twice as fast, 0: as
  fast as possible); --only commands sends only the controller's frames (to drive `ecas ecu`).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import can

from ecas.bridge.can import messages as M
from ecas.bridge.can.bus import BusSpec, Frame
from ecas.bridge.can.codec import Codec
from ecas.bridge.can.ecu import EcuParams, TargetEcu
from ecas.ego_controller.errors import ConfigError

LOG_SUFFIXES = (".asc", ".blf", ".log")
CYCLE_S = 0.01  # s, the command frames' cycle (the ECU's task period)
# lines of an ASC file that are no frame (python-can's ASCWriter writes them; other tools too)
ASC_NON_FRAME = (
    "date ",
    "base ",
    "internal events",
    "no internal events",
    "begin triggerblock",
    "end triggerblock",
    "//",
)


def _asc_foreign_lines(path: Path) -> tuple[int, str]:
    """(number of lines of an ASC file that are neither a header, a comment nor a frame-like line,
    the first of them): python-can's ASCReader skips what it cannot parse without a word."""
    n, first = 0, ""
    with path.open(errors="replace") as fh:
        for line in fh:
            t = line.strip()
            low = t.lower()
            if not t or low.startswith(ASC_NON_FRAME) or "start of measurement" in low:
                continue
            if t.split(maxsplit=1)[0].replace(".", "", 1).isdigit():  # "<timestamp> ...": a frame or event
                continue
            n += 1
            first = first or t[:60]
    return n, first


def read_log(path: Path):
    """The frames of a python-can log file (a list of can.Message, in file order). ConfigError for a file
    that is missing, empty, of an unknown format or not readable as a log of its format."""
    if not path.exists():
        raise ConfigError(f"{path}: file not found")
    if path.suffix.lower() not in LOG_SUFFIXES:
        raise ConfigError(f"{path}: unknown log format {path.suffix!r}; allowed: {', '.join(LOG_SUFFIXES)}")
    if path.is_dir():
        raise ConfigError(f"{path}: is a directory, not a CAN log")
    if path.stat().st_size == 0:
        raise ConfigError(f"{path}: empty file, not a CAN log")
    try:
        frames = [m for m in can.LogReader(str(path)) if not m.is_error_frame]
    except Exception as exc:  # the readers raise several types on a damaged file
        raise ConfigError(f"{path}: cannot read the log: {type(exc).__name__}: {exc}") from None
    if path.suffix.lower() == ".asc":
        n, first = _asc_foreign_lines(path)
        if n and not frames:
            raise ConfigError(
                f"{path}: not an ASC log: no frame, {n} line(s) python-can cannot read (first: {first!r})"
            )
    return frames


def _fmt(v) -> str:
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def _signals_text(c, data: bytes) -> str:
    try:
        sig = c.msg.decode(data, decode_choices=True, scaling=True)
    except Exception as exc:  # a frame that does not fit its DBC message
        return f"(cannot decode: {exc}) {data.hex(' ')}"
    units = {s.name: s.unit for s in c.msg.signals}
    return " ".join(
        f"{k}={_fmt(v)}" + (f" {units[k]}" if units.get(k) not in (None, "", "-") else "") for k, v in sig.items()
    )


def decode_log(
    path: Path, dbc: Path | None = None, out=None, summary_only: bool = False, ids: set[int] | None = None
) -> dict:
    """Print the decoded log; returns the counts (frames, per message, E2E results)."""
    out = out or sys.stdout
    codec = Codec(dbc)
    ecu = TargetEcu(EcuParams(), codec)  # its E2E checks and counters (module docstring)
    counts: dict[str, int] = {}
    checked = ok = unknown = 0
    frames = read_log(path)
    t_first = next((m.timestamp for m in frames if m.arbitration_id in ecu.protected_ids), 0.0)
    for m in frames:
        fid = m.arbitration_id
        c = codec.by_id.get(fid)
        if ids is not None and fid not in ids:
            continue
        direction = "Rx" if m.is_rx else "Tx"
        if c is None:
            unknown += 1
            if not summary_only:
                print(
                    f"{m.timestamp:12.6f} {direction} 0x{fid:03X} {'(not in the DBC)':<24} {bytes(m.data).hex(' ')}",
                    file=out,
                )
            continue
        counts[c.name] = counts.get(c.name, 0) + 1
        note = ""
        if fid in ecu.protected_ids:
            cycle = int(round((m.timestamp - t_first) / CYCLE_S))  # the 10 ms cycle the frame was sent in
            while ecu.cycles < cycle:
                ecu.cycle()
            st = ecu.receive(fid, m.data)
            checked += 1
            ok += st is not None and st.accepted
            note = f"  [E2E {st.value if st is not None else '?'}]"
        if not summary_only:
            print(
                f"{m.timestamp:12.6f} {direction} 0x{fid:03X} {c.name:<24} {_signals_text(c, bytes(m.data))}{note}",
                file=out,
            )
    e = ecu.counters
    e2e = {
        "checked": checked,
        "ok": ok,
        "crc_errors": e["crc_errors"],
        "wrong_data_id": e["wrong_data_id"],
        "repeated": e["counter_repeated"],
        "wrong_sequence": e["counter_wrong_sequence"] + e["counter_stale"],
        "stale": e["counter_stale"],
        "lost": e["frames_lost"],
    }
    res = {"frames": len(frames), "messages": counts, "unknown": unknown, "e2e": e2e}
    per = ", ".join(f"{k} {v}" for k, v in sorted(counts.items()))
    print(
        f"{path.name}: {len(frames)} frames ({per}{f', {unknown} not in the DBC' if unknown else ''}); "
        f"E2E: {checked} protected frames, {ok} ok; {ecu.e2e_text()}",
        file=out,
    )
    return res


def replay_log(path: Path, bus_spec: str, speed: float = 1.0, only: str = "all") -> dict:
    frames = read_log(path)
    if only != "all":
        keep = set(M.ids(M.PROTECTED)) if only == "commands" else set(M.ids(M.FEEDBACK + (M.DIAG,)))
        frames = [m for m in frames if m.arbitration_id in keep]
    spec = BusSpec.parse(bus_spec)
    if spec.kind == "none":
        raise ConfigError("--can none: a replay needs a bus")
    bus = spec.open([])
    sent = errors = 0
    t_wall0 = time.perf_counter()
    try:
        t_log0 = frames[0].timestamp if frames else 0.0
        for m in frames:
            if speed > 0:
                due = t_wall0 + (m.timestamp - t_log0) / speed
                wait = due - time.perf_counter()
                if wait > 0:
                    time.sleep(wait)
            try:
                bus.send(
                    Frame(
                        timestamp=m.timestamp,
                        arbitration_id=m.arbitration_id,
                        data=bytes(m.data),
                        is_extended_id=m.is_extended_id,
                        check=True,
                    ),
                    timeout=0.05,
                )
                sent += 1
            except can.CanError:
                errors += 1
    finally:
        bus.shutdown()
    wall = time.perf_counter() - t_wall0
    span = frames[-1].timestamp - frames[0].timestamp if frames else 0.0
    return {"frames": sent, "send_errors": errors, "wall_s": wall, "log_span_s": span, "bus": str(spec)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="ecas can", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = ap.add_subparsers(dest="what", required=True)
    d = sub.add_parser("decode", help="print the decoded signals of a log, with the E2E checks")
    d.add_argument("log", type=Path)
    d.add_argument("--dbc", type=Path, default=None, help="DBC file (default: the shipped bridge/can/ecas.dbc)")
    d.add_argument("--id", action="append", default=None, metavar="NAME|0xID", help="only this message (repeatable)")
    d.add_argument("--summary-only", action="store_true", help="only the closing summary line")
    r = sub.add_parser("replay", help="send a log's frames on a bus at their recorded timing")
    r.add_argument("log", type=Path)
    r.add_argument(
        "--can", required=True, metavar="BUS", help="socketcan:IFACE | udp_multicast[:GROUP][,port=N] | virtual:NAME"
    )
    r.add_argument("--speed", type=float, default=1.0, help="timing factor (default 1: recorded timing; 0: no pauses)")
    r.add_argument("--only", choices=("all", "commands", "feedback"), default="all")
    args = ap.parse_args(argv)
    if args.what == "decode":
        ids = None
        if args.id:
            codec = Codec(args.dbc)
            ids = set()
            for item in args.id:
                if item.lower().startswith("0x"):
                    ids.add(int(item, 16))
                else:
                    ids.add(codec[item].frame_id)
        try:
            decode_log(args.log, args.dbc, summary_only=args.summary_only, ids=ids)
        except BrokenPipeError:  # `ecas can decode LOG | head`
            sys.stderr.close()
        return 0
    if args.speed < 0:
        raise ConfigError(f"--speed: {args.speed} must be >= 0")
    res = replay_log(args.log, args.can, args.speed, args.only)
    print(
        f"ecas can replay: {res['frames']} frames on {res['bus']} in {res['wall_s']:.2f} s "
        f"(log span {res['log_span_s']:.2f} s), {res['send_errors']} send errors"
    )
    return 0
