"""The training log as a CSV table and a loss-curve PNG, both rewritten atomically after every epoch."""

from __future__ import annotations

import csv
import io
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the file-only backend)

from metdrive_sumo.atomic import atomic_write, write_text_atomic  # noqa: E402

LOG_COLUMNS = ("epoch", "lr", "train_loss", "train_l1", "train_tg", "train_occupancy", "train_light", "train_path",
               "val_l1", "val_tg", "val_occupancy", "val_light", "val_path", "val_ade_m", "val_fde_m",
               "train_samples_per_s", "epoch_s")


def write_log_csv(path: Path, history: list[dict[str, float]]) -> None:
    """One row per epoch, columns LOG_COLUMNS."""
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=LOG_COLUMNS, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    for row in history:
        writer.writerow({key: f"{row.get(key, 0.0):.6g}" for key in LOG_COLUMNS})  # older runs lack some columns
    write_text_atomic(path, text.getvalue())


def write_loss_curve(path: Path, history: list[dict[str, float]], title: str) -> None:
    """Waypoint L1 (train, validation), TG and auxiliary losses if trained, and validation ADE / FDE per epoch."""
    epochs = [row["epoch"] for row in history]
    figure, (losses, errors) = plt.subplots(1, 2, figsize=(10, 4))
    figure.subplots_adjust(left=0.07, right=0.98, bottom=0.13, top=0.85, wspace=0.25)
    losses.plot(epochs, [row["train_l1"] for row in history], "o-", label="train L1")
    losses.plot(epochs, [row["val_l1"] for row in history], "o-", label="validation L1")
    if any(row["train_tg"] > 0 for row in history):
        losses.plot(epochs, [row["train_tg"] for row in history], "o--", label="train TG")
    for aux in ("occupancy", "light"):
        if any(row.get(f"train_{aux}", 0) > 0 for row in history):
            losses.plot(epochs, [row[f"train_{aux}"] for row in history], "o--", label=f"train {aux}")
            losses.plot(epochs, [row[f"val_{aux}"] for row in history], "o:", label=f"validation {aux}")
    losses.set(xlabel="epoch", ylabel="loss (m, m²)", yscale="log", title="losses")
    errors.plot(epochs, [row["val_ade_m"] for row in history], "o-", label="validation ADE")
    errors.plot(epochs, [row["val_fde_m"] for row in history], "o-", label="validation FDE")
    errors.set(xlabel="epoch", ylabel="metres", title="waypoint error")
    for axes in (losses, errors):
        axes.grid(alpha=0.3)
        axes.legend()
    figure.suptitle(title)
    try:
        with atomic_write(path) as file:
            figure.savefig(file, format="png", dpi=100)
    finally:
        plt.close(figure)
