"""The cost of the light-encounter log that every evaluation job now carries, against the bare loop.

Drives the same seeded dense route with the expert, with and without ``EncounterLog``, alternating
``--rounds`` times in one process (so load drifts hit both alike), and prints the median wall time of
each and their ratio. The expert is the cheapest driver, so the ratio is the largest any agent sees.

    python bench/bench_encounters.py [--net town02] [--seed 1] [--route-length 1000] [--rounds 3]
"""

from __future__ import annotations

import argparse
import statistics
import time

from metdrive_sumo.agents.expert import ExpertAgent
from metdrive_sumo.evaluation.runner import prepare, run_route
from metdrive_sumo.studies.encounters import EncounterLog

from route_options import add_route_options, route_job


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--net", default="town02")
    add_route_options(parser)
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    job = route_job(args, args.net)
    context = prepare(job)
    walls: dict[str, list[float]] = {"bare": [], "encounter log": []}
    encounters = 0
    for _ in range(args.rounds):
        for name in walls:
            log = EncounterLog()
            started = time.perf_counter()
            record = run_route(job, ExpertAgent(), [log] if name != "bare" else [], context)
            walls[name].append(time.perf_counter() - started)
            encounters = max(encounters, len(log.encounters))
    bare, logged = (statistics.median(walls[name]) for name in walls)
    print(f"{args.net} seed {args.seed}: {record.duration_game_s:.0f} s simulated, {encounters} light encounters")
    print(f"bare loop {bare:.2f} s, with the encounter log {logged:.2f} s: ratio {logged / bare:.3f}")


if __name__ == "__main__":
    main()
