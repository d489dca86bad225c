"""Named presets and :func:`build_model`.

- ``lite``: CPU-sized (the :class:`ModelConfig` defaults): widths 8-64, one block per stage,
  96x320 image and 3x128x128 BEV (the lite sensor rig's camera and BEV with its target channel),
  fusion after the last 2 stages, d_model 64; the image map's whole 3x10 stride-32 grid feeds F_g
  (``image_pool_hw``): globally pooled, as TransFuser does, the lite model's plan took no lateral
  cue from the camera at all (results/lite-checkpoints, the 2026-12 grid-pooling experiment).
- ``paper``: TransFuser's backbones, ResNet34 image / ResNet18 LiDAR (widths 64-512), 256x1024
  image (TransFuser++ camera) and 3x256x256 BEV (the paper sensor rig's), 4 fusion stages with 8
  transformer layers each (TransFuser's GPT), anchors 8x32 / 8x8, 512-d F_g, join MLP 256-128-64.
  The paper does not give the temporal branch's sizes; we use d_model 128, 2 layers, 8 heads,
  256-d F_t.
"""

from __future__ import annotations

from typing import Any

from metdrive_sumo.errors import ConfigError
from .config import ModelConfig
from .metdrive import METDrive

PRESET_OVERRIDES: dict[str, dict[str, Any]] = {
    "lite": {"image_pool_hw": (3, 10)},
    "paper": {
        "image_hw": (256, 1024), "bev_hw": (256, 256),
        "widths": (64, 128, 256, 512), "image_depths": (3, 4, 6, 3), "lidar_depths": (2, 2, 2, 2),
        "fusion_stages": 4, "image_anchors": (8, 32), "lidar_anchors": (8, 8), "fusion_layers": 8,
        "feature_dim": 512, "d_model": 128, "temporal_layers": 2, "temporal_heads": 8, "temporal_dim": 256,
        "join_sizes": (256, 128, 64),
    },
}
PRESETS = tuple(PRESET_OVERRIDES)


def model_config(preset: str, variant: str = "metdrive", **overrides: Any) -> ModelConfig:
    """The preset's config for ``variant``, with field overrides (an unknown name is an error)."""
    if preset not in PRESET_OVERRIDES:
        raise ConfigError(f"unknown model preset {preset!r}; choose one of {', '.join(PRESETS)}")
    return ModelConfig().replace(**{**PRESET_OVERRIDES[preset], "variant": variant, **overrides})


def build_model(preset: str, variant: str = "metdrive", **overrides: Any) -> METDrive:
    """A freshly initialised network (seed torch first for reproducible weights)."""
    return METDrive(model_config(preset, variant, **overrides))
