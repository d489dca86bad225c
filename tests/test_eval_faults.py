"""`eval` under faults, with real processes and real SUMO: stopped by Ctrl-C and by SIGKILL of the
parent, then resumed; a worker SIGKILLed mid-route; a route that raises. Short routes, the expert."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from metdrive_sumo.agents.registry import AgentSpec
from metdrive_sumo.evaluation.ledger import Ledger, build_manifest
from metdrive_sumo.evaluation.pool import LocalPool
from metdrive_sumo.evaluation.runner import RouteJob
from metdrive_sumo.evaluation.suite import TRAFFIC_SEED_RULE, suite_jobs

# seed 2's route is the longest by far, so it is mid-route when seed 1's ends, even on a busy machine
SUITE = "traffic = 'light'\n" + "".join(f"[[route]]\nnet = 'town02'\nseed = {seed}\nlength_m = {length_m}\n"
                                        for seed, length_m in ((1, 150.0), (2, 1000.0), (3, 150.0)))
JOBS = 3
# `metdrive-sumo eval`, run from -c: a worker process then imports only what it needs, not the CLI's
# main module again (its imports cost a few seconds per worker)
EVAL = [sys.executable, "-c", "import sys; from metdrive_sumo.cli import main; sys.exit(main())", "eval"]


def start_eval(folder: Path, *extra: str) -> subprocess.Popen[str]:
    (folder / "suite.toml").write_text(SUITE)
    return subprocess.Popen([*EVAL, "--scenario", "suite.toml",
                             "--agent", "expert", "--workers", "2", "--out", "run", *extra], cwd=folder,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))  # Ctrl-C on


def finish(process: subprocess.Popen[str]) -> tuple[int, str]:
    out, err = process.communicate(timeout=300)
    return process.returncode, out + err


def entries(folder: Path) -> list[dict]:
    path = folder / "run" / "ledger.jsonl"
    text = path.read_text() if path.exists() else ""
    return [json.loads(line) for line in text.splitlines(keepends=True) if line.endswith("\n")]


def finished(folder: Path) -> list[str]:
    return [e["job"] for e in entries(folder) if e["kind"] == "result"]


def in_flight(folder: Path) -> dict[str, int]:
    """Job -> worker pid of every claimed attempt that has no result or failure."""
    claims = {e["attempt"]: e for e in entries(folder) if e["kind"] == "claim"}
    for e in entries(folder):
        if e["kind"] != "claim":
            claims.pop(e["attempt"], None)
    return {e["job"]: int(e["worker"].rsplit(":", 1)[1]) for e in claims.values()}


def wait_until(condition, process: subprocess.Popen[str], timeout_s: float = 240.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        assert process.poll() is None, finish(process)[1]
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.05)


def records(folder: Path) -> list[dict]:
    """The leaderboard records, without the wall-clock fields."""
    data = json.loads((folder / "run" / "suite" / "simulation_results.json").read_text())
    for record in data["_checkpoint"]["records"]:
        record["meta"].pop("duration_system")
        record.pop("timestamp", None)
    return data["_checkpoint"]["records"]


def is_gone(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/status").read_text().split("State:")[1].split()[0] in ("Z", "X")
    except (FileNotFoundError, IndexError):
        return True


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory: pytest.TempPathFactory) -> list[dict]:
    folder = tmp_path_factory.mktemp("uninterrupted")
    code, output = finish(start_eval(folder))
    assert code == 0, output
    assert len(finished(folder)) == JOBS
    return records(folder)


def test_stopped_by_ctrl_c_and_by_sigkill_then_resumed_equals_an_uninterrupted_run(
        tmp_path: Path, uninterrupted: list[dict]) -> None:
    process = start_eval(tmp_path)
    wait_until(lambda: finished(tmp_path), process)
    os.killpg(process.pid, signal.SIGINT)  # Ctrl-C: the whole process group gets it
    code, output = finish(process)
    done_at_stop = finished(tmp_path)
    assert code == 130, output
    assert f"stopped: {len(done_at_stop)} of {JOBS} jobs done" in output and len(done_at_stop) < JOBS
    stopped = json.loads((tmp_path / "run" / "suite" / "simulation_results.json").read_text())
    assert stopped["_checkpoint"]["progress"] == [len(done_at_stop), JOBS]
    assert stopped["entry_status"] == "Finished with missing data"

    process = start_eval(tmp_path, "--resume")
    wait_until(lambda: len(finished(tmp_path)) > len(done_at_stop), process)
    process.kill()  # SIGKILL of the parent alone
    process.wait()
    done_at_kill = finished(tmp_path)

    code, output = finish(start_eval(tmp_path, "--resume"))
    assert code == 0, output
    assert f"resuming run: {len(done_at_kill)} of {JOBS} jobs done" in output
    log = entries(tmp_path)
    results = [e["job"] for e in log if e["kind"] == "result"]
    assert sorted(results) == sorted(set(results)) and len(results) == JOBS  # one result per job
    for job in results:  # nothing that finished was claimed again
        done_at = next(i for i, e in enumerate(log) if e["kind"] == "result" and e["job"] == job)
        assert not [e for e in log[done_at:] if e["kind"] == "claim" and e["job"] == job]
    assert records(tmp_path) == uninterrupted


def test_a_worker_killed_mid_route_is_retried_and_every_job_has_one_record(
        tmp_path: Path, uninterrupted: list[dict]) -> None:
    process = start_eval(tmp_path)
    wait_until(lambda: finished(tmp_path), process)
    job, pid = next(iter(in_flight(tmp_path).items()))
    os.kill(pid, signal.SIGKILL)
    code, output = finish(process)
    assert code == 0, output
    assert "worker killed by SIGKILL" in output
    log = entries(tmp_path)
    assert [(e["job"], e["reason"]) for e in log if e["kind"] == "infra_failure"] == \
        [(job, "worker killed by SIGKILL")]
    assert sorted(e["job"] for e in log if e["kind"] == "result") == sorted({e["job"] for e in log})
    assert len([e for e in log if e["kind"] == "result"]) == JOBS
    assert records(tmp_path) == uninterrupted  # the retried route too


def test_workers_die_with_a_killed_parent(tmp_path: Path) -> None:
    script = """from pathlib import Path
