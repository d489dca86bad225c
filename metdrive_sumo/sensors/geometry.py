"""Static town geometry for the sensors, computed once per SUMO net with sumolib.

Everything lies on the ground plane z = 0 in SUMO's world frame (x east, y north, metres). Ground
layers are :class:`PolygonSet` s (flat vertex arrays with per-polygon centroid and radius, so a sensor
culls by distance with one vectorised test); traffic-light heads are :class:`LightHeads`.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import sumolib

from metdrive_sumo.errors import UserError

MARKING_WIDTH_M = 0.15
DASH_LENGTH_M = 3.0
DASH_PERIOD_M = 9.0
EDGE_LINE_INSET_M = 0.25  # road-edge line drawn this far inside the carriageway
CENTRE_LINE_INSET_M = 0.15  # each direction draws its own solid line: together a double line
STOP_LINE_DEPTH_M = 0.4
ZEBRA_STRIPE_M = 0.5  # stripe and gap length along the walking direction
MAX_PIECE_M = 25.0  # long lane segments are cut so distance culling stays tight
HEAD_HEIGHT_M = 3.0  # centre of a traffic-light head above the ground
HEAD_SPACING_M = 0.7  # lateral spacing of the heads of one approach (one per lane)
POLE_OFFSET_M = 1.5  # pole distance outside the carriageway's right edge: on the sidewalk, clear of turning cars
POLE_AHEAD_M = 1.5  # pole distance past the stop line: in view of a car waiting there, clear of turning paths
POLE_SIZE_M = 0.3
POLE_CLEARANCE_M = 0.5  # a pole stands this far outside every driving lane (imported nets turn tight corners) ...
POLE_BACK_STEP_M = 1.5  # ... moved back along its approach in these steps until it does
POLE_BACK_STEPS = 6
ARM_THICKNESS_M = 0.12
HOUSING_SIZE_M = (0.3, 0.5, 1.2)  # depth, width, height of a traffic-light head
HEAD_SETBACK_M = 0.3  # heads hang this far in front of their pole, towards the approaching traffic


AddPolygons = Callable[[str, list[np.ndarray], str], None]  # (layer, polygons, SUMO element id)
HeadRow = tuple[np.ndarray, float, str, int, str, int]  # (xy, facing, tls id, link index, lane id, pole index)


class GeometryError(UserError):
    """The net cannot be turned into sensor geometry."""


@dataclass(frozen=True)
class GridIndex:
    """Bounding circles bucketed by a square grid, so a range query touches only nearby cells."""

    origin_xy_m: np.ndarray  # (2,) lower-left corner of cell (0, 0)
    cell_m: float
    rows: int
    cols: int
    cell_start: np.ndarray  # (rows * cols + 1,) CSR offsets into `order`, cells row-major (row = y)
    order: np.ndarray  # (M,) element indices sorted by their centre's cell
    reach_m: float  # largest radius: how far an element can stick out of its cell

    @staticmethod
    def build(centre_xy_m: np.ndarray, radius_m: np.ndarray, cell_m: float = 32.0) -> GridIndex:
        if len(radius_m) == 0:
            return GridIndex(np.zeros(2), cell_m, 1, 1, np.zeros(2, np.int64), np.zeros(0, np.int64), 0.0)
        origin = centre_xy_m.min(axis=0)
        cols, rows = (np.floor((centre_xy_m.max(axis=0) - origin) / cell_m).astype(np.int64) + 1).tolist()
        cell = np.floor((centre_xy_m - origin) / cell_m).astype(np.int64)
        flat = cell[:, 1] * cols + cell[:, 0]
        order = np.argsort(flat, kind="stable")
        cell_start = np.concatenate([[0], np.cumsum(np.bincount(flat, minlength=rows * cols))])
        return GridIndex(origin, cell_m, rows, cols, cell_start, order, float(radius_m.max()))

    def window(self, xy_m: np.ndarray, range_m: float) -> tuple[int, int, int, int]:
        """(first column, first row, last column, last row) of the cells that may hold an element whose
        circle comes within range_m of xy_m; empty when first > last."""
        c0, r0, c1, r1 = (math.floor((v + side * range_m + side * self.reach_m - v0) / self.cell_m)
                          for side in (-1, 1) for v, v0 in zip(xy_m.tolist(), self.origin_xy_m.tolist()))
        return max(c0, 0), max(r0, 0), min(c1, self.cols - 1), min(r1, self.rows - 1)

    def cells(self, window: tuple[int, int, int, int]) -> np.ndarray:
        """Indices of the elements whose centres lie in the cells of a window."""
        c0, r0, c1, r1 = window
        if c0 > c1 or r0 > r1:
            return np.zeros(0, np.int64)
        starts = self.cell_start[np.arange(r0, r1 + 1) * self.cols + c0].tolist()
        ends = self.cell_start[np.arange(r0, r1 + 1) * self.cols + c1 + 1].tolist()
        return np.concatenate([self.order[a:b] for a, b in zip(starts, ends)])


@dataclass(frozen=True)
class PolygonSet:
    """M planar polygons as one flat vertex array; polygon i is vertices[offsets[i]:offsets[i+1]]."""

    vertices_xy_m: np.ndarray  # (V, 2)
    offsets: np.ndarray  # (M + 1,) int64
    centroid_xy_m: np.ndarray  # (M, 2) centre of the bounding circle
    radius_m: np.ndarray  # (M,) radius of the bounding circle
    ids: tuple[str, ...]  # (M,) the SUMO element each polygon comes from
    grid: GridIndex

    @staticmethod
    def from_polygons(polygons: list[np.ndarray], ids: list[str]) -> PolygonSet:
        """Build from a list of (k_i, 2) vertex arrays (k_i >= 3)."""
        if not polygons:
            empty = np.zeros((0, 2))
            return PolygonSet(empty, np.zeros(1, np.int64), empty, np.zeros(0), (), GridIndex.build(empty, np.zeros(0)))
        vertices = np.concatenate(polygons).astype(np.float64)
        offsets = np.concatenate([[0], np.cumsum([len(p) for p in polygons])]).astype(np.int64)
        lo = np.array([p.min(axis=0) for p in polygons])
        hi = np.array([p.max(axis=0) for p in polygons])
        centre = (lo + hi) / 2
        radius = np.array([np.linalg.norm(p - c, axis=1).max() for p, c in zip(polygons, centre)])
        return PolygonSet(vertices, offsets, centre, radius, tuple(ids), GridIndex.build(centre, radius))

    @staticmethod
    def concat(sets: list[PolygonSet]) -> PolygonSet:
        polygons = [s.polygon(i) for s in sets for i in range(len(s))]
        return PolygonSet.from_polygons(polygons, [i for s in sets for i in s.ids])

    def __len__(self) -> int:
        return len(self.radius_m)

    def polygon(self, i: int) -> np.ndarray:
        return self.vertices_xy_m[self.offsets[i] : self.offsets[i + 1]]

    def subset(self, mask: np.ndarray) -> PolygonSet:
        keep = np.flatnonzero(mask)
        return PolygonSet.from_polygons([self.polygon(i) for i in keep], [self.ids[i] for i in keep])


@dataclass(frozen=True)
class Boxes:
    """n upright oriented boxes: footprint centre, bottom height, heading and (length, width, height)."""

    xy_m: np.ndarray  # (n, 2)
    z0_m: np.ndarray  # (n,)
    heading_rad: np.ndarray  # (n,)
    size_m: np.ndarray  # (n, 3) length along the heading, width, height

    @staticmethod
    def concat(boxes: list[Boxes]) -> Boxes:
        fields = ("xy_m", "z0_m", "heading_rad", "size_m")
        return Boxes(*(np.concatenate([getattr(b, k) for b in boxes]) for k in fields))

    def __len__(self) -> int:
        return len(self.z0_m)


@dataclass(frozen=True)
class LightHeads:
    """K traffic-light heads, one per signalized incoming lane, facing the approaching traffic.

    Each signalized approach (edge) has one pole on the right of the road at the junction corner,
    just past the stop lines; the head of its rightmost lane hangs in front of the pole, the heads
    of the other lanes on an arm towards the road. A head shows its lane's straight-on link (else
    the lowest link index of the lane)."""

    xy_m: np.ndarray  # (K, 2) head centre on the ground plane
    z_m: np.ndarray  # (K,) head centre height
    facing_rad: np.ndarray  # (K,) direction the lamps face (towards the approaching traffic)
    tls_ids: tuple[str, ...]  # (K,) SUMO traffic light whose state the head shows
    link_index: np.ndarray  # (K,) int64 index into that light's state string
    lane_ids: tuple[str, ...]  # (K,) the incoming lane it governs
    pole_index: np.ndarray  # (K,) int64 the pole (arm) each head hangs from
    pole_xy_m: np.ndarray  # (P, 2) one pole per signalized approach (edge), arm towards its heads
    pole_height_m: float

    def __len__(self) -> int:
        return len(self.tls_ids)


@dataclass(frozen=True)
class TownGeometry:
    """Ground layers, markings and traffic-light heads of one SUMO net."""

    lanes: PolygonSet  # driving lanes (normal and internal), ids = lane ids
    lane_is_internal: np.ndarray  # (M,) bool, per polygon of `lanes`
    junctions: PolygonSet  # junction shapes, ids = junction ids
    sidewalks: PolygonSet  # sidewalk lanes and walking areas
    crossings: PolygonSet  # whole pedestrian crossing areas
    zebra_stripes: PolygonSet  # white stripes inside the crossings
    dashed_lines: PolygonSet  # white dashes between lanes of one direction
    solid_lines: PolygonSet  # white road-edge lines
    centre_lines: PolygonSet  # yellow lines between opposite directions (two make a double line)
    stop_lines: PolygonSet  # white bars at the end of lanes entering a signalized junction
    heads: LightHeads

    @staticmethod
    def from_net(path: str | Path) -> TownGeometry:
        """Read a .net.xml with sumolib and compute every layer."""
        path = Path(path)
        if not path.is_file():
            raise GeometryError(f"net file not found: {path}")
        net = sumolib.net.readNet(str(path), withInternal=True, withPedestrianConnections=True)
        return TownGeometry.from_sumolib(net)

    @staticmethod
    def from_sumolib(net: sumolib.net.Net) -> TownGeometry:
        """From a net already read with ``withInternal=True, withPedestrianConnections=True``.

        Built once per net object: the world, the agent's rig and the recorder share it.
        """
        return _build(net)

    def light_boxes(self) -> tuple[Boxes, Boxes]:
        """(poles and the arms carrying extra heads, head housings in head order) as 3-D boxes."""
        heads = self.heads
        poles = heads.pole_xy_m
        n = len(poles)
        pole_size = np.tile([POLE_SIZE_M, POLE_SIZE_M, heads.pole_height_m], (n, 1))
        parts = [Boxes(poles, np.zeros(n), np.zeros(n), pole_size)]
        for p, pole in enumerate(poles):
            members = np.flatnonzero(heads.pole_index == p)
            if len(members) < 2:
                continue
            reach = heads.xy_m[members[-1]] - pole  # from the pole to the farthest head
            length = float(np.linalg.norm(reach)) + HOUSING_SIZE_M[1] / 2
            centre = pole + reach / max(float(np.linalg.norm(reach)), 1e-9) * length / 2
            arm_size = np.array([[length, ARM_THICKNESS_M, ARM_THICKNESS_M]])
            arm_z0 = np.array([heads.pole_height_m - ARM_THICKNESS_M])
            parts.append(Boxes(centre[None], arm_z0, np.array([np.arctan2(reach[1], reach[0])]), arm_size))
        depth, width, height = HOUSING_SIZE_M
        housing_size = np.tile([depth, width, height], (len(heads), 1))
        return Boxes.concat(parts), Boxes(heads.xy_m, heads.z_m - height / 2, heads.facing_rad, housing_size)

    def light_poles_boxes(self) -> np.ndarray:
        """(P, 5) oriented boxes (cx, cy, heading_rad, length_m, width_m) of the light poles."""
        poles = self.heads.pole_xy_m
        return np.column_stack(
            [poles, np.zeros(len(poles)), np.full(len(poles), POLE_SIZE_M), np.full(len(poles), POLE_SIZE_M)]
        )


def is_sidewalk(lane: sumolib.net.lane.Lane) -> bool:
    """A lane for pedestrians that cars may not use."""
    return lane.allows("pedestrian") and not lane.allows("passenger")


def _is_driving(lane: sumolib.net.lane.Lane) -> bool:
    return lane.allows("passenger") or lane.allows("bus") or lane.allows("truck")


def _densify(points: np.ndarray, max_step_m: float) -> np.ndarray:
    """Insert points so no segment is longer than max_step_m."""
    out = [points[:1]]
    for a, b in zip(points[:-1], points[1:]):
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / max_step_m)))
        out.append(a + (b - a) * (np.arange(1, n + 1)[:, None] / n))
    return np.concatenate(out)


def _offset(points: np.ndarray, offset_m: float) -> np.ndarray:
    """Polyline shifted to its left by offset_m (negative: right), with mitred joints."""
    seg = np.diff(points, axis=0)
    seg /= np.maximum(np.linalg.norm(seg, axis=1, keepdims=True), 1e-9)
    normal = np.column_stack([-seg[:, 1], seg[:, 0]])
    vertex_normal = np.concatenate([normal[:1], normal[:-1] + normal[1:], normal[-1:]])
    vertex_normal /= np.maximum(np.linalg.norm(vertex_normal, axis=1, keepdims=True), 1e-9)
    cos_half = np.concatenate([[1.0], np.sum(normal[:-1] * normal[1:], axis=1), [1.0]])
    miter = 1.0 / np.sqrt(np.clip((1 + cos_half) / 2, 0.25, 1.0))
    return points + vertex_normal * (offset_m * miter)[:, None]


def _strip(points: np.ndarray, left_m: float, right_m: float) -> list[np.ndarray]:
    """Convex quads covering the band between lateral offsets right_m < left_m of a polyline."""
    points = _densify(points, MAX_PIECE_M)
    left, right = _offset(points, left_m), _offset(points, right_m)
    return [np.array([right[i], right[i + 1], left[i + 1], left[i]]) for i in range(len(points) - 1)]


def _dashes(points: np.ndarray, centre_m: float) -> list[np.ndarray]:
    """Dash quads along a polyline at lateral offset centre_m."""
    line = _offset(points, centre_m)
    cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(line, axis=0), axis=1))])
    starts = np.arange(DASH_PERIOD_M / 2, cum[-1] - DASH_LENGTH_M, DASH_PERIOD_M)
    ends = [np.column_stack([np.interp(s, cum, line[:, 0]), np.interp(s, cum, line[:, 1])])
            for s in (starts, starts + DASH_LENGTH_M)]
    along = ends[1] - ends[0]
    side = np.column_stack([-along[:, 1], along[:, 0]]) / np.maximum(np.linalg.norm(along, axis=1, keepdims=True), 1e-9)
    side *= MARKING_WIDTH_M / 2
    return list(np.stack([ends[0] - side, ends[1] - side, ends[1] + side, ends[0] + side], axis=1))


def _zebra(points: np.ndarray, width_m: float) -> list[np.ndarray]:
    """Stripes across a crossing's walking line, each spanning the crossing's width (less 0.2 m a side)."""
    a, b = points[0], points[-1]
    length = float(np.linalg.norm(b - a))
    unit = (b - a) / max(length, 1e-9)
    side = np.array([-unit[1], unit[0]]) * (width_m / 2 - 0.2)
    starts = a + np.arange(ZEBRA_STRIPE_M / 2, length - ZEBRA_STRIPE_M, 2 * ZEBRA_STRIPE_M)[:, None] * unit
    ends = starts + unit * ZEBRA_STRIPE_M
    return list(np.stack([starts - side, ends - side, ends + side, starts + side], axis=1))


def _has_opposite(edge: sumolib.net.edge.Edge) -> bool:
    back = edge.getFromNode()
    return any(e.getFunction() == "" and e.getToNode() == back for e in edge.getToNode().getOutgoing())


def _shown_link(lane: sumolib.net.lane.Lane) -> tuple[str, int] | None:
    """(tls_id, link_index) a lane's head shows: its straight link, else its lowest link index."""
    links = [c for c in lane.getOutgoing() if c.getTLSID()]
    if not links:
        return None
    straight = [c for c in links if c.getDirection() == "s"]
    best = min(straight or links, key=lambda c: c.getTLLinkIndex())
    return best.getTLSID(), int(best.getTLLinkIndex())


