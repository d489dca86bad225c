"""`ZenohExecutor`: the run ledger's jobs handed to remote workers over zenoh (protocol: `distributed.keys`).

Jobs are claimed in the order given (`evaluate`: longest route first); each claim is a ledger attempt
with a lease. An attempt ends in one of three ways: its result arrives (``ledger.finish``; the first
result of a job wins, a stale attempt's is rejected), its liveliness token vanishes (the worker died or
dropped a stuck job: ``ledger.fail``), or its lease runs out without a renewal (the worker hangs or is
cut off: ``ledger.fail``). A dead or hung worker is an infrastructure failure and spends the job's
retry budget, exactly as a dead local worker process.
A restarted coordinator (``--resume``) starts from the ledger: finished jobs stay finished, open
attempts of the old coordinator may still deliver their result, and every pending job is queued again.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import zenoh

from metdrive_sumo.distributed import keys
from metdrive_sumo.evaluation.ledger import Job, Ledger
from metdrive_sumo.evaluation.results import record_from_json

LEASE_S = 30.0
POLL_S = 0.1  # how often leases are checked
DONE_LINGER_S = 2.0  # after the last result, connected workers are told the run is done for at most this long


@dataclass
class ZenohExecutor:
    """Serve a ledger's pending jobs to workers connecting to `listen` until each job has a result."""

    listen: str = keys.DEFAULT_ENDPOINT
    lease_s: float = LEASE_S
    config_file: Path | None = None
    on_ready: object = None  # called with the run id once the queryables are up
    _queue: list[str] = field(default_factory=list)
    _open: dict[str, tuple[str, float]] = field(default_factory=dict)  # attempt -> (job id, lease deadline)
    _tokens: dict[str, str] = field(default_factory=dict)  # liveliness token -> attempt
    _workers: set[str] = field(default_factory=set)  # connected workers (their liveliness tokens)
    _replying: int = 0  # result queries being answered (the last one's reply must go out before the end)
    _lock: threading.Lock = field(default_factory=threading.Lock)

    def run(self, ledger: Ledger, order: list[Job] | None = None) -> None:
        """Serve until every job has a result, handing out the pending jobs in `order` (default: the
        ledger's), then until the connected workers have left (at most DONE_LINGER_S)."""
        self.run_id = keys.run_id(ledger.manifest)
        self._queue = [job.id for job in (ledger.pending() if order is None else order)]
        self._ledger = ledger
        config = keys.zenoh_config(listen=self.listen, config_file=self.config_file)
        with zenoh.open(config) as session:
            run_key = lambda name: keys.key(self.run_id, name)  # noqa: E731
            session.declare_queryable(run_key("run"), self._on_run)
            session.declare_queryable(run_key("claim"), self._on_claim)
            session.declare_queryable(run_key("renew"), self._on_renew)
            session.declare_queryable(run_key("result"), self._on_result)
            session.liveliness().declare_subscriber(keys.key(self.run_id, "attempt", "*"), self._on_token)
            session.liveliness().declare_subscriber(keys.key(self.run_id, "worker", "*"), self._on_worker,
                                                    history=True)
            if callable(self.on_ready):
                self.on_ready(self.run_id)
            while len(ledger.results) < ledger.total or self._replying:
                time.sleep(POLL_S)
                self._expire_leases()
            leave_s = time.monotonic() + DONE_LINGER_S  # a worker leaves once its claim is answered "done"
            while self._workers and time.monotonic() < leave_s:
                time.sleep(POLL_S / 4)

    # ---------------------------------------------------------------- queryables
    def _on_run(self, query: zenoh.Query) -> None:
        manifest = self._ledger.manifest
        with self._lock:
            running = len(self._open)
        query.reply(query.key_expr, keys.encode({
            "run": self.run_id, "agent": manifest["agent"], "checkpoints_sha256": manifest["checkpoints_sha256"],
            "source_sha256": manifest["code"]["source_sha256"], "lease_s": self.lease_s,
            "total": self._ledger.total, "done": len(self._ledger.results), "running": running}))

    def _on_claim(self, query: zenoh.Query) -> None:
        worker = str(keys.decode(query.payload).get("worker", "?"))
        with self._lock:
            while self._queue and self._queue[0] in self._ledger.results:
                self._queue.pop(0)
            if not self._queue:
                reply = {"done": True} if len(self._ledger.results) == self._ledger.total else {"wait": True}
            else:
                job = self._ledger.jobs[self._queue.pop(0)]
                attempt = self._ledger.claim(job.id, worker)
                self._open[attempt] = (job.id, time.monotonic() + self.lease_s)
                self._tokens[keys.attempt_token(attempt)] = attempt
                manifest = self._ledger.manifest
                reply = {"job": job.to_json(), "attempt": attempt, "token": keys.attempt_token(attempt),
                         "checkpoints_sha256": manifest["checkpoints_sha256"],
                         "source_sha256": manifest["code"]["source_sha256"], "lease_s": self.lease_s}
        query.reply(query.key_expr, keys.encode(reply))

    def _on_renew(self, query: zenoh.Query) -> None:
        attempt = str(keys.decode(query.payload).get("attempt"))
        with self._lock:
            ok = attempt in self._open
            if ok:
                self._open[attempt] = (self._open[attempt][0], time.monotonic() + self.lease_s)
        query.reply(query.key_expr, keys.encode({"ok": ok}))

    def _on_result(self, query: zenoh.Query) -> None:
        with self._lock:
            self._replying += 1
        try:
            self._answer_result(query)
        finally:
            with self._lock:
                self._replying -= 1

    def _answer_result(self, query: zenoh.Query) -> None:
        request = keys.decode(query.payload)
        job_id, attempt = str(request.get("job")), str(request.get("attempt"))
        try:
            record = record_from_json(request["record"], f"result of {attempt}")
            accepted = job_id in self._ledger.jobs and self._ledger.finish(job_id, attempt, record)
        except (KeyError, ValueError):
            accepted = False
        with self._lock:
            self._open.pop(attempt, None)
        query.reply(query.key_expr, keys.encode({"status": "accepted" if accepted else "rejected"}))

    def _on_worker(self, sample: zenoh.Sample) -> None:
        worker = str(sample.key_expr).rsplit("/", 1)[-1]
        with self._lock:
            if sample.kind == zenoh.SampleKind.PUT:
                self._workers.add(worker)
            else:
                self._workers.discard(worker)

    # ---------------------------------------------------------------- failures
    def _on_token(self, sample: zenoh.Sample) -> None:
        if sample.kind == zenoh.SampleKind.DELETE:
            token = str(sample.key_expr).rsplit("/", 1)[-1]
            with self._lock:
                attempt = self._tokens.pop(token, None)
            if attempt is not None:
                self._end(attempt, "attempt's liveliness token vanished (worker gone or job dropped)")

    def _expire_leases(self) -> None:
        now = time.monotonic()
        with self._lock:
            expired = [attempt for attempt, (_, deadline) in self._open.items() if deadline < now]
        for attempt in expired:
            self._end(attempt, f"lease of {self.lease_s:g} s expired (worker hung or cut off)")

    def _end(self, attempt: str, reason: str) -> None:
        """An open attempt's worker died or hung: an infrastructure failure; its job goes back to the queue."""
        with self._lock:
            opened = self._open.pop(attempt, None)
            if opened is None:
                return
            job_id = opened[0]
            self._ledger.fail(job_id, attempt, reason)
            if job_id not in self._ledger.results and job_id not in self._queue:
                self._queue.insert(0, job_id)
