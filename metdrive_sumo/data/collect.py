"""Expert episodes over many towns, seeds and routes, recorded in parallel worker processes: the dataset.

Each route runs in its own process (libsumo allows one simulation per process) and writes one
MCAP; a folder that holds some of a collection's episodes gets only the missing ones. With
perturbation on, a wrapper injects short seeded bursts of steering offset and noise into the
executed control (DART-style): the expert's recovery afterwards becomes training data,
while the frames in and right after a burst are flagged ``perturbed`` so the dataset never uses
them as labels. With a learner checkpoint (DAgger-style), the learned agent drives seeded stretches
and the expert takes over between them: the learner's frames are flagged ``perturbed`` and the
expert's recoveries from the states the learner leads into become the labels. Recordings keep the
raw control signals; averaging the noisy ones, as the paper did, happens when samples are built
(``EpisodeDataset(control_smoothing_rows=...)``, which uses ``features.smooth_controls``, causal so
the closed loop can do the same).
"""

from __future__ import annotations

import logging
import multiprocessing
from collections import Counter, deque
from dataclasses import asdict, dataclass
from multiprocessing.connection import Connection, wait
from pathlib import Path
from typing import Callable

import numpy as np
import sumolib

from metdrive_sumo.agents.base import Agent, AgentWrapper
from metdrive_sumo.data.holds import GreenHoldAgent, HoldConfig
from metdrive_sumo.errors import ConfigError
from metdrive_sumo.evaluation.pool import death_reason, reap, start_worker_process
from metdrive_sumo.evaluation.runner import RouteJob, run_route
from metdrive_sumo.evaluation.worker import record
from metdrive_sumo.evaluation.suite import net_label
from metdrive_sumo.sensors import RigConfig
from metdrive_sumo.studies.staging import LightStage, StageSpec
from metdrive_sumo.studies.traffic_lights import StudyJob, stage_payload
from metdrive_sumo.types import Control, Route, Snapshot


log = logging.getLogger(__name__)

TRAINING_TOWNS = ("town01", "town03", "town04", "town06", "town07", "town10")  # as the paper; town02/05 held out


@dataclass(frozen=True)
class PerturbationConfig:
    """Bursts of steering offset plus noise, started at random while the ego is moving."""

    bursts_per_min: float = 4.0
    duration_s: tuple[float, float] = (0.4, 1.0)
    steer_offset: tuple[float, float] = (0.1, 0.3)  # magnitude, in steer units (1 = full lock); sign random
    steer_noise_std: float = 0.05
    settle_s: float = 0.3  # frames this long after a burst are still flagged (the steering needs to unwind)
    min_speed_mps: float = 2.0

    def __post_init__(self) -> None:
        if self.bursts_per_min < 0 or self.steer_noise_std < 0 or self.settle_s < 0:
            raise ConfigError("perturbation rates, noise and settle time must be >= 0")
        if not 0 < self.duration_s[0] <= self.duration_s[1] or not 0 <= self.steer_offset[0] <= self.steer_offset[1]:
            raise ConfigError("perturbation duration_s and steer_offset must be ordered (low, high) ranges")


class PerturbedAgent(AgentWrapper):
    """Wraps an agent and adds seeded steering bursts to the controls it returns.

    ``perturbed`` tells whether the last returned control was perturbed or the burst is still settling.
    """

    def __init__(self, inner: Agent, seed: int, config: PerturbationConfig = PerturbationConfig(),
                 policy_hz: float = 10.0) -> None:
        super().__init__(inner)
        self.name = f"{inner.name}+perturbed"
        self.config = config
        self.seed = seed
        self.policy_hz = policy_hz
        self.perturbed = False

    def reset(self, net: sumolib.net.Net, route: Route) -> None:
        self.inner.reset(net, route)
        self._rng = np.random.default_rng(self.seed)
        self._burst_left = self._settle_left = 0  # policy steps
        self._offset = 0.0
        self.perturbed = False

    def act(self, snapshot: Snapshot) -> Control:
        control = self.inner.act(snapshot)
        cfg = self.config
        if self._burst_left == 0 and self._settle_left == 0 and snapshot.ego.speed_mps >= cfg.min_speed_mps \
                and self._rng.random() < cfg.bursts_per_min / 60.0 / self.policy_hz:
            self._burst_left = max(1, round(self._rng.uniform(*cfg.duration_s) * self.policy_hz))
            self._settle_left = round(cfg.settle_s * self.policy_hz)
            self._offset = self._rng.choice([-1.0, 1.0]) * self._rng.uniform(*cfg.steer_offset)
        self.perturbed = self._burst_left > 0 or self._settle_left > 0
        if self._burst_left > 0:
            self._burst_left -= 1
            steer = control.steer + self._offset + self._rng.normal(0.0, cfg.steer_noise_std)
            return Control(float(np.clip(steer, -1.0, 1.0)), control.throttle, control.brake)
        self._settle_left = max(0, self._settle_left - 1)
        return control


