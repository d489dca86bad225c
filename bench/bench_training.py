"""Training and driving speed of the lite model on this CPU.

1. Training: samples per second of a full lite training step (L1 + TG, backward, AdamW) at batch
   32, 1 and 2 threads, on synthetic tensors; each in a fresh interpreter (torch's thread pool is
   not re-sized mid-process), best of several repeats; and the time ``train --viewpoint-shift 0.5``
   adds to a step (re-viewing half the batch), as a share of the step.
2. Data: milliseconds per sample read from a recorded dataset (JPEG decode, BEV decompression,
   features), when ``--data DIR`` is given.
3. Driving: one learned-agent ``act()`` (rig + JPEG + features + network + PID) in the real
   town02 closed loop, against the network's forward pass alone and the rig alone, 1 thread.

    python bench/bench_training.py [--data DIR] [--batch 32] [--sim-seconds 20]
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from metdrive_sumo.model import build_model, save_checkpoint  # noqa: E402
from metdrive_sumo.model.inference import FrozenDriver  # noqa: E402


def training_step_timings(threads: int, batch: int, repeats: int = 4) -> tuple[float, float]:
    """(samples per second of a training step, milliseconds of a viewpoint shift of half the batch);
    runs in the worker process."""
    from metdrive_sumo.sensors import RigConfig
    from metdrive_sumo.training.viewpoint import ViewpointShift, shift_viewpoints

    torch.set_num_threads(threads)
    torch.manual_seed(0)
    model = build_model("lite", "metdrive").train()
    c = model.config
    inputs = {
        "image": torch.rand(batch, 3, *c.image_hw), "bev": torch.rand(batch, c.bev_channels, *c.bev_hw),
        "history": torch.rand(batch, c.history_len, 5), "target_point": torch.rand(batch, 2) * 20,
        "waypoints": torch.rand(batch, c.num_waypoints, 2) * 8, "occupancy": torch.rand(batch, 1, 32, 32),
    }
    optimizer = torch.optim.AdamW(model.parameters(), lr=3e-4)
    best_s = float("inf")
    for repeat in range(repeats + 1):
        started_s = time.perf_counter()
        optimizer.zero_grad(set_to_none=True)
        model.loss(inputs)["loss"].backward()
        optimizer.step()
        if repeat:  # the first step warms up the allocator
            best_s = min(best_s, time.perf_counter() - started_s)
    rig, shift, shift_s = RigConfig.preset("lite"), ViewpointShift(probability=0.5), float("inf")
    for repeat in range(repeats + 1):
        started_s = time.perf_counter()
        shift_viewpoints(inputs, rig, shift)
        if repeat:
            shift_s = min(shift_s, time.perf_counter() - started_s)
    return batch / best_s, shift_s * 1e3


def in_subprocess(threads: int, batch: int) -> tuple[float, float]:
    command = [sys.executable, __file__, "--worker", str(threads), str(batch)]
    return json.loads(subprocess.run(command, check=True, capture_output=True, text=True).stdout.splitlines()[-1])


def data_ms_per_sample(folder: Path, samples: int = 300) -> tuple[int, float]:
    from metdrive_sumo.model import model_config
    from metdrive_sumo.training.data import open_training_data

    data = open_training_data(folder, model_config("lite"))
    step = max(1, len(data.samples) // samples)
    indices = range(0, len(data.samples), step)
    started_s = time.perf_counter()
    for index in indices:
        data.samples[index]
    return len(data.samples), (time.perf_counter() - started_s) / len(indices) * 1e3


class ActTimer:
    """Times every act() of the wrapped agent, its network alone on the same inputs, and the rig alone."""

    def __init__(self, agent, rig) -> None:
        self.agent, self.rig, self.name = agent, rig, agent.name
        self.driver: FrozenDriver | None = None
        self.act_s: list[float] = []
        self.forward_s: list[float] = []
        self.rig_s: list[float] = []

    def reset(self, net, route) -> None:
        self.agent.reset(net, route)
        self.route = route

    def act(self, snapshot):
        from metdrive_sumo.data.features import next_target

        started_s = time.perf_counter()
        control = self.agent.act(snapshot)
        self.act_s.append(time.perf_counter() - started_s)
        if self.driver is None:  # the agent's own kind of network: a frozen trace
            self.driver = FrozenDriver(self.agent.model, self.agent.last_inputs)
        started_s = time.perf_counter()
        self.driver(self.agent.last_inputs)
        self.forward_s.append(time.perf_counter() - started_s)
        target_xy_m, _ = next_target(self.route, snapshot.route_index)
        started_s = time.perf_counter()
        self.rig.observe(snapshot, None, target_world_xy_m=target_xy_m)
        self.rig_s.append(time.perf_counter() - started_s)
        return control


class StopAfter(Exception):
    pass


class Clock:
    def __init__(self, sim_seconds: float) -> None:
        self.sim_seconds = sim_seconds

    def on_start(self, job, world) -> None: ...

    def on_step(self, snapshot, control, infractions) -> None:
        if snapshot.time_s >= self.sim_seconds:
            raise StopAfter

    def on_end(self, record) -> None: ...


def act_timings(sim_seconds: float) -> ActTimer:
    from metdrive_sumo.agents.metdrive import MetDriveAgent
    from metdrive_sumo.evaluation.runner import RouteJob, prepare, run_route
    from metdrive_sumo.sensors import SensorRig, TownGeometry
    from metdrive_sumo.training.spec import INPUT_SPEC_KEY, InputSpec

    torch.manual_seed(0)
    model = build_model("lite", "metdrive")
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "untrained.pt"
        save_checkpoint(path, model, model.config, {INPUT_SPEC_KEY: InputSpec().to_dict()})
        agent = MetDriveAgent(path)
    job = RouteJob(net="town02", seed=1, route_length_m=1000.0, traffic="dense")
    context = prepare(job)
    timer = ActTimer(agent, SensorRig(agent.rig_config, TownGeometry.from_sumolib(context.net)))
    try:
        run_route(job, timer, [Clock(sim_seconds)], context)
    except StopAfter:
        pass
    return timer


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, help="a recorded dataset folder, for the per-sample read time")
    parser.add_argument("--batch", type=int, default=32)
    parser.add_argument("--sim-seconds", type=float, default=20.0, help="closed-loop seconds for the act() timing")
    parser.add_argument("--worker", nargs=2, type=int, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        print(json.dumps(training_step_timings(*args.worker)))
        return

    print(f"torch {torch.__version__}, lite METDrive (variant metdrive)")
    print(f"\ntraining step (L1 + TG, backward, AdamW), batch {args.batch}, synthetic tensors, best of 4")
    for threads in (1, 2):
        samples_per_s, shift_ms = in_subprocess(threads, args.batch)
        step_ms = args.batch / samples_per_s * 1e3
        print(f"  threads={threads}: {samples_per_s:6.1f} samples/s; --viewpoint-shift 0.5 adds {shift_ms:5.1f} ms "
              f"per batch = {shift_ms / step_ms:4.0%} of the step")
    if args.data:
        count, ms = data_ms_per_sample(args.data)
        print(f"\ndataset read ({count} samples in {args.data}): {ms:.2f} ms per sample in one process")
    timer = act_timings(args.sim_seconds)
    act_ms, forward_ms, rig_ms = (1e3 * statistics.median(v) for v in (timer.act_s, timer.forward_s, timer.rig_s))
    print(f"\nlearned agent in town02 (dense), {len(timer.act_s)} policy steps, 1 thread, medians:")
    print(f"  act()          {act_ms:6.2f} ms  (= {1e3 / act_ms:5.1f} policy steps/s)")
    print(f"  forward alone  {forward_ms:6.2f} ms  -> act / forward = {act_ms / forward_ms:4.2f}")
    print(f"  rig alone      {rig_ms:6.2f} ms  (camera + LiDAR + BEV)")
    print(f"  the rest       {act_ms - forward_ms - rig_ms:6.2f} ms  (JPEG round trip, features, safety box, PID)")


if __name__ == "__main__":
    main()
