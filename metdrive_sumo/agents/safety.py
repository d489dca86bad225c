"""The learned agent's safety rules: stop for what its own auxiliary heads predict (InterFuser-style).

A checkpoint trained with auxiliary heads (``train --occupancy-weight`` / ``--light-weight``) also
predicts, every step, the BEV occupancy of the other road users and whether a light to stop for lies
ahead. The controller brakes fully when

- an occupied cell (probability above ``occupancy_threshold``) that LiDAR returns at road-user
  height confirm (``confirm_min_height_m`` to ``confirm_max_height_m`` above the ground, in that
  cell or the one before or behind it) lies in the ego's corridor: the path through the predicted waypoints
  (straight on beyond them), ``corridor_half_width_m`` to either side, from the front bumper to a
  look-ahead of ``margin_m`` + the braking distance at ``decel_mps2`` (TransFuser++'s expert:
  braking distance + 2.5 m). Without the confirmation the head's priors stop the car: standing at
  a junction it predicts a car just ahead (in training a standstill at a green light meant one),
  and the BEV's obstacle channel holds the light heads hanging over the lane; or
- the light probability is above ``light_threshold``; that also holds back the creep rule (which
  then reports ``creep_blocked``), as TransFuser's LiDAR box does.

Standing, the way counts as clear to start off (the controller's creep after 2 s standing instead of
55 s, :mod:`metdrive_sumo.control.pid`) when the light probability is below ``clear_light_threshold``
and nothing is in the corridor to ``clear_ahead_m`` before the bumper (the verdicts' clear way, so
that a creep does not shuffle up a queue): the occupancy head's confirmed cells, or, for a checkpoint
without one, the LiDAR brake's returns. Off by default (0): the 2 s count from the standstill, not
from the clear way, so after a red the creep starts the car the moment the light turns green, even
where the network would still yield (results/traffic-lights, "A clear way to start off"). 0.3 lies
well below the lowest reading of the fine-tuned light head standing first in line at a red light on
the validation split (0.63): a creep must never start at a red.

Everything here reads the network's outputs only, never the simulator's ground truth.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from metdrive_sumo.sensors.bev import OCCUPANCY_DOWNSAMPLE, BevConfig, occupancy_cell_centres
from metdrive_sumo.sensors.lidar import LidarConfig


@dataclass(frozen=True)
class SafetyConfig:
    occupancy_threshold: float = 0.5
    light_threshold: float = 0.8  # chosen on the validation routes (results/lite-checkpoints/log.md)
    clear_light_threshold: float = 0.0  # below it, and with nothing in the corridor, the way is clear (0: never)
    clear_ahead_m: float = 10.0  # standing, the corridor that must be empty to start off, from the front bumper
    corridor_half_width_m: float = 1.2  # from the path's centre line
    margin_m: float = 2.5  # beyond the braking distance, from the front bumper
    decel_mps2: float = 3.0  # for the braking distance
    sample_step_m: float = 0.5  # corridor centre-line spacing
    confirm_min_height_m: float = 0.3  # LiDAR returns that confirm a predicted actor: above the kerbs ...
    confirm_max_height_m: float = 2.0  # ... and below the light heads


def corridor_centre_line(waypoints_ego: np.ndarray, speed_mps: float, ego_length_m: float,
                         config: SafetyConfig = SafetyConfig()) -> np.ndarray:
    """(M, 2) ego-frame points ``sample_step_m`` apart along the path, from the front bumper to the look-ahead.

    ``waypoints_ego`` (K, 2) in the ego frame (x forward, y left, metres from the box centre). Beyond
    the last waypoint the path goes on along the direction from a point at least 1 m back on it
    (straight ahead for a path under 1 m or one that ends backwards: a near-standstill
    prediction's centimetre noise must not turn it)."""
    path = np.vstack([[0.0, 0.0], np.asarray(waypoints_ego, dtype=np.float64)])
    back = np.flatnonzero(np.linalg.norm(path - path[-1], axis=1) >= 1.0)
    direction = path[-1] - path[back[-1]] if len(back) else np.array([1.0, 0.0])
    if direction[0] <= 0.0:
        direction = np.array([1.0, 0.0])
    needed_m = ego_length_m / 2 + config.margin_m + speed_mps**2 / (2 * config.decel_mps2)
    path = np.vstack([path, path[-1] + direction / np.linalg.norm(direction) * needed_m])
    cumulative = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))])
    arc = np.arange(ego_length_m / 2, needed_m + 1e-9, config.sample_step_m)
    return np.column_stack([np.interp(arc, cumulative, path[:, 0]), np.interp(arc, cumulative, path[:, 1])])


