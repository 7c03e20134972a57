"""`ecas bench can`: the CAN layer's cost per 10 ms cycle on each in-process bus (ECAS's `inproc` and
python-can's `virtual`, interleaved round by round, with their ratio), and the default scenario's real-time
factor with `--can inproc`, `--can virtual` and `--can none` (tools/bench/cli.py dispatches here).

One cycle = what bridge/can/channel.CanChannel does every 10 ms: the steering and wheel-torque commands
encoded (strict DBC ranges, as cantools strict=True) and E2E protected, sent, received by the ECU side,
CRC- and counter-checked, decoded, the ECU's cycle; then the wheel-speed and vehicle-dynamics feedback
encoded, sent, received and decoded by the controller side; every 10th cycle also the planner status and
the ECU diagnostics. The inputs are realistic (a plant at 80 km/h, a steering sine, four different torques).
"""

from __future__ import annotations

import math
import statistics
import tempfile
import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from ecas.tools.bench.samples import ms_stats

TARGET_CYCLE_MS = 0.2
TARGET_RTF_VIRTUAL = 30.0
TARGET_RTF_NONE = 50.0
BUSES = ("inproc", "virtual")  # the in-process buses compared per cycle
RUN_MODES = ("inproc", "virtual", "none")  # the scenario runs, interleaved


def _stages(n: int, kind: str) -> dict:
    """Median cost of each stage of one cycle on bus `kind`, timed separately (ms)."""
    from ecas.bridge.can import messages as M
    from ecas.bridge.can.bus import BusSpec, Frame
    from ecas.bridge.can.channel import CommandSender, FeedbackSender
    from ecas.bridge.can.codec import default_codec
    from ecas.bridge.can.ecu import EcuParams, TargetEcu
    from ecas.bridge.can.fused_codec import TupleDecoder
    from ecas.ego_controller.plant import Plant

    codec = default_codec()
    meas = Plant(vx=22.2).measure()
    sender = CommandSender(codec)
    fb = FeedbackSender(codec)
    ecu = TargetEcu(EcuParams(), codec)
    decoders = {
        d.frame_id: d
        for d in (
            TupleDecoder(codec[M.WHEEL_SPEEDS], M.WHEEL_SPEED_SIGNALS),
            TupleDecoder(codec[M.VEHICLE_DYNAMICS], M.VEHICLE_DYNAMICS_SIGNALS),
        )
    }
    spec = BusSpec.parse(kind)
    a, b = spec.open(), spec.open()
    pc = time.perf_counter
    make = Frame.make
    out: dict[str, list[float]] = {
        "encode_commands": [],
        "bus_commands": [],
        "ecu_check_decode_cycle": [],
        "feedback_encode": [],
        "bus_feedback": [],
        "feedback_decode": [],
    }
    try:
        for k in range(n):
            t0 = pc()
            frames = sender.command_frames(0.02 * math.sin(k / 40.0), (120.0, 135.0, -40.0, 60.0))
            t1 = pc()
            for fid, data in frames:
                a.send(make(k * 0.01, fid, data), timeout=0.05)
            rx = []
            while (m := b.recv(0.0)) is not None:
                rx.append(m)
            t2 = pc()
            for m in rx:
                ecu.receive(m.arbitration_id, m.data)
            eo = ecu.cycle()
            t3 = pc()
            ff = fb.frames(meas, eo)
            t4 = pc()
            for fid, data in ff:
                b.send(make(k * 0.01, fid, data), timeout=0.05)
            rx = []
            while (m := a.recv(0.0)) is not None:
                rx.append(m)
            t5 = pc()
            for m in rx:
                d = decoders.get(m.arbitration_id)
                if d is not None:
                    d.decode(m.data)
                else:
                    codec.by_id[m.arbitration_id].decode(m.data)
            t6 = pc()
            for key, dt in zip(out, (t1 - t0, t2 - t1, t3 - t2, t4 - t3, t5 - t4, t6 - t5), strict=True):
                out[key].append(dt)
    finally:
        a.shutdown()
        b.shutdown()
    return {k: float(np.median(v)) * 1e3 for k, v in out.items()}


