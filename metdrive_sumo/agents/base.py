"""The agent protocol: what the episode loop asks of a driver."""

from __future__ import annotations

from typing import Protocol

import sumolib

from metdrive_sumo.types import Control, Route, Snapshot


class Agent(Protocol):
    """A driver. Learned agents build their own sensor inputs from the snapshot with their rig."""

    name: str

    def reset(self, net: sumolib.net.Net, route: Route) -> None:
        """Prepare for a new episode on this route."""

    def act(self, snapshot: Snapshot) -> Control:
        """Choose the controls for the next policy period."""
