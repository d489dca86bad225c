"""Many routes, in parallel worker processes (libsumo allows one simulation per process).

Each net gets its own leaderboard results file, updated atomically after every route, so an
interrupted evaluation keeps every finished route.
"""

from __future__ import annotations

import multiprocessing
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from pathlib import Path
from typing import Callable, Iterable

from metdrive_sumo.agents.registry import AgentSpec, make_agent
from metdrive_sumo.evaluation.results import append_record, read_results, write_text_atomic
from metdrive_sumo.evaluation.scoring import global_record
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


def _run_job(job: RouteJob, agent: AgentSpec) -> RouteRecord:
    if agent.name != "expert":  # torch only where a learned agent drives
        from metdrive_sumo.model.inference import use_driving_threads

        use_driving_threads()
    return run_route(job, make_agent(agent))


def run_jobs(jobs: list[RouteJob], agent: AgentSpec, out_dir: Path, workers: int = 2,
             on_record: Callable[[RouteJob, RouteRecord], None] = lambda job, record: None,
             group: Callable[[RouteJob], str] = lambda job: net_label(job.net)) -> dict[str, Path]:
    """Run every job with a fresh ``agent`` each; one results file per group (default: per net),
    returned by group name."""
    totals: dict[str, int] = {}
    for job in jobs:
        totals[group(job)] = totals.get(group(job), 0) + 1
    paths = {name: out_dir / name / "simulation_results.json" for name in totals}
    for path in paths.values():
        path.unlink(missing_ok=True)  # a new run starts a new results file
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=workers, mp_context=context, max_tasks_per_child=1) as pool:
        pending: dict[Future[RouteRecord], RouteJob] = {pool.submit(_run_job, job, agent): job
                                                    for job in jobs}
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for future in done:
                job = pending.pop(future)
                record = future.result()
                append_record(paths[group(job)], record, totals[group(job)])
                on_record(job, record)
    return paths


SUMMARY_COLUMNS = ("net", "routes", "DS", "RC", "IS", "collisions", "red lights", "blocked", "timeouts",
                   "deviations")


def summary_rows(paths: dict[str, Path]) -> list[tuple[str, ...]]:
    """One row per net (and a mean row) from the results files: leaderboard scores and infraction counts."""
    rows, all_records = [], []
    for net, path in paths.items():
        records = read_results(path).records
        all_records.extend(records)
        rows.append(_row(net, records))
    if len(paths) > 1:
        rows.append(_row("all", all_records))
    return rows


def _row(label: str, records: list[RouteRecord]) -> tuple[str, ...]:
    scores = global_record(records).scores
    def count(*keys: str) -> str:
        return str(sum(len(r.infractions[k]) for r in records for k in keys))
    return (label, str(len(records)), f"{scores.score_composed:.1f}", f"{scores.score_route:.1f}",
            f"{scores.score_penalty:.3f}", count("collisions_vehicle", "collisions_pedestrian", "collisions_layout"),
            count("red_light"), count("vehicle_blocked"), count("route_timeout"), count("route_dev"))


def write_summary(path: Path, command: str, rows: list[tuple[str, ...]]) -> None:
    """A markdown table of the rows with the command that produced them."""
    lines = [f"Produced by: `{command}`", "", "| " + " | ".join(SUMMARY_COLUMNS) + " |",
             "|" + "---|" * len(SUMMARY_COLUMNS)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    write_text_atomic(path, "\n".join(lines) + "\n")


def net_label(net: str) -> str:
    return Path(net).name.removesuffix(".xml").removesuffix(".net").removesuffix(".xodr")
