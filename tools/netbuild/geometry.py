"""A road spec as geometry: the reference line and the nodes and edges of the network.

Reference line convention: the spec's geometry (start, heading, curvature) is that of the
CENTRE OF THE WHOLE CARRIAGEWAY. Edges are written with spreadType="center", for which SUMO
takes the edge shape as the centre of all its lanes, so lane i (0 = rightmost) has its centre
at a lateral offset (i - (lanes - 1) / 2) * lane_width_m to the left of the reference line:
for two 5 m lanes, lane 0 at -2.5 m and lane 1 at +2.5 m. (SUMO's default spreadType "right"
would take the shape as the LEFT border of the edge and spread the lanes to its right: lane 0
of two 5 m lanes at -7.5 m. Checked with this netconvert; we never use it.)

Geometry (paper labels Clothoid_heading / Clothoid_X / Clothoid_Y): kappa(s) is piecewise
linear, psi(s) = psi0 + int kappa ds (exact, quadratic per segment), x = int cos psi ds and
y = int sin psi ds by 8-point Gauss-Legendre quadrature over steps of <= SHAPE_STEP_M (error
far below 1e-9 m). Curved edges get a shape point every <= SHAPE_STEP_M; straight edges only
their end points. Main-road edges are named e0, e1, ... in driving order between nodes n0, n1,
...; side road k has edges s<k>e0, s<k>e1, ... (driving order) and nodes s<k>n<j>.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from ecas.tools.netbuild.spec import RoadSpec

SHAPE_STEP_M = 2.0  # m, max spacing of shape points along curves (3-point curvature within 2 %)
JOINT_GAP_M = 0.05  # m, half length of the junction at a joint between two main-road edges:
#   the node gets a custom shape from s - gap to s + gap and the lanes (written with exact
#   shapes) stop there, so each internal lane is a 0.1 m chord pointing forward and a lane's
#   polyline along the route (lane, internal lane, lane, ...) always advances. Left to
#   netconvert, such a junction comes out degenerate: lane ends are offset along the end
#   chords' normals and the internal lanes are 1e-5..1e-2 m long, some pointing BACKWARDS
#   (the chained lane shape reverses: a cusp for any spline/heading estimate). Checked with
#   SUMO 1.28; libsumo's moveToXY maps positions to the right lanes with either.
MAIN_PRIORITY = 3  # SUMO edge priority: the main road has right of way over side roads
SIDE_PRIORITY = 1


@dataclass(frozen=True)
class CentreLine:
    """The reference line sampled at the shape points: arc length s [m], position [m], heading
    psi [rad, CCW from +x, unwrapped] and signed curvature kappa [1/m] (left positive)."""

    s: np.ndarray
    x: np.ndarray
    y: np.ndarray
    psi: np.ndarray
    kappa: np.ndarray

    def offset(self, d: float) -> tuple[np.ndarray, np.ndarray]:
        """The line shifted d [m] to the left (a lane centre: d = spec.lane_offset_m(i))."""
        return self.x - d * np.sin(self.psi), self.y + d * np.cos(self.psi)


@dataclass(frozen=True)
class NodePlan:
    """One node as written to the .nod.xml. `shape`: a custom junction polygon (only at a
    joint between two main-road edges, see JOINT_GAP_M); None: netconvert computes it."""

    id: str
    x: float
    y: float
    shape: tuple[tuple[float, float], ...] | None = None


@dataclass(frozen=True)
class EdgePlan:
    """One edge as written to the .edg.xml (shape: the reference-line polyline, node to node)."""

    id: str
    from_node: str
    to_node: str
    shape: tuple[tuple[float, float], ...]
    lanes: int
    lane_width_m: float
    speed_mps: float
    friction_by_lane: tuple[float, ...]
    priority: int
    s0: float = 0.0  # along the main road's reference line (side roads: along themselves)
    s1: float = 0.0
    lane_shapes: tuple[tuple[tuple[float, float], ...], ...] | None = None  # None: netconvert's

    @property
    def length_m(self) -> float:
        return self.s1 - self.s0


_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)


def _edge_bounds(spec: RoadSpec) -> list[tuple[float, float, int]]:
    """(s0, s1, segment index) of each main-road edge, in driving order: the segments split
    at the side-road junctions and then evenly into pieces <= max_edge_length_m."""
    joints = spec.segment_starts()
    cuts = sorted(set(joints.tolist()) | {side.at_s_m for side in spec.side_roads})
    merged = [cuts[0]]
    for c in cuts[1:]:
        if c - merged[-1] > 1e-6:
            merged.append(c)
    merged[-1] = float(joints[-1])
    out: list[tuple[float, float, int]] = []
    for a, b in zip(merged[:-1], merged[1:], strict=True):
        seg = int(np.searchsorted(joints, 0.5 * (a + b), side="right") - 1)
        n = max(1, math.ceil((b - a) / spec.max_edge_length_m - 1e-9))
        edges = np.linspace(a, b, n + 1)
        edges[-1] = b
        out.extend((float(edges[i]), float(edges[i + 1]), seg) for i in range(n))
    return out


def _sample_s(spec: RoadSpec, bounds: list[tuple[float, float, int]]) -> list[tuple[np.ndarray, np.ndarray]]:
    """(edge shape, lane shape) arc lengths of each main-road edge. Lane shapes are written
    explicitly and stop JOINT_GAP_M short of every joint with a following/preceding edge, so the
    internal lane netconvert builds there is a 2 * JOINT_GAP_M chord pointing forward (see
    JOINT_GAP_M); the edge shape runs node to node through the same points."""
    out = []
    n_edges = len(bounds)
    for k, (a, b, seg) in enumerate(bounds):
        la = a + JOINT_GAP_M if (k > 0 or spec.closed) else a
        lb = b - JOINT_GAP_M if (k < n_edges - 1 or spec.closed) else b
        if spec.segments[seg].kind == "straight":
            n = 1
        else:
            n = max(1, math.ceil((lb - la) / SHAPE_STEP_M - 1e-9))
        lane_s = np.linspace(la, lb, n + 1)
        lane_s[0], lane_s[-1] = la, lb
        centre_s = np.concatenate(([[a]] if la > a else []) + [lane_s] + ([[b]] if lb < b else []))
        out.append((centre_s, lane_s))
    return out


def _integrate(spec: RoadSpec, s: np.ndarray) -> CentreLine:
    """Reference-line poses at the ascending arc lengths s (must include 0)."""
    joints = spec.segment_starts()
    kap = spec.curvatures()
    psi_start = [math.radians(spec.heading_deg)]
    for seg, (k0, k1) in zip(spec.segments, kap, strict=True):
        psi_start.append(psi_start[-1] + 0.5 * (k0 + k1) * seg.length_m)

    def seg_of(v: float) -> int:
        return min(int(np.searchsorted(joints, v, side="right") - 1), len(spec.segments) - 1)

    def heading(v: float | np.ndarray, i: int) -> float | np.ndarray:
        u = v - joints[i]
        k0, k1 = kap[i]
        return psi_start[i] + k0 * u + 0.5 * (k1 - k0) / spec.segments[i].length_m * u * u

    def curvature(v: float, i: int) -> float:
        k0, k1 = kap[i]
        return k0 + (k1 - k0) * (v - joints[i]) / spec.segments[i].length_m

    n = s.size
    x, y, psi, kappa = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    x[0], y[0] = spec.start
    i0 = seg_of(s[0])
    psi[0], kappa[0] = heading(s[0], i0), curvature(s[0], i0)
    for j in range(1, n):
        a, b = s[j - 1], s[j]
        i = seg_of(0.5 * (a + b))  # sample intervals never straddle a joint
        q = 0.5 * (a + b) + 0.5 * (b - a) * _GL_X
        p = heading(q, i)
        x[j] = x[j - 1] + 0.5 * (b - a) * float(np.dot(_GL_W, np.cos(p)))
        y[j] = y[j - 1] + 0.5 * (b - a) * float(np.dot(_GL_W, np.sin(p)))
        psi[j] = heading(b, i)  # continuous across joints
        kappa[j] = curvature(b, i)  # at a joint: the value at the end of the segment before it
    return CentreLine(s=s.copy(), x=x, y=y, psi=psi, kappa=kappa)


def centre_line(spec: RoadSpec) -> CentreLine:
    """The main road's reference line at every shape point of every edge (edge and lane
    shapes; joint points once)."""
    pieces = _sample_s(spec, _edge_bounds(spec))
    return _integrate(spec, np.unique(np.concatenate([c for c, _ in pieces])))


def _closest(values: Iterable[float], target: float) -> float:
    """The first of values nearest to target."""
    return min(values, key=lambda v: abs(v - target))


def plan_edges(spec: RoadSpec) -> tuple[tuple[NodePlan, ...], tuple[EdgePlan, ...]]:
    """Nodes and edges of the network, main road first (n0, n1, ... and e0, e1, ... in driving
    order), then each side road's."""
    bounds = _edge_bounds(spec)
    pieces = _sample_s(spec, bounds)
    line = centre_line(spec)
    index = {float(v): j for j, v in enumerate(line.s)}
    n_edges = len(bounds)
    side_s = [side.at_s_m for side in spec.side_roads]
    nodes: list[NodePlan] = []
    node_at_s: dict[float, str] = {}
    half = 0.5 * spec.lanes * spec.lane_width_m + 0.5  # m, the polygon overlaps the carriageway
    for k in range(n_edges + 1):
        if spec.closed and k == n_edges:
            break
        s_k = bounds[k][0] if k < n_edges else bounds[-1][1]
        j = index[s_k]
        x, y, psi = float(line.x[j]), float(line.y[j]), float(line.psi[j])
        polygon = None
        through = (0 < k < n_edges or spec.closed) and not any(abs(s_k - v) < 1e-6 for v in side_s)
        if through:  # a joint: a thin quadrilateral from s - gap to s + gap
            tx, ty, nx, ny = math.cos(psi), math.sin(psi), -math.sin(psi), math.cos(psi)
            g = JOINT_GAP_M
            polygon = tuple(
                (x + a * g * tx + b * half * nx, y + a * g * ty + b * half * ny)
                for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1))
            )
        nodes.append(NodePlan(f"n{k}", x, y, polygon))
        node_at_s[s_k] = f"n{k}"
    speed = spec.speed_limit_kmh / 3.6
    edges: list[EdgePlan] = []
    for k, ((a, b, seg), (centre_s, lane_s)) in enumerate(zip(bounds, pieces, strict=True)):
        idx = [index[float(v)] for v in centre_s]
        shape = [(float(line.x[j]), float(line.y[j])) for j in idx]
        to_node = "n0" if spec.closed and k == n_edges - 1 else f"n{k + 1}"
        if spec.closed and k == n_edges - 1:
            shape[-1] = (nodes[0].x, nodes[0].y)  # within CLOSE_TOL_M of the integrated end
        lidx = np.array([index[float(v)] for v in lane_s])
        lane_shapes = []
        for lane in range(spec.lanes):
            lx, ly = line.offset(spec.lane_offset_m(lane))
            lane_shapes.append(tuple(zip(lx[lidx].tolist(), ly[lidx].tolist(), strict=True)))
        edges.append(
            EdgePlan(
                id=f"e{k}",
                from_node=f"n{k}",
                to_node=to_node,
                shape=tuple(shape),
                lanes=spec.lanes,
                lane_width_m=spec.lane_width_m,
                speed_mps=speed,
                friction_by_lane=spec.lane_frictions(seg),
                priority=MAIN_PRIORITY,
                s0=a,
                s1=b,
                lane_shapes=tuple(lane_shapes),
            )
        )
    for k, side in enumerate(spec.side_roads):
        joint = _closest(node_at_s, side.at_s_m)
        jx, jy = next((n.x, n.y) for n in nodes if n.id == node_at_s[joint])
        j = index[joint]
        sign = 1.0 if side.side == "left" else -1.0
        d = float(line.psi[j]) + sign * math.radians(side.angle_deg)
        far = (jx + side.length_m * math.cos(d), jy + side.length_m * math.sin(d))
        n = max(1, math.ceil(side.length_m / spec.max_edge_length_m - 1e-9))
        start, end = (far, (jx, jy)) if side.flow == "in" else ((jx, jy), far)
        pts = [
            (start[0] + (end[0] - start[0]) * t, start[1] + (end[1] - start[1]) * t)
            for t in np.linspace(0.0, 1.0, n + 1)
        ]
        pts[0], pts[-1] = start, end
        ids = [f"s{k}n{m}" for m in range(n)]
        ids = ids + [node_at_s[joint]] if side.flow == "in" else [node_at_s[joint]] + ids
        for m, nid in enumerate(ids):
            if not nid.startswith("n"):
                nodes.append(NodePlan(nid, pts[m][0], pts[m][1]))
        width = side.lane_width_m or spec.lane_width_m
        sp = (side.speed_limit_kmh or spec.speed_limit_kmh) / 3.6
        mu = spec.friction if side.friction is None else side.friction
        for m in range(n):
            edges.append(
                EdgePlan(
                    id=f"s{k}e{m}",
                    from_node=ids[m],
                    to_node=ids[m + 1],
                    shape=(pts[m], pts[m + 1]),
                    lanes=side.lanes,
                    lane_width_m=width,
                    speed_mps=sp,
                    friction_by_lane=(mu,) * side.lanes,
                    priority=SIDE_PRIORITY,
                    s0=side.length_m * m / n,
                    s1=side.length_m * (m + 1) / n,
                )
            )
    return tuple(nodes), tuple(edges)


def main_route(spec: RoadSpec) -> tuple[str, ...]:
    """Edge ids of the main road in driving order (the ego route)."""
    return tuple(f"e{k}" for k in range(len(_edge_bounds(spec))))