@functools.lru_cache(maxsize=4)
def _build(net: sumolib.net.Net) -> TownGeometry:
    layers: dict[str, tuple[list[np.ndarray], list[str]]] = {
        k: ([], []) for k in ("lanes", "sidewalks", "crossings", "zebra", "dashed", "solid", "centre", "stop")
    }
    internal: list[bool] = []

    def add(layer: str, polygons: list[np.ndarray], element_id: str) -> None:  # an AddPolygons
        layers[layer][0].extend(polygons)
        layers[layer][1].extend([element_id] * len(polygons))

    heads: list[HeadRow] = []
    poles: list[np.ndarray] = []
    segments = _driving_segments(net)
    for edge in net.getEdges():
        function = edge.getFunction()
        for lane in edge.getLanes():
            shape, half = np.asarray(lane.getShape(), dtype=np.float64), lane.getWidth() / 2
            if function == "walkingarea" and len(shape) >= 3:
                add("sidewalks", [shape], lane.getID())
            elif function == "crossing":
                add("crossings", _strip(shape, half, -half), lane.getID())
                add("zebra", _zebra(shape, lane.getWidth()), lane.getID())
            elif function in ("", "internal") and len(shape) >= 2 and is_sidewalk(lane):
                add("sidewalks", _strip(shape, half, -half), lane.getID())
            elif function in ("", "internal") and len(shape) >= 2 and _is_driving(lane):
                quads = _strip(shape, half, -half)
                add("lanes", quads, lane.getID())
                internal.extend([function == "internal"] * len(quads))
        drive = [lane for lane in edge.getLanes() if _is_driving(lane) and len(lane.getShape()) >= 2]
        if function == "" and drive:
            _add_markings(edge, drive, add)
            if edge.getToNode().getType() in ("traffic_light", "traffic_light_right_on_red"):
                _add_signals(drive, add, heads, poles, segments)
    junctions = [(node.getID(), np.array([point[:2] for point in node.getShape()], dtype=np.float64))
                 for node in net.getNodes() if node.getType() != "internal" and len(node.getShape()) >= 3]
    xy, facing, tls_ids, links, lane_ids, pole_index = zip(*heads) if heads else ((),) * 6
    light_heads = LightHeads(
        xy_m=np.array(xy, dtype=np.float64).reshape(-1, 2),
        z_m=np.full(len(heads), HEAD_HEIGHT_M),
        facing_rad=np.array(facing, dtype=np.float64),
        tls_ids=tuple(tls_ids),
        link_index=np.array(links, dtype=np.int64),
        lane_ids=tuple(lane_ids),
        pole_index=np.array(pole_index, dtype=np.int64),
        pole_xy_m=np.array(poles, dtype=np.float64).reshape(-1, 2),
        pole_height_m=HEAD_HEIGHT_M + 0.6,
    )
    layer = {name: PolygonSet.from_polygons(*polygons) for name, polygons in layers.items()}
    return TownGeometry(
        lanes=layer["lanes"],
        lane_is_internal=np.array(internal, dtype=bool),
        junctions=PolygonSet.from_polygons([shape for _, shape in junctions], [node_id for node_id, _ in junctions]),
        sidewalks=layer["sidewalks"],
        crossings=layer["crossings"],
        zebra_stripes=layer["zebra"],
        dashed_lines=layer["dashed"],
        solid_lines=layer["solid"],
        centre_lines=layer["centre"],
        stop_lines=layer["stop"],
        heads=light_heads,
    )


