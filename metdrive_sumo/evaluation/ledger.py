"""The run ledger: every evaluation as jobs, a manifest and an append-only log of what happened.

A job is one route in one repetition, with a stable id ``GROUP/ROUTE_ID/repN``. An evaluation folder
``RUN_DIR`` holds:

``RUN_DIR/manifest.json`` — what the run is; a resumed run must have the same one::

    {"format": "metdrive-sumo run manifest 1",
     "suite": {"name": str, "sha256": str (of the canonical JSON of "jobs"), "routes": int,
               "repetitions": int, "traffic_seeds": str (the rule)},
     "agent": {AgentSpec fields; "checkpoint" and "ensemble" as given, informational},
     "checkpoints_sha256": [SHA-256 of the agent's checkpoint, then of each ensemble one] (expert: []),
     "nets_sha256": {net as given: SHA-256 of the net file without netconvert's header},
     "code": {"source_sha256": str (of the package's .py files), "git_revision": str | null},
     "options": {"infra_retries": int},
     "jobs": [{"id": str, "group": str, "repetition": int, "route": {RouteJob fields},
               "stage": {...} (only a staged job: the JSON data its job process stages, see studies)}],
     "created_utc": str, "command": str}

``created_utc``, ``command``, ``code.git_revision`` and the agent's checkpoint paths are informational;
everything else must match for ``--resume`` (`manifest_difference` names the first place that does not).

``RUN_DIR/ledger.jsonl`` — one JSON object a line, fsynced after each; a torn last line (a crash while
writing) is dropped on read. Kinds:

- ``{"kind": "claim", "job", "attempt", "worker", "time_utc"}``: an attempt at a job was handed out.
- ``{"kind": "infra_failure", "job", "attempt", "reason", "time_utc"}``: the attempt's worker died; the
  job is retried, at most ``options.infra_retries`` times.
- ``{"kind": "result", "job", "attempt", "record", "crashed", "time_utc"}``: the job's leaderboard
  record (``results.record_to_json``). The first result of a job wins; a later one, or one of an
  unknown or failed (stale) attempt, is rejected. ``crashed`` is true (and ``reason`` is given) when the
  worker of the last attempt the budget allows died: the record is then ``Failed - Simulation crashed``
  with no route driven.

``RUN_DIR/GROUP/simulation_results.json`` — the leaderboard file of each group (a net's label or the
scenario's name), derived from the ledger by `write_results_files`, atomically, after every result.
Records of repetition r of the group's i-th route have index ``i * repetitions + r`` and the route's
id (the leaderboard's ``RouteIndexer``), so with one repetition they are exactly those of a run
without repetitions.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import subprocess
import threading
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Callable

from metdrive_sumo.agents.registry import AgentSpec, default_checkpoint
from metdrive_sumo.errors import UserError
from metdrive_sumo.hashing import file_sha256, net_sha256
from metdrive_sumo.evaluation.results import (
    Results, record_from_json, record_to_json, write_json_atomic, write_results,
)
from metdrive_sumo.evaluation.runner import RouteJob
from metdrive_sumo.evaluation.scoring import INFRACTION_KEYS, RouteRecord, route_scores
from metdrive_sumo.world.towns import resolve_net

MANIFEST_FORMAT = "metdrive-sumo run manifest 1"
NOT_COMPARED = ("created_utc", "command", "code.git_revision", "agent.checkpoint", "agent.ensemble",  # informational
                "suite.sha256")  # derived from "jobs", which are compared one by one
MANIFEST_ORDER = ("format", "suite", "agent", "checkpoints_sha256", "nets_sha256", "code", "options", "jobs")
CRASHED_STATUS = "Failed - Simulation crashed"
PACKAGE_DIR = Path(__file__).resolve().parents[1]


class LedgerError(UserError):
    """A run folder that cannot be started, resumed or read."""


@dataclass(frozen=True)
class Job:
    """One route in one repetition; its record lands in ``RUN_DIR/group/simulation_results.json``.

    ``stage`` (JSON data, or None) is what the job process stages on the route (`studies.jobs`)."""

    id: str
    group: str
    repetition: int
    route: RouteJob
    stage: dict | None = None

    def to_json(self) -> dict[str, object]:
        data = {"id": self.id, "group": self.group, "repetition": self.repetition,
                "route": dataclasses.asdict(self.route)}
        return data if self.stage is None else {**data, "stage": self.stage}

    @classmethod
    def from_json(cls, data: dict) -> Job:
        route = dict(data["route"], edges=tuple(data["route"]["edges"]))
        return cls(data["id"], data["group"], data["repetition"], RouteJob(**route), data.get("stage"))


def job_id(group: str, route_id: str, repetition: int) -> str:
    return f"{group}/{route_id}/rep{repetition}"


def agent_from_json(data: dict) -> AgentSpec:
    """The AgentSpec of a manifest's "agent"."""
    return AgentSpec(**{**data, "checkpoint": None if data["checkpoint"] is None else Path(data["checkpoint"]),
                        "ensemble": tuple(map(Path, data["ensemble"]))})


