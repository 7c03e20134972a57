"""Write osm_motorway.osm.xml: a hand-made OpenStreetMap extract of a dual-carriageway motorway.

What real OSM motorways look like to netconvert, on ~3 km: each carriageway is its own one-way way
(highway=motorway, lanes=2, maxspeed=120), mapped as a polyline with a vertex every ~30 m whose bends are
~2 deg in the curves (R ~ 860 m), with two sloppy vertices of 6 and 10 deg; the two carriageways are
mapped independently (vertices not side by side, a few cm of jitter). Eastbound, a deceleration lane
makes the way lanes=3 for 300 m before an off-ramp (highway=motorway_link) leaves to the right
(2 -> 3 -> 2). Both carriageways cross a 300 m bridge (bridge=yes, layer=1) whose nodes carry their
elevation (ele, up to 7 m, 3.5 % approach grades). A service road with access=delivery branches off
eastbound. The file is deterministic (fixed seed); rerun this script to rewrite it.

Usage: python gen_osm_motorway.py   (writes osm_motorway.osm.xml beside it)
"""

from __future__ import annotations

import math
import random
from pathlib import Path
from xml.sax.saxutils import quoteattr

LAT0, LON0 = 48.10, 11.50  # somewhere in Bavaria; netconvert projects to UTM
M_PER_DEG_LAT = 111_320.0
HALF_SEPARATION_M = 8.0  # carriageway centre line to the motorway axis
VERTEX_SPACING_M = 30.0
# the axis: (length [m], curvature [1/m]) pieces, and corners (s [m], bend [deg]) of a sloppy mapping
R_CURVE = VERTEX_SPACING_M / math.radians(2.0)  # 2 deg per 30 m vertex
PIECES = [
    (350.0, 0.0),
    (450.0, 1.0 / R_CURVE),
    (300.0, 0.0),
    (500.0, -1.0 / R_CURVE),
    (400.0, 0.0),
    (360.0, 1.0 / R_CURVE),
    (740.0, 0.0),
]
CORNERS = {1050.0: 6.0, 1950.0: -10.0}
BRIDGE = (1250.0, 1550.0)  # s range of the bridge (both carriageways)
BRIDGE_ELE_M = 7.0
GRADE = 0.035
DECEL = (2250.0, 2550.0)  # eastbound lanes=3; the off-ramp leaves at its end
SERVICE_AT = 700.0  # eastbound: the delivery-only service road branches off here


def axis(ds: float = 1.0) -> list[tuple[float, float, float, float]]:
    """(s, x, y, heading) of the motorway axis every ds metres, corners included as heading jumps."""
    out = [(0.0, 0.0, 0.0, 0.0)]
    s, x, y, h = 0.0, 0.0, 0.0, 0.0
    corners = sorted(CORNERS.items())
    for length, kappa in PIECES:
        end = s + length
        while s < end - 1e-9:
            step = min(ds, end - s)
            for cs, _bend in corners:
                if s < cs <= s + step:
                    step = cs - s
                    break
            x += step * math.cos(h + 0.5 * kappa * step)
            y += step * math.sin(h + 0.5 * kappa * step)
            h += kappa * step
            s += step
            for cs, bend in corners:
                if abs(s - cs) < 1e-9:
                    h += math.radians(bend)
            out.append((s, x, y, h))
    return out


def elevation(s: float) -> float:
    """Road elevation [m] at axis position s: the bridge and its approach grades."""
    a, b = BRIDGE
    ramp = BRIDGE_ELE_M / GRADE
    if s <= a - ramp or s >= b + ramp:
        return 0.0
    if s < a:
        return BRIDGE_ELE_M * (s - (a - ramp)) / ramp
    if s > b:
        return BRIDGE_ELE_M * ((b + ramp) - s) / ramp
    return BRIDGE_ELE_M


