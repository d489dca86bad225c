"""TransFuser's autoregressive GRU waypoint decoder.

An MLP maps the fused feature to the GRU's initial hidden state; each step feeds the previous
waypoint and the target point (both ego frame, metres) to a GRUCell, and a linear head predicts the
offset to the next waypoint (Δ-accumulation from the origin).
"""

from __future__ import annotations

import torch
from torch import nn


class WaypointDecoder(nn.Module):
    """feature (B, in_dim), target_point (B, 2) -> waypoints (B, K, 2)."""

    def __init__(self, in_dim: int, join_sizes: tuple[int, ...], gru_hidden: int, num_waypoints: int) -> None:
        super().__init__()
        layers: list[nn.Module] = []
        for size in join_sizes:
            layers += [nn.Linear(in_dim, size), nn.ReLU(inplace=True)]
            in_dim = size
        self.join = nn.Sequential(*layers)
        self.gru = nn.GRUCell(input_size=4, hidden_size=gru_hidden)
        self.output = nn.Linear(gru_hidden, 2)
        self.num_waypoints = num_waypoints

    def forward(self, feature: torch.Tensor, target_point: torch.Tensor) -> torch.Tensor:
        hidden = self.join(feature)
        waypoint = feature.new_zeros(feature.shape[0], 2)
        waypoints = []
        for _ in range(self.num_waypoints):
            hidden = self.gru(torch.cat([waypoint, target_point], dim=1), hidden)
            waypoint = waypoint + self.output(hidden)
            waypoints.append(waypoint)
        return torch.stack(waypoints, dim=1)
