"""Made the traces in this folder: a learned agent on one eval route, every 0.2 s while its route index is in [LO, HI].

    python trace.py NET ROUTE LO HI [CHECKPOINT]      # e.g. town05 2 100 200 (the shipped checkpoint)
    ROUTE_SEED=2000 python trace.py ...               # the routes of `eval --seed 2000` (default 1000)
    LIDAR_BRAKE=1 python trace.py ...                 # the agent of `eval --lidar-brake`
    AIM_INDEX=1.0 python trace.py ...                 # the agent of `eval --aim-index 1.0`
    ENSEMBLE=PT,PT python trace.py ...                # the agent of `eval --ensemble PT PT` (2026-12-18-ensemble3)

Columns: time, route index, the ego's position (m) and heading (rad, 0 east, counter-clockwise),
speed (m/s), the SUMO letter of the ego's next light and the distance to its stop line (m), the
light head's output (nan without one), throttle, brake, steer, wp1 and wp3 (ego frame, m), the
controller's desired speed (m/s), whether it creeps, the SUMO lane. Position, heading and wp3's
lateral coordinate were added in 2026-12-18-ensemble3 (the traces before have none). The last line is the
route's infractions.
"""
import os
import sys
from pathlib import Path

from metdrive_sumo.agents.registry import AgentSpec, make_agent
from metdrive_sumo.control.pid import ControllerConfig
from metdrive_sumo.evaluation.runner import run_route
from metdrive_sumo.evaluation.suite import random_route_jobs

net, index, lo, hi = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
route_seed = int(os.environ.get("ROUTE_SEED", "1000"))
jobs = {job.index: job for job in random_route_jobs([net], index + 1, 1000.0, "dense", route_seed)}  # as `eval --seed S`
lidar_brake = bool(os.environ.get("LIDAR_BRAKE"))
aim_index = float(os.environ.get("AIM_INDEX", ControllerConfig.aim_index))
ensemble = tuple(Path(path) for path in os.environ.get("ENSEMBLE", "").split(",") if path)
agent = make_agent(AgentSpec("metdrive", sys.argv[5] if len(sys.argv) > 5 else None, lidar_brake=lidar_brake,
                             aim_index=aim_index, ensemble=ensemble))


class Trace:
    def on_start(self, job, world) -> None: ...

    def on_step(self, s, c, infractions) -> None:
        tick = round(s.time_s * 10)
        if not (lo <= s.route_index <= hi and abs(s.time_s * 10 - tick) < 1e-6 and tick % 2 == 0):
            return
        light, result, outputs, wp = s.ego_light, agent.last_result, agent.last_outputs, agent.last_waypoints
        head = float(outputs["light"][0]) if outputs is not None and "light" in outputs else float("nan")
        print(f"t={s.time_s:6.1f} i={s.route_index:4d} xy={s.ego.x_m:6.1f},{s.ego.y_m:6.1f} h={s.ego.heading_rad:+.2f}"
              f" v={s.ego.speed_mps:5.2f} light={light.state if light else '-'}"
              f" d={light.distance_m if light else float('nan'):6.1f} head={head:.2f} thr={c.throttle:.2f}"
              f" br={c.brake:.2f} st={c.steer:+.2f} wp1={wp[1][0]:.2f},{wp[1][1]:+.2f}"
              f" wp3={wp[-1][0]:.2f},{wp[-1][1]:+.2f}"
              f" des={result.desired_speed_mps:.2f} creep={result.creeping} lane={s.ego_lane_id}"
              + (" INF:" + ";".join(i.key for i in infractions) if infractions else ""))

    def on_end(self, record) -> None:
        print(record.infractions)


run_route(jobs[index], agent, [Trace()])
