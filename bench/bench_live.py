"""The cost of `run --live`: no viewer, one viewer, one stalled viewer, as ratios to the same run without it.

One seeded expert route driven in this process (the loop and the live server's threads), each
variant once: the bare loop; `--record` (renders the rig, writes the MCAP); `--live` with no
viewer; `--live` with one viewer reading every message; `--live` with one viewer that subscribes
to everything and then never reads (a viewer on a slow link); `--live --record`. Viewers are
separate processes (their CPU is not counted). Prints CPU seconds of this process (SUMO included;
the machine is shared, so CPU time, not wall, the least of --repeats runs), the wall seconds, and
what each viewer received. Then a burst, far beyond any viewer's pace: --burst camera-sized
messages (10 KB) logged back to back with no viewer, one reading viewer and one stalled viewer,
with the time each log() call took.

    python bench/bench_live.py [--net town02] [--seed 1] [--route-length 600] [--traffic dense] [--repeats 2]
                               [--burst 20000]
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
import time
from contextlib import ExitStack
from pathlib import Path

import numpy as np
from foxglove.messages import CompressedImage

from metdrive_sumo.agents.expert import ExpertAgent
from metdrive_sumo.data.topics import CAMERA
from metdrive_sumo.data.live import LiveServer
from metdrive_sumo.data.recorder import Recorder
from metdrive_sumo.evaluation.runner import RouteJob, prepare, run_route

from route_options import add_route_options, route_job


def viewer(url: str, stall: bool) -> None:
    """A Foxglove client: subscribe to every advertised channel, then read until the server closes
    (or, stalled, never read again); prints the messages and bytes it received as JSON."""
    from websockets.exceptions import ConnectionClosed
    from websockets.sync.client import connect

    messages = size = 0
    with connect(url, subprotocols=["foxglove.sdk.v1"], max_size=None, max_queue=1, ping_interval=None) as ws:
        while True:
            op = json.loads(ws.recv())
            if op["op"] == "advertise":
                break
        ws.send(json.dumps({"op": "subscribe", "subscriptions": [
            {"id": c["id"], "channelId": c["id"]} for c in op["channels"]]}))
        print("subscribed", flush=True)
        if stall:
            sys.stdin.readline()  # until the route is over
        try:
            while True:
                message = ws.recv()
                messages, size = messages + isinstance(message, bytes), size + len(message)
        except ConnectionClosed:
            pass
    print(json.dumps({"messages": messages, "MB": round(size / 1e6, 1)}), flush=True)


def start_viewer(url: str, mode: str | None) -> subprocess.Popen | None:
    """A viewer process ("reading" or "stalled") subscribed to everything at ``url``, or None."""
    if mode is None:
        return None
    watcher = subprocess.Popen([sys.executable, __file__, "--viewer", url] + (["--stall"] if mode == "stalled" else []),
                               stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    assert watcher.stdout.readline().strip() == "subscribed"
    return watcher


def release(watcher: subprocess.Popen | None) -> None:
    """A stalled viewer reads again: what the server still holds for it, before the server stops."""
    if watcher:
        watcher.stdin.write("over\n")
        watcher.stdin.flush()
        time.sleep(2.0)


def received(watcher: subprocess.Popen | None) -> str:
    return watcher.communicate(timeout=120)[0].strip() if watcher else ""


def burst(messages: int, viewer_mode: str | None) -> str:
    """Log ``messages`` 10 KB camera messages back to back; the log() call times."""
    payload = bytes(np.random.default_rng(0).integers(0, 256, 10_000, dtype=np.uint8))
    with LiveServer(port=0) as server:
        watcher = start_viewer(server.url, viewer_mode)
        calls_s = np.empty(messages)
        started_s = time.perf_counter()
        for i in range(messages):
            call_s = time.perf_counter()
            server.channels.log_encoded(CAMERA, CompressedImage(data=payload, format="jpeg").encode(), i)
            calls_s[i] = time.perf_counter() - call_s
        total_s = time.perf_counter() - started_s
        release(watcher)
    return (f"{total_s:7.2f} {np.median(calls_s) * 1e6:9.1f} {np.percentile(calls_s, 99) * 1e6:9.1f} "
            f"{calls_s.max() * 1e3:8.1f}  {received(watcher)}")


def timed_route(job: RouteJob, live: bool, record: Path | None, viewer_mode: str | None) -> tuple[float, float, str]:
    """(CPU s, wall s, what the viewer received) of one route."""
    context = prepare(job)
    agent = ExpertAgent()
    with ExitStack() as stack:
        server = stack.enter_context(LiveServer(port=0)) if live else None
        watcher = start_viewer(server.url, viewer_mode) if live else None
        recorder = Recorder(record, agent, live=server) if record or live else None
        cpu_s, wall_s = time.process_time(), time.perf_counter()
        run_route(job, agent, [recorder] if recorder else [], context)
        cpu_s, wall_s = time.process_time() - cpu_s, time.perf_counter() - wall_s
        release(watcher)
    return cpu_s, wall_s, received(watcher)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--net", default="town02")
    add_route_options(parser, route_length_m=600.0)
    parser.add_argument("--repeats", type=int, default=2, help="runs of each variant; the least CPU time counts")
    parser.add_argument("--burst", type=int, default=20_000, help="messages of the burst")
    parser.add_argument("--viewer", metavar="URL", help=argparse.SUPPRESS)
    parser.add_argument("--stall", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.viewer:
        return viewer(args.viewer, args.stall)

    job = route_job(args, args.net)
    scratch = Path(tempfile.mkdtemp(prefix="bench-live-"))
    variants = [("bare loop", False, False, None), ("--record", False, True, None),
                ("--live, no viewer", True, False, None), ("--live, one viewer", True, False, "reading"),
                ("--live, one stalled viewer", True, False, "stalled"), ("--live --record, one viewer", True, True,
                                                                         "reading")]
    print(f"{args.net} seed {args.seed}, {args.route_length:.0f} m, {args.traffic} traffic, expert")
    print(f"{'variant':28} {'cpu s':>7} {'/bare':>6} {'/record':>7} {'wall s':>7}  viewer received")
    bare_s = record_s = None
    try:
        for name, live, record, viewer_mode in variants:
            path = scratch / f"{len(name)}.mcap" if record else None
            cpu_s, wall_s, got = min(timed_route(job, live, path, viewer_mode) for _ in range(args.repeats))
            bare_s = bare_s or cpu_s
            record_s = record_s or (cpu_s if record else None)
            versus_record = f"{cpu_s / record_s:7.2f}" if record_s else f"{'':7}"
            print(f"{name:28} {cpu_s:7.2f} {cpu_s / bare_s:6.2f} {versus_record} {wall_s:7.2f}  {got}", flush=True)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)

    print(f"\nburst of {args.burst} camera-sized messages (10 KB) logged back to back")
    print(f"{'viewer':8} {'total s':>7} {'median us':>9} {'p99 us':>9} {'max ms':>8}  viewer received")
    for viewer_mode in (None, "reading", "stalled"):
        print(f"{viewer_mode or 'none':8} {burst(args.burst, viewer_mode)}", flush=True)


if __name__ == "__main__":
    main()
