"""The training recipe: every choice that decides the trained weights, and the one home of their defaults.

`metdrive-sumo train`, `metdrive-sumo pipeline` and the Python API (training.train.train_folder,
training.data.open_training_data, data.dataset.EpisodeDataset) all default to :class:`TrainRecipe`'s
fields, which are the shipped METDrive-lite chain's first training (results/lite-checkpoints):
4 epochs at lr 1e-3, a 10-point path head, a light head at loss weight 1, half the samples re-viewed
from beside the recorded pose, the history's controls from TransFuser's controller and targets handed
on 7.5 m before a junction.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

from metdrive_sumo.data.features import HISTORY_CONTROLS
from metdrive_sumo.errors import ConfigError
from metdrive_sumo.model.config import ModelConfig
from metdrive_sumo.model.presets import model_config
from metdrive_sumo.training.viewpoint import ViewpointShift
from metdrive_sumo.world.route import TARGET_RULES

_RECIPE_MODEL_FIELDS = ("num_path_points", "occupancy_weight", "light_weight", "light_standing_green_weight", "variant")


@dataclass(frozen=True)
class TrainRecipe:
    """Everything that decides the trained weights (threads and loader workers do not)."""

    # the model
    preset: str = "lite"  # model.presets name; the dataset's sensor rig must fit it
    variant: str = "metdrive"  # METDrive, a baseline or an ablation (model.config.VARIANTS)
    path_points: int = 10  # points 1 m apart of a path head to steer by; 0: no head, steer by the waypoints
    occupancy_weight: float = 0.0  # loss weight of an auxiliary BEV occupancy head; 0: no head
    light_weight: float = 1.0  # loss weight of an auxiliary light-hazard head; 0: no head
    light_green_weight: float = 1.0  # its loss's weight on frames standing at a green light's stop line
    model_overrides: dict[str, Any] = field(default_factory=dict)  # other ModelConfig fields
    # the optimisation
    epochs: int = 4
    batch_size: int = 32
    lr: float = 1e-3
    weight_decay: float = 0.01
    warmup_fraction: float = 0.02  # of all steps, the learning rate rising linearly to lr
    final_lr_fraction: float = 0.05  # the cosine schedule ends at lr * this
    grad_clip_norm: float = 5.0
    val_fraction: float = 0.1  # share of the episodes held out
    seed: int = 0
    init_from: str = ""  # a checkpoint whose weights start the run (fine-tuning); "" starts fresh
    light_head_only: bool = False  # fine-tune the light head alone on every frame (perturbed ones too), rest frozen
    # what the samples are and how they are drawn
    eventful_weight: float = 0.0  # extra sampling weight of eventful samples (data.eventful); 0: a plain shuffle
    history_dropout: float = 0.0  # share of training samples whose history controls are zeroed (drop_history_controls)
    viewpoint_shift: float = 0.5  # share of training samples re-viewed from a pose beside the recorded one (viewpoint)
    viewpoint_lateral_m: float = 1.0
    viewpoint_yaw_deg: float = 5.0
    viewpoint_rejoin_m: float = 10.0
    history_dt_s: float = 0.5  # between history rows
    control_smoothing_rows: int = 1  # the history's controls are the trailing mean over this many policy steps
    history_controls: str = "controller"  # features.HISTORY_CONTROLS: where the history's steer/throttle come from
    target_rule: str = "junctions-7.5m"  # world.route.TARGET_RULES: where the target points lie
    steer_gain: float = 1.0  # TransFuser's controller's, in the history's steer and in the closed loop

    def __post_init__(self) -> None:
        _ = self.viewpoint  # ViewpointShift validates its fields
        if set(self.model_overrides) & set(_RECIPE_MODEL_FIELDS):
            raise ConfigError(f"model_overrides must not set {', '.join(_RECIPE_MODEL_FIELDS)}: the recipe's fields do")
        if self.history_controls not in HISTORY_CONTROLS:
            raise ConfigError(f"history_controls must be one of {', '.join(HISTORY_CONTROLS)}, "
                             f"got {self.history_controls!r}")
        if self.target_rule not in TARGET_RULES:
            raise ConfigError(f"target_rule must be one of {', '.join(TARGET_RULES)}, got {self.target_rule!r}")
        if self.eventful_weight < 0:
            raise ConfigError(f"eventful_weight must be >= 0, got {self.eventful_weight}")
        if not 0 <= self.history_dropout < 1:
            raise ConfigError(f"history_dropout must be in [0, 1), got {self.history_dropout}")
        if self.epochs < 1 or self.batch_size < 2:
            raise ConfigError(f"need epochs >= 1 and batch_size >= 2, got {self.epochs} and {self.batch_size}")
        if not (self.lr > 0 and self.weight_decay >= 0 and self.grad_clip_norm > 0
                and 0 <= self.final_lr_fraction <= 1 and 0 <= self.warmup_fraction < 1):
            raise ConfigError("need lr > 0, weight_decay >= 0, grad_clip_norm > 0, final_lr_fraction in [0, 1] "
                             "and warmup_fraction in [0, 1)")
        if self.light_head_only and not (self.init_from and self.light_weight > 0):
            raise ConfigError("light_head_only fine-tunes a light head: it needs init_from and light_weight > 0")
        if not self.steer_gain > 0:
            raise ConfigError(f"steer_gain must be positive, got {self.steer_gain}")

    @property
    def viewpoint(self) -> ViewpointShift:
        return ViewpointShift(self.viewpoint_shift, self.viewpoint_lateral_m, self.viewpoint_yaw_deg,
                              self.viewpoint_rejoin_m)

    def model_config(self) -> ModelConfig:
        """The config of the model this recipe trains."""
        return model_config(self.preset, self.variant, num_path_points=self.path_points,
                            occupancy_weight=self.occupancy_weight, light_weight=self.light_weight,
                            light_standing_green_weight=self.light_green_weight,
                            **self.model_overrides)

    def sample_options(self) -> dict[str, Any]:
        """How the samples are built: the keyword options of open_training_data (and EpisodeDataset)."""
        return {"history_dt_s": self.history_dt_s, "control_smoothing_rows": self.control_smoothing_rows,
                "history_controls": self.history_controls, "target_rule": self.target_rule,
                "steer_gain": self.steer_gain, "keep_perturbed": self.light_head_only}

    def replace(self, **changes: Any) -> TrainRecipe:
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict[str, Any]:
        values = dataclasses.asdict(self)
        values["model_overrides"] = {k: list(v) if isinstance(v, tuple) else v for k, v in self.model_overrides.items()}
        return values
