"""Distributed evaluation on loopback: the SIGKILL loop, 1 against 2 workers, and the protocol's cost.

    nice -n 10 python bench/bench_distributed.py --trials 10 --out DATA_DIR/bench-distributed

1. A run of the suite by ``eval --workers 1`` (the bare cost) and by a coordinator with one worker:
   their wall-time ratio is the protocol's cost (claims, leases, live samples, acknowledged results).
2. The same suite with two workers: the speed-up over one worker.
3. `--trials` runs with two workers where one is SIGKILLed two seconds after its first claim: each must
   end with exactly one record per job, equal (status, scores, infractions) to the run without kills.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

CLI = [sys.executable, "-c", "import sys; from metdrive_sumo.cli import main; sys.exit(main())"]
TIMEOUT_S = 900


def write_suite(folder: Path, seeds: list[int], length_m: float) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "suite.toml").write_text("traffic = 'light'\n" + "".join(
        f"[[route]]\nnet = 'town02'\nseed = {seed}\nlength_m = {length_m}\n" for seed in seeds))


def start(folder: Path, *args: str) -> subprocess.Popen[str]:
    return subprocess.Popen([*CLI, *args], cwd=folder, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)


def records(folder: Path) -> dict[str, dict]:
    """Job -> its result's record without wall-clock fields; asserts one result per job."""
    entries = [json.loads(line) for line in (folder / "run" / "ledger.jsonl").read_text().splitlines()]
    results = [e for e in entries if e["kind"] == "result"]
    assert len({e["job"] for e in results}) == len(results), "a job recorded twice"
    return {e["job"]: {k: v for k, v in e["record"].items() if k not in ("meta", "timestamp")}
            | {"meta": {k: v for k, v in e["record"].get("meta", {}).items() if "system" not in k}}
            for e in results}


def distributed(folder: Path, port: int, workers: int, kill_after_s: float | None = None) -> float:
    """Wall seconds of a coordinator with `workers` workers (one SIGKILLed `kill_after_s` after its claim)."""
    started_s = time.perf_counter()
    coordinator = start(folder, "coordinator", "--scenario", "suite.toml", "--agent", "expert", "--out", "run",
                        "--listen", f"tcp/127.0.0.1:{port}")
    pool = [start(folder, "worker", "--connect", f"tcp/127.0.0.1:{port}", "--spool", f"spool{i}")
            for i in range(workers)]
    try:
        if kill_after_s is not None:
            ledger = folder / "run" / "ledger.jsonl"
            while not (ledger.exists() and f"-{pool[0].pid}\"" in ledger.read_text()):
                time.sleep(0.1)
            time.sleep(kill_after_s)
            os.killpg(pool[0].pid, signal.SIGKILL)
        assert coordinator.wait(timeout=TIMEOUT_S) == 0, f"coordinator failed in {folder}"
        return time.perf_counter() - started_s
    finally:
        for process in (coordinator, *pool):
            if process.poll() is None:
                os.killpg(process.pid, signal.SIGKILL)
            process.wait(timeout=60)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True, help="a new folder for the runs")
    parser.add_argument("--trials", type=int, default=10)
    parser.add_argument("--routes", type=int, default=4, help="routes of the suite (town02, light traffic)")
    parser.add_argument("--length-m", type=float, default=200.0)
    parser.add_argument("--port", type=int, default=17600)
    args = parser.parse_args()
    seeds = list(range(1, args.routes + 1))

    local = args.out / "local-1"
    write_suite(local, seeds, args.length_m)
    started_s = time.perf_counter()
    subprocess.run([*CLI, "eval", "--scenario", "suite.toml", "--agent", "expert", "--workers", "1", "--out", "run"],
                   cwd=local, check=True, capture_output=True, timeout=TIMEOUT_S)
    local_s = time.perf_counter() - started_s
    walls = {}
    for workers in (1, 2):
        folder = args.out / f"zenoh-{workers}"
        write_suite(folder, seeds, args.length_m)
        walls[workers] = distributed(folder, args.port + workers, workers)
    reference = records(local)
    assert records(args.out / "zenoh-1") == reference == records(args.out / "zenoh-2"), "results differ"
    print(f"suite: {args.routes} routes of {args.length_m:.0f} m on town02, light traffic, expert")
    print(f"eval --workers 1: {local_s:.1f} s; coordinator + 1 worker: {walls[1]:.1f} s "
          f"(protocol cost {100 * (walls[1] - local_s) / local_s:+.1f}% of the bare wall time)")
    print(f"coordinator + 2 workers: {walls[2]:.1f} s, speed-up over 1 worker {walls[1] / walls[2]:.2f}x")
    equal = 0
    for trial in range(args.trials):
        folder = args.out / f"kill-{trial}"
        write_suite(folder, seeds, args.length_m)
        wall_s = distributed(folder, args.port + 10 + trial, 2, kill_after_s=2.0)
        same = records(folder) == reference
        equal += same
        failures = sum('"infra_failure"' in line for line in (folder / "run" / "ledger.jsonl").read_text().splitlines())
        print(f"trial {trial}: one record per job, {'equal to' if same else 'DIFFERENT from'} the run without "
              f"kills, {failures} infrastructure failure(s), {wall_s:.1f} s", flush=True)
    print(f"{equal} of {args.trials} trials: every job exactly one record, results equal to the run without kills")


if __name__ == "__main__":
    main()
