"""SUMO's inputs as ECAS checks them before libsumo sees them.

The command-line options SumoWorld sets from its own arguments and the defaults it adds; the XML
pre-validation of networks, route files and .sumocfg files (libsumo can crash the whole process on a
truncated network); and the number and id checks of the arguments, whose errors name the key.
"""

from __future__ import annotations

import gzip
import math
import os
import xml.etree.ElementTree as ET

import numpy as np

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.params import Limit

COLLISION_ACTIONS = ("none", "warn", "teleport", "remove")

# Options the constructor sets from its own arguments: giving them in extra_options is an error
# (two values for one option make libsumo refuse to start, with a useless message).
OWNED_OPTIONS = {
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
DEFAULT_OPTIONS: tuple[tuple[str, str], ...] = (
    ("--collision.check-junctions", "true"),
    ("--no-step-log", "true"),
    # A stopped obstacle (setSpeed 0) otherwise teleports away after 300 s as "jam", and so does a
    # follower queued behind it; scenarios want them to stay.
    ("--time-to-teleport", "-1"),
    # SUMO's sublane model: its collision check and its drivers see the ego's lateral position, not only
    # the one lane SUMO maps it to (docs/hardening.md: the measured cost and what it changes)
    ("--lateral-resolution", "0.8"),
)
# A default left out when the user's options name one of these: SUMO takes only one of the two lane-change
# models (the sublane model, or lanechange.duration's continuous lane change without sublanes).
DEFAULT_EXCLUDED_BY: dict[str, tuple[str, ...]] = {"--lateral-resolution": ("--lanechange.duration",)}


def option_name(token: str) -> str:
    """The option a command-line token names: "--seed=3" -> "--seed"."""
    return token.split("=", 1)[0]


def is_number(v: object) -> bool:
    """A real number (numpy scalars included), not a bool."""
    return isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool)


def check_finite(key: str, v: object, lo: float | None = None, hi: float | None = None, unit: str = "") -> float:
    """float(v) if it is a finite number in [lo, hi], else ConfigError naming key (unit with its space)."""
    if not is_number(v) or not math.isfinite(float(v)):  # type: ignore[arg-type]
        raise ConfigError(f"{key}: expected a finite number, got {v!r}")
    f = float(v)  # type: ignore[arg-type]
    if (lo is not None and f < lo) or (hi is not None and f > hi):
        lo_s = "-inf" if lo is None else f"{lo:g}"
        hi_s = "inf" if hi is None else f"{hi:g}"
        raise ConfigError(f"{key}: {f:g}{unit} is outside [{lo_s}, {hi_s}]{unit}")
    return f


def check_limit(limit: Limit, key: str, v: object) -> float:
    """limit.check(key, v), with numpy integer and non-double scalars taken as the numbers they are."""
    if isinstance(v, (np.integer, np.floating)) and not isinstance(v, float):
        v = float(v)
    return limit.check(key, v)


def check_id(key: str, v: object) -> str:
    """A SUMO id: a non-empty string without whitespace."""
    if not isinstance(v, str) or not v or any(c.isspace() for c in v):
        raise ConfigError(f"{key}: expected a non-empty id without whitespace, got {v!r}")
    return v


def validate_xml(path: str, expected_roots: tuple[str, ...], what: str) -> None:
    """Parse the whole file before libsumo sees it (libsumo can crash the process on a broken net).

    Raises ConfigError "<path>: ..." for a missing, unreadable, non-XML, truncated or wrong-kind file.
    """
    if not os.path.isfile(path):
        raise ConfigError(f"{path}: {what} file not found")
    try:
        with open(path, "rb") as fh:
            magic = fh.read(2)
        root_tag = None
        n_edges = 0
        with gzip.open(path, "rb") if magic == b"\x1f\x8b" else open(path, "rb") as fh:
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
        value = elem.get("value")
        if elem.tag in out and value:
            out[elem.tag] = [os.path.join(base, v.strip()) for v in value.split(",") if v.strip()]
    if not out["net-file"]:
        raise ConfigError(f"{path}: net-file: the configuration names no network")
    validate_xml(out["net-file"][0], ("net",), "network")
    for r in out["route-files"]:
        validate_xml(r, ("routes",), "route")
    for a in out["additional-files"]:
        validate_xml(a, ("additional", "routes"), "additional")
    return out