def bench_cycle(cycles: int = 3000, rounds: int = 3, buses: tuple[str, ...] = BUSES) -> dict:
    """Per-cycle cost of CanChannel (tick + feedback) on each bus, `rounds` x `cycles` cycles, the buses
    alternating round by round (a loaded machine's drift hits both alike); the ratio of the medians."""
    import gc

    from ecas.bridge.can.bus import BusSpec
    from ecas.bridge.can.channel import CanChannel
    from ecas.ego_controller.plant import Plant

    meas = Plant(vx=22.2).measure()
    plan = SimpleNamespace(status="solved", fallback=None, info={"engaged": True}, iterations=30)
    samples: dict[str, list[float]] = {k: [] for k in buses}
    round_medians: dict[str, list[float]] = {k: [] for k in buses}
    frames = 0.0
    for _ in range(rounds):
        for kind in buses:
            ch = CanChannel(BusSpec.parse(kind))
            gc.collect()
            try:
                for k in range(cycles):
                    ch.tick(k * 0.01, k % 10, 0.02 * math.sin(k / 40.0), (120.0, 135.0, -40.0, 60.0), plan, 0.0012)
                    ch.feedback((k + 1) * 0.01, meas)
                s = ch.summary()
            finally:
                ch.close()
            if s["crc_errors"] or s["counter_errors"] or s["timeouts"] or s["frames_received"] != s["frames_sent"]:
                raise RuntimeError(f"bench can: the channel misbehaved on {kind}: {s}")  # pragma: no cover
            samples[kind].extend(ch.cost_s)
            round_medians[kind].append(float(np.median(ch.cost_s)) * 1e3)
            frames = (s["frames_sent"] + s["feedback_sent"]) / cycles
    per_bus = {
        kind: {
            "cycle": ms_stats(samples[kind]),
            "round_medians_ms": round_medians[kind],
            "stages_median_ms": _stages(min(cycles, 2000), kind),
        }
        for kind in buses
    }
    out = {"cycles": cycles, "rounds": rounds, "frames_per_cycle": frames, "buses": per_bus}
    if "inproc" in per_bus and "virtual" in per_bus:
        out["virtual_over_inproc"] = per_bus["virtual"]["cycle"]["median_ms"] / per_bus["inproc"]["cycle"]["median_ms"]
    return out


def bench_rtf(repeat: int = 1, scenario: Path | None = None) -> dict:
    """run_scenario on the default scenario with each of RUN_MODES, interleaved."""
    from ecas.tools.run import run_scenario
    from ecas.tools.scenario import DEFAULT_SCENARIO, load_scenario

    sc = load_scenario(scenario or DEFAULT_SCENARIO)
    res: dict[str, list[dict]] = {m: [] for m in RUN_MODES}
    for _ in range(repeat):
        for mode in RUN_MODES:
            with tempfile.TemporaryDirectory(prefix="ecas_bench_can_") as tmp:
                s = run_scenario(sc, Path(tmp) / "out", plots=False, quiet=True, can=mode)
            res[mode].append(
                {
                    "realtime_factor": s["realtime_factor"],
                    "wall_time_s": s["wall_time_s"],
                    "can_s": s["timing_s"].get("can_s", 0.0),
                    "collision": s["collision"],
                    "min_gap_m": s["min_gap_m"],
                    "max_abs_ey_m": s["max_abs_ey_m"],
                    "iaca_delta_rad": s["iaca_delta_rad"],
                    "iaca_mz_nm": s["iaca_mz_nm"],
                    "cost_ms_median": (s.get("can") or {}).get("cost_ms_per_cycle", {}).get("median"),
                }
            )
    med = {m: statistics.median(r["realtime_factor"] for r in v) for m, v in res.items()}
    return {
        "scenario": str(sc.path),
        "repeat": repeat,
        "runs": res,
        "median_realtime_factor": med,
        "targets": {"inproc": TARGET_RTF_VIRTUAL, "virtual": TARGET_RTF_VIRTUAL, "none": TARGET_RTF_NONE},
    }


