"""A spinning multi-beam LiDAR, ray-cast analytically against the ground and upright boxes.

Ray j of a channel points j * azimuth_resolution_deg counter-clockwise from forward; all azimuths
are sampled at the same instant (no rolling-shutter skew). Obstacles are the actors' boxes and the
traffic-light poles, arms and heads; each box is tested only by the rays inside its azimuth span,
so the work grows with what is near, not with the number of rays.
Output: (N, 4) float32 x, y, z, intensity in the sensor frame (x forward, y left, z up, origin at
the sensor), rays without a hit within range dropped.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from metdrive_sumo.sensors.geometry import Boxes, TownGeometry
from metdrive_sumo.types import ActorKind, Snapshot

GROUND_INTENSITY = 0.2  # return intensity by what is hit (no reflectance model)
VEHICLE_INTENSITY = 0.6
PEDESTRIAN_INTENSITY = 0.4  # pedestrians and bicycles
STRUCTURE_INTENSITY = 0.8
_VEHICLE = int(ActorKind.VEHICLE)  # a plain int compares faster with an int8 array than the enum
# columns of a box row (see _box_rows) after x, y
_COS, _SIN, _HALF_LENGTH, _HALF_WIDTH, _REACH, _Z_LO, _Z_HI, _INTENSITY = range(2, 10)
_CORNER_X = np.array([1, -1, -1, 1])  # footprint corners in units of the half length and half width
_CORNER_Y = np.array([1, 1, -1, -1])


@dataclass(frozen=True)
class LidarConfig:
    """Beam layout, range, noise and the mount pose relative to the ego box centre."""

    channels: int = 16
    upper_fov_deg: float = 5.0
    lower_fov_deg: float = -25.0
    azimuth_resolution_deg: float = 1.0
    range_m: float = 50.0
    mount_x_m: float = 1.3
    mount_y_m: float = 0.0
    mount_z_m: float = 2.5
    range_noise_std_m: float = 0.0
    dropout_probability: float = 0.0

    def __post_init__(self) -> None:
        if self.channels < 1:
            raise ValueError(f"lidar channels must be >= 1, got {self.channels}")
        if not -90.0 < self.lower_fov_deg <= self.upper_fov_deg < 90.0:
            raise ValueError("lidar needs -90 < lower_fov_deg <= upper_fov_deg < 90, "
                             f"got {self.lower_fov_deg}, {self.upper_fov_deg}")
        if not 0.0 < self.azimuth_resolution_deg <= 45.0:
            raise ValueError(f"lidar azimuth_resolution_deg must be in (0, 45], got {self.azimuth_resolution_deg}")
        if self.range_m <= 0.0 or self.mount_z_m <= 0.0:
            raise ValueError(f"lidar range_m and mount_z_m must be positive, got {self.range_m}, {self.mount_z_m}")
        if self.range_noise_std_m < 0.0 or not 0.0 <= self.dropout_probability < 1.0:
            raise ValueError("lidar range_noise_std_m must be >= 0 and dropout_probability in [0, 1)")

    @property
    def azimuths(self) -> int:
        return int(round(360.0 / self.azimuth_resolution_deg))

    @property
    def elevations_rad(self) -> np.ndarray:
        return np.radians(np.linspace(self.upper_fov_deg, self.lower_fov_deg, self.channels))


class Lidar:
    """Casts every ray of a spin from the ego's sensor mount; a pure function of the Snapshot (and rng)."""

    def __init__(self, config: LidarConfig, geometry: TownGeometry) -> None:
        self.config = config
        structures, housings = geometry.light_boxes()
        static = Boxes.concat([structures, housings])
        self._static_boxes = _box_rows(static.xy_m, static.heading_rad, static.size_m, static.z0_m - config.mount_z_m,
                                       np.full(len(static), STRUCTURE_INTENSITY))
        self._azimuth_step_rad = 2 * np.pi / config.azimuths
        self._azimuth_rad = np.arange(config.azimuths) * self._azimuth_step_rad
        self._slope = np.tan(config.elevations_rad)  # dz per metre of horizontal distance, (C,)
        self._secant = np.sqrt(1 + self._slope**2)  # 3-D range per metre of horizontal distance
        self._flat = self._slope == 0
        with np.errstate(divide="ignore"):
            self._inverse_slope = np.where(self._flat, 0.0, 1.0 / self._slope)
        self._max_distance_m = config.range_m / self._secant  # horizontal reach of each channel
        # per ray (azimuth-major): horizontal unit direction and slope, and the ground's distance
        cos_az, sin_az = np.cos(self._azimuth_rad)[:, None], np.sin(self._azimuth_rad)[:, None]
        self._ray_xyz = np.stack(np.broadcast_arrays(cos_az, sin_az, self._slope[None, :]), axis=2).reshape(-1, 3)
        with np.errstate(divide="ignore"):
            ground = np.where(self._slope < 0, config.mount_z_m / -self._slope, np.inf)
        ground = np.tile(np.where(ground * self._secant <= config.range_m, ground, np.inf), config.azimuths)
        self._ground_distance_m = ground  # (A * C,)
        self._ground_ray = np.flatnonzero(np.isfinite(ground))
        self._ground_ray_distance_m = ground[self._ground_ray]
        self._ground_points = np.column_stack([self._ray_xyz[self._ground_ray] * ground[self._ground_ray, None],
                                               np.full(len(self._ground_ray), GROUND_INTENSITY)]).astype(np.float32)

    def scan(self, snapshot: Snapshot, rng: np.random.Generator | None = None) -> np.ndarray:
        cfg = self.config
        if rng is None and (cfg.range_noise_std_m > 0 or cfg.dropout_probability > 0):
            raise ValueError("lidar noise or dropout needs an np.random.Generator (rng)")
        ego = snapshot.ego
        c, s = np.cos(ego.heading_rad), np.sin(ego.heading_rad)
        origin = np.array([ego.x_m + c * cfg.mount_x_m - s * cfg.mount_y_m,
                           ego.y_m + s * cfg.mount_x_m + c * cfg.mount_y_m])
        ray, box_distance, box_intensity = self._cast_boxes(snapshot, origin, ego.heading_rad)
        # the nearest box hit of each ray, kept where it is nearer than the ground
        distance = self._ground_distance_m.copy()  # (A * C,) horizontal metres to the first hit
        np.minimum.at(distance, ray, box_distance)
        nearest = np.flatnonzero(box_distance == distance[ray])
        # the first of the nearest hits of each ray (boxes in input order), rays ascending
        first_hit = np.full(len(distance), len(nearest))
        np.minimum.at(first_hit, ray[nearest], np.arange(len(nearest)))
        box_ray = np.flatnonzero(first_hit < len(nearest))
        first = nearest[first_hit[box_ray]]
        ground_kept = distance.take(self._ground_ray) == self._ground_ray_distance_m
        n_ground = int(np.count_nonzero(ground_kept))
        points = np.empty((n_ground + len(box_ray), 4), np.float32)
        points[:n_ground] = self._ground_points.compress(ground_kept, axis=0)
        points[n_ground:, :3] = self._ray_xyz.take(box_ray, axis=0) * box_distance[first, None]
        points[n_ground:, 3] = box_intensity[first]
        if cfg.range_noise_std_m > 0:
            distance_3d = np.linalg.norm(points[:, :3], axis=1)
            noisy = np.maximum(distance_3d + rng.normal(0.0, cfg.range_noise_std_m, len(points)), 0.0)
            scale = noisy / np.maximum(distance_3d, 1e-9)
            points[:, :3] *= scale[:, None].astype(np.float32)
        if cfg.dropout_probability > 0:
            points = points[rng.random(len(points)) >= cfg.dropout_probability]
        return points

    def _cast_boxes(self, snapshot: Snapshot, origin: np.ndarray,
                    heading_rad: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(ray index, horizontal hit distance, intensity) of every ray-box hit within range."""
        cfg = self.config
        actors = snapshot.actors
        intensity = np.where(np.asarray(actors.kind) == _VEHICLE, VEHICLE_INTENSITY, PEDESTRIAN_INTENSITY)
        size = np.column_stack([actors.length_m, actors.width_m, actors.height_m]).reshape(-1, 3)
        actor_rows = _box_rows(actors.xy_m.reshape(-1, 2), actors.heading_rad, size,
                               np.full(len(actors), -cfg.mount_z_m), intensity)
        boxes = np.concatenate([actor_rows, self._static_boxes])
        rel = boxes[:, :2] - origin
        c, s = boxes[:, _COS], boxes[:, _SIN]
        ox, oy = -(rel[:, 0] * c + rel[:, 1] * s), rel[:, 0] * s - rel[:, 1] * c  # sensor in each box frame
        outside = (np.abs(ox) > boxes[:, _HALF_LENGTH]) | (np.abs(oy) > boxes[:, _HALF_WIDTH])
        in_range = np.hypot(rel[:, 0], rel[:, 1]) - boxes[:, _REACH] < cfg.range_m
        near = np.flatnonzero(outside & in_range)
        if len(near) == 0:
            return np.zeros(0, np.int64), np.zeros(0), np.zeros(0)
        boxes, rel, ox, oy = boxes.take(near, axis=0), rel.take(near, axis=0), ox.take(near), oy.take(near)
        c, s, half = boxes[:, _COS, None], boxes[:, _SIN, None], boxes[:, _HALF_LENGTH : _HALF_WIDTH + 1]
        # azimuth span of each box, relative to the sensor heading, from its footprint corners
        sx, sy = _CORNER_X * half[:, :1], _CORNER_Y * half[:, 1:]
        corner_angle = np.arctan2(rel[:, 1:] + s * sx + c * sy, rel[:, :1] + c * sx - s * sy)
        centre_angle = np.arctan2(rel[:, 1], rel[:, 0])[:, None]
        delta = (corner_angle - centre_angle + np.pi) % (2 * np.pi) - np.pi
        step = self._azimuth_step_rad
        relative = centre_angle[:, 0] - heading_rad
        first = np.ceil((relative + delta.min(axis=1)) / step).astype(np.int64)
        count = np.maximum(np.floor((relative + delta.max(axis=1)) / step).astype(np.int64) - first + 1, 0)
        box = np.arange(len(near)).repeat(count)
        if len(box) == 0:
            return np.zeros(0, np.int64), np.zeros(0), np.zeros(0)
        azimuth = (np.arange(len(box)) + (first - (count.cumsum() - count)).repeat(count)) % cfg.azimuths
        # 2-D slab test in each box frame; t is the horizontal distance along the ray
        world_angle = heading_rad + self._azimuth_rad[azimuth]
        dx, dy = np.cos(world_angle), np.sin(world_angle)
        cb, sb = c[box, 0], s[box, 0]
        ux, uy = dx * cb + dy * sb, -dx * sb + dy * cb
        # per box: distances to its four side planes along the box axes, then per ray
        sides = np.array([-half[:, 0] - ox, half[:, 0] - ox, -half[:, 1] - oy, half[:, 1] - oy]).T.take(box, axis=0)
        with np.errstate(divide="ignore", invalid="ignore"):
            tx1, tx2, ty1, ty2 = sides[:, 0] / ux, sides[:, 1] / ux, sides[:, 2] / uy, sides[:, 3] / uy
            t_in = np.maximum(np.maximum(np.minimum(tx1, tx2), np.minimum(ty1, ty2)), 0.0)
            t_out = np.minimum(np.maximum(tx1, tx2), np.maximum(ty1, ty2))
        # vertical slab per box and channel: the ray height slope * t must lie in [z_lo, z_hi]
        z_lo, z_hi = boxes[:, _Z_LO], boxes[:, _Z_HI]
        za, zb = z_lo[:, None] * self._inverse_slope, z_hi[:, None] * self._inverse_slope
        tz_in, tz_out = np.minimum(za, zb), np.maximum(za, zb)
        if self._flat.any():  # a level ray hits at any distance if the box spans the sensor height
            straddles = (z_lo <= 0) & (z_hi >= 0)
            tz_in[:, self._flat] = np.where(straddles, 0.0, np.inf)[:, None]
            tz_out[:, self._flat] = np.inf
        t_hit = np.maximum(t_in[:, None], tz_in.take(box, axis=0))
        valid = (t_hit <= np.minimum(t_out[:, None], tz_out.take(box, axis=0))) & (t_hit <= self._max_distance_m)
        hit = np.flatnonzero(valid)  # pair * channels + channel
        pair = hit // cfg.channels
        ray = azimuth.take(pair) * cfg.channels + (hit - pair * cfg.channels)
        return ray, t_hit.reshape(-1).take(hit), boxes[:, _INTENSITY].take(box.take(pair))


def _box_rows(xy_m: np.ndarray, heading_rad: np.ndarray, size_m: np.ndarray, z_lo_m: np.ndarray,
              intensity: np.ndarray) -> np.ndarray:
    """(n, 10) rows x, y, cos and sin of the heading, half length, half width, footprint circumradius,
    bottom and top relative to the sensor (z_lo_m is the bottom's), return intensity of n boxes."""
    half = size_m[:, :2] / 2
    return np.column_stack([xy_m, np.cos(heading_rad), np.sin(heading_rad), half, np.hypot(half[:, 0], half[:, 1]),
                            z_lo_m, z_lo_m + size_m[:, 2], intensity])
