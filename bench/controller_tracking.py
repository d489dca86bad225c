"""How closely TransFuser's controller follows perfect waypoints on this car: a learned agent's ceiling.

The expert keeps its pedals (so it still yields and stops), but its steering comes from the
controller's turn PID (`control.pid`) aiming along perfect waypoints: the route's centre line at
the current speed, 0.5 s apart, as a network that predicted the centre line exactly would give.
Prints the lateral offset from the centre line while moving, per town.

`--command-deg` emulates a car whose steer command of 1 asks for that wheel angle (the PID's output
is scaled by it over the ego's 35° lock, `EgoParams.max_steer_rad`, where the wheels stop either way):
70 is CARLA's lincoln.mkz2017, the car TransFuser's gains were tuned on.

    python bench/controller_tracking.py [--towns town02 town05] [--routes 10] [--seed 1000] [--command-deg 35]
"""

from __future__ import annotations

import argparse
import math

import numpy as np
import sumolib

from metdrive_sumo.agents.expert import ExpertAgent
from metdrive_sumo.control.pid import ControllerState, waypoints_to_control
from metdrive_sumo.data.features import to_ego_frame
from metdrive_sumo.evaluation.runner import run_route
from metdrive_sumo.evaluation.suite import random_route_jobs
from metdrive_sumo.types import Control, Route, Snapshot
from metdrive_sumo.world.ego import EgoParams


class PerfectWaypointDriver(ExpertAgent):
    """The expert's pedals; steering by the turn PID on the route's centre line."""

    def __init__(self, command_scale: float) -> None:
        super().__init__()
        self.command_scale = command_scale

    def reset(self, net: sumolib.net.Net, route: Route) -> None:
        super().reset(net, route)
        self.controller = ControllerState()
        self.offsets_m: list[float] = []

    def act(self, snapshot: Snapshot) -> Control:
        ego, points = snapshot.ego, self.route.points_xy_m
        step_m = max(ego.speed_mps, 1.0) * self.controller.config.waypoint_dt_s
        ahead = [min(snapshot.route_index + round(k * step_m), len(points) - 1) for k in range(1, 5)]
        waypoints = to_ego_frame(points[ahead], ego.x_m, ego.y_m, ego.heading_rad)
        steer = waypoints_to_control(waypoints, ego.speed_mps, self.controller).control.steer
        if ego.speed_mps > 0.5:
            self.offsets_m.append(abs(self.route.offset_m(snapshot.route_index, ego.x_m, ego.y_m)))
        pedals = super().act(snapshot)
        return Control(float(np.clip(steer * self.command_scale, -1.0, 1.0)), pedals.throttle, pedals.brake)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--towns", nargs="+", default=["town02", "town05"])
    parser.add_argument("--routes", type=int, default=10)
    parser.add_argument("--seed", type=int, default=1000)
    lock_deg = math.degrees(EgoParams().max_steer_rad)
    parser.add_argument("--command-deg", type=float, default=lock_deg)
    args = parser.parse_args()
    scale = args.command_deg / lock_deg
    print(f"steer command 1 = {args.command_deg:.0f} deg, wheels stop at {lock_deg:.0f} deg")
    print(f"{'town':8} {'routes':>6} {'DS':>6} {'collisions':>10} {'offset mean m':>13} {'p95 m':>6} {'max m':>6} "
          f"{'share > 0.5 m':>13}")
    for town in args.towns:
        scores, collisions, offsets = [], 0, []
        for job in random_route_jobs([town], args.routes, 1000.0, "dense", args.seed):
            driver = PerfectWaypointDriver(scale)
            record = run_route(job, driver)
            scores.append(record.scores.score_composed)
            collisions += sum(len(texts) for key, texts in record.infractions.items() if key.startswith("collisions"))
            offsets.extend(driver.offsets_m)
        o = np.array(offsets)
        print(f"{town:8} {len(scores):>6} {np.mean(scores):>6.1f} {collisions:>10} {o.mean():>13.2f} "
              f"{np.percentile(o, 95):>6.2f} {o.max():>6.2f} {np.mean(o > 0.5):>13.1%}", flush=True)


if __name__ == "__main__":
    main()
