"""`ecas run [SCENARIO] --out DIR`: one scenario in SUMO with the whole ego stack.

Without SCENARIO it runs the paper's case: R = 750 m, 80 km/h, a stopped lead vehicle in the
ego's lane, nominal MPC + torque vectoring. Exit code 0 when the run finished (a collision is a
result, in the summary), 2 for bad input, 1 for an internal error.

CAN: the actuator commands travel as E2E-protected frames to the target-ECU emulator in front of
the plant (bridge/can/). `--can inproc` (the default of `ecas run`: ECAS's in-process bus, docs/can.md),
`--can virtual` (python-can's in-process bus), `--can socketcan:vcan0`,
`--can udp_multicast[:GROUP][,port=N]`, `--can none` (direct call, the fastest; also what
`run_scenario` does unless told otherwise). `--ecu remote`: the ECU and the plant
run in another process (`ecas ecu --can SAME_BUS`). `--can-log FILE` (.asc/.blf/.log),
`--can-fault drop=0.05,corrupt=0.01,delay_ms=20,repeat=0.01,seed=1`, `--realtime` (1x wall clock).
`run_scenario(..., probes=)`: observation and fault-injection hooks (bridge/probes.py), for `ecas check`.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from ecas.bridge.interrupt import StopRequest
from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.params import KMH, EstimationParams
from ecas.tools.outdir import check_out_dir
from ecas.tools.scenario import DEFAULT_SCENARIO, Scenario, load_scenario

if TYPE_CHECKING:  # the stack, SUMO and the output writers load when a run starts, not for --help
    from ecas.bridge.probes import Probes
    from ecas.bridge.stack import StackConfig
    from ecas.bridge.sumo import SumoWorld
    from ecas.ego_controller.params import VehicleParams
    from ecas.ego_controller.types import Obstacle

PLUGIN_OPEN_END_S = 86400.0  # s, a study with neither [run] duration nor a sumocfg end runs until every
#                             ego's route ends (or SUMO has no vehicles left), at most this long


def stack_config(sc: Scenario) -> StackConfig:
    """The ego stack's settings of a scenario."""
    from ecas.bridge.stack import StackConfig

    return StackConfig(
        planner=sc.planner,
        solver=sc.solver,
        torque_vectoring=sc.torque_vectoring,
        mpc=sc.mpc_params(),
        est=sc.estimation or EstimationParams(),
    )


def start_footprints(sc: Scenario, sw: SumoWorld, vehicle: VehicleParams) -> list[tuple[str, Obstacle]]:
    """(scenario key, footprint) of every road user ECAS puts on the road at the start (the obstacles
    without appear_at_s, the egos it inserts), from the lane geometry, before SUMO's first step: SUMO
    positions are front bumpers, the footprints' centres half a length behind."""
    from ecas.ego_controller.types import Obstacle

    out = []

    def add(key: str, vid: str, edge: str, lane: int, pos: float, length: float, width: float) -> None:
        x, y, psi = sw.network.lane_pose(f"{edge}_{lane}", pos)
        h = 0.5 * length
        out.append((key, Obstacle(x - h * math.cos(psi), y - h * math.sin(psi), psi, 0.0, length, width, vid)))

    for i, ob in enumerate(sc.obstacles):
        if ob.appear_at_s is None:
            add(f"obstacle[{i}]", f"obstacle{i}", ob.edge, ob.lane, ob.pos, ob.length, ob.width)
    for k, e in enumerate(sc.egos):
        if not e.take_over:
            key = f"ego[{k}]" if len(sc.egos) > 1 else "ego"
            add(key, e.id, e.route[0], e.lane, e.depart_pos, vehicle.length_m, vehicle.width_m)
    return out


def check_clear_start(sc: Scenario, sw: SumoWorld, vehicle: VehicleParams) -> None:
    """A road user overlapping an ego's footprint at the start is bad input (the run would begin with a
    collision): ConfigError naming its scenario key, checked from the lane geometry before SUMO steps
    (so SUMO reports no collision either)."""
    from ecas.bridge.failures import overlapping

    fps = start_footprints(sc, sw, vehicle)
    egos = {e.id for e in sc.egos if not e.take_over}
    for key_a, a in fps:
        if a.id not in egos:
            continue
        ego_id = a.id
        for key_b, b in fps:
            if b is a or (b.id in egos and key_b < key_a):
                continue
            co = vehicle.cg_to_front_bumper_m - 0.5 * vehicle.length_m  # the centre ahead of the CG
            cx, cy = a.x - co * math.cos(a.psi), a.y - co * math.sin(a.psi)  # the ego's CG
            hits = overlapping(cx, cy, a.psi, vehicle, [b])
            if hits:
                _report_overlap(sc, key_b, ego_id, hits[0][1])


