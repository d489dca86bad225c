"""A job's frames for `watch --foxglove` (`distributed.bridge`), sent over zenoh only while watched.

A worker's job process runs a :class:`FramePublisher` (a `run_route` callback). It holds the
liveliness token ``metdrive/<run>/frames/<worker>/<job>`` and the ego channel's publisher (keys and
payloads in `distributed.keys`). Until a subscriber matches that publisher (zenoh's matching status)
nothing else is made: no sensor rig, no other publishers, not even the recording's channel module
is imported, so an unwatched job costs a clock read per policy step. From the first match on, at
most ``frames_hz`` times a second while someone watches, it renders the sensor rig and puts the
frame's messages as :class:`~metdrive_sumo.data.channels.EpisodeFrames` encodes them for the MCAP
file. Congestion control DROP: a slow watcher loses frames, it never slows the simulation.
"""

from __future__ import annotations

import time
from typing import Callable

import numpy as np
import zenoh

from metdrive_sumo.agents.base import Agent
from metdrive_sumo.data.topics import EGO
from metdrive_sumo.evaluation.criteria import Infraction, RouteRecord
from metdrive_sumo.evaluation.runner import RouteJob
from metdrive_sumo.sensors import RigConfig
from metdrive_sumo.types import Control, Snapshot
from metdrive_sumo.world.sumo import SumoWorld

CONNECT_TIMEOUT_S = 3.0  # a job process that cannot reach the router drives on without frames
JPEG_QUALITY = 90


class FramePublisher:
    """A `run_route` callback putting the recording's frames under ``key/<topic>`` while someone watches;
    at the end it sends ``{"frames": number sent}`` through `send`. Call `close` after the job's record
    is sent."""

    def __init__(self, send: Callable[[dict], None], agent: Agent, zenoh_json5: str, key: str, frames_hz: float,
                 rig: RigConfig | None = None) -> None:
        self.send, self.agent, self.key, self.period_s = send, agent, key, 1.0 / frames_hz
        self.rig_config = rig or RigConfig.preset("lite")
        self.config = zenoh.Config.from_json5(zenoh_json5)
        self.config.insert_json5("connect/timeout_ms", str(int(CONNECT_TIMEOUT_S * 1000)))
        self.session: zenoh.Session | None = None
        self.sent = 0

    def on_start(self, job: RouteJob, world: SumoWorld) -> None:
        self.sent, self._steps, self._next_s, self._awaiting_control = 0, 0, 0.0, False
        self._steps_per_frame, self._job, self._world, self._frames = job.steps_per_action, job, world, None
        try:
            self.session = zenoh.open(self.config)
        except zenoh.ZError:
            return  # the route is driven all the same, unwatchable
        self._publishers = {EGO: self._publisher(EGO)}
        self._token = self.session.liveliness().declare_token(self.key)
        self._capture(world.snapshot)

    def on_step(self, snapshot: Snapshot, control: Control, infractions: list[Infraction]) -> None:
        self._steps += 1
        if self._awaiting_control:  # the agent has just acted on the frame sent last
            self._awaiting_control = False
            self._frames.log_decision(self._frame_log_time, control, bool(getattr(self.agent, "perturbed", False)),
                                      getattr(self.agent, "last_waypoints", None))
        if self._steps % self._steps_per_frame == 0:
            self._capture(snapshot)

    def on_end(self, record: RouteRecord) -> None:
        if self.session is not None:
            self._token.undeclare()  # watchers learn the job is over
        self.send({"frames": self.sent})

    def close(self) -> None:
        """Close the session: on a cut link closing blocks for about 10 s and then fails, which must not
        cost the job's record."""
        if self.session is not None:
            try:
                self.session.close()
            except zenoh.ZError:
                pass
            self.session = None

    def _publisher(self, topic: str) -> zenoh.Publisher:
        return self.session.declare_publisher(f"{self.key}/{topic.lstrip('/')}",
                                              congestion_control=zenoh.CongestionControl.DROP,
                                              priority=zenoh.Priority.DATA_LOW)

    def _capture(self, snapshot: Snapshot) -> None:
        """Render and send the frame the agent is about to act on, if one is due and someone watches."""
        if self.session is None or (now_s := time.perf_counter()) < self._next_s:
            return
        self._next_s = now_s + self.period_s
        if not self._publishers[EGO].matching_status.matching:
            return
        if self._frames is None:
            self._start_frames()
        jpeg = self._encode_jpeg(self._rig.image(snapshot), JPEG_QUALITY)
        self._frame_log_time = self._frames.log_frame(snapshot, jpeg.tobytes(), self._rig.scan(snapshot, self._rng))
        self._awaiting_control = True
        self.sent += 1

    def _start_frames(self) -> None:
        """On the first watched frame: the rig, the other channels' publishers and the episode's frames."""
        from metdrive_sumo.data.channels import TOPICS, EpisodeFrames
        from metdrive_sumo.data.features import encode_camera_jpeg
        from metdrive_sumo.sensors import SensorRig

        self._publishers.update({topic: self._publisher(topic) for topic in TOPICS if topic != EGO})
        self._rig = SensorRig.shared(self.rig_config, self._world.net)
        self._rng = np.random.default_rng(self._job.seed)
        self._encode_jpeg = encode_camera_jpeg
        self._frames = EpisodeFrames(self._put)
        self._frames.start(self.rig_config, self._world.route, max(1, round(1.0 / self.period_s)))  # route: 1 Hz

    def _put(self, topic: str, payload: bytes, log_time: int) -> None:
        self._publishers[topic].put(payload, attachment=log_time.to_bytes(8, "little"))
