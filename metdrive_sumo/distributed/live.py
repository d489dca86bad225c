"""Live state of running jobs: samples sent from the episode loop, and `watch`, a table of a run.

A job process samples its episode at ``live_hz`` (`LiveSender`, a `run_route` callback) and sends
each sample to its worker, which puts it on ``metdrive/<run>/live/<worker>/<job>`` (payload in
`distributed.keys`); `watch` shows them (:func:`show_tables`). Subscribers read through a ``RingChannel``:
a slow one sees the latest samples, never a backlog that could slow the simulation.
"""

from __future__ import annotations

import time
from typing import Callable

import zenoh
from rich.console import Console, Group
from rich.live import Live
from rich.table import Table

from metdrive_sumo.distributed import keys
from metdrive_sumo.evaluation.criteria import Infraction, RouteRecord
from metdrive_sumo.evaluation.runner import RouteJob
from metdrive_sumo.evaluation.scoring import infraction_penalty
from metdrive_sumo.types import Control, Snapshot
from metdrive_sumo.world.sumo import SumoWorld


class LiveSender:
    """A `run_route` callback sending ``{"live": sample}`` through `send` at most `live_hz` times a second."""

    def __init__(self, send: Callable[[dict], None], live_hz: float) -> None:
        self.send, self.period_s = send, 1.0 / live_hz
        self.next_s = 0.0

    def on_start(self, job: RouteJob, world: SumoWorld) -> None:
        self.length_m, self.route_m, self.counts = max(world.route.length_m, 1.0), 0.0, {}
        self.started_s = time.perf_counter()

    def on_step(self, snapshot: Snapshot, control: Control, infractions: list[Infraction]) -> None:
        for infraction in infractions:
            self.counts[infraction.key] = self.counts.get(infraction.key, 0) + 1
        self.route_m = max(self.route_m, float(snapshot.route_index))
        if (now_s := time.perf_counter()) < self.next_s:
            return
        self.next_s = now_s + self.period_s
        progress_pct = min(100.0, 100.0 * self.route_m / self.length_m)
        ego = snapshot.ego
        self.send({"live": {"time_s": snapshot.time_s, "wall_s": now_s - self.started_s, "x_m": ego.x_m,
                            "y_m": ego.y_m, "speed_mps": ego.speed_mps, "route_m": self.route_m,
                            "route_length_m": self.length_m, "progress_pct": progress_pct,
                            "score_pct": progress_pct * infraction_penalty(self.counts),
                            "infractions": dict(self.counts)}})

    def on_end(self, record: RouteRecord) -> None:
        pass


def snapshot_tables(session: zenoh.Session, listen_s: float, samples: zenoh.Handler | None = None
                    ) -> list[Table]:
    """Tables of every run reachable from `session`: its workers and its running jobs, after listening
    `listen_s` seconds for live samples."""
    samples = samples or session.declare_subscriber(keys.key("*", "live", "**"), zenoh.handlers.RingChannel(256))
    runs = {info["run"]: info for reply in session.get(keys.key("*", "run"), timeout=keys.QUERY_TIMEOUT_S)
            if reply.ok is not None and (info := keys.decode(reply.ok.payload))}
    latest: dict[tuple[str, str, str], dict] = {}
    deadline_s = time.monotonic() + listen_s
    while time.monotonic() < deadline_s:
        sample = samples.try_recv()
        if sample is None:
            time.sleep(0.05)
            continue
        data = keys.decode(sample.payload)
        latest[(keys.run_of(sample.key_expr), data.get("worker", "?"), data.get("job", "?"))] = data
    tables = []
    for run, info in runs.items():
        alive = {str(reply.ok.key_expr).rsplit("/", 1)[-1] for reply in
                 session.liveliness().get(keys.key(run, "worker", "*"), timeout=keys.QUERY_TIMEOUT_S)
                 if reply.ok is not None}
        jobs = [data for (r, _, _), data in latest.items() if r == run]
        workers = Table("worker", "alive", "job", "sim speed (x real time)", title=f"run {run}: workers")
        for worker in sorted(alive | {data["worker"] for data in jobs}):
            mine = [data for data in jobs if data["worker"] == worker]
            speed = ", ".join(f"{d['time_s'] / d['wall_s']:.1f}" for d in mine if d["wall_s"] > 0)
            workers.add_row(worker, "yes" if worker in alive else "no", ", ".join(d["job"] for d in mine) or "-",
                            speed or "-")
        rate = [d["wall_s"] / max(d["progress_pct"], 1e-3) for d in jobs if d["progress_pct"] > 1.0]
        left = info["total"] - info["done"]
        eta = f", ETA {left * 100 * (sum(rate) / len(rate)) / max(len(alive), 1):.0f} s" if rate and left else ""
        table = Table("job", "worker", "progress %", "DS so far", "speed m/s", "infractions",
                      title=f"run {run}: {info['done']} of {info['total']} jobs done, {info['running']} running{eta}")
        for data in sorted(jobs, key=lambda d: d["job"]):
            table.add_row(data["job"], data["worker"], f"{data['progress_pct']:.0f}", f"{data['score_pct']:.1f}",
                          f"{data['speed_mps']:.1f}", str(sum(data["infractions"].values())))
        tables += [workers, table]
    return tables


def show_tables(session: zenoh.Session, console: Console, once: bool = False) -> None:
    """`watch`: the tables of every run, refreshed until interrupted (`once`: one snapshot)."""
    samples = session.declare_subscriber(keys.key("*", "live", "**"), zenoh.handlers.RingChannel(256))
    if once:
        console.print(Group(*snapshot_tables(session, 1.5, samples)))
        return
    with Live(console=console, auto_refresh=False) as live:
        while True:
            live.update(Group(*snapshot_tables(session, 1.0, samples)), refresh=True)
            time.sleep(0.1)
