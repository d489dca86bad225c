"""Gymnasium environments over the project's world, sensors and leaderboard scoring.

Importing this package registers ``metdrive_sumo/Drive-v0`` (:class:`DriveEnv`)::

    import gymnasium, metdrive_sumo.envs
    env = gymnasium.make("metdrive_sumo/Drive-v0", net="town02", traffic="light", sensors=None)
    envs = metdrive_sumo.envs.make_vec(4, net="town02", sensors=None)  # one subprocess each
"""

from __future__ import annotations

from functools import partial
from typing import Any

import gymnasium

from metdrive_sumo.envs.drive import ACTIONS, DriveEnv, EnvError, StepOutcome, driving_score_gain

ENV_ID = "metdrive_sumo/Drive-v0"

__all__ = ["ACTIONS", "ENV_ID", "DriveEnv", "EnvError", "StepOutcome", "driving_score_gain", "make_vec"]

if ENV_ID not in gymnasium.registry:
    gymnasium.register(id=ENV_ID, entry_point="metdrive_sumo.envs.drive:DriveEnv")


def _make(options: dict[str, Any]) -> gymnasium.Env:
    """One env; a module-level function, so a spawned worker imports this package (and the registration)."""
    return gymnasium.make(ENV_ID, **options)


def make_vec(n: int, context: str = "spawn", **options: Any) -> gymnasium.vector.AsyncVectorEnv:
    """``n`` Drive-v0 envs, each in its own subprocess (libsumo runs one simulation per process).

    The options are checked here first, so a bad one fails before any worker starts.
    ``envs.reset(seed=s)`` seeds env i with s + i.
    """
    if not isinstance(n, int) or n < 1:
        raise EnvError(f"make_vec needs n >= 1 environments, got {n!r}")
    DriveEnv(**options).close()
    return gymnasium.vector.AsyncVectorEnv([partial(_make, options)] * n, context=context)
