"""The shipped METDrive-lite checkpoint driving one route through Drive-v0's waypoints action mode.

    python examples/drive_checkpoint.py --seed 1 --route-length-m 300

Prints each infraction as it happens and the route's leaderboard record at the end.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import gymnasium

import metdrive_sumo.envs  # noqa: F401  (registers metdrive_sumo/Drive-v0)
from metdrive_sumo.agents.registry import default_checkpoint
from metdrive_sumo.envs.policy import CheckpointPolicy


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--checkpoint", type=Path, default=default_checkpoint("metdrive"))
    parser.add_argument("--net", default="town02")
    parser.add_argument("--traffic", default="light")
    parser.add_argument("--route-length-m", type=float, default=300.0)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args(argv)
    try:
        policy = CheckpointPolicy(args.checkpoint)
        env = gymnasium.make("metdrive_sumo/Drive-v0", net=args.net, traffic=args.traffic,
                             route_length_m=args.route_length_m, **policy.env_options())
    except (ValueError, OSError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    observation, info = env.reset(seed=args.seed)
    total_reward, steps = 0.0, 0
    while True:
        observation, reward, terminated, truncated, info = env.step(policy(observation))
        total_reward, steps = total_reward + reward, steps + 1
        for infraction in info["infractions"]:
            print(f"{info['time_s']:7.1f} s  {infraction.text}")
        if terminated or truncated:
            break
    env.close()
    record = info["record"]
    print(f"{record.status} after {steps} steps: RC {record.scores.score_route:.1f} %, "
          f"IS {record.scores.score_penalty:.3f}, DS {record.scores.score_composed:.1f}; return {total_reward:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
