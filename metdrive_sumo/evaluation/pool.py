"""Executors drive a run ledger's pending jobs; `LocalPool` runs each job in its own process here.

An executor only talks to the ledger (`claim`, `finish`, `fail`), so the local pool and a pool of
remote workers are interchangeable. A route that raises is an agent failure and becomes its
record (`drive`); a worker process that dies (segfault, out of memory, ``kill -9``) is an
infrastructure failure, which the ledger retries within its budget.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import socket
import threading
from collections import deque
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from typing import Callable, Protocol

import libsumo

from metdrive_sumo.errors import UserError
from metdrive_sumo.agents.base import Agent
from metdrive_sumo.agents.registry import AgentSpec, make_agent
from metdrive_sumo.evaluation.ledger import Job, Ledger, failed_record
from metdrive_sumo.evaluation.results import record_from_json
from metdrive_sumo.evaluation.runner import Callback, RouteJob, prepare, run_route
from metdrive_sumo.evaluation.scoring import RouteRecord
from metdrive_sumo.evaluation.worker import work
from metdrive_sumo.studies.encounters import write_job_encounters

STOP_GRACE_S = 3.0  # a terminated worker gets this long before it is killed


class Executor(Protocol):
    """Runs a ledger's pending jobs until each has a result."""

    def run(self, ledger: Ledger, order: list[Job] | None = None) -> None:
        """Return once every job has a result, handing out the pending jobs in `order` (default: the
        ledger's); a KeyboardInterrupt stops the workers and propagates."""


def drive(route: RouteJob, agent: AgentSpec, callbacks: list[Callback] = (),
          agent_callbacks: Callable[[Agent], list[Callback]] | None = None) -> RouteRecord:
    """One route by a fresh agent, with `callbacks` and those `agent_callbacks` makes for that agent; an
    exception becomes a failed record with the leaderboard's status."""
    if agent.name != "expert":  # torch only where a learned agent drives
        from metdrive_sumo.model.inference import use_driving_threads

        use_driving_threads()
    try:
        driver = make_agent(agent)
    except Exception as error:  # noqa: BLE001  any failure is the route's record
        return failed_record(route, _status("Agent couldn't be set up", error))
    callbacks = [*callbacks, *(agent_callbacks(driver) if agent_callbacks else ())]
    try:
        context = prepare(route)
    except Exception as error:  # noqa: BLE001
        return failed_record(route, _status("Simulation crashed", error))
    try:
        return run_route(route, driver, callbacks, context)
    except libsumo.TraCIException as error:
        return failed_record(route, _status("Simulation crashed", error), context.route.length_m)
    except Exception as error:  # noqa: BLE001
        return failed_record(route, _status("Agent crashed", error), context.route.length_m)


def _status(kind: str, error: Exception) -> str:
    return f"Failed - {kind} ({type(error).__name__}: {error})"


@dataclass
class _Running:
    job: Job
    attempt: str
    process: multiprocessing.process.BaseProcess
    conn: Connection


