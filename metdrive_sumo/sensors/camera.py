"""A pinhole RGB camera on the ego, drawn with OpenCV from the town geometry and a Snapshot.

Painter's algorithm: sky and terrain, then the ground layers (sidewalks, road, zebra stripes, lane
markings, stop lines), then 3-D boxes (vehicles, pedestrians, light poles and heads) far to near.
Polygons are clipped in camera space against the near plane before projection, so nothing behind
the camera is drawn. Camera frame (OpenCV): x right, y down, z forward (the optical axis).
"""

from __future__ import annotations

import itertools
import operator
from dataclasses import dataclass

import cv2
import numpy as np

from metdrive_sumo.sensors.geometry import HOUSING_SIZE_M, Boxes, PolygonSet, TownGeometry
from metdrive_sumo.types import Actors, EgoState, Snapshot

SHIFT_BITS = 3  # sub-pixel precision of the OpenCV fills
SKY_RGB = (150, 190, 230)
TERRAIN_RGB = (96, 118, 80)
SIDEWALK_RGB = (168, 166, 160)
ROAD_RGB = (72, 72, 76)
WHITE_RGB = (235, 235, 235)
YELLOW_RGB = (235, 190, 40)
POLE_RGB = (110, 110, 115)
HOUSING_RGB = (30, 30, 30)
AMBIENT = 0.6  # shade of a box face turned away from the sun
SUN_DIRECTION = np.array([0.35, 0.25, 0.9]) / np.linalg.norm([0.35, 0.25, 0.9])
LAMP_SIZE_M = 0.34
LAMP_HEIGHTS_M = (0.38, 0.0, -0.38)  # red, yellow, green lamp centres relative to the head centre
LAMP_LIT_RGB = np.array([(255, 40, 30), (255, 200, 0), (40, 235, 90)], dtype=np.float64)
LAMP_DARK_RGB = np.array([(70, 25, 25), (70, 60, 20), (20, 60, 35)], dtype=np.float64)
# box faces (front +x, back -x, left +y, right -y, top) as indices of the corners below
_FACE_CORNERS = np.array([[0, 3, 7, 4], [2, 1, 5, 6], [1, 0, 4, 5], [3, 2, 6, 7], [4, 7, 6, 5]])
# box corners (bottom ring +x+y, -x+y, -x-y, +x-y, then the top ring) in units of length, width, height
_CORNER_X = np.array([1, -1, -1, 1, 1, -1, -1, 1]) * 0.5
_CORNER_Y = np.array([1, 1, -1, -1, 1, 1, -1, -1]) * 0.5
_CORNER_UP = np.array([0, 0, 0, 0, 1, 1, 1, 1])
# the sun's component along each face normal is cos(heading) * _SUN_BY_COS + sin(heading) * _SUN_BY_SIN + _SUN_CONSTANT
_SUN_BY_COS = np.array([SUN_DIRECTION[0], -SUN_DIRECTION[0], SUN_DIRECTION[1], -SUN_DIRECTION[1], 0.0])
_SUN_BY_SIN = np.array([SUN_DIRECTION[1], -SUN_DIRECTION[1], -SUN_DIRECTION[0], SUN_DIRECTION[0], 0.0])
_SUN_CONSTANT = np.array([0.0, 0.0, 0.0, 0.0, SUN_DIRECTION[2]])
_SIZE = slice(4, 7)  # length, width, height columns of a box row (see _actor_boxes)
_UP = np.array([0.0, 0.0, 1.0])


@dataclass(frozen=True)
class CameraConfig:
    """Image size, horizontal field of view and the mount pose relative to the ego box centre."""

    width_px: int = 320
    height_px: int = 96
    hfov_deg: float = 110.0
    mount_x_m: float = -1.5
    mount_y_m: float = 0.0
    mount_z_m: float = 2.0
    pitch_deg: float = 0.0  # positive looks down
    range_m: float = 60.0  # nothing farther is drawn
    z_near_m: float = 0.3

    def __post_init__(self) -> None:
        if self.width_px < 8 or self.height_px < 8:
            raise ValueError(f"camera image must be at least 8x8 px, got {self.width_px}x{self.height_px}")
        if not 10.0 <= self.hfov_deg <= 170.0:
            raise ValueError(f"camera hfov_deg must be in [10, 170], got {self.hfov_deg}")
        if not 0.0 < self.z_near_m < self.range_m:
            raise ValueError(f"camera needs 0 < z_near_m < range_m, got {self.z_near_m}, {self.range_m}")

    @property
    def focal_px(self) -> float:
        return self.width_px / 2 / np.tan(np.radians(self.hfov_deg) / 2)


