"""The episode recorder: a loop callback rendering the sensor rig and logging the episode's channels.

It renders the rig on every policy step (the snapshots the agent acts on) and logs the channels of
:mod:`metdrive_sumo.data.channels` on one foxglove context, to which its sinks are attached: an MCAP
file (the topics of :mod:`metdrive_sumo.data.episode`, simulation time as log time, zstd chunks)
and/or a live WebSocket server (:class:`~metdrive_sumo.data.live.LiveServer`). Both receive exactly
the same messages, rendered once. The file is written under a hidden temporary name and renamed
when the episode ends, so the target path never holds a half-written file; used as a context
manager around ``run_route`` it also deletes the temporary file when the episode fails.
"""

from __future__ import annotations

import importlib.metadata
import json
import os
from pathlib import Path

import foxglove
import numpy as np
from foxglove.mcap import MCAPCompression, MCAPWriteOptions

from metdrive_sumo.agents.base import Agent
from metdrive_sumo.data import episode as fmt
from metdrive_sumo.data.channels import EpisodeChannels
from metdrive_sumo.data.features import encode_camera_jpeg
from metdrive_sumo.errors import UserError
from metdrive_sumo.data.live import LiveServer
from metdrive_sumo.evaluation.criteria import Infraction, RouteRecord
from metdrive_sumo.evaluation.runner import RouteJob
from metdrive_sumo.evaluation.suite import net_label
from metdrive_sumo.sensors import RigConfig, SensorRig
from metdrive_sumo.types import Control, Snapshot
from metdrive_sumo.world.sumo import SumoWorld


def part_path(path: Path) -> Path:
    """Where the recording of ``path`` is written until it is complete."""
    return path.with_name(f".{path.name}.part")


class Recorder:
    """Callback writing `path` (.mcap) and/or serving `live`: sensors, poses, scene and states at the policy rate.

    The agent is asked, right after it acted on a frame, for ``last_waypoints`` ((K, 2) ego-frame
    predictions, optional), ``perturbed`` (bool, optional) and ``checkpoint`` (str, optional).
    """

    def __init__(self, path: str | Path | None, agent: Agent, rig: RigConfig | None = None, jpeg_quality: int = 90,
                 live: LiveServer | None = None) -> None:
        if path is None and live is None:
            raise ValueError("a recorder needs a recording path or a live server")
        self.path = None if path is None else _checked_path(Path(path))
        self.agent, self.live = agent, live
        self.rig_config = rig or RigConfig.preset("lite")
        self.jpeg_quality = jpeg_quality
        self.frames = self.perturbed_frames = 0
        self._writer: foxglove.mcap.MCAPWriter | None = None
        self._part = None if self.path is None else part_path(self.path)

    def __enter__(self) -> Recorder:
        return self

    def __exit__(self, exc_type: object, *exc: object) -> None:
        if exc_type is not None:
            self.discard()

    def discard(self) -> None:
        """Close and delete an unfinished recording."""
        self._close()
        if self._part is not None:
            self._part.unlink(missing_ok=True)

    def on_start(self, job: RouteJob, world: SumoWorld) -> None:
        self._rig = SensorRig.shared(self.rig_config, world.net)  # the agent's own, if it has the same sensors
        self._rng = np.random.default_rng(job.seed)
        self._steps_per_frame = job.steps_per_action
        self._steps, self.frames, self.perturbed_frames, self._awaiting_control = 0, 0, 0, False
        if self.live:  # its channels live as long as the server
            context, self._channels = self.live.context, self.live.channels
        else:  # as long as the episode
            self._context = context = foxglove.Context()
            self._channels = EpisodeChannels(context)
        if self._part is not None:
            self._part.unlink(missing_ok=True)
            self._writer = foxglove.open_mcap(self._part, context=context, writer_options=MCAPWriteOptions(
                compression=MCAPCompression.Zstd, compression_threads=0))
            self._write_metadata(job, world)
        self._channels.start(self.rig_config, world.route, max(1, round(job.policy_hz)))
        self._capture(world.snapshot)

    def _write_metadata(self, job: RouteJob, world: SumoWorld) -> None:
        route = world.route
        info = fmt.EpisodeInfo(
            net=job.net, town=net_label(job.net), seed=job.seed, route_id=job.route_id, route_edges=tuple(route.edges),
            route_length_m=route.length_m, traffic=job.traffic, agent=getattr(self.agent, "name", ""),
            checkpoint=str(getattr(self.agent, "checkpoint", "")), version=importlib.metadata.version("metdrive-sumo"),
            policy_hz=job.policy_hz, step_length_s=job.step_length_s)
        self._writer.write_metadata("episode", info.to_metadata())
        self._writer.write_metadata("rig", fmt.rig_metadata(self.rig_config))
        self._writer.write_metadata("route", {
            "points_xy_m": _json(np.round(route.points_xy_m, 3)), "target_xy_m": _json(route.target_xy_m),
            "target_commands": _json(route.target_commands)})

    def on_step(self, snapshot: Snapshot, control: Control, infractions: list[Infraction]) -> None:
        self._steps += 1
        if self._awaiting_control:  # the agent has just acted on the last captured frame
            self._write_decision(control)
        if self._steps % self._steps_per_frame == 0:
            self._capture(snapshot)

    def on_end(self, record: RouteRecord) -> None:
        if self._writer is not None:
            s = record.scores
            self._writer.write_metadata("result", {
                "status": record.status, "score_composed": str(s.score_composed), "score_route": str(s.score_route),
                "score_penalty": str(s.score_penalty), "duration_game_s": str(record.duration_game_s),
                "infractions": _json({k: list(v) for k, v in record.infractions.items()})})
        self._close()
        if self._part is not None:
            os.replace(self._part, self.path)

    def _close(self) -> None:
        if self._writer is not None:
            self._writer.close()
            self._writer = None

    def _capture(self, snapshot: Snapshot) -> None:
        """Render and log one frame: the snapshot the agent is about to act on."""
        jpeg = encode_camera_jpeg(self._rig.image(snapshot), self.jpeg_quality)
        self._frame_log_time = self._channels.log_frame(snapshot, jpeg.tobytes(), self._rig.scan(snapshot, self._rng))
        self._awaiting_control = True
        self.frames += 1

    def _write_decision(self, control: Control) -> None:
        """The control the agent chose on the last captured frame, and what it tells about it."""
        self._awaiting_control = False
        perturbed = bool(getattr(self.agent, "perturbed", False))
        self.perturbed_frames += perturbed
        waypoints = getattr(self.agent, "last_waypoints", None)
        self._channels.log_decision(self._frame_log_time, control, perturbed, waypoints)


def _checked_path(path: Path) -> Path:
    if path.suffix != ".mcap":
        raise UserError(f"recording path must end in .mcap, got {path}")
    if path.is_dir():
        raise UserError(f"recording path {path} is a directory")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise UserError(f"cannot make the folder of recording {path}: {error.strerror}") from error
    return path


def _json(value: object) -> str:
    return json.dumps(value.tolist() if isinstance(value, np.ndarray) else value)
