"""Distributed evaluation: 1 against 2 workers, the protocol's cost, and the SIGKILL / partition trials.

    python bench/bench_distributed.py --routes 6 --length-m 500 --traffic dense --trials 0 --out DATA_DIR/ratio
    nice -n 10 python bench/bench_distributed.py --trials 10 --out DATA_DIR/kill
    nice -n 10 python bench/bench_distributed.py --netns --trials 10 --out DATA_DIR/netns   (root)

1. The suite run `--repeats` times each, interleaved, by ``eval --workers 1`` (the bare cost), by a
   coordinator with one worker and with two (on loopback; with `--netns` each on its own host of a
   namespace LAN): the median wall times give the protocol's cost (1 worker against eval) and the
   speed-up of 2 workers over 1. Every run must give the same records (the same jobs, the same seeds).
   Whole-run walls of one command vary by several percent from run to run here, so the protocol's
   cost is also timed where it is paid: each worker sums its claim, spooling and delivery round
   trips and the time from claim to delivery of its jobs (its last log line).
2. `--trials` runs with two workers where, two seconds after its first claim, one worker's process
   group is SIGKILLed, or with `--netns` every second trial its host's link is cut (and restored once
   its job was handed out again). Each must end with exactly one record per job, equal (status,
   scores, infractions) to the run without faults.

Processes are started through the installed ``metdrive-sumo`` script, as a user starts them.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import signal
import statistics
import subprocess
import sys
import time
from contextlib import nullcontext
from pathlib import Path

SCRIPT = shutil.which("metdrive-sumo") or str(Path(sys.executable).with_name("metdrive-sumo"))
TIMEOUT_S = 1800


def write_suite(folder: Path, seeds: list[int], length_m: float, traffic: str) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "suite.toml").write_text(f"traffic = '{traffic}'\n" + "".join(
        f"[[route]]\nnet = 'town02'\nseed = {seed}\nlength_m = {length_m}\n" for seed in seeds))


def records(folder: Path) -> dict[str, dict]:
    """Job -> its result's record without wall-clock fields; asserts one result per job."""
    entries = [json.loads(line) for line in (folder / "run" / "ledger.jsonl").read_text().splitlines()]
    results = [e for e in entries if e["kind"] == "result"]
    assert len({e["job"] for e in results}) == len(results), "a job recorded twice"
    return {e["job"]: {k: v for k, v in e["record"].items() if k not in ("meta", "timestamp")}
            | {"meta": {k: v for k, v in e["record"].get("meta", {}).items() if "system" not in k}}
            for e in results}


def protocol_seconds(folder: Path) -> tuple[float, float]:
    """(claim, spool and delivery seconds, claim-to-delivery seconds) summed over the workers' logs."""
    pattern = re.compile(r"took ([0-9.]+) s of their ([0-9.]+) s from claim to delivery")
    found = [pattern.search(path.read_text()) for path in sorted(folder.glob("worker*.log"))]
    return sum(float(m[1]) for m in found if m), sum(float(m[2]) for m in found if m)


class Hosts:
    """Where processes run: all on loopback, or host i of a namespace LAN (`distributed.netns`; 0: the
    coordinator's)."""

    def __init__(self, lan: object | None, port: int) -> None:
        self.lan, self.port = lan, port

    @property
    def endpoint(self) -> str:
        return f"tcp/{self.lan.address(0) if self.lan else '127.0.0.1'}:{self.port}"

    def start(self, host: int, folder: Path, *args: str, log: str | None = None) -> subprocess.Popen[str]:
        argv = [SCRIPT, *args]
        out = open(folder / log, "w") if log else subprocess.DEVNULL  # noqa: SIM115 (the child holds it)
        return subprocess.Popen(self.lan.command(host, argv) if self.lan else argv, cwd=folder, stdout=out,
                                stderr=subprocess.STDOUT, start_new_session=True)


def ledger_text(folder: Path) -> str:
    path = folder / "run" / "ledger.jsonl"
    return path.read_text() if path.exists() else ""