def offset_line(ax: list[tuple[float, float, float, float]], d: float) -> list[tuple[float, float, float]]:
    """(s, x, y) of the line d metres left of the axis (normals averaged at the corners)."""
    pts = []
    for i, (s, x, y, h) in enumerate(ax):
        hp = ax[i - 1][3] if i > 0 else h
        hm = 0.5 * (h + hp)
        scale = 1.0 / max(math.cos(0.5 * (h - hp)), 0.5)  # mitre at a corner
        pts.append((s, x - d * scale * math.sin(hm), y + d * scale * math.cos(hm)))
    return pts


def sample(line: list[tuple[float, float, float]], stations: list[float]) -> list[tuple[float, float, float]]:
    """Points of `line` at the given axis stations (linear between its 1 m points)."""
    out = []
    j = 0
    for st in stations:
        while j + 1 < len(line) - 1 and line[j + 1][0] < st:
            j += 1
        s0, x0, y0 = line[j]
        s1, x1, y1 = line[j + 1]
        u = 0.0 if s1 == s0 else min(max((st - s0) / (s1 - s0), 0.0), 1.0)
        out.append((st, x0 + u * (x1 - x0), y0 + u * (y1 - y0)))
    return out


def stations(start: float, end: float, phase: float, must: list[float], rng: random.Random) -> list[float]:
    """Vertex stations ~30 m apart (+-4 m) from start to end, with the `must` stations included."""
    st = [start]
    s = start + phase
    while s < end - 10.0:
        st.append(s + rng.uniform(-4.0, 4.0))
        s += VERTEX_SPACING_M
    st.append(end)
    st += [m for m in must if start < m < end]
    return sorted(set(round(v, 3) for v in st))


class OsmWriter:
    """Nodes and ways in local metres, written as OSM XML (lat/lon)."""

    def __init__(self) -> None:
        self.nodes: list[tuple[int, float, float, float]] = []
        self.ways: list[tuple[int, list[int], dict[str, str]]] = []

    def node(self, x: float, y: float, ele: float) -> int:
        nid = 1000 + len(self.nodes)
        self.nodes.append((nid, x, y, ele))
        return nid

    def way(self, refs: list[int], tags: dict[str, str]) -> None:
        self.ways.append((100 + len(self.ways), refs, tags))

    def xml(self) -> str:
        lon_scale = M_PER_DEG_LAT * math.cos(math.radians(LAT0))
        lines = ['<?xml version="1.0" encoding="UTF-8"?>', '<osm version="0.6" generator="gen_osm_motorway.py">']
        for nid, x, y, ele in self.nodes:
            lat, lon = LAT0 + y / M_PER_DEG_LAT, LON0 + x / lon_scale
            attrs = f'id="{nid}" lat="{lat:.8f}" lon="{lon:.8f}" version="1"'
            lines.append(f'  <node {attrs}><tag k="ele" v="{ele:.2f}"/></node>')
        for wid, refs, tags in self.ways:
            lines.append(f'  <way id="{wid}" version="1">')
            lines += [f'    <nd ref="{r}"/>' for r in refs]
            lines += [f"    <tag k={quoteattr(k)} v={quoteattr(v)}/>" for k, v in tags.items()]
            lines.append("  </way>")
        lines.append("</osm>")
        return "\n".join(lines) + "\n"


MOTORWAY = {"highway": "motorway", "oneway": "yes", "lanes": "2", "maxspeed": "120", "ref": "A 99"}
BRIDGE_TAGS = {"bridge": "yes", "layer": "1"}


def split_way(w: OsmWriter, ids: list[int], sts: list[float], cuts: list[tuple[float, dict[str, str]]]) -> dict:
    """Ways along one carriageway: a new way at each cut station, with the tags given for the piece
    that starts there. Returns {station: node id} of the cut nodes."""
    cut_nodes = {}
    bounds = [c[0] for c in cuts] + [math.inf]
    for k, (start, tags) in enumerate(cuts):
        refs = [nid for nid, st in zip(ids, sts, strict=True) if start - 1e-6 <= st <= bounds[k + 1] + 1e-6]
        w.way(refs, tags)
        cut_nodes[start] = refs[0]
    return cut_nodes


