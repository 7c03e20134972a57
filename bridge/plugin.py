"""Plugin mode: ECAS inside a SUMO simulation the user owns (their .sumocfg, their own loop).

    import libsumo                    # or: import traci; traci.start([...])
    from ecas.bridge import EgoPlugin
    plugin = EgoPlugin(libsumo, ego_id="veh12", planner="robust", can="virtual")
    while libsumo.simulation.getMinExpectedNumber() > 0:
        libsumo.simulationStep()
        plugin.step()                 # reads traffic, plans, runs torque vectoring and the plant, pushes the ego
    result = plugin.finish()          # result.summary: the same summary as `ecas run`; nothing is written

    from pathlib import Path
    from ecas.tools.output import write_run  # files, when wanted: summary.json, trace.csv, plots/
    write_run(Path("runs/veh12"), result.loop, result.reference, result.title)

The plugin never steps SUMO. It takes the vehicle over when it is first seen on the road (its
route from there, its lane, its speed), and from then on, at every call:
  1. advances the ego's own stack (EgoEngine) from its clock up to SUMO's time, in 10 ms ticks,
     planning every 0.1 s with the road users perceived at the previous call (extrapolated at
     constant velocity to each plan's time);
  2. pushes the ego's pose into SUMO (so SUMO's traffic reacts to it);
  3. perceives the road users at SUMO's present time for the next call.
Any step length works: 0.1 s gives exactly `ecas run`'s order; 0.05 s plans every other call;
0.2 s runs two planner periods per call. A step that is not a multiple of 10 ms leaves the ego's
clock behind SUMO's by less than 10 ms, carried over to the next call (never lost, never doubled).

Several EgoPlugin objects on one simulation are several egos, each with its own stack, summary and
CAN channel; each sees the others as road users.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from pathlib import Path

from ecas.ego_controller.errors import ConfigError, EcasError
from ecas.ego_controller.mpc.registry import PLANNERS
from ecas.ego_controller.mpc.solvers import SOLVERS
from ecas.ego_controller.params import FRICTION, KMH, MPCParams, VehicleParams
from ecas.ego_controller.reference import Reference

from .engine import EgoEngine
from .interrupt import Interrupted
from .loop import LoopResult
from .road.driver import RoadDriver
from .stack import StackConfig, build_stack
from .sumo import SumoWorld, psi_from_sumo_angle
from .sumo.junctions import JunctionQueries


@dataclass(frozen=True, eq=False)
class PluginResult:
    """One ego's run: the loop's result (summary as `ecas run` writes it, trace, obstacle paths, plans),
    the reference it drove along and a title ("<ego id>: <planner>/<solver>"): everything
    ecas.tools.output.write_run needs to write the files and plots."""

    loop: LoopResult
    reference: Reference
    title: str

    @property
    def summary(self) -> dict:
        return self.loop.summary


class EgoPlugin:
    """One ego taken over inside a user's SUMO simulation (libsumo or a TraCI connection)."""

    def __init__(
        self,
        sumo,
        ego_id: str,
        planner: str = "nominal",
        solver: str = "osqp",
        torque_vectoring: bool = True,
        can: str = "none",
        friction: float | None = None,
        perception_range_m: float = 200.0,
        speed_kmh: float | None = None,
        mpc: MPCParams | None = None,
        vehicle: VehicleParams | None = None,
        gui: bool = False,
    ) -> None:
        if not isinstance(ego_id, str) or not ego_id:
            raise ConfigError(f"ego.id: expected a vehicle id, got {ego_id!r}")
        if friction is not None:
            FRICTION.check("road.friction", friction)
        # the names fail here, at construction (the stack itself is built at take-over)
        if solver not in SOLVERS:
            raise ConfigError(f"solver: unknown solver {solver!r}; allowed: {', '.join(SOLVERS)}")
        if planner not in PLANNERS:
            raise ConfigError(f"planner: unknown planner {planner!r}; allowed: {', '.join(PLANNERS)}")
        if not isinstance(can, str):
            raise ConfigError(f"can: expected a bus spec such as 'none', 'virtual' or 'socketcan:vcan0', got {can!r}")
        if can != "none":  # the bus fails here, not at take-over inside step()
            from .can.bus import BusSpec  # python-can only when a bus is used

            BusSpec.parse(can, where="can").check_available(where="can:")
        self.api = sumo
        self.ego_id = ego_id
        self.cfg = StackConfig(
            planner=planner,
            solver=solver,
            torque_vectoring=torque_vectoring,
            mpc=mpc or MPCParams(),
            vehicle=vehicle or VehicleParams(),
        )
        self.can_spec = can
        self.friction = friction
        self.range_m = perception_range_m
        self.speed_kmh = speed_kmh
        self.gui = gui  # draw the planned path as a polygon and follow the ego (sumo-gui through TraCI)
        self._drawn = None
        self.world = SumoWorld.attach(sumo)
        self.engine: EgoEngine | None = None
        self.ref: Reference | None = None
        self.channel = None
        self.takeover_time_s: float | None = None
        self.end_reason: str | None = None
        self._collision_pairs: set[tuple[str, str]] = set()
        self._result: PluginResult | None = None
        self._t_last = float(self.world.time_s)

    # ------------------------------------------------------------------ the user's loop
    @property
    def active(self) -> bool:
        return self.engine is not None and self.end_reason is None

    def step(self) -> None:
        """Call once after each of the user's SUMO steps. A KeyboardInterrupt inside it ends the ego's run
        there: finish() then gives end_reason "interrupted"."""
        if self._result is not None or self.end_reason is not None:
            return
        try:
            self._step()
        except BaseException as exc:
            if isinstance(exc, (KeyboardInterrupt, Interrupted)):
                self.end_reason = "interrupted"
            raise

    def _step(self) -> None:
        if not self.world.running:
            raise ConfigError(
                f"EgoPlugin({self.ego_id!r}).step: the SUMO simulation is not running (closed?); "
                f"finish() gives the result up to t = {self._t_last:g} s"
            )
        t = float(self.world.time_s)
        self._t_last = t
        if self.engine is None:
            if self.ego_id in self.world.vehicle_ids():
                self._take_over(t)
            return
        self.world.observe_step()
        if not self.world.vehicle_exists(self.ego_id):
            self.end_reason = "ego_removed"
            return
        eng = self.engine
        eng.advance(t)
        if eng.end_reason is not None:
            self.end_reason = eng.end_reason
        x, y, psi, v = eng.pose()
        if not all(math.isfinite(c) for c in (x, y, psi, v)):
            self.end_reason = "plant_nonfinite"
            return
        self.world.push_ego(self.ego_id, x, y, psi, v, self._sumo_length, self.cfg.vehicle.cg_to_front_bumper_m)
        for c in self.world.collisions():
            if self.ego_id in (c["collider"], c["victim"]):
                self._collision_pairs.add((c["collider"], c["victim"]))
        eng.perceive(self.world.obstacles((x, y), self.range_m), t)
        if self.gui and eng._plan is not self._drawn:
            self._draw(eng._plan)

    def _draw(self, plan) -> None:
        """The planned CG path as an open polygon in SUMO (visible in sumo-gui)."""
        shape = [(float(px), float(py)) for px, py in plan.states[:, :2]]
        pid = f"ecas_plan_{self.ego_id}"
        poly = self.api.polygon
        try:
            if self._drawn is None:
                poly.add(pid, shape, (0, 190, 255, 255), fill=False, layer=102, lineWidth=0.5)
            else:
                poly.setShape(pid, shape)
        except Exception as exc:  # drawing is a convenience: never let it stop the run
            raise EcasError(f"drawing the planned path failed: {exc}") from None
        self._drawn = plan

    def screenshot(self, path: str | Path, view: str = "View #0") -> None:
        """A screenshot of sumo-gui (written by SUMO at its next step)."""
        self.api.gui.screenshot(view, str(path))

    def _take_over(self, t: float) -> None:
        w, v = self.world, self.cfg.vehicle
        tk = w.take_over(self.ego_id)
        self._sumo_length = tk.length_m
        speed = tk.speed_mps
        v_desired = (
            self.speed_kmh * KMH if self.speed_kmh is not None else float(self.api.vehicle.getAllowedSpeed(self.ego_id))
        )
        if tk.edge.startswith(":"):  # taken over inside a junction: its road starts at the next edge
            road = w.ego_road(self.ego_id, 0, 0.0, max(v_desired, speed))
        else:
            road = w.ego_road(self.ego_id, tk.lane, tk.lane_pos_m, max(v_desired, speed))
        self.ref = road.reference()
        st = w.sumo_state(self.ego_id)
        psi = psi_from_sumo_angle(st.angle_deg)
        # SUMO reports the front bumper; the plant's state is the CG
        x = st.x_front - v.cg_to_front_bumper_m * math.cos(psi)
        y = st.y_front - v.cg_to_front_bumper_m * math.sin(psi)
        planner, tv, plant = build_stack(self.cfg, x, y, psi, speed)
        if self.speed_kmh is not None:
            planner.v_ref_fixed = planner.v_ref = self.speed_kmh * KMH
        elif speed < 5.0:  # just departed from standstill: aim at the lane's speed limit
            planner.v_ref_fixed = planner.v_ref = float(self.api.vehicle.getAllowedSpeed(self.ego_id))
        if self.can_spec not in (None, "none"):
            from .can.channel import make_channel  # python-can only when a bus is used

            self.channel = make_channel(self.can_spec, self.cfg.plant)
        driver = RoadDriver.for_vehicle(road, JunctionQueries(self.api, w.network), self.ego_id, v, planner.p)
        self.engine = EgoEngine(
            self.ref, planner, tv, plant, v, self.cfg.plant, self.friction, channel=self.channel, t0_s=t, road=driver
        )
        self.takeover_time_s = t
        w.push_ego(self.ego_id, x, y, psi, speed, self._sumo_length, v.cg_to_front_bumper_m)
        self.engine.perceive(w.obstacles((x, y), self.range_m), t)
        if self.gui and hasattr(self.api, "gui"):
            self.api.gui.trackVehicle("View #0", self.ego_id)
            self.api.gui.setZoom("View #0", 2500.0)

    # ------------------------------------------------------------------ the end
    def finish(self, interrupted: bool | None = None) -> PluginResult:
        """The run's result: its summary (as `ecas run` writes it), trace, obstacle paths and reference.
        Nothing is written (ecas.tools.output.write_run writes the files). A vehicle that never appeared
        is a ConfigError, not an empty run.

        interrupted: the user's loop was stopped (end_reason "interrupted": the summary holds what was
        simulated until then). None: detected, when finish() is called while a KeyboardInterrupt (or
        bridge.interrupt.Interrupted) is being handled (in an `except` or `finally` block of the loop) or
        when one ended step(); a SIGTERM reaches Python code only through a handler, e.g. a
        bridge.interrupt.StopRequest around the loop: `finish(interrupted=bool(stop))`."""
        if self._result is not None:
            return self._result
        if interrupted is None:
            interrupted = isinstance(sys.exc_info()[1], (KeyboardInterrupt, Interrupted))
        if interrupted:
            self.end_reason = "interrupted"
        if self.engine is None:
            raise ConfigError(
                f"ego.id: vehicle {self.ego_id!r} never departed (the simulation ran to t = {self._t_last:g} s)"
            )
        try:
            others = [b if a == self.ego_id else a for a, b in sorted(self._collision_pairs)]
            result = self.engine.result(
                self.end_reason or "simulation_end", len(self._collision_pairs), world_collision_ids=others
            )
        finally:
            if self.channel is not None:
                self.channel.close()
        s = result.summary
        s["sumo_collisions"] = s.pop("world_collisions")
        s["sumo_collisions_unseen"] = s.pop("world_collisions_unseen")
        s["ego_id"] = self.ego_id
        s["takeover_time_s"] = self.takeover_time_s
        s["sumo_step_length_s"] = self.world.step_length_s
        s["friction_override"] = self.friction
        if s["end_reason"] == "simulation_end":
            s["completed"] = True
        title = f"{self.ego_id}: {self.cfg.planner}/{self.cfg.solver}"
        self._result = PluginResult(result, self.engine.ref, title)
        self.world.close()  # attach mode: leaves the user's simulation running
        return self._result


__all__ = ["EgoPlugin", "EcasError", "PluginResult"]
