"""Case `bad_input`: each malformed scenario, network, route file or sweep gives exit code 2 and one
`error:` line naming the file (and the key), no traceback."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, NamedTuple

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


def case_bad_input(out: str) -> CaseResult:
    tmp = Path(out)
    rows: list[dict[str, Any]] = []
    ok = 0
    for name, path, args, expect in bad_inputs(tmp):
        rc, _, err = cli(args)
        lines = [ln for ln in err.splitlines() if ln.strip()]
        good = (
            rc == 2
            and len(lines) == 1
            and lines[0].startswith(f"error: {path}")
            and expect in lines[0]
            and "Traceback" not in err
        )
        ok += good
        rows.append({"case": name, "exit": rc, "error": lines[0] if lines else "", "holds": good})
    bad = [r["case"] for r in rows if not r["holds"]]
    return {
        "injected": len(rows),
        "detected": ok,
        "holds": not bad,
        "outcome": "exit 2 and one error line naming the file and key, each"
        if not bad
        else f"wrong answer for: {', '.join(bad)}",
        "details": {"cases": rows},
    }
