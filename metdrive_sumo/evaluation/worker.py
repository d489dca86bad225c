"""The bodies of local worker processes: bound to its parent's life from its first instant, each drives
one job (`work`) or records one collect episode (`record`).

Nothing heavy is imported at the top of this module, so the parent-death signal is armed before
libsumo, numpy or torch load (seconds on a busy machine) and a worker never outlives a killed parent.
The job and the agent arrive as plain JSON data for the same reason.
"""

from __future__ import annotations

import ctypes
import os
import signal
import sys
from multiprocessing.connection import Connection


def die_with_parent(parent_pid: int) -> None:
    """Have the kernel SIGKILL this process when its parent dies (Linux); exit if it already has."""
    if sys.platform.startswith("linux"):
        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGKILL))  # PR_SET_PDEATHSIG
    if os.getppid() != parent_pid:
        os._exit(1)


def ignore_interrupts() -> None:
    """Ignore Ctrl-C, the parent's to handle, then unblock the SIGINT that start_worker_process blocked."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})


def work(conn: Connection, parent_pid: int, job: dict, agent: dict, live_hz: float = 0.0,
         frames: dict | None = None) -> None:
    """Drive the job (`ledger.Job.to_json`, staged if it says so) with a fresh agent (a manifest's "agent")
    and send its record as JSON with its light encounters under "encounters" (with `live_hz`,
    ``{"live": sample}`` messages before it; with `frames`, the arguments of a
    `distributed.frames.FramePublisher`, ``{"frames": count}``); Ctrl-C is the parent's to handle."""
    ignore_interrupts()
    die_with_parent(parent_pid)
    from metdrive_sumo.evaluation.ledger import Job, agent_from_json
    from metdrive_sumo.evaluation.pool import drive
    from metdrive_sumo.evaluation.results import record_to_json
    from metdrive_sumo.studies.jobs import JobEpisode

    callbacks = []
    if live_hz > 0:
        from metdrive_sumo.distributed.live import LiveSender

        callbacks.append(LiveSender(conn.send, live_hz))
    episode = JobEpisode(Job.from_json(job))

    publishers = []

    def agent_callbacks(driver: object) -> list:
        episode.bind(driver)
        if frames:
            from metdrive_sumo.distributed.frames import FramePublisher

            publishers.append(FramePublisher(conn.send, driver, **frames))
        return publishers
    record = drive(episode.job.route, agent_from_json(agent), [*callbacks, *episode.callbacks], agent_callbacks)
    conn.send({**record_to_json(record), "encounters": episode.encounters_json()})
    conn.close()
    for publisher in publishers:
        publisher.close()


def record(conn: Connection, parent_pid: int, job: dict, out_dir: str, preset: str, perturbation: dict | None,
           takeover: dict | None, holds: dict | None, stage: dict | None) -> None:
    """Record one collect episode (`data.collect.collect_episode`; the RouteJob and the configurations as
    their fields, a staged encounter's `stage_payload`) and send its CollectedEpisode; Ctrl-C is the
    parent's to handle."""
    ignore_interrupts()
    die_with_parent(parent_pid)
    from pathlib import Path

    from metdrive_sumo.data.collect import PerturbationConfig, TakeoverConfig, collect_episode
    from metdrive_sumo.data.holds import HoldConfig
    from metdrive_sumo.evaluation.runner import RouteJob
    from metdrive_sumo.studies.traffic_lights import from_payload

    route = RouteJob(**job)
    conn.send(collect_episode(route if stage is None else from_payload(route, stage), Path(out_dir), preset,
                              None if perturbation is None else PerturbationConfig(**perturbation),
                              None if takeover is None else TakeoverConfig(**takeover),
                              None if holds is None else HoldConfig(**holds)))
    conn.close()
