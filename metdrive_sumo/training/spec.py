"""How a checkpoint's inputs were built, saved beside its weights so the closed loop rebuilds them alike."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from metdrive_sumo.data.features import HISTORY_CONTROLS
from metdrive_sumo.errors import ConfigError, UserError
from metdrive_sumo.model.checkpoint import CheckpointError
from metdrive_sumo.model.config import ModelConfig
from metdrive_sumo.sensors.rig import SENSOR_PRESETS, RigConfig
from metdrive_sumo.world.route import TARGET_RULES

INPUT_SPEC_KEY = "inputs"  # where the spec lives in a checkpoint's ``extra``
RECORDED_JPEG_QUALITY = 90  # data.recorder.Recorder's default: the camera images of the datasets


@dataclass(frozen=True)
class InputSpec:
    """The sensor rig preset and the history sampling the model was trained with.

    History rows are ``history_stride`` policy steps apart (``policy_dt_s`` each), their steer,
    throttle and brake the trailing mean over ``control_smoothing_rows`` steps
    (features.smooth_controls); the model's own config fixes their count (``history_len``) and the
    waypoint spacing. Training images went through JPEG at ``jpeg_quality`` (0: raw renders).
    ``history_controls`` says where training took the history's controls from (features.HISTORY_CONTROLS);
    in the closed loop they are always the controls the agent applied. ``target_rule`` placed the
    target points in training, and the agent places them alike (world.route.with_target_rule).
    ``steer_gain`` is the controller's (control.pid.ControllerConfig): the history's steer was made
    with it, so the agent drives with it.
    """

    sensor_preset: str = "lite"
    history_stride: int = 5
    policy_dt_s: float = 0.1
    control_smoothing_rows: int = 1
    jpeg_quality: int = RECORDED_JPEG_QUALITY
    history_controls: str = "recorded"
    target_rule: str = "junctions"
    steer_gain: float = 1.0

    def __post_init__(self) -> None:
        if self.target_rule not in TARGET_RULES:
            raise ConfigError(f"unknown target_rule {self.target_rule!r}; choose one of {', '.join(TARGET_RULES)}")
        if self.history_controls not in HISTORY_CONTROLS:
            raise ConfigError(f"unknown history_controls {self.history_controls!r}; choose one of "
                             f"{', '.join(HISTORY_CONTROLS)}")
        if self.sensor_preset not in SENSOR_PRESETS:
            raise ConfigError(f"unknown sensor preset {self.sensor_preset!r}; choose one of {', '.join(SENSOR_PRESETS)}")
        if not self.steer_gain > 0:
            raise ConfigError(f"steer_gain must be positive, got {self.steer_gain}")
        if self.history_stride < 1 or self.control_smoothing_rows < 1:
            raise ConfigError("history_stride and control_smoothing_rows must be >= 1 policy step, "
                             f"got {self.history_stride} and {self.control_smoothing_rows}")
        if not self.policy_dt_s > 0 or not 0 <= self.jpeg_quality <= 100:
            raise ConfigError(f"need policy_dt_s > 0 and jpeg_quality in [0, 100], got {self.policy_dt_s}, "
                             f"{self.jpeg_quality}")

    def history_rows_for(self, history_len: int) -> int:
        """Ego records one history of ``history_len`` steps reads, the control smoothing included."""
        return (history_len - 1) * self.history_stride + self.control_smoothing_rows

    def rig_config(self, model: ModelConfig) -> RigConfig:
        """The rig preset's config; ValueError if its camera or BEV does not fit the model's inputs."""
        rig = RigConfig.preset(self.sensor_preset)
        camera_hw = (rig.camera.height_px, rig.camera.width_px)
        if camera_hw != model.image_hw or rig.bev.shape != (model.bev_channels, *model.bev_hw):
            raise ConfigError(f"sensor preset {self.sensor_preset!r} gives a {camera_hw} image and a {rig.bev.shape} "
                             f"BEV; the model expects {model.image_hw} and {(model.bev_channels, *model.bev_hw)}")
        return rig

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    @classmethod
    def from_checkpoint_extra(cls, extra: dict[str, Any], where: str) -> InputSpec:
        """The spec stored in a checkpoint's ``extra``; CheckpointError naming ``where`` if absent or bad."""
        values = extra.get(INPUT_SPEC_KEY)
        if not isinstance(values, dict):
            raise CheckpointError(f"checkpoint {where} carries no input spec (extra[{INPUT_SPEC_KEY!r}])")
        known = {f.name for f in dataclasses.fields(cls)}
        if set(values) - known:
            raise CheckpointError(f"checkpoint {where} has unknown input spec keys: {sorted(set(values) - known)}")
        try:
            return cls(**values)
        except (TypeError, ValueError) as error:
            raise CheckpointError(f"checkpoint {where} has a bad input spec: {error}") from error


def sensor_preset_of(rig: RigConfig) -> str:
    """The name of the preset a rig config is; ValueError if it is none of them."""
    for name in SENSOR_PRESETS:
        if RigConfig.preset(name) == rig:
            return name
    raise UserError(f"the recorded sensor rig is none of the presets {', '.join(SENSOR_PRESETS)}")
