"""Where an agent's collisions happen: lane offset and the other actor's heading, per collision.

For each seeded route (the jobs `eval --nets NET --seed S` runs), every collision is printed with
the ego's speed and its signed offset from the route's centre line (+ left, metres), and the other
actor's heading relative to the ego's and its speed. Per route it also prints the lateral sway: the
share of moving frames (over 1 m/s) more than 1 m off the centre line, the mean signed and absolute
offset, and for a learned agent the mean absolute offset of its predicted wp1 (the same measure,
taken where that waypoint lies in the world) and its re-centring slope: the least-squares slope of
wp1's offset on the ego's at the same step (1: the plan runs parallel to the centre line wherever
the ego is; 0: it leads straight back to it). The two means alone cannot tell these apart: a car
that tracks its plan has wp1's offset a second later, so over a route the means agree either way.
The tally at the end counts
vehicle collisions with the ego more than 0.75 m left of its lane centre, those with actors heading
the other way (over 120°), and collisions with static obstacles more than 0.75 m right of it.

    python bench/collision_anatomy.py --net town02 --routes 1 3 5 6 --seed 1000 [--agent metdrive]
        [--checkpoint PT] [--aim-index I] [--workers 2]
"""

from __future__ import annotations

import argparse
import math
import multiprocessing
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass

import numpy as np

from metdrive_sumo.agents.base import Agent
from metdrive_sumo.agents.registry import AgentSpec, make_agent
from metdrive_sumo.cli import add_agent_options, agent_spec
from metdrive_sumo.evaluation.criteria import Infraction, RouteRecord
from metdrive_sumo.evaluation.runner import RouteJob, run_route
from metdrive_sumo.evaluation.suite import random_route_jobs
from metdrive_sumo.types import Control, Route, Snapshot
from metdrive_sumo.world.route import nearest_index
from metdrive_sumo.world.sumo import SumoWorld

OFF_LANE_M = 0.75  # a collision this far off the lane centre counts as a lateral one
SWAY_M = 1.0
ONCOMING_DEG = 120.0


@dataclass(frozen=True)
class Collision:
    time_s: float
    key: str
    other_id: str
    ego_speed_mps: float
    offset_m: float  # the ego's signed offset from the route's centre line, + left
    relative_heading_deg: float | None  # the other actor's heading minus the ego's; None for static obstacles
    other_speed_mps: float | None


class Anatomy:
    """A loop callback that keeps each collision's circumstances and the moving frames' offsets
    (the ego's, and its predicted wp1's if the agent is a learned one)."""

    def __init__(self, agent: Agent) -> None:
        self.agent = agent
        self.collisions: list[Collision] = []
        self.moving_offsets_m: list[float] = []
        self.moving_wp1_offsets_m: list[float] = []

    def on_start(self, job: RouteJob, world: SumoWorld) -> None:
        self.route: Route = world.route

    def on_step(self, snapshot: Snapshot, control: Control, infractions: list[Infraction]) -> None:
        offset_m = self.route.offset_m(snapshot.route_index, snapshot.ego.x_m, snapshot.ego.y_m)
        if snapshot.ego.speed_mps > 1.0:
            self.moving_offsets_m.append(offset_m)
            waypoints = getattr(self.agent, "last_waypoints", None)
            if waypoints is not None:
                self.moving_wp1_offsets_m.append(self._wp1_offset_m(snapshot, waypoints[1]))
        for infraction in infractions:
            if infraction.key.startswith("collisions"):
                self.collisions.append(self._collision(snapshot, infraction, offset_m))

    def on_end(self, record: RouteRecord) -> None:
        pass

    def _wp1_offset_m(self, snapshot: Snapshot, wp1_ego_m: np.ndarray) -> float:
        """Signed offset from the centre line of wp1 (ego frame: x forward, y left) placed in the world."""
        ego = snapshot.ego
        cos, sin = math.cos(ego.heading_rad), math.sin(ego.heading_rad)
        xy_m = np.array([ego.x_m + cos * wp1_ego_m[0] - sin * wp1_ego_m[1],
                         ego.y_m + sin * wp1_ego_m[0] + cos * wp1_ego_m[1]])
        return self.route.offset_m(nearest_index(self.route, xy_m, snapshot.route_index), *xy_m)

    @staticmethod
    def _collision(snapshot: Snapshot, infraction: Infraction, offset_m: float) -> Collision:
        actors = snapshot.actors
        heading_deg = speed_mps = None
        if infraction.other_id in actors.ids:
            k = actors.ids.index(infraction.other_id)
            relative = math.degrees(actors.heading_rad[k] - snapshot.ego.heading_rad)
            heading_deg, speed_mps = (relative + 180.0) % 360.0 - 180.0, float(actors.speed_mps[k])
        return Collision(snapshot.time_s, infraction.key, infraction.other_id, snapshot.ego.speed_mps, offset_m,
                         heading_deg, speed_mps)


