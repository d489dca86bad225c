"""Many routes, in parallel worker processes (libsumo allows one simulation per process).

Each net gets its own leaderboard results file, updated atomically after every route, so an
interrupted evaluation keeps every finished route.
"""

from __future__ import annotations

import multiprocessing
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from pathlib import Path
from typing import Callable, Iterable

from metdrive_sumo.evaluation.results import append_record
from metdrive_sumo.evaluation.runner import RouteJob, run_route
from metdrive_sumo.evaluation.scoring import RouteRecord


def random_route_jobs(nets: Iterable[str], routes_per_net: int, route_length_m: float, traffic: str,
                      seed: int) -> list[RouteJob]:
    """`routes_per_net` seeded random routes on each net; route i of a net uses seed `seed + i`."""
    jobs = []
    for net in nets:
        for i in range(routes_per_net):
            jobs.append(RouteJob(net=net, seed=seed + i, route_id=f"{net}-{i}", index=i,
                                 route_length_m=route_length_m, traffic=traffic))
    return jobs


def _run_job(job: RouteJob, agent_name: str) -> RouteRecord:
    from metdrive_sumo.agents.registry import make_agent

    return run_route(job, make_agent(agent_name))


def run_jobs(jobs: list[RouteJob], agent_name: str, out_dir: Path, workers: int = 2,
             on_record: Callable[[RouteJob, RouteRecord], None] = lambda job, record: None) -> dict[str, Path]:
    """Run every job; return the results file of each net."""
    totals: dict[str, int] = {}
    for job in jobs:
        totals[job.net] = totals.get(job.net, 0) + 1
    paths = {net: out_dir / _net_label(net) / "simulation_results.json" for net in totals}
    for path in paths.values():
        path.unlink(missing_ok=True)  # a new run starts a new results file
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=workers, mp_context=context, max_tasks_per_child=1) as pool:
        pending: dict[Future[RouteRecord], RouteJob] = {pool.submit(_run_job, job, agent_name): job for job in jobs}
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for future in done:
                job = pending.pop(future)
                record = future.result()
                append_record(paths[job.net], record, totals[job.net])
                on_record(job, record)
    return paths


def _net_label(net: str) -> str:
    return Path(net).name.removesuffix(".xml").removesuffix(".net").removesuffix(".xodr")
