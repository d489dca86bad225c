"""Temporal branch: the ego-state history as time-series tokens -> F_t (the paper's Eq. 1-4).

``history`` is (B, n, 5), oldest step first and the current step last, with the features
``[theta_rad, steer psi, throttle u, dx, dy]`` (heading relative to the current one; (dx, dy) the
normalised vector to the target point in the ego frame of that step).

A *stream* is one series of n tokens. Each stream gets its own Conv1d token embedding (kernel 3,
circular padding, no bias: Informer's TokenEmbedding; all streams in one grouped Conv1d) plus the
fixed sinusoidal positional embedding of its time index (the ⊕ of the paper read as a sum, as in
Informer). The streams of one
encoder are concatenated along the token axis (S * n tokens), pass through a self-attention
encoder, and each stream is mean-pooled over its time steps; a fully connected network fuses all
pooled streams into F_t. Stream layouts per ``ModelConfig.temporal_input``:

- ``decomposed``: two encoders, horizontal streams [cos θ, ψ, δx] and vertical [sin θ, u, δy].
- ``raw-angle``: one encoder, five single-channel streams [θ, ψ, u, δx, δy].
- ``raw-vector``: one encoder, one stream whose five channels are [θ, ψ, u, δx, δy].

Masking to a window of steps (``keep``) zeroes the signals outside it before the token embedding
(so the convolution cannot see across the window edge) and removes those tokens from attention
(key padding) and from pooling: the features of a window are a function of that window's steps
only, at their true time positions.
"""

from __future__ import annotations

import math

import torch
from torch import nn

from metdrive_sumo.data.features import HISTORY_FEATURES

from .config import ModelConfig

WINDOWS = ("full", "recent", "past")  # all steps, array steps [n/2, n), array steps [0, n/2)
STREAM_LAYOUTS = {  # temporal_input -> (streams of each encoder, channels per stream)
    "decomposed": ((3, 3), 1),
    "raw-angle": ((5,), 1),
    "raw-vector": ((1,), 5),
}


def sinusoidal_embedding(length: int, dim: int) -> torch.Tensor:
    """PE(pos, 2i) = sin(pos / 10000^(2i/dim)), PE(pos, 2i+1) = cos(...): shape (length, dim)."""
    position = torch.arange(length, dtype=torch.float32)[:, None]
    frequency = torch.exp(torch.arange(0, dim, 2, dtype=torch.float32) * (-math.log(10000.0) / dim))
    table = torch.zeros(length, dim)
    table[:, 0::2] = torch.sin(position * frequency)
    table[:, 1::2] = torch.cos(position * frequency)
    return table


def window_keep_mask(history_len: int, window: str) -> torch.Tensor:
    """(n,) bool, True for the steps a window keeps (see :mod:`.losses` for the paper's indexing)."""
    steps = torch.arange(history_len)
    half = history_len // 2
    if window == "full":
        return torch.ones(history_len, dtype=torch.bool)
    if window == "recent":
        return steps >= half
    if window == "past":
        return steps < half
    raise ValueError(f"unknown history window {window!r}; choose one of {', '.join(WINDOWS)}")


def history_streams(history: torch.Tensor, temporal_input: str) -> torch.Tensor:
    """(B, n, 5) history -> (B, streams, channels, n), the streams of all encoders in order."""
    signals = history.transpose(1, 2)  # (B, 5, n): theta, steer, throttle, dx, dy
    if temporal_input == "decomposed":
        theta, steer, throttle, dx, dy = signals.unbind(1)
        horizontal = [torch.cos(theta), steer, dx]
        vertical = [torch.sin(theta), throttle, dy]
        return torch.stack(horizontal + vertical, dim=1)[:, :, None, :]
    if temporal_input == "raw-angle":
        return signals[:, :, None, :]
    if temporal_input == "raw-vector":
        return signals[:, None, :, :]
    raise ValueError(f"no temporal streams for temporal input {temporal_input!r}")


class StreamEncoder(nn.Module):
    """Self-attention over the tokens of S streams (B, S, n, d), then per-stream mean pooling."""

    def __init__(self, config: ModelConfig) -> None:
        super().__init__()
        layer = nn.TransformerEncoderLayer(config.d_model, config.temporal_heads, 4 * config.d_model,
                                           config.dropout, activation="gelu", batch_first=True, norm_first=True)
        self.encoder = nn.TransformerEncoder(layer, config.temporal_layers, norm=nn.LayerNorm(config.d_model),
                                             enable_nested_tensor=False)

    def forward(self, tokens: torch.Tensor, keep: torch.Tensor | None) -> torch.Tensor:
        """tokens (B, S, n, d), keep (B, n) bool or None for every step -> (B, S * d)."""
        batch, count, steps, dim = tokens.shape
        tokens = tokens.reshape(batch, count * steps, dim)
        if keep is None:
            return self.encoder(tokens).reshape(batch, count, steps, dim).mean(2).flatten(1)
        ignored = (~keep)[:, None, :].expand(batch, count, steps).reshape(batch, count * steps)
        encoded = self.encoder(tokens, src_key_padding_mask=ignored).reshape(batch, count, steps, dim)
        weights = keep.to(encoded.dtype)[:, None, :, None]
        return ((encoded * weights).sum(2) / weights.sum(2)).flatten(1)


class TemporalBranch(nn.Module):
    """History (B, n, 5) restricted to the steps in ``keep`` (B, n; None = all) -> F_t (B, temporal_dim)."""

    def __init__(self, config: ModelConfig) -> None:
        super().__init__()
        self.temporal_input, self.d_model = config.temporal_input, config.d_model
        self.streams_per_encoder, channels = STREAM_LAYOUTS[config.temporal_input]
        streams = sum(self.streams_per_encoder)
        self.token_embedding = nn.Conv1d(streams * channels, streams * config.d_model, 3, padding=1,
                                         padding_mode="circular", groups=streams, bias=False)
        nn.init.kaiming_normal_(self.token_embedding.weight, mode="fan_in", nonlinearity="leaky_relu")
        self.register_buffer("position", sinusoidal_embedding(config.history_len, config.d_model), persistent=False)
        self.dropout = nn.Dropout(config.dropout)
        self.encoders = nn.ModuleList(StreamEncoder(config) for _ in self.streams_per_encoder)
        self.fusion = nn.Sequential(nn.Linear(streams * config.d_model, config.temporal_dim), nn.ReLU(inplace=True),
                                    nn.Linear(config.temporal_dim, config.temporal_dim))

    def forward(self, history: torch.Tensor, keep: torch.Tensor | None) -> torch.Tensor:
        streams = history_streams(history, self.temporal_input)
        if keep is not None:  # zero the masked steps so the kernel-3 embedding cannot see them
            streams = streams * keep[:, None, None, :]
        batch, count, channels, steps = streams.shape
        tokens = self.token_embedding(streams.reshape(batch, count * channels, steps))
        tokens = self.dropout(tokens.reshape(batch, count, self.d_model, steps).transpose(2, 3) + self.position)
        pooled = [encoder(group, keep) for encoder, group in
                  zip(self.encoders, tokens.split(self.streams_per_encoder, dim=1))]
        return self.fusion(torch.cat(pooled, dim=1))
