"""How often SUMO maps the ego onto a lane that is not its route's, while the expert drives a route:
per route the steps on such a lane (and how many of them on junction-internal lanes) and the DS.

    python results/foreign-nets/lane_mapping.py [--lane-hint] ROUTE ...

A ROUTE is ``town02-3`` (the random 1 km dense route of seed 1000 + 3) or a route id of
``scenarios/foreign.toml``. ``--lane-hint`` places the ego with ``moveToXY`` given the edge and lane
of the route point nearest its front (the probe of results/foreign-nets/README.md, not the world's
own placement). Run from the repository root.
"""

import argparse
import math
import tomllib

import libsumo

from metdrive_sumo.agents.expert import ExpertAgent
from metdrive_sumo.evaluation.runner import RouteJob, run_route
from metdrive_sumo.world import sumo


def push_with_lane_hint(world: sumo.SumoWorld) -> None:
    """SumoWorld._push_ego with the route's lane nearest the ego's front as the mapping hint."""
    s = world.ego.state
    front_x = s.x_m + math.cos(s.heading_rad) * s.length_m / 2
    front_y = s.y_m + math.sin(s.heading_rad) * s.length_m / 2
    low = max(0, world._route_index - 5)
    window = world.route.points_xy_m[low:world._route_index + 20]
    nearest = low + int(((window[:, 0] - front_x) ** 2 + (window[:, 1] - front_y) ** 2).argmin())
    edge, lane = world.route.lane_ids[nearest].rsplit("_", 1)
    libsumo.vehicle.moveToXY(sumo.EGO_ID, edge, int(lane), front_x, front_y, sumo.sumo_angle_deg(s.heading_rad),
                             keepRoute=2)


class OffRouteLanes:
    """Counts the steps SUMO has the ego on a lane that is not one of its route's."""

    def __init__(self, agent: ExpertAgent) -> None:
        self.agent, self.steps, self.off, self.internal = agent, 0, 0, 0

    def on_start(self, job: RouteJob, world: sumo.SumoWorld) -> None: ...

    def on_step(self, snapshot: object, control: object, infractions: object) -> None:
        lane = libsumo.vehicle.getLaneID(sumo.EGO_ID)
        self.steps += 1
        if lane and lane not in self.agent.route.lane_ids:
            self.off += 1
            self.internal += lane.startswith(":")

    def on_end(self, record: object) -> None: ...


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("routes", nargs="+")
    parser.add_argument("--lane-hint", action="store_true")
    args = parser.parse_args()
    if args.lane_hint:
        sumo.SumoWorld._push_ego = push_with_lane_hint
    suite = {r["id"]: r for r in tomllib.load(open("scenarios/foreign.toml", "rb"))["route"]}
    for route_id in args.routes:
        if route_id in suite:
            r = suite[route_id]
            job = RouteJob(net=r["net"], seed=r["seed"], route_id=route_id, edges=tuple(r["edges"]))
        else:
            net, index = route_id.rsplit("-", 1)
            job = RouteJob(net=net, seed=1000 + int(index), route_id=route_id)
        agent = ExpertAgent()
        counter = OffRouteLanes(agent)
        record = run_route(job, agent, [counter])
        print(f"{route_id}: {counter.off} of {counter.steps} steps on a lane off the route "
              f"({counter.internal} internal), DS {record.scores.score_composed:.1f}", flush=True)


if __name__ == "__main__":
    main()
