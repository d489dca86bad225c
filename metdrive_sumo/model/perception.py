"""Perception branch: image + LiDAR BEV ResNets fused by transformers at several scales (TransFuser).

At each fused stage both feature maps are average-pooled to fixed anchor grids, the joint tokens
(image then LiDAR, plus a learned positional embedding and optionally a speed embedding) pass
through self-attention, and the result is upsampled bilinearly and added back to both maps. After
the last stage the LiDAR map is globally pooled and the image map pooled to ``image_pool_hw``
(global by default, as TransFuser; the lite preset keeps its 3x10 grid so that F_g knows where the
lane lines lie), each is projected to ``feature_dim`` and the two are summed: the geometric feature F_g.

With ``occupancy_weight`` > 0 an :class:`OccupancyHead` decodes the fused LiDAR map into a BEV
occupancy of the other actors, trained against the ground truth (TransFuser's auxiliary BEV task,
one class): it makes the LiDAR branch and the fusion carry where the other road users are.
With ``light_weight`` > 0 a :class:`LightHead` classifies F_g: must the ego stop for a light ahead
(features.light_hazard; InterFuser's traffic-light output). Both feed the agent's safety rules.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from metdrive_sumo.sensors.bev import OCCUPANCY_DOWNSAMPLE

from .config import ModelConfig

IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)


class BasicBlock(nn.Module):
    """ResNet-18/34 residual block: two 3x3 convolutions, projection shortcut when the shape changes."""

    def __init__(self, in_channels: int, out_channels: int, stride: int) -> None:
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride, 1, bias=False)
        self.bn1 = nn.BatchNorm2d(out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, 1, 1, bias=False)
        self.bn2 = nn.BatchNorm2d(out_channels)
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(nn.Conv2d(in_channels, out_channels, 1, stride, bias=False),
                                          nn.BatchNorm2d(out_channels))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = F.relu(self.bn1(self.conv1(x)))
        return F.relu(self.bn2(self.conv2(y)) + self.shortcut(x))


class ResNet(nn.Module):
    """A BasicBlock ResNet: 7x7/2 stem + 3x3/2 max-pool, then one stage per width (stride 1, 2, 2, ...).

    No ``forward``: :class:`PerceptionBranch` runs the two encoders stage by stage to fuse them.
    """

    def __init__(self, in_channels: int, widths: tuple[int, ...], depths: tuple[int, ...]) -> None:
        super().__init__()
        self.stem = nn.Sequential(nn.Conv2d(in_channels, widths[0], 7, 2, 3, bias=False),
                                  nn.BatchNorm2d(widths[0]), nn.ReLU(inplace=True), nn.MaxPool2d(3, 2, 1))
        stages = []
        previous = widths[0]
        for index, (width, depth) in enumerate(zip(widths, depths)):
            blocks = [BasicBlock(previous if i == 0 else width, width, 2 if i == 0 and index > 0 else 1)
                      for i in range(depth)]
            stages.append(nn.Sequential(*blocks))
            previous = width
        self.stages = nn.ModuleList(stages)
        for module in self.modules():
            if isinstance(module, nn.Conv2d):
                nn.init.kaiming_normal_(module.weight, mode="fan_out", nonlinearity="relu")


class FusionTransformer(nn.Module):
    """Self-attention over the anchor-pooled image and LiDAR tokens of one stage (TransFuser's GPT)."""

    def __init__(self, channels: int, config: ModelConfig) -> None:
        super().__init__()
        self.image_anchors = config.image_anchors
        self.lidar_anchors = config.lidar_anchors
        tokens = self.image_anchors[0] * self.image_anchors[1] + self.lidar_anchors[0] * self.lidar_anchors[1]
        self.position = nn.Parameter(torch.zeros(1, tokens, channels))
        nn.init.normal_(self.position, std=0.02)
        self.speed_embedding = nn.Linear(1, channels) if config.use_speed else None
        self.dropout = nn.Dropout(config.dropout)
        layer = nn.TransformerEncoderLayer(channels, config.fusion_heads, config.fusion_expansion * channels,
                                           config.dropout, activation="relu", batch_first=True, norm_first=True)
        self.encoder = nn.TransformerEncoder(layer, config.fusion_layers, norm=nn.LayerNorm(channels),
                                             enable_nested_tensor=False)

    def forward(self, image: torch.Tensor, lidar: torch.Tensor,
                speed: torch.Tensor | None) -> tuple[torch.Tensor, torch.Tensor]:
        image_tokens = F.adaptive_avg_pool2d(image, self.image_anchors).flatten(2)
        lidar_tokens = F.adaptive_avg_pool2d(lidar, self.lidar_anchors).flatten(2)
        tokens = torch.cat([image_tokens, lidar_tokens], dim=2).transpose(1, 2) + self.position
        if self.speed_embedding is not None:
            tokens = tokens + self.speed_embedding(speed[:, None])[:, None, :]
        tokens = self.encoder(self.dropout(tokens)).transpose(1, 2)
        split = image_tokens.shape[2]
        image_out = tokens[:, :, :split].unflatten(2, self.image_anchors)
        lidar_out = tokens[:, :, split:].unflatten(2, self.lidar_anchors)
        image = image + F.interpolate(image_out, size=image.shape[2:], mode="bilinear", align_corners=False)
        lidar = lidar + F.interpolate(lidar_out, size=lidar.shape[2:], mode="bilinear", align_corners=False)
        return image, lidar


class OccupancyHead(nn.Module):
    """Top-down decoder: the last fused LiDAR map, upsampled onto the stride-8 one, -> occupancy logits."""

    SKIP_STAGE = 1  # the LiDAR stage (stride 8) whose map adds detail

    def __init__(self, config: ModelConfig) -> None:
        super().__init__()
        skip = config.widths[self.SKIP_STAGE]
        self.reduce = nn.Conv2d(config.widths[-1], skip, 1)
        self.refine = nn.Sequential(nn.Conv2d(2 * skip, skip, 3, padding=1), nn.ReLU(inplace=True), nn.Conv2d(skip, 1, 1))
        self.out_hw = (config.bev_hw[0] // OCCUPANCY_DOWNSAMPLE, config.bev_hw[1] // OCCUPANCY_DOWNSAMPLE)

    def forward(self, deep: torch.Tensor, skip: torch.Tensor) -> torch.Tensor:
        x = F.interpolate(self.reduce(deep), size=skip.shape[2:], mode="bilinear", align_corners=False)
        x = self.refine(torch.cat([x, skip], dim=1))
        return F.interpolate(x, size=self.out_hw, mode="bilinear", align_corners=False)


class LightHead(nn.Module):
    """F_g (B, feature_dim) -> (B,) logit that a red (or stoppable yellow) light lies just ahead."""

    def __init__(self, config: ModelConfig) -> None:
        super().__init__()
        self.mlp = nn.Sequential(nn.Linear(config.feature_dim, 64), nn.ReLU(inplace=True), nn.Linear(64, 1))

    def forward(self, geometric: torch.Tensor) -> torch.Tensor:
        return self.mlp(geometric)[:, 0]


class PerceptionBranch(nn.Module):
    """Image (B, 3, H, W) in [0, 1] + BEV (B, C, Hb, Wb) -> F_g (B, feature_dim) and, if asked, the
    auxiliary outputs of the heads it has: ``occupancy_logits`` (B, 1, Hb / 4, Wb / 4) and
    ``light_logits`` (B,)."""

    def __init__(self, config: ModelConfig) -> None:
        super().__init__()
        self.image_encoder = ResNet(3, config.widths, config.image_depths)
        self.lidar_encoder = ResNet(config.bev_channels, config.widths, config.lidar_depths)
        self.first_fused_stage = len(config.widths) - config.fusion_stages
        self.fusions = nn.ModuleList(FusionTransformer(w, config) for w in config.widths[self.first_fused_stage:])
        self.image_pool_hw = config.image_pool_hw
        self.image_projection = nn.Linear(config.widths[-1] * config.image_pool_hw[0] * config.image_pool_hw[1],
                                          config.feature_dim)
        self.lidar_projection = nn.Linear(config.widths[-1], config.feature_dim)
        self.occupancy_head = OccupancyHead(config) if config.occupancy_weight > 0 else None
        self.light_head = LightHead(config) if config.light_weight > 0 else None
        self.speed_scale_mps = config.speed_scale_mps
        self.register_buffer("mean", torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1), persistent=False)
        self.register_buffer("std", torch.tensor(IMAGENET_STD).view(1, 3, 1, 1), persistent=False)

    def forward(self, image: torch.Tensor, bev: torch.Tensor, speed_mps: torch.Tensor | None,
                with_aux: bool = False) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
        if with_aux and self.occupancy_head is None and self.light_head is None:
            raise ValueError("this model has no auxiliary heads (occupancy_weight and light_weight are 0)")
        speed = None if speed_mps is None else speed_mps / self.speed_scale_mps
        x_image = self.image_encoder.stem((image - self.mean) / self.std)
        x_lidar = self.lidar_encoder.stem(bev)
        for index, (image_stage, lidar_stage) in enumerate(zip(self.image_encoder.stages, self.lidar_encoder.stages)):
            x_image, x_lidar = image_stage(x_image), lidar_stage(x_lidar)
            if index >= self.first_fused_stage:
                x_image, x_lidar = self.fusions[index - self.first_fused_stage](x_image, x_lidar, speed)
            if index == OccupancyHead.SKIP_STAGE:
                lidar_skip = x_lidar
        pooled = (x_image.mean(dim=(2, 3)) if self.image_pool_hw == (1, 1)
                  else F.adaptive_avg_pool2d(x_image, self.image_pool_hw).flatten(1))
        image_feature = self.image_projection(pooled)
        lidar_feature = self.lidar_projection(x_lidar.mean(dim=(2, 3)))
        geometric = image_feature + lidar_feature
        aux = {}
        if with_aux and self.occupancy_head is not None:
            aux["occupancy_logits"] = self.occupancy_head(x_lidar, lidar_skip)
        if with_aux and self.light_head is not None:
            aux["light_logits"] = self.light_head(geometric)
        return geometric, aux
