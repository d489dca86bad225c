"""A pinhole RGB camera on the ego, drawn with OpenCV from the town geometry and a Snapshot.

Painter's algorithm: sky and terrain, then the ground layers (sidewalks, road, zebra stripes, lane
markings, stop lines), then 3-D boxes (vehicles, pedestrians, light poles and heads) far to near.
Polygons are clipped in camera space against the near plane before projection, so nothing behind
the camera is drawn. Camera frame (OpenCV): x right, y down, z forward (the optical axis).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import cv2
import numpy as np

from metdrive_sumo.sensors.geometry import HOUSING_SIZE_M, Boxes, PolygonSet, TownGeometry
from metdrive_sumo.types import EgoState, Snapshot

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
# box faces (front +x, back -x, left +y, right -y, top) as corner indices of _box_corners
_FACE_CORNERS = np.array([[0, 3, 7, 4], [2, 1, 5, 6], [1, 0, 4, 5], [3, 2, 6, 7], [4, 7, 6, 5]])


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


class Camera:
    """Renders uint8 (H, W, 3) RGB images of one town; a pure function of the Snapshot."""

    def __init__(self, config: CameraConfig, geometry: TownGeometry) -> None:
        self.config = config
        self._focal_px = config.focal_px
        self._centre_px = np.array([config.width_px / 2, config.height_px / 2])
        self._half_fov_sin_cos = (np.sin(np.radians(config.hfov_deg) / 2), np.cos(np.radians(config.hfov_deg) / 2))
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
        self._background = np.empty((config.height_px, config.width_px, 3), np.uint8)
        horizon = round(config.height_px / 2 - self._focal_px * np.tan(np.radians(config.pitch_deg)))
        horizon = int(np.clip(horizon, 0, config.height_px))
        self._background[:horizon] = SKY_RGB
        self._background[horizon:] = TERRAIN_RGB
        self._heads = geometry.heads
        structures, housings = geometry.light_boxes()
        self._static_boxes = Boxes.concat([structures, housings])
        static_rgb = [POLE_RGB] * len(structures) + [HOUSING_RGB] * len(housings)
        self._static_rgb = np.array(static_rgb, np.float64).reshape(-1, 3)
        self._first_head = len(structures)
        self._lamps_world = lamp_quads_m(geometry)

    def render(self, snapshot: Snapshot) -> np.ndarray:
        pose = self._pose(snapshot.ego)
        actors, static = snapshot.actors, self._static_boxes
        box_xy = np.concatenate([actors.xy_m.reshape(-1, 2), static.xy_m])
        actor_size = np.column_stack([actors.length_m, actors.width_m, actors.height_m]).reshape(-1, 3)
        box_size = np.concatenate([actor_size, static.size_m])
        # one visibility test for the nearby ground polygons (sorted: drawing order) and all boxes
        ground_index = np.sort(self._ground.grid.query(pose.position_m[:2], self.config.range_m))
        centre = np.concatenate([self._ground.centroid_xy_m[ground_index], box_xy])
        radius = np.concatenate([self._ground.radius_m[ground_index], 0.5 * np.linalg.norm(box_size, axis=1)])
        seen = self._visible(centre, radius, pose)
        ground, ground_counts, ground_groups = self._ground_polygons(ground_index[seen[: len(ground_index)]], pose)
        quads, quad_rgb = self._box_quads(snapshot, np.flatnonzero(seen[len(ground_index) :]), box_xy, box_size, pose)
        counts = np.concatenate([ground_counts, np.full(len(quad_rgb), 4)])
        fixed, firsts, ends = self._clip_and_fix(np.concatenate([ground, quads]), counts)
        image = self._background.copy()
        for group, members in itertools.groupby(zip(ground_groups, firsts, ends), key=lambda member: member[0]):
            polygons = [fixed[a:b] for _, a, b in members if b - a >= 3]
            if polygons:
                cv2.fillPoly(image, polygons, self._group_rgb[group], shift=SHIFT_BITS)
        n_ground = len(ground_counts)
        for rgb, a, b in zip(quad_rgb, firsts[n_ground:], ends[n_ground:]):
            if b - a >= 3:
                cv2.fillConvexPoly(image, fixed[a:b], rgb, shift=SHIFT_BITS)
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
        forward, left, up = np.array([c, s, 0.0]), np.array([-s, c, 0.0]), np.array([0.0, 0.0, 1.0])
        ct, st = np.cos(np.radians(cfg.pitch_deg)), np.sin(np.radians(cfg.pitch_deg))
        rotation = np.stack([-left, -st * forward - ct * up, ct * forward - st * up])
        return _Pose(np.array([x, y, cfg.mount_z_m]), rotation)

    @staticmethod
    def _to_camera(points_world_m: np.ndarray, pose: _Pose) -> np.ndarray:
        return (points_world_m - pose.position_m) @ pose.rotation.T

    def _pixels(self, cam: np.ndarray) -> np.ndarray:
        """Pinhole projection; points nearer than z_near are projected as if at z_near."""
        return cam[:, :2] * (self._focal_px / np.maximum(cam[:, 2:3], self.config.z_near_m)) + self._centre_px

    def _clip_and_fix(self, cam: np.ndarray, counts: np.ndarray) -> tuple[np.ndarray, list[int], list[int]]:
        """Clip flat camera-space polygons to the near plane, project them to OpenCV fixed point.

        Returns the int32 vertices and each polygon's [start, end) in them (empty when clipped away)."""
        clipped, counts = clip_near_plane(cam, counts, self.config.z_near_m)
        fixed = np.round(self._pixels(clipped) * (1 << SHIFT_BITS)).astype(np.int32)
        ends = np.cumsum(counts)
        return fixed, (ends - counts).tolist(), ends.tolist()

    def _visible(self, centre_xy_m: np.ndarray, radius_m: np.ndarray, pose: _Pose) -> np.ndarray:
        """Mask of bounding circles within range and inside the horizontal view."""
        forward_xy = pose.rotation[2, :2] / max(float(np.hypot(*pose.rotation[2, :2])), 1e-9)
        forward, right = ((centre_xy_m - pose.position_m[:2]) @ np.column_stack([forward_xy, pose.rotation[0, :2]])).T
        sin_half, cos_half = self._half_fov_sin_cos
        keep = (np.hypot(forward, right) - radius_m < self.config.range_m) & (forward + radius_m > self.config.z_near_m)
        return keep & ((forward * sin_half - np.abs(right) * cos_half) > -radius_m)

    def _ground_polygons(self, index: np.ndarray, pose: _Pose) -> tuple[np.ndarray, np.ndarray, list[int]]:
        """Camera-space vertices and counts of the ground polygons `index`, with their fill groups."""
        ground = self._ground
        starts, counts = ground.offsets[index], ground.offsets[index + 1] - ground.offsets[index]
        xy = ground.vertices_xy_m[np.repeat(starts - (np.cumsum(counts) - counts), counts) + np.arange(counts.sum())]
        cam = self._to_camera(np.column_stack([xy, np.zeros(len(xy))]), pose)
        return cam, counts, self._ground_group[index].tolist()

    def _box_quads(self, snapshot: Snapshot, index: np.ndarray, box_xy: np.ndarray, box_size: np.ndarray,
                   pose: _Pose) -> tuple[np.ndarray, list[list[int]]]:
        """Camera-space corners (4 per quad) and colours of the seen faces of boxes `index` (actors, then
        poles and heads) and of the lamps, far to near."""
        actors, static = snapshot.actors, self._static_boxes
        n_actors = len(actors)
        centre, size = box_xy[index], box_size[index]
        heading = np.concatenate([actors.heading_rad, static.heading_rad])[index]
        z0 = np.concatenate([np.zeros(n_actors), static.z0_m])[index]
        colour = np.concatenate([actors.color_rgb.reshape(-1, 3).astype(np.float64), self._static_rgb])[index]
        c, s = np.cos(heading), np.sin(heading)
        # a face is seen when the camera is on its outer side; its shade follows its world normal
        d = pose.position_m[:2] - centre
        local_x, local_y = d[:, 0] * c + d[:, 1] * s, -d[:, 0] * s + d[:, 1] * c
        seen = np.column_stack([local_x > size[:, 0] / 2, local_x < -size[:, 0] / 2, local_y > size[:, 1] / 2,
                                local_y < -size[:, 1] / 2, pose.position_m[2] > z0 + size[:, 2]])
        sun_front, sun_left = c * SUN_DIRECTION[0] + s * SUN_DIRECTION[1], -s * SUN_DIRECTION[0] + c * SUN_DIRECTION[1]
        sun = np.column_stack([sun_front, -sun_front, sun_left, -sun_left, np.full(len(c), SUN_DIRECTION[2])])
        face_rgb = colour[:, None, :] * (AMBIENT + (1 - AMBIENT) * np.clip(sun, 0.0, 1.0))[:, :, None]  # (n, 5, 3)
        corners = self._to_camera(_box_corners(centre, z0, heading, size).reshape(-1, 3), pose).reshape(-1, 8, 3)
        box, face = np.nonzero(seen)
        quads, quad_rgb, quad_box = [corners[box[:, None], _FACE_CORNERS[face]]], [face_rgb[box, face]], [box]
        head = index - n_actors - self._first_head
        lit_heads = np.flatnonzero((head >= 0) & seen[:, 0])  # heads whose front (lamp side) is seen
        if len(lit_heads):
            heads = head[lit_heads]
            lamps = self._to_camera(self._lamps_world[heads].reshape(-1, 3), pose).reshape(-1, 4, 3)
            states = snapshot.tls_states
            lit = np.array([lamps_lit(states.get(self._heads.tls_ids[h], ""), int(self._heads.link_index[h]))
                            for h in heads.tolist()])
            quads.append(lamps)
            quad_rgb.append(np.where(lit[:, :, None], LAMP_LIT_RGB, LAMP_DARK_RGB).reshape(-1, 3))
            quad_box.append(np.repeat(lit_heads, 3))
        quads, quad_box = np.concatenate(quads), np.concatenate(quad_box)
        box_depth = corners[:, :, 2].mean(axis=1)
        order = np.lexsort((np.arange(len(quad_box)), -box_depth[quad_box]))  # far boxes first, lamps after their head
        return quads[order].reshape(-1, 3), np.clip(np.concatenate(quad_rgb)[order], 0, 255).astype(np.uint8).tolist()