def main() -> None:
    rng = random.Random(7)
    ax = axis()
    total = ax[-1][0]
    w = OsmWriter()
    must = [*BRIDGE, *DECEL, SERVICE_AT, *CORNERS]

    # eastbound (right of the axis, driving +s)
    eb_line = offset_line(ax, -HALF_SEPARATION_M)
    eb_st = stations(0.0, total, 30.0, must, rng)
    eb_pts = sample(eb_line, eb_st)
    eb_ids = [w.node(x + rng.gauss(0, 0.05), y + rng.gauss(0, 0.05), elevation(s)) for s, x, y in eb_pts]
    eb_cuts = [
        (0.0, MOTORWAY),
        (SERVICE_AT, MOTORWAY),
        (BRIDGE[0], {**MOTORWAY, **BRIDGE_TAGS}),
        (BRIDGE[1], MOTORWAY),
        (DECEL[0], {**MOTORWAY, "lanes": "3"}),
        (DECEL[1], MOTORWAY),
    ]
    eb_nodes = split_way(w, eb_ids, eb_st, eb_cuts)

    # westbound (left of the axis, driving -s), mapped with its own vertices
    wb_line = offset_line(ax, HALF_SEPARATION_M)
    wb_st = stations(0.0, total, 14.0, [*BRIDGE, *CORNERS], rng)
    wb_pts = sample(wb_line, wb_st)
    wb_ids = [w.node(x + rng.gauss(0, 0.05), y + rng.gauss(0, 0.05), elevation(s)) for s, x, y in wb_pts]
    # a way's node order is its driving direction: build the westbound ways on the reversed station list
    rev_ids, rev_st = wb_ids[::-1], [total - s for s in wb_st[::-1]]
    rev_cuts = [(total - BRIDGE[1], {**MOTORWAY, **BRIDGE_TAGS}), (total - BRIDGE[0], MOTORWAY)]
    split_way(w, rev_ids, rev_st, [(0.0, MOTORWAY), *rev_cuts])

    # the off-ramp: leaves eastbound at the end of the deceleration lane, curves right (R 250 m), 330 m
    s_ramp = DECEL[1]
    i = min(range(len(ax)), key=lambda k: abs(ax[k][0] - s_ramp))
    h = ax[i][3]
    # as mappers draw it: the ramp forks off the carriageway's centre line, its next vertex 25 m on and
    # 6 m to the right (a 14 deg fork), then it curves away
    x, y = eb_line[i][1], eb_line[i][2]
    x += 25.0 * math.cos(h) + 6.0 * math.sin(h)
    y += 25.0 * math.sin(h) - 6.0 * math.cos(h)
    refs = [eb_nodes[s_ramp], w.node(x, y, 0.0)]
    h -= math.radians(8.0)
    for _ in range(10):
        step = 30.0
        h -= step / 250.0
        x += step * math.cos(h)
        y += step * math.sin(h)
        refs.append(w.node(x, y, 0.0))
    w.way(refs, {"highway": "motorway_link", "oneway": "yes", "lanes": "1", "maxspeed": "80"})

    # the service road: branches off eastbound, delivery vehicles only, 160 m away to the south
    j = min(range(len(ax)), key=lambda k: abs(ax[k][0] - SERVICE_AT))
    h = ax[j][3]
    x, y = eb_line[j][1], eb_line[j][2]
    refs = [eb_nodes[SERVICE_AT]]
    for k in range(1, 7):
        hh = h - math.radians(15.0 * min(k, 4))
        x += 28.0 * math.cos(hh)
        y += 28.0 * math.sin(hh)
        refs.append(w.node(x, y, 0.0))
    w.way(refs, {"highway": "service", "access": "delivery", "oneway": "yes", "maxspeed": "30"})

    out = Path(__file__).with_name("osm_motorway.osm.xml")
    out.write_text(w.xml())
    print(f"{out.name}: {len(w.nodes)} nodes, {len(w.ways)} ways, axis {total:.0f} m")


if __name__ == "__main__":
    main()
