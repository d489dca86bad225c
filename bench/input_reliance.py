"""How much a checkpoint leans on each input: validation ADE with one input shuffled across the batch.

Each input (image, BEV, target point, the steer/throttle channels of the history) in turn is
replaced by another sample's, and the waypoint ADE is printed beside the real-input ADE, on all
validation samples and on the eventful ones (those that slow down, start off or turn). An input
whose shuffling leaves the ADE unchanged is one the model ignores.

    python bench/input_reliance.py --checkpoint checkpoints/metdrive-lite.pt --data DIR
"""

from __future__ import annotations

import argparse
from collections.abc import Callable

import numpy as np
import torch

from metdrive_sumo.model.checkpoint import load_checkpoint
from metdrive_sumo.training.data import collate, open_training_data
from metdrive_sumo.training.spec import InputSpec

Batch = dict[str, torch.Tensor]


def _shuffled(key: str, channels: slice | None = None) -> Callable[[Batch, torch.Tensor], Batch]:
    def shuffle(batch: Batch, order: torch.Tensor) -> Batch:
        values = batch[key].clone()
        if channels is None:
            values = values[order]
        else:
            values[..., channels] = batch[key][order][..., channels]
        return {**batch, key: values}
    return shuffle


INPUTS = {"image": _shuffled("image"), "bev": _shuffled("bev"), "target point": _shuffled("target_point"),
          "steer+throttle history": _shuffled("history", slice(1, 3))}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--checkpoint", required=True)
    parser.add_argument("--data", required=True, help="the episode folder the checkpoint was trained on")
    parser.add_argument("--samples", type=int, default=400, help="validation samples per set")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    model, config, extra = load_checkpoint(args.checkpoint)
    model.eval()
    spec = InputSpec.from_checkpoint_extra(extra, args.checkpoint)  # the inputs as the checkpoint was trained
    data = open_training_data(args.data, config, spec.history_stride * spec.policy_dt_s, spec.control_smoothing_rows,
                              spec.history_controls)
    held_out = set(extra["dataset"]["val_episodes"])
    rows = np.array([i for i, episode in enumerate(data.episodes) if episode in held_out])
    rng = np.random.default_rng(args.seed)
    print(f"{args.checkpoint} ({config.variant}): validation ADE (m) with one input shuffled across the batch")
    for name, keep in (("all", np.ones(len(rows), bool)), ("eventful", data.eventful[rows])):
        picked = rng.choice(rows[keep], size=min(args.samples, int(keep.sum())), replace=False)
        batch = collate([data.samples[int(i)] for i in picked])
        order = torch.randperm(len(picked), generator=torch.Generator().manual_seed(args.seed))
        with torch.no_grad():
            def ade(inputs: Batch) -> float:
                return (model(inputs)["waypoints"] - inputs["waypoints"]).norm(dim=-1).mean().item()
            real = ade(batch)
            shuffled = {key: ade(shuffle(batch, order)) for key, shuffle in INPUTS.items()}
        print(f"  {name} ({len(picked)} samples): real {real:.3f}  "
              + "  ".join(f"{key} {value:.3f} ({value / real:.2f}x)" for key, value in shuffled.items()))


if __name__ == "__main__":
    main()