def _add_markings(edge: sumolib.net.edge.Edge, drive: list[sumolib.net.lane.Lane], add: AddPolygons) -> None:
    """Road-edge line right, dashes between the lanes, centre (or edge) line left of one edge's driving lanes."""
    for k, lane in enumerate(drive):
        shape, half = np.asarray(lane.getShape(), dtype=np.float64), lane.getWidth() / 2
        if k == 0:
            inner = -half + EDGE_LINE_INSET_M
            add("solid", _strip(shape, inner + MARKING_WIDTH_M / 2, inner - MARKING_WIDTH_M / 2), lane.getID())
        if k + 1 < len(drive):
            add("dashed", _dashes(shape, half), lane.getID())
        else:
            layer, inset = ("centre", CENTRE_LINE_INSET_M) if _has_opposite(edge) else ("solid", EDGE_LINE_INSET_M)
            inner = half - inset
            add(layer, _strip(shape, inner + MARKING_WIDTH_M / 2, inner - MARKING_WIDTH_M / 2), lane.getID())


def _add_signals(drive: list[sumolib.net.lane.Lane], add: AddPolygons, heads: list[HeadRow],
                 poles: list[np.ndarray], segments: np.ndarray) -> None:
    """Stop lines and light heads of an edge entering a signalized junction; one pole on its right,
    clear of the driving lanes' ``segments`` (see `_clear_pole`)."""
    pole = None
    for k, lane in enumerate(drive):
        shape = np.asarray(lane.getShape(), dtype=np.float64)
        end, direction = shape[-1], shape[-1] - shape[-2]
        direction /= max(np.linalg.norm(direction), 1e-9)
        right = np.array([direction[1], -direction[0]])
        if k == 0:
            pole = end + right * (lane.getWidth() / 2 + POLE_OFFSET_M) + direction * POLE_AHEAD_M
        shown = _shown_link(lane)
        if shown is None:
            continue
        stop = np.array([end - direction * STOP_LINE_DEPTH_M, end])
        add("stop", _strip(stop, lane.getWidth() / 2, -lane.getWidth() / 2), lane.getID())
        head_xy = pole - right * (HEAD_SPACING_M * k) - direction * HEAD_SETBACK_M
        facing = float(np.arctan2(-direction[1], -direction[0]))
        heads.append((head_xy, facing, shown[0], shown[1], lane.getID(), len(poles)))
    if heads and heads[-1][5] == len(poles):
        poles.append(_clear_pole(pole, direction, right, segments))