@dataclass
class LocalPool:
    """Up to `workers` processes at a time, one per job (spawned: libsumo allows one simulation per
    process; their body is `worker.work`). Workers ignore SIGINT and die with this process (on Linux);
    the parent alone decides when to stop. Start it from the thread that lives as long as the run."""

    workers: int = 2

    def __post_init__(self) -> None:
        if self.workers < 1:
            raise UserError(f"workers must be >= 1, got {self.workers}")

    def run(self, ledger: Ledger, order: list[Job] | None = None) -> None:
        context = multiprocessing.get_context("spawn")
        queue, running = deque(ledger.pending() if order is None else order), {}
        exiting: list[threading.Thread] = []  # reapers of job processes that delivered their record
        try:
            while queue or running:
                while queue and len(running) < self.workers:
                    job = queue.popleft()
                    task = self._start(context, ledger, job)
                    running[task.process.sentinel] = task
                ready = wait([*running, *(task.conn for task in running.values())])
                for task in [t for t in running.values() if t.process.sentinel in ready or t.conn in ready]:
                    if self._collect(ledger, task, exiting):
                        del running[task.process.sentinel]
                        if task.job.id not in ledger.results:
                            queue.appendleft(task.job)  # an infrastructure failure within the budget: retry
        finally:
            for task in running.values():
                task.process.terminate()
            for task in running.values():
                reap(task.process, task.conn)
            for thread in exiting:
                thread.join()

    @staticmethod
    def _start(context: multiprocessing.context.SpawnContext, ledger: Ledger, job: Job) -> _Running:
        process, receiver = start_job_process(context, job, ledger.manifest["agent"])
        attempt = ledger.claim(job.id, worker=f"{socket.gethostname()}:{process.pid}")
        return _Running(job, attempt, process, receiver)

    @staticmethod
    def _collect(ledger: Ledger, task: _Running, exiting: list[threading.Thread]) -> bool:
        """Take a finished worker's record (its encounters written first; the process is left to exit
        while the next job starts), or record its death; False while it is still running."""
        if task.conn.poll():
            try:
                message = task.conn.recv()
                record = record_from_json(message, f"worker of {task.job.id}")
            except (EOFError, OSError):
                record = None
            if record is not None:
                write_job_encounters(ledger.run_dir, task.job, message.get("encounters", []))
                ledger.finish(task.job.id, task.attempt, record)
                exiting.append(reap_in_background(task.process, task.conn))
                return True
        elif task.process.is_alive():
            return False
        reap(task.process, task.conn)
        ledger.fail(task.job.id, task.attempt, death_reason(task.process))
        return True


def start_job_process(context: multiprocessing.context.SpawnContext, job: Job, agent: dict, live_hz: float = 0.0,
                      frames: dict | None = None) -> tuple[multiprocessing.process.BaseProcess, Connection]:
    """A process driving `job` (body: `worker.work`) and the end of the pipe its record (and, with
    `live_hz`, its live samples; with `frames`, the count of frames it sent to watchers) arrive on."""
    return start_worker_process(context, work, (job.to_json(), agent, live_hz, frames), f"route {job.id}")


def start_worker_process(context: multiprocessing.context.SpawnContext, target: Callable, args: tuple,
                         name: str) -> tuple[multiprocessing.process.BaseProcess, Connection]:
    """A process running ``target(sender, this process's pid, *args)``, bound to this process's life, and
    the receiving end of its pipe. The child starts with SIGINT blocked and its target ignores it
    (worker.ignore_interrupts); blocked, not ignored, here too, so that a Ctrl-C meanwhile is not lost."""
    receiver, sender = context.Pipe(duplex=False)
    process = context.Process(target=target, args=(sender, os.getpid(), *args), name=name, daemon=True)
    mask = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})  # the child inherits the mask
    try:
        process.start()
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, mask)
    sender.close()
    return process, receiver


def death_reason(process: multiprocessing.process.BaseProcess) -> str:
    """Why a reaped worker process ended without a result."""
    code = process.exitcode
    return f"worker killed by {signal.Signals(-code).name}" if code < 0 else \
        f"worker exited with code {code} and no result"


def reap(process: multiprocessing.process.BaseProcess, conn: Connection) -> None:
    """Wait for a job process that is done or told to stop; kill it if it takes longer than the grace time."""
    process.join(STOP_GRACE_S)
    if process.is_alive():
        process.kill()
        process.join()
    conn.close()


def reap_in_background(process: multiprocessing.process.BaseProcess, conn: Connection) -> threading.Thread:
    """`reap` in a thread: a job process that has sent its record takes about 0.1 s to exit (the
    interpreter's teardown), which the next job need not wait for."""
    thread = threading.Thread(target=reap, args=(process, conn), name=f"reap {process.name}", daemon=True)
    thread.start()
    return thread
