"""Live state of running jobs: samples sent from the episode loop.

A job process samples its episode at ``live_hz`` (`LiveSender`, a `run_route` callback) and sends
each sample to its worker, which puts it on ``metdrive/<run>/live/<worker>/<job>`` (payload in
`distributed.keys`); `watch` shows them (`distributed.bridge.show_tables`). Nothing heavier than the
episode loop itself is imported here: a job process pays for it on every job.
"""

from __future__ import annotations

import time
from typing import Callable

from metdrive_sumo.evaluation.criteria import Infraction, RouteRecord
from metdrive_sumo.evaluation.runner import RouteJob
from metdrive_sumo.evaluation.scoring import infraction_penalty
from metdrive_sumo.types import Control, Snapshot
from metdrive_sumo.world.sumo import SumoWorld


class LiveSender:
    """A `run_route` callback sending ``{"live": sample}`` through `send` at most `live_hz` times a second."""

    def __init__(self, send: Callable[[dict], None], live_hz: float) -> None:
        self.send, self.period_s = send, 1.0 / live_hz
        self.next_s = 0.0

    def on_start(self, job: RouteJob, world: SumoWorld) -> None:
        self.length_m, self.route_m, self.counts = max(world.route.length_m, 1.0), 0.0, {}
        self.started_s = time.perf_counter()

    def on_step(self, snapshot: Snapshot, control: Control, infractions: list[Infraction]) -> None:
        for infraction in infractions:
            self.counts[infraction.key] = self.counts.get(infraction.key, 0) + 1
        self.route_m = max(self.route_m, float(snapshot.route_index))
        if (now_s := time.perf_counter()) < self.next_s:
            return
        self.next_s = now_s + self.period_s
        progress_pct = min(100.0, 100.0 * self.route_m / self.length_m)
        ego = snapshot.ego
        self.send({"live": {"time_s": snapshot.time_s, "wall_s": now_s - self.started_s, "x_m": ego.x_m,
                            "y_m": ego.y_m, "speed_mps": ego.speed_mps, "route_m": self.route_m,
                            "route_length_m": self.length_m, "progress_pct": progress_pct,
                            "score_pct": progress_pct * infraction_penalty(self.counts),
                            "infractions": dict(self.counts)}})

    def on_end(self, record: RouteRecord) -> None:
        pass