def _driving_segments(net: sumolib.net.Net) -> np.ndarray:
    """(S, 5) every segment of every driving lane, junction-internal ones too: x0, y0, x1, y1, half width."""
    rows = [np.column_stack([shape[:-1], shape[1:], np.full(len(shape) - 1, lane.getWidth() / 2)])
            for edge in net.getEdges() for lane in edge.getLanes()
            if _is_driving(lane) and len(shape := np.asarray(lane.getShape(), dtype=np.float64)[:, :2]) >= 2]
    return np.concatenate(rows) if rows else np.zeros((0, 5))


def _clearance_m(point: np.ndarray, segments: np.ndarray) -> float:
    """How far ``point`` lies outside the nearest driving lane (negative: inside one)."""
    a, b, half = segments[:, :2], segments[:, 2:4], segments[:, 4]
    ab = b - a
    t = np.clip(np.sum((point - a) * ab, axis=1) / np.maximum(np.sum(ab * ab, axis=1), 1e-12), 0.0, 1.0)
    distance = np.linalg.norm(a + ab * t[:, None] - point, axis=1) - half
    return float(distance.min()) if len(distance) else np.inf


def _clear_pole(pole: np.ndarray, direction: np.ndarray, right: np.ndarray, segments: np.ndarray) -> np.ndarray:
    """The pole moved back along its approach, ``POLE_BACK_STEP_M`` at a time, until it stands
    ``POLE_CLEARANCE_M`` outside every driving lane (on a net whose corners have no sidewalk a right
    turn sweeps over its place past the stop line); where no step back is clear (a junction whose
    lanes wrap around the corner), also away from the road to its right by as many steps; where no
    place is clear, the first one."""
    near = segments[np.min(np.abs(segments[:, :4] - np.tile(pole, 2)), axis=1) < 40.0]
    steps = [(back, 0) for back in range(POLE_BACK_STEPS + 1)]
    steps += [(back, out) for out in range(1, POLE_BACK_STEPS + 1) for back in range(POLE_BACK_STEPS + 1)]
    for back, out in steps:
        candidate = pole - direction * (POLE_BACK_STEP_M * back) + right * (POLE_BACK_STEP_M * out)
        if _clearance_m(candidate, near) >= POLE_SIZE_M / 2 + POLE_CLEARANCE_M:
            return candidate
    return pole
