"""Recording cost at 10 Hz and collect throughput.

1. One seeded 1 km expert route per town, driven three times: the bare loop; the loop with the
   sensor rig rendering camera and LiDAR at the policy rate (what a sensor-driven agent, or a
   recording, pays anyway); the loop with the MCAP recorder (renders, JPEG-encodes, writes zstd
   MCAP). Prints CPU seconds of the process (SUMO included) and the recorder's share.
2. `collect` throughput: simulated seconds per wall second of expert episodes recorded in
   parallel worker processes.

    python bench/bench_recording.py [--towns town02 town05] [--seed 1] [--collect-nets town01 town03]
                                    [--collect-routes 2] [--workers 2] [--out DIR]
"""

from __future__ import annotations

import argparse
import shutil
import tempfile
import time
from pathlib import Path

from metdrive_sumo.agents.expert import ExpertAgent
from metdrive_sumo.data.collect import collect
from metdrive_sumo.data.recorder import Recorder
from metdrive_sumo.evaluation.runner import RouteJob, prepare, run_route
from metdrive_sumo.evaluation.suite import random_route_jobs
from metdrive_sumo.sensors import RigConfig, SensorRig, TownGeometry
from metdrive_sumo.types import Snapshot

from route_options import add_route_options, route_job


class RenderSensors:
    """Renders camera and LiDAR on the snapshots the agent acts on (every second step at 10 Hz)."""

    def on_start(self, job: RouteJob, world: object) -> None:
        self.rig = SensorRig(RigConfig.preset("lite"), TownGeometry.from_sumolib(world.net))
        self.steps = 0
        self.rig.camera.render(world.snapshot)
        self.rig.lidar.scan(world.snapshot)

    def on_step(self, snapshot: Snapshot, *args: object) -> None:
        self.steps += 1
        if self.steps % 2 == 0:
            self.rig.camera.render(snapshot)
            self.rig.lidar.scan(snapshot)

    def on_end(self, *args: object) -> None: ...


def timed_route(job: RouteJob, callbacks: list) -> tuple[float, float]:
    """(CPU seconds of this process, simulated seconds) of one route: CPU time, not wall, because the
    machine is shared and libsumo runs in this process."""
    context = prepare(job)
    started_s = time.process_time()
    record = run_route(job, ExpertAgent(), callbacks, context)
    return time.process_time() - started_s, record.duration_game_s


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--towns", nargs="+", default=["town02", "town05"])
    add_route_options(parser)
    parser.add_argument("--collect-nets", nargs="+", default=["town01", "town03"])
    parser.add_argument("--collect-routes", type=int, default=2)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path, default=None, help="collect folder (default: a temporary one)")
    args = parser.parse_args()

    print(f"{'town':8} {'sim s':>6} {'frames':>6} {'bare cpu s':>10} {'+sensors':>8} {'+recorder':>9} "
          f"{'rec/sensors':>11} {'rec/bare':>8} {'write ms/frame':>14} {'MB':>6}")
    scratch = Path(tempfile.mkdtemp(prefix="bench-recording-"))
    try:
        for town in args.towns:
            job = route_job(args, town)
            bare_s, sim_s = timed_route(job, [])
            sensors_s, _ = timed_route(job, [RenderSensors()])
            path = scratch / f"{town}.mcap"
            with Recorder(path, ExpertAgent()) as recorder:
                recorded_s, _ = timed_route(job, [recorder])
            frames = recorder.frames
            print(f"{town:8} {sim_s:6.1f} {frames:6d} {bare_s:10.2f} {sensors_s:8.2f} {recorded_s:9.2f} "
                  f"{recorded_s / sensors_s - 1:+11.0%} {recorded_s / bare_s - 1:+8.0%} "
                  f"{(recorded_s - sensors_s) / frames * 1e3:14.2f} {path.stat().st_size / 1e6:6.1f}")

        out = args.out or scratch / "collect"
        jobs = random_route_jobs(args.collect_nets, args.collect_routes, args.route_length, args.traffic, args.seed)
        started_s = time.perf_counter()
        episodes = collect(jobs, out, preset="lite", workers=args.workers)
        wall_s = time.perf_counter() - started_s
        sim_s = sum(e.sim_s for e in episodes)
        size_mb = sum(e.path.stat().st_size for e in episodes) / 1e6
        print(f"\ncollect {' '.join(args.collect_nets)} x {args.collect_routes} routes, {args.workers} workers: "
              f"{len(episodes)} episodes, {sum(e.frames for e in episodes)} frames, {sim_s:.0f} s simulated in "
              f"{wall_s:.1f} s wall = {sim_s / wall_s:.1f} simulated s per wall s, {size_mb:.0f} MB")
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    main()
