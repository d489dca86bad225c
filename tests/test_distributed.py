"""Distributed evaluation with real processes, real zenoh and real SUMO: on loopback, a worker SIGKILLed
or SIGSTOPped mid-route, a job stalled in its start-up, a coordinator killed and resumed, a stale
attempt's result rejected, a worker with another checkpoint refused, and the liveliness behaviour the
protocol relies on; across three network namespaces (`distributed.netns`, root only), a worker cut off
mid-job. Short routes, light traffic, the expert; each test on its own port."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

import pytest
import zenoh

from metdrive_sumo.agents.registry import default_checkpoint
from metdrive_sumo.distributed import keys
from metdrive_sumo.distributed.netns import NamespaceLan, NetnsError
from metdrive_sumo.evaluation.ledger import Job, failed_record
from metdrive_sumo.evaluation.results import record_to_json

CLI = [sys.executable, "-c", "import sys; from metdrive_sumo.cli import main; sys.exit(main())"]
WAIT_S = 240.0


def suite(folder: Path, seeds: tuple[int, ...], length_m: float = 150.0) -> None:
    (folder / "suite.toml").write_text("traffic = 'light'\n" + "".join(
        f"[[route]]\nnet = 'town02'\nseed = {seed}\nlength_m = {length_m}\n" for seed in seeds))


def start(folder: Path, *args: str) -> subprocess.Popen[str]:
    return subprocess.Popen([*CLI, *args], cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            start_new_session=True)


def coordinator(folder: Path, port: int, *extra: str) -> subprocess.Popen[str]:
    return start(folder, "coordinator", "--scenario", "suite.toml", "--agent", "expert", "--out", "run",
                 "--listen", f"tcp/127.0.0.1:{port}", *extra)


def worker(folder: Path, port: int, name: str) -> subprocess.Popen[str]:
    return start(folder, "worker", "--connect", f"tcp/127.0.0.1:{port}", "--spool", f"spool-{name}")


def finish(process: subprocess.Popen[str], timeout_s: float = WAIT_S) -> tuple[int, str]:
    out, _ = process.communicate(timeout=timeout_s)
    return process.returncode, out


def entries(folder: Path) -> list[dict]:
    path = folder / "run" / "ledger.jsonl"
    text = path.read_text() if path.exists() else ""
    return [json.loads(line) for line in text.splitlines(keepends=True) if line.endswith("\n")]


def wait_for(condition, timeout_s: float = WAIT_S) -> None:
    deadline_s = time.monotonic() + timeout_s
    while not condition():
        assert time.monotonic() < deadline_s, "timed out"
        time.sleep(0.2)


def claimed_by(folder: Path, process: subprocess.Popen[str]) -> list[dict]:
    return [e for e in entries(folder) if e["kind"] == "claim" and e["worker"].endswith(f"-{process.pid}")]


def kill_all(*processes: subprocess.Popen[str]) -> None:
    for process in processes:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
            process.communicate(timeout=30)


def one_record_per_job(folder: Path, jobs: int) -> list[dict]:
    results = [e for e in entries(folder) if e["kind"] == "result"]
    assert sorted(Counter(e["job"] for e in results).values()) == [1] * jobs
    assert not any(e["crashed"] for e in results)
    return results


def client(port: int) -> zenoh.Session:
    return zenoh.open(keys.zenoh_config(connect=f"tcp/127.0.0.1:{port}"))


def next_sample(handler: zenoh.Handler, timeout_s: float) -> zenoh.Sample | None:
    deadline_s = time.monotonic() + timeout_s
    while (sample := handler.try_recv()) is None and time.monotonic() < deadline_s:
        time.sleep(0.01)
    return sample


def test_a_sigkilled_process_liveliness_token_vanishes_for_a_subscriber():
    holder = subprocess.Popen([sys.executable, "-c", (
        "import time, zenoh; from metdrive_sumo.distributed import keys\n"
        "s = zenoh.open(keys.zenoh_config(listen='tcp/127.0.0.1:17510'))\n"
        "token = s.liveliness().declare_token('metdrive/test/attempt/t1'); print('up', flush=True); time.sleep(120)")],
        stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "up"
        with client(17510) as session:
            seen = session.liveliness().declare_subscriber("metdrive/test/attempt/*", history=True)
            first = next_sample(seen, 30.0)
            assert first is not None and first.kind == zenoh.SampleKind.PUT and str(first.key_expr) == "metdrive/test/attempt/t1"
            holder.kill()
            gone = next_sample(seen, 5.0)
            assert gone is not None and gone.kind == zenoh.SampleKind.DELETE
    finally:
        holder.kill()
        holder.wait(timeout=10)


def test_three_workers_one_sigkilled_mid_route_give_one_record_per_job(tmp_path):
    suite(tmp_path, (1, 2, 3, 4), length_m=1000.0)  # a job takes over 2 s even on an idle machine
    coord = coordinator(tmp_path, 17511)
    workers = [worker(tmp_path, 17511, name) for name in "abc"]
    try:
        victim = workers[0]
        wait_for(lambda: claimed_by(tmp_path, victim))
        time.sleep(0.5)  # loading or early in the route, never done: the job is lost either way
        victim_job = claimed_by(tmp_path, victim)[-1]["job"]
        os.killpg(victim.pid, signal.SIGKILL)
        watch = finish(start(tmp_path, "watch", "--connect", "tcp/127.0.0.1:17511", "--once"), 120)
        code, out = finish(coord)
        assert code == 0, out
        one_record_per_job(tmp_path, 4)
        failures = [e for e in entries(tmp_path) if e["kind"] == "infra_failure"]
        assert [(e["job"], "liveliness" in e["reason"]) for e in failures] == [(victim_job, True)]
        assert watch[0] == 0 and "workers" in watch[1], watch[1]
        for other in workers[1:]:
            assert finish(other, 60)[0] == 0
    finally:
        kill_all(coord, *workers)


def test_a_sigstopped_worker_loses_its_job_after_the_lease(tmp_path):
    suite(tmp_path, (2,))
    coord = coordinator(tmp_path, 17512, "--lease-s", "4")
    hung = worker(tmp_path, 17512, "hung")
    other = None
    try:
        wait_for(lambda: claimed_by(tmp_path, hung))
        os.killpg(hung.pid, signal.SIGSTOP)
        other = worker(tmp_path, 17512, "other")
        code, out = finish(coord)
        assert code == 0, out
        results = one_record_per_job(tmp_path, 1)
        failures = [e for e in entries(tmp_path) if e["kind"] == "infra_failure"]
        assert len(failures) == 1 and "lease" in failures[0]["reason"]
        assert results[0]["attempt"] != failures[0]["attempt"]
        assert results[0]["attempt"] not in {c["attempt"] for c in claimed_by(tmp_path, hung)}
    finally:
        if hung.poll() is None:
            os.killpg(hung.pid, signal.SIGCONT)
        kill_all(coord, hung, *([other] if other else []))


def test_a_stale_attempts_result_is_rejected_and_the_first_result_wins(tmp_path):
    suite(tmp_path, (1,))
    coord = coordinator(tmp_path, 17513, "--lease-s", "3")
    try:
        with client(17513) as session:
            info = None
            while info is None:
                replies = [r for r in session.get(keys.key("*", "run"), timeout=2.0) if r.ok is not None]
                info = keys.decode(replies[0].ok.payload) if replies else None
                assert coord.poll() is None
            run = info["run"]
            as_worker = session.liveliness().declare_token(keys.key(run, "worker", "test"))  # served until it leaves
            claim = keys.query(session, keys.key(run, "claim"), {"worker": "test"})
            job = Job.from_json(claim["job"])
            record = record_to_json(failed_record(job.route, "Failed - Agent crashed (test)"))
            wait_for(lambda: any(e["kind"] == "infra_failure" for e in entries(tmp_path)), 30)  # the lease ran out
            stale = {"job": job.id, "attempt": claim["attempt"], "record": record}
            assert keys.query(session, keys.key(run, "result"), stale) == {"status": "rejected"}
            fresh = keys.query(session, keys.key(run, "claim"), {"worker": "test"})
            assert fresh["attempt"] != claim["attempt"]
            answer = {"job": job.id, "attempt": fresh["attempt"], "record": record}
            assert keys.query(session, keys.key(run, "result"), answer) == {"status": "accepted"}
            assert keys.query(session, keys.key(run, "result"), answer) == {"status": "rejected"}
            assert keys.query(session, keys.key(run, "claim"), {"worker": "test"}) == {"done": True}
            assert keys.query(session, keys.key("other-run", "claim"), {"worker": "test"}, 0.5) is None
            as_worker.undeclare()  # the coordinator leaves once its workers have
        code, out = finish(coord)
        assert code == 0, out
        assert [e["attempt"] for e in entries(tmp_path) if e["kind"] == "result"] == [fresh["attempt"]]
    finally:
        kill_all(coord)


def test_a_resumed_coordinator_reruns_no_finished_job(tmp_path):
    suite(tmp_path, (1, 3, 4))
    coord = coordinator(tmp_path, 17514)
    work = worker(tmp_path, 17514, "a")
    resumed = None
    try:
        wait_for(lambda: any(e["kind"] == "result" for e in entries(tmp_path)))
        os.killpg(coord.pid, signal.SIGKILL)
        coord.communicate(timeout=30)
        done_before = {e["job"] for e in entries(tmp_path) if e["kind"] == "result"}
        resumed = coordinator(tmp_path, 17514, "--resume")
        code, out = finish(resumed)
        assert code == 0, out
        assert "resuming" in out
        one_record_per_job(tmp_path, 3)
        claims = Counter(e["job"] for e in entries(tmp_path) if e["kind"] == "claim")
        assert all(claims[job] == 1 for job in done_before)
        assert finish(work, 60)[0] == 0
    finally:
        kill_all(coord, work, *([resumed] if resumed else []))


def test_a_worker_with_another_checkpoint_refuses_the_run(tmp_path):
    here, there = tmp_path / "coordinator", tmp_path / "worker"
    for folder in (here, there):
        folder.mkdir()
        shutil.copyfile(default_checkpoint("metdrive"), folder / "model.pt")
    with open(there / "model.pt", "ab") as stream:
        stream.write(b"\0")
    suite(here, (1,))
    coord = start(here, "coordinator", "--scenario", "suite.toml", "--checkpoint", "model.pt", "--out", "run",
                  "--listen", "tcp/127.0.0.1:17515")
    try:
        code, out = finish(worker(there, 17515, "a"))
        assert code == 2
        assert "error: run" in out and "checkpoint model.pt here has SHA-256" in out, out
        assert not [e for e in entries(here) if e["kind"] == "claim"]
    finally:
        kill_all(coord)


def test_an_expert_job_process_loads_no_torch():
    # a job process spawned by the `metdrive-sumo` script imports the script's modules (metdrive_sumo.cli) again
    done = subprocess.run([sys.executable, "-c", (
        "import sys, metdrive_sumo.cli\n"
        "from metdrive_sumo.agents.registry import AgentSpec\n"
        "from metdrive_sumo.evaluation.pool import drive\n"
        "from metdrive_sumo.evaluation.runner import RouteJob\n"
        "record = drive(RouteJob('town02', seed=1, route_length_m=100.0, traffic='light'), AgentSpec('expert'))\n"
        "print(record.status, 'torch' in sys.modules)")], capture_output=True, text=True, timeout=120)
    assert done.stdout.split() == ["Completed", "False"], done.stdout + done.stderr


def job_process(worker_process: subprocess.Popen[str]) -> int | None:
    """The pid of a worker's job process (its child started by multiprocessing), if it runs one."""
    for children in Path(f"/proc/{worker_process.pid}/task").glob("*/children"):
        for pid in children.read_text().split():
            try:
                if b"spawn_main" in Path(f"/proc/{pid}/cmdline").read_bytes():
                    return int(pid)
            except OSError:
                continue
    return None


