"""SUMO co-simulation boundary: the only module in ECAS that imports libsumo.

`SumoWorld` owns one libsumo simulation (libsumo allows one per process). It inserts the ego
(SUMO does not drive it: the plant does, and `push_ego` moves it every step so SUMO's traffic
reacts to it), inserts scenario obstacles, converts SUMO vehicles to `Obstacle` records and
builds the ego route's lane centre line with the road edges (`RouteGeometry`).

Conventions at this boundary (see ego_controller/types.py):
  SUMO: vehicle position = FRONT-BUMPER centre, angle = degrees CLOCKWISE FROM NORTH.
  ECAS: ego position = centre of gravity, obstacle position = geometric centre,
        heading psi = radians COUNTER-CLOCKWISE FROM +x (east).
  psi = radians(90 - angle_deg);  angle_deg = (90 - degrees(psi)) mod 360.

Every libsumo exception (TraCIException, a SWIG object that does not pickle) is re-raised here
as EcasError(str(e) + context), so sweeps in worker processes keep the message.
"""

from __future__ import annotations

import gzip
import math
import os
import sys
import tempfile
import weakref
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import NamedTuple

import libsumo
import numpy as np

from ecas.ego_controller.errors import ConfigError, EcasError
from ecas.ego_controller.types import Obstacle

__all__ = [
    "EgoTakeover",
    "RouteGeometry",
    "SumoVehicleState",
    "SumoWorld",
    "psi_from_sumo_angle",
    "sumo_angle_from_psi",
]

COLLISION_ACTIONS = ("none", "warn", "teleport", "remove")
# moveToXY keepRoute bitset: 1 = map onto the vehicle's own route only, 2 = keep the exact x, y (may
# leave the network). 3 = both: the pushed pose reads back exactly (keepRoute 1 alone snaps the ego onto
# the lane centre line, measured) and the ego stays on its route edges, so SUMO never replaces its route
# with a single foreign edge (which keepRoute 2 alone may do) and followers on the route see it.
EGO_KEEP_ROUTE = 3
_DUPLICATE_TOL_M = 1e-3  # m, consecutive polyline points closer than this are one point
_REVERSAL_MAX_M = 0.2  # m, a centre-line segment this short that doubles back is a netconvert artefact
_MAX_OBSTACLE_ROUTE_EDGES = 200  # an obstacle's route follows the lane's successors this far at most
try:  # the TraCI client raises its own classes (plugin mode with a user's TraCI connection)
    import traci.exceptions as _traci_exc

    _SUMO_ERRORS: tuple = (
        libsumo.TraCIException,
        libsumo.FatalTraCIError,
        _traci_exc.TraCIException,
        _traci_exc.FatalTraCIError,
    )
except ImportError:  # pragma: no cover - traci ships with libsumo
    _SUMO_ERRORS = (libsumo.TraCIException, libsumo.FatalTraCIError)

# Options the constructor sets from its own arguments: giving them in extra_options is an error
# (two values for one option make libsumo refuse to start, with a useless message).
_OWNED_OPTIONS = {
    "-n": "net_file",
    "--net-file": "net_file",
    "-r": "route_files",
    "--route-files": "route_files",
    "--step-length": "step_length_s",
    "--seed": "seed",
    "--collision.action": "collision_action",
    "-c": "config_file",
    "--configuration-file": "config_file",
    "--random": "seed (ECAS runs are deterministic)",
}
# Defaults the constructor adds unless extra_options names the same option.
_DEFAULT_OPTIONS: tuple[tuple[str, str], ...] = (
    ("--collision.check-junctions", "true"),
    ("--no-step-log", "true"),
    # A stopped obstacle (setSpeed 0) otherwise teleports away after 300 s as "jam", and so does a
    # follower queued behind it; scenarios want them to stay.
    ("--time-to-teleport", "-1"),
)

_live_world: weakref.ReferenceType[SumoWorld] | None = None


class _Boundary:
    """`with _Boundary("context"):` turns libsumo exceptions into EcasError(str(e) + context)."""

    __slots__ = ("context",)

    def __init__(self, context: str) -> None:
        self.context = context

    def __enter__(self) -> None:
        return None

    def __exit__(self, exc_type, exc, tb) -> bool:
        if exc_type is not None and issubclass(exc_type, _SUMO_ERRORS):
            # `from None`: the SWIG exception must not travel along as __cause__ (it does not pickle).
            raise EcasError(f"{exc}{self.context}") from None
        return False


def _wrap_pi(a: float) -> float:
    """Angle wrapped to (-pi, pi]."""
    w = math.remainder(a, 2.0 * math.pi)
    return w + 2.0 * math.pi if w <= -math.pi else w


def psi_from_sumo_angle(angle_deg: float) -> float:
    """SUMO angle (deg clockwise from north) -> psi (rad counter-clockwise from east), in (-pi, pi]."""
    return _wrap_pi(math.radians(90.0 - angle_deg))


def sumo_angle_from_psi(psi_rad: float) -> float:
    """psi (rad counter-clockwise from east) -> SUMO angle (deg clockwise from north), in [0, 360)."""
    return (90.0 - math.degrees(psi_rad)) % 360.0


