"""One-stage training of METDrive (any variant): AdamW, linear warm-up then cosine learning rate,
validation on held-out episodes.

Every epoch writes ``last.pt`` (weights + optimizer + scheduler + metrics history: enough to
resume), ``best.pt`` when the validation ADE (the light loss, when the light head alone trains)
improves, ``train_log.csv`` and ``loss_curve.png`` into the output folder, all atomically.
Checkpoints carry the model config, the dataset's input spec (sensor preset, history stride) and
manifest hash, the recipe (under ``settings``) and the code revision.

Reproducibility: the weights are initialised from ``seed``; epoch e shuffles with, and reseeds
torch's global generator (dropout, loader workers) from, ``(seed, e)``. The random state at an
epoch boundary is thus a function of the seed and the epoch, so a resumed run continues exactly as
the uninterrupted one (same thread count: parallel float sums may round differently).
"""

from __future__ import annotations

import functools
import math
import os
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn
from torch.utils.data import DataLoader, Subset

from metdrive_sumo.console import make_console
from metdrive_sumo.data.features import HISTORY_FEATURES
from metdrive_sumo.errors import UserError
from metdrive_sumo.model.checkpoint import CheckpointError, load_checkpoint, save_checkpoint
from metdrive_sumo.model.config import ModelConfig
from metdrive_sumo.model.losses import temporal_guidance_loss, waypoint_l1_loss
from metdrive_sumo.model.metdrive import METDrive
from metdrive_sumo.sensors import RigConfig
from metdrive_sumo.training.data import TrainingData, collate, open_training_data, split_by_episode
from metdrive_sumo.training.recipe import TrainRecipe
from metdrive_sumo.training.report import write_log_csv, write_loss_curve
from metdrive_sumo.training.spec import INPUT_SPEC_KEY
from metdrive_sumo.training.viewpoint import shift_viewpoints

LAST, BEST, LOG_CSV, LOSS_PNG = "last.pt", "best.pt", "train_log.csv", "loss_curve.png"
TRAIN_LOSSES = ("loss", "l1", "tg", "occupancy", "light", "path")  # METDrive.loss keys, logged as train_<name>
VAL_LOSSES = TRAIN_LOSSES[1:]  # logged as val_<name>: the weighted total is a training quantity
PLOT_EVERY_S = 30.0  # the loss curve (about 0.3 s to draw) is redrawn at most this often, and after the last epoch


class LossNotFiniteError(RuntimeError):
    """The training loss became NaN or infinite: the run diverged."""


@dataclass(frozen=True)
class TrainResult:
    best_path: Path
    last_path: Path
    history: list[dict[str, float]]  # one row of metrics per epoch (see report.LOG_COLUMNS)


def train(data: TrainingData, out_dir: str | Path, recipe: TrainRecipe = TrainRecipe(), resume: bool = False,
          threads: int | None = None, workers: int = 0, stop_after: int | None = None,
          quiet: bool = False) -> TrainResult:
    """Train a fresh model (or resume ``out_dir/last.pt``) on ``data``.

    ``threads``: torch threads (None = every core); ``workers``: data-loader processes (0 = load in
    this process); ``stop_after``: end this call after that many epochs (resume later).
    """
    out_dir = Path(out_dir)
    threads_before = torch.get_num_threads()
    torch.set_num_threads(threads or os.cpu_count() or 1)
    try:
        return _train(data, out_dir, recipe, resume, workers, stop_after, make_console(quiet=quiet), quiet)
    finally:
        torch.set_num_threads(threads_before)


def train_folder(data_dir: str | Path, out_dir: str | Path, recipe: TrainRecipe = TrainRecipe(),
                 **options: Any) -> TrainResult:
    """``metdrive-sumo train``: the recorded episodes in ``data_dir`` -> checkpoints in ``out_dir``,
    samples built as ``recipe`` says (open_training_data); ``options`` go to :func:`train` (resume,
    threads, workers, stop_after, quiet)."""
    data = open_training_data(data_dir, recipe.model_config(), **recipe.sample_options())
    return train(data, out_dir, recipe, **options)


