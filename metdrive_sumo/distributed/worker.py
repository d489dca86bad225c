"""A worker: pulls jobs of a run from its coordinator over zenoh and drives each in its own process.

Each of `slots` threads claims a job, holds a liveliness token for the attempt, runs the job in a
process of its own (`pool.start_job_process`, as local evaluation does), renews the attempt's lease
while the job process shows signs of life (a live sample within the lease, or, before its first one,
a start-up shorter than STARTUP_S: loading torch and a checkpoint on a busy machine takes a while) and
kills it when it shows none (its job then goes back to the queue), and delivers the result: written to
the spool folder first, sent by get until the coordinator acknowledges it ("accepted", or
"rejected" for an attempt that lost its lease or a job that already has a result), then deleted.
Results left in the spool by an earlier worker are delivered first. A worker whose checkpoint or
code differs from the run manifest refuses the run with one error line.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import socket
import threading
import time
from pathlib import Path

import zenoh

from metdrive_sumo.distributed import keys
from metdrive_sumo.errors import UserError
from metdrive_sumo.evaluation.ledger import Job, agent_from_json, source_sha256
from metdrive_sumo.hashing import file_sha256
from metdrive_sumo.agents.registry import default_checkpoint
from metdrive_sumo.evaluation.pool import reap, reap_in_background, start_job_process

IDLE_POLL_S = 0.2  # between claims while every job is handed out, and between result deliveries
STARTUP_S = 300.0  # a job process that sends no live sample for this long after its start is stuck
DEFAULT_SPOOL = Path.home() / ".cache" / "metdrive-sumo" / "worker-spool"


class WorkerRefused(UserError):
    """This worker's checkpoint or code is not the run's."""


def check_hashes(info: dict) -> None:
    """Raise WorkerRefused unless this machine's checkpoints and package source hash as the run manifest says."""
    agent = agent_from_json(info["agent"])
    paths = [] if agent.name == "expert" else [agent.checkpoint or default_checkpoint(agent.name), *agent.ensemble]
    for path, wanted in zip(paths, info["checkpoints_sha256"]):
        mine = file_sha256(Path(path)) if Path(path).is_file() else "missing"
        if mine != wanted:
            raise WorkerRefused(f"run {info['run']}: checkpoint {path} here has SHA-256 {mine[:12]}, the run "
                                f"manifest's is {wanted[:12]}: refusing its jobs (install the run's checkpoint)")
    if (mine := source_sha256()) != info["source_sha256"]:
        raise WorkerRefused(f"run {info['run']}: this machine's metdrive_sumo source hashes to {mine[:12]}, the "
                            f"run manifest's to {info['source_sha256'][:12]}: refusing its jobs (check out the "
                            f"run's code revision)")


