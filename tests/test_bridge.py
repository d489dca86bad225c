"""`watch --foxglove` as a user sees it: a real coordinator, worker and watcher on loopback (real zenoh,
real SUMO, a short town02 route, the expert) and a real Foxglove WebSocket client; and a job nobody
watches renders and sends no frame."""

from __future__ import annotations

import os
import re
import queue
import signal
import socket
import subprocess
import sys
import threading
from pathlib import Path

import zenoh

from foxglove_client import receive
from metdrive_sumo.data.topics import CAMERA, EGO, LIDAR
from metdrive_sumo.distributed import keys
from metdrive_sumo.evaluation.ledger import Ledger
from metdrive_sumo.evaluation.pool import drive
from metdrive_sumo.evaluation.results import record_to_json

CLI = [sys.executable, "-X", "faulthandler", "-c", "import sys; from metdrive_sumo.cli import main; sys.exit(main())"]
WAIT_S = 240.0


def start(folder: Path, *args: str) -> subprocess.Popen[str]:
    return subprocess.Popen([*CLI, *args], cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            start_new_session=True,  # Ctrl-C on, even where pytest runs as a background job
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))


def run_of_one_route(folder: Path, port: int, seed: int) -> subprocess.Popen[str]:
    """A coordinator serving one 150 m town02 route in light traffic to the expert."""
    (folder / "suite.toml").write_text(f"traffic = 'light'\n[[route]]\nnet = 'town02'\nseed = {seed}\nlength_m = 150\n")
    return start(folder, "coordinator", "--scenario", "suite.toml", "--agent", "expert", "--out", "run",
                 "--listen", f"tcp/127.0.0.1:{port}")


def worker(folder: Path, port: int) -> subprocess.Popen[str]:
    return start(folder, "worker", "--connect", f"tcp/127.0.0.1:{port}", "--spool", "spool", "--frames-hz", "5")


class Lines:
    """The lines a process prints, read as they come (a thread drains its stdout)."""

    def __init__(self, process: subprocess.Popen[str]) -> None:
        self.queue: queue.Queue[str] = queue.Queue()
        self.thread = threading.Thread(target=lambda: [self.queue.put(line) for line in process.stdout], daemon=True)
        self.thread.start()

    def next(self, timeout_s: float = WAIT_S) -> str:
        return self.queue.get(timeout=timeout_s).rstrip("\n")

    def rest(self) -> list[str]:
        self.thread.join(timeout=60)
        return [line.rstrip("\n") for line in list(self.queue.queue)]


def finish(process: subprocess.Popen[str], timeout_s: float = WAIT_S) -> tuple[int, str]:
    out, _ = process.communicate(timeout=timeout_s)
    return process.returncode, out


def kill_all(*processes: subprocess.Popen[str]) -> None:
    for process in processes:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
            process.communicate(timeout=30)


def without_timing(record: dict) -> dict:
    return {key: value if key != "meta" else {**value, "duration_system": None} for key, value in record.items()
            if key != "timestamp"}


def frames_sent(worker_output: str) -> list[int]:
    return [int(n) for n in re.findall(r"(\d+) frames sent to watchers", worker_output)]


def test_watch_foxglove_serves_a_workers_job_and_changes_no_record(tmp_path: Path) -> None:
    coordinator = run_of_one_route(tmp_path, 17521, seed=4)
    watcher = start(tmp_path, "watch", "--connect", "tcp/127.0.0.1:17521", "--foxglove", "--foxglove-port", "0")
    work = None
    lines = Lines(watcher)
    try:
        first = lines.next()
        assert first.startswith("foxglove: open foxglove://open?ds=foxglove-websocket&ds.url=ws://127.0.0.1:"), first
        url = first.split()[-1]
        work = worker(tmp_path, 17521)
        channels, counts = receive(url, {CAMERA, LIDAR, EGO}, timeout_s=WAIT_S)
        assert all(counts.get(topic, 0) >= 1 for topic in (CAMERA, LIDAR, EGO)), counts
        assert channels[CAMERA]["schemaName"] == "foxglove.CompressedImage" and channels[CAMERA]["encoding"] == \
            "protobuf" and channels[EGO]["schemaName"] == "metdrive.EgoState", channels
        assert [lines.next() for _ in range(3)] == [
            "waiting for a job", f"watching job suite/0/rep0 on worker {socket_name(work)} (run {run_id(tmp_path)})",
            "job suite/0/rep0 finished"]
        code, out = finish(coordinator)
        assert code == 0, out
        code, out = finish(work, 60)
        assert code == 0 and len(sent := frames_sent(out)) == 1 and sent[0] >= counts[CAMERA], out
        os.killpg(watcher.pid, signal.SIGINT)
        try:
            watcher.wait(timeout=WAIT_S)
        except subprocess.TimeoutExpired:
            os.kill(watcher.pid, signal.SIGABRT)  # faulthandler: where it hangs
        assert watcher.wait(30) == 0 and lines.rest()[-1] == "stopped", lines.rest()

        ledger = Ledger.open(tmp_path / "run")
        (job_id, result), = ledger.results.items()
        unwatched = drive(ledger.jobs[job_id].route, ledger.agent)
        assert without_timing(record_to_json(result.record)) == without_timing(record_to_json(unwatched))
    finally:
        kill_all(coordinator, watcher, *([work] if work else []))


def socket_name(process: subprocess.Popen[str]) -> str:
    """The name a worker process goes by."""
    return keys.key("x", f"{socket.gethostname()}-{process.pid}").rsplit("/", 1)[-1]


def run_id(folder: Path) -> str:
    return keys.run_id(Ledger.open(folder / "run").manifest)


def test_a_job_nobody_watches_sends_no_frame_and_a_job_not_running_is_one_error_line(tmp_path: Path) -> None:
    coordinator = run_of_one_route(tmp_path, 17522, seed=5)
    work = None
    try:
        with zenoh.open(keys.zenoh_config(connect="tcp/127.0.0.1:17522")) as session:
            tokens = session.liveliness().declare_subscriber(keys.key("*", "frames", "**"))
            code, out = finish(start(tmp_path, "watch", "--connect", "tcp/127.0.0.1:17522", "--foxglove",
                                     "--job", "suite/9/rep0"))
            assert code == 2 and out.splitlines() == [
                "error: job suite/9/rep0 is not running on any worker (running now: none)"], out
            work = worker(tmp_path, 17522)
            code, out = finish(coordinator)
            assert code == 0, out
            code, out = finish(work, 60)
            assert code == 0 and frames_sent(out) == [0], out
            seen = []
            while (change := tokens.try_recv()) is not None:
                seen.append((change.kind, keys.frames_of(change.key_expr)[1:]))
            held = (socket_name(work), "suite/0/rep0")
            assert seen == [(zenoh.SampleKind.PUT, held), (zenoh.SampleKind.DELETE, held)], seen
    finally:
        kill_all(coordinator, *([work] if work else []))
