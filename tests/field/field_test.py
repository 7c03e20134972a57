"""Field test of the road scenarios: run each with `ecas run` and judge the outcome against the network.

For every scenario of sumo_nets/roads/scenarios/ (or those named), this writes a copy of the scenario with
absolute paths and one extra SUMO option, `--fcd-output` (SUMO's own record of every vehicle's lane,
position and speed each step; it changes nothing in the run), runs `ecas run COPY --out OUT/<name>`, and
reads back:

- the run: exit code, error line, summary.json (end_reason, collision, SUMO collisions, road departure,
  max |e_y|, max |e_psi|, min gap);
- the route: the edges the ego was on in SUMO (internal lanes left out) against the scenario's route, the
  distance it drove against the route's length from its departure, lane changes (lane index changes on
  one edge), edge transitions from a lane with no connection to the next edge ("off-link");
- the signals: the moment the ego leaves an edge for a traffic-light junction, its lane and that lane's
  link to the next route edge, and the signal state of that link then, computed from the network's
  fixed-time program (sumolib; the programs are static, so the state is a function of time only);
  'r' there is a red-light violation, 'y' an entry on yellow;
- yielding: at a junction where the ego's link has no priority (state m, s, w, or g at a signal), the
  smallest time-to-arrival (distance to the stop line / speed) of the vehicles approaching on the
  junction's other incoming edges, and those already inside it (0), when the ego enters.

Usage: python tests/field/field_test.py --out DIR [--md FILE] [SCENARIO_NAME ...]
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
import tomllib
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import sumolib

ROADS = Path(__file__).resolve().parents[2] / "sumo_nets" / "roads"
SCENARIOS = ROADS / "scenarios"
YIELD_TTA_S = 2.5  # entering with a foe closer than this (s) counts as not yielding


@dataclass
class SignalPass:
    junction: str
    t_s: float
    lane: str
    state: str  # the link's signal state when the ego left the lane ('-': the lane has no such link)
    speed_kmh: float


@dataclass
class JunctionEntry:
    junction: str
    t_s: float
    link_state: str
    min_foe_tta_s: float | None
    foe: str | None


@dataclass
class FieldResult:
    name: str
    rc: int
    error: str = ""
    end_reason: str = ""
    collision: bool = False
    sumo_collisions: int = 0
    road_departure: bool = False
    max_abs_ey_m: float = math.nan
    max_abs_epsi_rad: float = math.nan
    min_gap_m: float | None = None
    sim_time_s: float = math.nan
    route_length_m: float = math.nan
    driven_m: float = math.nan
    route_finished: bool = False
    edges_driven: list[str] = field(default_factory=list)
    lane_changes: int = 0
    off_link: list[str] = field(default_factory=list)
    signals: list[SignalPass] = field(default_factory=list)
    yields: list[JunctionEntry] = field(default_factory=list)
    stopped_s: float = 0.0
    stops: list[str] = field(default_factory=list)  # "t0-t1s on <lane>" for each standstill >= 1 s
    lane_timeline: list[str] = field(default_factory=list)  # "t lane" at each lane the ego enters
    worst_ey: str = ""  # time, lane and value of the largest |e_y|
    impact: str = ""  # the first footprint overlap (ECAS's own check): time, obstacle, speed

    @property
    def red_violations(self) -> int:
        return sum(1 for p in self.signals if p.state in "rR")


def toml_value(v: object) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {v!r} as TOML")


def write_toml(data: dict, path: Path) -> None:
    """The scenario's tables (one level, arrays of tables included) as TOML."""
    lines: list[str] = []
    for key, val in data.items():
        if isinstance(val, dict):
            lines.append(f"[{key}]")
            lines += [f"{k} = {toml_value(v)}" for k, v in val.items()]
        elif isinstance(val, list) and val and isinstance(val[0], dict):
            for item in val:
                lines.append(f"[[{key}]]")
                lines += [f"{k} = {toml_value(v)}" for k, v in item.items()]
        else:
            lines.insert(0, f"{key} = {toml_value(val)}")
    path.write_text("\n".join(lines) + "\n")