def _report_overlap(sc: Scenario, key: str, ego_id: str, dist: float) -> None:
    raise sc.error(
        ConfigError(
            f"{key}: overlaps the footprint of ego {ego_id!r} at the start (centres {dist:.2f} m apart): move "
            f"it along its lane (pos) or the ego (depart_pos)"
        )
    )


def run_scenario(
    sc: Scenario,
    out: Path,
    plots: bool = True,
    progress: bool | None = None,
    quiet: bool = False,
    can: str | None = None,
    can_log: Path | None = None,
    can_fault: str | None = None,
    realtime: bool = False,
    ecu: str = "local",
    gui: bool = False,
    screenshot: Path | None = None,
    screenshot_at_s: float = 10.0,
    probes: Probes | None = None,
    stop: StopRequest | None = None,
) -> dict:
    """One scenario. `can`: None or "none" -> the plant is called directly (bit-identical to the loop
    without CAN); else a bus spec (bridge/can/bus.py) and the command goes through the ECU emulator.
    probes: hooks into the stack, the loop and the CAN channel (one ego inserted by ECAS only).
    stop: a bridge.interrupt.StopRequest (SIGINT / SIGTERM): the run ends after the planner period it is
    in, with end_reason "interrupted", and everything simulated until then is written (summary, trace,
    plots; the CAN log closed)."""
    from ecas.bridge.loop import CoSim
    from ecas.bridge.road.driver import RoadDriver
    from ecas.bridge.stack import build_stack
    from ecas.bridge.sumo import SumoWorld
    from ecas.bridge.sumo.junctions import JunctionQueries
    from ecas.bridge.world import SumoAdapter
    from ecas.tools.output import write_run
    from ecas.tools.progress import Progress

    cfg = stack_config(sc)
    check_out_dir(out)
    if screenshot is not None and not gui:
        raise ConfigError("--screenshot: needs --gui")
    if gui or sc.config is not None or len(sc.egos) > 1 or sc.egos[0].take_over:
        if probes is not None:
            raise ConfigError(f"{sc.source}: probes work with one ego inserted by ECAS")
        if realtime or can_log or can_fault or ecu != "local":
            raise ConfigError(
                f"{sc.source}: --realtime, --can-log, --can-fault and --ecu remote work with one "
                f"ego inserted by ECAS; this scenario uses sumo.config, ego.id take-over or [[ego]]"
            )
        if any(e.remove_at_s is not None for e in sc.egos) or any(
            o.appear_at_s is not None or o.remove_at_s is not None for o in sc.obstacles
        ):
            raise ConfigError(
                f"{sc.source}: appear_at_s / remove_at_s (fault injection) work with one ego inserted "
                f"by ECAS; this scenario uses sumo.config, ego.id take-over, [[ego]] or --gui"
            )
        return _run_plugins(sc, cfg, out, plots, progress, quiet, can, gui, screenshot, screenshot_at_s, stop)
    v = cfg.vehicle
    channel = None
    if can not in (None, "none") or realtime or can_log or can_fault or ecu != "local":
        from ecas.bridge.can.channel import RemotePlant, make_channel  # python-can only when a bus is used

        # before SUMO starts, so that a bad --can/--can-fault/--can-log is refused at once;
        # None for `none` without --realtime: the direct call
        channel = make_channel(
            can or "none",
            cfg.plant,
            faults=can_fault,
            log_path=can_log,
            realtime=realtime,
            planner_name=sc.planner,
            remote=ecu == "remote",
            probes=probes,
        )
    try:
        sw = SumoWorld(sc.net, sc.routes, step_length_s=cfg.mpc.ts_s, extra_options=sc.sumo_options, seed=sc.seed)
    except ConfigError as exc:
        if channel is not None:
            channel.close()
        raise sc.error(exc) from None
    try:
        try:
            for i, ob in enumerate(sc.obstacles):
                if ob.appear_at_s is None:  # else inserted later (fault injection, below)
                    sw.add_obstacle(
                        f"obstacle{i}",
                        ob.edge,
                        ob.lane,
                        ob.pos,
                        ob.speed_kmh * KMH,
                        ob.length,
                        ob.width,
                        ob.brake_at_s,
                        ob.brake_decel_mps2,
                        index=i,
                        lane_change=(ob.change_lane_at_s, ob.change_to_lane),
                    )
            sw.add_ego(
                sc.ego_id,
                list(sc.ego_route),
                sc.ego_lane,
                sc.ego_depart_pos,
                sc.ego_speed_kmh * KMH,
                v.length_m,
                v.width_m,
            )
            road = sw.ego_road(sc.ego_id, sc.ego_lane, sc.ego_depart_pos, sc.ego_speed_kmh * KMH)
        except ConfigError as exc:
            raise sc.error(exc) from None
        ref = road.reference()
        # SUMO's depart position is the front bumper's (a lane position, along the lane's 3-D shape); the
        # plant starts with its CG on the reference that far behind it
        s_front = road.geometry.s_at(f"{sc.ego_route[0]}_{sc.ego_lane}", sc.ego_depart_pos)
        s_cg = max((s_front or 0.0) - v.cg_to_front_bumper_m, 0.0)
        d = ref.sample(s_cg)
        planner, tv, plant = build_stack(
            cfg, float(d["x"]), float(d["y"]), float(d["psi"]), sc.ego_speed_kmh * KMH, probes=probes
        )
        world = SumoAdapter(sw, sc.ego_id, v.length_m, v.cg_to_front_bumper_m, sc.perception_range_m)
        try:  # fault injection: vehicles appearing or removed at a time (bridge/world.py)
            for i, ob in enumerate(sc.obstacles):
                if ob.appear_at_s is not None:
                    world.schedule_insert(
                        ob.appear_at_s,
                        f"obstacle{i}",
                        ob.edge,
                        ob.lane,
                        ob.pos,
                        ob.speed_kmh * KMH,
                        ob.length,
                        ob.width,
                        ob.brake_at_s,
                        ob.brake_decel_mps2,
                        index=i,
                        lane_change=(ob.change_lane_at_s, ob.change_to_lane),
                    )
                if ob.remove_at_s is not None:
                    world.schedule_remove(ob.remove_at_s, f"obstacle{i}")
            if sc.egos[0].remove_at_s is not None:
                world.schedule_remove(sc.egos[0].remove_at_s, sc.ego_id)
        except ConfigError as exc:
            raise sc.error(exc) from None
        check_clear_start(sc, sw, v)
        world.push_ego(float(d["x"]), float(d["y"]), float(d["psi"]), sc.ego_speed_kmh * KMH)
        world.step()
        if ecu == "remote":  # the vehicle side starts its session at the same pose and speed
            plant = RemotePlant(
                channel, channel.connect(float(d["x"]), float(d["y"]), float(d["psi"]), sc.ego_speed_kmh * KMH)
            )
        driver = RoadDriver.for_vehicle(road, JunctionQueries(sw.api, sw.network), sc.ego_id, v, planner.p)
        sim = CoSim(
            world,
            ref,
            planner,
            tv,
            plant,
            v,
            cfg.plant,
            friction_override=sc.friction,
            channel=channel,
            probes=probes,
            road=driver,
        )
        bar = Progress(sc.duration_s, sc.path.stem, enabled=progress if not quiet else False)
        result = sim.run(sc.duration_s, progress=bar, stop=stop)
        bar.close()
    finally:
        if channel is not None:
            channel.close()
        sw.close()
    s = result.summary
    s["scenario"] = str(sc.path)
    s["sumo_collisions"] = s.pop("world_collisions")
    s["sumo_collisions_unseen"] = s.pop("world_collisions_unseen")
    s["friction_override"] = sc.friction
    if s["end_reason"] == "interrupted" and stop:
        s["interrupted_by"] = stop.name
    tv_word = "on" if sc.torque_vectoring else "off"
    write_run(out, result, ref, f"{sc.path.stem}: {sc.planner}/{sc.solver}, TV {tv_word}", plots=plots)
    return s


