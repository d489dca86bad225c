"""A trained METDrive (or TransFuser) checkpoint as a policy of Drive-v0's ``"waypoints"`` action mode.

    policy = CheckpointPolicy("checkpoints/metdrive-lite.pt")
    env = gymnasium.make("metdrive_sumo/Drive-v0", net="town02", **policy.env_options())
    observation, info = env.reset(seed=1)
    observation, reward, terminated, truncated, info = env.step(policy(observation))

The env then builds the observations as the checkpoint was trained (its input spec, rig and history
length) and follows the predicted waypoints with TransFuser's PID controller. Unlike
:class:`~metdrive_sumo.agents.metdrive.MetDriveAgent` it neither steers along a path head's path nor
applies the agent's safety brakes: those need more than waypoints from the policy.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import torch

from metdrive_sumo.model.checkpoint import load_checkpoint
from metdrive_sumo.model.inference import FrozenDriver
from metdrive_sumo.training.spec import InputSpec


class CheckpointPolicy:
    """``policy(observation)`` -> (num_waypoints, 2) float32 ego-frame waypoints of the checkpoint's network."""

    def __init__(self, checkpoint: str | Path, threads: int | None = 1) -> None:
        self.checkpoint = Path(checkpoint)
        self.model, self.config, extra = load_checkpoint(self.checkpoint)
        self.input_spec = InputSpec.from_checkpoint_extra(extra, str(self.checkpoint))
        self.input_spec.rig_config(self.config)  # the preset fits the network (else ValueError)
        if threads is not None:
            torch.set_num_threads(threads)
        self._driver: FrozenDriver | None = None  # traced on the first observation

    def env_options(self) -> dict[str, Any]:
        """The Drive-v0 options whose observations and actions fit this checkpoint."""
        return {"sensors": self.input_spec.sensor_preset, "input_spec": self.input_spec, "action": "waypoints",
                "history_len": self.config.history_len, "num_waypoints": self.config.num_waypoints,
                "waypoint_dt_s": self.config.waypoint_dt_s}

    def __call__(self, observation: dict[str, np.ndarray]) -> np.ndarray:
        inputs = {key: torch.as_tensor(value)[None] for key, value in observation.items()}
        inputs["speed_mps"] = torch.as_tensor(observation["speed_mps"])  # (1,): a batch of one speed
        if self._driver is None:
            self._driver = FrozenDriver(self.model, inputs)
        return self._driver(inputs)["waypoints"][0].numpy()
