"""Train a small PPO policy (stable-baselines3) on Drive-v0's low-dimensional observations.

    pip install -e '.[rl]'
    nice -n 10 python examples/train_ppo.py --timesteps 300000 --out results/gym

Town02, light traffic, short seeded routes (200 m), one subprocess per env. The policy outputs
(steer, pedal): pedal > 0 is throttle, pedal < 0 brake. The reward is the env's default, the gain
of the route's driving score, so an episode's return is its driving score (percent) if it ends by
the leaderboard's criteria; episodes are also cut (truncated) after ``--max-steps`` policy steps.
Every finished episode is appended to ``OUT/training.csv`` as it ends (Ctrl-C keeps them), and
``OUT/learning_curve.png`` plots return and route completion over the training steps.
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

import gymnasium
import numpy as np

import metdrive_sumo.envs  # noqa: F401  (registers metdrive_sumo/Drive-v0)

CSV_FIELDS = ("timesteps", "episode", "return", "route_completion_pct", "driving_score", "length_steps")


class PedalAction(gymnasium.ActionWrapper):
    """(steer, pedal) in [-1, 1]^2 -> the env's (steer, throttle, brake)."""

    def __init__(self, env: gymnasium.Env) -> None:
        super().__init__(env)
        self.action_space = gymnasium.spaces.Box(-1.0, 1.0, (2,), np.float32)

    def action(self, action: np.ndarray) -> np.ndarray:
        steer, pedal = np.clip(action, -1.0, 1.0)
        return np.array([steer, max(pedal, 0.0), max(-pedal, 0.0)], np.float32)


def make_env(route_length_m: float, traffic: str, max_steps: int) -> gymnasium.Env:
    env = gymnasium.make("metdrive_sumo/Drive-v0", net="town02", traffic=traffic, route_length_m=route_length_m,
                         sensors=None, action="controls", max_episode_steps=max_steps)
    return PedalAction(env)


def plot(csv_path: Path, png_path: Path, title: str, window: int = 50) -> None:
    """Return and route completion of every training episode, with a moving mean over ``window`` episodes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with csv_path.open() as f:
        rows = list(csv.DictReader(f))
    steps = np.array([float(r["timesteps"]) for r in rows])
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, key, label in zip(axes, ("return", "route_completion_pct"), ("episode return", "route completion (%)")):
        values = np.array([float(r[key]) for r in rows])
        ax.plot(steps, values, ".", alpha=0.25, markersize=3, label="episode")
        if len(values) >= window:
            mean = np.convolve(values, np.ones(window) / window, mode="valid")
            ax.plot(steps[window - 1:], mean, linewidth=2, label=f"mean of {window} episodes")
        ax.set_xlabel("environment steps")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend()
    fig.suptitle(title)
    fig.tight_layout()
    part = png_path.with_name(f".{png_path.name}.part.png")
    fig.savefig(part, dpi=110)
    part.replace(png_path)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--timesteps", type=int, default=300_000)
    parser.add_argument("--envs", type=int, default=2, help="subprocesses, one env each")
    parser.add_argument("--route-length-m", type=float, default=200.0)
    parser.add_argument("--traffic", default="light")
    parser.add_argument("--max-steps", type=int, default=500, help="policy steps (0.1 s) before an episode is cut")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=Path("results/gym"), help="where the CSV and the PNG go")
    parser.add_argument("--save", type=Path, help="save the policy and its observation normaliser in this folder")
    args = parser.parse_args(argv)
    try:
        from stable_baselines3 import PPO
        from stable_baselines3.common.callbacks import BaseCallback
        from stable_baselines3.common.env_util import make_vec_env
        from stable_baselines3.common.vec_env import SubprocVecEnv, VecNormalize
    except ImportError:
        print("error: this example needs stable-baselines3: pip install -e '.[rl]'", file=sys.stderr)
        return 2
    import torch

    if args.timesteps < 1 or args.envs < 1:
        print("error: --timesteps and --envs must be >= 1", file=sys.stderr)
        return 2
    metdrive_sumo.envs.DriveEnv(net="town02", traffic=args.traffic, route_length_m=args.route_length_m,
                                sensors=None).close()  # a bad option fails here, before any worker starts
    torch.set_num_threads(1)
    args.out.mkdir(parents=True, exist_ok=True)
    csv_path, png_path = args.out / "training.csv", args.out / "learning_curve.png"

    class EpisodeLog(BaseCallback):
        """Appends every finished episode to the CSV as it ends."""

        def _on_training_start(self) -> None:
            self.file = csv_path.open("w", newline="")
            self.writer = csv.DictWriter(self.file, CSV_FIELDS)
            self.writer.writeheader()
            self.episodes = 0

        def _on_step(self) -> bool:
            for info, done in zip(self.locals["infos"], self.locals["dones"]):
                if done and "episode" in info:
                    self.episodes += 1
                    self.writer.writerow({"timesteps": self.num_timesteps, "episode": self.episodes,
                                          "return": round(info["episode"]["r"], 3),
                                          "route_completion_pct": round(info["route_completion_pct"], 2),
                                          "driving_score": round(info["driving_score"], 2),
                                          "length_steps": info["episode"]["l"]})
                    self.file.flush()
            return True

        def _on_training_end(self) -> None:
            self.file.close()

    env_kwargs = {"route_length_m": args.route_length_m, "traffic": args.traffic, "max_steps": args.max_steps}
    venv = make_vec_env(make_env, n_envs=args.envs, seed=args.seed, vec_env_cls=SubprocVecEnv,
                        env_kwargs=env_kwargs, vec_env_kwargs={"start_method": "spawn"})
    venv = VecNormalize(venv, norm_obs=True, norm_reward=True, gamma=0.99)
    model = PPO("MultiInputPolicy", venv, n_steps=1024, batch_size=256, n_epochs=10, learning_rate=3e-4,
                gamma=0.99, gae_lambda=0.95, ent_coef=0.0, policy_kwargs={"net_arch": [64, 64], "log_std_init": -0.5},
                seed=args.seed, device="cpu", verbose=0)
    try:
        model.learn(total_timesteps=args.timesteps, callback=EpisodeLog())
    except KeyboardInterrupt:
        print("interrupted: keeping the episodes so far", file=sys.stderr)
    finally:
        venv.close()
    if args.save:
        args.save.mkdir(parents=True, exist_ok=True)
        model.save(args.save / "ppo_drive.zip")
        venv.save(str(args.save / "vec_normalize.pkl"))
    plot(csv_path, png_path, f"PPO on metdrive_sumo/Drive-v0: town02, {args.traffic} traffic, "
                             f"{args.route_length_m:g} m routes, low-dimensional observations")
    with csv_path.open() as f:
        rows = list(csv.DictReader(f))
    for name, part in (("first", rows[:100]), ("last", rows[-100:])):
        print(f"{name} {len(part)} episodes: mean return {np.mean([float(r['return']) for r in part]):.1f}, "
              f"route completion {np.mean([float(r['route_completion_pct']) for r in part]):.1f} %, "
              f"driving score {np.mean([float(r['driving_score']) for r in part]):.1f}")
    print(f"wrote {csv_path}, {png_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
