"""What SUMO tells about a vehicle that is moved with vehicle.moveToXY(keepRoute=3) every step.

ECAS drives its ego that way (speed mode 0, lane change mode 0, its pose pushed before each step). This
probe does the same with libsumo on the road test networks and prints, per step of interest, what
getRoadID / getLaneID / getLanePosition, getNextTLS, getBestLanes, getJunctionFoes and getLeader say
for the moved vehicle, beside a twin that SUMO drives itself (same approach distance and speed), so that
the road model knows which answers it can rely on.

Cases (each in its own process: libsumo runs one simulation per process):
  signal   signal_junction: the moved vehicle approaches the red from the west on w_in_0 at 50 km/h
           and drifts into lane 1 after 10 s; its route turns left (only lane 1 links to n_out); it
           waits at the line, goes at the green (36 s) while an oncoming car arrives; the twin
           approaches on e_in.
  priority priority_junction: the moved vehicle crosses from the minor road at constant speed without
           yielding; major-road vehicles approach; who brakes, what getJunctionFoes reports.
  offlink  motorway_ramps: the moved vehicle stays in the acceleration lane m1_0 (it has no
           connection) and is pushed on past its end onto m2's position.

Usage: python tests/field/probe_moved_vehicle.py [signal|priority|offlink]  (no argument: all,
each in a subprocess)
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import libsumo as ts

ROADS = Path(__file__).resolve().parents[2] / "sumo_nets" / "roads"
DT = 0.1


def start(net: str, routes: str | None = None) -> None:
    cmd = ["sumo", "-n", str(ROADS / net), "--step-length", str(DT), "--no-step-log", "true", "--seed", "42"]
    cmd += ["--collision.check-junctions", "true", "--time-to-teleport", "-1", "--no-warnings", "true"]
    if routes:
        cmd += ["-r", str(ROADS / routes)]
    ts.start(cmd)


def add_moved(vid: str, edges: list[str], lane: int, pos: float, speed: float) -> None:
    ts.route.add(f"r_{vid}", edges)
    ts.vehicle.add(vid, f"r_{vid}", departLane=str(lane), departPos=str(pos), departSpeed=str(speed))
    ts.vehicle.setSpeedMode(vid, 0)
    ts.vehicle.setLaneChangeMode(vid, 0)


def push(vid: str, lane_id: str, s: float, lateral: float, speed: float) -> tuple[float, float]:
    """moveToXY the vehicle's front bumper to s along lane_id, `lateral` metres to the left."""
    x, y = ts.simulation.convert2D(lane_id.rsplit("_", 1)[0], s, int(lane_id.rsplit("_", 1)[1]))
    ang = ts.lane.getAngle(lane_id, s) if hasattr(ts.lane, "getAngle") else 90.0
    psi = math.radians(90.0 - ang)
    x -= lateral * math.sin(psi)
    y += lateral * math.cos(psi)
    ts.vehicle.moveToXY(vid, "", -1, x, y, ang, 3)
    ts.vehicle.setSpeed(vid, speed)
    return x, y


def state(vid: str) -> str:
    if vid not in ts.vehicle.getIDList():
        return f"{vid}: not in the network"
    tls = [(t[0], t[1], round(t[2], 1), t[3]) for t in ts.vehicle.getNextTLS(vid)]
    best = [(b[0], round(b[1], 0), b[3], b[5][:3]) for b in ts.vehicle.getBestLanes(vid)]
    foes = [(f[0], round(f[1], 1), round(f[2], 1), f[7], f[8]) for f in ts.vehicle.getJunctionFoes(vid, 80.0)]
    return (
        f"{vid}: lane {ts.vehicle.getLaneID(vid)} pos {ts.vehicle.getLanePosition(vid):.1f} "
        f"lat {ts.vehicle.getLateralLanePosition(vid):+.2f} v {ts.vehicle.getSpeed(vid):.1f} "
        f"routeIdx {ts.vehicle.getRouteIndex(vid)} nextTLS {tls} bestLanes(lane, len, offset, seq) {best} "
        f"foes(id, egoDist, foeDist, egoResp, foeResp) {foes} leader {ts.vehicle.getLeader(vid, 100.0)}"
    )