def test_a_job_stalled_before_its_first_live_sample_keeps_its_lease(tmp_path):
    suite(tmp_path, (2,))
    coord = coordinator(tmp_path, 17516, "--lease-s", "5")
    work = worker(tmp_path, 17516, "slow")
    try:
        with client(17516) as session:
            samples = session.declare_subscriber(keys.key("*", "live", "**"), zenoh.handlers.FifoChannel(1024))
            wait_for(lambda: job_process(work) is not None)
            stalled = job_process(work)
            os.kill(stalled, signal.SIGSTOP)  # still importing: no live sample yet
            time.sleep(8.0)  # longer than the lease
            assert samples.try_recv() is None
            os.kill(stalled, signal.SIGCONT)
            code, out = finish(coord)
            assert code == 0, out
            assert samples.try_recv() is not None
        code, out = finish(work, 60)
        assert code == 0, out
        assert not [e for e in entries(tmp_path) if e["kind"] == "infra_failure"], out
        results = one_record_per_job(tmp_path, 1)
        assert [e["attempt"] for e in entries(tmp_path) if e["kind"] == "claim"] == [results[0]["attempt"]]
    finally:
        kill_all(coord, work)


@pytest.fixture
def lan():
    try:
        network = NamespaceLan(hosts=3)
    except NetnsError as error:
        pytest.skip(f"no network namespaces here: {error}")
    with network:
        yield network


