"""METDrive: perception branch (F_g) + temporal branch (F_t) -> GRU waypoints, with the TG loss.

Inputs, a dict of batch-first float32 tensors:

- ``image`` (B, 3, H, W) RGB in [0, 1]; ``bev`` (B, C, Hb, Wb) LiDAR BEV histogram;
- ``history`` (B, n, 5) ego states, oldest first (see :mod:`.temporal`), unused by ``transfuser``;
- ``target_point`` (B, 2) metres, ego frame (x forward, y left);
- ``speed_mps`` (B,) only when ``config.use_speed``.

Output: ``waypoints`` (B, K, 2) ego frame metres, ``waypoint_dt_s`` apart as trained (TransFuser:
the first 0.5 s ahead); with a path head (``num_path_points`` > 0) also ``path`` (B, P, 2), points
``path_spacing_m`` apart along the way ahead, decoded from the full features by a GRU decoder of its
own. With ``with_partials=True`` also ``waypoints_recent`` and
``waypoints_past``, decoded from the temporal features masked to the recent / past half of the
history (see :mod:`.losses`). The three decodes run as one batch of 3B. With
``with_aux=True`` also the outputs of the auxiliary heads the model has: ``occupancy_logits``
(B, 1, Hb / 4, Wb / 4), the BEV occupancy of the other actors (``occupancy_weight`` > 0), and
``light_logits`` (B,), a light the ego must stop for ahead (``light_weight`` > 0).
"""

from __future__ import annotations

from collections.abc import Mapping

import torch
from torch import nn

from metdrive_sumo.types import STANDING_MPS

from .config import ModelConfig
from .decoder import WaypointDecoder
from .losses import light_loss, occupancy_loss, path_l1_loss, temporal_guidance_loss, waypoint_l1_loss
from .perception import PerceptionBranch
from .temporal import HISTORY_FEATURES, WINDOWS, TemporalBranch, window_keep_mask

OUTPUT_KEYS = {"full": "waypoints", "recent": "waypoints_recent", "past": "waypoints_past"}


