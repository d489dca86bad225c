"""A frozen TorchScript copy of a network for driving: fixed input shapes, waypoints out, faster on CPU.

Tracing records the forward pass for one set of input shapes (the closed loop's batch of one);
freezing then folds batch norms into convolutions and inlines the weights. On this 2-core CPU the
lite model's batch-1 forward runs about 1.6x faster than eager mode, with outputs equal to
float32 rounding (bench/bench_model.py).
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping

import torch
from torch import nn

from .metdrive import METDrive


class _PositionalInputs(nn.Module):
    """The network with its inputs as positional tensors, as tracing wants them."""

    def __init__(self, model: METDrive, keys: tuple[str, ...]) -> None:
        super().__init__()
        self.model, self.keys = model, keys

    def forward(self, *tensors: torch.Tensor) -> torch.Tensor:
        return self.model(dict(zip(self.keys, tensors)))["waypoints"]


class FrozenDriver:
    """``driver(inputs)`` -> (B, K, 2) waypoints for inputs shaped like the ``example`` it was built from."""

    def __init__(self, model: METDrive, example: Mapping[str, torch.Tensor]) -> None:
        model.check_inputs(example)  # a bad example fails here with its own message, not inside the tracer
        self.keys = tuple(model.input_shapes())
        self.shapes = {key: tuple(example[key].shape) for key in self.keys}
        wrapper = _PositionalInputs(model, self.keys).eval()
        with torch.no_grad(), warnings.catch_warnings():
            warnings.simplefilter("ignore", torch.jit.TracerWarning)  # the shape checks become constants
            warnings.simplefilter("ignore", DeprecationWarning)  # TorchScript still runs; nothing replaces it on CPU yet
            self._module = torch.jit.freeze(torch.jit.trace(wrapper, self._tensors(example), check_trace=False))

    def _tensors(self, inputs: Mapping[str, torch.Tensor]) -> tuple[torch.Tensor, ...]:
        return tuple(inputs[key] for key in self.keys)

    def __call__(self, inputs: Mapping[str, torch.Tensor]) -> torch.Tensor:
        for key in self.keys:
            if tuple(inputs[key].shape) != self.shapes[key]:
                raise ValueError(f"input {key!r} has shape {tuple(inputs[key].shape)}; this driver was traced "
                                 f"for {self.shapes[key]}")
        with torch.no_grad():
            return self._module(*self._tensors(inputs))
