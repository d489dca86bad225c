"""Viewpoint augmentation: training samples seen from a pose beside the recorded one, with labels back.

The expert keeps to its lane centre, so its recordings hardly show an ego that has drifted off it,
and a learned policy that drifts has never been shown the way back (``bench/collision_anatomy.py``
measured most collisions 1-2.5 m off the lane centre). As PilotNet and LBC did, a share of every
training batch is re-viewed from a pose ``lateral_m`` to the left of the recorded one (right when
negative), turned by ``yaw_rad`` (counter-clockwise):

- camera: below the horizon the image is resampled through the ground plane's homography between
  the two camera poses, above it through the rotation alone (everything there taken as far away).
  Things standing on the ground shear a little, as in PilotNet. The camera's pitch must be 0 (both
  sensor presets); pixels the recorded camera never saw repeat its border;
- BEV: the obstacle and target channels and the occupancy are resampled rigidly (cells never seen
  are empty); the ground channel is kept, since on flat ground the LiDAR's rings lie around the
  sensor wherever it stands;
- waypoints: the recorded future positions pulled toward the new pose by a weight falling linearly
  from 1 at the ego to 0 once ``rejoin_m`` have been travelled along them, so the label path leaves
  from the new pose and rejoins the recorded one; then expressed in the new ego frame. Path labels
  (``path``) likewise;
- target point: the same point in the new frame; history: past headings relative to the new heading
  (the ego is taken to have just turned by ``yaw_rad``), target directions rotated into the new frame.

Inputs are batches of the layout in ``training.data`` (ego frame: x forward, y left, metres).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
import torch.nn.functional as F

from metdrive_sumo.data.features import HISTORY_FEATURES
from metdrive_sumo.errors import ConfigError
from metdrive_sumo.sensors import RigConfig
from metdrive_sumo.sensors.bev import OCCUPANCY_DOWNSAMPLE

THETA, DX, DY = (HISTORY_FEATURES.index(name) for name in ("theta_rad", "dx", "dy"))
GROUND_CHANNEL = 0  # the BEV's (sensors.bev); the obstacle and target channels follow it


@dataclass(frozen=True)
class ViewpointShift:
    """A share ``probability`` of the samples is re-viewed from a pose drawn uniformly within
    ±``lateral_m`` sideways and ±``yaw_deg``; labels rejoin the recorded path after ``rejoin_m``."""

    probability: float = 0.0
    lateral_m: float = 1.0
    yaw_deg: float = 5.0
    rejoin_m: float = 10.0

    def __post_init__(self) -> None:
        if not 0 <= self.probability <= 1:
            raise ConfigError(f"viewpoint shift probability must be in [0, 1], got {self.probability}")
        if self.lateral_m < 0 or not 0 <= self.yaw_deg < 45 or self.rejoin_m <= 0:
            raise ConfigError("viewpoint shift needs lateral_m >= 0, yaw_deg in [0, 45) and rejoin_m > 0, got "
                             f"{self.lateral_m}, {self.yaw_deg}, {self.rejoin_m}")


def shift_viewpoints(batch: dict[str, torch.Tensor], rig: RigConfig, shift: ViewpointShift) -> dict[str, torch.Tensor]:
    """The batch with a random share ``shift.probability`` of its samples re-viewed from poses drawn
    with torch's global generator (seeded per epoch in training)."""
    if shift.probability == 0:
        return batch
    size = len(batch["waypoints"])
    chosen = torch.nonzero(torch.rand(size) < shift.probability)[:, 0]
    if len(chosen) == 0:
        return batch
    lateral_m = (torch.rand(len(chosen)) * 2 - 1) * shift.lateral_m
    yaw_rad = (torch.rand(len(chosen)) * 2 - 1) * math.radians(shift.yaw_deg)
    moved = view_from({key: value[chosen] for key, value in batch.items()}, lateral_m, yaw_rad, rig, shift.rejoin_m)
    return {key: batch[key].index_copy(0, chosen, value) for key, value in moved.items()}


