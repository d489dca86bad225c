"""The agent protocol: what the episode loop asks of a driver."""

from __future__ import annotations

from typing import Protocol

import numpy as np
import sumolib

from metdrive_sumo.types import Control, Route, Snapshot


class Agent(Protocol):
    """A driver. Learned agents build their own sensor inputs from the snapshot with their rig."""

    name: str

    def reset(self, net: sumolib.net.Net, route: Route) -> None:
        """Prepare for a new episode on this route."""

    def act(self, snapshot: Snapshot) -> Control:
        """Choose the controls for the next policy period."""


class AgentWrapper:
    """Base of an agent that alters another's controls: the inner agent's waypoints and checkpoint show
    through (the recorder asks for both)."""

    def __init__(self, inner: Agent) -> None:
        self.inner = inner

    @property
    def last_waypoints(self) -> np.ndarray | None:
        return getattr(self.inner, "last_waypoints", None)

    @property
    def checkpoint(self) -> str:
        return getattr(self.inner, "checkpoint", "")
