"""Watching a remote job in Foxglove: a job's frames sent over zenoh on request, and `watch --foxglove`.

A worker's job process runs a :class:`FramePublisher` (a `run_route` callback). It holds the
liveliness token ``metdrive/<run>/frames/<worker>/<job>`` and a publisher per channel of the
recording (keys and payloads in `distributed.keys`); at most ``frames_hz`` times a second, and only
while a subscriber matches its publishers (zenoh's matching status), it renders the sensor rig and
puts the frame's messages as :class:`~metdrive_sumo.data.channels.EpisodeFrames` encodes them for
the MCAP file. Nobody watching costs a clock read per policy step. Congestion control DROP: a slow
watcher loses frames, it never slows the simulation.

:func:`bridge` subscribes to one job's frames and logs them, unchanged, on a local
:class:`~metdrive_sumo.data.live.LiveServer` (the recording's channels and schemas), latest frames
first when it falls behind; when the job ends it follows the next job of the same worker.
:func:`watch` is the `watch` command: this bridge with ``--foxglove``, else the table of the runs.
"""

from __future__ import annotations

import argparse
import time
from typing import Callable

import numpy as np
import zenoh
from rich.console import Console

from metdrive_sumo.agents.base import Agent
from metdrive_sumo.data.channels import TOPICS, EpisodeFrames
from metdrive_sumo.data.episode import EGO
from metdrive_sumo.data.features import encode_camera_jpeg
from metdrive_sumo.data.live import LiveServer
from metdrive_sumo.distributed import keys
from metdrive_sumo.distributed.live import show_tables
from metdrive_sumo.errors import UserError
from metdrive_sumo.evaluation.criteria import Infraction, RouteRecord
from metdrive_sumo.evaluation.runner import RouteJob
from metdrive_sumo.sensors import RigConfig, SensorRig
from metdrive_sumo.types import Control, Snapshot
from metdrive_sumo.world.sumo import SumoWorld

CONNECT_TIMEOUT_S = 3.0  # a job process that cannot reach the router drives on without frames
JPEG_QUALITY = 90
POLL_S = 0.005


def _say(console: Console, line: str) -> None:
    console.print(line, highlight=False)
    console.file.flush()


def _log_time(sample: zenoh.Sample) -> int:
    return int.from_bytes(bytes(sample.attachment), "little") if sample.attachment is not None else 0


class FramePublisher:
    """A `run_route` callback putting the recording's frames under ``key/<topic>`` while someone watches;
    at the end it sends ``{"frames": number sent}`` through `send`."""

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
        self._steps_per_frame = job.steps_per_action
        try:
            self.session = zenoh.open(self.config)
        except zenoh.ZError:
            return  # the route is driven all the same, unwatchable
        self._publishers = {topic: self.session.declare_publisher(
            f"{self.key}/{topic.lstrip('/')}", congestion_control=zenoh.CongestionControl.DROP,
            priority=zenoh.Priority.DATA_LOW) for topic in TOPICS}
        self._token = self.session.liveliness().declare_token(self.key)
        self._rig = SensorRig.shared(self.rig_config, world.net)
        self._rng = np.random.default_rng(job.seed)
        self._frames = EpisodeFrames(self._put)
        self._frames.start(self.rig_config, world.route, max(1, round(1.0 / self.period_s)))  # route line: 1 Hz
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
        """Close the session; call it after the record is sent: on a cut link closing blocks for about
        10 s and then fails, and neither may cost the record."""
        if self.session is not None:
            try:
                self.session.close()
            except zenoh.ZError:
                pass
            self.session = None

    def _capture(self, snapshot: Snapshot) -> None:
        """Render and send the frame the agent is about to act on, if one is due and someone watches."""
        if self.session is None or (now_s := time.perf_counter()) < self._next_s:
            return
        self._next_s = now_s + self.period_s
        if not self._publishers[EGO].matching_status.matching:
            return
        jpeg = encode_camera_jpeg(self._rig.image(snapshot), JPEG_QUALITY)
        self._frame_log_time = self._frames.log_frame(snapshot, jpeg.tobytes(), self._rig.scan(snapshot, self._rng))
        self._awaiting_control = True
        self.sent += 1

    def _put(self, topic: str, payload: bytes, log_time: int) -> None:
        self._publishers[topic].put(payload, attachment=log_time.to_bytes(8, "little"))


