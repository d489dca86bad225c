"""What training reads: sample dicts, the episode of every sample, and where they came from.

A sample is a dict of arrays or tensors (as ``metdrive_sumo.data.dataset`` yields them):
``image`` (3, H, W) float32 in [0, 1], ``bev`` (C, H, W) float32, ``history`` (n, 5),
``target_point`` (2,) ego frame metres, ``waypoints`` (K, 2) ego frame metres (the labels),
``speed_mps`` a scalar, ``occupancy`` (1, h, w), ``light_hazard`` and ``light_green`` scalars (the auxiliary
labels and the light loss's weighting),
and, for a model with a path head, ``path`` (P, 2) ego frame metres, NaN where unknown. Other keys are
ignored.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from torch.utils.data import Dataset

from metdrive_sumo.data.features import COLUMNS
from metdrive_sumo.errors import ConfigError, UserError
from metdrive_sumo.model.config import ModelConfig
from metdrive_sumo.sensors import BevConfig, CameraConfig, LidarConfig, RigConfig
from metdrive_sumo.training.recipe import TrainRecipe
from metdrive_sumo.training.spec import InputSpec, sensor_preset_of

SAMPLE_KEYS = ("image", "bev", "history", "target_point", "speed_mps", "waypoints", "occupancy", "light_hazard",
               "light_green")
OPTIONAL_SAMPLE_KEYS = ("path",)


@dataclass(frozen=True)
class TrainingData:
    """Samples with their episode ids (for the split), the dataset's manifest hash and input spec."""

    samples: Dataset
    episodes: Sequence[str]  # episode id of each sample
    manifest_hash: str
    inputs: InputSpec
    eventful: np.ndarray | None = None  # (S,) bool per sample (see eventful_frames); None: unknown

    def __post_init__(self) -> None:
        if len(self.episodes) != len(self.samples):
            raise ValueError(f"{len(self.episodes)} episode ids for {len(self.samples)} samples")
        if self.eventful is not None and len(self.eventful) != len(self.samples):
            raise ValueError(f"{len(self.eventful)} eventful flags for {len(self.samples)} samples")


SPEED_CHANGE_MPS = 1.5  # over the label window: the ego slows down or starts off
TURN_RAD = np.radians(20.0)  # over the label window: the ego turns


def eventful_frames(states: np.ndarray, frames: np.ndarray, horizon_rows: int) -> np.ndarray:
    """(S,) bool: frames whose label window (the next ``horizon_rows`` rows of an (N, 11) state array)
    slows down, starts off or turns. Only about a fifth of expert driving does; it is what the
    policy most needs to learn (stopping for lead cars and lights, leaving, junction turns)."""
    now, end = states[frames], states[frames + horizon_rows]
    speed_change_mps = end[:, COLUMNS["speed_mps"]] - now[:, COLUMNS["speed_mps"]]
    turn_rad = np.angle(np.exp(1j * (end[:, COLUMNS["heading_rad"]] - now[:, COLUMNS["heading_rad"]])))
    return (np.abs(speed_change_mps) > SPEED_CHANGE_MPS) | (np.abs(turn_rad) > TURN_RAD)


def split_by_episode(episodes: Sequence[str], val_fraction: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Sample indices (train, validation): a seeded share of whole episodes is held out, never part of one."""
    if not 0.0 < val_fraction < 1.0:
        raise ConfigError(f"val_fraction must be in (0, 1), got {val_fraction}")
    names = sorted(set(episodes))
    if len(names) < 2:
        raise UserError(f"a validation split by episode needs at least 2 episodes, got {len(names)}")
    count = min(len(names) - 1, max(1, round(val_fraction * len(names))))
    held_out = set(np.random.default_rng(seed).choice(names, size=count, replace=False).tolist())
    is_val = np.array([episode in held_out for episode in episodes])
    return np.flatnonzero(~is_val), np.flatnonzero(is_val)


def collate(samples: list[dict]) -> dict[str, torch.Tensor]:
    """Stack sample dicts into a float32 batch of the model inputs and the labels."""
    missing = [key for key in SAMPLE_KEYS if key not in samples[0]]
    if missing:
        raise ValueError(f"training samples lack {', '.join(map(repr, missing))} (have {', '.join(samples[0])})")
    keys = SAMPLE_KEYS + tuple(key for key in OPTIONAL_SAMPLE_KEYS if key in samples[0])
    return {key: torch.stack([torch.as_tensor(sample[key], dtype=torch.float32) for sample in samples])
            for key in keys}


def open_training_data(folder: str | Path, config: ModelConfig, *,
                       history_dt_s: float = TrainRecipe.history_dt_s,
                       control_smoothing_rows: int = TrainRecipe.control_smoothing_rows,
                       history_controls: str = TrainRecipe.history_controls,
                       target_rule: str = TrainRecipe.target_rule,
                       steer_gain: float = TrainRecipe.steer_gain, keep_perturbed: bool = False) -> TrainingData:
    """A folder of recorded episodes (data.dataset.EpisodeDataset) as training data for ``config``'s model.

    The history is ``config.history_len`` steps ``history_dt_s`` apart; the labels are the model's
    ``num_waypoints`` waypoints ``waypoint_dt_s`` apart (and its ``num_path_points`` path points).
    Each sample's episode is its recording file. The other options are as for
    data.dataset.EpisodeDataset, their defaults the recipe's (TrainRecipe.sample_options).
    """
    from metdrive_sumo.data.dataset import EpisodeDataset

    dataset = EpisodeDataset(folder, history_len=config.history_len, history_dt_s=history_dt_s,
                             num_waypoints=config.num_waypoints, waypoint_dt_s=config.waypoint_dt_s,
                             control_smoothing_rows=control_smoothing_rows, history_controls=history_controls,
                             target_rule=target_rule, steer_gain=steer_gain, num_path_points=config.num_path_points,
                             path_spacing_m=config.path_spacing_m, keep_perturbed=keep_perturbed)
    manifest = dataset.manifest
    rig = RigConfig(CameraConfig(**manifest["rig"]["camera"]), LidarConfig(**manifest["rig"]["lidar"]),
                    BevConfig(**manifest["rig"]["bev"]))
    spec = InputSpec(sensor_preset=sensor_preset_of(rig), history_stride=dataset.history_stride,
                     policy_dt_s=1.0 / manifest["policy_hz"], control_smoothing_rows=control_smoothing_rows,
                     history_controls=history_controls, target_rule=target_rule, steer_gain=steer_gain)
    episode_of_sample = np.searchsorted(dataset.starts, dataset.frames, side="right") - 1
    names = [episode["file"] for episode in manifest["episodes"]]
    eventful = eventful_frames(dataset.states, dataset.frames, dataset.num_waypoints * dataset.waypoint_stride)
    return TrainingData(dataset, [names[e] for e in episode_of_sample], dataset.content_hash, spec, eventful)
