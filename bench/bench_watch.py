"""The cost of a worker job's frames for `watch --foxglove`: no watcher, one watcher, one stalled watcher,
as ratios to the same job without frames.

One seeded expert route driven in this process as a worker's job process drives it: `run_route`
with the job's `FramePublisher` (`distributed.frames`), a zenoh client of a router in another
process (the coordinator's role). Variants: the bare job (no frames); frames, nobody watching;
one watcher (another process subscribed to the job's frames, reading every message); one watcher
stopped with SIGSTOP once subscribed (a watcher behind a dead link), continued after the route.
Prints CPU seconds of this process (SUMO, the rendering of the frames, zenoh's threads; the
least of --repeats runs), wall seconds, the frames sent and what the watcher received.

    python bench/bench_watch.py [--net town02] [--seed 1] [--route-length 600] [--traffic dense]
                                [--frames-hz 2] [--repeats 2]
"""

from __future__ import annotations

import argparse
import json
import signal
import subprocess
import sys
import threading
import time

import zenoh

from metdrive_sumo.agents.expert import ExpertAgent
from metdrive_sumo.distributed import keys
from metdrive_sumo.distributed.frames import FramePublisher
from metdrive_sumo.evaluation.runner import RouteJob, prepare, run_route

from route_options import add_route_options, route_job

PORT = 17690
KEY = keys.key("bench", "frames", "worker", "suite/0/rep0")


def router(port: int) -> None:
    """The coordinator's part: a zenoh router, until stdin closes."""
    with zenoh.open(keys.zenoh_config(listen=f"tcp/127.0.0.1:{port}")):
        print("up", flush=True)
        sys.stdin.read()


def watcher(port: int) -> None:
    """A watcher: read the job's frames until stdin says the route is over, print what came as JSON."""
    over = threading.Event()
    threading.Thread(target=lambda: (sys.stdin.readline(), over.set()), daemon=True).start()
    with zenoh.open(keys.zenoh_config(connect=f"tcp/127.0.0.1:{port}")) as session:
        frames = session.declare_subscriber(f"{KEY}/*", zenoh.handlers.RingChannel(64))
        time.sleep(1.0)  # the declaration reaches the router before a SIGSTOP can freeze it
        print("subscribed", flush=True)
        messages = size = 0
        quiet_s = 0.0  # after the route: what is still on its way, until nothing comes for a second
        while quiet_s < 1.0:
            if (sample := frames.try_recv()) is None:
                time.sleep(0.005)
                quiet_s += 0.005 if over.is_set() else 0.0
                continue
            messages, size, quiet_s = messages + 1, size + len(bytes(sample.payload)), 0.0
        print(json.dumps({"messages": messages, "MB": round(size / 1e6, 1)}), flush=True)


def side_process(*args: str) -> subprocess.Popen:
    process = subprocess.Popen([sys.executable, __file__, *args], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                               text=True)
    process.stdout.readline()  # "up" / "subscribed"
    return process


def timed_job(job: RouteJob, frames_hz: float | None, watcher_mode: str | None) -> tuple[float, float, str]:
    """(CPU s, wall s, frames sent and what the watcher received) of one route."""
    context = prepare(job)
    agent = ExpertAgent()
    watching = side_process("--watcher", str(PORT)) if watcher_mode else None
    if watcher_mode == "stalled":
        watching.send_signal(signal.SIGSTOP)
    config = str(keys.zenoh_config(connect=f"tcp/127.0.0.1:{PORT}"))
    publisher = FramePublisher(lambda message: None, agent, config, KEY, frames_hz) if frames_hz else None
    cpu_s, wall_s = time.process_time(), time.perf_counter()
    run_route(job, agent, [publisher] if publisher else [], context)
    cpu_s, wall_s = time.process_time() - cpu_s, time.perf_counter() - wall_s
    got = f"{publisher.sent} frames sent" if publisher else ""
    if watching:
        watching.send_signal(signal.SIGCONT)
        watching.stdin.write("over\n")
        watching.stdin.flush()
        got += f", watcher received {watching.communicate(timeout=120)[0].strip()}"
    return cpu_s, wall_s, got


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--net", default="town02")
    add_route_options(parser, route_length_m=600.0)
    parser.add_argument("--frames-hz", type=float, default=2.0, help="the worker's --frames-hz")
    parser.add_argument("--repeats", type=int, default=2, help="runs of each variant; the least CPU time counts")
    parser.add_argument("--router", type=int, help=argparse.SUPPRESS)
    parser.add_argument("--watcher", type=int, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.router:
        return router(args.router)
    if args.watcher:
        return watcher(args.watcher)

    job = route_job(args, args.net)
    hub = side_process("--router", str(PORT))
    variants = [("bare job", None, None), ("frames, no watcher", args.frames_hz, None),
                ("frames, one watcher", args.frames_hz, "reading"),
                ("frames, one stalled watcher", args.frames_hz, "stalled")]
    print(f"{args.net} seed {args.seed}, {args.route_length:.0f} m, {args.traffic} traffic, expert, "
          f"--frames-hz {args.frames_hz:g}")
    print(f"{'variant':28} {'cpu s':>7} {'/bare':>6} {'wall s':>7}  sent / received")
    bare_s = None
    try:
        for name, frames_hz, watcher_mode in variants:
            cpu_s, wall_s, got = min(timed_job(job, frames_hz, watcher_mode) for _ in range(args.repeats))
            bare_s = bare_s or cpu_s
            print(f"{name:28} {cpu_s:7.2f} {cpu_s / bare_s:6.2f} {wall_s:7.2f}  {got}", flush=True)
    finally:
        hub.communicate(timeout=30)


if __name__ == "__main__":
    main()
