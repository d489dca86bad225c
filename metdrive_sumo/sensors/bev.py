"""TransFuser-style bird's-eye-view histogram of LiDAR points.

Axes: the BEV is a top-down image with the sensor at the bottom centre looking up. Row 0 is the
farthest forward (x = forward_m), the last row is nearest (x = -back_m); column 0 is the leftmost
(y = +half_width_m), the last column the rightmost. Channels: 0 = points at or below
split_z_m (ground), 1 = points above it (obstacles), 2 (optional) = the target-point disc.
Each cell counts points, capped at max_count and divided by it, so values lie in [0, 1].

:func:`box_occupancy` rasterizes actor boxes onto the same extent, ``OCCUPANCY_DOWNSAMPLE`` times
coarser: the ground truth of TransFuser-style auxiliary BEV supervision of the LiDAR branch.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

OCCUPANCY_DOWNSAMPLE = 4  # BEV pixels per occupancy cell side (lite: 128 px at 4 px/m -> 32 cells of 1 m)
_SUBPIXEL_BITS = 4  # fillPoly's fixed-point precision


@dataclass(frozen=True)
class BevConfig:
    """Grid extent in the sensor frame, resolution, height split and the optional target channel."""

    pixels_per_m: float = 4.0
    forward_m: float = 32.0
    back_m: float = 0.0
    half_width_m: float = 16.0
    split_z_m: float = -2.3  # height relative to the sensor separating ground from obstacles
    max_count: int = 5
    target_channel: bool = False
    target_radius_px: int = 5

    def __post_init__(self) -> None:
        if self.pixels_per_m <= 0 or self.forward_m + self.back_m <= 0 or self.half_width_m <= 0:
            raise ValueError("bev needs positive pixels_per_m, half_width_m and forward_m + back_m")
        if self.max_count < 1:
            raise ValueError(f"bev max_count must be >= 1, got {self.max_count}")

    @property
    def shape(self) -> tuple[int, int, int]:
        """(channels, rows, columns)."""
        rows = int(round((self.forward_m + self.back_m) * self.pixels_per_m))
        cols = int(round(2 * self.half_width_m * self.pixels_per_m))
        return 3 if self.target_channel else 2, rows, cols

    def pixel(self, xy_m: np.ndarray) -> np.ndarray:
        """(N, 2) sensor-frame points (x forward, y left) -> (N, 2) int (row, col), possibly outside."""
        xy_m = np.asarray(xy_m, dtype=np.float64).reshape(-1, 2)
        return np.floor((np.array([self.forward_m, self.half_width_m]) - xy_m) * self.pixels_per_m).astype(np.int64)


def lidar_to_bev(points: np.ndarray, config: BevConfig, target_xy_m: np.ndarray | None = None) -> np.ndarray:
    """(N, >=3) sensor-frame points -> (C, H, W) float32 histogram; target_xy_m in the sensor frame."""
    points = np.asarray(points)
    if points.ndim != 2 or points.shape[1] < 3:
        raise ValueError(f"bev needs (N, 3+) points, got shape {points.shape}")
    if config.target_channel and target_xy_m is None:
        raise ValueError("bev target_channel is on but no target_xy_m was given")
    channels, rows, cols = config.shape
    from_top_m = config.forward_m - points[:, 0]  # below the grid's top (far) edge; negative: beyond it
    from_left_m = config.half_width_m - points[:, 1]  # right of the grid's left edge
    row = (from_top_m * config.pixels_per_m).astype(np.int32)  # truncation: floor for >= 0
    col = (from_left_m * config.pixels_per_m).astype(np.int32)
    inside = (row < rows) & (col < cols) & (np.minimum(from_top_m, from_left_m) >= 0)
    flat = row * cols + col + (points[:, 2] > config.split_z_m).astype(np.int32) * np.int32(rows * cols)
    bev = np.zeros((channels, rows, cols), np.float32)
    counts = bev[:2]
    np.add.at(counts.reshape(-1), flat[inside], np.float32(1))  # a float32 one: the fast path
    counts[counts > config.max_count] = config.max_count
    counts *= 1.0 / config.max_count
    if config.target_channel:
        target = np.clip(np.asarray(target_xy_m, dtype=np.float64).reshape(1, 2), -1e4, 1e4)  # far: off the grid
        row, col = config.pixel(target)[0]
        cv2.circle(bev[2], (int(col), int(row)), config.target_radius_px, 1.0, thickness=-1)
    return bev


def box_occupancy(boxes: np.ndarray, config: BevConfig) -> np.ndarray:
    """(rows, cols) uint8 grid, 1 where a sensor-frame box (A, 5: x_m, y_m, heading_rad, length_m, width_m)
    touches a cell; the BEV's extent and orientation, ``OCCUPANCY_DOWNSAMPLE`` times coarser.

    cv2.fillPoly marks the cells of the outline too, so a box grows by about half a cell per side:
    a margin the safety rules keep."""
    _, rows, cols = config.shape
    grid = np.zeros((rows // OCCUPANCY_DOWNSAMPLE, cols // OCCUPANCY_DOWNSAMPLE), np.uint8)
    boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 5)
    if len(boxes) == 0:
        return grid
    x, y, heading, half_length, half_width = boxes.T[0], boxes.T[1], boxes.T[2], boxes.T[3] / 2, boxes.T[4] / 2
    c, s = np.cos(heading), np.sin(heading)
    corner_x = np.stack([half_length, half_length, -half_length, -half_length], axis=1)
    corner_y = np.stack([half_width, -half_width, -half_width, half_width], axis=1)
    xs = x[:, None] + corner_x * c[:, None] - corner_y * s[:, None]
    ys = y[:, None] + corner_x * s[:, None] + corner_y * c[:, None]
    cells_per_m = config.pixels_per_m / OCCUPANCY_DOWNSAMPLE
    col = (config.half_width_m - ys) * cells_per_m  # continuous cell coordinates; cell centres at k + 0.5
    row = (config.forward_m - xs) * cells_per_m
    near = (np.max(row, axis=1) > 0) & (np.min(row, axis=1) < grid.shape[0]) \
        & (np.max(col, axis=1) > 0) & (np.min(col, axis=1) < grid.shape[1])
    if not near.any():
        return grid
    scale = 1 << _SUBPIXEL_BITS
    polygons = np.rint(np.stack([col[near] - 0.5, row[near] - 0.5], axis=2) * scale).astype(np.int32)
    cv2.fillPoly(grid, list(polygons), 1, lineType=cv2.LINE_8, shift=_SUBPIXEL_BITS)
    return grid


def occupancy_cell_centres(config: BevConfig) -> np.ndarray:
    """(rows, cols, 2) sensor-frame (x forward, y left) centres of the :func:`box_occupancy` cells."""
    _, rows, cols = config.shape
    cell_m = OCCUPANCY_DOWNSAMPLE / config.pixels_per_m
    x_m = config.forward_m - (np.arange(rows // OCCUPANCY_DOWNSAMPLE) + 0.5) * cell_m
    y_m = config.half_width_m - (np.arange(cols // OCCUPANCY_DOWNSAMPLE) + 0.5) * cell_m
    return np.stack(np.meshgrid(x_m, y_m, indexing="ij"), axis=-1)
