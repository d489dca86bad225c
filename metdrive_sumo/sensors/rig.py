"""The ego's sensor rig (camera, LiDAR, BEV) and its presets: ``lite`` for speed, ``paper`` as TransFuser++."""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import sumolib

from metdrive_sumo.sensors.bev import BevConfig, lidar_to_bev
from metdrive_sumo.sensors.camera import Camera, CameraConfig
from metdrive_sumo.sensors.geometry import TownGeometry
from metdrive_sumo.sensors.lidar import Lidar, LidarConfig
from metdrive_sumo.types import Snapshot

SENSOR_PRESETS = ("lite", "paper")  # the names RigConfig.preset knows


@dataclass(frozen=True)
class RigConfig:
    camera: CameraConfig
    lidar: LidarConfig
    bev: BevConfig

    @staticmethod
    def preset(name: str) -> RigConfig:
        """``lite`` (320x96 camera, 16-beam LiDAR, 128x128 BEV) or ``paper`` (1024x256, 64 beams, 256x256)."""
        if name == "lite":
            return RigConfig(CameraConfig(), LidarConfig(), BevConfig(target_channel=True))
        if name == "paper":
            return RigConfig(
                CameraConfig(width_px=1024, height_px=256, range_m=100.0),
                LidarConfig(channels=64, upper_fov_deg=10.0, lower_fov_deg=-30.0, azimuth_resolution_deg=0.4,
                            range_m=85.0),
                BevConfig(pixels_per_m=8.0, target_channel=True),
            )
        raise ValueError(f"unknown sensor preset {name!r}: choose 'lite' or 'paper'")


@dataclass(frozen=True)
class SensorFrame:
    """What the rig sees at one instant."""

    rgb: np.ndarray  # (H, W, 3) uint8
    lidar_xyzi: np.ndarray  # (N, 4) float32, sensor frame (x forward, y left, z up)
    bev: np.ndarray  # (C, H, W) float32, see metdrive_sumo.sensors.bev for the axes


class SensorRig:
    """Camera, LiDAR and BEV of one town; pure functions of the Snapshot (and the rng for LiDAR noise).

    The camera image and (noise-free) LiDAR scan of the last snapshot are kept, read-only, so the
    agent and the recorder sharing a rig (:meth:`shared`) render each frame once.
    """

    def __init__(self, config: RigConfig, geometry: TownGeometry) -> None:
        self.config = config
        self.camera = Camera(config.camera, geometry)
        self.lidar = Lidar(config.lidar, geometry)
        self._noise_free = config.lidar.range_noise_std_m == 0 and config.lidar.dropout_probability == 0
        self._image: tuple[Snapshot | None, np.ndarray] = (None, np.empty(0))
        self._points: tuple[Snapshot | None, np.ndarray] = (None, np.empty(0))

    @staticmethod
    @functools.lru_cache(maxsize=4)
    def shared(config: RigConfig, net: sumolib.net.Net) -> SensorRig:
        """One rig per (config, net object) in this process, so the agent and the recorder of a job share
        it; at most 4 are kept (a long-lived worker's earlier jobs' towns are dropped)."""
        return SensorRig(config, TownGeometry.from_sumolib(net))

    def image(self, snapshot: Snapshot) -> np.ndarray:
        """The camera's (H, W, 3) uint8 RGB view of ``snapshot`` (read-only)."""
        if self._image[0] is not snapshot:
            image = self.camera.render(snapshot)
            image.flags.writeable = False
            self._image = (snapshot, image)
        return self._image[1]

    def scan(self, snapshot: Snapshot, rng: np.random.Generator | None = None) -> np.ndarray:
        """The LiDAR's (N, 4) points of ``snapshot`` (read-only); rng feeds its noise, if any."""
        if not self._noise_free:
            return self.lidar.scan(snapshot, rng)
        if self._points[0] is not snapshot:
            points = self.lidar.scan(snapshot, rng)
            points.flags.writeable = False
            self._points = (snapshot, points)
        return self._points[1]

    def observe(self, snapshot: Snapshot, rng: np.random.Generator | None = None,
                target_world_xy_m: np.ndarray | None = None) -> SensorFrame:
        """Render every sensor. target_world_xy_m (world frame, the route's next target point) feeds the
        BEV target channel and is required when it is on (both presets); rng feeds LiDAR noise."""
        points = self.scan(snapshot, rng)
        target = None if target_world_xy_m is None else self.world_to_lidar_xy(snapshot, target_world_xy_m)
        return SensorFrame(self.image(snapshot), points, lidar_to_bev(points, self.config.bev, target))

    def world_to_lidar_xy(self, snapshot: Snapshot, xy_world_m: np.ndarray) -> np.ndarray:
        """(N, 2) world points -> (N, 2) LiDAR-frame x forward, y left."""
        ego, lidar = snapshot.ego, self.config.lidar
        d = np.asarray(xy_world_m, dtype=np.float64).reshape(-1, 2) - [ego.x_m, ego.y_m]
        c, s = np.cos(ego.heading_rad), np.sin(ego.heading_rad)
        forward, left = d[:, 0] * c + d[:, 1] * s, -d[:, 0] * s + d[:, 1] * c
        return np.column_stack([forward - lidar.mount_x_m, left - lidar.mount_y_m])