def _forward_points(pts: Sequence[tuple[float, float]], short_m: float = _REVERSAL_MAX_M) -> list[int]:
    """Indices of the points to keep so that the polyline never doubles back on a short segment.

    At a joint inside a curve netconvert can make an internal lane a centimetre long that points
    backwards; in the centre line that is a spike that ruins heading and curvature. A point is dropped
    when the segment into it or out of it is shorter than short_m and the direction reverses there.
    """
    keep = [0]
    for i in range(1, len(pts)):
        if len(keep) >= 2:
            a, b, c = pts[keep[-2]], pts[keep[-1]], pts[i]
            ab = (b[0] - a[0], b[1] - a[1])
            bc = (c[0] - b[0], c[1] - b[1])
            short = min(math.hypot(*ab), math.hypot(*bc)) < short_m
            if short and ab[0] * bc[0] + ab[1] * bc[1] < 0.0:
                keep.pop()  # b is the tip of a spike
        keep.append(i)
    return keep


def _is_number(v: object) -> bool:
    return isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool)


def _check_finite(key: str, v: object, lo: float | None = None, hi: float | None = None, unit: str = "") -> float:
    if not _is_number(v) or not math.isfinite(float(v)):
        raise ConfigError(f"{key}: expected a finite number, got {v!r}")
    f = float(v)
    if (lo is not None and f < lo) or (hi is not None and f > hi):
        lo_s = "-inf" if lo is None else f"{lo:g}"
        hi_s = "inf" if hi is None else f"{hi:g}"
        raise ConfigError(f"{key}: {f:g}{unit} is outside [{lo_s}, {hi_s}]{unit}")
    return f


def _check_id(key: str, v: object) -> str:
    if not isinstance(v, str) or not v or any(c.isspace() for c in v):
        raise ConfigError(f"{key}: expected a non-empty id without whitespace, got {v!r}")
    return v


def _validate_xml(path: str, expected_roots: tuple[str, ...], what: str) -> None:
    """Parse the whole file before libsumo sees it (libsumo can crash the process on a broken net).

    Raises ConfigError "<path>: ..." for a missing, unreadable, non-XML, truncated or wrong-kind file.
    """
    if not os.path.isfile(path):
        raise ConfigError(f"{path}: {what} file not found")
    try:
        with open(path, "rb") as fh:
            magic = fh.read(2)
        opener = gzip.open if magic == b"\x1f\x8b" else open
        root_tag = None
        n_edges = 0
        with opener(path, "rb") as fh:
            for event, elem in ET.iterparse(fh, events=("start", "end")):
                if event == "start":
                    if root_tag is None:
                        root_tag = elem.tag
                        if root_tag not in expected_roots:
                            roots = " or ".join(f"<{r}>" for r in expected_roots)
                            raise ConfigError(
                                f"{path}: root element is <{root_tag}>, expected {roots} (not a SUMO {what})"
                            )
                    elif elem.tag == "edge" and elem.get("function") != "internal":
                        n_edges += 1
                else:
                    elem.clear()  # keep memory flat on large networks
    except ET.ParseError as e:
        raise ConfigError(f"{path}: not a complete, well-formed XML {what} file ({e})") from None
    except (OSError, EOFError, gzip.BadGzipFile) as e:
        raise ConfigError(f"{path}: cannot read the {what} file ({e})") from None
    if root_tag is None:
        raise ConfigError(f"{path}: empty {what} file")
    if root_tag == "net" and n_edges == 0:
        raise ConfigError(f"{path}: the network has no (non-internal) edges")


def read_sumocfg(path: str) -> dict[str, list[str]]:
    """The file options of a .sumocfg (net-file, route-files, additional-files), resolved relative to
    the config's folder; every referenced file is validated before libsumo loads anything."""
    if not os.path.isfile(path):
        raise ConfigError(f"{path}: SUMO configuration file not found")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        raise ConfigError(f"{path}: not a well-formed XML SUMO configuration ({e})") from None
    if root.tag not in ("configuration", "sumoConfiguration"):
        raise ConfigError(f"{path}: root element is <{root.tag}>, expected <configuration> (not a .sumocfg)")
    base = os.path.dirname(os.path.abspath(path))
    out: dict[str, list[str]] = {"net-file": [], "route-files": [], "additional-files": []}
    for elem in root.iter():
        if elem.tag in out and elem.get("value"):
            out[elem.tag] = [os.path.join(base, v.strip()) for v in elem.get("value").split(",") if v.strip()]
    if not out["net-file"]:
        raise ConfigError(f"{path}: net-file: the configuration names no network")
    _validate_xml(out["net-file"][0], ("net",), "network")
    for r in out["route-files"]:
        _validate_xml(r, ("routes",), "route")
    for a in out["additional-files"]:
        _validate_xml(a, ("additional", "routes"), "additional")
    return out


def _option_name(token: str) -> str:
    return token.split("=", 1)[0]