def failed_record(route: RouteJob, status: str, route_length_m: float = 0.0) -> RouteRecord:
    """The record of a route that could not be driven: nothing completed, no infractions."""
    return RouteRecord(index=route.index, route_id=route.route_id, status=status, scores=route_scores(0.0, {}),
                       infractions={key: () for key in INFRACTION_KEYS}, duration_game_s=0.0,
                       duration_system_s=0.0, route_length_m=route_length_m)


# -------------------------------------------------------------------- manifest
def source_sha256(package_dir: Path = PACKAGE_DIR) -> str:
    """One hash of the package's source: the code revision that matters, with or without git."""
    digest = hashlib.sha256()
    for path in sorted(package_dir.rglob("*.py")):
        digest.update(path.relative_to(package_dir).as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()


def git_revision(package_dir: Path = PACKAGE_DIR) -> str | None:
    try:
        done = subprocess.run(["git", "-C", str(package_dir), "rev-parse", "HEAD"], capture_output=True, text=True,
                              timeout=10)
    except OSError:
        return None
    return done.stdout.strip() or None


def _canonical(data: object) -> str:
    return json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=False)


def build_manifest(suite_name: str, jobs: list[Job], agent: AgentSpec, repetitions: int, traffic_seeds: str,
                   infra_retries: int, command: str = "") -> dict[str, object]:
    """The manifest of a run of `jobs` by `agent` (hashes the checkpoints, nets and code), as plain JSON data."""
    checkpoints = [] if agent.name == "expert" else [agent.checkpoint or default_checkpoint(agent.name),
                                                      *agent.ensemble]
    nets = sorted({job.route.net for job in jobs})
    jobs_json = json.loads(_canonical([job.to_json() for job in jobs]))
    manifest = {
        "format": MANIFEST_FORMAT,
        "suite": {"name": suite_name, "sha256": hashlib.sha256(_canonical(jobs_json).encode()).hexdigest(),
                  "routes": len({(job.group, job.route.route_id) for job in jobs}), "repetitions": repetitions,
                  "traffic_seeds": traffic_seeds},
        "agent": dataclasses.asdict(agent),
        "checkpoints_sha256": [file_sha256(Path(path)) for path in checkpoints],
        "nets_sha256": {net: net_sha256(resolve_net(net)) for net in nets},
        "code": {"source_sha256": source_sha256(), "git_revision": git_revision()},
        "options": {"infra_retries": infra_retries},
        "jobs": jobs_json,
        "created_utc": _now(),
        "command": command,
    }
    return json.loads(json.dumps(manifest, default=str))  # paths as text, tuples as lists: as read back


def manifest_difference(old: object, new: object, where: str = "") -> str | None:
    """The first result-changing place where two manifests differ, as 'key: old then, new now', or None."""
    if where in NOT_COMPARED:
        return None
    if isinstance(old, dict) and isinstance(new, dict):
        order = {key: i for i, key in enumerate(MANIFEST_ORDER)}
        for key in sorted(set(old) | set(new), key=lambda k: (order.get(k, len(order)), k)):
            found = manifest_difference(old.get(key), new.get(key), f"{where}.{key}" if where else key)
            if found is not None:
                return found
        return None
    if isinstance(old, list) and isinstance(new, list) and len(old) == len(new):
        return next((found for i, (a, b) in enumerate(zip(old, new))
                     if (found := manifest_difference(a, b, f"{where}[{i}]")) is not None), None)
    if old == new:
        return None
    shown = [text if len(text := json.dumps(value)) <= 60 else text[:57] + "..." for value in (old, new)]
    return f"{where}: {shown[0]} then, {shown[1]} now"


def _now() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


# -------------------------------------------------------------------- ledger
@dataclass(frozen=True)
class Result:
    """A job's accepted result."""

    job: Job
    attempt: str
    record: RouteRecord
    crashed: bool  # the infrastructure retry budget ran out