def view_from(batch: dict[str, torch.Tensor], lateral_m: torch.Tensor, yaw_rad: torch.Tensor, rig: RigConfig,
              rejoin_m: float) -> dict[str, torch.Tensor]:
    """Every sample of ``batch`` seen from its pose (``lateral_m``, ``yaw_rad``, each (B,)) in its ego frame."""
    out = dict(batch)
    out["image"] = _warp_camera(batch["image"], lateral_m, yaw_rad, rig)
    bev = batch["bev"]
    out["bev"] = torch.cat([bev[:, :GROUND_CHANNEL + 1],
                            _warp_grid(bev[:, GROUND_CHANNEL + 1:], lateral_m, yaw_rad, rig, rig.bev.pixels_per_m)], dim=1)
    if "occupancy" in batch:
        out["occupancy"] = _warp_grid(batch["occupancy"], lateral_m, yaw_rad, rig,
                                      rig.bev.pixels_per_m / OCCUPANCY_DOWNSAMPLE)
    for key in ("waypoints", "path"):
        if key in batch:
            out[key] = _rejoined(batch[key], lateral_m, yaw_rad, rejoin_m)
    out["target_point"] = to_pose_frame(batch["target_point"][:, None], lateral_m, yaw_rad)[:, 0]
    if "history" in batch:
        history = batch["history"].clone()
        theta = history[:, :-1, THETA] - yaw_rad[:, None]
        history[:, :-1, THETA] = torch.atan2(torch.sin(theta), torch.cos(theta))
        history[..., [DX, DY]] = _rotate(history[..., [DX, DY]], -yaw_rad)
        out["history"] = history
    return out


def _rejoined(track_m: torch.Tensor, lateral_m: torch.Tensor, yaw_rad: torch.Tensor, rejoin_m: float) -> torch.Tensor:
    """(B, K, 2) future ego-frame points pulled toward the poses, fully at the ego and not at all once
    ``rejoin_m`` have been travelled along them, in the poses' frames."""
    steps_m = torch.diff(track_m, dim=1, prepend=torch.zeros_like(track_m[:, :1])).norm(dim=-1)
    pull = (1 - steps_m.cumsum(dim=1) / rejoin_m).clamp(min=0)[..., None]
    return to_pose_frame(track_m + pull * _offset(lateral_m), lateral_m, yaw_rad)


def to_pose_frame(xy_m: torch.Tensor, lateral_m: torch.Tensor, yaw_rad: torch.Tensor) -> torch.Tensor:
    """(B, N, 2) ego-frame points into the frame of the pose (``lateral_m``, ``yaw_rad``)."""
    return _rotate(xy_m - _offset(lateral_m), -yaw_rad)


def _from_pose_frame(xy_m: torch.Tensor, lateral_m: torch.Tensor, yaw_rad: torch.Tensor) -> torch.Tensor:
    """(B, ..., 2) points in the pose's frame back into the ego frame."""
    rotated = _rotate(xy_m.reshape(len(xy_m), -1, 2), yaw_rad)
    return (rotated + _offset(lateral_m)).reshape(xy_m.shape)


def _offset(lateral_m: torch.Tensor) -> torch.Tensor:
    """(B, 1, 2) ego-frame positions of the poses."""
    return torch.stack([torch.zeros_like(lateral_m), lateral_m], dim=-1)[:, None]


def _rotate(xy: torch.Tensor, angle_rad: torch.Tensor) -> torch.Tensor:
    """(B, N, 2) vectors turned counter-clockwise by (B,) angles."""
    c, s = torch.cos(angle_rad)[:, None], torch.sin(angle_rad)[:, None]
    x, y = xy[..., 0], xy[..., 1]
    return torch.stack([c * x - s * y, s * x + c * y], dim=-1)