def scenario_copy(src: Path, out: Path) -> tuple[dict, Path, Path]:
    """Write OUT/scenario.toml: src with absolute paths and --fcd-output. Returns (data, copy, fcd)."""
    data = tomllib.loads(src.read_text())
    sumo = data.setdefault("sumo", {})
    for key in ("net", "config"):
        if key in sumo:
            sumo[key] = str((src.parent / sumo[key]).resolve())
    if "routes" in sumo:
        routes = sumo["routes"] if isinstance(sumo["routes"], list) else [sumo["routes"]]
        sumo["routes"] = [str((src.parent / r).resolve()) for r in routes]
    fcd = out / "fcd.xml"
    sumo["options"] = [*sumo.get("options", []), "--fcd-output", str(fcd)]
    copy = out / "scenario.toml"
    write_toml(data, copy)
    return data, copy, fcd


def read_fcd(path: Path) -> list[tuple[float, dict[str, tuple[str, float, float]]]]:
    """[(t, {vehicle: (lane, pos, speed)})] from SUMO's FCD output."""
    steps = []
    for _ev, el in ET.iterparse(path, events=("end",)):
        if el.tag == "timestep":
            veh = {v.get("id"): (v.get("lane", ""), float(v.get("pos", 0)), float(v.get("speed", 0))) for v in el}
            steps.append((float(el.get("time")), veh))
            el.clear()
    return steps


def tls_state(net: sumolib.net.Net, tls_id: str, t: float) -> str:
    """The fixed-time program's state string of traffic light tls_id at time t (program 0)."""
    tls = net.getTLS(tls_id)
    prog = next(iter(tls.getPrograms().values()))
    phases = prog.getPhases()
    cycle = sum(p.duration for p in phases)
    u = (t + float(prog._offset)) % cycle  # sumolib keeps the offset as given in the file
    for p in phases:
        if u < p.duration:
            return p.state
        u -= p.duration
    return phases[-1].state


def edge_of(lane: str) -> str:
    return lane.rsplit("_", 1)[0]


def route_length(net: sumolib.net.Net, route: list[str], lane: int, depart_pos: float) -> float:
    """Length of the route from the departure position: edges and the internal lanes between them."""
    total = 0.0
    for k, eid in enumerate(route):
        e = net.getEdge(eid)
        total += e.getLength()
        if k + 1 < len(route):
            conns = e.getOutgoing().get(net.getEdge(route[k + 1]), [])
            vias = [c.getViaLaneID() for c in conns if c.getViaLaneID()]
            if vias:
                total += net.getLane(vias[0]).getLength()
    return total - depart_pos


def analyse(res: FieldResult, data: dict, fcd: Path, out: Path) -> None:
    net = sumolib.net.readNet(data["sumo"]["net"], withInternal=True, withPrograms=True)
    ego = data["ego"]
    route = list(ego["route"])
    res.route_length_m = route_length(net, route, int(ego.get("lane", 0)), float(ego.get("depart_pos", 20.0)))
    trace = np.genfromtxt(out / "trace.csv", delimiter=",", names=True)
    if trace.size > 1:
        res.driven_m = float(np.sum(np.hypot(np.diff(trace["x"]), np.diff(trace["y"]))))
        res.stopped_s = float(np.sum(trace["vx"] < 0.5) * np.median(np.diff(trace["t"])))
    if not fcd.exists():
        return
    steps = read_fcd(fcd)
    ego_steps = [(t, veh["ego"]) for t, veh in steps if "ego" in veh]
    lane_at = {round(t, 1): lane for t, (lane, _p, _v) in ego_steps}
    if trace.size > 1:
        k = int(np.argmax(np.abs(trace["ey"])))
        tk = round(float(trace["t"][k]), 1)
        res.worst_ey = f"{trace['ey'][k]:+.2f} m at {tk:.1f} s on {lane_at.get(tk, '?')}"
        moving = trace["vx"] >= 0.5
        t0 = None
        for tt, mv in zip(trace["t"], moving, strict=True):
            if not mv and t0 is None:
                t0 = tt
            elif mv and t0 is not None:
                if tt - t0 >= 1.0:
                    res.stops.append(f"{t0:.1f}-{tt:.1f}s on {lane_at.get(round(float(t0), 1), '?')}")
                t0 = None
        if t0 is not None and trace["t"][-1] - t0 >= 1.0:
            res.stops.append(f"{t0:.1f}-end on {lane_at.get(round(float(t0), 1), '?')}")
    prev_lane = ""
    for i, (t, (lane, _pos, speed)) in enumerate(ego_steps):
        if lane != prev_lane:
            res.lane_timeline.append(f"{t:.1f} {lane or '(off the lanes)'}")
        edge = edge_of(lane)
        if not lane.startswith(":") and (not res.edges_driven or res.edges_driven[-1] != edge):
            res.edges_driven.append(edge)
        if prev_lane and lane != prev_lane:
            pe = edge_of(prev_lane)
            if pe == edge:
                res.lane_changes += 1
            elif not prev_lane.startswith(":"):
                judge_exit(res, net, steps, prev_lane, lane, route, t, speed, i)
        prev_lane = lane
    res.route_finished = res.end_reason == "route_end" and bool(res.edges_driven) and res.edges_driven[-1] == route[-1]


