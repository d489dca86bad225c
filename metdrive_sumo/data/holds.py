"""Holds at green lights: collection states in which the ego stands at a green light's stop line.

A car that stands close to a light has, in plain expert driving, almost always stopped for a red, so a
light head learns "standing at the line" as red and a learned agent may then wait through a whole
green. With holds on, the wrapped agent brakes to a stop at a seeded share of the green lights on its
route, at a seeded distance before the line (or as soon as the light is green while it stands within
reach of the line, as after a red), and waits a seeded time before the inner agent drives on. The
held frames are flagged ``perturbed``: no trajectory label ever shows the hold, while the light labels
of those frames (green: no hazard) stay true, and the departure afterwards is the inner agent's own.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sumolib

from metdrive_sumo.agents.base import Agent, AgentWrapper
from metdrive_sumo.data.features import LIGHT_HAZARD_RANGE_M
from metdrive_sumo.errors import ConfigError
from metdrive_sumo.types import GREEN_LETTERS, STANDING_MPS, Control, LightInfo, Route, Snapshot


@dataclass(frozen=True)
class HoldConfig:
    """Which green lights the ego stops at, how far before the line and for how long."""

    share: float = 0.8  # of the green lights on the route, chosen per light
    distance_m: tuple[float, float] = (0.0, LIGHT_HAZARD_RANGE_M)  # before the stop line, where braking begins
    hold_s: tuple[float, float] = (2.0, 8.0)  # standing, once stopped

    def __post_init__(self) -> None:
        if not 0 <= self.share <= 1:
            raise ConfigError(f"hold share must be in [0, 1], got {self.share}")
        if not (0 <= self.distance_m[0] <= self.distance_m[1] and 0 < self.hold_s[0] <= self.hold_s[1]):
            raise ConfigError("hold distance_m and hold_s must be ordered (low, high) ranges, hold_s positive")


class GreenHoldAgent(AgentWrapper):
    """Wraps an agent; brakes to a stop and stands at seeded green lights (see the module docstring).

    ``perturbed`` is true from the first braking step to the end of the hold, and whenever the inner
    agent's own control is perturbed.
    """

    def __init__(self, inner: Agent, seed: int, config: HoldConfig = HoldConfig(), policy_hz: float = 10.0) -> None:
        super().__init__(inner)
        self.name = f"{inner.name}+holds"
        self.config, self.seed, self.policy_hz = config, seed, policy_hz
        self.holding = False

    @property
    def perturbed(self) -> bool:
        return self.holding or bool(getattr(self.inner, "perturbed", False))

    def reset(self, net: sumolib.net.Net, route: Route) -> None:
        self.inner.reset(net, route)
        self._rng = np.random.default_rng(self.seed)
        self._light: tuple[str, int] | None = None  # the light the plan below is for
        self._trigger_m: float | None = None  # hold at this light from this distance on; None: pass it
        self._standing_left = 0  # policy steps still to stand once stopped
        self.holding = False

    def act(self, snapshot: Snapshot) -> Control:
        control = self.inner.act(snapshot)  # the inner agent keeps its own state current on every step
        light = snapshot.ego_light
        if (None if light is None else (light.tls_id, light.link_index)) != self._light:
            self._plan(light)
        green = light is not None and light.state in GREEN_LETTERS
        standing = snapshot.ego.speed_mps < STANDING_MPS
        if not self.holding and green and self._trigger_m is not None and \
                0 <= light.distance_m <= (self.config.distance_m[1] if standing else self._trigger_m):
            self.holding, self._trigger_m = True, None
            self._standing_left = max(1, round(self._rng.uniform(*self.config.hold_s) * self.policy_hz))
        if self.holding and (not green or self._standing_left == 0):
            self.holding = False
        if not self.holding:
            return control
        if standing:
            self._standing_left -= 1
        return Control(control.steer, 0.0, 1.0)

    def _plan(self, light: LightInfo | None) -> None:
        """Draw, once per light, whether and from how far before its line the ego holds there."""
        self._light = None if light is None else (light.tls_id, light.link_index)
        hold = self._rng.random() < self.config.share
        distance_m = self._rng.uniform(*self.config.distance_m)
        self._trigger_m = distance_m if hold and light is not None else None
