"""Watching an episode live: a Foxglove WebSocket server carrying exactly the recording's channels.

:class:`LiveServer` owns a foxglove context with the episode's channels
(:mod:`metdrive_sumo.data.channels`, opened before any viewer connects) and serves it on loopback
(subprotocol ``foxglove.sdk.v1``); the :class:`~metdrive_sumo.data.recorder.Recorder` logs every
frame on them, and its MCAP file, if it writes one, hangs on the same context. Logging never
waits for a viewer: foxglove-sdk queues up to ``backlog_messages`` messages per viewer and drops
the oldest when one falls behind, so a slow or absent viewer never slows the simulation
(``python bench/bench_live.py`` measures it). :class:`RealtimePacer` is the loop
callback that paces the simulation to the wall clock so that a person can follow it.
"""

from __future__ import annotations

import time
from typing import TYPE_CHECKING

import foxglove

from metdrive_sumo.data.channels import EpisodeChannels
from metdrive_sumo.errors import UserError

if TYPE_CHECKING:
    from metdrive_sumo.evaluation.criteria import Infraction, RouteRecord
    from metdrive_sumo.evaluation.runner import RouteJob
    from metdrive_sumo.types import Control, Snapshot
    from metdrive_sumo.world.sumo import SumoWorld

DEFAULT_PORT = 8765
BACKLOG_MESSAGES = 1024  # per viewer, about 10 s of frames; the oldest frame is dropped past it (foxglove's default)


class LiveError(UserError):
    """A live server that cannot be started (the port is taken, the host unknown)."""


class LiveServer:
    """A Foxglove WebSocket server on ``host:port`` (0 = any free port) serving its ``context``'s channels."""

    def __init__(self, port: int = DEFAULT_PORT, host: str = "127.0.0.1",
                 backlog_messages: int = BACKLOG_MESSAGES) -> None:
        self.context = foxglove.Context()
        self.channels = EpisodeChannels(self.context)  # before any viewer: one advertisement, all subscribable
        try:
            self._server = foxglove.start_server(name="metdrive-sumo", host=host, port=port, context=self.context,
                                                 message_backlog_size=backlog_messages)
        except RuntimeError as error:
            raise LiveError(f"cannot serve live on {host}:{port}: {error}") from None
        self.host, self.port = host, self._server.port

    def __enter__(self) -> LiveServer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

    @property
    def url(self) -> str:
        """The WebSocket URL a Foxglove client connects to."""
        return f"ws://{self.host}:{self.port}"

    @property
    def app_url(self) -> str:
        """The link that opens this server in the Foxglove desktop app."""
        return f"foxglove://open?ds=foxglove-websocket&ds.url={self.url}"

    def new_episode(self) -> None:
        """Tell connected viewers to drop what they hold: another episode starts, its time from zero again."""
        self._server.clear_session()

    def stop(self) -> None:
        self._server.stop()


class RealtimePacer:
    """Loop callback holding each step back until the wall clock has caught up with simulated time."""

    def on_start(self, job: RouteJob, world: SumoWorld) -> None:
        self._wall_start_s, self._sim_start_s = time.monotonic(), world.snapshot.time_s

    def on_step(self, snapshot: Snapshot, control: Control, infractions: list[Infraction]) -> None:
        ahead_s = (snapshot.time_s - self._sim_start_s) - (time.monotonic() - self._wall_start_s)
        if ahead_s > 0:
            time.sleep(ahead_s)

    def on_end(self, record: RouteRecord) -> None: ...