@dataclass(frozen=True)
class _Pose:
    position_m: np.ndarray  # (3,) camera centre in the world
    rotation: np.ndarray  # (3, 3) rows: camera x, y, z axes in world coordinates


@dataclass(frozen=True)
class _NearbyGround:
    """The ground polygons of one grid window (a range query's cells), in drawing order."""

    window: tuple[int, int, int, int]
    centre_xy_m: np.ndarray  # (K, 2) bounding circles
    radius_m: np.ndarray  # (K,)
    counts: np.ndarray  # (K,) vertices per polygon
    groups: np.ndarray  # (K,) fill group
    vertices_m: np.ndarray  # (V, 3) the polygons' vertices one after another, z = 0
    owner: np.ndarray  # (V,) the polygon (0..K-1) of each vertex


class Camera:
    """Renders uint8 (H, W, 3) RGB images of one town; a pure function of the Snapshot."""

    def __init__(self, config: CameraConfig, geometry: TownGeometry) -> None:
        self.config = config
        self._focal_px = config.focal_px
        self._centre_px = np.array([config.width_px / 2, config.height_px / 2])
        self._half_fov_sin_cos = (np.sin(np.radians(config.hfov_deg) / 2), np.cos(np.radians(config.hfov_deg) / 2))
        cos_pitch, sin_pitch = np.cos(np.radians(config.pitch_deg)), np.sin(np.radians(config.pitch_deg))
        # camera y and z axes: -sin_pitch * forward - cos_pitch * up and cos_pitch * forward - sin_pitch * up
        self._pitch_forward = np.array([[-sin_pitch], [cos_pitch]])
        self._pitch_up = np.array([cos_pitch * _UP, sin_pitch * _UP])
        road = PolygonSet.concat([geometry.lanes.subset(~geometry.lane_is_internal), geometry.junctions])
        # OpenCV fills a list of polygons even-odd, so one fill call takes only polygons that never
        # overlap or share an edge inexactly: the pieces of one lane, one junction, or a layer of markings
        layers = [  # (polygons, colour, whether each SUMO element is a fill group of its own), in drawing order
            (road, ROAD_RGB, True),
            (geometry.sidewalks, SIDEWALK_RGB, True),  # after the road: junction shapes enclose walking areas
            (geometry.zebra_stripes, WHITE_RGB, False),
            (geometry.dashed_lines, WHITE_RGB, False),
            (geometry.solid_lines, WHITE_RGB, False),
            (geometry.centre_lines, YELLOW_RGB, False),
            (geometry.stop_lines, WHITE_RGB, False),
        ]
        self._ground = PolygonSet.concat([polygons for polygons, _, _ in layers])
        keys = [(k, element if by_element else "") for k, (polygons, _, by_element) in enumerate(layers)
                for element in polygons.ids]
        codes: dict[tuple[int, str], int] = {}
        # fill group of each ground polygon, non-decreasing along the drawing order
        self._ground_group = np.array([codes.setdefault(key, len(codes)) for key in keys], dtype=np.int64)
        self._group_rgb = [layers[layer][1] for layer, _ in codes]
        self._nearby = self._nearby_ground((0, 0, -1, -1))  # an empty window until the first render
        self._background = np.empty((config.height_px, config.width_px, 3), np.uint8)
        horizon = round(config.height_px / 2 - self._focal_px * np.tan(np.radians(config.pitch_deg)))
        horizon = int(np.clip(horizon, 0, config.height_px))
        self._background[:horizon] = SKY_RGB
        self._background[horizon:] = TERRAIN_RGB
        self._heads = geometry.heads
        structures, housings = geometry.light_boxes()
        static = Boxes.concat([structures, housings])
        static_rgb = np.array([POLE_RGB] * len(structures) + [HOUSING_RGB] * len(housings), np.float64).reshape(-1, 3)
        self._static_boxes = np.column_stack([static.xy_m, static.z0_m, static.heading_rad, static.size_m, static_rgb])
        self._static_radius_m = 0.5 * np.linalg.norm(static.size_m, axis=1)
        self._first_head = len(structures)
        self._lamps_world = lamp_quads_m(geometry)

    def render(self, snapshot: Snapshot) -> np.ndarray:
        pose = self._pose(snapshot.ego)
        actors = snapshot.actors
        boxes = np.concatenate([_actor_boxes(actors), self._static_boxes])
        # one visibility test for the nearby ground polygons (in drawing order) and all boxes
        window = self._ground.grid.window(pose.position_m[:2], self.config.range_m)
        if window != self._nearby.window:
            self._nearby = self._nearby_ground(window)
        near = self._nearby
        centre = np.concatenate([near.centre_xy_m, boxes[:, :2]])
        actor_radius = 0.5 * np.linalg.norm(boxes[: len(actors), _SIZE], axis=1)
        seen = self._visible(centre, np.concatenate([near.radius_m, actor_radius, self._static_radius_m]), pose)
        seen_ground = seen[: len(near.counts)]
        ground = self._to_camera(near.vertices_m.compress(seen_ground.take(near.owner), axis=0), pose)
        ground_counts, ground_groups = near.counts[seen_ground], near.groups[seen_ground]
        seen_boxes = np.flatnonzero(seen[len(near.counts) :])
        boxes = boxes.take(seen_boxes, axis=0)  # take, compress: faster than fancy indexing
        quads, quad_rgb = self._box_quads(boxes, seen_boxes - len(actors), snapshot.tls_states, snapshot.time_s, pose)
        counts = np.concatenate([ground_counts, np.full(len(quad_rgb), 4)])
        fixed, counts = self._clip_and_fix(np.concatenate([ground, quads]), counts)
        return self._draw(fixed, counts, ground_groups, quad_rgb)

    def _draw(self, fixed: np.ndarray, counts: np.ndarray, ground_groups: np.ndarray,
              quad_rgb: np.ndarray) -> np.ndarray:
        """The background with the polygons (`counts` vertices each in `fixed`: the ground ones, then the
        box quads) filled, the ground group by group, the quads one by one; clipped-away ones skipped."""
        ends = np.cumsum(counts)
        polygons = [fixed[a:b] for a, b in zip((ends - counts).tolist(), ends.tolist())]
        image = self._background.copy()
        for group, members in itertools.groupby(zip(ground_groups.tolist(), polygons), key=operator.itemgetter(0)):
            drawn = [polygon for _, polygon in members if len(polygon) >= 3]
            if drawn:
                cv2.fillPoly(image, drawn, self._group_rgb[group], shift=SHIFT_BITS)
        for rgb, polygon in zip(quad_rgb.tolist(), polygons[len(ground_groups) :]):
            if len(polygon) >= 3:
                cv2.fillConvexPoly(image, polygon, rgb, shift=SHIFT_BITS)
        return image

    def project(self, points_world_m: np.ndarray, ego: EgoState) -> np.ndarray:
        """(N, 3) world points -> (N, 2) pixels (u right, v down); NaN for points behind the near plane."""
        cam = self._to_camera(np.asarray(points_world_m, dtype=np.float64).reshape(-1, 3), self._pose(ego))
        uv = self._pixels(cam)
        uv[cam[:, 2] < self.config.z_near_m] = np.nan
        return uv

    def _pose(self, ego: EgoState) -> _Pose:
        cfg = self.config
        c, s = np.cos(ego.heading_rad), np.sin(ego.heading_rad)
        x = ego.x_m + c * cfg.mount_x_m - s * cfg.mount_y_m
        y = ego.y_m + s * cfg.mount_x_m + c * cfg.mount_y_m
        rotation = np.empty((3, 3))
        rotation[0] = s, -c, -0.0  # minus the left axis (-s, c, 0)
        np.subtract(self._pitch_forward * np.array([c, s, 0.0]), self._pitch_up, out=rotation[1:])
        return _Pose(np.array([x, y, cfg.mount_z_m]), rotation)

    @staticmethod
    def _to_camera(points_world_m: np.ndarray, pose: _Pose) -> np.ndarray:
        return (points_world_m - pose.position_m) @ pose.rotation.T

    def _pixels(self, cam: np.ndarray) -> np.ndarray:
        """Pinhole projection; points nearer than z_near are projected as if at z_near."""
        return cam[:, :2] * (self._focal_px / np.maximum(cam[:, 2:3], self.config.z_near_m)) + self._centre_px

    def _clip_and_fix(self, cam: np.ndarray, counts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Clip flat camera-space polygons to the near plane, project them to OpenCV fixed point: the int32
        vertices and each polygon's vertex count (0 when clipped away)."""
        clipped, counts = clip_near_plane(cam, counts, self.config.z_near_m)
        return np.round(self._pixels(clipped) * (1 << SHIFT_BITS)).astype(np.int32), counts

    def _nearby_ground(self, window: tuple[int, int, int, int]) -> _NearbyGround:
        """The ground polygons in a grid window, cached while the camera stays in it."""
        ground = self._ground
        index = np.sort(ground.grid.cells(window))
        starts, counts = ground.offsets[index], ground.offsets[index + 1] - ground.offsets[index]
        xy = ground.vertices_xy_m[np.repeat(starts - (np.cumsum(counts) - counts), counts) + np.arange(counts.sum())]
        return _NearbyGround(window, ground.centroid_xy_m[index], ground.radius_m[index], counts,
                             self._ground_group[index], np.column_stack([xy, np.zeros(len(xy))]),
                             np.repeat(np.arange(len(index)), counts))

    def _visible(self, centre_xy_m: np.ndarray, radius_m: np.ndarray, pose: _Pose) -> np.ndarray:
        """Mask of bounding circles within range and inside the horizontal view."""
        (fx, fy), (rx, ry) = pose.rotation[2, :2].tolist(), pose.rotation[0, :2].tolist()
        norm = max(float(np.hypot(fx, fy)), 1e-9)
        fx, fy = fx / norm, fy / norm
        forward, right = ((centre_xy_m - pose.position_m[:2]) @ np.array([[fx, rx], [fy, ry]])).T
        sin_half, cos_half = self._half_fov_sin_cos
        keep = (np.hypot(forward, right) - radius_m < self.config.range_m) & (forward + radius_m > self.config.z_near_m)
        return keep & ((forward * sin_half - np.abs(right) * cos_half) > -radius_m)

    def _box_quads(self, boxes: np.ndarray, static_index: np.ndarray, tls_states: dict[str, str], time_s: float,
                   pose: _Pose) -> tuple[np.ndarray, np.ndarray]:
        """Camera-space corners (4 per quad) and colours of the seen faces of `boxes` (rows of _actor_boxes;
        static_index: each box's index among the poles and heads, negative for actors) and of the lamps,
        far to near."""
        centre, z0, size, colour = boxes[:, :2], boxes[:, 2], boxes[:, _SIZE], boxes[:, 7:]
        heading = np.ascontiguousarray(boxes[:, 3])
        c, s = np.cos(heading), np.sin(heading)
        # a face is seen when the camera is on its outer side; its shade follows its world normal
        d = pose.position_m[:2] - centre
        local_x, local_y = d[:, 0] * c + d[:, 1] * s, -d[:, 0] * s + d[:, 1] * c
        half = size / 2
        seen = np.array([local_x > half[:, 0], local_x < -half[:, 0], local_y > half[:, 1], local_y < -half[:, 1],
                         pose.position_m[2] > z0 + size[:, 2]]).T  # (n, 5) per face
        sun = c[:, None] * _SUN_BY_COS + s[:, None] * _SUN_BY_SIN + _SUN_CONSTANT
        shade = AMBIENT + (1 - AMBIENT) * np.minimum(np.maximum(sun, 0.0), 1.0)
        corners = np.empty((len(boxes), 8, 3))
        lx, ly = size[:, :1] * _CORNER_X, size[:, 1:2] * _CORNER_Y
        corners[:, :, 0] = centre[:, :1] + c[:, None] * lx - s[:, None] * ly
        corners[:, :, 1] = centre[:, 1:2] + s[:, None] * lx + c[:, None] * ly
        corners[:, :, 2] = z0[:, None] + size[:, 2:3] * _CORNER_UP
        corners = self._to_camera(corners.reshape(-1, 3), pose).reshape(-1, 8, 3)
        box, face = np.nonzero(seen)
        quads = corners.reshape(-1, 3).take((box * 8)[:, None] + _FACE_CORNERS[face], axis=0)  # (q, 4, 3)
        quad_rgb, quad_box = colour[box] * shade[box, face, None], box
        head = static_index - self._first_head
        lit_heads = np.flatnonzero((head >= 0) & seen[:, 0])  # heads whose front (lamp side) is seen
        if len(lit_heads):
            heads = head[lit_heads]
            lamps = self._to_camera(self._lamps_world[heads].reshape(-1, 3), pose).reshape(-1, 4, 3)
            lit = np.array([lamps_lit(tls_states.get(self._heads.tls_ids[h], ""), int(self._heads.link_index[h]),
                                      time_s) for h in heads.tolist()])
            quads = np.concatenate([quads, lamps])
            quad_rgb = np.concatenate([quad_rgb, np.where(lit[:, :, None], LAMP_LIT_RGB, LAMP_DARK_RGB).reshape(-1, 3)])
            quad_box = np.concatenate([quad_box, np.repeat(lit_heads, 3)])
        box_depth = corners[:, :, 2].sum(axis=1) / 8  # mean depth of the corners
        order = np.argsort(-box_depth[quad_box], kind="stable")  # far boxes first, lamps after their head
        # shades are at most 1, so the colours stay within 0..255
        return quads.take(order, axis=0).reshape(-1, 3), quad_rgb[order].astype(np.uint8)


def _actor_boxes(actors: Actors) -> np.ndarray:
    """(N, 10) rows x, y, z0, heading, length, width, height, r, g, b of the actors' boxes."""
    return np.column_stack([actors.xy_m.reshape(-1, 2), np.zeros(len(actors)), actors.heading_rad, actors.length_m,
                            actors.width_m, actors.height_m, actors.color_rgb.reshape(-1, 3)])


BLINK_PERIOD_S = 1.0  # SUMO's "o" (off, blinking): the yellow lamp lit for the first half of each period


def lamps_lit(state: str, link_index: int, time_s: float) -> tuple[bool, bool, bool]:
    """Which of the (red, yellow, green) lamps a head shows for a SUMO state string at ``time_s``."""
    letter = state[link_index] if 0 <= link_index < len(state) else "O"
    blink_on = letter == "o" and time_s % BLINK_PERIOD_S < BLINK_PERIOD_S / 2
    return letter in "rRu", letter in "yYu" or blink_on, letter in "gGs"


def lamp_quads_m(geometry: TownGeometry) -> np.ndarray:
    """(K, 3, 4, 3) world corners of each head's red, yellow and green lamp, just in front of the housing."""
    heads = geometry.heads
    facing = np.column_stack([np.cos(heads.facing_rad), np.sin(heads.facing_rad), np.zeros(len(heads))])
    side = np.column_stack([-facing[:, 1], facing[:, 0], np.zeros(len(heads))])
    centre = np.column_stack([heads.xy_m, heads.z_m]) + facing * (HOUSING_SIZE_M[0] / 2 + 0.02)
    half = LAMP_SIZE_M / 2
    square = np.array([[-half, -half], [half, -half], [half, half], [-half, half]])  # (side, up) offsets
    up = np.array([0.0, 0.0, 1.0])
    quads = np.zeros((len(heads), 3, 4, 3))
    for lamp, dz in enumerate(LAMP_HEIGHTS_M):
        quads[:, lamp] = centre[:, None, :] + side[:, None, :] * square[:, 0, None] + up * (dz + square[:, 1, None])
    return quads


def clip_near_plane(vertices: np.ndarray, counts: np.ndarray, near: float) -> tuple[np.ndarray, np.ndarray]:
    """Sutherland-Hodgman clip of flat camera-space polygons (vertices (V, 3), counts (M,)) to depth >= near.

    Each vertex emits itself if in front and the crossing point if its edge to the next vertex
    crosses the plane; a polygon wholly behind ends up with no vertices. Every count must be >= 1."""
    in_front = vertices[:, 2] >= near
    if in_front.all():
        return vertices, counts
    ends = np.cumsum(counts)
    starts = ends - counts
    following = np.arange(1, len(vertices) + 1)
    following[ends - 1] = starts  # the last vertex of a polygon wraps to its first
    crossing = np.flatnonzero(in_front != in_front.take(following))  # vertices whose edge crosses the plane
    a, b = vertices.take(crossing, axis=0), vertices.take(following.take(crossing), axis=0)  # take: fast gathers
    t = (near - a[:, 2]) / (b[:, 2] - a[:, 2])
    emitted = np.empty((len(vertices), 2, 3))  # each vertex, then its edge's crossing point
    emitted[:, 0] = vertices
    emitted[crossing, 1] = a + (b - a) * t[:, None]
    keep = np.zeros((len(vertices), 2), bool)
    keep[:, 0] = in_front
    keep[crossing, 1] = True
    keep = keep.reshape(-1)
    return emitted.reshape(-1, 3).compress(keep, axis=0), np.add.reduceat(keep, 2 * starts, dtype=np.int64)