def _run_plugins(
    sc: Scenario,
    cfg: StackConfig,
    out: Path,
    plots: bool,
    progress,
    quiet: bool,
    can: str | None,
    gui: bool = False,
    screenshot: Path | None = None,
    screenshot_at_s: float = 10.0,
    stop: StopRequest | None = None,
) -> dict:
    """A user's study (sumo.config), egos taken over by id, or several egos: ECAS steps SUMO itself and
    each ego runs as an EgoPlugin (the same path as a user's own loop). One ego: DIR/summary.json etc.;
    several: DIR/<ego id>/... and DIR/summary.json with every ego's summary under "egos"."""
    from ecas.bridge.plugin import EgoPlugin
    from ecas.bridge.sumo import SumoWorld
    from ecas.tools.output import write_run
    from ecas.tools.progress import Progress

    v = cfg.vehicle
    try:
        sw = SumoWorld(
            sc.net,
            sc.routes,
            step_length_s=cfg.mpc.ts_s,
            extra_options=sc.sumo_options,
            seed=sc.seed,
            config_file=sc.config,
            gui=gui,
        )
    except ConfigError as exc:
        raise sc.error(exc) from None
    multi = len(sc.egos) > 1
    plugins = []
    try:
        try:
            for i, ob in enumerate(sc.obstacles):
                sw.add_obstacle(
                    f"obstacle{i}",
                    ob.edge,
                    ob.lane,
                    ob.pos,
                    ob.speed_kmh * KMH,
                    ob.length,
                    ob.width,
                    ob.brake_at_s,
                    ob.brake_decel_mps2,
                    index=i,
                    lane_change=(ob.change_lane_at_s, ob.change_to_lane),
                )
            for e in sc.egos:
                if not e.take_over:
                    sw.add_ego(e.id, list(e.route), e.lane, e.depart_pos, e.speed_kmh * KMH, v.length_m, v.width_m)
                bus = can
                kind = bus.partition(":")[0] if bus is not None else None
                if kind in ("inproc", "virtual") and multi:
                    bus = f"{kind}:ecas_{sc.path.stem}_{e.id}"  # each ego its own channel
                plugins.append(
                    EgoPlugin(
                        sw.api,
                        e.id,
                        sc.planner,
                        sc.solver,
                        sc.torque_vectoring,
                        bus or "none",
                        friction=sc.friction,
                        perception_range_m=sc.perception_range_m,
                        mpc=cfg.mpc,
                        vehicle=v,
                        gui=gui,
                        speed_kmh=None if e.take_over else e.speed_kmh,
                    )
                )
        except ConfigError as exc:
            raise sc.error(exc) from None
        t0 = sw.time_s
        # without [run] duration: until the sumocfg's end (SUMO's --end) or the end of every ego's route
        end = sw.end_time_s if not sc.duration_given else None
        limit = sc.duration_s if sc.duration_given or end is None else end - t0
        if not sc.duration_given and end is None:
            limit = PLUGIN_OPEN_END_S
        bar = Progress(limit, sc.path.stem, enabled=progress if not quiet else False)
        shot_pending = screenshot is not None
        check_clear_start(sc, sw, v)
        while sw.time_s - t0 < limit - 1e-9:
            if stop is not None and stop():
                break
            sw.step()
            for p in plugins:
                p.step()
            if shot_pending and sw.time_s - t0 >= screenshot_at_s - 1e-9:
                plugins[0].screenshot(Path(screenshot).resolve())  # SUMO writes it at its next step
                shot_pending = False
            bar(sw.time_s - t0)
            if all(p.end_reason is not None for p in plugins):
                break
            if sw.api.simulation.getMinExpectedNumber() == 0:
                break
        bar.close()
        ended_by = "duration" if sc.duration_given or end is None else "simulation_end"
        summaries = []
        for p in plugins:
            if p.end_reason is None and p.active:
                p.end_reason = ended_by
            try:
                r = p.finish(interrupted=bool(stop))
            except ConfigError as exc:
                raise sc.error(exc) from None
            s = r.summary
            if s["end_reason"] == "interrupted" and stop:
                s["interrupted_by"] = stop.name
            write_run((out / p.ego_id) if multi else out, r.loop, r.reference, r.title, plots=plots)
            s["scenario"] = str(sc.path)  # after writing: an ego's summary.json has no "scenario" key
            summaries.append(s)
    finally:
        sw.close()
    if not multi:
        return summaries[0]
    combined = {
        "scenario": str(sc.path),
        "completed": all(s["completed"] for s in summaries),
        "end_reason": ",".join(sorted({s["end_reason"] for s in summaries})),
        "collision": any(s["collision"] for s in summaries),
        "sumo_collisions": sum(s["sumo_collisions"] for s in summaries),
        "road_departure": any(s["road_departure"] for s in summaries),
        "min_gap_m": min((s["min_gap_m"] for s in summaries if s["min_gap_m"] is not None), default=None),
        "egos": {s["ego_id"]: s for s in summaries},
    }
    out.mkdir(parents=True, exist_ok=True)
    from ecas.tools.output import write_summary

    write_summary(out / "summary.json", combined)
    return combined


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="ecas run", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument(
        "scenario",
        nargs="?",
        type=Path,
        default=None,
        help=f"scenario TOML (default: {DEFAULT_SCENARIO.relative_to(DEFAULT_SCENARIO.parents[2])})",
    )
    ap.add_argument("--out", type=Path, default=None, help="output directory (default runs/<scenario name>)")
    ap.add_argument("--planner", choices=("nominal", "offset_free", "robust"))
    ap.add_argument("--solver", choices=("osqp", "piqp"))
    ap.add_argument("--tv", dest="tv", action="store_const", const=True, default=None, help="torque vectoring on")
    ap.add_argument("--no-tv", dest="tv", action="store_const", const=False, help="torque vectoring off")
    ap.add_argument("--duration", type=float, help="simulated seconds (overrides run.duration)")
    ap.add_argument("--no-plots", action="store_true", help="skip the PNG figures")
    ap.add_argument(
        "--gui",
        action="store_true",
        help="watch it in sumo-gui (through TraCI): the ego followed, its planned path drawn",
    )
    ap.add_argument("--screenshot", type=Path, default=None, metavar="PNG", help="with --gui: save a screenshot")
    ap.add_argument("--screenshot-at", type=float, default=10.0, metavar="S", help="when (default 10 s)")
    ap.add_argument(
        "--can",
        default="inproc",
        metavar="BUS",
        help="inproc[:NAME] (default) | virtual[:NAME] | socketcan:IFACE | udp_multicast[:GROUP][,port=N] | none",
    )
    ap.add_argument(
        "--ecu",
        choices=("local", "remote"),
        default="local",
        help="remote: the target ECU and plant run in `ecas ecu --can BUS` (another process)",
    )
    ap.add_argument("--can-log", type=Path, default=None, metavar="FILE", help="log the bus (.asc, .blf or .log)")
    ap.add_argument(
        "--can-fault",
        default=None,
        metavar="SPEC",
        help="fault injection, e.g. drop=0.05,corrupt=0.01,delay_ms=20,repeat=0.01,seed=1",
    )
    ap.add_argument("--realtime", action="store_true", help="pace simulation time to the wall clock (1x)")
    args = ap.parse_args(argv)
    path = args.scenario or DEFAULT_SCENARIO
    overrides = {}
    if args.planner:
        overrides["controller.planner"] = args.planner
    if args.solver:
        overrides["controller.solver"] = args.solver
    if args.tv is not None:
        overrides["controller.torque_vectoring"] = args.tv
    if args.duration is not None:
        overrides["run.duration"] = args.duration
    sc = load_scenario(path, overrides)
    out = check_out_dir(args.out or Path("runs") / sc.path.stem)
    from ecas.tools.output import format_summary

    with StopRequest() as stop:  # SIGINT / SIGTERM: the run stops, what was simulated is written
        s = run_scenario(
            sc,
            out,
            plots=not args.no_plots,
            can=args.can,
            can_log=args.can_log,
            can_fault=args.can_fault,
            realtime=args.realtime,
            ecu=args.ecu,
            gui=args.gui,
            screenshot=args.screenshot,
            screenshot_at_s=args.screenshot_at,
            stop=stop,
        )
    print(f"ecas run: {sc.path.name} -> {out}/summary.json ({s['end_reason']})")
    if stop:
        print(
            f"ecas run: interrupted by {stop.name} at t = {s.get('sim_time_s', 0.0):.2f} s simulated; "
            f"the results until then are in {out}",
            file=sys.stderr,
        )
    if "egos" in s:
        for ego_id, es in s["egos"].items():
            print(f"  ego {ego_id}:")
            print(format_summary(es))
    else:
        print(format_summary(s))
    c = s.get("can")
    if c and c.get("mode") != "none":
        from ecas.bridge.can.ecu import format_e2e

        inj, k = c["injected"], c.get("counter", {})
        e2e = format_e2e(
            c["crc_errors"],
            k.get("repeated"),
            k.get("wrong_sequence"),
            k.get("stale"),
            k.get("lost"),
            c.get("wrong_data_id"),
        )
        print(
            f"  {'CAN ' + c['interface']:<22} {c['frames_sent']} frames sent; E2E at the ECU: {e2e}; timeouts "
            f"{c['timeouts']}, safe-state entries {c['safe_state_entries']}; injected drop {inj['drop']} corrupt "
            f"{inj['corrupt']} delay {inj['delay']} repeat {inj['repeat']}"
        )
    if s.get("realtime"):
        r = s["realtime"]
        print(
            f"  {'real time':<22} {r['cycles']} cycles, {r['deadline_misses']} deadline misses, "
            f"jitter p99 {r['jitter_ms_p99']:.3f} ms"
        )
    if s.get("collision_check_note"):
        print(f"  note: {s['collision_check_note']}", file=sys.stderr)
    elif s.get("sumo_collisions"):
        print(f"  SUMO reported {s['sumo_collisions']} collision(s)", file=sys.stderr)
    return stop.exit_code if stop else 0