class Worker:
    def __init__(self, session: zenoh.Session, slots: int = 1, live_hz: float = 2.0,
                 spool: Path = DEFAULT_SPOOL, log=print, frames: tuple[str, float] | None = None) -> None:
        """`frames`: (zenoh JSON5 configuration, frames per second) of the job processes' frames for
        `watch --foxglove` (`distributed.bridge`); None: no job can be watched."""
        if slots < 1 or live_hz <= 0:
            raise ValueError(f"worker needs --slots >= 1 and --live-hz > 0, got {slots} and {live_hz}")
        self.session, self.slots, self.live_hz, self.log = session, slots, live_hz, log
        self.name = keys.key("x", f"{socket.gethostname()}-{os.getpid()}").rsplit("/", 1)[-1]
        self.spool, self.frames = Path(spool), frames
        self.context = multiprocessing.get_context("spawn")
        self.lock = threading.Lock()

    def find_run(self) -> dict:
        """The first run a coordinator answers for (waits until one does); refuses it on a hash mismatch."""
        while True:
            for reply in self.session.get(keys.key("*", "run"), timeout=keys.QUERY_TIMEOUT_S):
                if reply.ok is not None:
                    info = keys.decode(reply.ok.payload)
                    check_hashes(info)
                    return info
            time.sleep(IDLE_POLL_S)

    def serve(self, info: dict) -> int:
        """Run jobs of the run until it is done; the number of jobs driven."""
        self.run, self.driven = info["run"], 0
        self.protocol_s = self.attempts_s = 0.0  # claim and delivery round trips; claim to delivery, summed
        self.reapers: list[threading.Thread] = []
        self.spool.mkdir(parents=True, exist_ok=True)
        with self.session.liveliness().declare_token(keys.key(self.run, "worker", self.name)):
            for path in sorted(self.spool.glob(f"{self.run}-*.json")):
                self._deliver(path)
            threads = [threading.Thread(target=self._slot, daemon=True) for _ in range(self.slots)]
            for thread in threads:
                thread.start()
            for thread in [*threads, *self.reapers]:
                thread.join()
        return self.driven

    def _slot(self) -> None:
        while True:
            claimed_s = time.monotonic()
            claim = keys.query(self.session, keys.key(self.run, "claim"), {"worker": self.name})
            if claim is not None and claim.get("done"):
                return
            if claim is None or claim.get("wait"):
                time.sleep(IDLE_POLL_S)
                continue
            if claim["checkpoints_sha256"] != self.checkpoints or claim["source_sha256"] != self.source:
                self.log(f"error: run {self.run}: a claim with other hashes than the run's: refused")
                return
            self._attempt(claim, claimed_s)

    def _attempt(self, claim: dict, claimed_s: float) -> None:
        job, attempt, lease_s = Job.from_json(claim["job"]), claim["attempt"], float(claim["lease_s"])
        live_key = keys.key(self.run, "live", self.name, job.id)
        with self.session.liveliness().declare_token(keys.key(self.run, "attempt", claim["token"])):
            frames = None if self.frames is None else {"zenoh_json5": self.frames[0], "frames_hz": self.frames[1],
                                                         "key": keys.key(self.run, "frames", self.name, job.id)}
            claim_s = time.monotonic() - claimed_s
            process, conn = start_job_process(self.context, job, self.info_agent, self.live_hz, frames)
            self.log(f"{attempt}: started ({job.route.net}, seed {job.route.seed})")
            started_s = renewed_s = time.monotonic()
            heard_s = None  # when the job process's last sample arrived
            record, lost, stuck = None, False, False
            while record is None and not lost and not stuck:
                if conn.poll(0.1):
                    try:
                        message = conn.recv()
                    except (EOFError, OSError):
                        break
                    heard_s = time.monotonic()
                    if "live" in message:
                        self.session.put(live_key, keys.encode({**message["live"], "job": job.id,
                                                                "worker": self.name}))
                    elif "frames" in message:
                        self.log(f"{attempt}: {message['frames']} frames sent to watchers")
                    else:
                        record = message
                elif not process.is_alive():
                    break
                now_s = time.monotonic()
                quiet_s, allowed_s = (now_s - started_s, STARTUP_S) if heard_s is None else (now_s - heard_s, lease_s)
                stuck = quiet_s > allowed_s
                if not stuck and now_s - renewed_s > lease_s / 3:
                    reply = keys.query(self.session, keys.key(self.run, "renew"), {"attempt": attempt})
                    renewed_s, lost = time.monotonic(), reply is not None and not reply.get("ok")
            if record is None:
                process.terminate()
                reap(process, conn)
                self.log(f"{attempt}: " + ("lease lost, job dropped" if lost else "job process stuck, killed"
                                            if stuck else "job process died, no result"))
                return  # leaving the token's scope tells the coordinator
            self.reapers.append(reap_in_background(process, conn))  # it exits while the next job starts
            delivered_s = time.monotonic()
            path = self.spool / f"{self.run}-{keys.attempt_token(attempt)}.json"
            part = path.with_name(f".{path.name}.part")
            part.write_text(json.dumps({"job": job.id, "attempt": attempt, "record": record}))
            part.replace(path)
            self._deliver(path)
            now_s = time.monotonic()
            with self.lock:
                self.driven += 1
                self.protocol_s += claim_s + now_s - delivered_s
                self.attempts_s += now_s - claimed_s

    def _deliver(self, path: Path) -> None:
        """Send a spooled result until the coordinator answers, then drop it from the spool (unless another
        worker sharing the spool folder has delivered it already)."""
        try:
            result = json.loads(path.read_text())
        except FileNotFoundError:
            return
        while (reply := keys.query(self.session, keys.key(self.run, "result"), result)) is None:
            time.sleep(IDLE_POLL_S)
        self.log(f"{result['attempt']}: result {reply['status']}")
        path.unlink(missing_ok=True)


def work_for_runs(session: zenoh.Session, worker: Worker, forever: bool = False) -> None:
    """Serve the run a coordinator offers; with `forever`, then the next one, until interrupted."""
    while True:
        info = worker.find_run()
        worker.checkpoints, worker.source, worker.info_agent = (info["checkpoints_sha256"], info["source_sha256"],
                                                                info["agent"])
        worker.log(f"run {info['run']}: {info['total'] - info['done']} of {info['total']} jobs to do")
        driven = worker.serve(info)
        share = f"{100 * worker.protocol_s / worker.attempts_s:.2f}%" if worker.attempts_s else "-"
        worker.log(f"run {info['run']} done: {driven} jobs driven here; claims, spooling and deliveries took "
                   f"{worker.protocol_s:.3f} s of their {worker.attempts_s:.1f} s from claim to delivery ({share})")
        if not forever:
            return
        while keys.query(session, keys.key(info["run"], "run"), {}) is not None:
            time.sleep(IDLE_POLL_S)  # the finished run's coordinator is still up