def _train(data: TrainingData, out_dir: Path, recipe: TrainRecipe, resume: bool, workers: int,
           stop_after: int | None, console: Console, quiet: bool) -> TrainResult:
    config = recipe.model_config()
    rig = data.inputs.rig_config(config)  # the dataset's sensors must fit the model's inputs
    train_indices, val_indices = split_by_episode(data.episodes, recipe.val_fraction, recipe.seed)
    steps_per_epoch = len(train_indices) // recipe.batch_size
    if steps_per_epoch == 0:
        raise UserError(f"{len(train_indices)} training samples do not fill one batch of {recipe.batch_size}")
    model, optimizer, scheduler = _fresh_run(config, recipe, steps_per_epoch)
    provenance = {
        INPUT_SPEC_KEY: data.inputs.to_dict(),
        "dataset": {"manifest_hash": data.manifest_hash, "train_samples": len(train_indices),
                    "val_samples": len(val_indices), "val_episodes": sorted({data.episodes[i] for i in val_indices})},
        "settings": recipe.to_dict(),
        "code_revision": code_revision(),
    }
    history = _restore(out_dir / LAST, model, optimizer, scheduler, provenance) if resume else []
    end_epoch = recipe.epochs if stop_after is None else min(recipe.epochs, len(history) + stop_after)
    val_loader = DataLoader(Subset(data.samples, val_indices.tolist()), batch_size=recipe.batch_size,
                            num_workers=workers, collate_fn=collate)
    console.print(f"{recipe.variant} ({recipe.preset}): {sum(p.numel() for p in model.parameters()):,} "
                  f"parameters, {len(train_indices)} training / {len(val_indices)} validation samples, "
                  f"epochs {len(history) + 1}-{end_epoch} of {recipe.epochs}, "
                  f"{torch.get_num_threads()} threads")
    progress = Progress(TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(),
                        TextColumn("{task.fields[status]}"), TimeElapsedColumn(), TimeRemainingColumn(),
                        console=console, disable=quiet)
    plotted_s = time.perf_counter()
    with progress:
        task = progress.add_task("training", total=end_epoch * steps_per_epoch,
                                 completed=len(history) * steps_per_epoch, status="")
        for epoch in range(len(history), end_epoch):
            started_s = time.perf_counter()
            seed = epoch_seed(recipe.seed, epoch)
            torch.manual_seed(seed)
            order = epoch_order(train_indices, data.eventful, recipe.eventful_weight, seed)
            train_loader = DataLoader(Subset(data.samples, order.tolist()), batch_size=recipe.batch_size,
                                      num_workers=workers, collate_fn=collate, drop_last=True)
            lr = scheduler.get_last_lr()[0]
            metrics = _train_epoch(model, train_loader, optimizer, scheduler, recipe, rig,
                                   lambda status: progress.update(task, advance=1, status=status))
            train_s = time.perf_counter() - started_s
            metrics |= evaluate(model, val_loader)
            row = {"epoch": epoch + 1, "lr": lr, **metrics,
                   "train_samples_per_s": steps_per_epoch * recipe.batch_size / train_s,
                   "epoch_s": time.perf_counter() - started_s}
            history.append(row)
            _save_epoch(out_dir, model, optimizer, scheduler, history, provenance,
                        "val_light" if recipe.light_head_only else "val_ade_m")
            if epoch + 1 == end_epoch or time.perf_counter() - plotted_s >= PLOT_EVERY_S:
                write_loss_curve(out_dir / LOSS_PNG, history, f"{recipe.variant} ({recipe.preset})")
                plotted_s = time.perf_counter()
            progress.console.print(f"epoch {row['epoch']:3d}  train L1 {row['train_l1']:.3f}  TG {row['train_tg']:.3f}"
                                   f"  val L1 {row['val_l1']:.3f}  ADE {row['val_ade_m']:.2f} m  FDE "
                                   f"{row['val_fde_m']:.2f} m  {row['train_samples_per_s']:.0f} samples/s")
    return TrainResult(out_dir / BEST, out_dir / LAST, history)


