"""`ecas bench road`: what the lane-level road model costs.

build    RoadModel (lane plan, composed line, tube fit, corridor) and its Reference (speed cap) for
         routes of the shipped road networks, the OSM motorway's 3.1 km and the ramps' 3.4 km among
         them: median of `repeat` builds, one SUMO start per network.
period   RoadDriver.period on a signalised and a priority junction with their traffic: the ego moved
         along its reference by a kinematic stand-in for the planner that keeps the driver's stop lines,
         every 0.1 s one period (signal states,
         the foes of the junctions ahead, the forced lane changes' room): median and p99 per period,
         and the libsumo getters behind one junction's foes.
"""

from __future__ import annotations

import math
import statistics
import time
from dataclasses import dataclass

from ecas.bridge.road.driver import RoadDriver
from ecas.bridge.sumo import SumoWorld
from ecas.bridge.sumo.junctions import JunctionQueries
from ecas.sumo_nets import data_path

from .samples import ms_stats


@dataclass(frozen=True)
class RouteCase:
    name: str
    net: str  # relative to sumo_nets/roads
    routes: str | None
    edges: tuple[str, ...]
    lane: int
    speed_mps: float


BUILD_CASES = (
    RouteCase(
        "osm_motorway (3.1 km)", "osm_motorway/osm_motorway.net.xml", None, ("100", "101", "104", "105"), 0, 27.8
    ),
    RouteCase(
        "motorway_ramps (3.4 km)",
        "motorway_ramps/motorway_ramps.net.xml",
        None,
        ("ramp_in", "m1", "m2", "m3", "m4", "m5"),
        0,
        22.2,
    ),
    RouteCase(
        "urban_grid (0.9 km, 5 turns)",
        "urban_grid/urban_grid.net.xml",
        None,
        ("left1A1", "A1B1", "B1C1", "C1C2", "C2D2", "D2right2"),
        1,
        13.9,
    ),
)
PERIOD_CASES = (
    RouteCase(
        "signal_junction",
        "signal_junction/signal_junction.net.xml",
        "signal_junction/signal_junction.rou.xml",
        ("w_in", "e_out"),
        0,
        13.9,
    ),
    RouteCase(
        "priority_junction",
        "priority_junction/priority_junction.net.xml",
        "priority_junction/priority_junction.rou.xml",
        ("s_in", "n_out"),
        0,
        13.9,
    ),
)


def _build(case: RouteCase, repeat: int) -> dict:
    roads = data_path("roads")
    with SumoWorld(str(roads / case.net), ()) as sw:
        times, ref_times, length = [], [], 0.0
        for _ in range(repeat):
            t0 = time.perf_counter()
            road = sw.ego_road(list(case.edges), case.lane, 0.0, case.speed_mps)
            t1 = time.perf_counter()
            road.reference()
            t2 = time.perf_counter()
            times.append((t1 - t0) * 1e3)
            ref_times.append((t2 - t1) * 1e3)
            length = road.geometry.length_m
        return {
            "route": case.name,
            "length_m": length,
            "changes": road.plan.changes,
            "build_ms": statistics.median(times),
            "reference_ms": statistics.median(ref_times),
            "max_shape_offset_m": road.geometry.max_shape_offset_m,
        }


BENCH_ACCEL_MPS2 = 2.0  # m/s^2, the stand-in ego's acceleration
BENCH_DECEL_MPS2 = 3.0  # m/s^2, its braking towards a stop line


def _periods(case: RouteCase, seconds: float) -> dict:
    roads = data_path("roads")
    routes = [str(roads / case.routes)] if case.routes else []
    with SumoWorld(str(roads / case.net), routes) as sw:
        sw.add_ego("ego", list(case.edges), case.lane, 5.0, case.speed_mps)
        sw.step()
        road = sw.ego_road("ego", case.lane, 5.0, case.speed_mps)
        ref = road.reference()
        jq = JunctionQueries(sw.api, sw.network)
        drv = RoadDriver(road, jq, "ego", 4.5, 3.4)
        s = 5.0 - 3.4
        v = case.speed_mps
        samples: list[float] = []
        foe_samples: list[float] = []
        t = 0.0
        j0 = drv._junctions[0] if drv._junctions else None
        while t < seconds and s < ref.length - 10.0:
            d = ref.sample(s)
            sw.push_ego("ego", float(d["x"]), float(d["y"]), float(d["psi"]), v, 4.5, 3.4)
            sw.step()
            obstacles = sw.obstacles((float(d["x"]), float(d["y"])), 200.0)
            t0 = time.perf_counter()
            rs = drv.period(t, s, v, 0.0, obstacles, ref)
            samples.append(time.perf_counter() - t0)
            if rs.reference is not None:
                ref = rs.reference
            if j0 is not None:
                t0 = time.perf_counter()
                jq.foes(j0.link.from_lane, j0.link.to_lane, j0.link.via, ("ego",))
                foe_samples.append(time.perf_counter() - t0)
            # the ego keeps the driver's stop lines (a kinematic stand-in for the planner: the queries then
            # see the states a real run sees, waiting at a red light or a yield included)
            room = min((st.s_m - (s + 3.4) - 1.0 for st in rs.stops), default=math.inf)
            v = min(case.speed_mps, v + BENCH_ACCEL_MPS2 * 0.1, math.sqrt(2.0 * BENCH_DECEL_MPS2 * max(room, 0.0)))
            s += v * 0.1
            t += 0.1
        return {
            "network": case.name,
            "periods": len(samples),
            "period_ms": ms_stats(samples),
            "foes_ms": ms_stats(foe_samples) if foe_samples else None,
        }


def bench_road(repeat: int = 5, seconds: float = 30.0) -> dict:
    """The two benchmarks of the module docstring (one SUMO simulation at a time: libsumo allows one)."""
    return {
        "build": [_build(c, repeat) for c in BUILD_CASES],
        "period": [_periods(c, seconds) for c in PERIOD_CASES],
        "repeat": repeat,
    }


def format_road(res: dict) -> str:
    lines = [f"ecas bench road (medians of {res['repeat']} builds)", "  road model and reference of a route:"]
    for b in res["build"]:
        lines.append(
            f"    {b['route']:<30} {b['length_m']:7.0f} m  {b['changes']} changes  build {b['build_ms']:6.1f} ms"
            f"  reference {b['reference_ms']:5.1f} ms  (fit within {b['max_shape_offset_m']:.2f} m)"
        )
    lines.append("  road driver per planner period (signals, foes, lane changes):")
    for p in res["period"]:
        pm, fm = p["period_ms"], p["foes_ms"]
        foe = f"; one junction's foes median {1e3 * fm['median_ms']:.0f} us" if fm else ""
        lines.append(
            f"    {p['network']:<30} {p['periods']} periods  median {1e3 * pm['median_ms']:.0f} us"
            f"  p99 {1e3 * pm['p99_ms']:.0f} us{foe}"
        )
    return "\n".join(lines)
