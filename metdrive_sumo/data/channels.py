"""The episode's Foxglove channels: one definition for the MCAP recording, the live server and zenoh.

:class:`EpisodeFrames` builds each frame's messages and encodes them (protobuf for the foxglove
types, JSON for the ``metdrive.*`` ones), handing each to a sink with its log time (simulation
time). :class:`EpisodeChannels` is that sink on a ``foxglove.Context``: every sink of an episode
(the MCAP file of :mod:`~metdrive_sumo.data.recorder`, the WebSocket server of
:mod:`~metdrive_sumo.data.live`) hangs on the same context, so each frame is built and logged once.
A distributed worker's job sends the same encoded messages over zenoh
(:mod:`metdrive_sumo.distributed.bridge`), which a watcher logs on its own context unchanged:

========== ======================== ============================================================ ======
topic      schema                   content (units)                                              rate
========== ======================== ============================================================ ======
/camera    foxglove.CompressedImage JPEG, frame ``camera`` (optical: x right, y down, z forward) 10 Hz
/lidar     foxglove.PointCloud      float32 x, y, z (m), intensity (0-1), frame ``lidar``        10 Hz
/tf        foxglove.FrameTransforms map -> ego (m, rad), ego -> camera, ego -> lidar             10 Hz
/scene     foxglove.SceneUpdate     actors and the ego as cubes (m); the route line (1 Hz)       10 Hz
/ego       metdrive.EgoState        pose (m, rad), speed (m/s), steer angle (rad), inputs (0-1)  10 Hz
/target    metdrive.RouteTarget     next target point, world and ego frame (m), its command      10 Hz
/light     metdrive.TrafficLight    the light governing the ego, its SUMO letter, distance (m)   10 Hz
/control   metdrive.Control         steer (-1..1), throttle, brake (0-1) chosen, perturbed flag  10 Hz
/waypoints metdrive.Waypoints       predicted waypoints in the ego frame (m), learned agents     10 Hz
========== ======================== ============================================================ ======

The rate is the policy rate (``RouteJob.policy_hz``, 10 Hz by default).
"""

from __future__ import annotations

import json
import math
from typing import Callable

import foxglove
import numpy as np
from foxglove.messages import (Color, CompressedImage, CubePrimitive, FrameTransform, FrameTransforms,
                               LinePrimitive, PackedElementField, PackedElementFieldNumericType, Point3, PointCloud,
                               Pose, Quaternion, SceneEntity, SceneUpdate, Timestamp, Vector3)

from metdrive_sumo.data.topics import ACTORS_ENTITY, CAMERA, CONTROL, EGO, LIDAR, LIGHT, SCENE, TARGET, TF, WAYPOINTS
from metdrive_sumo.data.features import next_target, to_ego_frame
from metdrive_sumo.sensors import RigConfig
from metdrive_sumo.types import Control, Route, Snapshot

EGO_RGBA = (0.9, 0.1, 0.1, 1.0)
ROUTE_RGBA = (0.1, 0.5, 1.0, 0.8)
LIDAR_FIELDS = ("x", "y", "z", "intensity")  # float32 each


def _number(description: str) -> dict:
    return {"type": "number", "description": description}


def _record(title: str, description: str, **properties: dict) -> dict:
    return {"$schema": "https://json-schema.org/draft/2020-12/schema", "title": title, "description": description,
            "type": "object", "properties": properties, "required": list(properties), "additionalProperties": False}


