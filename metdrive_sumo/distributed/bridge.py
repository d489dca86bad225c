"""`watch`: the live tables of the runs, or a remote job in Foxglove (`watch --foxglove`).

:func:`show_tables` shows every reachable run's workers and running jobs from their live samples
(`distributed.live`), read through a ``RingChannel``: a slow watcher sees the latest samples, never a
backlog that could slow the simulation. A worker's job process sends its frames while someone
watches (`distributed.frames`); :func:`bridge` subscribes to one job's frames and logs them, unchanged, on a local
:class:`~metdrive_sumo.data.live.LiveServer` (the recording's channels and schemas), latest frames
first when it falls behind; when the job ends it follows the next job of the same worker.
:func:`watch` is the `watch` command: this bridge with ``--foxglove``, else the table of the runs.
"""

from __future__ import annotations

import argparse
import time

import zenoh
from rich.console import Console, Group
from rich.live import Live
from rich.table import Table

from metdrive_sumo.data.channels import TOPICS
from metdrive_sumo.data.live import LiveServer
from metdrive_sumo.distributed import keys
from metdrive_sumo.errors import UserError

POLL_S = 0.005


def _say(console: Console, line: str) -> None:
    console.print(line, highlight=False)
    console.file.flush()


def _log_time(sample: zenoh.Sample) -> int:
    return int.from_bytes(bytes(sample.attachment), "little") if sample.attachment is not None else 0


def running_jobs(session: zenoh.Session) -> set[tuple[str, str, str]]:
    """(run, worker, job) of every job whose frames can be watched now."""
    return {keys.frames_of(reply.ok.key_expr) for reply in
            session.liveliness().get(keys.key("*", "frames", "**"), timeout=keys.QUERY_TIMEOUT_S) if reply.ok}


def connected_workers(session: zenoh.Session) -> set[str]:
    return {str(reply.ok.key_expr).rsplit("/", 1)[-1] for reply in
            session.liveliness().get(keys.key("*", "worker", "*"), timeout=keys.QUERY_TIMEOUT_S) if reply.ok}


def bridge(session: zenoh.Session, console: Console, *, job: str | None = None, worker: str | None = None,
           port: int = 8765) -> None:
    """Serve a running job's frames on a Foxglove server on loopback ``port``: the job `job`, else the
    jobs of `worker` one after another, else those of the worker of the first job to run. With `job`,
    return when it ends; otherwise run until interrupted. Unknown jobs or workers raise UserError."""
    changes = session.liveliness().declare_subscriber(keys.key("*", "frames", "**"))
    running = running_jobs(session)
    if job is not None:
        wanted = keys.key("x", job).split("/", 2)[2]  # as the job id appears in keys
        found = sorted(entry for entry in running if entry[2] == wanted)
        if not found:
            listing = ", ".join(sorted(entry[2] for entry in running)) or "none"
            raise UserError(f"job {job} is not running on any worker (running now: {listing})")
        worker = found[0][1]
    elif worker is not None and worker not in (workers := connected_workers(session)):
        raise UserError(f"no worker {worker} is connected (connected: {', '.join(sorted(workers)) or 'none'})")
    with LiveServer(port) as server:
        _say(console, f"foxglove: open {server.app_url} in the Foxglove app, or connect it to {server.url}")
        _follow(session, console, server, changes, running, job, worker)


def _follow(session: zenoh.Session, console: Console, server: LiveServer, changes: zenoh.Handler,
            running: set[tuple[str, str, str]], job: str | None, worker: str | None) -> None:
    """Forward frames of the chosen job (or of the worker's jobs in turn) until the job ends (with `job`)."""
    order = sorted(running)  # the jobs in the order they started, as far as this watcher knows
    current, frames, waiting = None, None, False
    while True:
        idle = True
        while (change := changes.try_recv()) is not None:
            entry = keys.frames_of(change.key_expr)
            if change.kind == zenoh.SampleKind.PUT and entry not in order:
                order.append(entry)
            elif change.kind == zenoh.SampleKind.DELETE and entry in order:
                order.remove(entry)
                if entry == current:
                    _say(console, f"job {entry[2]} finished")
                    frames.undeclare()
                    current, frames = None, None
                    if job is not None:
                        return
        if current is None:
            candidates = [entry for entry in order if worker is None or entry[1] == worker]
            if candidates:
                current = candidates[0]
                worker = current[1]
                frames = session.declare_subscriber(keys.key(current[0], "frames", current[1], current[2], "*"),
                                                    zenoh.handlers.RingChannel(64))
                server.new_episode()
                _say(console, f"watching job {current[2]} on worker {current[1]} (run {current[0]})")
                waiting = False
            elif not waiting:
                _say(console, f"waiting for the next job of worker {worker}" if worker else "waiting for a job")
                waiting = True
        while frames is not None and (sample := frames.try_recv()) is not None:
            idle = False
            topic = "/" + str(sample.key_expr).rsplit("/", 1)[-1]
            if topic in TOPICS:
                server.channels.log_encoded(topic, bytes(sample.payload), _log_time(sample))
        if idle:
            time.sleep(POLL_S)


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


def watch(args: argparse.Namespace, console: Console) -> None:
    """`watch`: connect to the coordinator at ``args.connect``, then bridge to Foxglove or show the tables;
    Ctrl-C ends it cleanly."""
    if (args.job or args.worker) and not args.foxglove:
        raise UserError("--job and --worker choose what --foxglove serves: add --foxglove")
    if args.once and args.foxglove:
        raise UserError("--once prints the table; --foxglove serves frames until interrupted: choose one")
    config = keys.zenoh_config(connect=args.connect, config_file=args.zenoh_config, connect_timeout_s=10.0)
    try:
        session = zenoh.open(config)
    except zenoh.ZError as error:
        raise UserError(f"no coordinator reachable at {args.connect} ({error})") from None
    with session:
        try:
            if args.foxglove:
                bridge(session, console, job=args.job, worker=args.worker, port=args.foxglove_port)
            else:
                show_tables(session, console, args.once)
        except KeyboardInterrupt:
            _say(console, "stopped")
