"""Closed-loop speed: simulated seconds per wall second of the expert loop, against bare SUMO stepping.

Runs one seeded 1 km route per town in dense traffic and splits the wall time into SUMO's own
stepping (the bare cost: the same traffic in the same run) and everything the loop adds (ego
dynamics, snapshot, expert, criteria).

    python bench/bench_loop.py [--towns town02 town05] [--seed 1]
"""

from __future__ import annotations

import argparse
import time

from metdrive_sumo.agents.expert import ExpertAgent
from metdrive_sumo.evaluation.runner import RouteJob, prepare, run_route
from metdrive_sumo.world.sumo import SumoWorld


class _KeepWorld:
    def on_start(self, job: RouteJob, world: SumoWorld) -> None:
        self.world = world

    def on_step(self, *args: object) -> None: ...

    def on_end(self, *args: object) -> None: ...


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--towns", nargs="+", default=["town02", "town05"])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--route-length", type=float, default=1000.0)
    args = parser.parse_args()
    print(f"{'town':8} {'vehicles':>8} {'sim s':>7} {'wall s':>7} {'sim/wall':>9} {'SUMO-only sim/wall':>19} "
          f"{'loop/SUMO':>10}")
    for town in args.towns:
        job = RouteJob(net=town, seed=args.seed, route_length_m=args.route_length, traffic="dense")
        context = prepare(job)
        keep = _KeepWorld()
        started_s = time.perf_counter()
        record = run_route(job, ExpertAgent(), [keep], context)
        wall_s = time.perf_counter() - started_s
        sumo_s = keep.world.sumo_step_wall_s
        sim_s = record.duration_game_s
        print(f"{town:8} {keep.world.traffic.population.vehicles:8d} {sim_s:7.1f} {wall_s:7.2f} {sim_s / wall_s:9.1f} "
              f"{sim_s / sumo_s:19.1f} {wall_s / sumo_s:10.2f}")


if __name__ == "__main__":
    main()
