"""Drive one route of an evaluation folder again and print when the learned agent's creep starts (with
its light head's reading and the light's state) and every collision (with the ego's speed).

    python results/traffic-lights/trace_creeps.py RUN_DIR ROUTE_ID CHECKPOINT [--backend onnxruntime]
        [--clear-light-threshold P]

for example ``DATA_DIR/cr/eval-3000 town02-9 CK --backend onnxruntime`` (the pedestrian collisions of
results/traffic-lights/README.md, "A clear way to start off").
"""

import argparse
import json
from pathlib import Path

from metdrive_sumo.agents.registry import AgentSpec, make_agent
from metdrive_sumo.evaluation.ledger import Job
from metdrive_sumo.evaluation.runner import run_route


class CreepTrace:
    """A text row at each creep start and each collision."""

    def __init__(self, agent: object) -> None:
        self.agent, self.creeping, self.rows = agent, False, []

    def on_start(self, job: object, world: object) -> None:
        pass

    def on_step(self, snapshot, control, infractions) -> None:
        result = self.agent.last_result
        if result is None:
            return
        state = snapshot.ego_light.state if snapshot.ego_light is not None else "-"
        if result.creeping and not self.creeping:
            light = self.agent.last_outputs.get("light")
            head = f"{float(light[0]):.2f}" if light is not None else "-"
            self.rows.append(f"t {snapshot.time_s:6.1f} creep starts: light {state}, head {head}, "
                             f"ego at ({snapshot.ego.x_m:.1f}, {snapshot.ego.y_m:.1f})")
        self.creeping = result.creeping
        for infraction in infractions:
            if infraction.key.startswith("collisions"):
                self.rows.append(f"t {snapshot.time_s:6.1f} {infraction.key} with {infraction.other_id} at "
                                 f"({infraction.x_m:.1f}, {infraction.y_m:.1f}), ego speed "
                                 f"{snapshot.ego.speed_mps:.2f} m/s, creeping {int(result.creeping)}")

    def on_end(self, record: object) -> None:
        pass


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=Path)
    parser.add_argument("route_id")
    parser.add_argument("checkpoint")
    parser.add_argument("--backend", default=AgentSpec.backend)
    parser.add_argument("--clear-light-threshold", type=float, default=AgentSpec.clear_light_threshold)
    args = parser.parse_args()
    manifest = json.loads((args.run_dir / "manifest.json").read_text())
    job = next((Job.from_json(j) for j in manifest["jobs"] if j["route"]["route_id"] == args.route_id), None)
    if job is None:
        parser.error(f"no route {args.route_id!r} in {args.run_dir}")
    agent = make_agent(AgentSpec("metdrive", args.checkpoint, backend=args.backend,
                                 clear_light_threshold=args.clear_light_threshold))
    trace = CreepTrace(agent)
    record = run_route(job.route, agent, [trace])
    print(record.status, f"DS {record.scores.score_composed:.1f}")
    print("\n".join(trace.rows))


if __name__ == "__main__":
    main()