def _warp_camera(image: torch.Tensor, lateral_m: torch.Tensor, yaw_rad: torch.Tensor, rig: RigConfig) -> torch.Tensor:
    """(B, 3, H, W) images as the camera mounted on each new pose sees them (see the module docstring).

    Each part of the image is one homography per sample from the new camera's pixels to the recorded
    camera's: the ground's (new pixel -> ground point in the new pose's frame -> ego frame -> recorded
    pixel) below the horizon, the rotation's above it."""
    camera = rig.camera
    if camera.pitch_deg != 0:
        raise ConfigError("viewpoint shift needs a camera with pitch 0")
    size, _, height, width = image.shape
    f, cx, cy = float(camera.focal_px), camera.width_px / 2, camera.height_px / 2
    mx, my, mz = camera.mount_x_m, camera.mount_y_m, camera.mount_z_m
    c, s, zero, one = torch.cos(yaw_rad), torch.sin(yaw_rad), torch.zeros_like(yaw_rad), torch.ones_like(yaw_rad)
    # ground: pixel (u, v, 1) -> homogeneous ground point (x, y, w) in the new pose's frame, the ray's
    # forward distance being f * mz / (v - cy); then the pose (rotation, lateral offset) into the ego frame
    pixel_to_ground = torch.tensor([[0.0, mx, f * mz - mx * cy], [-mz, my, mz * cx - my * cy], [0.0, 1.0, -cy]])
    pose = torch.stack([torch.stack([c, -s, zero], -1), torch.stack([s, c, lateral_m], -1),
                        torch.stack([zero, zero, one], -1)], dim=1)
    ground_to_pixel = torch.tensor([[cx, -f, f * my - cx * mx], [cy, 0.0, f * mz - cy * mx], [1.0, 0.0, -mx]])
    ground = ground_to_pixel @ pose @ pixel_to_ground
    # above the horizon: the ray (f forward, cx - u left, v - cy down), its forward and left turned by the yaw
    turn = torch.stack([torch.stack([s, zero, c * f - s * cx], -1), torch.stack([-c, zero, s * f + c * cx], -1),
                        torch.stack([zero, one, -cy * one], -1)], dim=1)
    sky = torch.tensor([[cx, -f, 0.0], [cy, 0.0, f], [1.0, 0.0, 0.0]]) @ turn
    v, u = torch.meshgrid(torch.arange(height, dtype=torch.float32), torch.arange(width, dtype=torch.float32),
                          indexing="ij")
    pixels = torch.stack([u, v, torch.ones_like(u)]).reshape(3, -1)  # (3, H * W), row after row
    sky_pixels = min(height, math.floor(cy + 1e-3) + 1) * width  # the rows at or above the horizon
    source = torch.cat([sky @ pixels[:, :sky_pixels], ground @ pixels[:, sky_pixels:]], dim=2)  # (B, 3, H * W)
    source = source[:, :2] / source[:, 2:].clamp(min=1e-6)
    scale = torch.tensor([2.0 / (width - 1), 2.0 / (height - 1)])[None, :, None]
    grid = (source * scale - 1).transpose(1, 2).reshape(size, height, width, 2)
    return F.grid_sample(image, grid, mode="bilinear", padding_mode="border", align_corners=True)


def _warp_grid(grid_image: torch.Tensor, lateral_m: torch.Tensor, yaw_rad: torch.Tensor, rig: RigConfig,
               cells_per_m: float) -> torch.Tensor:
    """(B, C, H, W) top-down grids on the BEV's extent (LiDAR frame) resampled in the new poses' frames."""
    bev, lidar = rig.bev, rig.lidar
    rows, cols = grid_image.shape[-2:]
    r, c = torch.meshgrid(torch.arange(rows, dtype=torch.float32), torch.arange(cols, dtype=torch.float32),
                          indexing="ij")
    mount = torch.tensor([lidar.mount_x_m, lidar.mount_y_m])
    centre = torch.stack([bev.forward_m - (r + 0.5) / cells_per_m, bev.half_width_m - (c + 0.5) / cells_per_m], dim=-1)
    old = _from_pose_frame((centre + mount).expand(len(grid_image), -1, -1, -1), lateral_m, yaw_rad) - mount
    source_r = (bev.forward_m - old[..., 0]) * cells_per_m - 0.5
    source_c = (bev.half_width_m - old[..., 1]) * cells_per_m - 0.5
    sample = torch.stack([source_c / (cols - 1) * 2 - 1, source_r / (rows - 1) * 2 - 1], dim=-1)
    return F.grid_sample(grid_image, sample, mode="nearest", padding_mode="zeros", align_corners=True)
