"""Trace the expert's collisions in one study episode: the ego and every vehicle within 15 m of it,
each step around each collision.

    python results/traffic-lights/expert-faults/trace_collisions.py red-runners red-runners-town03-3
"""

import sys

import libsumo as traci

from metdrive_sumo.agents.expert import ExpertAgent
from metdrive_sumo.studies.traffic_lights import run_study_job, study_jobs

NEAR_M = 15.0
BEFORE_STEPS, AFTER_STEPS = 60, 5


class Trace:
    """One text row per step: the ego's pose, speed, lane and controls, then the vehicles near it."""

    def on_start(self, job: object, world: object) -> None:
        self.world, self.rows = world, []

    def on_step(self, snapshot, control, infractions) -> None:
        ego = snapshot.ego
        near = []
        for vid in traci.vehicle.getIDList():
            x_m, y_m = traci.vehicle.getPosition(vid)
            distance_m = ((x_m - ego.x_m) ** 2 + (y_m - ego.y_m) ** 2) ** 0.5
            if vid != "ego" and distance_m < NEAR_M:
                near.append(f"{vid}@({x_m:.1f},{y_m:.1f}) {traci.vehicle.getSpeed(vid):.1f} m/s "
                            f"angle {traci.vehicle.getAngle(vid):.0f} lane {traci.vehicle.getLaneID(vid)} d {distance_m:.1f}")
        self.rows.append(f"t {self.world.time_s:7.2f} ego ({ego.x_m:.1f},{ego.y_m:.1f}) {ego.speed_mps:.2f} m/s "
                         f"lane {traci.vehicle.getLaneID('ego')} throttle {control.throttle:.2f} brake {control.brake:.2f} "
                         f"steer {control.steer:.2f} | " + "; ".join(near))
        self.rows += [f"   {infraction.key}: {infraction.text}" for infraction in infractions]

    def on_end(self, record: object) -> None:
        pass


def main() -> None:
    family, episode = sys.argv[1:3]
    job = next(j for j in study_jobs("scenarios/traffic_lights.toml", episodes=20, families=[family])
               if j.route.route_id == episode)
    trace = Trace()
    record, _ = run_study_job(job, ExpertAgent(), [trace])
    print(record.status)
    hits = [i for i, row in enumerate(trace.rows) if row.startswith("   ")]
    shown: set[int] = set()
    for hit in hits:
        for i in range(max(0, hit - BEFORE_STEPS), min(len(trace.rows), hit + AFTER_STEPS)):
            if i not in shown and (i % 5 == 0 or i > hit - 10 or i in hits):
                print(trace.rows[i])
                shown.add(i)
        print("----")


if __name__ == "__main__":
    main()
