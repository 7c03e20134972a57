"""Scenario files (TOML): typed, validated, unknown keys rejected with the nearest valid key.

Every error is a ConfigError `<file>: <key>: <what is wrong and what is allowed>`. The ranges that other
inputs share (friction, a vehicle's size, speed and braking) are the Limit constants of
ecas.ego_controller.params, the planner's horizon and time gap are MPCParams' field ranges; the rest
are the scenario's own.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.params import (
    BRAKE_DECEL_MPS2,
    FRICTION,
    VEHICLE_LENGTH_M,
    VEHICLE_SPEED_KMH,
    VEHICLE_WIDTH_M,
    EstimationParams,
    Limit,
    MPCParams,
    nearest,
)
from ecas.sumo_nets import data_path

DEFAULT_SCENARIO = data_path("scenarios", "paper_r750_stopped.toml")


@dataclass(frozen=True)
class ObstacleSpec:
    edge: str
    lane: int = 0
    pos: float = 0.0
    speed_kmh: float = 0.0
    length: float = 4.5
    width: float = 1.8
    brake_at_s: float | None = None
    brake_decel_mps2: float | None = None
    appear_at_s: float | None = None  # fault injection: inserted at this time (s), not at the start
    remove_at_s: float | None = None  # fault injection: removed from SUMO at this time (s)
    change_lane_at_s: float | None = None  # a scripted lane change (a cut-in): at this time (s) ...
    change_to_lane: int | None = None  # ... to this lane index of its edge (SUMO's --lanechange.duration: how long)


@dataclass(frozen=True)
class EgoSpec:
    """One ego: inserted by ECAS (route given) or a vehicle of the user's routes taken over when it
    departs (id only: take_over)."""

    id: str = "ego"
    route: tuple[str, ...] = ()
    lane: int = 0
    depart_pos: float = 20.0
    speed_kmh: float = 80.0
    remove_at_s: float | None = None  # fault injection: SUMO removes the ego at this time (s)

    @property
    def take_over(self) -> bool:
        return not self.route


@dataclass(frozen=True)
class Scenario:
    path: Path  # resolved
    net: Path | None
    routes: tuple[Path, ...] = ()
    config: Path | None = None  # a user's .sumocfg (then net/routes come from it)
    egos: tuple[EgoSpec, ...] = ()
    sumo_options: tuple[str, ...] = ()
    seed: int = 42
    perception_range_m: float = 200.0
    ego_id: str = "ego"
    ego_route: tuple[str, ...] = ()
    ego_lane: int = 0
    ego_depart_pos: float = 20.0
    ego_speed_kmh: float = 80.0
    obstacles: tuple[ObstacleSpec, ...] = ()
    friction: float | None = None
    planner: str = "nominal"
    solver: str = "osqp"
    torque_vectoring: bool = True
    horizon: int = 14
    t_gap_s: float | None = None
    duration_s: float = 20.0
    duration_given: bool = False  # [run] duration was set (else: 20 s, or in plugin mode the sumocfg's end)
    extra: dict = field(default_factory=dict)
    # [mpc]: planner settings (ecas.ego_controller.params.MPCParams fields), validated at load; None: the defaults
    mpc: MPCParams | None = None
    source: str = ""  # the scenario's path as the user gave it: every error line names it so
    files: tuple[tuple[str, str, str], ...] = ()  # (resolved path, key, value as written) of its files

    def error(self, exc: ConfigError) -> ConfigError:
        """exc as a scenario error: `<source>: <key>: ...`, a message about one of its files (which names
        the resolved path) rewritten to name the key and the file as written in the scenario."""
        msg = str(exc)
        for resolved, key, value in self.files:
            if msg.startswith(resolved + ":"):
                msg = f"{key}: {value}{msg[len(resolved) :]}"
                break
        src = self.source or str(self.path)
        return ConfigError(msg if msg.startswith(src + ":") else f"{src}: {msg}")

    # [estimation]: what the controller believes of the road (EstimationParams fields: mu_scale, a misjudged
    # friction), validated at load; None: the defaults
    estimation: EstimationParams | None = None

    def mpc_params(self) -> MPCParams:
        """The planner settings: [mpc] (or the defaults) with [controller] horizon / t_gap_s over them."""
        base = self.mpc if self.mpc is not None else MPCParams()
        return base.with_(horizon=self.horizon, **({"t_gap_s": self.t_gap_s} if self.t_gap_s is not None else {}))


Check = Callable[[Any], str | None]  # a key's check: its value -> error text, or None when it is valid


def _num(limit: Limit) -> Check:
    unit = f" {limit.unit}" if limit.unit else ""
    lo, hi, lo_open = limit.lo, limit.hi, limit.lo_open

    def check(v: Any) -> str | None:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            return f"expected a number, got {v!r}"
        if lo is not None and (v <= lo if lo_open else v < lo):
            return f"{v}{unit} is out of range: must be {'>' if lo_open else '>='} {lo:g}{unit}"
        if hi is not None and v > hi:
            return f"{v}{unit} is out of range: must be <= {hi:g}{unit}"
        return None

    return check


def _mpc_range(name: str) -> Limit:
    """The range of an MPCParams field, for the [controller] key that sets it."""
    meta = next(f.metadata for f in fields(MPCParams) if f.name == name)
    return Limit(meta["lo"], meta["hi"], meta["unit"], meta["lo_open"])


def _int(limit: Limit) -> Check:
    lo, hi = limit.lo, limit.hi

    def check(v: Any) -> str | None:
        if isinstance(v, bool) or not isinstance(v, int):
            return f"expected an integer, got {v!r}"
        if lo is not None and v < lo:
            return f"{v} is out of range: must be >= {lo:g}"
        if hi is not None and v > hi:
            return f"{v} is out of range: must be <= {hi:g}"
        return None

    return check


def _str(choices: Sequence[str] | None = None) -> Check:
    def check(v: Any) -> str | None:
        if not isinstance(v, str):
            return f"expected a string, got {v!r}"
        if choices and v not in choices:
            return f"{v!r} is not one of: {', '.join(choices)}{nearest(v, choices)}"
        return None

    return check


def _bool(v: Any) -> str | None:
    return None if isinstance(v, bool) else f"expected true or false, got {v!r}"


def _str_list(v: Any) -> str | None:
    if isinstance(v, str):
        return None
    if not isinstance(v, list) or not all(isinstance(x, str) for x in v):
        return f"expected a list of strings, got {v!r}"
    return None


# the scenario's own ranges (the shared ones are imported above)
_INDEX = Limit(0, None)  # a lane index, a seed
_TIME_S = Limit(0.0, None, "s")  # a simulation time from the start
_POSITION_M = Limit(0.0, None, "m")  # a position along an edge (the lane length is checked in SUMO)

SCHEMA: dict[str, dict[str, Check]] = {
    "sumo": {
        "net": _str(),
        "routes": _str_list,
        "options": _str_list,
        "seed": _int(_INDEX),
        "perception_range_m": _num(Limit(0.0, 5000.0, "m", lo_open=True)),
        "config": _str(),
    },
    "ego": {
        "id": _str(),
        "route": _str_list,
        "lane": _int(_INDEX),
        "depart_pos": _num(_POSITION_M),
        "speed_kmh": _num(VEHICLE_SPEED_KMH),
        "remove_at_s": _num(_TIME_S),
    },
    "obstacle": {
        "edge": _str(),
        "lane": _int(_INDEX),
        "pos": _num(_POSITION_M),
        "speed_kmh": _num(VEHICLE_SPEED_KMH),
        "length": _num(VEHICLE_LENGTH_M),
        "width": _num(VEHICLE_WIDTH_M),
        "brake_at_s": _num(_TIME_S),
        "brake_decel_mps2": _num(BRAKE_DECEL_MPS2),
        "appear_at_s": _num(_TIME_S),
        "remove_at_s": _num(_TIME_S),
        "change_lane_at_s": _num(_TIME_S),
        "change_to_lane": _int(_INDEX),
    },
    "road": {"friction": _num(FRICTION)},
    "controller": {
        "planner": _str(("nominal", "offset_free", "robust")),
        "solver": _str(("osqp", "piqp")),
        "torque_vectoring": _bool,
        "horizon": _int(_mpc_range("horizon")),
        "t_gap_s": _num(_mpc_range("t_gap_s")),
    },
    "run": {"duration": _num(Limit(0.0, 86400.0, "s", lo_open=True))},
    "mpc": {},  # any MPCParams field, checked by MPCParams.from_dict
    "estimation": {},  # any EstimationParams field, checked by EstimationParams.from_dict
}


def _check_table(src: str, name: str, table: Any, keys: dict[str, Check]) -> dict:
    if not isinstance(table, dict):
        raise ConfigError(f"{src}: {name}: expected a table, got {table!r}")
    for key, value in table.items():
        if key not in keys:
            raise ConfigError(f"{src}: {name}.{key}: unknown key{nearest(key, keys)}; allowed: {', '.join(keys)}")
        err = keys[key](value)
        if err:
            raise ConfigError(f"{src}: {name}.{key}: {err}")
    return table


def _resolve(src_dir: Path, src: str, key: str, value: str) -> Path:
    p = (src_dir / value).resolve()
    if not p.exists():
        raise ConfigError(f"{src}: {key}: file {value!r} not found (looked at {p})")
    if not p.is_file():
        raise ConfigError(f"{src}: {key}: {p} is not a file")
    return p


def load_scenario(path: str | Path, overrides: dict | None = None) -> Scenario:
    """Read and validate a scenario file. overrides: dotted keys -> values (e.g. CLI flags or a sweep); a
    key of a list of tables names one by index, "obstacle[1].pos" (without: the first), and
    "obstacle.count" keeps the first n obstacles (applied after the others)."""
    path = Path(path)
    src = str(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise ConfigError(f"{src}: file not found") from None
    except OSError as exc:
        raise ConfigError(f"{src}: cannot read the file ({exc.strerror})") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{src}: TOML syntax error: {exc}") from None
    for dotted, value in sorted((overrides or {}).items(), key=lambda kv: kv[0] == "obstacle.count"):
        sec, _, key = dotted.partition(".")
        if dotted == "obstacle.count":  # keep the first `value` obstacles (a sweep over how many there are)
            obs = data.get("obstacle", [])
            obs = [obs] if isinstance(obs, dict) else obs
            if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= len(obs):
                raise ConfigError(f"{src}: obstacle.count: expected an integer 0..{len(obs)}, got {value!r}")
            data["obstacle"] = obs[:value]
            continue
        index = 0
        if sec.endswith("]") and "[" in sec:  # obstacle[2].pos: the third [[obstacle]] table
            sec, _, idx = sec[:-1].partition("[")
            if not idx.isdigit():
                raise ConfigError(f"{src}: {dotted}: expected an index such as {sec}[1].{key}")
            index = int(idx)
        table = data.setdefault(sec, {})
        if isinstance(table, list):  # [[ego]] / [[obstacle]]: the override applies to the first one (or [index])
            if not table:
                table.append({})
            if index >= len(table):
                raise ConfigError(
                    f"{src}: {dotted}: there are {len(table)} [[{sec}]] tables (index 0..{len(table) - 1})"
                )
            table = table[index]
        elif index:
            raise ConfigError(f"{src}: {dotted}: [{sec}] is one table, not a list")
        table[key] = value
    for sec in data:
        if sec not in SCHEMA:
            raise ConfigError(f"{src}: {sec}: unknown section{nearest(sec, SCHEMA)}; allowed: {', '.join(SCHEMA)}")
    sumo = _check_table(src, "sumo", data.get("sumo", {}), SCHEMA["sumo"])
    ego_raw = data.get("ego", {})
    ego_tables = ego_raw if isinstance(ego_raw, list) else [ego_raw]
    if not ego_tables:
        raise ConfigError(f"{src}: ego: missing (an [ego] table, or [[ego]] tables)")
    multi = isinstance(ego_raw, list)
    egos = []
    for i, et in enumerate(ego_tables):
        name = f"ego[{i}]" if multi else "ego"
        et = _check_table(src, name, et, SCHEMA["ego"])
        route = et.get("route")
        route = [route] if isinstance(route, str) else (route or [])
        if not route and "id" not in et:
            raise ConfigError(
                f"{src}: {name}.route: missing or empty (the edges the ego drives, in order), or "
                f"give {name}.id to take over a vehicle of the user's routes"
            )
        egos.append(
            EgoSpec(
                et.get("id", "ego" if not multi else f"ego{i}"),
                tuple(route),
                et.get("lane", 0),
                float(et.get("depart_pos", 20.0)),
                float(et.get("speed_kmh", 80.0)),
                et.get("remove_at_s"),
            )
        )
    ids = [e.id for e in egos]
    if len(set(ids)) != len(ids):
        raise ConfigError(f"{src}: ego: two egos have the same id ({', '.join(ids)})")
    ego = ego_tables[0]
    obs_raw = data.get("obstacle", [])
    if isinstance(obs_raw, dict):
        obs_raw = [obs_raw]
    if not isinstance(obs_raw, list):
        raise ConfigError(f"{src}: obstacle: expected [[obstacle]] tables")
    obstacles = []
    for i, t in enumerate(obs_raw):
        t = _check_table(src, f"obstacle[{i}]", t, SCHEMA["obstacle"])
        if "edge" not in t:
            raise ConfigError(f"{src}: obstacle[{i}].edge: missing (the edge the obstacle starts on)")
        if t.get("remove_at_s") is not None and t["remove_at_s"] <= t.get("appear_at_s", -1.0):
            raise ConfigError(f"{src}: obstacle[{i}].remove_at_s: {t['remove_at_s']} s must be after appear_at_s")
        if ("change_lane_at_s" in t) != ("change_to_lane" in t):
            raise ConfigError(
                f"{src}: obstacle[{i}].change_lane_at_s: change_lane_at_s and change_to_lane go together (got one)"
            )
        obstacles.append(ObstacleSpec(**t))
    road = _check_table(src, "road", data.get("road", {}), SCHEMA["road"])
    ctrl = _check_table(src, "controller", data.get("controller", {}), SCHEMA["controller"])
    run = _check_table(src, "run", data.get("run", {}), SCHEMA["run"])
    mpc = None
    if "mpc" in data:
        if not isinstance(data["mpc"], dict):
            raise ConfigError(f"{src}: mpc: expected a table, got {data['mpc']!r}")
        for key in ("horizon", "t_gap_s"):
            if key in data["mpc"] and key in ctrl:
                raise ConfigError(f"{src}: mpc.{key}: also given as controller.{key}; give it once")
        mpc = MPCParams.from_dict(data["mpc"], where=f"{src}: mpc")
    estimation = None
    if "estimation" in data:
        if not isinstance(data["estimation"], dict):
            raise ConfigError(f"{src}: estimation: expected a table, got {data['estimation']!r}")
        estimation = EstimationParams.from_dict(data["estimation"], where=f"{src}: estimation")
    base = path.resolve().parent
    if "config" in sumo and ("net" in sumo or "routes" in sumo):
        raise ConfigError(f"{src}: sumo.config: give either a .sumocfg (config) or net/routes, not both")
    if "config" not in sumo and "net" not in sumo:
        raise ConfigError(
            f"{src}: sumo.net: missing (the SUMO network file, relative to the scenario, or sumo.config: a .sumocfg)"
        )
    config = _resolve(base, src, "sumo.config", sumo["config"]) if "config" in sumo else None
    net = _resolve(base, src, "sumo.net", sumo["net"]) if "net" in sumo else None
    routes = sumo.get("routes", [])
    routes = [routes] if isinstance(routes, str) else routes
    route_paths = tuple(_resolve(base, src, "sumo.routes", r) for r in routes)
    files = [(str(config), "sumo.config", sumo["config"])] if config is not None else []
    files += [(str(net), "sumo.net", sumo["net"])] if net is not None else []
    files += [(str(rp), "sumo.routes", r) for rp, r in zip(route_paths, routes, strict=True)]
    for rp in route_paths:
        if rp.stat().st_size == 0:
            raise ConfigError(f"{src}: sumo.routes: {rp.name} is empty")
    del ego
    e0 = egos[0]
    opts = sumo.get("options", [])
    return Scenario(
        path=path.resolve(),
        net=net,
        routes=route_paths,
        config=config,
        egos=tuple(egos),
        sumo_options=tuple([opts] if isinstance(opts, str) else opts),
        seed=sumo.get("seed", 42),
        perception_range_m=float(sumo.get("perception_range_m", 200.0)),
        ego_id=e0.id,
        ego_route=e0.route,
        ego_lane=e0.lane,
        ego_depart_pos=e0.depart_pos,
        ego_speed_kmh=e0.speed_kmh,
        obstacles=tuple(obstacles),
        friction=road.get("friction"),
        planner=ctrl.get("planner", "nominal"),
        solver=ctrl.get("solver", "osqp"),
        torque_vectoring=ctrl.get("torque_vectoring", True),
        horizon=ctrl.get("horizon", mpc.horizon if mpc is not None else 14),
        t_gap_s=ctrl.get("t_gap_s"),
        duration_s=float(run.get("duration", 20.0)),
        duration_given="duration" in run,
        mpc=mpc,
        source=src,
        files=tuple(files),
        estimation=estimation,
    )
