"""A frozen TorchScript copy of a network for driving: fixed input shapes, faster on CPU.

Out come the waypoints, the ``path`` (B, P, 2) of a model with a path head and, for a model with
auxiliary heads, their probabilities: the BEV ``occupancy`` (B, 1, h, w) and the ``light`` hazard (B,),
each only if the model has that head.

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


DRIVING_THREADS = 1  # torch threads of a process that drives: route workers run in parallel, one per core


def use_driving_threads() -> None:
    """Set torch's (process-wide) thread count for driving; once, where a driving process starts."""
    torch.set_num_threads(DRIVING_THREADS)


AUX_OUTPUTS = {"occupancy_logits": "occupancy", "light_logits": "light"}  # model output -> driver output


class _PositionalInputs(nn.Module):
    """The network with its inputs as positional tensors and a tuple out, as tracing wants them."""

    def __init__(self, model: METDrive, keys: tuple[str, ...]) -> None:
        super().__init__()
        self.model, self.keys = model, keys

    def forward(self, *tensors: torch.Tensor) -> tuple[torch.Tensor, ...]:
        output = self.model(dict(zip(self.keys, tensors)), with_aux=self.model.has_aux_heads)
        path = (output["path"],) if "path" in output else ()
        return (output["waypoints"], *path, *(torch.sigmoid(output[key]) for key in self.model.aux_output_keys))


class FrozenDriver:
    """``driver(inputs)`` -> {waypoints (B, K, 2), and the auxiliary probabilities} for inputs shaped like
    the ``example`` it was built from."""

    def __init__(self, model: METDrive, example: Mapping[str, torch.Tensor]) -> None:
        model.check_inputs(example)  # a bad example fails here with its own message, not inside the tracer
        self.keys = tuple(model.input_shapes())
        path = ("path",) if model.path_decoder is not None else ()
        self.outputs = ("waypoints", *path, *(AUX_OUTPUTS[key] for key in model.aux_output_keys))
        self.shapes = {key: tuple(example[key].shape) for key in self.keys}
        wrapper = _PositionalInputs(model, self.keys).eval()
        with torch.no_grad(), warnings.catch_warnings():
            warnings.simplefilter("ignore", torch.jit.TracerWarning)  # the shape checks become constants
            warnings.simplefilter("ignore", DeprecationWarning)  # TorchScript still runs; nothing replaces it on CPU yet
            self._module = torch.jit.freeze(torch.jit.trace(wrapper, self._tensors(example), check_trace=False))

    def _tensors(self, inputs: Mapping[str, torch.Tensor]) -> tuple[torch.Tensor, ...]:
        return tuple(inputs[key] for key in self.keys)

    def __call__(self, inputs: Mapping[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        for key in self.keys:
            if tuple(inputs[key].shape) != self.shapes[key]:
                raise ValueError(f"input {key!r} has shape {tuple(inputs[key].shape)}; this driver was traced "
                                 f"for {self.shapes[key]}")
        with torch.no_grad():
            return dict(zip(self.outputs, self._module(*self._tensors(inputs))))