class METDrive(nn.Module):
    """The network of every variant; ``config.variant`` decides the temporal input and the losses."""

    def __init__(self, config: ModelConfig) -> None:
        super().__init__()
        self.config = config
        self.perception = PerceptionBranch(config)
        self.temporal = TemporalBranch(config) if config.has_temporal_branch else None
        fused_dim = config.feature_dim + (config.temporal_dim if self.temporal is not None else 0)
        self.decoder = WaypointDecoder(fused_dim, config.join_sizes, config.gru_hidden, config.num_waypoints)
        self.path_decoder = (WaypointDecoder(fused_dim, config.join_sizes, config.gru_hidden, config.num_path_points)
                             if config.num_path_points else None)

    def forward(self, inputs: Mapping[str, torch.Tensor], with_partials: bool = False,
                with_aux: bool = False) -> dict[str, torch.Tensor]:
        self.check_inputs(inputs)
        speed = inputs["speed_mps"] if self.config.use_speed else None
        geometric, output = self.perception(inputs["image"], inputs["bev"], speed, with_aux)
        target_point = inputs["target_point"]
        if self.temporal is None:
            if with_partials:
                raise ValueError(f"variant {self.config.variant!r} has no temporal branch to mask")
            return {"waypoints": self.decoder(geometric, target_point), **self._path(geometric, target_point), **output}
        if not with_partials:
            fused = torch.cat([geometric, self.temporal(inputs["history"], None)], dim=1)
            return {"waypoints": self.decoder(fused, target_point), **self._path(fused, target_point), **output}
        batch, windows = geometric.shape[0], len(WINDOWS)
        keep = torch.stack([window_keep_mask(self.config.history_len, w) for w in WINDOWS])
        keep = keep.to(geometric.device).repeat_interleave(batch, dim=0)
        temporal = self.temporal(inputs["history"].repeat(windows, 1, 1), keep)
        fused = torch.cat([geometric.repeat(windows, 1), temporal], dim=1)
        waypoints = self.decoder(fused, target_point.repeat(windows, 1)).split(batch)
        full = fused[WINDOWS.index("full") * batch:][:batch]
        return {**{OUTPUT_KEYS[w]: wp for w, wp in zip(WINDOWS, waypoints)}, **self._path(full, target_point), **output}

    def _path(self, fused: torch.Tensor, target_point: torch.Tensor) -> dict[str, torch.Tensor]:
        """{"path": (B, P, 2)} from the fused features, or {} without a path head."""
        return {} if self.path_decoder is None else {"path": self.path_decoder(fused, target_point)}

    def loss(self, batch: Mapping[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        """``batch`` = model inputs + ground-truth ``waypoints`` (B, K, 2) (+ ``occupancy`` (B, 1, h, w),
        ``light_hazard`` (B,) and ``path`` (B, P, 2), NaN where unknown, for the auxiliary heads)
        -> {loss, l1, tg, occupancy, light, path} scalars."""
        c = self.config
        output = self(batch, with_partials=c.uses_tg_loss, with_aux=self.has_aux_heads)
        l1 = waypoint_l1_loss(output["waypoints"], batch["waypoints"])
        tg = torch.zeros_like(l1)
        if c.uses_tg_loss:
            tg = temporal_guidance_loss(output["waypoints"], output["waypoints_recent"], output["waypoints_past"],
                                        c.tg_alpha, c.tg_beta, c.tg_detach_full)
        aux = self.aux_losses(output, batch)
        total = (l1 + c.tg_weight * tg + c.occupancy_weight * aux["occupancy"] + c.light_weight * aux["light"]
                 + c.path_weight * aux["path"])
        return {"loss": total, "l1": l1, "tg": tg, **aux}

    @property
    def aux_output_keys(self) -> tuple[str, ...]:
        """The outputs ``with_aux=True`` adds, in this order."""
        heads = (("occupancy_logits", self.config.occupancy_weight), ("light_logits", self.config.light_weight))
        return tuple(key for key, weight in heads if weight > 0)

    @property
    def has_aux_heads(self) -> bool:
        return bool(self.aux_output_keys)

    def aux_losses(self, output: Mapping[str, torch.Tensor], batch: Mapping[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        """{occupancy, light} BCE losses and the path L1 of the auxiliary heads' outputs (zero for a head
        the model lacks)."""
        zero = output["waypoints"].new_zeros(())
        losses = {"occupancy": zero, "light": zero, "path": zero}
        if "path" in output:
            losses["path"] = path_l1_loss(output["path"], batch["path"])
        if "occupancy_logits" in output:
            losses["occupancy"] = occupancy_loss(output["occupancy_logits"], batch["occupancy"],
                                                 self.config.occupancy_pos_weight)
        if "light_logits" in output:
            losses["light"] = light_loss(output["light_logits"], batch["light_hazard"], self._light_weights(batch))
        return losses

    def _light_weights(self, batch: Mapping[str, torch.Tensor]) -> torch.Tensor | None:
        """(B,) light BCE weights: ``light_standing_green_weight`` where the ego stands (the leaderboard's
        0.1 m/s) at a green light's stop line just ahead, else 1; None when all are 1."""
        weight = self.config.light_standing_green_weight
        if weight == 1.0:
            return None
        standing_at_green = (batch["light_green"] > 0.5) & (batch["speed_mps"] < STANDING_MPS)
        return 1.0 + (weight - 1.0) * standing_at_green.float()

    def input_shapes(self) -> dict[str, tuple[int | None, ...]]:
        """The inputs this network reads and their shapes (None: the batch)."""
        c = self.config
        shapes: dict[str, tuple[int | None, ...]] = {
            "image": (None, 3, *c.image_hw),
            "bev": (None, c.bev_channels, *c.bev_hw),
            "target_point": (None, 2),
        }
        if self.temporal is not None:
            shapes["history"] = (None, c.history_len, len(HISTORY_FEATURES))
        if c.use_speed:
            shapes["speed_mps"] = (None,)
        return shapes

    def check_inputs(self, inputs: Mapping[str, torch.Tensor]) -> None:
        """Raise ValueError naming the first missing or mis-shaped input."""
        batch = None
        for key, shape in self.input_shapes().items():
            if key not in inputs:
                raise ValueError(f"model input {key!r} is missing")
            actual = tuple(inputs[key].shape)
            batch = actual[0] if batch is None and actual else batch
            want = (batch, *shape[1:])
            if actual != want:
                raise ValueError(f"model input {key!r} has shape {actual}, expected {want}")
