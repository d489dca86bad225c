"""The network as the closed loop runs it: a frozen TorchScript copy (the reference) or ONNX Runtime.

Out come the waypoints, the ``path`` (B, P, 2) of a model with a path head and, for a model with
auxiliary heads, their probabilities: the BEV ``occupancy`` (B, 1, h, w) and the ``light`` hazard (B,),
each only if the model has that head.

Tracing records the forward pass for one set of input shapes (the closed loop's batch of one);
freezing then folds batch norms into convolutions and inlines the weights. On this 2-core CPU the
lite model's batch-1 forward runs about 1.6x faster than eager mode, with outputs equal to
float32 rounding (bench/bench_model.py).

:class:`OnnxDriver` runs the same network under ONNX Runtime (the ``fast`` extra), about 2.5x faster
again on the shipped checkpoint. The export (``torch.onnx.export(dynamo=True)``, about 11 s of CPU
time for the lite model) happens once per checkpoint: the ONNX file is kept in :func:`export_cache_dir` under the
checkpoint's SHA-256, and is kept only if its outputs lie within ``ONNX_TOLERANCE`` of torch's on a
fixed input.
"""

from __future__ import annotations

import hashlib
import logging
import os
import warnings
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import torch
from torch import nn

from metdrive_sumo.atomic import atomic_write
from metdrive_sumo.errors import UserError
from .metdrive import METDrive

if TYPE_CHECKING:
    import onnxruntime

ONNX_TOLERANCE = 1e-5  # largest |output difference| from torch an exported network may show
EXPORT_CACHE_ENV = "METDRIVE_SUMO_CACHE"  # overrides where exported networks are kept

log = logging.getLogger(__name__)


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


def export_cache_dir() -> Path:
    """Where exported networks are kept: ``$METDRIVE_SUMO_CACHE/onnx``, else the user's cache folder."""
    root = os.environ.get(EXPORT_CACHE_ENV) or Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache",
                                                    "metdrive-sumo")
    return Path(root) / "onnx"


def fixed_inputs(model: METDrive) -> dict[str, torch.Tensor]:
    """A seeded batch of one of every input ``model`` reads, values in the ranges the loop feeds."""
    generator = torch.Generator().manual_seed(0)
    scale = {"target_point": 20.0, "speed_mps": 8.0}  # metres, metres per second; the rest lie in [0, 1]
    return {key: torch.rand(1, *shape[1:], generator=generator) * scale.get(key, 1.0)
            for key, shape in model.input_shapes().items()}


def onnx_session(model: str | Path | bytes) -> onnxruntime.InferenceSession:
    """An ONNX Runtime CPU session of an ONNX file (or its bytes), one thread per torch thread of the process."""
    import onnxruntime

    options = onnxruntime.SessionOptions()
    options.intra_op_num_threads, options.inter_op_num_threads = torch.get_num_threads(), 1
    return onnxruntime.InferenceSession(model if isinstance(model, bytes) else str(model), options,
                                        providers=["CPUExecutionProvider"])


class OnnxDriver:
    """:class:`FrozenDriver`'s interface on ONNX Runtime, one thread per torch thread of the process;
    the network of ``checkpoint`` (``model`` is its loaded network) is exported on first use."""

    def __init__(self, model: METDrive, checkpoint: str | Path) -> None:
        try:
            import onnxruntime  # noqa: F401
        except ImportError as error:
            raise UserError("the onnxruntime backend needs ONNX Runtime: pip install 'metdrive-sumo[fast]'") from error
        self.keys = tuple(model.input_shapes())
        self.outputs = ("waypoints", *(("path",) if model.path_decoder is not None else ()),
                        *(AUX_OUTPUTS[key] for key in model.aux_output_keys))
        self.path = export_cache_dir() / f"{hashlib.sha256(Path(checkpoint).read_bytes()).hexdigest()}.onnx"
        if not self.path.is_file():
            export_onnx(model, self.keys, self.outputs, self.path)
        self._session = onnx_session(self.path)
        self.shapes = {key: tuple(1 if size is None else size for size in shape)
                       for key, shape in model.input_shapes().items()}

    def __call__(self, inputs: Mapping[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        for key in self.keys:
            if tuple(inputs[key].shape) != self.shapes[key]:
                raise ValueError(f"input {key!r} has shape {tuple(inputs[key].shape)}; this driver was exported "
                                 f"for {self.shapes[key]}")
        arrays = self._session.run(None, {key: inputs[key].numpy() for key in self.keys})
        return {key: torch.from_numpy(array) for key, array in zip(self.outputs, arrays)}


def export_onnx(model: METDrive, keys: tuple[str, ...], outputs: tuple[str, ...], path: Path) -> None:
    """Export ``model`` for a batch of one to ``path`` (atomically), after checking that ONNX Runtime's
    outputs lie within ``ONNX_TOLERANCE`` of torch's on :func:`fixed_inputs`; RuntimeError if not."""
    log.info("exporting the network to ONNX once, into %s", path)
    example = fixed_inputs(model)
    wrapper = _PositionalInputs(model, keys).eval()
    tensors = tuple(example[key] for key in keys)
    exporter_log = logging.getLogger("torch.onnx")
    level = exporter_log.level
    exporter_log.setLevel(logging.ERROR)  # the exporter's notes on its own internals
    try:
        with torch.no_grad(), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            program = torch.onnx.export(wrapper, tensors, input_names=list(keys), output_names=list(outputs),
                                        dynamo=True, verbose=False)
            expected = [output.numpy() for output in wrapper(*tensors)]
    finally:
        exporter_log.setLevel(level)
    onnx_bytes = program.model_proto.SerializeToString()
    got = onnx_session(onnx_bytes).run(None, {key: example[key].numpy() for key in keys})
    difference = max(float(np.abs(a - b).max()) for a, b in zip(got, expected))
    if not difference <= ONNX_TOLERANCE:
        raise RuntimeError(f"the ONNX export differs from torch by {difference:.3g} (> {ONNX_TOLERANCE:g}): "
                           "drive with the torch backend")
    with atomic_write(path) as file:
        file.write(onnx_bytes)

