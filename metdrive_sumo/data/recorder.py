"""MCAP episode recorder: a loop callback writing one Foxglove-ready recording per episode.

It renders the sensor rig on every policy step (the snapshots the agent acts on) and writes the
topics of :mod:`metdrive_sumo.data.episode` with simulation time as log time, zstd chunks. The
file is written under a hidden temporary name and renamed when the episode ends, so the target
path never holds a half-written file; used as a context manager around ``run_route`` it also
deletes the temporary file when the episode fails with an exception.
"""

from __future__ import annotations

import importlib.metadata
import json
import math
import os
from pathlib import Path

import foxglove
import numpy as np
from foxglove.channels import CompressedImageChannel, FrameTransformsChannel, PointCloudChannel, SceneUpdateChannel
from foxglove.mcap import MCAPCompression, MCAPWriteOptions
from foxglove.messages import (Color, CompressedImage, CubePrimitive, FrameTransform, FrameTransforms,
                               LinePrimitive, PackedElementField, PackedElementFieldNumericType, Point3, PointCloud,
                               Pose, Quaternion, SceneEntity, SceneUpdate, Timestamp, Vector3)

from metdrive_sumo.agents.base import Agent
from metdrive_sumo.data import episode as fmt
from metdrive_sumo.data.features import encode_camera_jpeg, next_target, to_ego_frame
from metdrive_sumo.errors import UserError
from metdrive_sumo.evaluation.criteria import Infraction, RouteRecord
from metdrive_sumo.evaluation.runner import RouteJob
from metdrive_sumo.evaluation.suite import net_label
from metdrive_sumo.sensors import RigConfig, SensorRig
from metdrive_sumo.types import Control, Snapshot
from metdrive_sumo.world.sumo import SumoWorld

EGO_RGBA = (0.9, 0.1, 0.1, 1.0)
ROUTE_RGBA = (0.1, 0.5, 1.0, 0.8)
LIDAR_FIELDS = ("x", "y", "z", "intensity")  # float32 each


def _object_schema(**properties: str | list[str]) -> dict:
    return {"type": "object", "properties": {name: {"type": kind} for name, kind in properties.items()}}


JSON_SCHEMAS = {
    fmt.EGO: _object_schema(**dict.fromkeys(
        ("time_s", "x_m", "y_m", "heading_rad", "speed_mps", "steer_angle_rad", "steer", "throttle", "brake",
         "route_index", "length_m", "width_m"), "number")),
    fmt.TARGET: _object_schema(**dict.fromkeys(("x_m", "y_m", "ego_x_m", "ego_y_m", "command"), "number")),
    fmt.LIGHT: _object_schema(tls_id=["string", "null"], link_index=["integer", "null"], state=["string", "null"],
                              distance_m=["number", "null"]),
    fmt.CONTROL: _object_schema(steer="number", throttle="number", brake="number", perturbed="boolean"),
    fmt.WAYPOINTS: {"type": "object", "properties": {"waypoints_ego_m": {
        "type": "array", "items": {"type": "array", "items": {"type": "number"}}}}},
}
NO_LIGHT = {"tls_id": None, "link_index": None, "state": None, "distance_m": None}


def _yaw(heading_rad: float) -> Quaternion:
    return Quaternion(x=0.0, y=0.0, z=math.sin(heading_rad / 2), w=math.cos(heading_rad / 2))


def _quaternion(rotation: np.ndarray) -> Quaternion:
    """A rotation matrix (columns = the child frame's axes in the parent frame) as a unit quaternion."""
    m = rotation
    w = math.sqrt(max(0.0, 1.0 + m[0, 0] + m[1, 1] + m[2, 2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1.0 + m[0, 0] - m[1, 1] - m[2, 2])) / 2, m[2, 1] - m[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1.0 - m[0, 0] + m[1, 1] - m[2, 2])) / 2, m[0, 2] - m[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1.0 - m[0, 0] - m[1, 1] + m[2, 2])) / 2, m[1, 0] - m[0, 1])
    return Quaternion(x=x, y=y, z=z, w=w)


def _color(rgba: tuple[float, ...]) -> Color:
    return Color(r=rgba[0], g=rgba[1], b=rgba[2], a=rgba[3])