def lane_successors(net: sumolib.net.Net, lane_id: str) -> list[str]:
    """The lanes a vehicle on lane_id can be on next: the via lane of each link, or its target lane."""
    out = []
    for c in net.getLane(lane_id).getOutgoing():
        via = c.getViaLaneID()
        out.append(via if via and not lane_id.startswith(":") else c.getToLane().getID())
    return out


def reachable(net: sumolib.net.Net, a: str, b: str, hops: int = 5) -> bool:
    """Whether lane b follows lane a through links within a few hops (SUMO's 0.1 s steps skip short
    internal lanes and edges)."""
    frontier, seen = [a], {a}
    for _ in range(hops):
        nxt = []
        for lane in frontier:
            for succ in lane_successors(net, lane):
                if succ == b:
                    return True
                if succ not in seen:
                    seen.add(succ)
                    nxt.append(succ)
        frontier = nxt
    return False


def judge_exit(res: FieldResult, net, steps, prev_lane: str, lane: str, route: list[str], t: float, speed, i) -> None:
    """The ego left prev_lane for lane at time t: link check, signal state, yielding."""
    from_lane = net.getLane(prev_lane)
    from_edge = from_lane.getEdge()
    k = route.index(from_edge.getID()) if from_edge.getID() in route else -1
    nxt = route[k + 1] if 0 <= k < len(route) - 1 else None
    conns = [c for c in from_lane.getOutgoing() if nxt and c.getTo().getID() == nxt]
    if not conns or not reachable(net, prev_lane, lane):
        res.off_link.append(f"{t:.1f}s {prev_lane}->{lane}")
    junction = from_edge.getToNode()
    conn = conns[0] if conns else None
    if conn is None and nxt:
        any_c = [c for c in from_edge.getOutgoing().get(net.getEdge(nxt), [])]
        conn = any_c[0] if any_c else None
    if conn is None:
        return
    state = conn.getState()
    if conn.getTLSID():
        sig = tls_state(net, conn.getTLSID(), t)[conn.getTLLinkIndex()]
        res.signals.append(SignalPass(junction.getID(), t, prev_lane, sig if conns else "-", speed * 3.6))
        state = sig
    if state in "msgw":
        res.yields.append(foe_check(net, steps[i][1] if i < len(steps) else {}, junction, from_edge, t, state))


def foe_check(net, vehicles: dict, junction, from_edge, t: float, state: str) -> JunctionEntry:
    """The smallest time-to-arrival of the other vehicles approaching or inside the junction."""
    best, foe = None, None
    incoming = {e.getID() for e in junction.getIncoming()} - {from_edge.getID()}
    for vid, (lane, pos, speed) in vehicles.items():
        if vid == "ego":
            continue
        edge = edge_of(lane)
        if lane.startswith(":") and edge.startswith(f":{junction.getID()}_"):
            tta = 0.0
        elif edge in incoming:
            if speed < 1.0:
                continue
            tta = (net.getLane(lane).getLength() - pos) / speed
        else:
            continue
        if best is None or tta < best:
            best, foe = tta, vid
    return JunctionEntry(junction.getID(), t, state, best, foe)


