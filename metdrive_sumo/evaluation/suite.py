"""A suite of routes × repetitions, evaluated on a run ledger: checked up front, resumable, interruptible.

`evaluate` checks everything (options, routes, agent, the run folder) before any route runs,
writes the manifest, then lets an executor (default: `pool.LocalPool`) drive the pending jobs, longest
route first (the shortest makespan on several workers), while the leaderboard files are derived after
every result. Each route is planned once here. Ctrl-C stops within seconds and says what is
done; `resume=True` continues a stopped run and reruns nothing that finished. The folder's files
are described in `evaluation.ledger`.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
from rich.console import Console

from metdrive_sumo.errors import UserError
from metdrive_sumo.agents.registry import AgentSpec, make_agent
from metdrive_sumo.evaluation.ledger import Job, Ledger, build_manifest, job_id, write_results_files
from metdrive_sumo.evaluation.pool import Executor, LocalPool
from metdrive_sumo.evaluation.results import write_text_atomic
from metdrive_sumo.evaluation.runner import MAX_SEED, RouteJob, prepare
from metdrive_sumo.evaluation.scoring import RouteRecord, global_record
from metdrive_sumo.evaluation.suite_progress import SuiteProgress
from metdrive_sumo.types import Route
from metdrive_sumo.world.sumo import read_net
from metdrive_sumo.world.towns import resolve_net

INFRA_RETRIES = 2  # a job whose worker dies is retried this many times, then recorded as crashed
TRAFFIC_SEED_RULE = "repetition 0: the route's seed; repetition r > 0: numpy SeedSequence([seed, r]) mod 2^31"


def net_label(net: str) -> str:
    return Path(net).name.removesuffix(".xml").removesuffix(".net").removesuffix(".xodr")


def random_route_jobs(nets: Iterable[str], routes_per_net: int, route_length_m: float, traffic: str,
                      seed: int) -> list[RouteJob]:
    """`routes_per_net` seeded random routes on each net; route i of a net uses seed `seed + i`.
    Each net must have its own label (its file name), which names its results folder."""
    nets = list(nets)
    if routes_per_net < 1:
        raise UserError(f"need at least 1 route per net, got {routes_per_net}")
    labels: dict[str, str] = {}
    for net in nets:
        if nets.count(net) > 1:
            raise UserError(f"net {net} is given {nets.count(net)} times")
        if (other := labels.setdefault(net_label(net), net)) != net:
            raise UserError(f"nets {other} and {net} have the same label '{net_label(net)}', which names their "
                             f"results folder: give each net its own file name")
    return [RouteJob(net=net, seed=seed + i, route_id=f"{net}-{i}", index=i, route_length_m=route_length_m,
                     traffic=traffic) for net in nets for i in range(routes_per_net)]


def repetition_seed(seed: int, repetition: int) -> int:
    """The traffic seed of a repetition (TRAFFIC_SEED_RULE): repetition 0 keeps the route's own seed."""
    if repetition == 0:
        return seed
    return int(np.random.SeedSequence([seed, repetition]).generate_state(1)[0]) % (MAX_SEED + 1)


def suite_jobs(routes: list[RouteJob], group: Callable[[RouteJob], str], repetitions: int = 1) -> list[Job]:
    """The jobs of `repetitions` runs of `routes`, with each route's index in its group's results file
    (route i, repetition r: i * repetitions + r, as the leaderboard's route indexer)."""
    if repetitions < 1:
        raise UserError(f"need at least 1 repetition, got {repetitions}")
    if not routes:
        raise UserError("no routes to evaluate")
    jobs: list[Job] = []
    per_group: dict[str, list[str]] = {}
    for route in routes:
        ids = per_group.setdefault(group(route), [])
        if route.route_id in ids:
            raise UserError(f"route id {route.route_id!r} appears twice in '{group(route)}'")
        ids.append(route.route_id)
        for repetition in range(repetitions):
            indexed = replace(route, index=(len(ids) - 1) * repetitions + repetition,
                              traffic_seed=repetition_seed(route.world_seed, repetition))
            jobs.append(Job(job_id(group(route), route.route_id, repetition), group(route), repetition, indexed))
    return jobs


@dataclass(frozen=True)
class SuiteOutcome:
    ledger: Ledger
    paths: dict[str, Path]  # each group's results file


