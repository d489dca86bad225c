"""Drive-v0 speed: env steps per second, with and without sensors, against the bare world loop.

One run, one town, one traffic density, the same constant control everywhere (steer 0, throttle
0.3): the bare loop steps a ``SumoWorld`` directly (two SUMO steps per policy step, nothing else);
the env modes add the leaderboard criteria at every SUMO step and their observations (the
low-dimensional state; the lite rig's camera, LiDAR, BEV and the agent's features). Only the time
inside ``step`` counts; when the criteria end a route (it deviates at a turn) the env resets onto
the next seeded route, untimed.

    python bench/bench_env.py [--net town02] [--traffic dense] [--steps 300] [--seed 1]
"""

from __future__ import annotations

import argparse
import time

import gymnasium
import numpy as np

import metdrive_sumo.envs  # noqa: F401  (registers metdrive_sumo/Drive-v0)
from metdrive_sumo.evaluation.runner import RouteJob, job_world, prepare
from metdrive_sumo.types import Control

CONTROL = Control(steer=0.0, throttle=0.3, brake=0.0)


def bare_steps_per_s(job: RouteJob, steps: int) -> float:
    """Policy steps per second of a SumoWorld stepped with CONTROL, nothing else."""
    with job_world(job, prepare(job)) as world:
        started_s = time.perf_counter()
        for _ in range(steps * job.steps_per_action):
            world.step(CONTROL)
        return steps / (time.perf_counter() - started_s)


def env_steps_per_s(options: dict, steps: int, seed: int) -> tuple[float, int]:
    """Env steps per second (time inside step only) and the number of routes begun."""
    env = gymnasium.make("metdrive_sumo/Drive-v0", **options)
    action = np.array([CONTROL.steer, CONTROL.throttle, CONTROL.brake], np.float32)
    env.reset(seed=seed)
    stepping_s, routes = 0.0, 1
    for _ in range(steps):
        started_s = time.perf_counter()
        _, _, terminated, truncated, _ = env.step(action)
        stepping_s += time.perf_counter() - started_s
        if terminated or truncated:
            env.reset()
            routes += 1
    env.close()
    return steps / stepping_s, routes


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--net", default="town02")
    parser.add_argument("--traffic", default="dense")
    parser.add_argument("--route-length-m", type=float, default=1000.0)
    parser.add_argument("--steps", type=int, default=300, help="policy steps (0.1 s) per mode")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    job = RouteJob(net=args.net, seed=args.seed, route_length_m=args.route_length_m, traffic=args.traffic)
    bare = bare_steps_per_s(job, args.steps)
    print(f"{args.net}, {args.traffic} traffic, {args.steps} policy steps (0.1 s, 2 SUMO steps) per mode")
    print(f"{'mode':34} {'steps/s':>8} {'sim s/wall s':>12} {'bare/mode':>10} {'routes':>7}")
    print(f"{'bare world loop (SumoWorld.step)':34} {bare:8.1f} {bare / 10:12.1f} {1.0:10.2f} {'1':>7}")
    common = {"net": args.net, "traffic": args.traffic, "route_length_m": args.route_length_m}
    for name, sensors in (("env, low-dimensional (sensors=None)", None), ("env, sensors='lite'", "lite")):
        rate, routes = env_steps_per_s({**common, "sensors": sensors}, args.steps, args.seed)
        print(f"{name:34} {rate:8.1f} {rate / 10:12.1f} {bare / rate:10.2f} {routes:7d}")


if __name__ == "__main__":
    main()