def _fresh_run(config: ModelConfig, recipe: TrainRecipe, steps_per_epoch: int) -> tuple[
        METDrive, torch.optim.Optimizer, torch.optim.lr_scheduler.LRScheduler]:
    """The seeded initial model, its AdamW optimizer and the per-step learning-rate schedule."""
    torch.manual_seed(recipe.seed)
    model = METDrive(config)
    if recipe.init_from:
        start, start_config, _ = load_checkpoint(recipe.init_from)
        if not config.same_network(start_config):
            raise CheckpointError(f"cannot start from {recipe.init_from}: its network differs from these settings")
        model.load_state_dict(start.state_dict())
    trained = model.parameters()
    if recipe.light_head_only:  # the recipe checked that the model has a light head and starts from weights
        model.requires_grad_(False)
        trained = model.perception.light_head.requires_grad_(True).parameters()
    optimizer = torch.optim.AdamW(trained, lr=recipe.lr, weight_decay=recipe.weight_decay)
    total_steps = recipe.epochs * steps_per_epoch
    schedule = functools.partial(lr_factor, total_steps=total_steps, final_fraction=recipe.final_lr_fraction,
                                 warmup_steps=round(recipe.warmup_fraction * total_steps))
    return model, optimizer, torch.optim.lr_scheduler.LambdaLR(optimizer, schedule)


def lr_factor(step: int, total_steps: int, warmup_steps: int, final_fraction: float) -> float:
    """The learning rate of a step over the base rate: linear warm-up, then cosine down to final_fraction."""
    if step < warmup_steps:
        return (step + 1) / warmup_steps
    progress = min(1.0, (step - warmup_steps) / max(1, total_steps - warmup_steps))
    return final_fraction + (1.0 - final_fraction) * 0.5 * (1.0 + math.cos(math.pi * progress))


def epoch_order(train_indices: np.ndarray, eventful: np.ndarray | None, eventful_weight: float,
                seed: int) -> np.ndarray:
    """One epoch's sample order: a seeded shuffle, or, with an eventful weight, as many seeded draws
    (with replacement) where an eventful sample weighs 1 + eventful_weight and any other 1."""
    if eventful_weight and eventful is None:
        raise ValueError("eventful_weight needs training data with eventful flags (open_training_data sets them)")
    generator = torch.Generator().manual_seed(seed)
    if eventful_weight == 0:
        return train_indices[torch.randperm(len(train_indices), generator=generator).numpy()]
    weights = torch.as_tensor(1.0 + eventful_weight * eventful[train_indices], dtype=torch.float64)
    return train_indices[torch.multinomial(weights, len(train_indices), replacement=True, generator=generator).numpy()]


def epoch_seed(seed: int, epoch: int) -> int:
    """The torch seed of one epoch of a run."""
    return int(np.random.SeedSequence([seed, epoch]).generate_state(1)[0])


def drop_history_controls(batch: dict[str, torch.Tensor], probability: float) -> dict[str, torch.Tensor]:
    """The batch with the history's steer and throttle zeroed in a random share ``probability`` of its
    samples (torch's global generator, seeded per epoch).

    Against the copycat shortcut of a policy that reads its own past controls (ChauffeurNet's past
    motion dropout): in those samples the waypoints must come from perception and the ego's motion.
    """
    if probability == 0 or "history" not in batch:
        return batch
    history = batch["history"].clone()
    dropped = torch.rand(len(history)) < probability
    for channel in ("steer", "throttle"):
        history[dropped, :, HISTORY_FEATURES.index(channel)] = 0.0
    return {**batch, "history": history}


def _train_epoch(model: METDrive, loader: DataLoader, optimizer: torch.optim.Optimizer,
                 scheduler: torch.optim.lr_scheduler.LRScheduler, recipe: TrainRecipe, rig: RigConfig,
                 on_step: Any) -> dict[str, float]:
    model.train(not recipe.light_head_only)  # frozen layers keep their BatchNorm statistics
    sums, count = {f"train_{name}": 0.0 for name in TRAIN_LOSSES}, 0
    for step, batch in enumerate(loader):
        batch = shift_viewpoints(batch, rig, recipe.viewpoint)
        losses = model.loss(drop_history_controls(batch, recipe.history_dropout))
        if not torch.isfinite(losses["loss"]):
            raise LossNotFiniteError(f"training loss became {losses['loss'].item()} at step {step} of the epoch: lower the lr")
        optimizer.zero_grad(set_to_none=True)
        losses["loss"].backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), recipe.grad_clip_norm)
        optimizer.step()
        scheduler.step()
        size = len(batch["waypoints"])
        for name in TRAIN_LOSSES:
            sums[f"train_{name}"] += losses[name].item() * size
        count += size
        on_step(f"loss {sums['train_loss'] / count:.3f}")
    return {key: value / count for key, value in sums.items()}