def _timestamp(log_time_ns: int) -> Timestamp:
    return Timestamp(log_time_ns // 1_000_000_000, log_time_ns % 1_000_000_000)


class Recorder:
    """Callback writing `path` (.mcap): sensors, poses, scene and states at the policy rate.

    The agent is asked, right after it acted on a frame, for ``last_waypoints`` ((K, 2) ego-frame
    predictions, optional), ``perturbed`` (bool, optional) and ``checkpoint`` (str, optional).
    """

    def __init__(self, path: str | Path, agent: Agent, rig: RigConfig | None = None, jpeg_quality: int = 90) -> None:
        self.path = Path(path)
        if self.path.suffix != ".mcap":
            raise UserError(f"recording path must end in .mcap, got {self.path}")
        if self.path.is_dir():
            raise UserError(f"recording path {self.path} is a directory")
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as error:
            raise UserError(f"cannot make the folder of recording {self.path}: {error.strerror}") from error
        self.agent = agent
        self.rig_config = rig or RigConfig.preset("lite")
        self.jpeg_quality = jpeg_quality
        self.frames = self.perturbed_frames = 0
        self._writer: foxglove.mcap.MCAPWriter | None = None
        self._part = self.path.with_name(f".{self.path.name}.part")

    def __enter__(self) -> Recorder:
        return self

    def __exit__(self, exc_type: object, *exc: object) -> None:
        if exc_type is not None:
            self.discard()

    def discard(self) -> None:
        """Close and delete an unfinished recording."""
        if self._writer is not None:
            self._writer.close()
            self._writer = None
        self._part.unlink(missing_ok=True)

    def on_start(self, job: RouteJob, world: SumoWorld) -> None:
        self._part.unlink(missing_ok=True)
        self._route = world.route
        self._rig = SensorRig.shared(self.rig_config, world.net)  # the agent's own, if it has the same sensors
        self._rng = np.random.default_rng(job.seed)
        self._steps_per_frame = job.steps_per_action
        self._frames_per_route_line = max(1, round(job.policy_hz))
        self._steps, self.frames, self.perturbed_frames, self._awaiting_control = 0, 0, 0, False
        self._context = foxglove.Context()  # channels live as long as their context
        self._writer = foxglove.open_mcap(self._part, context=self._context, writer_options=MCAPWriteOptions(
            compression=MCAPCompression.Zstd, compression_threads=0))
        self._open_channels(self._context)
        info = fmt.EpisodeInfo(
            net=job.net, town=net_label(job.net), seed=job.seed, route_id=job.route_id,
            route_edges=tuple(world.route.edges), route_length_m=world.route.length_m, traffic=job.traffic, agent=getattr(self.agent, "name", ""),
            checkpoint=str(getattr(self.agent, "checkpoint", "")), version=importlib.metadata.version("metdrive-sumo"),
            policy_hz=job.policy_hz, step_length_s=job.step_length_s)
        self._writer.write_metadata("episode", info.to_metadata())
        self._writer.write_metadata("rig", fmt.rig_metadata(self.rig_config))
        route = world.route
        self._writer.write_metadata("route", {
            "points_xy_m": _json(np.round(route.points_xy_m, 3)), "target_xy_m": _json(route.target_xy_m),
            "target_commands": _json(route.target_commands)})
        self._route_line = LinePrimitive(points=[Point3(x=float(x), y=float(y), z=0.1)
                                                 for x, y in route.points_xy_m[::2]],
                                         thickness=0.4, color=_color(ROUTE_RGBA))
        self._static_transforms = self._sensor_transforms()
        self._capture(world.snapshot)

    def _open_channels(self, context: foxglove.Context) -> None:
        self._camera = CompressedImageChannel(fmt.CAMERA, context=context)
        self._lidar = PointCloudChannel(fmt.LIDAR, context=context)
        self._tf = FrameTransformsChannel(fmt.TF, context=context)
        self._scene = SceneUpdateChannel(fmt.SCENE, context=context)
        self._json_channels = {topic: foxglove.Channel(topic, schema=schema, context=context)
                               for topic, schema in JSON_SCHEMAS.items()}
        self._lidar_fields = [PackedElementField(name=name, offset=4 * i, type=PackedElementFieldNumericType.Float32)
                              for i, name in enumerate(LIDAR_FIELDS)]

    def _sensor_transforms(self) -> list[FrameTransform]:
        camera, lidar = self.rig_config.camera, self.rig_config.lidar
        pitch = math.radians(camera.pitch_deg)
        ct, st = math.cos(pitch), math.sin(pitch)
        optical = np.array([[0.0, -st, ct], [-1.0, 0.0, 0.0], [0.0, -ct, -st]])  # columns: right, down, forward
        return [
            FrameTransform(parent_frame_id="ego", child_frame_id="camera", rotation=_quaternion(optical),
                           translation=Vector3(x=camera.mount_x_m, y=camera.mount_y_m, z=camera.mount_z_m)),
            FrameTransform(parent_frame_id="ego", child_frame_id="lidar", rotation=_yaw(0.0),
                           translation=Vector3(x=lidar.mount_x_m, y=lidar.mount_y_m, z=lidar.mount_z_m)),
        ]

    def on_step(self, snapshot: Snapshot, control: Control, infractions: list[Infraction]) -> None:
        self._steps += 1
        if self._awaiting_control:  # the agent has just acted on the last captured frame
            self._write_decision(control)
        if self._steps % self._steps_per_frame == 0:
            self._capture(snapshot)

    def on_end(self, record: RouteRecord) -> None:
        s = record.scores
        self._writer.write_metadata("result", {
            "status": record.status, "score_composed": str(s.score_composed), "score_route": str(s.score_route),
            "score_penalty": str(s.score_penalty), "duration_game_s": str(record.duration_game_s),
            "infractions": _json({k: list(v) for k, v in record.infractions.items()})})
        self._writer.close()
        self._writer = None
        os.replace(self._part, self.path)

    def _capture(self, snapshot: Snapshot) -> None:
        """Render and write one frame: the snapshot the agent is about to act on."""
        ego, log_time = snapshot.ego, round(snapshot.time_s * 1e9)
        stamp = _timestamp(log_time)
        target_xy, command = next_target(self._route, snapshot.route_index)
        rgb = self._rig.image(snapshot)
        jpeg = encode_camera_jpeg(rgb, self.jpeg_quality)
        self._camera.log(CompressedImage(timestamp=stamp, frame_id="camera", data=jpeg.tobytes(), format="jpeg"),
                         log_time=log_time)
        points = np.ascontiguousarray(self._rig.scan(snapshot, self._rng), np.float32)
        self._lidar.log(PointCloud(timestamp=stamp, frame_id="lidar", point_stride=4 * len(LIDAR_FIELDS),
                                   fields=self._lidar_fields, data=points.tobytes()), log_time=log_time)
        ego_pose = FrameTransform(timestamp=stamp, parent_frame_id="map", child_frame_id="ego", rotation=_yaw(
            ego.heading_rad), translation=Vector3(x=ego.x_m, y=ego.y_m, z=0.0))
        self._tf.log(FrameTransforms(transforms=[ego_pose, *self._static_transforms]), log_time=log_time)
        self._scene.log(self._scene_update(snapshot, stamp), log_time=log_time)
        self._log(fmt.EGO, log_time, time_s=snapshot.time_s, x_m=ego.x_m, y_m=ego.y_m, heading_rad=ego.heading_rad,
                  speed_mps=ego.speed_mps, steer_angle_rad=ego.steer_angle_rad, steer=ego.steer,
                  throttle=ego.throttle, brake=ego.brake, route_index=snapshot.route_index, length_m=ego.length_m,
                  width_m=ego.width_m)
        ego_x, ego_y = to_ego_frame(target_xy, ego.x_m, ego.y_m, ego.heading_rad).tolist()
        self._log(fmt.TARGET, log_time, x_m=float(target_xy[0]), y_m=float(target_xy[1]), ego_x_m=ego_x, ego_y_m=ego_y,
                  command=command)
        light = snapshot.ego_light
        self._log(fmt.LIGHT, log_time, **(NO_LIGHT if light is None else {
            "tls_id": light.tls_id, "link_index": light.link_index, "state": light.state,
            "distance_m": light.distance_m}))
        self._frame_log_time, self._awaiting_control = log_time, True
        self.frames += 1

    def _scene_update(self, snapshot: Snapshot, stamp: Timestamp) -> SceneUpdate:
        a, ego = snapshot.actors, snapshot.ego
        cubes = [CubePrimitive(pose=Pose(position=Vector3(x=float(x), y=float(y), z=float(h) / 2), orientation=_yaw(
            float(yaw))), size=Vector3(x=float(length), y=float(width), z=float(h)), color=Color(
            r=r / 255, g=g / 255, b=b / 255, a=1.0))
            for (x, y), yaw, length, width, h, (r, g, b) in zip(a.xy_m.tolist(), a.heading_rad.tolist(),
                                                                a.length_m.tolist(), a.width_m.tolist(),
                                                                a.height_m.tolist(), a.color_rgb.tolist())]
        cubes.append(CubePrimitive(pose=Pose(position=Vector3(x=ego.x_m, y=ego.y_m, z=ego.height_m / 2),
                                             orientation=_yaw(ego.heading_rad)),
                                   size=Vector3(x=ego.length_m, y=ego.width_m, z=ego.height_m), color=_color(EGO_RGBA)))
        entities = [SceneEntity(timestamp=stamp, frame_id="map", id=fmt.ACTORS_ENTITY, cubes=cubes)]
        if self.frames % self._frames_per_route_line == 0:
            entities.append(SceneEntity(timestamp=stamp, frame_id="map", id="route", lines=[self._route_line]))
        return SceneUpdate(entities=entities)

    def _write_decision(self, control: Control) -> None:
        """The control the agent chose on the last captured frame, and what it tells about it."""
        self._awaiting_control = False
        perturbed = bool(getattr(self.agent, "perturbed", False))
        self.perturbed_frames += perturbed
        self._log(fmt.CONTROL, self._frame_log_time, steer=control.steer, throttle=control.throttle,
                  brake=control.brake, perturbed=perturbed)
        waypoints = getattr(self.agent, "last_waypoints", None)
        if waypoints is not None:
            self._log(fmt.WAYPOINTS, self._frame_log_time, waypoints_ego_m=np.asarray(waypoints, float).tolist())

    def _log(self, topic: str, log_time: int, **message: object) -> None:
        self._json_channels[topic].log(message, log_time=log_time)


def _json(value: object) -> str:
    return json.dumps(value.tolist() if isinstance(value, np.ndarray) else value)