def lamps_lit(state: str, link_index: int) -> tuple[bool, bool, bool]:
    """Which of the (red, yellow, green) lamps a head shows for a SUMO state string."""
    letter = state[link_index] if 0 <= link_index < len(state) else "O"
    return letter in "rRu", letter in "yYuo", letter in "gGs"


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


def _box_corners(centre_xy: np.ndarray, z0: np.ndarray, heading: np.ndarray, size: np.ndarray) -> np.ndarray:
    """(n, 8, 3) corners: bottom ring (+x+y, -x+y, -x-y, +x-y), then the top ring in the same order."""
    sx = np.array([1, -1, -1, 1, 1, -1, -1, 1]) * 0.5
    sy = np.array([1, 1, -1, -1, 1, 1, -1, -1]) * 0.5
    lx, ly = size[:, :1] * sx, size[:, 1:2] * sy
    c, s = np.cos(heading)[:, None], np.sin(heading)[:, None]
    z = z0[:, None] + size[:, 2:3] * np.array([0, 0, 0, 0, 1, 1, 1, 1])
    return np.stack([centre_xy[:, :1] + c * lx - s * ly, centre_xy[:, 1:2] + s * lx + c * ly, z], axis=2)


def clip_near_plane(vertices: np.ndarray, counts: np.ndarray, near: float) -> tuple[np.ndarray, np.ndarray]:
    """Sutherland-Hodgman clip of flat camera-space polygons (vertices (V, 3), counts (M,)) to depth >= near.

    Each vertex emits itself if in front and the crossing point if its edge to the next vertex
    crosses the plane; a polygon wholly behind ends up with no vertices. Every count must be >= 1."""
    in_front = vertices[:, 2] >= near
    if in_front.all():
        return vertices, counts
    ends = np.cumsum(counts)
    following = np.arange(1, len(vertices) + 1)
    following[ends - 1] = ends - counts  # the last vertex of a polygon wraps to its first
    a, b = vertices, vertices[following]
    a_in, b_in = in_front, in_front[following]
    crossing = a_in != b_in
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(crossing, (near - a[:, 2]) / (b[:, 2] - a[:, 2]), 0.0)
    emitted = np.stack([a, a + (b - a) * t[:, None]], axis=1)  # (V, 2, 3)
    keep = np.column_stack([a_in, crossing])
    kept_per_vertex = keep.sum(axis=1)
    return emitted[keep], np.add.reduceat(kept_per_vertex, ends - counts)
