"""Sensor synthesizer speed on a real libsumo run in dense traffic, against a bare SUMO step.

A town is filled with background traffic (metdrive_sumo.world.traffic); one moving background car
is taken as the ego, its neighbours within --context-m read with a libsumo context subscription.
Per rig (lite, paper) it prints the median ms/frame and frames/s of camera, LiDAR and BEV and their
ratio to one bare libsumo.simulationStep(). Times are CPU time of this process (one core), so other
load on a shared machine does not inflate them.

    python bench/bench_sensors.py --town town10 --frames 200 --save-frames results/frames
"""

from __future__ import annotations

import argparse
import contextlib
import itertools
import math
import time
from collections.abc import Iterator
from pathlib import Path

import cv2
import libsumo
import numpy as np

from metdrive_sumo.sensors import RigConfig, SensorRig, TownGeometry, lidar_to_bev
from metdrive_sumo.types import ActorKind, Actors, EgoState, Snapshot
from metdrive_sumo.world.sumo import heading_from_sumo_deg, read_net
from metdrive_sumo.world.towns import resolve_net
from metdrive_sumo.world.traffic import Population, Traffic

PARTS = ("camera", "lidar", "bev")


def dense_run(net_path: Path, population: Population, context_m: float, warmup_steps: int,
              seed: int) -> Iterator[tuple[Snapshot, float]]:
    """Yield (snapshot around the ego car, CPU seconds of the bare simulationStep that produced it)."""
    net = read_net(net_path)
    libsumo.start(["sumo", "--net-file", str(net_path), "--step-length", "0.05", "--seed", str(seed),
                   "--no-step-log", "true", "--no-warnings", "true", "--pedestrian.model", "striping",
                   "--time-to-teleport", "60"])
    try:
        Traffic.define_types()
        traffic = Traffic(net, population, np.random.default_rng(seed))
        traffic.spawn_initial()
        for step in range(warmup_steps):
            libsumo.simulationStep()
            if step % 20 == 0:
                traffic.maintain()  # keeps the population fixed, as the world does every second
        ego_id = busiest_car()
        for domain in (libsumo.CMD_GET_VEHICLE_VARIABLE, libsumo.CMD_GET_PERSON_VARIABLE):
            libsumo.vehicle.subscribeContext(ego_id, domain, context_m,
                                             [libsumo.VAR_POSITION, libsumo.VAR_ANGLE, libsumo.VAR_TYPE])
        for step in itertools.count():
            started = time.process_time()
            libsumo.simulationStep()
            step_s = time.process_time() - started
            if step % 20 == 0:
                traffic.maintain()
            if ego_id not in libsumo.vehicle.getIDList():
                return
            yield read_snapshot(ego_id, traffic), step_s
    finally:
        libsumo.close()


def busiest_car() -> str:
    """The moving passenger car with the most vehicles within 40 m."""
    vehicles = libsumo.vehicle.getIDList()
    cars = [v for v in vehicles if libsumo.vehicle.getTypeID(v).startswith("car") and libsumo.vehicle.getSpeed(v) > 3]
    xy = np.array([libsumo.vehicle.getPosition(v) for v in vehicles])
    neighbours = [int((np.hypot(*(xy - libsumo.vehicle.getPosition(v)).T) < 40).sum()) for v in cars]
    return cars[int(np.argmax(neighbours))]


def read_snapshot(ego_id: str, traffic: Traffic) -> Snapshot:
    """The ego car and its context as a Snapshot (vehicle positions are front bumpers: moved to centres)."""
    results = dict(libsumo.vehicle.getContextSubscriptionResults(ego_id))
    results.pop(ego_id, None)
    me = traffic.type_by_id[libsumo.vehicle.getTypeID(ego_id)]
    heading = float(heading_from_sumo_deg(libsumo.vehicle.getAngle(ego_id)))
    front_x, front_y = libsumo.vehicle.getPosition(ego_id)
    ego = EgoState(front_x - math.cos(heading) * me.length_m / 2, front_y - math.sin(heading) * me.length_m / 2,
                   heading, libsumo.vehicle.getSpeed(ego_id), length_m=me.length_m, width_m=me.width_m,
                   height_m=me.height_m)
    types = [traffic.type_by_id[r[libsumo.VAR_TYPE]] for r in results.values()]
    headings = np.asarray(heading_from_sumo_deg([r[libsumo.VAR_ANGLE] for r in results.values()]), dtype=np.float64)
    kind = np.array([t.kind for t in types], dtype=np.int8)
    length = np.array([t.length_m for t in types])
    back = np.where(kind == ActorKind.PEDESTRIAN, 0.0, length / 2)
    xy = np.array([r[libsumo.VAR_POSITION] for r in results.values()]).reshape(-1, 2)
    xy = xy - np.column_stack([np.cos(headings), np.sin(headings)]) * back[:, None]
    actors = Actors(tuple(results), kind, xy, headings, length, np.array([t.width_m for t in types]),
                    np.array([t.height_m for t in types]), np.zeros(len(types)),
                    np.array([t.color_rgb for t in types], np.uint8).reshape(-1, 3))
    tls = {t: libsumo.trafficlight.getRedYellowGreenState(t) for t in libsumo.trafficlight.getIDList()}
    return Snapshot(libsumo.simulation.getTime(), ego, actors, tls)