@dataclass(frozen=True)
class TakeoverConfig:
    """DAgger-style collection: the learner drives stretches of ``learner_s``, the expert ``expert_s``."""

    checkpoint: str  # the learned agent's weights
    learner_s: tuple[float, float] = (2.0, 6.0)
    expert_s: tuple[float, float] = (3.0, 5.0)

    def __post_init__(self) -> None:
        if not (0 < self.learner_s[0] <= self.learner_s[1] and 0 < self.expert_s[0] <= self.expert_s[1]):
            raise ConfigError("takeover learner_s and expert_s must be ordered positive (low, high) ranges")


class TakeoverAgent:
    """The expert and a learner take turns in seeded stretches; ``perturbed`` while the learner drives
    (or the expert's own control is perturbed).

    Both act on every snapshot so each keeps its own state current: the expert its PIDs, the learner
    its history (built from the controls actually applied). Frames whose label window holds a learner
    control are left out of the dataset, so every label is the expert's own driving.
    """

    def __init__(self, expert: Agent, learner: Agent, seed: int, config: TakeoverConfig, policy_hz: float = 10.0) -> None:
        self.expert, self.learner = expert, learner
        self.name = f"{expert.name}+{learner.name}"
        self.config, self.seed, self.policy_hz = config, seed, policy_hz
        self.learner_drives = False

    @property
    def checkpoint(self) -> str:
        """The learner's weights (the recording's metadata names them)."""
        return self.config.checkpoint

    @property
    def perturbed(self) -> bool:
        return self.learner_drives or bool(getattr(self.expert, "perturbed", False))

    @property
    def last_waypoints(self) -> np.ndarray | None:
        return getattr(self.learner, "last_waypoints", None)

    def reset(self, net: sumolib.net.Net, route: Route) -> None:
        self.expert.reset(net, route)
        self.learner.reset(net, route)
        self._rng = np.random.default_rng(self.seed)
        self.learner_drives = bool(self._rng.random() < 0.5)
        self._steps_left = self._stretch_steps()

    def _stretch_steps(self) -> int:
        low_s, high_s = self.config.learner_s if self.learner_drives else self.config.expert_s
        return max(1, round(self._rng.uniform(low_s, high_s) * self.policy_hz))

    def act(self, snapshot: Snapshot) -> Control:
        if self._steps_left == 0:
            self.learner_drives = not self.learner_drives
            self._steps_left = self._stretch_steps()
        self._steps_left -= 1
        expert_control = self.expert.act(snapshot)
        learner_control = self.learner.act(snapshot)
        return learner_control if self.learner_drives else expert_control


@dataclass(frozen=True)
class CollectedEpisode:
    path: Path
    frames: int
    perturbed_frames: int
    sim_s: float
    status: str


CollectJob = RouteJob | StudyJob  # a random route, or a staged light encounter of the traffic-light study


def route_and_stage(job: CollectJob) -> tuple[RouteJob, StageSpec | None]:
    """The route a collect job drives and the light stage it plays (None: the lights run their programs)."""
    return (job.route, job.stage) if isinstance(job, StudyJob) else (job, None)


def episode_path(out_dir: Path, job: CollectJob, takeover: TakeoverConfig | None = None,
                 holds: HoldConfig | None = None) -> Path:
    """``NET-III.mcap``, or ``FAMILY-TOWN-SEED.mcap`` for a staged encounter (its study route id); takeover
    episodes are ``dagger-sSEED-NET-III.mcap`` and ``dagger-FAMILY-TOWN-SEED.mcap``, beside expert ones;
    with holds at green lights the name begins with ``hold-``."""
    route, stage = route_and_stage(job)
    hold = "hold-" if holds else ""
    if stage is not None:  # the study's route id names the family, town and seed
        return out_dir / f"{hold}{'dagger-' if takeover else ''}{route.route_id}.mcap"
    prefix = f"dagger-s{route.seed - route.index}-" if takeover else ""
    return out_dir / f"{hold}{prefix}{net_label(route.net)}-{route.index:03d}.mcap"


def collect_episode(job: CollectJob, out_dir: Path, preset: str = "lite", perturbation: PerturbationConfig | None = None,
                    takeover: TakeoverConfig | None = None, holds: HoldConfig | None = None) -> CollectedEpisode:
    """Drive one job with the expert (perturbed, or taking turns with a learner, and holding at green lights,
    if configured) and record it (in this process); a staged encounter's light is staged as the
    traffic-light study stages it."""
    from metdrive_sumo.agents.expert import ExpertAgent
    from metdrive_sumo.data.recorder import Recorder

    route, stage = route_and_stage(job)
    agent: Agent = ExpertAgent()
    if perturbation is not None:
        agent = PerturbedAgent(agent, route.seed, perturbation, route.policy_hz)
    if takeover is not None:
        from metdrive_sumo.agents.metdrive import MetDriveAgent  # torch: only where a learner drives
        from metdrive_sumo.model.inference import use_driving_threads

        use_driving_threads()
        # without the LiDAR brake, as the shipped recipe's DAgger round drove: the expert takes over anyway
        learner = MetDriveAgent(takeover.checkpoint, seed=route.seed, lidar_brake=False)
        agent = TakeoverAgent(agent, learner, route.seed, takeover, route.policy_hz)
    if holds is not None:
        agent = GreenHoldAgent(agent, route.seed, holds, route.policy_hz)
    path = episode_path(out_dir, job, takeover, holds)
    with Recorder(path, agent, RigConfig.preset(preset)) as recorder:
        record = run_route(route, agent, [recorder] if stage is None else [LightStage(stage), recorder])
    return CollectedEpisode(path, recorder.frames, recorder.perturbed_frames, record.duration_game_s, record.status)


