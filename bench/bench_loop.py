"""Closed-loop speed: simulated seconds per wall second, split per part, against the bare cost.

Runs one seeded 1 km route per town in dense traffic with the shipped METDrive-lite agent (or the
expert) and prints, per policy step, the wall time of SUMO's own stepping, the snapshot reading,
the agent's parts (rig, input building, forward, safety rules, controller) and the rest
(ego dynamics, criteria, traffic upkeep). In the same run it replays every 10th policy step's
recorded snapshot through a fresh rig and its recorded inputs through the agent's frozen network
in a tight loop (the isolated costs), and prints loop wall / (bare SUMO + isolated forward + rig).
The forward is timed in wall and in the driving thread's CPU seconds, in the loop and isolated: on a
loaded machine CPU time tells the network's own work from waiting for a core.
The process drives as ``run`` and ``eval`` do (one torch thread: ``use_driving_threads``);
``--backend`` picks what runs the network.

    python bench/bench_loop.py [--agent metdrive|expert] [--towns town02 town05] [--seed 1]
        [--route-length 1000] [--backend torch|onnxruntime]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import torch

from metdrive_sumo.agents.metdrive import MetDriveAgent
from metdrive_sumo.agents.registry import BACKENDS, AgentSpec, make_agent
from metdrive_sumo.data.features import next_target
from metdrive_sumo.evaluation.runner import RouteJob, prepare, run_route
from metdrive_sumo.model.inference import use_driving_threads
from metdrive_sumo.sensors.geometry import TownGeometry
from metdrive_sumo.sensors.rig import SensorRig
from metdrive_sumo.types import Control, Snapshot
from metdrive_sumo.world.sumo import SumoWorld

from route_options import add_route_options, route_job

REPLAY_EVERY = 10  # policy steps


class _KeepWorld:
    def on_start(self, job: RouteJob, world: SumoWorld) -> None:
        self.world = world

    def on_step(self, *args: object) -> None: ...

    def on_end(self, *args: object) -> None: ...


class _Recorded:
    """The agent, keeping every REPLAY_EVERY-th step's snapshot and model inputs for the replay."""

    def __init__(self, agent) -> None:
        self.agent, self.name, self.steps, self.act_wall_s = agent, agent.name, 0, 0.0
        self.snapshots: list[Snapshot] = []
        self.inputs: list[dict[str, torch.Tensor]] = []

    def reset(self, *args: object) -> None:
        self.agent.reset(*args)

    def act(self, snapshot: Snapshot) -> Control:
        started_s = time.perf_counter()
        control = self.agent.act(snapshot)
        self.act_wall_s += time.perf_counter() - started_s
        if self.steps % REPLAY_EVERY == 0 and isinstance(self.agent, MetDriveAgent):
            self.snapshots.append(snapshot)
            self.inputs.append(self.agent.last_inputs)
        self.steps += 1
        return control


def best_mean_s(calls: list, passes: int = 3) -> tuple[float, float]:
    """(wall, this thread's CPU) seconds per call of ``calls`` run back to back: the best pass's mean."""
    best, best_cpu = float("inf"), float("inf")
    for _ in range(passes):
        started_s, started_cpu_s = time.perf_counter(), time.thread_time()
        for call in calls:
            call()
        best = min(best, (time.perf_counter() - started_s) / len(calls))
        best_cpu = min(best_cpu, (time.thread_time() - started_cpu_s) / len(calls))
    return best, best_cpu


def isolated_s(recorded: _Recorded, net) -> tuple[float, float, float]:
    """(forward wall, forward CPU, rig wall) seconds per policy step, replayed out of the loop on the
    recorded steps."""
    agent = recorded.agent
    if not isinstance(agent, MetDriveAgent):
        return 0.0, 0.0, 0.0
    forward_s, forward_cpu_s = best_mean_s([lambda inputs=inputs, driver=driver: driver(inputs)
                                            for inputs in recorded.inputs for driver in agent._drivers])
    rig = SensorRig(agent.rig_config, TownGeometry.from_sumolib(net))
    rng = np.random.default_rng(0)
    route = agent._route
    rig_s, _ = best_mean_s([lambda s=s: rig.observe(s, rng, next_target(route, s.route_index)[0])
                            for s in recorded.snapshots], passes=1)
    members = len(agent._drivers)
    return forward_s * members, forward_cpu_s * members, rig_s


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--agent", default="metdrive", choices=["metdrive", "expert"])
    parser.add_argument("--towns", nargs="+", default=["town02", "town05"])
    add_route_options(parser)
    parser.add_argument("--backend", default="torch", choices=BACKENDS, help="what runs the network")
    args = parser.parse_args()
    use_driving_threads()
    backend = f", backend {args.backend}" if args.agent == "metdrive" else ""
    print(f"torch {torch.__version__}, {torch.get_num_threads()} torch thread, agent {args.agent}{backend}, {args.traffic} traffic, seed {args.seed}, {args.route_length:.0f} m routes")
    parts = ("SUMO", "snapshot", "rig", "inputs", "forward", "safety", "control", "rest")
    print(f"\n{'town':7} {'veh':>4} {'sim s':>6} {'wall s':>6} {'x real':>6} | ms per policy step: "
          + " ".join(f"{p:>8}" for p in parts) + f" {'total':>6} | isolated: {'fwd':>5} {'rig':>5} | loop/bare"
          + " | forward CPU ms: loop isolated")
    for town in args.towns:
        job = route_job(args, town)
        context = prepare(job)
        spec = AgentSpec(name=args.agent, backend=args.backend) if args.agent == "metdrive" else AgentSpec(args.agent)
        keep, agent = _KeepWorld(), _Recorded(make_agent(spec))
        started_s = time.perf_counter()
        record = run_route(job, agent, [keep], context)
        wall_s = time.perf_counter() - started_s
        world, steps = keep.world, agent.steps
        clock = getattr(agent.agent, "clock", None)  # the expert's whole act counts as control
        agent_parts = clock.wall_s if clock else {"control": agent.act_wall_s}
        split = {"SUMO": world.sumo_step_wall_s, "snapshot": world.snapshot_wall_s,
                 **{p: agent_parts.get(p, 0.0) for p in parts[2:-1]}}
        split["rest"] = wall_s - sum(split.values())
        forward_s, forward_cpu_s, rig_s = isolated_s(agent, context.net)
        bare_s = world.sumo_step_wall_s + steps * (forward_s + rig_s)
        sim_s = record.duration_game_s
        loop_cpu_ms = clock.cpu_s.get("forward", 0.0) / steps * 1e3 if clock else 0.0
        print(f"{town:7} {world.traffic.population.vehicles:4d} {sim_s:6.1f} {wall_s:6.2f} {sim_s / wall_s:6.1f} | "
              f"{'':19}" + " ".join(f"{split[p] / steps * 1e3:8.2f}" for p in parts)
              + f" {wall_s / steps * 1e3:6.2f} | {'':9} {forward_s * 1e3:5.2f} {rig_s * 1e3:5.2f} | {wall_s / bare_s:9.2f}"
              + f" | {'':15}{loop_cpu_ms:5.2f} {forward_cpu_s * 1e3:8.2f}")


if __name__ == "__main__":
    main()