@dataclass(frozen=True, eq=False)
class RouteGeometry:
    """The centre line of one lane along a route, through the junctions' internal lanes.

    Per point i: xy[i] (m, SUMO's fixed frame), s[i] arc length from the first point (m),
    left_width_m[i] / right_width_m[i]: distance from the lane centre to the left / right edge of
    the drivable carriageway (half this lane's width plus the widths of the adjacent lanes that allow
    passenger cars, stopping at the first one that does not: a sidewalk or bike lane is not road),
    friction[i] (SUMO lane friction, 1.0 = dry), speed_limit_mps[i], lane_ids[i] (SUMO lane the
    point belongs to; internal junction lanes start with ':'). On internal lanes the widths are
    interpolated along the junction between the incoming and the outgoing lane.
    Arrays are read-only.
    """

    xy: np.ndarray
    s: np.ndarray
    left_width_m: np.ndarray
    right_width_m: np.ndarray
    friction: np.ndarray
    speed_limit_mps: np.ndarray
    lane_ids: tuple[str, ...]
    length_m: float

    def __post_init__(self) -> None:
        n = len(self.lane_ids)
        if self.xy.shape != (n, 2) or n < 2:
            raise ConfigError(f"RouteGeometry.xy: expected shape ({n}, 2) with n >= 2, got {self.xy.shape}")
        for name in ("s", "left_width_m", "right_width_m", "friction", "speed_limit_mps"):
            a = getattr(self, name)
            if a.shape != (n,):
                raise ConfigError(f"RouteGeometry.{name}: expected shape ({n},), got {a.shape}")
        for name in ("xy", "s", "left_width_m", "right_width_m", "friction", "speed_limit_mps"):
            getattr(self, name).setflags(write=False)

    @property
    def n_points(self) -> int:
        return len(self.lane_ids)


class SumoVehicleState(NamedTuple):
    """What SUMO itself reports for a vehicle (SUMO conventions: front bumper, deg clockwise from north)."""

    x_front: float
    y_front: float
    angle_deg: float
    speed_mps: float
    lane_id: str  # "" when off the road network
    lane_pos_m: float
    length_m: float
    width_m: float


@dataclass
class _Brake:
    brake_at_s: float
    decel_mps2: float
    v0: float | None = None  # speed when braking began
    t0: float | None = None


class EgoTakeover(NamedTuple):
    """A user's vehicle at the moment ECAS takes it over (SumoWorld.take_over)."""

    route_edges: tuple[str, ...]
    lane: int
    lane_pos_m: float  # front bumper along the lane
    speed_mps: float
    length_m: float
    width_m: float
    edge: str  # where it is now (may be an internal junction edge)