def corridor_mask(waypoints_ego: np.ndarray, speed_mps: float, ego_length_m: float, lidar: LidarConfig,
                  bev: BevConfig, config: SafetyConfig = SafetyConfig()) -> np.ndarray:
    """(rows, cols) bool over the occupancy grid: the cells within ``corridor_half_width_m`` of
    :func:`corridor_centre_line`."""
    centre = corridor_centre_line(waypoints_ego, speed_mps, ego_length_m, config)
    cells = occupancy_cell_centres(bev) + (lidar.mount_x_m, lidar.mount_y_m)  # ego frame
    distance = np.linalg.norm(cells[:, :, None, :] - centre[None, None], axis=-1).min(axis=2)
    return distance <= config.corridor_half_width_m


def lidar_obstacle_in_corridor(points_xyzi: np.ndarray, waypoints_ego: np.ndarray, speed_mps: float,
                               ego_length_m: float, lidar: LidarConfig,
                               config: SafetyConfig = SafetyConfig()) -> bool:
    """True if sensor-frame LiDAR returns at road-user height lie within ``corridor_half_width_m`` of
    :func:`corridor_centre_line`: the LiDAR brake, which needs no auxiliary head. Points, not grid
    cells, so that a queue beside the lane is told from one in it to the decimetre."""
    returns = _road_user_returns(points_xyzi, lidar, config)
    points = returns[:, :2].astype(np.float64) + (lidar.mount_x_m, lidar.mount_y_m)  # ego frame
    centre = corridor_centre_line(waypoints_ego, speed_mps, ego_length_m, config)
    reach_m = float(np.abs(centre).max()) + config.corridor_half_width_m
    points = points[(np.abs(points) <= reach_m).all(axis=1)]
    if not len(points):
        return False
    distance = np.linalg.norm(points[:, None, :] - centre[None], axis=-1).min(axis=1)
    return bool((distance <= config.corridor_half_width_m).any())


def _road_user_returns(points_xyzi: np.ndarray, lidar: LidarConfig, config: SafetyConfig) -> np.ndarray:
    """The sensor-frame returns between ``confirm_min_height_m`` and ``confirm_max_height_m`` above the
    ground: road users, not the road, kerbs or light heads."""
    height_m = points_xyzi[:, 2] + lidar.mount_z_m
    return points_xyzi[(height_m > config.confirm_min_height_m) & (height_m < config.confirm_max_height_m)]


def lidar_evidence(points_xyzi: np.ndarray, lidar: LidarConfig, bev: BevConfig,
                   config: SafetyConfig = SafetyConfig()) -> np.ndarray:
    """(rows, cols) bool over the occupancy grid: the cells holding sensor-frame LiDAR returns at
    road-user height, and the cells just before and behind them (a car's returns lie on its near
    face). Not sideways: a light pole at the kerb must not confirm a phantom in the lane."""
    _, rows, cols = bev.shape
    rows, cols = rows // OCCUPANCY_DOWNSAMPLE, cols // OCCUPANCY_DOWNSAMPLE
    returns = _road_user_returns(points_xyzi, lidar, config)
    row, col = (bev.pixel(returns[:, :2]) // OCCUPANCY_DOWNSAMPLE).T  # BEV pixel -> occupancy cell
    inside = (row >= 0) & (row < rows) & (col >= 0) & (col < cols)
    grid = np.zeros((rows, cols), np.uint8)
    grid[row[inside], col[inside]] = 1
    return cv2.dilate(grid, np.ones((3, 1), np.uint8)).astype(bool)  # a cell forward or back, never sideways


def obstacle_in_corridor(occupancy_probability: np.ndarray, corridor: np.ndarray,
                         evidence: np.ndarray | None = None, config: SafetyConfig = SafetyConfig()) -> bool:
    """True if a predicted occupied cell lies in the corridor (and, given ``evidence``, is confirmed)."""
    occupied = (occupancy_probability > config.occupancy_threshold) & corridor
    return bool((occupied if evidence is None else occupied & evidence).any())