@torch.no_grad()
def evaluate(model: METDrive, loader: DataLoader) -> dict[str, float]:
    """Validation L1, TG and auxiliary losses, ADE and FDE (metres) of the full-span prediction, in eval mode."""
    model.eval()
    config = model.config
    sums = {f"val_{name}": 0.0 for name in VAL_LOSSES} | {"val_ade_m": 0.0, "val_fde_m": 0.0}
    count = 0
    for batch in loader:
        output = model(batch, with_partials=config.uses_tg_loss, with_aux=model.has_aux_heads)
        predicted, truth = output["waypoints"], batch["waypoints"]
        error_m = torch.linalg.vector_norm(predicted - truth, dim=-1)  # (B, K)
        size = len(truth)
        sums["val_l1"] += waypoint_l1_loss(predicted, truth).item() * size
        if config.uses_tg_loss:
            sums["val_tg"] += temporal_guidance_loss(predicted, output["waypoints_recent"], output["waypoints_past"],
                                                     config.tg_alpha, config.tg_beta).item() * size
        for key, loss in model.aux_losses(output, batch).items():
            sums[f"val_{key}"] += loss.item() * size
        sums["val_ade_m"] += error_m.mean(dim=1).sum().item()
        sums["val_fde_m"] += error_m[:, -1].sum().item()
        count += size
    return {key: value / max(count, 1) for key, value in sums.items()}


def _save_epoch(out_dir: Path, model: METDrive, optimizer: torch.optim.Optimizer,
                scheduler: torch.optim.lr_scheduler.LRScheduler, history: list[dict[str, float]],
                provenance: dict[str, Any], best_by: str) -> None:
    row = history[-1]
    extra = {**provenance, "epoch": int(row["epoch"]), "metrics": row}
    if row[best_by] <= min(r[best_by] for r in history):
        save_checkpoint(out_dir / BEST, model, model.config, extra)
    state = {"optimizer": _string_keys(optimizer.state_dict()), "scheduler": scheduler.state_dict(), "history": history}
    save_checkpoint(out_dir / LAST, model, model.config, {**extra, "training_state": state})
    write_log_csv(out_dir / LOG_CSV, history)


def _restore(path: Path, model: METDrive, optimizer: torch.optim.Optimizer,
             scheduler: torch.optim.lr_scheduler.LRScheduler, provenance: dict[str, Any]) -> list[dict[str, float]]:
    """Load ``last.pt`` into the fresh model, optimizer and scheduler; the metrics history so far."""
    saved, config, extra = load_checkpoint(path)
    if config != model.config:
        raise CheckpointError(f"cannot resume from {path}: its model config differs from these settings")
    for key in ("settings", INPUT_SPEC_KEY):
        if extra.get(key) != provenance[key]:
            raise CheckpointError(f"cannot resume from {path}: its {key} differ "
                                  f"({extra.get(key)} vs {provenance[key]})")
    if extra.get("dataset", {}).get("manifest_hash") != provenance["dataset"]["manifest_hash"]:
        raise CheckpointError(f"cannot resume from {path}: it was trained on another dataset (manifest hash differs)")
    if "training_state" not in extra:
        raise CheckpointError(f"cannot resume from {path}: it holds no optimizer state")
    state = extra["training_state"]
    model.load_state_dict(saved.state_dict())
    optimizer.load_state_dict(_int_keys(state["optimizer"]))
    scheduler.load_state_dict(state["scheduler"])
    return [dict(row) for row in state["history"]]


def _string_keys(optimizer_state: dict[str, Any]) -> dict[str, Any]:
    """Checkpoint extras take string keys only: the optimizer's per-parameter state is keyed by index."""
    return {"state": {str(k): v for k, v in optimizer_state["state"].items()},
            "param_groups": optimizer_state["param_groups"]}


def _int_keys(optimizer_state: dict[str, Any]) -> dict[str, Any]:
    return {"state": {int(k): v for k, v in optimizer_state["state"].items()},
            "param_groups": optimizer_state["param_groups"]}


def code_revision() -> str:
    """``git rev-parse HEAD`` of the source tree (+ "-dirty" with uncommitted changes), else "unknown"."""
    root = Path(__file__).resolve().parents[2]
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True, timeout=10)
        status = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=root,
                                capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.TimeoutExpired):
        return "unknown"
    if head.returncode != 0:
        return "unknown"
    return head.stdout.strip() + ("-dirty" if status.stdout.strip() else "")