def bev_image(bev: np.ndarray) -> np.ndarray:
    """BEV channels as an RGB picture (forward up): ground blue, obstacles yellow, target point grey."""
    rgb = np.zeros(bev.shape[1:] + (3,), np.float32)
    rgb[..., 2] += np.sqrt(bev[0])
    rgb[..., :2] += np.sqrt(bev[1])[..., None]
    if len(bev) > 2:
        rgb += bev[2][..., None] * 0.5
    return (np.clip(rgb, 0, 1) * 255).astype(np.uint8)


def observe_timed(rig: SensorRig, snapshot: Snapshot, rng: np.random.Generator,
                  target_world_xy_m: np.ndarray) -> tuple[dict[str, float], np.ndarray, np.ndarray]:
    """(CPU seconds per part, camera image, BEV) of one frame."""
    t0 = time.process_time()
    rgb = rig.camera.render(snapshot)
    t1 = time.process_time()
    points = rig.lidar.scan(snapshot, rng)
    t2 = time.process_time()
    bev = lidar_to_bev(points, rig.config.bev, rig.world_to_lidar_xy(snapshot, target_world_xy_m))
    t3 = time.process_time()
    return {"camera": t1 - t0, "lidar": t2 - t1, "bev": t3 - t2}, rgb, bev


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--town", default="town10")
    parser.add_argument("--vehicles", type=int, default=450)
    parser.add_argument("--pedestrians", type=int, default=150)
    parser.add_argument("--context-m", type=float, default=150.0, help="radius of the actors put in the snapshot")
    parser.add_argument("--frames", type=int, default=200)
    parser.add_argument("--warmup-steps", type=int, default=600)
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--save-frames", type=Path, default=None, help="write camera and BEV PNGs here")
    parser.add_argument("--frame-every", type=int, default=50, help="save every n-th frame")
    args = parser.parse_args()

    net_path = resolve_net(args.town)
    geometry = TownGeometry.from_net(net_path)
    rigs = {name: SensorRig(RigConfig.preset(name), geometry) for name in ("lite", "paper")}
    seconds: dict[str, list[float]] = {f"{rig}/{part}": [] for rig in rigs for part in (*PARTS, "all")}
    step_s, scene, near = [], [], []
    rng = np.random.default_rng(args.seed)
    run = dense_run(net_path, Population(args.vehicles, args.pedestrians), args.context_m, args.warmup_steps, args.seed)
    with contextlib.closing(run):  # closing the run closes SUMO
        for frame, (snapshot, sumo_s) in enumerate(itertools.islice(run, args.frames)):
            step_s.append(sumo_s)
            ego = snapshot.ego
            scene.append(len(snapshot.actors))
            near.append(int((np.hypot(*(snapshot.actors.xy_m - [ego.x_m, ego.y_m]).T) < 40.0).sum()))
            target = np.array([[ego.x_m + 20 * math.cos(ego.heading_rad), ego.y_m + 20 * math.sin(ego.heading_rad)]])
            for name, rig in rigs.items():
                parts, rgb, bev = observe_timed(rig, snapshot, rng, target)
                for part, part_s in parts.items():
                    seconds[f"{name}/{part}"].append(part_s)
                seconds[f"{name}/all"].append(sum(parts.values()))
                if args.save_frames is not None and frame % args.frame_every == 0:
                    args.save_frames.mkdir(parents=True, exist_ok=True)
                    stem = args.save_frames / f"{args.town}_{frame:04d}_{name}"
                    cv2.imwrite(f"{stem}_camera.png", rgb[:, :, ::-1])
                    cv2.imwrite(f"{stem}_bev.png", bev_image(bev)[:, :, ::-1])

    sumo_ms = 1e3 * float(np.median(step_s))
    print(f"{args.town}: {len(step_s)} frames, {np.mean(scene):.0f} actors in the {args.context_m:.0f} m context, "
          f"{np.mean(near):.0f} within 40 m; bare simulationStep {sumo_ms:.2f} ms (median) with "
          f"{args.vehicles} vehicles, {args.pedestrians} pedestrians")
    print(f"{'sensor':<14}{'ms/frame':>10}{'frames/s':>10}{'x SUMO step':>13}")
    for label, values in seconds.items():
        ms = 1e3 * float(np.median(values))
        print(f"{label:<14}{ms:>10.2f}{1e3 / ms:>10.0f}{ms / sumo_ms:>13.2f}")


if __name__ == "__main__":
    main()