def running_jobs(session: zenoh.Session) -> set[tuple[str, str, str]]:
    """(run, worker, job) of every job whose frames can be watched now."""
    return {keys.frames_of(reply.ok.key_expr) for reply in
            session.liveliness().get(keys.key("*", "frames", "**"), timeout=keys.QUERY_TIMEOUT_S) if reply.ok}


def connected_workers(session: zenoh.Session) -> set[str]:
    return {str(reply.ok.key_expr).rsplit("/", 1)[-1] for reply in
            session.liveliness().get(keys.key("*", "worker", "*"), timeout=keys.QUERY_TIMEOUT_S) if reply.ok}


def bridge(session: zenoh.Session, console: Console, *, job: str | None = None, worker: str | None = None,
           port: int = 8765) -> None:
    """Serve a running job's frames on a Foxglove server on loopback ``port``: the job `job`, else the
    jobs of `worker` one after another, else those of the worker of the first job to run. With `job`,
    return when it ends; otherwise run until interrupted. Unknown jobs or workers raise UserError."""
    changes = session.liveliness().declare_subscriber(keys.key("*", "frames", "**"))
    running = running_jobs(session)
    if job is not None:
        wanted = keys.key("x", job).split("/", 2)[2]  # as the job id appears in keys
        found = sorted(entry for entry in running if entry[2] == wanted)
        if not found:
            listing = ", ".join(sorted(entry[2] for entry in running)) or "none"
            raise UserError(f"job {job} is not running on any worker (running now: {listing})")
        worker = found[0][1]
    elif worker is not None and worker not in (workers := connected_workers(session)):
        raise UserError(f"no worker {worker} is connected (connected: {', '.join(sorted(workers)) or 'none'})")
    with LiveServer(port) as server:
        _say(console, f"foxglove: open {server.app_url} in the Foxglove app, or connect it to {server.url}")
        _follow(session, console, server, changes, running, job, worker)


def _follow(session: zenoh.Session, console: Console, server: LiveServer, changes: zenoh.Handler,
            running: set[tuple[str, str, str]], job: str | None, worker: str | None) -> None:
    """Forward frames of the chosen job (or of the worker's jobs in turn) until the job ends (with `job`)."""
    order = sorted(running)  # the jobs in the order they started, as far as this watcher knows
    current, frames, waiting = None, None, False
    while True:
        idle = True
        while (change := changes.try_recv()) is not None:
            entry = keys.frames_of(change.key_expr)
            if change.kind == zenoh.SampleKind.PUT and entry not in order:
                order.append(entry)
            elif change.kind == zenoh.SampleKind.DELETE and entry in order:
                order.remove(entry)
                if entry == current:
                    _say(console, f"job {entry[2]} finished")
                    frames.undeclare()
                    current, frames = None, None
                    if job is not None:
                        return
        if current is None:
            candidates = [entry for entry in order if worker is None or entry[1] == worker]
            if candidates:
                current = candidates[0]
                worker = current[1]
                frames = session.declare_subscriber(keys.key(current[0], "frames", current[1], current[2], "*"),
                                                    zenoh.handlers.RingChannel(64))
                server.new_episode()
                _say(console, f"watching job {current[2]} on worker {current[1]} (run {current[0]})")
                waiting = False
            elif not waiting:
                _say(console, f"waiting for the next job of worker {worker}" if worker else "waiting for a job")
                waiting = True
        while frames is not None and (sample := frames.try_recv()) is not None:
            idle = False
            topic = "/" + str(sample.key_expr).rsplit("/", 1)[-1]
            if topic in TOPICS:
                server.channels.log_encoded(topic, bytes(sample.payload), _log_time(sample))
        if idle:
            time.sleep(POLL_S)


def watch(args: argparse.Namespace, console: Console) -> None:
    """`watch`: connect to the coordinator at ``args.connect``, then bridge to Foxglove or show the tables;
    Ctrl-C ends it cleanly."""
    if (args.job or args.worker) and not args.foxglove:
        raise UserError("--job and --worker choose what --foxglove serves: add --foxglove")
    if args.once and args.foxglove:
        raise UserError("--once prints the table; --foxglove serves frames until interrupted: choose one")
    config = keys.zenoh_config(connect=args.connect, config_file=args.zenoh_config, connect_timeout_s=10.0)
    try:
        session = zenoh.open(config)
    except zenoh.ZError as error:
        raise UserError(f"no coordinator reachable at {args.connect} ({error})") from None
    with session:
        try:
            if args.foxglove:
                bridge(session, console, job=args.job, worker=args.worker, port=args.foxglove_port)
            else:
                show_tables(session, console, args.once)
        except KeyboardInterrupt:
            _say(console, "stopped")