class Ledger:
    """The jobs of a run and what happened to them; appends are fsynced and thread-safe.

    Executors drive it with `claim`, `finish` and `fail`; listeners see every accepted entry.
    """

    def __init__(self, run_dir: Path, manifest: dict) -> None:
        self.run_dir = Path(run_dir)
        self.manifest = manifest
        self.jobs = {job.id: job for job in map(Job.from_json, manifest["jobs"])}
        self.agent = agent_from_json(manifest["agent"])
        self.infra_retries = int(manifest["options"]["infra_retries"])
        self.results: dict[str, Result] = {}
        self._attempts: dict[str, tuple[str, str]] = {}  # attempt -> (job id, "open" | "failed" | "done")
        self._claims: dict[str, int] = {}
        self._failures: dict[str, int] = {}
        self._listeners: list[Callable[[dict], None]] = []
        self._lock = threading.RLock()
        self._stream = None

    # ---------------------------------------------------------------- opening
    @classmethod
    def start(cls, run_dir: Path, manifest: dict, resume: bool = False) -> Ledger:
        """A new run in `run_dir`, or with `resume` the stopped one there (which must have `manifest`)."""
        run_dir = Path(run_dir)
        manifest_path, ledger_path = run_dir / "manifest.json", run_dir / "ledger.jsonl"
        if resume:
            if not manifest_path.exists():
                raise LedgerError(f"{run_dir}: no run to resume (no manifest.json)")
            ledger = cls.open(run_dir)
            if (difference := manifest_difference(ledger.manifest, manifest)) is not None:
                raise LedgerError(f"{run_dir} holds a run with a different manifest ({difference}); "
                                  f"resume it with its own options or choose another --out")
            return ledger
        clashes = [p for p in (manifest_path, ledger_path) if p.exists()]
        clashes += [p for g in sorted({job["group"] for job in manifest["jobs"]})
                    if (p := run_dir / g / "simulation_results.json").exists()]
        if clashes:
            raise LedgerError(f"{run_dir} already holds results ({clashes[0].name}): continue that run with --resume, "
                              f"or choose another --out (nothing is deleted)")
        run_dir.mkdir(parents=True, exist_ok=True)
        write_json_atomic(manifest_path, manifest)
        ledger = cls(run_dir, manifest)
        ledger._open_stream(ledger_path, 0)
        return ledger

    @classmethod
    def open(cls, run_dir: Path) -> Ledger:
        """The run in `run_dir` as its manifest and ledger say (a torn last ledger line is dropped)."""
        run_dir = Path(run_dir)
        try:
            manifest = json.loads((run_dir / "manifest.json").read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError) as error:
            raise LedgerError(f"{run_dir / 'manifest.json'}: cannot read the run manifest ({error})") from error
        if not isinstance(manifest, dict) or manifest.get("format") != MANIFEST_FORMAT:
            raise LedgerError(f"{run_dir / 'manifest.json'}: not a {MANIFEST_FORMAT!r}")
        ledger = cls(run_dir, manifest)
        path = run_dir / "ledger.jsonl"
        data = path.read_bytes() if path.exists() else b""
        good_bytes = 0
        for number, line in enumerate(data.splitlines(keepends=True), start=1):
            try:
                if not line.endswith(b"\n"):
                    raise ValueError("torn")
                entry = json.loads(line)
            except ValueError:
                if good_bytes + len(line) == len(data):  # the last line, cut by a crash while it was written
                    break
                raise LedgerError(f"{path}:{number}: not a JSON line") from None
            if not ledger._apply(entry):
                raise LedgerError(f"{path}:{number}: an entry the ledger would have rejected: {line[:80]!r}")
            good_bytes += len(line)
        ledger._open_stream(path, good_bytes)
        return ledger

    def _open_stream(self, path: Path, good_bytes: int) -> None:
        self._stream = open(path, "ab")
        self._stream.truncate(good_bytes)  # drop a torn last line so the next entry starts on its own line
        _fsync_dir(path.parent)

    def close(self) -> None:
        if self._stream is not None:
            self._stream.close()
            self._stream = None

    def subscribe(self, listener: Callable[[dict], None]) -> None:
        """Call `listener(entry)` after every accepted entry."""
        self._listeners.append(listener)

    # ---------------------------------------------------------------- state
    def pending(self) -> list[Job]:
        """The jobs without a result, in manifest order."""
        return [job for job_id, job in self.jobs.items() if job_id not in self.results]

    @property
    def total(self) -> int:
        return len(self.jobs)

    def infra_failures(self, job_id: str) -> int:
        return self._failures.get(job_id, 0)

    # ---------------------------------------------------------------- the protocol
    def claim(self, job_id: str, worker: str) -> str:
        """Hand out a new attempt at a pending job; returns its id."""
        with self._lock:
            if job_id not in self.jobs or job_id in self.results:
                raise LedgerError(f"job {job_id} is not pending")
            attempt = f"{job_id}/attempt{self._claims.get(job_id, 0) + 1}"
            self._append({"kind": "claim", "job": job_id, "attempt": attempt, "worker": worker})
            return attempt

    def finish(self, job_id: str, attempt: str, record: RouteRecord) -> bool:
        """Record a job's result; False (nothing recorded) for a job already done or a stale attempt."""
        route = self.jobs[job_id].route if job_id in self.jobs else None
        if route is not None and (record.index, record.route_id) != (route.index, route.route_id):
            raise LedgerError(f"job {job_id}: a record of route {record.route_id} index {record.index}")
        with self._lock:
            return self._append({"kind": "result", "job": job_id, "attempt": attempt,
                                 "record": record_to_json(record), "crashed": False})

    def fail(self, job_id: str, attempt: str, reason: str) -> bool:
        """Record that an attempt's worker died; the last failure the budget allows records the job as
        crashed (in the same entry). False for an attempt that is not open (failed, finished or unknown)."""
        with self._lock:
            if self.infra_failures(job_id) < self.infra_retries:
                return self._append({"kind": "infra_failure", "job": job_id, "attempt": attempt, "reason": reason})
            record = failed_record(self.jobs[job_id].route, CRASHED_STATUS) if job_id in self.jobs else None
            return record is not None and self._append({
                "kind": "result", "job": job_id, "attempt": attempt, "record": record_to_json(record),
                "crashed": True, "reason": reason})

    def _append(self, entry: dict) -> bool:
        entry = {**entry, "time_utc": _now()}
        if not self._check(entry):
            return False
        line = (_canonical(entry) + "\n").encode()
        self._stream.write(line)
        self._stream.flush()
        os.fsync(self._stream.fileno())
        self._apply(entry)
        for listener in self._listeners:
            listener(entry)
        return True

    def _check(self, entry: dict) -> bool:
        """Whether `entry` is acceptable in the current state."""
        job_id, attempt, kind = entry.get("job"), entry.get("attempt"), entry.get("kind")
        if job_id not in self.jobs or job_id in self.results:
            return False
        if kind == "claim":
            return attempt not in self._attempts
        if self._attempts.get(attempt) != (job_id, "open"):
            return False
        if kind == "infra_failure" or (kind == "result" and entry.get("crashed")):
            return (self.infra_failures(job_id) < self.infra_retries) == (kind == "infra_failure")
        return kind == "result"

    def _apply(self, entry: dict) -> bool:
        """Update the state with an entry; False if it is not acceptable."""
        if not self._check(entry):
            return False
        job_id, attempt, kind = entry["job"], entry["attempt"], entry["kind"]
        if kind == "claim":
            self._claims[job_id] = self._claims.get(job_id, 0) + 1
            self._attempts[attempt] = (job_id, "open")
        elif kind == "infra_failure":
            self._failures[job_id] = self._failures.get(job_id, 0) + 1
            self._attempts[attempt] = (job_id, "failed")
        else:
            self._attempts[attempt] = (job_id, "done")
            self._failures[job_id] = self._failures.get(job_id, 0) + bool(entry["crashed"])
            record = record_from_json(entry["record"], f"ledger: job {job_id}")
            self.results[job_id] = Result(self.jobs[job_id], attempt, record, bool(entry["crashed"]))
        return True


def _fsync_dir(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


# -------------------------------------------------------------------- derived files
def write_results_files(ledger: Ledger, stopped: bool = False) -> dict[str, Path]:
    """Derive each group's leaderboard ``simulation_results.json`` from the ledger, atomically; by group."""
    by_group: dict[str, list[Job]] = {}
    for job in ledger.jobs.values():
        by_group.setdefault(job.group, []).append(job)
    paths = {}
    for group, jobs in by_group.items():
        records = tuple(sorted((ledger.results[job.id].record for job in jobs if job.id in ledger.results),
                               key=lambda record: record.index))
        paths[group] = ledger.run_dir / group / "simulation_results.json"
        write_results(paths[group], Results(total_routes=len(jobs), records=records, stopped=stopped))
    return paths