from metdrive_sumo.agents.registry import AgentSpec
from metdrive_sumo.evaluation.ledger import Ledger, build_manifest
from metdrive_sumo.evaluation.pool import LocalPool
from metdrive_sumo.evaluation.runner import RouteJob
from metdrive_sumo.evaluation.suite import TRAFFIC_SEED_RULE, suite_jobs
jobs = suite_jobs([RouteJob(net="town02", seed=1, route_length_m=1000.0)], lambda route: "long")
LocalPool(1).run(Ledger.start(Path("run"), build_manifest("long", jobs, AgentSpec("expert"), 1, TRAFFIC_SEED_RULE, 2)))
"""
    process = subprocess.Popen([sys.executable, "-c", script], cwd=tmp_path)
    wait_until(lambda: in_flight(tmp_path), process)
    (pid,) = in_flight(tmp_path).values()
    wait_until(lambda: is_gone(pid) or "libsumo" in Path(f"/proc/{pid}/maps").read_text(), process)  # started
    process.kill()  # a route of 1 km in dense traffic has most of a minute to go
    process.wait()
    deadline = time.monotonic() + 3
    while not is_gone(pid) and time.monotonic() < deadline:
        time.sleep(0.05)
    try:
        assert is_gone(pid), "the worker outlived its parent"
    finally:
        if not is_gone(pid):
            os.kill(pid, signal.SIGKILL)


def test_a_route_that_raises_is_its_own_record_and_the_others_still_run(tmp_path: Path) -> None:
    good = RouteJob(net="town02", seed=1, route_id="good", route_length_m=150.0, traffic="light")
    bad = RouteJob(net="town02", seed=2, route_id="bad", edges=("no_such_edge",), traffic="light")
    jobs = suite_jobs([bad, good], lambda route: "suite")
    ledger = Ledger.start(tmp_path, build_manifest("raises", jobs, AgentSpec("expert"), 1, TRAFFIC_SEED_RULE, 2))
    LocalPool(workers=2).run(ledger)
    by_route = {result.record.route_id: result for result in ledger.results.values()}
    assert by_route["good"].record.status == "Completed"
    assert by_route["bad"].record.status.startswith("Failed - Simulation crashed (RouteError: ")
    assert "no_such_edge" in by_route["bad"].record.status and not by_route["bad"].crashed
    assert all(ledger.infra_failures(job.id) == 0 for job in jobs)
