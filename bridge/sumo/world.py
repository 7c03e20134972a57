"""One SUMO simulation as ECAS drives it: `SumoWorld`.

libsumo allows one simulation per process: SumoWorld starts it (or attaches to one a user started
and steps, plugin mode), steps it, keeps track of arrivals and teleports, reports SUMO's collisions
and closes it. What it reads and changes in the simulation it delegates to the objects it holds: its
`network` (lanes and edges, network.py), its `fleet` (the egos and obstacles ECAS inserts or takes
over, and every road user read back as an Obstacle, vehicles.py) and the reference builder
(reference.py), so that each of them can be read and tested on its own.
"""

from __future__ import annotations

import os
import sys
import tempfile
import weakref
from collections.abc import Iterable, Sequence
from typing import Any

import libsumo
import numpy as np

from ecas.ego_controller.errors import ConfigError, EcasError
from ecas.ego_controller.types import Obstacle

from ..road.model import RoadModel
from .boundary import SUMO_ERRORS, Boundary
from .network import PASSENGER, SumoNetwork
from .options import (
    COLLISION_ACTIONS,
    DEFAULT_EXCLUDED_BY,
    DEFAULT_OPTIONS,
    OWNED_OPTIONS,
    check_finite,
    option_name,
    read_sumocfg,
    validate_xml,
)
from .vehicles import EgoTakeover, Fleet, SumoVehicleState

_live_world: weakref.ReferenceType[SumoWorld] | None = None


