"""Trace a learned agent's pedestrian collisions on one held-out route: every other step of the 5 s
before each collision, the ego's speed, lane and controls, what the safety rules said, and the
pedestrians within 12 m.

    python results/lite-checkpoints/experiments/2026-12-21-light-path-head/trace_pedestrian_collisions.py \
        town02 1001 CHECKPOINT [--light-threshold P]
"""

import argparse

import libsumo as traci

from metdrive_sumo.agents.registry import AgentSpec, make_agent
from metdrive_sumo.evaluation.runner import RouteJob, run_route

NEAR_M = 12.0
BEFORE_STEPS = 50


class Trace:
    """One text row per step; an infraction adds a row of its own."""

    def __init__(self, agent: object) -> None:
        self.agent, self.rows = agent, []

    def on_start(self, job: object, world: object) -> None:
        pass

    def on_step(self, snapshot, control, infractions) -> None:
        ego, result, outputs = snapshot.ego, self.agent.last_result, self.agent.last_outputs
        light = f"{float(outputs['light'][0]):.2f}" if "light" in outputs else "-"
        near = []
        for pid in traci.person.getIDList():
            x_m, y_m = traci.person.getPosition(pid)
            distance_m = ((x_m - ego.x_m) ** 2 + (y_m - ego.y_m) ** 2) ** 0.5
            if distance_m < NEAR_M:
                near.append(f"{pid} {distance_m:.1f} m on {traci.person.getLaneID(pid)} {traci.person.getSpeed(pid):.1f} m/s")
        self.rows.append(f"t {snapshot.time_s:6.2f} ego {ego.speed_mps:4.1f} m/s on {traci.vehicle.getLaneID('ego')} "
                         f"desired {result.desired_speed_mps:4.1f} safety_stop {int(result.safety_stop)} light {light} "
                         f"throttle {control.throttle:.2f} brake {control.brake:.2f} | " + "; ".join(near))
        self.rows += [f"   {i.key}: {i.text}" for i in infractions if i.key == "collisions_pedestrian"]

    def on_end(self, record: object) -> None:
        pass


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("net")
    parser.add_argument("seed", type=int)
    parser.add_argument("checkpoint")
    parser.add_argument("--light-threshold", type=float, default=AgentSpec.light_threshold)
    args = parser.parse_args()
    agent = make_agent(AgentSpec("metdrive", args.checkpoint, light_threshold=args.light_threshold))
    trace = Trace(agent)
    record = run_route(RouteJob(net=args.net, seed=args.seed, route_length_m=1000.0, traffic="dense"), agent, [trace])
    print(record.status)
    for hit in [i for i, row in enumerate(trace.rows) if row.startswith("   ")]:
        print("\n".join(trace.rows[max(0, hit - BEFORE_STEPS) : hit + 3 : 2]))
        print("----")


if __name__ == "__main__":
    main()