def test_a_worker_cut_off_mid_job_loses_it_to_another_and_rejoins(tmp_path, lan):
    suite(tmp_path, (1, 2), length_m=300.0)
    endpoint = f"tcp/{lan.address(0)}:17530"

    def on(host: int, *args: str, log: Path | None = None) -> subprocess.Popen[str]:
        out = open(log, "w") if log else subprocess.PIPE  # noqa: SIM115 (the child holds it)
        return subprocess.Popen(lan.command(host, [*CLI, *args]), cwd=tmp_path, stdout=out,
                                stderr=subprocess.STDOUT, text=True, start_new_session=True)
    coord = on(0, "coordinator", "--scenario", "suite.toml", "--agent", "expert", "--out", "run", "--listen", endpoint,
               "--lease-s", "4")
    log = tmp_path / "cut-off.log"
    cut_off = on(1, "worker", "--connect", endpoint, "--spool", "spool-1", log=log)
    other = None
    try:
        # its first job done over the LAN, its second one's process just started: cut it off mid-job
        wait_for(lambda: log.read_text().count(": started") == 2, 120)
        lan.cut(1)
        other = on(2, "worker", "--connect", endpoint, "--spool", "spool-2")
        wait_for(lambda: claimed_by(tmp_path, other), 120)  # after the cut-off attempt's lease ran out
        lan.restore(1)
        code, out = finish(coord, 120)
        assert code == 0, out
        results = {e["job"]: e for e in one_record_per_job(tmp_path, 2)}
        first, second = (claim["attempt"] for claim in claimed_by(tmp_path, cut_off))
        failures = [e for e in entries(tmp_path) if e["kind"] == "infra_failure"]
        assert [(e["attempt"], "lease" in e["reason"]) for e in failures] == [(second, True)]
        assert results[first.rsplit("/", 1)[0]]["attempt"] == first
        assert results[second.rsplit("/", 1)[0]]["attempt"] == claimed_by(tmp_path, other)[0]["attempt"]
        assert cut_off.wait(60) == 0, log.read_text()  # back on the LAN, it learns its attempt is stale, the run done
        out = log.read_text()
        assert f"{second}: lease lost, job dropped" in out or f"{second}: result rejected" in out, out
    finally:
        kill_all(coord, cut_off, *([other] if other else []))