def bench_can(cycles: int = 3000, rounds: int = 3, repeat: int = 1, with_runs: bool = True) -> dict:
    """The per-cycle cost (bench_cycle), the load average, and (with_runs) the scenario runs (bench_rtf)."""
    out = {"cycle": bench_cycle(cycles, rounds), "target_cycle_ms": TARGET_CYCLE_MS}
    try:
        import os

        out["load_average"] = os.getloadavg()
    except OSError:  # pragma: no cover
        out["load_average"] = None
    if with_runs:
        out["runs"] = bench_rtf(repeat)
    return out


def format_can(res: dict) -> str:
    """The text report of bench_can's result."""
    c = res["cycle"]
    L = [
        f"ecas bench can: CAN layer per 10 ms cycle on the in-process buses, interleaved "
        f"({c['rounds']} x {c['cycles']} cycles each, {c['frames_per_cycle']:.1f} frames per cycle)",
    ]
    labels = {
        "encode_commands": "encode commands (strict DBC ranges, E2E)",
        "bus_commands": "commands: Frame.make, send, receive",
        "ecu_check_decode_cycle": "ECU: CRC + counter check, decode, limits, cycle",
        "feedback_encode": "feedback encode (saturating)",
        "bus_feedback": "feedback: Frame.make, send, receive",
        "feedback_decode": "feedback decode",
    }
    for kind, b in c["buses"].items():
        st = b["cycle"]
        L += [
            "",
            f"  --can {kind}: cycle (CanChannel.tick + feedback)   median {st['median_ms']:.3f} ms   "
            f"p99 {st['p99_ms']:.3f} ms   max {st['max_ms']:.3f} ms   "
            f"rounds {', '.join(f'{m:.3f}' for m in b['round_medians_ms'])} ms",
            "    stages (medians, timed separately):",
        ]
        for k, v in b["stages_median_ms"].items():
            L.append(f"      {labels.get(k, k):<56} {v:.4f} ms")
    L.append("")
    if "virtual_over_inproc" in c:
        L.append(f"  virtual / inproc (cycle medians, side by side): {c['virtual_over_inproc']:.2f}x")
    la = res.get("load_average")
    best = min(b["cycle"]["median_ms"] for b in c["buses"].values())
    L.append(
        f"  target: median <= {res['target_cycle_ms']} ms   {'PASS' if best <= res['target_cycle_ms'] else 'FAIL'}"
        + (f"   (load average {la[0]:.2f} on {__import__('os').cpu_count()} CPUs)" if la else "")
    )
    if "runs" in res:
        r = res["runs"]
        L.append("")
        L.append(f"  default scenario ({Path(r['scenario']).name}), real-time factor (median of {r['repeat']}):")
        for mode in r["runs"]:
            v = r["median_realtime_factor"][mode]
            tgt = r["targets"][mode]
            one = r["runs"][mode][0]
            extra = f", CAN {one['can_s']:.2f} s of {one['wall_time_s']:.2f} s" if mode != "none" else ""
            L.append(
                f"    --can {mode:<8} {v:6.1f}x   target >= {tgt:.0f}   {'PASS' if v >= tgt else 'FAIL'}"
                f"   (wall {one['wall_time_s']:.2f} s{extra})"
            )
        kp = "  /  ".join(
            f"{m}: min gap {x[0]['min_gap_m']:.3f} m, max |e_y| {x[0]['max_abs_ey_m']:.3f} m, "
            f"IACA_delta {x[0]['iaca_delta_rad']:.5f} rad"
            for m, x in r["runs"].items()
        )
        L.append(f"    KPIs {kp}")
    return "\n".join(L)