def run_one(ecas: str, src: Path, out_root: Path) -> FieldResult:
    out = out_root / src.stem
    out.mkdir(parents=True, exist_ok=True)
    data, copy, fcd = scenario_copy(src, out)
    proc = subprocess.run([ecas, "run", str(copy), "--out", str(out)], capture_output=True, text=True, timeout=1800)
    res = FieldResult(src.stem, proc.returncode)
    err = [ln for ln in (proc.stderr + proc.stdout).splitlines() if ln.startswith("error") or "Error" in ln]
    res.error = err[-1][:200] if err else ""
    summ = out / "summary.json"
    if summ.exists():
        s = json.loads(summ.read_text())
        res.end_reason = s.get("end_reason", "")
        res.collision = bool(s.get("collision"))
        res.sumo_collisions = int(s.get("sumo_collisions", 0) or 0)
        res.road_departure = bool(s.get("road_departure"))
        res.max_abs_ey_m = float(s.get("max_abs_ey_m", math.nan))
        res.max_abs_epsi_rad = float(s.get("max_abs_epsi_rad", math.nan))
        res.min_gap_m = s.get("min_gap_m")
        res.sim_time_s = float(s.get("sim_time_s", math.nan))
        if s.get("impact_t_s") is not None:
            res.impact = (
                f"{s['impact_t_s']:.1f} s with {s.get('impact_obstacle')} at {s.get('impact_speed_kmh', 0):.0f} km/h"
            )
        analyse(res, data, fcd, out)
    (out / "field.json").write_text(json.dumps(asdict(res), indent=1, default=str))
    return res


def fmt(v: float | None, nd: int = 2) -> str:
    return "n/a" if v is None or (isinstance(v, float) and not math.isfinite(v)) else f"{v:.{nd}f}"


def table(results: list[FieldResult]) -> str:
    head = (
        "| scenario | rc | end_reason | coll. / SUMO coll. | road dep. | max abs e_y [m] | max abs e_psi [rad] | "
        "min gap [m] | sim t [s] | driven / route [m] | finished | lane ch. | off-link | red / yellow | "
        "yield entries (min foe TTA s) |"
    )
    rows = [head, "|" + "---|" * 15]
    for r in results:
        reds = r.red_violations
        yellows = sum(1 for p in r.signals if p.state in "yY")
        ys = ", ".join(f"{e.junction}:{e.link_state}:{fmt(e.min_foe_tta_s, 1)}" for e in r.yields) or "-"
        sig = f"{reds} / {yellows}" if r.signals else "-"
        rows.append(
            f"| {r.name} | {r.rc} | {r.end_reason or r.error} | {int(r.collision)} / {r.sumo_collisions} | "
            f"{int(r.road_departure)} | {fmt(r.max_abs_ey_m)} | {fmt(r.max_abs_epsi_rad, 3)} | {fmt(r.min_gap_m)} | "
            f"{fmt(r.sim_time_s, 1)} | {fmt(r.driven_m, 0)} / {fmt(r.route_length_m, 0)} | "
            f"{'yes' if r.route_finished else 'no'} | {r.lane_changes} | {len(r.off_link)} | {sig} | {ys} |"
        )
    return "\n".join(rows) + "\n"


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--md", type=Path, help="write the results table (markdown) here")
    ap.add_argument("--ecas", default=str(Path(sys.executable).parent / "ecas"))
    ap.add_argument("names", nargs="*")
    args = ap.parse_args(argv)
    names = args.names or sorted(p.stem for p in SCENARIOS.glob("*.toml"))
    results = []
    for name in names:
        res = run_one(args.ecas, SCENARIOS / f"{name}.toml", args.out)
        print(
            f"{name}: rc {res.rc} {res.end_reason or res.error} finished {res.route_finished} "
            f"red {res.red_violations} off-link {res.off_link[:3]} edges {res.edges_driven}",
            flush=True,
        )
        results.append(res)
    md = table(results)
    print(md)
    if args.md:
        args.md.write_text(md)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
