"""Case `bad_input`: each malformed scenario, network, route file, sweep, command-line value or CAN log
gives exit code 2 and one `error:` line naming the file (and the key) as the user gave it, no traceback;
every input is tried twice, its paths once as given and once in the other form (relative to the working
directory / absolute). The plugin API's bad uses (before SUMO runs, after it closed, a bus that cannot
open) raise a ConfigError with a clear message instead."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, NamedTuple

from ecas.ego_controller.errors import ConfigError
from ecas.sumo_nets import data_path

from .common import DEFAULT, CaseResult, cli

BASE_SCENARIO = """[sumo]
net = "curve_r750.net.xml"
[ego]
route = ["e0", "e1", "e2"]
lane = 0
depart_pos = 20.0
speed_kmh = 80.0
[run]
duration = 1.0
"""


class BadInput(NamedTuple):
    case: str
    path: Path  # the file the error line must name
    args: list[str]  # ecas arguments
    expect: str  # text the error line must contain
    prefix: str | None = None  # what the error line starts with (after "error: "); default: the path
    whole: bool = False  # the error line is exactly "error: " + prefix (nothing after it, e.g. no unit dash)


def bad_inputs(tmp: Path) -> list[BadInput]:
    """The malformed inputs, written under tmp."""
    net_src = data_path("curve_r750.net.xml").read_text()
    cases: list[BadInput] = []

    def scen(name: str, text: str, net: str | None = net_src, routes: dict[str, str] | None = None) -> Path:
        d = tmp / name
        d.mkdir(parents=True, exist_ok=True)
        if net is not None:
            (d / "curve_r750.net.xml").write_text(net)
        for fname, content in (routes or {}).items():
            (d / fname).write_text(content)
        p = d / "s.toml"
        p.write_text(text)
        return p

    def add(name: str, text: str, expect: str, net: str | None = net_src, routes: dict[str, str] | None = None) -> None:
        p = scen(name, text, net, routes)
        args = ["run", str(p), "--out", str(tmp / name / "out"), "--no-plots", "--can", "none"]
        cases.append(BadInput(name, p, args, expect))

    cases.append(BadInput("missing_scenario", tmp / "absent.toml", ["run", str(tmp / "absent.toml")], "file not found"))
    unreadable = scen("unreadable", BASE_SCENARIO)
    unreadable.chmod(0)
    if os.access(unreadable, os.R_OK):  # root reads anything: a directory in its place is unreadable for all
        unreadable.unlink()
        unreadable.mkdir()
    cases.append(BadInput("unreadable_scenario", unreadable, ["run", str(unreadable)], "cannot read"))
    add("toml_syntax", "[sumo\nnet = 1\n", "TOML syntax error")
    add("unknown_key", BASE_SCENARIO.replace("lane = 0", "lnae = 0"), 'ego.lnae: unknown key (did you mean "lane"?)')
    add(
        "wrong_type",
        BASE_SCENARIO.replace("speed_kmh = 80.0", 'speed_kmh = "fast"'),
        "ego.speed_kmh: expected a number",
    )
    add("out_of_range", BASE_SCENARIO + "[road]\nfriction = 2.0\n", "road.friction: 2.0 is out of range")
    add("net_missing", BASE_SCENARIO.replace("curve_r750.net.xml", "absent.net.xml"), "sumo.net: file")
    add("net_truncated", BASE_SCENARIO, "not a complete, well-formed XML", net=net_src[: len(net_src) // 2])
    add("net_not_xml", BASE_SCENARIO, "not a complete, well-formed XML", net="this is not xml\n")
    add("net_not_sumo", BASE_SCENARIO, "not a SUMO network", net="<routes></routes>\n")
    add("route_not_connected", BASE_SCENARIO.replace('["e0", "e1", "e2"]', '["e0", "e2"]'), "are not connected")
    add("lane_out_of_range", BASE_SCENARIO.replace("lane = 0", "lane = 5"), "ego.lane")
    add("obstacle_beyond_lane_end", BASE_SCENARIO + '[[obstacle]]\nedge = "e1"\npos = 500.0\n', "obstacle[0].pos")
    add(
        "route_file_missing",
        BASE_SCENARIO.replace('net = "curve_r750.net.xml"', 'net = "curve_r750.net.xml"\nroutes = "absent.rou.xml"'),
        "sumo.routes: file",
    )
    add(
        "route_file_empty",
        BASE_SCENARIO.replace('net = "curve_r750.net.xml"', 'net = "curve_r750.net.xml"\nroutes = "empty.rou.xml"'),
        "is empty",
        routes={"empty.rou.xml": ""},
    )
    add(
        "fault_key_out_of_range",
        BASE_SCENARIO.replace("speed_kmh = 80.0", "speed_kmh = 80.0\nremove_at_s = -1.0"),
        "ego.remove_at_s: -1.0 s is out of range",
    )
    add(
        "obstacle_on_the_ego",
        BASE_SCENARIO + '[[obstacle]]\nedge = "e0"\nlane = 0\npos = 21.0\n',
        "obstacle[0]: overlaps the footprint of ego 'ego' at the start",
    )
    a_file = tmp / "out_is_a_file"
    a_file.write_text("")
    cases.append(
        BadInput(
            "out_names_a_file",
            a_file,
            ["run", str(scen("out_file", BASE_SCENARIO)), "--out", str(a_file), "--can", "none"],
            "exists and is not a directory",
            prefix=f"--out {a_file}",
        )
    )
    for name, text in (("garbage.asc", "garbage garbage\nmore garbage\n"), ("empty.asc", "")):
        log = tmp / "can" / name
        log.parent.mkdir(parents=True, exist_ok=True)
        log.write_text(text)
        cases.append(BadInput(f"can_log_{name.split('.')[0]}", log, ["can", "decode", str(log)], "not"))
    cases.append(
        BadInput(
            "can_fault_out_of_range",
            tmp,
            ["run", str(scen("can_fault", BASE_SCENARIO)), "--out", str(tmp / "cf"), "--can-fault", "drop=1.5"],
            "",
            prefix="--can-fault: drop: 1.5 is outside the allowed range [0.0, 1.0]",
            whole=True,
        )
    )
    sweep = tmp / "sweep" / "sweep.toml"
    sweep.parent.mkdir(parents=True, exist_ok=True)
    sweep.write_text(f'base = "{DEFAULT}"\n[axes]\n"ego.sped_kmh" = [60.0]\n')
    cases.append(
        BadInput(
            "malformed_sweep",
            sweep,
            ["sweep", str(sweep), "--out", str(tmp / "sweep" / "out")],
            'unknown key (did you mean "speed_kmh"?)',
        )
    )
    return cases


def _other_form(tmp: Path) -> Path:
    """tmp as a path relative to the working directory if it is absolute, else absolute."""
    return Path(os.path.relpath(tmp)) if tmp.is_absolute() else tmp.resolve()


def _moved(b: BadInput, old: str, new: str) -> BadInput:
    """The same input with the directory `old` written as `new` in every path."""

    def mv(x: str) -> str:
        return new + x[len(old) :] if x.startswith(old) else x

    return b._replace(
        path=Path(mv(str(b.path))),
        args=[mv(a) for a in b.args],
        prefix=None if b.prefix is None else b.prefix.replace(old, new),
    )


def api_misuses(tmp: Path) -> list[dict[str, Any]]:
    """The plugin API's bad uses, each must raise ConfigError with the expected text (run last: they start
    and close libsumo in this process, moving no vehicle)."""
    from ecas.bridge import EgoPlugin
    from ecas.bridge.sumo import SumoWorld

    rows = []

    def expect(case: str, fn, text: str) -> None:
        try:
            fn()
            got, good = "no error", False
        except ConfigError as exc:
            got, good = str(exc), text in str(exc)
        except Exception as exc:  # the wrong kind of error
            got, good = f"{type(exc).__name__}: {exc}", False
        rows.append({"case": case, "exit": "ConfigError" if good else "-", "error": got[:200], "holds": good})

    net = str(data_path("curve_r750.net.xml"))
    with SumoWorld(net) as sw:  # the SUMO API module as a plugin's user holds it (libsumo), then no simulation
        api = sw.api
    expect("plugin_before_sumo", lambda: EgoPlugin(api, "veh"), "the SUMO simulation is not running")
    expect(
        "plugin_can_bus_missing",
        lambda: EgoPlugin(api, "veh", can="socketcan:ecasnone0"),
        "can: socketcan:ecasnone0: network interface 'ecasnone0' not found",
    )
    api.start(["sumo", "-n", net, "--no-step-log", "true"])
    plugin = EgoPlugin(api, "veh")
    plugin.step()
    api.close()
    expect("plugin_step_after_close", plugin.step, "the SUMO simulation is not running (closed?)")
    return rows


def case_bad_input(out: str) -> CaseResult:
    tmp = Path(out)
    rows: list[dict[str, Any]] = []
    ok = 0
    inputs = bad_inputs(tmp)
    other = str(_other_form(tmp))
    for form, items in (("as given", inputs), ("other form", [_moved(b, str(tmp), other) for b in inputs])):
        for name, path, args, expect, prefix, whole in items:
            rc, _, err = cli(args)
            lines = [ln for ln in err.splitlines() if ln.strip()]
            head = f"error: {prefix if prefix is not None else path}"
            good = (
                rc == 2
                and len(lines) == 1
                and lines[0].startswith(head)
                and (lines[0] == head if whole else expect in lines[0])
                and "Traceback" not in err
            )
            ok += good
            rows.append({"case": f"{name} ({form})", "exit": rc, "error": lines[0] if lines else "", "holds": good})
    api = api_misuses(tmp)
    ok += sum(r["holds"] for r in api)
    rows += api
    bad = [r["case"] for r in rows if not r["holds"]]
    return {
        "injected": len(rows),
        "detected": ok,
        "holds": not bad,
        "outcome": "exit 2 and one error line naming the file and key as given (both path forms), each; the "
        "plugin's misuses a ConfigError"
        if not bad
        else f"wrong answer for: {', '.join(bad)}",
        "details": {"cases": rows},
    }
