"""The METDrive network, its TransFuser baseline and ablations (one code path, chosen by variant)."""

from __future__ import annotations

from .checkpoint import CheckpointError, load_checkpoint, save_checkpoint
from .config import VARIANTS, ModelConfig
from .metdrive import METDrive
from .presets import PRESETS, build_model, model_config
from .temporal import HISTORY_FEATURES

__all__ = [
    "CheckpointError", "HISTORY_FEATURES", "METDrive", "ModelConfig", "PRESETS", "VARIANTS",
    "build_model", "load_checkpoint", "model_config", "save_checkpoint",
]