def case_signal() -> None:
    start("signal_junction/signal_junction.net.xml")
    add_moved("ego", ["w_in", "n_out"], 0, 40.0, 13.89)
    ts.route.add("r_twin", ["e_in", "s_out"])
    ts.vehicle.add("twin", "r_twin", departLane="0", departPos="40", departSpeed="13.89")
    ts.simulationStep()
    s, lateral, lane = 40.0, 0.0, "w_in_0"
    pushing = True
    for k in range(1, 600):
        t = ts.simulation.getTime()
        if t == 24.0:  # an oncoming car that reaches the junction early in the east-west green (36 s)
            ts.route.add("r_onc", ["e_in", "w_out"])
            ts.vehicle.add("oncoming", "r_onc", departLane="0", departPos="40", departSpeed="13.89")
        if pushing:
            if t >= 10.0:
                lateral = min(3.25, lateral + 0.1)  # a slow lane change to the left, 3.25 m over 3.25 s
            # stops ~9 m before the lane end (lane length 289.5 m) until the green, then drives on
            v = 13.89 if (s < 280.0 or t >= 36.0) else 0.0
            s += v * DT
            if s >= 289.0:
                pushing = False  # from here SUMO moves it (speed mode 0, its speed held by setSpeed)
            else:
                push("ego", lane, s, lateral, v)
        ts.simulationStep()
        if k % 25 == 0 or k in (1, 2) or 355 <= k <= 372:
            print(f"t={ts.simulation.getTime():5.1f} {state('ego')}")
            print(f"        {state('twin')}")
            if "oncoming" in ts.vehicle.getIDList():
                print(f"        {state('oncoming')}")
        if ts.simulation.getTime() > 45.0:
            break
    ts.close()


def case_priority() -> None:
    start("priority_junction/priority_junction.net.xml")
    add_moved("ego", ["s_in", "n_out"], 0, 150.0, 13.89)
    # one major-road vehicle timed to reach the crossing point together with the ego (~7.2 s)
    ts.route.add("r_major", ["w_in", "e_out"])
    ts.vehicle.add("major", "r_major", departLane="0", departPos="258.8", departSpeed="19.44")
    ts.vehicle.setSpeedFactor("major", 1.0)
    ts.simulationStep()
    s = 150.0  # the ego's front along s_in (242.5 m), then its internal lane :C_7_0, then n_out_0
    internal = ts.lane.getLength(":C_7_0")
    for k in range(1, 200):
        cur = ts.vehicle.getLaneID("ego") if "ego" in ts.vehicle.getIDList() else ""
        s += 13.89 * DT
        if s < 242.4:
            push("ego", "s_in_0", s, 0.0, 13.89)
        elif s < 242.5 + internal:
            push("ego", ":C_7_0", s - 242.5, 0.0, 13.89)
        else:
            push("ego", "n_out_0", min(s - 242.5 - internal, 240.0), 0.0, 13.89)
        ts.simulationStep()
        if k % 5 == 0 or 62 <= k <= 76:
            print(f"t={ts.simulation.getTime():5.1f} pushed s={s:6.1f} (was on {cur}) {state('ego')}")
            if "major" in ts.vehicle.getIDList():
                print(f"        {state('major')}")
        cols = ts.simulation.getCollisions()
        if cols:
            print("        collisions:", [(c.collider, c.victim, c.type, c.lane) for c in cols])
        if ts.simulation.getTime() > 10.0:
            break
    ts.close()


def case_offlink() -> None:
    start("motorway_ramps/motorway_ramps.net.xml")
    add_moved("ego", ["m1", "m2", "m3"], 0, 100.0, 27.0)
    ts.simulationStep()
    s = 100.0
    for k in range(1, 120):
        s += 27.0 * DT
        if s < 274.0:
            push("ego", "m1_0", s, 0.0, 27.0)
        else:  # beyond the end of the acceleration lane: where its line would continue (m2 lane 0's right)
            push("ego", "m2_0", max(s - 274.5 - 5.5, 0.1), -3.5, 27.0)
        ts.simulationStep()
        if k % 10 == 0 or 60 <= k <= 70:
            print(f"t={ts.simulation.getTime():5.1f} s={s:6.1f} {state('ego')}")
    ts.close()


CASES = {"signal": case_signal, "priority": case_priority, "offlink": case_offlink}


def main(argv: list[str]) -> int:
    if argv:
        CASES[argv[0]]()
        return 0
    for name in CASES:
        print(f"=== {name}", flush=True)
        subprocess.run([sys.executable, __file__, name], check=False)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