_NULL_IF_NONE = " (null when no light governs the ego)"
JSON_SCHEMAS: dict[str, dict] = {
    EGO: _record(
        "metdrive.EgoState", "The ego at this frame: pose of its box centre and the inputs applied before it.",
        time_s=_number("simulation time (s)"), x_m=_number("world x, east (m)"), y_m=_number("world y, north (m)"),
        heading_rad=_number("heading, counter-clockwise from east (rad)"), speed_mps=_number("speed (m/s)"),
        steer_angle_rad=_number("front wheel angle, positive left (rad)"),
        steer=_number("applied steer input, -1 right .. 1 left"), throttle=_number("applied throttle, 0..1"),
        brake=_number("applied brake, 0..1"), route_index={
            "type": "integer", "description": "dense route point (1 m apart) nearest the ego"},
        length_m=_number("box length (m)"), width_m=_number("box width (m)")),
    TARGET: _record(
        "metdrive.RouteTarget", "The route's next sparse target point, as the leaderboard hands it to the agent.",
        x_m=_number("world x (m)"), y_m=_number("world y (m)"), ego_x_m=_number("ego frame, forward (m)"),
        ego_y_m=_number("ego frame, left (m)"), command={
            "type": "integer", "enum": [1, 2, 3, 4], "description": "CARLA RoadOption: 1 left, 2 right, 3 straight, "
                                                                    "4 lane follow"}),
    LIGHT: _record(
        "metdrive.TrafficLight", "The traffic light governing the ego's next junction on its route.",
        tls_id={"type": ["string", "null"], "description": "SUMO traffic light id" + _NULL_IF_NONE},
        link_index={"type": ["integer", "null"], "description": "its link the route takes" + _NULL_IF_NONE},
        state={"type": ["string", "null"], "description": "SUMO letter: r red, y yellow, g/G green, o/O off, u red-"
                                                          "yellow, s stop" + _NULL_IF_NONE},
        distance_m={"type": ["number", "null"], "description": "along the route to its stop line (m)" + _NULL_IF_NONE}),
    CONTROL: _record(
        "metdrive.Control", "The control the agent chose on this frame (applied until its next frame).",
        steer=_number("-1 right .. 1 left"), throttle=_number("0..1"), brake=_number("0..1"),
        perturbed={"type": "boolean", "description": "a perturbation (or a learner's stretch) chose it"}),
    WAYPOINTS: _record(
        "metdrive.Waypoints", "The agent's predicted waypoints, 0.5 s apart, in the ego frame of this frame.",
        waypoints_ego_m={"type": "array", "description": "(K, 2) forward, left (m)", "items": {
            "type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2}}),
}
NO_LIGHT = {"tls_id": None, "link_index": None, "state": None, "distance_m": None}


def json_schema(topic: str) -> foxglove.Schema:
    """The named JSON schema of a JSON channel, as the MCAP file and the live server advertise it."""
    schema = JSON_SCHEMAS[topic]
    return foxglove.Schema(name=schema["title"], encoding="jsonschema", data=json.dumps(schema).encode())


FOXGLOVE_TYPES = {CAMERA: CompressedImage, LIDAR: PointCloud, TF: FrameTransforms, SCENE: SceneUpdate}
TOPICS = (*FOXGLOVE_TYPES, *JSON_SCHEMAS)
"""Every topic of an episode: the foxglove-typed ones (protobuf), then the JSON ones."""


def yaw_quaternion(heading_rad: float) -> Quaternion:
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


def sensor_transforms(rig: RigConfig) -> list[FrameTransform]:
    """The static ego -> camera and ego -> lidar mounts of a ``RigConfig``."""
    camera, lidar = rig.camera, rig.lidar
    pitch = math.radians(camera.pitch_deg)
    ct, st = math.cos(pitch), math.sin(pitch)
    optical = np.array([[0.0, -st, ct], [-1.0, 0.0, 0.0], [0.0, -ct, -st]])  # columns: right, down, forward
    return [
        FrameTransform(parent_frame_id="ego", child_frame_id="camera", rotation=_quaternion(optical),
                       translation=Vector3(x=camera.mount_x_m, y=camera.mount_y_m, z=camera.mount_z_m)),
        FrameTransform(parent_frame_id="ego", child_frame_id="lidar", rotation=yaw_quaternion(0.0),
                       translation=Vector3(x=lidar.mount_x_m, y=lidar.mount_y_m, z=lidar.mount_z_m)),
    ]


class EpisodeFrames:
    """The messages of an episode's frames, built and encoded, each handed to ``sink(topic, payload, log_time)``."""

    def __init__(self, sink: Callable[[str, bytes, int], None]) -> None:
        self._sink = sink
        self._lidar_fields = [PackedElementField(name=name, offset=4 * i, type=PackedElementFieldNumericType.Float32)
                              for i, name in enumerate(LIDAR_FIELDS)]

    def start(self, rig: RigConfig, route: Route, frames_per_route_line: int) -> None:
        """A new episode: its sensor mounts and its route (drawn every this many frames)."""
        self._static_transforms = sensor_transforms(rig)
        self._route_line = LinePrimitive(points=[Point3(x=float(x), y=float(y), z=0.1)
                                                 for x, y in route.points_xy_m[::2]],
                                         thickness=0.4, color=_color(ROUTE_RGBA))
        self._route, self._frames_per_route_line = route, frames_per_route_line
        self.frames = 0

    def log_frame(self, snapshot: Snapshot, jpeg: bytes, lidar_xyzi: np.ndarray) -> int:
        """Log one frame: the snapshot the agent is about to act on with its rendered sensors. Returns its log time."""
        ego, log_time = snapshot.ego, round(snapshot.time_s * 1e9)
        target_xy_m, command = next_target(self._route, snapshot.route_index)
        target_ego_xy_m = to_ego_frame(target_xy_m, ego.x_m, ego.y_m, ego.heading_rad).tolist()
        stamp = Timestamp(log_time // 1_000_000_000, log_time % 1_000_000_000)
        self._sink(CAMERA, CompressedImage(timestamp=stamp, frame_id="camera", data=jpeg, format="jpeg").encode(),
                   log_time)
        points = np.ascontiguousarray(lidar_xyzi, np.float32).tobytes()
        self._sink(LIDAR, PointCloud(timestamp=stamp, frame_id="lidar", point_stride=4 * len(LIDAR_FIELDS),
                                     fields=self._lidar_fields, data=points).encode(), log_time)
        ego_pose = FrameTransform(timestamp=stamp, parent_frame_id="map", child_frame_id="ego", rotation=yaw_quaternion(
            ego.heading_rad), translation=Vector3(x=ego.x_m, y=ego.y_m, z=0.0))
        self._sink(TF, FrameTransforms(transforms=[ego_pose, *self._static_transforms]).encode(), log_time)
        self._sink(SCENE, self._scene_update(snapshot, stamp).encode(), log_time)
        self.log(EGO, log_time, time_s=snapshot.time_s, x_m=ego.x_m, y_m=ego.y_m, heading_rad=ego.heading_rad,
                 speed_mps=ego.speed_mps, steer_angle_rad=ego.steer_angle_rad, steer=ego.steer,
                 throttle=ego.throttle, brake=ego.brake, route_index=snapshot.route_index, length_m=ego.length_m,
                 width_m=ego.width_m)
        self.log(TARGET, log_time, x_m=float(target_xy_m[0]), y_m=float(target_xy_m[1]), ego_x_m=target_ego_xy_m[0],
                 ego_y_m=target_ego_xy_m[1], command=command)
        light = snapshot.ego_light
        self.log(LIGHT, log_time, **(NO_LIGHT if light is None else {
            "tls_id": light.tls_id, "link_index": light.link_index, "state": light.state,
            "distance_m": light.distance_m}))
        self.frames += 1
        return log_time

    def log_decision(self, log_time: int, control: Control, perturbed: bool, waypoints_ego_m: object) -> None:
        """The control chosen on the frame of ``log_time`` and, if the agent has them, its waypoints."""
        self.log(CONTROL, log_time, steer=control.steer, throttle=control.throttle, brake=control.brake,
                 perturbed=perturbed)
        if waypoints_ego_m is not None:
            self.log(WAYPOINTS, log_time, waypoints_ego_m=np.asarray(waypoints_ego_m, float).tolist())

    def log(self, topic: str, log_time: int, **message: object) -> None:
        """A message of a JSON topic."""
        self._sink(topic, json.dumps(message, separators=(",", ":")).encode(), log_time)

    def _scene_update(self, snapshot: Snapshot, stamp: Timestamp) -> SceneUpdate:
        a, ego = snapshot.actors, snapshot.ego
        cubes = [CubePrimitive(pose=Pose(position=Vector3(x=float(x), y=float(y), z=float(h) / 2),
                                         orientation=yaw_quaternion(float(yaw))),
                               size=Vector3(x=float(length), y=float(width), z=float(h)),
                               color=Color(r=r / 255, g=g / 255, b=b / 255, a=1.0))
                 for (x, y), yaw, length, width, h, (r, g, b) in zip(a.xy_m.tolist(), a.heading_rad.tolist(),
                                                                     a.length_m.tolist(), a.width_m.tolist(),
                                                                     a.height_m.tolist(), a.color_rgb.tolist())]
        cubes.append(CubePrimitive(pose=Pose(position=Vector3(x=ego.x_m, y=ego.y_m, z=ego.height_m / 2),
                                             orientation=yaw_quaternion(ego.heading_rad)),
                                   size=Vector3(x=ego.length_m, y=ego.width_m, z=ego.height_m), color=_color(EGO_RGBA)))
        entities = [SceneEntity(timestamp=stamp, frame_id="map", id=ACTORS_ENTITY, cubes=cubes)]
        if self.frames % self._frames_per_route_line == 0:
            entities.append(SceneEntity(timestamp=stamp, frame_id="map", id="route", lines=[self._route_line]))
        return SceneUpdate(entities=entities)


class EpisodeChannels(EpisodeFrames):
    """The episode's channels opened on a context, and the messages of each frame logged on them.

    They live as long as their context: a live server opens them once, before any viewer connects,
    and every episode it serves logs on them (:meth:`start` each).
    """

    def __init__(self, context: foxglove.Context) -> None:
        schemas = {**{topic: kind.get_schema() for topic, kind in FOXGLOVE_TYPES.items()},
                   **{topic: json_schema(topic) for topic in JSON_SCHEMAS}}
        self._channels = {topic: foxglove.Channel(topic, schema=schema, context=context,
                                                  message_encoding="json" if topic in JSON_SCHEMAS else "protobuf")
                          for topic, schema in schemas.items()}
        super().__init__(self.log_encoded)

    def log_encoded(self, topic: str, payload: bytes, log_time: int) -> None:
        """Log one message already encoded (by an :class:`EpisodeFrames`, here or in another process)."""
        self._channels[topic].log(payload, log_time=log_time)