class SumoWorld:
    """One libsumo simulation. Use as a context manager, or call close().

    net_file: SUMO network (.net.xml or .net.xml.gz), validated as XML before libsumo loads it.
    route_files: SUMO route files with background traffic (validated likewise).
    step_length_s: SUMO step (s). seed: SUMO's random seed (runs are deterministic).
    collision_action: SUMO's --collision.action (none, warn, teleport, remove). SUMO's collision check is
      per lane; the project's own footprint-overlap check stays the primary one.
    extra_options: further sumo command-line options, e.g. ("--lateral-resolution", "-1"); they replace
      ECAS's defaults for the same option (--time-to-teleport -1, --collision.check-junctions true,
      --lateral-resolution 0.8: SUMO's sublane model, ...).
    gui: run sumo-gui, through TraCI (needs a display: without one sumo-gui cannot start).
    config_file: a user's .sumocfg instead of net_file/route_files: every file and option of it is
      honoured (no ECAS defaults are added; extra_options still are); net_file may then be None.

    After start: `network` (SumoNetwork) answers lane and edge queries, `fleet` (Fleet) holds the
    vehicles ECAS inserted or took over.
    """

    _finalizer: weakref.finalize | None  # ends an owned simulation that is garbage-collected unclosed

    def __init__(
        self,
        net_file: str | os.PathLike[str] | None,
        route_files: Sequence[str | os.PathLike[str]] = (),
        *,
        step_length_s: float = 0.1,
        extra_options: Sequence[str] = (),
        seed: int = 42,
        collision_action: str = "warn",
        gui: bool = False,
        config_file: str | os.PathLike[str] | None = None,
    ) -> None:
        global _live_world
        self._api = libsumo  # the SUMO API module (a user's traci in attach mode)
        self._owned = True  # this object started the simulation and closes it
        self._closed = True  # until started: close() must be harmless on a half-built world
        net = os.fspath(net_file) if net_file is not None else ""
        if isinstance(route_files, (str, os.PathLike)):
            route_files = (route_files,)
        routes = [os.fspath(r) for r in route_files]
        self.step_length_s = check_finite("step_length_s", step_length_s, 0.001, 10.0, " s")
        if not isinstance(seed, (int, np.integer)) or isinstance(seed, bool) or not 0 <= seed < 2**31:
            raise ConfigError(f"seed: expected an integer in [0, 2^31), got {seed!r}")
        if collision_action not in COLLISION_ACTIONS:
            raise ConfigError(f"collision_action: {collision_action!r} is not one of {', '.join(COLLISION_ACTIONS)}")
        if not isinstance(gui, bool):
            raise ConfigError(f"gui: expected True or False, got {gui!r}")
        if isinstance(extra_options, str) or not all(isinstance(o, str) for o in extra_options):
            raise ConfigError(f"extra_options: expected a sequence of strings, got {extra_options!r}")
        extra = list(extra_options)
        user_names = {option_name(t) for t in extra if t.startswith("-")}
        for name in sorted(user_names):
            if name in OWNED_OPTIONS:
                raise ConfigError(
                    f"extra_options: {name} is set by the SumoWorld argument {OWNED_OPTIONS[name]}; give it there"
                )
        if (
            gui
            and sys.platform.startswith("linux")
            and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
        ):
            raise ConfigError("gui: True needs a display (DISPLAY is not set); sumo-gui would end the process")

        cfg = os.fspath(config_file) if config_file is not None else None
        if cfg is not None:
            files = read_sumocfg(cfg)
            net = files["net-file"][0]
            routes = files["route-files"]
        else:
            validate_xml(net, ("net",), "network")
            for r in routes:
                validate_xml(r, ("routes",), "route")

        live = _live_world() if _live_world is not None else None
        refusal = "libsumo allows one simulation per process; close the running one first"
        if live is not None and not live._closed:
            raise EcasError(refusal)
        if live is None and _live_world is not None:
            # the previous world was garbage-collected without close() (its finalizer normally ended it)
            self._safe_libsumo_close()
            _live_world = None
        if self._api.simulation.isLoaded():  # started by someone else in this process
            raise EcasError(refusal)

        fd, self._error_log = tempfile.mkstemp(prefix="ecas_sumo_", suffix=".log")
        os.close(fd)
        if cfg is not None:
            # the user's study: every file and option of their configuration is honoured; only what
            # the scenario gives explicitly (extra_options) is added on the command line
            cmd = ["sumo-gui" if gui else "sumo", "-c", cfg]
        else:
            cmd = ["sumo-gui" if gui else "sumo", "-n", net]
            if routes:
                cmd += ["-r", ",".join(routes)]
            cmd += [
                "--step-length",
                repr(self.step_length_s),
                "--seed",
                str(int(seed)),
                "--collision.action",
                collision_action,
            ]
            for name, value in DEFAULT_OPTIONS:
                if name not in user_names and not any(o in user_names for o in DEFAULT_EXCLUDED_BY.get(name, ())):
                    cmd += [name, value]
        if "--error-log" not in user_names:
            cmd += ["--error-log", self._error_log]
        cmd += extra
        self.net_file = net
        self.route_files = tuple(routes)
        self.command = tuple(cmd)
        if gui:
            # sumo-gui through TraCI (a separate process; libsumo's GUI build is not in the wheel):
            # the same API, so everything below drives it unchanged
            import sumo as _sumo_pkg
            import traci

            cmd = [
                os.path.join(_sumo_pkg.SUMO_HOME, "bin", "sumo-gui"),
                *cmd[1:],
                "--start",
                "--quit-on-end",
                "--window-size",
                "1200,700",
            ]
            self.command = tuple(cmd)
            self._api = traci
        try:
            self._api.start(cmd)
        except SUMO_ERRORS as e:
            detail = self._read_error_log()
            self._safe_libsumo_close()
            self._remove_error_log()
            raise ConfigError(
                f"{net}: SUMO refused to start ({e}){': ' + detail if detail else ''} [command: {' '.join(cmd)}]"
            ) from None
        self._closed = False
        if cfg is not None:
            with Boundary(f" (reading the step length of {cfg})"):
                self.step_length_s = float(self._api.simulation.getDeltaT())
        _live_world = weakref.ref(self)
        self._finalizer = weakref.finalize(self, SumoWorld._finalize, self._error_log)

        self._init_state()

    def _init_state(self) -> None:
        self._arrived: set[str] = set()
        self._teleported: set[str] = set()
        self.network = SumoNetwork(self._api, self.net_file)
        self.fleet = Fleet(self._api, self.network)

    @classmethod
    def attach(cls, api: Any) -> SumoWorld:
        """A SumoWorld over a simulation somebody else started and steps (plugin mode): `api` is the
        libsumo module or a TraCI connection (the traci module after traci.start, or
        traci.getConnection(label)). step() and close() then leave the simulation alone: the owner
        steps and closes it; everything else (egos, obstacles, references, push_ego) works as usual."""
        self = cls.__new__(cls)
        self._api = api
        self._owned = False
        if not cls.api_running(api):
            raise ConfigError(
                "sumo: the SUMO simulation is not running: start it first (libsumo.start([...]) or "
                "traci.start([...])), then create the plugin"
            )
        with Boundary(" (attaching to a running SUMO simulation)"):
            self.step_length_s = float(api.simulation.getDeltaT())
        # (simulation.getOption is not used: in libsumo 1.28 reading a file option breaks the option
        # store for the next start in the same process: "This is not a string vector-option")
        self.net_file = "<the user's simulation>"
        self.route_files = ()
        self.command = ()
        self._error_log = ""
        self._closed = False
        self._finalizer = None
        self._init_state()
        return self

    # ------------------------------------------------------------------ lifecycle
    @staticmethod
    def api_running(api: Any) -> bool:
        """Whether the SUMO API (libsumo, or a TraCI connection) has a loaded simulation: libsumo answers
        isLoaded(); a TraCI client without a connection raises on any call."""
        sim = api.simulation
        if hasattr(sim, "isLoaded"):
            return bool(sim.isLoaded())
        try:
            sim.getTime()
        except SUMO_ERRORS:
            return False
        return True

    @property
    def running(self) -> bool:
        """The simulation is open and SUMO has it loaded (plugin mode: the user may have closed it)."""
        return not self._closed and self.api_running(self._api)

    @staticmethod
    def _safe_libsumo_close() -> None:
        try:
            if libsumo.simulation.isLoaded():
                libsumo.close()
        except SUMO_ERRORS:
            pass

    @staticmethod
    def _finalize(error_log: str) -> None:  # runs if a world is garbage-collected without close()
        SumoWorld._safe_libsumo_close()
        try:
            os.remove(error_log)
        except OSError:
            pass

    def _read_error_log(self, max_chars: int = 600) -> str:
        try:
            with open(self._error_log, encoding="utf-8", errors="replace") as fh:
                text = " ".join(line.strip() for line in fh if line.strip())
        except OSError:
            return ""
        return text[-max_chars:]

    def _remove_error_log(self) -> None:
        try:
            os.remove(self._error_log)
        except OSError:
            pass

    def close(self) -> None:
        """End the simulation (idempotent). Afterwards a new SumoWorld may start in this process."""
        global _live_world
        if self._closed:
            return
        self._closed = True
        if not self._owned:  # attach mode: the simulation belongs to its owner
            return
        if self._finalizer is not None:
            self._finalizer.detach()
        try:
            with Boundary(f" (closing SUMO, net {self.net_file})"):
                if self._api is not libsumo:  # sumo-gui over TraCI: let the last step reach the window
                    self._api.close(wait=False)
                else:
                    self._api.close()
        finally:
            if _live_world is not None and _live_world() is self:
                _live_world = None
            self._remove_error_log()

    @property
    def api(self) -> Any:
        """The SUMO API this world drives (libsumo, or the TraCI connection it was attached to)."""
        return self._api

    @property
    def closed(self) -> bool:
        return self._closed

    def __enter__(self) -> SumoWorld:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __repr__(self) -> str:
        state = "closed" if self._closed else f"t={self.time_s:g} s"
        return f"SumoWorld({getattr(self, 'net_file', '?')!r}, {state})"

    def _require_open(self) -> None:
        if self._closed:
            raise EcasError(f"SumoWorld({self.net_file!r}) is closed")

    # ------------------------------------------------------------------ vehicles (see vehicles.py)
    def add_ego(
        self,
        ego_id: str,
        route_edges: Sequence[str],
        lane: int,
        depart_pos_m: float,
        speed_mps: float,
        length_m: float = 4.5,
        width_m: float = 1.8,
    ) -> None:
        """Insert the ego (at the next step) with its front bumper at depart_pos_m on lane `lane` of the
        first route edge. SUMO does not drive it (speed mode 0, lane change mode 0): call push_ego every
        step. Other vehicles see it and react to it."""
        self._require_open()
        self.fleet.add_ego(ego_id, route_edges, lane, depart_pos_m, speed_mps, length_m, width_m)

    def take_over(self, ego_id: str) -> EgoTakeover:
        """Take over a vehicle of the user's routes that is on the road now (plugin mode): SUMO stops
        driving it (speed mode 0, lane change mode 0; push_ego moves it from now on) and its state at
        this moment is returned: the rest of its route from the current edge, its lane index, front
        bumper position along the lane, speed, length and width."""
        self._require_open()
        return self.fleet.take_over(ego_id)

    def add_obstacle(
        self,
        obs_id: str,
        edge: str,
        lane: int,
        pos_m: float,
        speed_mps: float,
        length_m: float = 4.5,
        width_m: float = 1.8,
        brake_at_s: float | None = None,
        brake_decel_mps2: float | None = None,
        *,
        index: int | None = None,
        lane_change: tuple[float | None, int | None] = (None, None),
    ) -> None:
        """Insert an obstacle vehicle (at the next step), front bumper at pos_m on lane `lane` of `edge`.

        It keeps speed_mps (SUMO still brakes it for a leader) and its lane (lane change mode 0); speed 0 =
        it stands there. From brake_at_s (simulation time, s) it decelerates at brake_decel_mps2 to a stop.
        lane_change (t_s, lane): at SUMO time t_s it changes to lane index `lane` of the edge it is on (a
        scripted cut-in; the manoeuvre lasts SUMO's --lanechange.duration, instantaneous without it).
        Its route follows the lane's successors straight on. `index` names it "obstacle[index]" in errors.
        """
        self._require_open()
        self.fleet.add_obstacle(
            obs_id, edge, lane, pos_m, speed_mps, length_m, width_m, brake_at_s, brake_decel_mps2, index, lane_change
        )

    def push_ego(
        self,
        ego_id: str,
        x_cg: float,
        y_cg: float,
        psi_rad: float,
        speed_mps: float,
        length_m: float,
        cg_to_front_m: float,
    ) -> None:
        """Place the ego at the plant's pose for the coming SUMO step: CG (x, y) [m], psi [rad CCW from
        east], speed [m/s]. Call it before every step(): SUMO's remote control lasts one step.
        length_m must be the length the ego was inserted with (the footprint SUMO's traffic sees);
        cg_to_front_m is the distance from the CG to the front bumper."""
        self.fleet.push_ego(ego_id, x_cg, y_cg, psi_rad, speed_mps, length_m, cg_to_front_m)

    def obstacles(
        self,
        ego_xy: Sequence[float],
        range_m: float = 200.0,
        exclude: Iterable[str] | None = None,
    ) -> list[Obstacle]:
        """Every vehicle on the road within range_m of ego_xy (distance to its geometric centre), as
        Obstacle records (centre = front bumper - length/2 along the heading; psi from SUMO's angle).
        exclude defaults to every ego of this world."""
        self._require_open()
        return self.fleet.obstacles(ego_xy, range_m, exclude)

    def sumo_state(self, vid: str) -> SumoVehicleState:
        """SUMO's own view of a vehicle (front bumper, deg clockwise from north), for logs and checks."""
        self._require_open()
        return self.fleet.sumo_state(vid)

    def remove_vehicle(self, vid: str) -> bool:
        """Take a vehicle (an obstacle, a SUMO vehicle or an ego) off the road now, as SUMO does when a
        vehicle arrives (reason "arrived"). False if it is not on the road (or still pending)."""
        self._require_open()
        return self.fleet.remove(vid)

    @property
    def egos(self) -> tuple[str, ...]:
        return tuple(self.fleet.egos)

    # ------------------------------------------------------------------ the ego's road
    def ego_road(
        self,
        ego_id_or_route: str | Sequence[str],
        lane: int,
        depart_pos_m: float,
        v_desired_mps: float,
        vclass: str = PASSENGER,
    ) -> RoadModel:
        """The lane-level road model of the ego's route (an ego id given to add_ego / take_over, or a list
        of edges) from lane index `lane` of its first edge at SUMO lane position depart_pos_m: the lane
        sequence along SUMO's connections, the lane changes it forces, the fitted reference and the
        corridor (bridge/road/). ConfigError when consecutive edges have no lane sequence for vclass."""
        self._require_open()
        if isinstance(ego_id_or_route, str):
            if ego_id_or_route not in self.fleet.egos:
                raise ConfigError(f"ego_road: {ego_id_or_route!r} is not an ego of this world; pass its route edges")
            edges = self.fleet.egos[ego_id_or_route]
        else:
            edges = self.network.check_route("ego.route", ego_id_or_route)
        if not isinstance(lane, (int, np.integer)) or isinstance(lane, bool) or lane < 0:
            raise ConfigError(f"ego.lane: expected a lane index >= 0, got {lane!r}")
        pos = check_finite("ego.depart_pos", depart_pos_m, 0.0, None, " m")
        v = check_finite("ego.speed", v_desired_mps, 0.0, None, " m/s")
        with Boundary(f" (building the road model along {list(edges)})"):
            return RoadModel(self.network, edges, int(lane), pos, max(v, 1.0), vclass)

    # ------------------------------------------------------------------ stepping
    @property
    def time_s(self) -> float:
        self._require_open()
        with Boundary(""):
            return float(self._api.simulation.getTime())

    def step(self) -> None:
        """Advance SUMO by one step (step_length_s)."""
        self._require_open()
        with Boundary(f" (SUMO step at t={self._api.simulation.getTime():g} s, net {self.net_file})"):
            self.fleet.apply_brakes(self.step_length_s)
            self.fleet.apply_lane_changes()
            self._api.simulationStep()
        self.observe_step()

    def observe_step(self) -> None:
        """Bookkeeping after a SUMO step (arrivals, teleports); step() calls it, and in attach mode the
        plugin calls it after the owner's step."""
        with Boundary(f" (after the SUMO step at t={self._api.simulation.getTime():g} s)"):
            sim = self._api.simulation
            arrived = sim.getArrivedIDList()
            if arrived:
                self._arrived.update(arrived)
                for vid in arrived:
                    self.fleet.forget(vid)
            teleported = sim.getStartingTeleportIDList()
            if teleported:
                self._teleported.update(teleported)

    # ------------------------------------------------------------------ what happened
    def collisions(self) -> list[dict]:
        """SUMO's collisions of the last step (per lane; not a footprint check) as plain dicts."""
        self._require_open()
        with Boundary(" (reading collisions)"):
            return [
                {
                    "collider": c.collider,
                    "victim": c.victim,
                    "collider_type": c.colliderType,
                    "victim_type": c.victimType,
                    "collider_speed_mps": c.colliderSpeed,
                    "victim_speed_mps": c.victimSpeed,
                    "type": c.type,
                    "lane": c.lane,
                    "pos_m": c.pos,
                    "time_s": self._api.simulation.getTime(),
                }
                for c in self._api.simulation.getCollisions()
            ]

    def vehicle_exists(self, vid: str) -> bool:
        """True while the vehicle is on the road (inserted, not arrived)."""
        self._require_open()
        with Boundary(""):
            return vid in self._api.vehicle.getIDList()

    def vehicle_ids(self) -> tuple[str, ...]:
        self._require_open()
        with Boundary(""):
            return tuple(self._api.vehicle.getIDList())

    def arrived(self) -> set[str]:
        """Vehicles that reached the end of their route (since start)."""
        return set(self._arrived)

    def teleported(self) -> set[str]:
        """Vehicles SUMO teleported (jam, collision with action teleport) since start."""
        return set(self._teleported)

    @property
    def end_time_s(self) -> float | None:
        """SUMO's --end (s), or None when the simulation has no end time."""
        self._require_open()
        with Boundary(""):
            end = self._api.simulation.getEndTime()
        return float(end) if end >= 0 else None
