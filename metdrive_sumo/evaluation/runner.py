"""The episode loop: one route driven by one agent in one SUMO world, scored as the leaderboard.

A `RouteJob` is plain data, so a route can run in any process on any machine (libsumo allows one
simulation per process). Recording, live publishing and progress display hang on the loop as
callbacks.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Protocol

import libsumo
import numpy as np
import sumolib

from metdrive_sumo.agents.base import Agent
from metdrive_sumo.errors import UserError
from metdrive_sumo.evaluation.criteria import Infraction, RouteCriteria, RouteRecord
from metdrive_sumo.types import Control, Route, Snapshot
from metdrive_sumo.world.route import RouteError, random_route, route_lane_ids, route_through
from metdrive_sumo.world.sumo import SumoWorld, WorldConfig, read_net
from metdrive_sumo.world.towns import resolve_net
from metdrive_sumo.world.traffic import population_for

MAX_SEED = 2**31 - 1
"""The largest seed SUMO's ``--seed`` takes (a C int; numpy also refuses negative seeds)."""


@dataclass(frozen=True)
class RouteJob:
    """Everything needed to run one route anywhere: plain, picklable, serialisable data."""

    net: str  # town name or path to a .net.xml / .xodr
    seed: int = 0  # the random route's seed, and the traffic's unless traffic_seed is set
    route_id: str = "0"
    index: int = 0
    edges: tuple[str, ...] = ()  # an explicit route; empty = random route of route_length_m
    route_length_m: float = 1000.0
    traffic: str = "dense"
    step_length_s: float = 0.05
    policy_hz: float = 10.0
    traffic_seed: int | None = None  # SUMO's and the background traffic's seed (None: seed)

    def __post_init__(self) -> None:
        for name, value in (("seed", self.seed), ("traffic seed", self.traffic_seed)):
            if value is not None and not 0 <= value <= MAX_SEED:
                raise UserError(f"route {self.route_id}: {name} {value} is outside what SUMO takes (0 to {MAX_SEED})")

    @property
    def world_seed(self) -> int:
        """The seed of the simulation: SUMO's and the background traffic's."""
        return self.seed if self.traffic_seed is None else self.traffic_seed

    @property
    def steps_per_action(self) -> int:
        """SUMO steps per policy step: the agent acts (and the recorder captures) every this many."""
        return max(1, round(1.0 / (self.policy_hz * self.step_length_s)))


class Callback(Protocol):
    """Hooks on the loop; every method is optional to act on."""

    def on_start(self, job: RouteJob, world: SumoWorld) -> None: ...

    def on_step(self, snapshot: Snapshot, control: Control, infractions: list[Infraction]) -> None: ...

    def on_end(self, record: RouteRecord) -> None: ...


@dataclass
class EpisodeContext:
    """What a loaded job resolves to before the simulation starts."""

    net_path: Path
    net: sumolib.net.Net
    route: Route


def prepare(job: RouteJob, net: sumolib.net.Net | None = None) -> EpisodeContext:
    """Resolve the net and plan the route (raises NetError / RouteError on bad input); ``net`` is the
    job's net when the caller has already read it."""
    net_path = resolve_net(job.net)
    net = read_net(net_path) if net is None else net
    if job.edges:
        route = route_through(net, list(job.edges))
    else:
        route = random_route(net, job.route_length_m, np.random.default_rng(job.seed))
    if route.length_m < 1.0:
        raise RouteError(f"route of job {job.route_id} is empty")
    return EpisodeContext(net_path, net, route)


def job_world(job: RouteJob, context: EpisodeContext) -> SumoWorld:
    """The job's world (not started yet: enter it): its town, route, traffic density and seed."""
    return SumoWorld(context.net_path, context.net, context.route, population_for(context.net, job.traffic),
                     job.world_seed, WorldConfig(step_length_s=job.step_length_s))


def route_criteria(job: RouteJob, context: EpisodeContext, world: SumoWorld) -> RouteCriteria:
    """The leaderboard criteria of the job's route in its started world."""
    return RouteCriteria(context.route, route_lane_ids(context.net, context.route), world.static_obstacles,
                         job.step_length_s)


def run_route(job: RouteJob, agent: Agent, callbacks: list[Callback] = (),
              context: EpisodeContext | None = None, clock: Callable[[], float] = time.perf_counter) -> RouteRecord:
    """Drive one route to its end and return its leaderboard record."""
    context = context or prepare(job)
    world = job_world(job, context)
    started_s = clock()
    with world:
        criteria = route_criteria(job, context, world)
        agent.reset(context.net, context.route)
        for callback in callbacks:
            callback.on_start(job, world)
        snapshot, control, step, failure = world.snapshot, Control(brake=1.0), 0, ""
        try:
            while not criteria.finished:
                if step % job.steps_per_action == 0:
                    control = agent.act(snapshot)
                snapshot = world.step(control)
                infractions = criteria.update(snapshot)
                for callback in callbacks:
                    callback.on_step(snapshot, control, infractions)
                step += 1
        except libsumo.TraCIException as error:
            failure = f"Simulation crashed ({error})"
    record = criteria.record(job.route_id, job.index, clock() - started_s, failure)
    for callback in callbacks:
        callback.on_end(record)
    return record
