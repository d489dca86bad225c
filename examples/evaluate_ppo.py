"""Evaluate a policy saved by ``train_ppo.py --save DIR`` on held-out routes, against an untrained one.

    python examples/evaluate_ppo.py DIR --routes 10 --first-seed 10000

Each policy acts deterministically (its mean action) on the same seeded routes (seeds the training
did not start from: training draws its route seeds from the generator seeded with ``--seed``), with
the training's episode cut; prints each route's end and the mean route completion and driving score.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from train_ppo import make_env


def evaluate(model: object, normalizer: object, args: argparse.Namespace) -> list[tuple[float, float, str]]:
    """(route completion %, driving score, status) of each route."""
    env = make_env(args.route_length_m, args.traffic, args.max_steps)
    results = []
    for seed in range(args.first_seed, args.first_seed + args.routes):
        observation, info = env.reset(seed=seed)
        while True:
            action, _ = model.predict(normalizer.normalize_obs(observation), deterministic=True)
            observation, _, terminated, truncated, info = env.step(action)
            if terminated or truncated:
                break
        status = info["record"].status if "record" in info else "cut"
        results.append((info["route_completion_pct"], info["driving_score"], status))
    env.close()
    return results


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("saved", type=Path, help="the --save folder of train_ppo.py")
    parser.add_argument("--routes", type=int, default=10)
    parser.add_argument("--first-seed", type=int, default=10_000)
    parser.add_argument("--route-length-m", type=float, default=200.0)
    parser.add_argument("--traffic", default="light")
    parser.add_argument("--max-steps", type=int, default=500)
    args = parser.parse_args(argv)
    import pickle

    import torch
    from stable_baselines3 import PPO

    torch.set_num_threads(1)
    trained = PPO.load(args.saved / "ppo_drive.zip", device="cpu")
    with (args.saved / "vec_normalize.pkl").open("rb") as f:
        normalizer = pickle.load(f)  # the VecNormalize of the training, its statistics frozen here
    normalizer.training = False
    untrained = PPO(trained.policy_class, _spaces_env(args), policy_kwargs=trained.policy_kwargs, seed=0,
                    device="cpu")  # the same network, freshly initialised
    for name, model in (("untrained", untrained), ("trained", trained)):
        results = evaluate(model, normalizer, args)
        for seed, (completion, score, status) in enumerate(results, args.first_seed):
            print(f"{name:9} seed {seed}: RC {completion:5.1f} %  DS {score:5.1f}  {status}")
        print(f"{name:9} mean over {len(results)} routes: RC {np.mean([r[0] for r in results]):.1f} %, "
              f"DS {np.mean([r[1] for r in results]):.1f}")
    return 0


def _spaces_env(args: argparse.Namespace) -> object:
    """An env for the untrained policy's spaces (closed: the policy only reads its spaces)."""
    env = make_env(args.route_length_m, args.traffic, args.max_steps)
    env.close()
    return env


if __name__ == "__main__":
    sys.exit(main())