class SumoWorld:
    """One libsumo simulation. Use as a context manager, or call close().

    net_file: SUMO network (.net.xml or .net.xml.gz), validated as XML before libsumo loads it.
    route_files: SUMO route files with background traffic (validated likewise).
    step_length_s: SUMO step (s). seed: SUMO's random seed (runs are deterministic).
    collision_action: SUMO's --collision.action (none, warn, teleport, remove). SUMO's collision check is
      per lane; the project's own footprint-overlap check stays the primary one.
    extra_options: further sumo command-line options, e.g. ("--lateral-resolution", "0.8"); they replace
      ECAS's defaults for the same option (--time-to-teleport -1, --collision.check-junctions true, ...).
    gui: run sumo-gui, through TraCI (needs a display: without one sumo-gui cannot start).
    config_file: a user's .sumocfg instead of net_file/route_files: every file and option of it is
      honoured (no ECAS defaults are added; extra_options still are); net_file may then be None.
    """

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
        self.step_length_s = _check_finite("step_length_s", step_length_s, 0.001, 10.0, " s")
        if not isinstance(seed, (int, np.integer)) or isinstance(seed, bool) or not 0 <= seed < 2**31:
            raise ConfigError(f"seed: expected an integer in [0, 2^31), got {seed!r}")
        if collision_action not in COLLISION_ACTIONS:
            raise ConfigError(f"collision_action: {collision_action!r} is not one of {', '.join(COLLISION_ACTIONS)}")
        if not isinstance(gui, bool):
            raise ConfigError(f"gui: expected True or False, got {gui!r}")
        if isinstance(extra_options, str) or not all(isinstance(o, str) for o in extra_options):
            raise ConfigError(f"extra_options: expected a sequence of strings, got {extra_options!r}")
        extra = list(extra_options)
        user_names = {_option_name(t) for t in extra if t.startswith("-")}
        for name in sorted(user_names):
            if name in _OWNED_OPTIONS:
                raise ConfigError(
                    f"extra_options: {name} is set by the SumoWorld argument {_OWNED_OPTIONS[name]}; give it there"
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
            _validate_xml(net, ("net",), "network")
            for r in routes:
                _validate_xml(r, ("routes",), "route")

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
            for name, value in _DEFAULT_OPTIONS:
                if name not in user_names:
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
        except _SUMO_ERRORS as e:
            detail = self._read_error_log()
            self._safe_libsumo_close()
            self._remove_error_log()
            raise ConfigError(
                f"{net}: SUMO refused to start ({e}){': ' + detail if detail else ''} [command: {' '.join(cmd)}]"
            ) from None
        self._closed = False
        if cfg is not None:
            with _Boundary(f" (reading the step length of {cfg})"):
                self.step_length_s = float(self._api.simulation.getDeltaT())
        _live_world = weakref.ref(self)
        self._finalizer = weakref.finalize(self, SumoWorld._finalize, self._error_log)

        self._init_state()

    def _init_state(self) -> None:
        self._egos: dict[str, tuple[str, ...]] = {}  # ego id -> route edges
        self._obstacle_brakes: dict[str, _Brake] = {}
        self._dims: dict[str, tuple[float, float]] = {}  # vehicle id -> (length, width), constant
        self._arrived: set[str] = set()
        self._teleported: set[str] = set()
        self._lane_cache: dict[str, tuple] = {}
        with _Boundary(f" (reading the network {self.net_file})"):
            self._edges = frozenset(e for e in self._api.edge.getIDList() if not e.startswith(":"))

    @classmethod
    def attach(cls, api) -> SumoWorld:
        """A SumoWorld over a simulation somebody else started and steps (plugin mode): `api` is the
        libsumo module or a TraCI connection (the traci module after traci.start, or
        traci.getConnection(label)). step() and close() then leave the simulation alone: the owner
        steps and closes it; everything else (egos, obstacles, references, push_ego) works as usual."""
        self = cls.__new__(cls)
        self._api = api
        self._owned = False
        with _Boundary(" (attaching to a running SUMO simulation)"):
            self.step_length_s = float(api.simulation.getDeltaT())
        # (simulation.getOption is not used: in libsumo 1.28 reading a file option breaks the option
        # store for the next start in the same process: "This is not a string vector-option", measured)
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
    def _safe_libsumo_close() -> None:
        try:
            if libsumo.simulation.isLoaded():
                libsumo.close()
        except _SUMO_ERRORS:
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
        self._finalizer.detach()
        try:
            with _Boundary(f" (closing SUMO, net {self.net_file})"):
                if self._api is not libsumo:  # sumo-gui over TraCI: let the last step reach the window
                    self._api.close(wait=False)
                else:
                    self._api.close()
        finally:
            if _live_world is not None and _live_world() is self:
                _live_world = None
            self._remove_error_log()

    @property
    def api(self):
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

    # ------------------------------------------------------------------ network helpers
    def _lane_info(self, lane_id: str) -> tuple:
        """(shape, width, length, friction, max_speed, allows_passenger, links), cached (the net is static)."""
        info = self._lane_cache.get(lane_id)
        if info is None:
            ln = self._api.lane
            info = (
                tuple(ln.getShape(lane_id)),
                ln.getWidth(lane_id),
                ln.getLength(lane_id),
                ln.getFriction(lane_id),
                ln.getMaxSpeed(lane_id),
                "passenger" in ln.getAllowed(lane_id),
                tuple(ln.getLinks(lane_id)),
            )
            self._lane_cache[lane_id] = info
        return info

    def _n_lanes(self, edge: str) -> int:
        return self._api.edge.getLaneNumber(edge)

    def _successor_edges(self, edge: str) -> set[str]:
        out = set()
        for i in range(self._n_lanes(edge)):
            for link in self._lane_info(f"{edge}_{i}")[6]:
                out.add(self._api.lane.getEdgeID(link[0]))
        return out

    def _check_edge(self, key: str, edge: object) -> str:
        if not isinstance(edge, str) or edge not in self._edges:
            hint = " (internal junction edges cannot be used)" if isinstance(edge, str) and edge.startswith(":") else ""
            raise ConfigError(f"{key}: edge {edge!r} is not in the network {self.net_file}{hint}")
        return edge

    def _check_lane_pos(self, prefix: str, edge: str, lane: object, pos_m: object, pos_key: str) -> tuple[int, float]:
        """Lane index valid on `edge` and open to cars, position within the lane: ConfigError naming
        f"{prefix}.lane" or f"{prefix}.{pos_key}" otherwise."""
        n = self._n_lanes(edge)
        if not isinstance(lane, (int, np.integer)) or isinstance(lane, bool) or not 0 <= lane < n:
            raise ConfigError(f"{prefix}.lane: {lane!r} is not a lane index of edge {edge!r} (0..{n - 1})")
        lane = int(lane)
        lane_id = f"{edge}_{lane}"
        info = self._lane_info(lane_id)
        if not info[5]:
            raise ConfigError(f"{prefix}.lane: lane {lane_id!r} does not allow passenger cars")
        pos = _check_finite(f"{prefix}.{pos_key}", pos_m, 0.0, info[2], " m")
        return lane, pos

    # ------------------------------------------------------------------ vehicles
    def _new_vehicle_id(self, key: str, vid: object) -> str:
        vid = _check_id(key, vid)
        with _Boundary(f" (checking {key} {vid!r})"):
            known = vid in self._api.vehicle.getIDList() or vid in self._api.simulation.getPendingVehicles()
        if known or vid in self._egos or vid in self._obstacle_brakes:
            raise ConfigError(f"{key}: a vehicle {vid!r} already exists")
        return vid

    def _make_type(self, type_id: str, length_m: float, width_m: float, decel: float | None = None) -> None:
        vt = self._api.vehicletype
        vt.copy("DEFAULT_VEHTYPE", type_id)
        vt.setLength(type_id, length_m)
        vt.setWidth(type_id, width_m)
        vt.setSpeedDeviation(type_id, 0.0)  # speedFactor exactly 1: predictable speeds
        vt.setImperfection(type_id, 0.0)  # Krauss sigma 0: no random dawdling
        if decel is not None and decel > vt.getDecel(type_id):
            vt.setDecel(type_id, decel)
            vt.setEmergencyDecel(type_id, max(decel, vt.getEmergencyDecel(type_id)))

    def _insert_at(self, vid: str, edge: str, lane: int, pos_m: float) -> None:
        # A plain vehicle.add waits (forever) when SUMO's insertion checks fail, e.g. an ego departing at
        # 25 m/s 20 m behind a stopped car. moveToXY on the pending vehicle inserts it at the next step
        # exactly there (measured in libsumo 1.28).
        x, y = self._api.simulation.convert2D(edge, pos_m, lane)
        self._api.vehicle.moveToXY(vid, edge, lane, x, y, libsumo.INVALID_DOUBLE_VALUE, 1)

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
        ego_id = self._new_vehicle_id("ego.id", ego_id)
        edges = self._check_route("ego.route", route_edges)
        lane, pos = self._check_lane_pos("ego", edges[0], lane, depart_pos_m, "depart_pos")
        speed = _check_finite("ego.speed", speed_mps, 0.0, 150.0, " m/s")
        length = _check_finite("ego.length", length_m, 0.1, 50.0, " m")
        width = _check_finite("ego.width", width_m, 0.1, 10.0, " m")
        with _Boundary(f" (inserting the ego {ego_id!r} on {edges[0]}_{lane} at {pos:g} m)"):
            self._add_vehicle(ego_id, list(edges), lane, pos, speed, length, width, None)
            self._api.vehicle.setSpeedMode(ego_id, 0)
            self._api.vehicle.setColor(ego_id, (255, 0, 0, 255))
            self._insert_at(ego_id, edges[0], lane, pos)
            self._api.vehicle.setSpeed(ego_id, speed)
        self._egos[ego_id] = edges
        self._dims[ego_id] = (length, width)

    def take_over(self, ego_id: str) -> EgoTakeover:
        """Take over a vehicle of the user's routes that is on the road now (plugin mode): SUMO stops
        driving it (speed mode 0, lane change mode 0; push_ego moves it from now on) and its state at
        this moment is returned: the rest of its route from the current edge, its lane index, front
        bumper position along the lane, speed, length and width."""
        self._require_open()
        V = self._api.vehicle
        with _Boundary(f" (taking over vehicle {ego_id!r})"):
            if ego_id not in V.getIDList():
                raise ConfigError(f"ego.id: vehicle {ego_id!r} is not on the road")
            route = tuple(V.getRoute(ego_id))
            idx = V.getRouteIndex(ego_id)
            edge = V.getRoadID(ego_id)
            lane_index = V.getLaneIndex(ego_id)
            if edge.startswith(":"):  # on a junction: the rest of the route from the next edge
                edges = route[idx + 1 :] if idx + 1 < len(route) else route[idx:]
                lane_pos = 0.0
            else:
                edges = route[idx:]
                lane_pos = V.getLanePosition(ego_id)
            state = EgoTakeover(
                edges, lane_index, lane_pos, V.getSpeed(ego_id), V.getLength(ego_id), V.getWidth(ego_id), edge
            )
            V.setSpeedMode(ego_id, 0)
            V.setLaneChangeMode(ego_id, 0)
            V.setColor(ego_id, (255, 0, 0, 255))
        self._egos[ego_id] = tuple(edges)
        self._dims[ego_id] = (state.length_m, state.width_m)
        return state

    def _add_vehicle(
        self,
        vid: str,
        edges: list[str],
        lane: int,
        pos: float,
        speed: float,
        length: float,
        width: float,
        decel: float | None,
    ) -> None:
        """Route, type and vehicle of one inserted vehicle; lane changes off (ECAS or the scenario
        decides where it drives)."""
        route_id, type_id = f"ecas_route_{vid}", f"ecas_type_{vid}"
        self._api.route.add(route_id, edges)
        self._make_type(type_id, length, width, decel)
        self._api.vehicle.add(
            vid, route_id, type_id, depart="now", departLane=str(lane), departPos=repr(pos), departSpeed=repr(speed)
        )
        self._api.vehicle.setLaneChangeMode(vid, 0)

    def _check_route(self, key: str, route_edges: object) -> tuple[str, ...]:
        if isinstance(route_edges, str) or not isinstance(route_edges, Iterable):
            raise ConfigError(f"{key}: expected a list of edge ids, got {route_edges!r}")
        edges = tuple(route_edges)
        if not edges:
            raise ConfigError(f"{key}: the route is empty")
        for e in edges:
            self._check_edge(key, e)
        with _Boundary(f" (checking {key})"):
            for a, b in zip(edges, edges[1:], strict=False):
                if b not in self._successor_edges(a):
                    raise ConfigError(
                        f"{key}: edges {a!r} -> {b!r} are not connected (no lane of {a!r} leads to {b!r})"
                    )
        return edges

    def _route_ahead(self, edge: str, lane: int) -> list[str]:
        """Edges a vehicle reaches from lane `lane` of `edge` without changing lanes, preferring straight on."""
        edges = [edge]
        seen = {edge}
        lane_id = f"{edge}_{lane}"
        rank = {"s": 0, "R": 1, "L": 1, "r": 2, "l": 2}
        while len(edges) < _MAX_OBSTACLE_ROUTE_EDGES:
            links = [lk for lk in self._lane_info(lane_id)[6] if lk[6] != "t"]
            if not links:
                break
            link = min(links, key=lambda lk: rank.get(lk[6], 3))
            nxt = self._api.lane.getEdgeID(link[0])
            if nxt in seen:
                break
            edges.append(nxt)
            seen.add(nxt)
            lane_id = link[0]
        return edges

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
    ) -> None:
        """Insert an obstacle vehicle (at the next step), front bumper at pos_m on lane `lane` of `edge`.

        It keeps speed_mps (SUMO still brakes it for a leader) and its lane (lane change mode 0); speed 0 =
        it stands there. From brake_at_s (simulation time, s) it decelerates at brake_decel_mps2 to a stop.
        Its route follows the lane's successors straight on. `index` names it "obstacle[index]" in errors.
        """
        self._require_open()
        key = f"obstacle[{index}]" if index is not None else f"obstacle[{obs_id!r}]"
        obs_id = self._new_vehicle_id(f"{key}.id", obs_id)
        edge = self._check_edge(f"{key}.edge", edge)
        lane, pos = self._check_lane_pos(key, edge, lane, pos_m, "pos")
        speed = _check_finite(f"{key}.speed", speed_mps, 0.0, 150.0, " m/s")
        length = _check_finite(f"{key}.length", length_m, 0.1, 50.0, " m")
        width = _check_finite(f"{key}.width", width_m, 0.1, 10.0, " m")
        if (brake_at_s is None) != (brake_decel_mps2 is None):
            raise ConfigError(f"{key}: brake_at_s and brake_decel_mps2 go together (got one of them)")
        brake = None
        if brake_at_s is not None:
            t_b = _check_finite(f"{key}.brake_at_s", brake_at_s, 0.0, None, " s")
            d_b = _check_finite(f"{key}.brake_decel_mps2", brake_decel_mps2, 0.1, 15.0, " m/s^2")
            brake = _Brake(t_b, d_b)
        with _Boundary(f" (inserting {key} {obs_id!r} on {edge}_{lane} at {pos:g} m)"):
            self._add_vehicle(
                obs_id,
                self._route_ahead(edge, lane),
                lane,
                pos,
                speed,
                length,
                width,
                brake.decel_mps2 if brake else None,
            )
            self._insert_at(obs_id, edge, lane, pos)
            self._api.vehicle.setSpeed(obs_id, speed)  # held until changed; speed 0 = stays put
        self._dims[obs_id] = (length, width)
        if brake is not None:
            self._obstacle_brakes[obs_id] = brake

    # ------------------------------------------------------------------ stepping
    @property
    def time_s(self) -> float:
        self._require_open()
        with _Boundary(""):
            return self._api.simulation.getTime()

    def step(self) -> None:
        """Advance SUMO by one step (step_length_s)."""
        self._require_open()
        with _Boundary(f" (SUMO step at t={self._api.simulation.getTime():g} s, net {self.net_file})"):
            self._apply_brakes()
            self._api.simulationStep()
        self.observe_step()

    def observe_step(self) -> None:
        """Bookkeeping after a SUMO step (arrivals, teleports); step() calls it, and in attach mode the
        plugin calls it after the owner's step."""
        with _Boundary(f" (after the SUMO step at t={self._api.simulation.getTime():g} s)"):
            sim = self._api.simulation
            arrived = sim.getArrivedIDList()
            if arrived:
                self._arrived.update(arrived)
                for vid in arrived:
                    self._dims.pop(vid, None)
                    self._obstacle_brakes.pop(vid, None)
            teleported = sim.getStartingTeleportIDList()
            if teleported:
                self._teleported.update(teleported)

    def _apply_brakes(self) -> None:
        if not self._obstacle_brakes:
            return
        t = self._api.simulation.getTime()
        on_road = set(self._api.vehicle.getIDList())
        for vid, b in self._obstacle_brakes.items():
            if t + 1e-9 < b.brake_at_s or vid not in on_road:
                continue
            if b.v0 is None:
                b.v0, b.t0 = self._api.vehicle.getSpeed(vid), t
            # speed at the end of this step: v0 - a (t + dt - t0); the vType's decel was raised to allow it
            v = max(0.0, b.v0 - b.decel_mps2 * (t + self.step_length_s - b.t0))
            self._api.vehicle.setSpeed(vid, v)

    # ------------------------------------------------------------------ ego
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
        if ego_id not in self._egos:
            raise ConfigError(f"push_ego: {ego_id!r} is not an ego of this world (add_ego it first)")
        if _is_number(length_m) and abs(length_m - self._dims[ego_id][0]) > 1e-6:
            raise ConfigError(
                f"push_ego.length_m: {length_m:g} m differs from the {self._dims[ego_id][0]:g} m the ego "
                f"{ego_id!r} was inserted with (add_ego length_m)"
            )
        for name, v in (
            ("x_cg", x_cg),
            ("y_cg", y_cg),
            ("psi_rad", psi_rad),
            ("speed_mps", speed_mps),
            ("cg_to_front_m", cg_to_front_m),
            ("length_m", length_m),
        ):
            if not _is_number(v) or not math.isfinite(v):
                raise ConfigError(f"push_ego.{name}: expected a finite number, got {v!r}")
        c, s = math.cos(psi_rad), math.sin(psi_rad)
        xf = x_cg + cg_to_front_m * c
        yf = y_cg + cg_to_front_m * s
        angle = sumo_angle_from_psi(psi_rad)
        with _Boundary(f" (moving the ego {ego_id!r} to front bumper ({xf:.2f}, {yf:.2f}), angle {angle:.1f} deg)"):
            self._api.vehicle.moveToXY(ego_id, "", -1, xf, yf, angle, EGO_KEEP_ROUTE)
            # setSpeed(-1) would hand the ego back to SUMO's driver: never pass a negative speed
            self._api.vehicle.setSpeed(ego_id, speed_mps if speed_mps > 0.0 else 0.0)

    def ego_reference(
        self, ego_id_or_route: str | Sequence[str], lane: int, *, max_spacing_m: float | None = 1.0
    ) -> RouteGeometry:
        """The lane centre line along the ego's route (an ego id given to add_ego, or a list of edges),
        lane index `lane` on each edge (clamped to the lanes the edge has), joined through the junctions'
        internal lanes into one polyline. See RouteGeometry.

        SUMO keeps a straight lane as its two end points; segments longer than max_spacing_m are split
        evenly (None: SUMO's own points only). Points are labelled with the lane of the segment they end,
        so segment i -> i+1 lies on lane lane_ids[i + 1]."""
        self._require_open()
        if max_spacing_m is not None:
            max_spacing_m = _check_finite("ego_reference.max_spacing_m", max_spacing_m, 0.01, None, " m")
        if isinstance(ego_id_or_route, str):
            if ego_id_or_route not in self._egos:
                raise ConfigError(
                    f"ego_reference: {ego_id_or_route!r} is not an ego of this world; pass its route edges"
                )
            edges = self._egos[ego_id_or_route]
        else:
            edges = self._check_route("ego.route", ego_id_or_route)
        if not isinstance(lane, (int, np.integer)) or isinstance(lane, bool) or lane < 0:
            raise ConfigError(f"ego.lane: expected a lane index >= 0, got {lane!r}")
        with _Boundary(f" (building the reference along {list(edges)})"):
            return self._build_reference(edges, int(lane), max_spacing_m)

    def _edge_widths(self, edge: str, lane: int) -> tuple[float, float]:
        """(left, right) from the centre of lane `lane` to the carriageway edges (drivable lanes only)."""
        n = self._n_lanes(edge)
        half = 0.5 * self._lane_info(f"{edge}_{lane}")[1]
        right = half
        for j in range(lane - 1, -1, -1):
            info = self._lane_info(f"{edge}_{j}")
            if not info[5]:
                break
            right += info[1]
        left = half
        for j in range(lane + 1, n):
            info = self._lane_info(f"{edge}_{j}")
            if not info[5]:
                break
            left += info[1]
        return left, right

    def _build_reference(self, edges: Sequence[str], lane: int, max_spacing_m: float | None) -> RouteGeometry:
        pts: list[tuple[float, float]] = []
        left: list[float] = []
        right: list[float] = []
        fric: list[float] = []
        vmax: list[float] = []
        ids: list[str] = []

        def append(p: tuple[float, float], lw: float, rw: float, mu: float, v: float, lid: str) -> None:
            if pts and math.hypot(p[0] - pts[-1][0], p[1] - pts[-1][1]) < _DUPLICATE_TOL_M:
                return
            pts.append((float(p[0]), float(p[1])))
            left.append(lw)
            right.append(rw)
            fric.append(mu)
            vmax.append(v)
            ids.append(lid)

        lane_ids = [f"{e}_{min(lane, self._n_lanes(e) - 1)}" for e in edges]
        for k, (edge, lane_id) in enumerate(zip(edges, lane_ids, strict=True)):
            shape, _w, _len, mu, v, _pax, links = self._lane_info(lane_id)
            lw, rw = self._edge_widths(edge, int(lane_id.rsplit("_", 1)[1]))
            for p in shape:
                append(p, lw, rw, mu, v, lane_id)
            if k + 1 == len(edges):
                break
            nxt_lane = lane_ids[k + 1]
            chain = self._internal_chain(links, edges[k + 1], nxt_lane)
            if not chain:
                continue  # no connection from this lane: the polyline jumps to the next lane's start
            lw2, rw2 = self._edge_widths(edges[k + 1], int(nxt_lane.rsplit("_", 1)[1]))
            ipts: list[tuple[tuple[float, float], str]] = []
            for via in chain:
                for p in self._lane_info(via)[0]:
                    ipts.append((p, via))
            # widths interpolated along the junction from the incoming to the outgoing lane
            d = [0.0]
            for (p, _), (q, _) in zip(ipts, ipts[1:], strict=False):
                d.append(d[-1] + math.hypot(q[0] - p[0], q[1] - p[1]))
            total = d[-1] if d[-1] > 0 else 1.0
            for (p, via), dist in zip(ipts, d, strict=True):
                u = dist / total
                vinfo = self._lane_info(via)
                append(p, lw + u * (lw2 - lw), rw + u * (rw2 - rw), vinfo[3], vinfo[4], via)

        keep = _forward_points(pts)
        if len(keep) < len(pts):
            pts, left, right, fric, vmax, ids = ([seq[i] for i in keep] for seq in (pts, left, right, fric, vmax, ids))
        xy = np.asarray(pts, dtype=float)
        if len(xy) < 2:
            raise ConfigError(f"ego.route: the route {list(edges)} has a centre line of fewer than 2 points")
        lw_a, rw_a, mu_a, v_a = (np.asarray(a, dtype=float) for a in (left, right, fric, vmax))
        if max_spacing_m is not None:
            seg = np.hypot(*np.diff(xy, axis=0).T)
            n_sub = np.maximum(1, np.ceil(seg / max_spacing_m - 1e-9).astype(int))
            if (n_sub > 1).any():
                # point j of segment i at fraction u = j / n_sub[i]; the segment's end point keeps its values
                seg_idx = np.repeat(np.arange(len(seg)), n_sub)
                u = np.concatenate([np.arange(1, k + 1) / k for k in n_sub])
                xy = np.vstack([xy[:1], xy[seg_idx] + u[:, None] * (xy[seg_idx + 1] - xy[seg_idx])])
                lw_a = np.concatenate([lw_a[:1], lw_a[seg_idx] + u * (lw_a[seg_idx + 1] - lw_a[seg_idx])])
                rw_a = np.concatenate([rw_a[:1], rw_a[seg_idx] + u * (rw_a[seg_idx + 1] - rw_a[seg_idx])])
                mu_a = np.concatenate([mu_a[:1], mu_a[seg_idx + 1]])
                v_a = np.concatenate([v_a[:1], v_a[seg_idx + 1]])
                ids = [ids[0]] + [ids[i + 1] for i in seg_idx]
        s = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))))
        return RouteGeometry(
            xy=xy,
            s=s,
            left_width_m=lw_a,
            right_width_m=rw_a,
            friction=mu_a,
            speed_limit_mps=v_a,
            lane_ids=tuple(ids),
            length_m=float(s[-1]),
        )

    def _internal_chain(self, links: tuple, next_edge: str, next_lane: str) -> list[str]:
        """Internal (junction) lanes from a lane's link to next_edge, preferring the one to next_lane."""
        cands = [lk for lk in links if self._api.lane.getEdgeID(lk[0]) == next_edge]
        if not cands:
            return []
        want = int(next_lane.rsplit("_", 1)[1])
        link = min(cands, key=lambda lk: abs(int(lk[0].rsplit("_", 1)[1]) - want))
        chain: list[str] = []
        via = link[4]
        while via and via.startswith(":") and len(chain) < 16:
            chain.append(via)
            nxt = self._lane_info(via)[6]
            via = nxt[0][0] if nxt else ""
            # internal lanes continue into further internal lanes (junctions with internal stop points)
        return chain

    # ------------------------------------------------------------------ observation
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
        ex = set(self._egos) if exclude is None else set(exclude)
        ex_x, ex_y = float(ego_xy[0]), float(ego_xy[1])
        r2 = float(range_m) ** 2
        V = self._api.vehicle
        dims = self._dims
        out: list[Obstacle] = []
        try:
            for vid in V.getIDList():
                if vid in ex:
                    continue
                x, y = V.getPosition(vid)
                if x < -1e9 or y < -1e9:  # INVALID_DOUBLE_VALUE while teleporting / not placed
                    continue
                d = dims.get(vid)
                if d is None:
                    d = dims[vid] = (V.getLength(vid), V.getWidth(vid))
                psi = math.radians(90.0 - V.getAngle(vid))
                half = 0.5 * d[0]
                cx = x - half * math.cos(psi)
                cy = y - half * math.sin(psi)
                if (cx - ex_x) ** 2 + (cy - ex_y) ** 2 > r2:
                    continue
                out.append(Obstacle(cx, cy, _wrap_pi(psi), V.getSpeed(vid), d[0], d[1], vid))
        except _SUMO_ERRORS as e:
            raise EcasError(f"{e} (reading obstacles at t={self._api.simulation.getTime():g} s)") from None
        return out

    def sumo_state(self, vid: str) -> SumoVehicleState:
        """SUMO's own view of a vehicle (front bumper, deg clockwise from north), for logs and checks."""
        self._require_open()
        V = self._api.vehicle
        with _Boundary(f" (reading vehicle {vid!r})"):
            x, y = V.getPosition(vid)
            return SumoVehicleState(
                x,
                y,
                V.getAngle(vid),
                V.getSpeed(vid),
                V.getLaneID(vid),
                V.getLanePosition(vid),
                V.getLength(vid),
                V.getWidth(vid),
            )

    def collisions(self) -> list[dict]:
        """SUMO's collisions of the last step (per lane; not a footprint check) as plain dicts."""
        self._require_open()
        with _Boundary(" (reading collisions)"):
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
        with _Boundary(""):
            return vid in self._api.vehicle.getIDList()

    def vehicle_ids(self) -> tuple[str, ...]:
        self._require_open()
        with _Boundary(""):
            return tuple(self._api.vehicle.getIDList())

    def arrived(self) -> set[str]:
        """Vehicles that reached the end of their route (since start)."""
        return set(self._arrived)

    def teleported(self) -> set[str]:
        """Vehicles SUMO teleported (jam, collision with action teleport) since start."""
        return set(self._teleported)

    @property
    def egos(self) -> tuple[str, ...]:
        return tuple(self._egos)

    # ------------------------------------------------------------------ fault injection (hardening, issue 7)
    def remove_vehicle(self, vid: str) -> bool:
        """Take a vehicle (an obstacle, a SUMO vehicle or an ego) off the road now, as SUMO does when a
        vehicle arrives (reason "arrived"). False if it is not on the road (or still pending)."""
        self._require_open()
        with _Boundary(f" (removing vehicle {vid!r})"):
            if vid not in self._api.vehicle.getIDList():
                return False
            self._api.vehicle.remove(vid, 2)  # libsumo.constants.REMOVE_ARRIVED (a TraCI connection has no .constants)
        self._dims.pop(vid, None)
        self._obstacle_brakes.pop(vid, None)
        return True

    @property
    def end_time_s(self) -> float | None:
        """SUMO's --end (s), or None when the simulation has no end time."""
        self._require_open()
        with _Boundary(""):
            end = self._api.simulation.getEndTime()
        return float(end) if end >= 0 else None
