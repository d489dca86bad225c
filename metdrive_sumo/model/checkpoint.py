"""Checkpoints: ``{"format", "config", "state_dict", "extra"}`` of plain types and tensors.

Written atomically (temporary file in the same folder, fsync, rename) and read with
``torch.load(weights_only=True)``: a checkpoint can never run code.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import torch

from metdrive_sumo.atomic import atomic_write
from metdrive_sumo.errors import UserError
from .config import ModelConfig
from .metdrive import METDrive

CHECKPOINT_FORMAT = "metdrive-sumo-checkpoint-1"
PLAIN_TYPES = (str, int, float, bool, type(None), torch.Tensor)


class CheckpointError(UserError):
    """A checkpoint is missing, unreadable, or does not match its own config."""


def save_checkpoint(path: str | Path, model: METDrive, config: ModelConfig, extra: dict[str, Any]) -> None:
    """Write ``model``'s weights with ``config`` and ``extra`` (plain types only) to ``path``."""
    _check_plain(extra, "extra")
    path = Path(path)
    payload = {"format": CHECKPOINT_FORMAT, "config": config.to_dict(),
               "state_dict": model.state_dict(), "extra": extra}
    with atomic_write(path) as file:
        torch.save(payload, file)


def load_checkpoint(path: str | Path) -> tuple[METDrive, ModelConfig, dict[str, Any]]:
    """(model in eval mode on CPU, its config, extra); any problem raises :class:`CheckpointError`."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"checkpoint not found: {path}")
    try:
        payload = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as error:
        raise CheckpointError(f"checkpoint {path} is truncated or corrupt ({_first_line(error)})") from error
    if not isinstance(payload, dict) or payload.get("format") != CHECKPOINT_FORMAT:
        raise CheckpointError(f"{path} is not a {CHECKPOINT_FORMAT} file")
    try:
        config = ModelConfig.from_dict(payload["config"])
        model = METDrive(config)
        _check_weights(model, payload["state_dict"])
        model.load_state_dict(payload["state_dict"], strict=True)
        extra = dict(payload.get("extra", {}))
    except (KeyError, TypeError, ValueError, RuntimeError) as error:
        raise CheckpointError(f"checkpoint {path} does not match its config: {_first_line(error)}") from error
    return model.eval(), config, extra


def _first_line(error: BaseException) -> str:
    text = str(error).strip()
    return text.splitlines()[0][:160] if text else type(error).__name__


def _check_weights(model: METDrive, state_dict: dict[str, torch.Tensor]) -> None:
    """Raise ValueError with one line summarising how the weights differ from the model's."""
    expected = model.state_dict()
    missing = sorted(set(expected) - set(state_dict))
    unexpected = sorted(set(state_dict) - set(expected))
    reshaped = sorted(k for k in set(expected) & set(state_dict) if expected[k].shape != state_dict[k].shape)
    problems = [f"{len(names)} {kind} (e.g. {names[0]})" for kind, names in
                (("missing", missing), ("unexpected", unexpected), ("mis-shaped", reshaped)) if names]
    if problems:
        raise ValueError("weights: " + ", ".join(problems))


def _check_plain(value: Any, where: str) -> None:
    if isinstance(value, dict):
        for key, item in value.items():
            if not isinstance(key, str):
                raise ValueError(f"checkpoint {where} keys must be strings, got {key!r}")
            _check_plain(item, f"{where}.{key}")
    elif isinstance(value, (list, tuple)):
        for index, item in enumerate(value):
            _check_plain(item, f"{where}[{index}]")
    elif not isinstance(value, PLAIN_TYPES):
        raise ValueError(f"checkpoint {where} must hold plain types, got {type(value).__name__}")
