"""The model's configuration: one frozen dataclass of plain values, saved inside checkpoints.

Variants share one code path; the variant only decides which temporal input the model reads and
whether the temporal-guidance (TG) loss is trained (see :mod:`.temporal` and :mod:`.losses`):

- ``metdrive``: decomposed tokens + TG. Horizontal streams [cos θ, ψ, δx] and vertical streams
  [sin θ, u, δy], each stream n tokens, one self-attention encoder per direction.
- ``metdrive-no-tg``: as ``metdrive``, trained without the TG loss (paper Table II).
- ``metdrive-raw-angle``: the five raw signals [θ, ψ, u, δx, δy] as five single-channel streams
  (5n tokens) in one encoder: no cos/sin, no horizontal / vertical split. TG on.
- ``metdrive-raw-vector``: one stream of n tokens whose five channels are [θ, ψ, u, δx, δy]
  (Conv1d 5 -> d_model), one encoder. TG on.
- ``transfuser``: the perception branch only; no temporal branch, no TG loss.

The two ``raw`` variants are our precise reading of the paper's Table III ablation (sequences fed
to the tokenizer without the horizontal / vertical decomposition); both keep the TG loss.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from metdrive_sumo.errors import ConfigError

TEMPORAL_INPUT_BY_VARIANT = {
    "metdrive": "decomposed",
    "metdrive-no-tg": "decomposed",
    "metdrive-raw-angle": "raw-angle",
    "metdrive-raw-vector": "raw-vector",
    "transfuser": "none",
}
VARIANTS = tuple(TEMPORAL_INPUT_BY_VARIANT)
LOSS_ONLY_FIELDS = ("tg_alpha", "tg_beta", "tg_weight", "tg_detach_full", "occupancy_pos_weight", "path_weight",
                    "light_standing_green_weight")  # weigh the loss; the network is the same


@dataclass(frozen=True)
class ModelConfig:
    """Every architecture and loss setting. Defaults are the ``lite`` preset's ``metdrive``, except
    ``image_pool_hw`` (see ``model.presets``), whose default keeps the checkpoints made before it loadable.

    Stage lists (``widths``, ``*_depths``) have one entry per ResNet stage (strides 4, 8, 16, 32);
    both encoders share the widths, so fusion needs no channel projections (as ResNet34/18).
    """

    variant: str = "metdrive"
    # inputs
    image_hw: tuple[int, int] = (96, 320)  # the lite rig's camera (RigConfig.preset("lite"))
    bev_channels: int = 3  # LiDAR ground + obstacles + the target-point disc, as the rig's BEV
    bev_hw: tuple[int, int] = (128, 128)
    history_len: int = 8  # n ego-state steps, oldest first, current last
    use_speed: bool = False  # TransFuser++-style speed input, embedded into every fusion token
    speed_scale_mps: float = 10.0  # the speed is divided by this before its embedding
    # perception branch
    widths: tuple[int, ...] = (8, 16, 32, 64)
    image_depths: tuple[int, ...] = (1, 1, 1, 1)
    lidar_depths: tuple[int, ...] = (1, 1, 1, 1)
    fusion_stages: int = 2  # transformer fusion after the last this-many stages
    image_anchors: tuple[int, int] = (3, 10)  # the stride-32 grid of the 96x320 image
    lidar_anchors: tuple[int, int] = (4, 4)
    # the grid the last image map is average-pooled to before its projection to F_g: (1, 1) is
    # TransFuser's global pool, which keeps no layout, so F_g cannot tell where the lane lies
    image_pool_hw: tuple[int, int] = (1, 1)
    fusion_layers: int = 1
    fusion_heads: int = 4
    fusion_expansion: int = 4  # feed-forward width = expansion * stage width
    dropout: float = 0.1
    feature_dim: int = 128  # F_g
    # temporal branch
    d_model: int = 64
    temporal_layers: int = 1
    temporal_heads: int = 4
    temporal_dim: int = 64  # F_t
    # decoder
    join_sizes: tuple[int, ...] = (128, 64)  # MLP on [F_g, F_t]; the last size feeds the GRU
    gru_hidden: int = 64
    num_waypoints: int = 4
    waypoint_dt_s: float = 0.5
    num_path_points: int = 0  # a second GRU decoder's points along the way ahead; 0: no path head
    path_spacing_m: float = 1.0  # between path points, the first this far ahead
    # loss
    tg_alpha: float = 1.0  # weight of the recent-history / near-waypoint term
    tg_beta: float = 0.5  # weight of the past-history / far-waypoint term
    tg_weight: float = 1.0  # lambda: total = L1 + lambda * L_TG
    tg_detach_full: bool = True  # the full-span prediction is the TG target (stop-gradient)
    occupancy_weight: float = 0.0  # weight of the auxiliary BEV occupancy loss; 0: no occupancy head
    occupancy_pos_weight: float = 5.0  # BCE weight of occupied cells (a few percent of the grid)
    light_weight: float = 0.0  # weight of the auxiliary light-hazard BCE; 0: no light head
    light_standing_green_weight: float = 1.0  # the light BCE's weight on frames standing at a green light's line
    path_weight: float = 1.0  # weight of the path head's L1 loss

    def __post_init__(self) -> None:
        for name in ("image_hw", "bev_hw", "widths", "image_depths", "lidar_depths",
                     "image_anchors", "lidar_anchors", "image_pool_hw", "join_sizes"):
            object.__setattr__(self, name, tuple(getattr(self, name)))
        if self.variant not in TEMPORAL_INPUT_BY_VARIANT:
            raise ConfigError(f"unknown model variant {self.variant!r}; choose one of {', '.join(VARIANTS)}")
        stages = len(self.widths)
        if len(self.image_depths) != stages or len(self.lidar_depths) != stages:
            raise ConfigError(f"widths, image_depths and lidar_depths need one entry per stage ({stages})")
        if not 0 <= self.fusion_stages <= stages:
            raise ConfigError(f"fusion_stages must be in [0, {stages}], got {self.fusion_stages}")
        if self.history_len < 2 or self.history_len % 2:
            raise ConfigError(f"history_len must be even and >= 2 (the TG loss halves it), got {self.history_len}")
        if self.num_waypoints < 2:
            raise ConfigError(f"num_waypoints must be >= 2, got {self.num_waypoints}")
        bad_heads = [w for w in self.widths[stages - self.fusion_stages:] if w % self.fusion_heads]
        if bad_heads or self.d_model % self.temporal_heads or self.d_model % 2:
            raise ConfigError("fusion_heads must divide the fused stage widths, temporal_heads must divide "
                             "d_model, and d_model must be even")
        if (self.occupancy_weight < 0 or self.light_weight < 0 or self.occupancy_pos_weight <= 0
                or self.light_standing_green_weight <= 0):
            raise ConfigError("need occupancy_weight >= 0, light_weight >= 0, occupancy_pos_weight > 0 and "
                              "light_standing_green_weight > 0")
        if self.num_path_points not in (0, *range(2, 65)) or not self.path_spacing_m > 0 or self.path_weight < 0:
            raise ConfigError("need num_path_points 0 (no path head) or 2 to 64, path_spacing_m > 0 and path_weight >= 0")
        if self.occupancy_weight > 0 and stages < 2:
            raise ConfigError("an occupancy head needs at least 2 stages (it adds the second one's map)")
        if len(self.image_pool_hw) != 2 or min(self.image_pool_hw) < 1:
            raise ConfigError(f"image_pool_hw must be two sizes >= 1, got {self.image_pool_hw}")
        if not self.join_sizes or self.join_sizes[-1] != self.gru_hidden:
            raise ConfigError("join_sizes must end with gru_hidden (the GRU's initial hidden state)")

    @property
    def temporal_input(self) -> str:
        """'decomposed', 'raw-angle', 'raw-vector' or 'none'."""
        return TEMPORAL_INPUT_BY_VARIANT[self.variant]

    @property
    def has_temporal_branch(self) -> bool:
        return self.temporal_input != "none"

    @property
    def uses_tg_loss(self) -> bool:
        return self.has_temporal_branch and self.variant != "metdrive-no-tg"

    def to_dict(self) -> dict[str, Any]:
        """Plain types only (tuples become lists), loadable with ``torch.load(weights_only=True)``."""
        return {k: list(v) if isinstance(v, tuple) else v for k, v in dataclasses.asdict(self).items()}

    @classmethod
    def from_dict(cls, values: dict[str, Any]) -> ModelConfig:
        """Inverse of :meth:`to_dict`; an unknown key is an error, a missing one takes its default."""
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(values) - known)
        if unknown:
            raise ConfigError(f"unknown model config key(s): {', '.join(unknown)}")
        return cls(**values)

    def same_network(self, other: ModelConfig) -> bool:
        """Whether ``other`` builds the same network, whatever its loss-only weights."""
        return other.replace(**{name: getattr(self, name) for name in LOSS_ONLY_FIELDS}) == self

    def replace(self, **overrides: Any) -> ModelConfig:
        """A copy with some fields changed; an unknown field name is an error."""
        return ModelConfig.from_dict({**self.to_dict(), **overrides})
