"""Made the turn traces in this folder: an agent on one eval route, every 0.25 s while it is near a point.

    python turn_trace.py NET ROUTE X_M Y_M RADIUS_M AGENT [CHECKPOINT]   # e.g. town02 4 170 10 22 expert

Columns: time (s), ego position (m), speed (m/s), steer, the SUMO lane, and for a learned agent its
wp1 and wp3 (ego frame, m: forward, left). The last line counts the route's infractions by kind.
"""
import sys

from metdrive_sumo.agents.registry import AgentSpec, make_agent
from metdrive_sumo.evaluation.runner import run_route
from metdrive_sumo.evaluation.suite import random_route_jobs

net, index = sys.argv[1], int(sys.argv[2])
x0_m, y0_m, radius_m, kind = float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5]), sys.argv[6]
jobs = {job.index: job for job in random_route_jobs([net], index + 1, 1000.0, "dense", 1000)}  # as `eval --seed 1000`
agent = make_agent(AgentSpec(kind, sys.argv[7]) if len(sys.argv) > 7 else AgentSpec(kind))


class Trace:
    def __init__(self) -> None:
        self.last_quarter = -1

    def on_start(self, job, world) -> None: ...

    def on_step(self, s, c, infractions) -> None:
        quarter = int(s.time_s * 4 + 1e-6)
        near = (s.ego.x_m - x0_m) ** 2 + (s.ego.y_m - y0_m) ** 2 < radius_m ** 2
        if not near or quarter == self.last_quarter:
            return
        self.last_quarter = quarter
        wp = getattr(agent, "last_waypoints", None)
        plan = f" wp1={wp[1][0]:.2f},{wp[1][1]:+.2f} wp3={wp[-1][0]:.2f},{wp[-1][1]:+.2f}" if wp is not None else ""
        print(f"t={s.time_s:6.2f} x={s.ego.x_m:6.1f} y={s.ego.y_m:6.1f} v={s.ego.speed_mps:4.1f} st={c.steer:+.2f}"
              f" lane={s.ego_lane_id}{plan}" + (" INF:" + ";".join(i.key for i in infractions) if infractions else ""))

    def on_end(self, record) -> None:
        print({key: len(found) for key, found in record.infractions.items() if found})


run_route(jobs[index], agent, [Trace()])
