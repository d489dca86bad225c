"""Trace a learned agent's standstills in one staged light episode: every 0.5 s while the ego stands,
its light's state, what the controller and the light head said, and the road users within the
clear-way cone of branch ``light-gate``'s agents.safety (30 m, 35 degrees of the heading; wider here,
40 degrees, to show what is just outside it) with their distance, bearing (left positive) and speed.

    python results/traffic-lights/trace_standstill.py FAMILY EPISODE_ID CHECKPOINT \
        [--seed 0] [--light-threshold P] [--backend onnxruntime]

for example ``turn-right-pedestrians turn-right-pedestrians-town03-1 CK`` (the seed-0 stall of
results/traffic-lights/README.md).
"""

import argparse
import math

import libsumo as traci

from metdrive_sumo.agents.registry import AgentSpec, make_agent
from metdrive_sumo.data.features import to_ego_frame
from metdrive_sumo.studies.traffic_lights import run_study_job, study_jobs

CONE_RANGE_M, CONE_HALF_ANGLE_DEG = 30.0, 40.0
STANDING_MPS = 0.1
EVERY_STEPS = 10  # simulation steps of 0.05 s


class StandstillTrace:
    """A text row every ``EVERY_STEPS`` simulation steps while the ego stands."""

    def __init__(self, agent: object) -> None:
        self.agent, self.rows, self.steps = agent, [], 0

    def on_start(self, job: object, world: object) -> None:
        pass

    def on_step(self, snapshot, control, infractions) -> None:
        self.steps += 1
        ego = snapshot.ego
        if ego.speed_mps >= STANDING_MPS or self.steps % EVERY_STEPS:
            return
        result, outputs = self.agent.last_result, self.agent.last_outputs
        light = f"{float(outputs['light'][0]):.2f}" if "light" in outputs else "-"
        state = snapshot.ego_light.state if snapshot.ego_light is not None else "-"
        near = []
        for kind, domain in (("person", traci.person), ("vehicle", traci.vehicle)):
            for actor_id in domain.getIDList():
                if actor_id == "ego":
                    continue
                forward_m, left_m = to_ego_frame(domain.getPosition(actor_id), ego.x_m, ego.y_m, ego.heading_rad)
                distance_m, bearing_deg = math.hypot(forward_m, left_m), math.degrees(math.atan2(left_m, forward_m))
                if distance_m < CONE_RANGE_M and abs(bearing_deg) < CONE_HALF_ANGLE_DEG:
                    near.append(f"{kind} {actor_id} {distance_m:.0f} m {bearing_deg:+.0f} deg "
                                f"{domain.getSpeed(actor_id):.1f} m/s")
        self.rows.append(f"t {snapshot.time_s:6.1f} light {state} head {light} desired {result.desired_speed_mps:4.2f} "
                         f"creep {int(result.creeping)} blocked {int(result.creep_blocked)} | " + "; ".join(near))

    def on_end(self, record: object) -> None:
        pass


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("family")
    parser.add_argument("episode")
    parser.add_argument("checkpoint")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--light-threshold", type=float, default=AgentSpec.light_threshold)
    parser.add_argument("--backend", default=AgentSpec.backend, help="the study's runs used onnxruntime")
    args = parser.parse_args()
    jobs = study_jobs("scenarios/traffic_lights.toml", episodes=20, seed=args.seed, families=[args.family])
    job = next((j for j in jobs if j.route.route_id == args.episode), None)
    if job is None:
        parser.error(f"no episode {args.episode!r} in family {args.family!r} at seed {args.seed}")
    agent = make_agent(AgentSpec("metdrive", args.checkpoint, light_threshold=args.light_threshold,
                                 backend=args.backend))
    trace = StandstillTrace(agent)
    record, encounters = run_study_job(job, agent, [trace])
    print(record.status, "|", "; ".join(f"{e.tls_id}: {e.verdict().kind}" for e in encounters))
    print("\n".join(trace.rows))


if __name__ == "__main__":
    main()