def is_recorded(job: CollectJob, out_dir: Path, takeover: TakeoverConfig | None = None,
                holds: HoldConfig | None = None) -> bool:
    """Whether job's episode file is in out_dir (a file there is complete: recordings appear by rename)."""
    return episode_path(out_dir, job, takeover, holds).exists()


def missing_jobs(jobs: list[CollectJob], out_dir: Path, takeover: TakeoverConfig | None = None,
                 holds: HoldConfig | None = None) -> list[CollectJob]:
    """The jobs whose episode is not recorded in out_dir yet."""
    return [job for job in jobs if not is_recorded(job, out_dir, takeover, holds)]


INFRA_RETRIES = 2  # an episode whose worker process dies is recorded again this many times


def collect(jobs: list[CollectJob], out_dir: Path, *, preset: str = "lite", perturbation: PerturbationConfig | None = None,
            workers: int = 2, on_episode: Callable[[CollectJob, CollectedEpisode], None] = lambda job, ep: None,
            takeover: TakeoverConfig | None = None, holds: HoldConfig | None = None,
            retries: int = INFRA_RETRIES) -> list[CollectedEpisode]:
    """Record every job whose episode is not in out_dir yet, each in a process of its own, `workers` at a
    time; the episodes recorded, in job order.

    A worker process that dies (segfault, out of memory, ``kill -9``) leaves no file (recordings appear
    by rename) and its episode is recorded again, up to `retries` times; after that it is reported with
    a ``Failed - Simulation crashed`` status and the others go on. Ctrl-C stops the workers within
    seconds; the finished episodes stay, and the same call later records only the missing ones."""
    from metdrive_sumo.data.recorder import part_path

    RigConfig.preset(preset)  # a bad preset fails here, before any process starts
    if workers < 1:
        raise ConfigError(f"collect needs at least one worker, got {workers}")
    out_dir.mkdir(parents=True, exist_ok=True)
    plain = (str(out_dir), preset, None if perturbation is None else asdict(perturbation),
             None if takeover is None else asdict(takeover), None if holds is None else asdict(holds))
    queue = deque(i for i, job in enumerate(jobs) if not is_recorded(job, out_dir, takeover, holds))
    results: dict[int, CollectedEpisode] = {}
    deaths: Counter[int] = Counter()
    context = multiprocessing.get_context("spawn")
    running: dict[int, tuple[int, multiprocessing.process.BaseProcess, Connection]] = {}  # sentinel -> task
    try:
        while queue or running:
            while queue and len(running) < workers:
                i = queue.popleft()
                route, stage = route_and_stage(jobs[i])
                payload = None if stage is None else stage_payload(jobs[i])
                process, conn = start_worker_process(context, record, (asdict(route), *plain, payload), f"collect {i}")
                running[process.sentinel] = (i, process, conn)
            ready = wait([*running, *(conn for _, _, conn in running.values())])
            for sentinel, (i, process, conn) in [(s, task) for s, task in running.items()
                                                  if s in ready or task[2] in ready]:
                episode = _received(conn)  # its episode, or nothing from a process that died
                del running[sentinel]
                reap(process, conn)
                if episode is None:
                    path, reason = episode_path(out_dir, jobs[i], takeover, holds), death_reason(process)
                    part_path(path).unlink(missing_ok=True)
                    deaths[i] += 1
                    if deaths[i] <= retries:
                        log.warning("%s: %s; recording it again", path.name, reason)
                        queue.appendleft(i)
                        continue
                    episode = CollectedEpisode(path, 0, 0, 0.0,
                                               f"Failed - Simulation crashed ({reason}, {deaths[i]} times)")
                results[i] = episode
                on_episode(jobs[i], episode)
    finally:
        for _, process, _ in running.values():
            process.terminate()
        for i, process, conn in running.values():
            reap(process, conn)
            part_path(episode_path(out_dir, jobs[i], takeover, holds)).unlink(missing_ok=True)
    return [results[i] for i in sorted(results)]


def _received(conn: Connection) -> CollectedEpisode | None:
    """A finished worker's episode; None if it died without sending one."""
    try:
        return conn.recv() if conn.poll() else None
    except (EOFError, OSError):
        return None