def evaluate(routes: list[RouteJob], suite_name: str, agent: AgentSpec, out_dir: Path, *,
             group: Callable[[RouteJob], str] = lambda route: net_label(route.net), repetitions: int = 1,
             workers: int = 2, resume: bool = False, console: Console | None = None, command: str = "",
             executor: Executor | None = None, stage: Callable[[RouteJob], dict] | None = None) -> SuiteOutcome:
    """Run (or with `resume` continue) every job of the suite into `out_dir`; `stage` gives each
    route's job its stage (`ledger.Job.stage`, the studies').

    Raises UserError/OSError before any route runs for bad input; KeyboardInterrupt after stopping
    the workers and writing what finished.
    """
    console = console or Console()
    executor = executor or LocalPool(workers)
    jobs = suite_jobs(routes, group, repetitions)
    if stage is not None:
        jobs = [replace(job, stage=stage(job.route)) for job in jobs]
    make_agent(agent)  # a bad agent or checkpoint fails here
    nets = {net: read_net(resolve_net(net)) for net in dict.fromkeys(route.net for route in routes)}
    plans = {(group(route), route.route_id): prepare(route, nets[route.net]).route  # every route must plan,
             for route in routes}  # each net read once
    manifest = build_manifest(suite_name, jobs, agent, repetitions, TRAFFIC_SEED_RULE, INFRA_RETRIES, command)
    ledger = Ledger.start(out_dir, manifest, resume)
    _write_route_files(routes, group, plans, out_dir)
    length_m = {job.id: plans[job.group, job.route.route_id].length_m for job in jobs}
    try:
        return _drive(ledger, executor, sorted(ledger.pending(), key=lambda job: -length_m[job.id]), console)
    finally:
        ledger.close()


def _write_route_files(routes: list[RouteJob], group: Callable[[RouteJob], str],
                       plans: dict[tuple[str, str], Route], out_dir: Path) -> None:
    """A leaderboard route file (routes.xml) beside each group's results file, for tools written for
    the CARLA leaderboard (carla_garage's result parser)."""
    from metdrive_sumo.evaluation.route_xml import write_route_xml

    for name in dict.fromkeys(map(group, routes)):
        mine = [route for route in routes if group(route) == name]
        write_route_xml(mine, out_dir / name / "routes.xml", [plans[name, route.route_id] for route in mine])


def _drive(ledger: Ledger, executor: Executor, order: list[Job], console: Console) -> SuiteOutcome:
    done_before = len(ledger.results)
    if done_before:
        console.print(f"resuming {ledger.run_dir}: {done_before} of {ledger.total} jobs done, "
                      f"{ledger.total - done_before} to run")
    paths = write_results_files(ledger)

    def derive(entry: dict) -> None:
        if entry["kind"] == "result":
            write_results_files(ledger)
    ledger.subscribe(derive)
    progress = SuiteProgress(ledger, console)
    ledger.subscribe(progress.on_entry)
    try:
        with progress:
            executor.run(ledger, order)
    except KeyboardInterrupt:
        ledger.close()
        on_disk = Ledger.open(ledger.run_dir)  # the truth, should the interrupt have come amid an entry
        on_disk.close()
        write_results_files(on_disk, stopped=True)
        console.print(f"stopped: {len(on_disk.results)} of {on_disk.total} jobs done, results in {ledger.run_dir}; "
                      f"the same command with --resume continues the run")
        raise
    return SuiteOutcome(ledger, paths)


# -------------------------------------------------------------------- summary
SUMMARY_COLUMNS = ("group", "routes", "DS", "RC", "IS", "collisions", "red lights", "blocked", "timeouts",
                   "deviations", "sim crashed")


def summary_rows(ledger: Ledger) -> list[tuple[str, ...]]:
    """One row per group (and an 'all' row for several): leaderboard scores and infraction counts over
    its records; jobs recorded as crashed after their retries are counted in 'sim crashed'."""
    by_group: dict[str, list[RouteRecord]] = {}
    crashed: dict[str, int] = {}
    for job in ledger.jobs.values():
        by_group.setdefault(job.group, [])
        crashed.setdefault(job.group, 0)
        if (result := ledger.results.get(job.id)) is not None:
            by_group[job.group].append(result.record)
            crashed[job.group] += result.crashed
    rows = [_row(group, records, crashed[group]) for group, records in by_group.items() if records]
    if len(by_group) > 1:
        rows.append(_row("all", [r for records in by_group.values() for r in records], sum(crashed.values())))
    return rows


def crashed_lines(ledger: Ledger) -> list[str]:
    """The jobs recorded as crashed: no worker survived them within the retry budget."""
    return [f"{result.job.id}: {result.record.status} after {ledger.infra_failures(result.job.id)} attempts"
            for result in ledger.results.values() if result.crashed]


def _row(label: str, records: list[RouteRecord], crashed: int) -> tuple[str, ...]:
    scores = global_record(records).scores

    def count(*keys: str) -> str:
        return str(sum(len(r.infractions[k]) for r in records for k in keys))
    return (label, str(len(records)), f"{scores.score_composed:.1f}", f"{scores.score_route:.1f}",
            f"{scores.score_penalty:.3f}", count("collisions_vehicle", "collisions_pedestrian", "collisions_layout"),
            count("red_light"), count("vehicle_blocked"), count("route_timeout"), count("route_dev"), str(crashed))


def write_summary(path: Path, command: str, rows: list[tuple[str, ...]], crashed: list[str] = ()) -> None:
    """A markdown table of the rows with the command that produced them, and the crashed jobs."""
    lines = [f"Produced by: `{command}`", "", "| " + " | ".join(SUMMARY_COLUMNS) + " |",
             "|" + "---|" * len(SUMMARY_COLUMNS)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    if crashed:
        lines += ["", "Simulation crashed (infrastructure failures past the retry budget, scored 0):", ""]
        lines += [f"- {line}" for line in crashed]
    write_text_atomic(path, "\n".join(lines) + "\n")