def anatomy_of(job: RouteJob, spec: AgentSpec) -> tuple[str, Anatomy]:
    """(route id, what the callback kept) of one route, run in this process."""
    agent = make_agent(spec)
    anatomy = Anatomy(agent)
    run_route(job, agent, [anatomy])
    anatomy.agent = None  # the callback goes back to the parent process; the agent need not
    return job.route_id, anatomy


def sway_line(anatomy: Anatomy) -> str:
    """The moving frames' lateral sway of one route, one line."""
    offsets = np.array(anatomy.moving_offsets_m)
    if not len(offsets):
        return "never moving"
    line = (f"{np.mean(np.abs(offsets) > SWAY_M):.0%} of moving frames > {SWAY_M:.0f} m off centre, "
            f"mean offset {offsets.mean():+.2f} m, mean |offset| {np.abs(offsets).mean():.2f} m")
    if anatomy.moving_wp1_offsets_m:
        wp1 = np.array(anatomy.moving_wp1_offsets_m)
        slope = np.polyfit(offsets, wp1, 1)[0] if len(wp1) == len(offsets) > 1 else math.nan
        line += f", wp1's mean |offset| {np.abs(wp1).mean():.2f} m, re-centring slope {slope:.2f}"
    return line


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--net", required=True)
    parser.add_argument("--routes", type=int, nargs="+", required=True, help="route indices i (seed S+i)")
    parser.add_argument("--seed", type=int, default=1000)
    add_agent_options(parser)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    spec = agent_spec(args)
    jobs = [job for job in random_route_jobs([args.net], max(args.routes) + 1, 1000.0, "dense", args.seed)
            if job.index in args.routes]  # exactly the jobs `eval` runs
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(args.workers, mp_context=context, max_tasks_per_child=1) as pool:
        results = list(pool.map(anatomy_of, jobs, [spec] * len(jobs)))
    everything = [c for _, anatomy in results for c in anatomy.collisions]
    for route_id, anatomy in results:
        print(f"{route_id}: {len(anatomy.collisions)} collisions, {sway_line(anatomy)}")
        for c in anatomy.collisions:
            other = ("static" if c.relative_heading_deg is None
                     else f"heading {c.relative_heading_deg:+4.0f} deg at {c.other_speed_mps:4.1f} m/s")
            print(f"  t={c.time_s:6.1f} s  {c.key:22s} {c.other_id:14s} ego {c.ego_speed_mps:4.1f} m/s "
                  f"offset {c.offset_m:+5.2f} m  other: {other}")
    vehicles = [c for c in everything if c.key == "collisions_vehicle"]
    layout = [c for c in everything if c.key == "collisions_layout"]
    print(f"vehicle collisions: {len(vehicles)}; ego > {OFF_LANE_M} m left of centre: "
          f"{sum(c.offset_m > OFF_LANE_M for c in vehicles)}; other heading the other way: "
          f"{sum(c.relative_heading_deg is not None and abs(c.relative_heading_deg) > ONCOMING_DEG for c in vehicles)}")
    print(f"static-obstacle collisions: {len(layout)}; ego > {OFF_LANE_M} m right of centre: "
          f"{sum(c.offset_m < -OFF_LANE_M for c in layout)}")
    print(f"pedestrian collisions: {sum(c.key == 'collisions_pedestrian' for c in everything)}")


if __name__ == "__main__":
    main()
