"""The probe hooks (bridge/probes.py): each is called where its docstring says, with what the loop
really uses; without probes nothing changes (the default of every constructor)."""

from __future__ import annotations

import math

from ecas.bridge.can.channel import CommandSender, make_channel
from ecas.bridge.can.codec import default_codec
from ecas.bridge.can.ecu import EcuParams, TargetEcu
from ecas.bridge.loop import CoSim
from ecas.bridge.probes import Probes
from ecas.bridge.stack import StackConfig, build_stack
from ecas.bridge.world import AnalyticWorld
from ecas.ego_controller.params import KMH, PlantParams
from ecas.tools.demo import demo_reference


def test_the_ecu_reports_every_frame_with_its_verdict_and_every_output():
    seen, outs = [], []
    ecu = TargetEcu(
        EcuParams.from_plant(PlantParams()),
        probes=Probes(on_ecu_receive=lambda *a: seen.append(a), on_ecu_output=outs.append),
    )
    sender = CommandSender(default_codec(), limits=EcuParams.from_plant(PlantParams()))
    frames = sender.command_frames(0.01, (100.0, 100.0, 0.0, 0.0))
    for fid, data in frames:
        ecu.receive(fid, data)
    bad = bytearray(frames[0][1])
    bad[3] ^= 0x10  # one bit flipped: a CRC error
    ecu.receive(frames[0][0], bad)
    ecu.receive(0x7FF, bytearray(8))  # not an ECAS frame
    out = ecu.cycle()
    assert [(fid, st.accepted, leaked) for fid, _, st, leaked in seen[:2]] == [(f, True, False) for f, _ in frames]
    assert seen[2][0] == frames[0][0] and not seen[2][2].accepted and seen[2][3] is False  # rejected, not leaked
    assert seen[3][2] is None and seen[3][3] is False
    assert outs == [out]


def test_a_run_calls_every_hook_and_the_plant_gets_the_ecu_output():
    """build_stack's wrap_planner, the channel's frames before fault injection, the ECU's verdicts and
    outputs, the plant's inputs: one short closed loop on the analytic road with the virtual bus."""
    rec: dict[str, list] = {"wrapped": [], "frames": [], "rx": [], "ecu": [], "plant": []}

    def wrap(planner):
        rec["wrapped"].append(planner)
        return planner

    probes = Probes(
        wrap_planner=wrap,
        on_plant_input=lambda steer, tq: rec["plant"].append((steer, tuple(tq))),
        on_can_frames=lambda cycle, frames: rec["frames"].append((cycle, len(frames))),
        on_ecu_receive=lambda *a: rec["rx"].append(a),
        on_ecu_output=lambda out: rec["ecu"].append((out.steer_rad, tuple(out.torques_nm))),
    )
    ref = demo_reference()
    d = ref.sample(100.0)
    cfg = StackConfig()
    pl, tv, plant = build_stack(cfg, float(d["x"]), float(d["y"]), float(d["psi"]), 80.0 * KMH, probes=probes)
    assert rec["wrapped"] == [pl]
    ch = make_channel("virtual", cfg.plant, probes=probes)
    try:
        sim = CoSim(AnalyticWorld(ref, []), ref, pl, tv, plant, cfg.vehicle, cfg.plant, channel=ch, probes=probes)
        res = sim.run(0.5)
    finally:
        ch.close()
    assert [c for c, _ in rec["frames"]] == list(range(50))
    assert [n for _, n in rec["frames"][:2]] == [3, 2]  # the planner status every 10 cycles
    assert len(rec["rx"]) == sum(n for _, n in rec["frames"]) and all(st.accepted for _, _, st, _ in rec["rx"])
    assert rec["plant"] == rec["ecu"] and len(rec["plant"]) == 50
    assert res.summary["can"]["frames_sent"] == len(rec["rx"])
    assert all(math.isfinite(s) for s, _ in rec["plant"])
