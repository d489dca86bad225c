"""How much a checkpoint leans on each input: validation ADE with one input shuffled across the batch.

Each input (image, BEV, target point, the steer/throttle channels of the history) in turn is
replaced by another sample's, and the waypoint ADE is printed beside the real-input ADE, on all
validation samples and on the eventful ones (those that slow down, start off or turn). An input
whose shuffling leaves the ADE unchanged is one the model ignores.

Then the lateral response: moving validation samples (over 3 m/s) are re-viewed from 1 m to the
left and to the right (``training.viewpoint.view_from``, no turn), and the mean change of the
predicted wp1's lateral coordinate per metre of shift is printed with every input moved, with only
the sensors (image and BEV) moved and with only the target point moved, beside the label's own
change (the recorded path pulled back over 10 m). A plan that re-centres answers about as its label
does; one that answers to the target point alone cannot see its lane.

Last, the steer-history response: on the same moving samples, the history's steer channel is scaled
by 0.75, 1.5 and 2 (what a controller steer gain that much off the trained one feeds back), and the
mean change of wp1's lateral coordinate per unit of the history's mean steer change is printed
(its sign: + when the plan turns further the way it has been steering).

    python bench/input_reliance.py --checkpoint checkpoints/metdrive-lite.pt --data DIR
"""

from __future__ import annotations

import argparse
from collections.abc import Callable

import numpy as np
import torch

from metdrive_sumo.model.checkpoint import load_checkpoint
from metdrive_sumo.sensors import RigConfig
from metdrive_sumo.training.data import collate, open_training_data
from metdrive_sumo.training.spec import InputSpec
from metdrive_sumo.training.viewpoint import ViewpointShift, view_from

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


LATERAL_SHIFT_M = 1.0
MOVING_MPS = 3.0
REJOIN_M = ViewpointShift().rejoin_m  # as training re-views samples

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
    data = open_training_data(args.data, config, history_dt_s=spec.history_stride * spec.policy_dt_s,
                              control_smoothing_rows=spec.control_smoothing_rows,
                              history_controls=spec.history_controls, target_rule=spec.target_rule,
                              steer_gain=spec.steer_gain)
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
    moving = []
    for i in rng.permutation(rows):
        sample = data.samples[int(i)]
        if float(sample["speed_mps"]) > MOVING_MPS:
            moving.append(sample)
        if len(moving) == args.samples:
            break
    batch = collate(moving)
    print(f"  lateral response, wp1 y per metre of shift ({len(batch['waypoints'])} moving samples): "
          + "  ".join(f"{key} {value:+.2f}" for key, value in lateral_response(model, batch, spec.rig_config(config)).items()))
    print(f"  steer-history response, wp1 y (m) per unit of mean history steer change ({len(batch['waypoints'])} moving samples): "
          + "  ".join(f"x{scale:g} {value:+.2f}" for scale, value in steer_history_response(model, batch).items()))


def steer_history_response(model: torch.nn.Module, batch: Batch, scales: tuple[float, ...] = (0.75, 1.5, 2.0)
                           ) -> dict[float, float]:
    """Change of wp1's lateral coordinate, signed by the history's steer, per unit of that steer's scaling."""
    steer = batch["history"][..., 1]
    direction = torch.sign(steer.mean(dim=-1))
    response = {}
    with torch.no_grad():
        base = model(batch)["waypoints"][:, 1, 1]
        for scale in scales:
            history = batch["history"].clone()
            history[..., 1] = (steer * scale).clamp(-1.0, 1.0)
            change = (model({**batch, "history": history})["waypoints"][:, 1, 1] - base) * direction
            steer_change = (history[..., 1] - steer).mean(dim=-1).abs()
            moved = steer_change > 1e-3
            response[scale] = (change[moved].sum() / steer_change[moved].sum()).item() if moved.any() else float("nan")
    return response


def lateral_response(model: torch.nn.Module, batch: Batch, rig: RigConfig) -> dict[str, float]:
    """Mean change of wp1's lateral coordinate per metre of a sideways re-view, left and right averaged."""
    count = len(batch["waypoints"])
    with torch.no_grad():
        base = model(batch)["waypoints"][:, 1, 1]
        sums = dict.fromkeys(("label", "all inputs", "sensors only", "target point only"), 0.0)
        for shift_m in (LATERAL_SHIFT_M, -LATERAL_SHIFT_M):
            moved = view_from(batch, torch.full((count,), shift_m), torch.zeros(count), rig, REJOIN_M)
            variants = {"all inputs": moved, "sensors only": {**batch, "image": moved["image"], "bev": moved["bev"]},
                        "target point only": {**batch, "target_point": moved["target_point"]}}
            sums["label"] += (moved["waypoints"][:, 1, 1] - batch["waypoints"][:, 1, 1]).mean().item() / shift_m
            for key, inputs in variants.items():
                sums[key] += (model(inputs)["waypoints"][:, 1, 1] - base).mean().item() / shift_m
    return {key: value / 2 for key, value in sums.items()}


if __name__ == "__main__":
    main()