def distributed(folder: Path, hosts: Hosts, workers: int, fault: str | None = None) -> tuple[float, float | None]:
    """Wall seconds of a coordinator with `workers` workers, and with a `fault` ("kill" or "cut", hitting
    the first worker 2 s after its first claim) the seconds from the fault until the ledger records the
    lost attempt (its job is back in the queue)."""
    started_s, requeued_s = time.perf_counter(), None
    coordinator = hosts.start(0, folder, "coordinator", "--scenario", "suite.toml", "--agent", "expert", "--out",
                              "run", "--listen", hosts.endpoint)
    pool = [hosts.start(1 + i, folder, "worker", "--connect", hosts.endpoint, "--spool", f"spool{i}",
                        log=f"worker{i}.log") for i in range(workers)]
    try:
        if fault is not None:
            while f"-{pool[0].pid}\"" not in ledger_text(folder):
                time.sleep(0.1)
            time.sleep(2.0)
            faulted_s = time.perf_counter()
            if fault == "kill":
                os.killpg(pool[0].pid, signal.SIGKILL)
            else:
                hosts.lan.cut(1)
            while '"infra_failure"' not in ledger_text(folder) and coordinator.poll() is None:
                time.sleep(0.01)
            requeued_s = time.perf_counter() - faulted_s
            if fault == "cut":
                hosts.lan.restore(1)
        assert coordinator.wait(timeout=TIMEOUT_S) == 0, f"coordinator failed in {folder}"
        return time.perf_counter() - started_s, requeued_s
    finally:
        for process in (coordinator, *pool):
            if process.poll() is None:
                os.killpg(process.pid, signal.SIGKILL)
            process.wait(timeout=60)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True, help="a new folder for the runs")
    parser.add_argument("--routes", type=int, default=4, help="routes of the suite (town02), seeds 1..N")
    parser.add_argument("--length-m", type=float, default=200.0)
    parser.add_argument("--traffic", default="light", choices=("empty", "light", "dense"))
    parser.add_argument("--repeats", type=int, default=1, choices=range(1, 100), metavar="N",
                        help="runs of each configuration for the timings (the first is the trials' reference)")
    parser.add_argument("--trials", type=int, default=10)
    parser.add_argument("--netns", action="store_true", help="coordinator and workers on hosts of a namespace LAN")
    parser.add_argument("--port", type=int, default=17600)
    args = parser.parse_args()
    seeds = list(range(1, args.routes + 1))
    print(f"suite: {args.routes} routes of {args.length_m:.0f} m on town02, {args.traffic} traffic, expert; "
          f"{'a namespace LAN' if args.netns else 'loopback'}; load average {os.getloadavg()[0]:.2f}", flush=True)
    if args.netns:
        from metdrive_sumo.distributed.netns import NamespaceLan
    with NamespaceLan(hosts=3) if args.netns else nullcontext() as lan:
        hosts = Hosts(lan, args.port)
        walls: dict[str, list[float]] = {"eval": [], "1": [], "2": []}
        shares: list[float] = []  # the protocol's share of one worker's claim-to-delivery time
        reference = None
        for repeat in range(args.repeats):
            for config in walls:
                folder = args.out / f"{config}-{repeat}"
                write_suite(folder, seeds, args.length_m, args.traffic)
                if config == "eval":
                    started_s = time.perf_counter()
                    subprocess.run([SCRIPT, "eval", "--scenario", "suite.toml", "--agent", "expert", "--workers", "1",
                                    "--out", "run"], cwd=folder, check=True, capture_output=True, timeout=TIMEOUT_S)
                    walls[config].append(time.perf_counter() - started_s)
                else:
                    hosts.port += 1
                    walls[config].append(distributed(folder, hosts, int(config))[0])
                reference = reference or records(folder)
                assert records(folder) == reference, f"{folder}: other records than the first run's"
                timed = ""
                if config != "eval":
                    protocol_s, attempts_s = protocol_seconds(folder)
                    timed = f" (claims, spooling, deliveries: {protocol_s:.3f} s of {attempts_s:.1f} s from claim " \
                            f"to delivery, {100 * protocol_s / attempts_s:.2f}%)"
                    if config == "1":
                        shares.append(100 * protocol_s / attempts_s)
                print(f"  {config:>4}: {walls[config][-1]:.1f} s{timed}", flush=True)
        bare, one, two = (statistics.median(walls[config]) for config in walls)
        print(f"eval --workers 1: {bare:.1f} s; coordinator + 1 worker: {one:.1f} s "
              f"({100 * (one - bare) / bare:+.1f}% of the bare wall time; the worker's own round trips: "
              f"{statistics.median(shares):.2f}% of its claim-to-delivery time)")
        print(f"coordinator + 2 workers: {two:.1f} s, speed-up over 1 worker {one / two:.2f}x "
              f"(medians of {args.repeats}); every run the same records; load average now "
              f"{os.getloadavg()[0]:.2f}", flush=True)
        equal, requeues = 0, {"kill": [], "cut": []}
        for trial in range(args.trials):
            fault = "cut" if args.netns and trial % 2 else "kill"
            folder = args.out / f"{fault}-{trial}"
            write_suite(folder, seeds, args.length_m, args.traffic)
            hosts.port += 1
            wall_s, requeued_s = distributed(folder, hosts, 2, fault)
            same = records(folder) == reference
            equal += same
            requeues[fault].append(requeued_s)
            reasons = [json.loads(line)["reason"] for line in ledger_text(folder).splitlines()
                       if '"infra_failure"' in line]
            print(f"trial {trial} ({fault}): one record per job, {'equal to' if same else 'DIFFERENT from'} the "
                  f"run without faults; infrastructure failures: {reasons}; job back in the queue "
                  f"{requeued_s:.2f} s after the fault; {wall_s:.1f} s", flush=True)
        if args.trials:
            print(f"{equal} of {args.trials} trials: every job exactly one record, results equal to the run "
                  f"without faults; " + "; ".join(f"{fault}: back in the queue after at most {max(times):.2f} s"
                                                   for fault, times in requeues.items() if times))


if __name__ == "__main__":
    main()
