"""The episode recording format: MCAP topics and metadata records, and reading an episode back.

One MCAP per episode, one frame per policy step (log time = simulation time, nanoseconds):

=========== ============================ ================================================================
topic       schema                       content
=========== ============================ ================================================================
/camera     foxglove.CompressedImage     JPEG, frame ``camera`` (optical: x right, y down, z forward)
/lidar      foxglove.PointCloud          float32 x, y, z, intensity, frame ``lidar`` (x fwd, y left, z up)
/tf         foxglove.FrameTransforms     map -> ego (box centre on the ground), ego -> camera, ego -> lidar
/scene      foxglove.SceneUpdate         actors and the ego as cubes; the route as a line (once a second)
/ego        metdrive.EgoState (JSON)     pose, speed and the inputs applied before this frame
/target     metdrive.RouteTarget (JSON)  the route's target point (world and ego frame) and its command
/light      metdrive.TrafficLight (JSON) the light governing the ego (nulls when there is none)
/control    metdrive.Control (JSON)      the control chosen on this frame and whether it was perturbed
/waypoints  metdrive.Waypoints (JSON)    the agent's predicted waypoints (ego frame), if it exposes them
=========== ============================ ================================================================

The channels and their JSON schemas (every field with its units) are defined once in
:mod:`metdrive_sumo.data.channels`, for the recording and the live server alike.

Metadata records: ``episode`` (:class:`EpisodeInfo`), ``rig`` (the sensor configs as JSON),
``route`` (points, target points, commands as JSON) and, once the episode ended, ``result``.
The BEV is not recorded: it is a pure function of the LiDAR points and the target point
(:meth:`Episode.bev`, the same ``lidar_to_bev`` the closed loop runs).
"""

from __future__ import annotations

import json
import struct
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path
from typing import Any, BinaryIO, Callable

import cv2
import numpy as np
import zstandard
from google.protobuf.message import DecodeError
from mcap.decoder import DecoderFactory as McapDecoderFactory
from mcap.exceptions import McapError
from mcap.reader import make_reader
from mcap.records import Schema
from mcap_protobuf.decoder import DecoderFactory as ProtobufDecoderFactory

from metdrive_sumo.data.features import COLUMNS, EgoRecord, ego_records_to_array, next_target, to_ego_frame
from metdrive_sumo.data.topics import ACTORS_ENTITY, CAMERA, EGO, LIDAR, LIGHT, SCENE, STATE_TOPICS, TARGET
from metdrive_sumo.errors import UserError
from metdrive_sumo.sensors import BevConfig, CameraConfig, LidarConfig, RigConfig, lidar_to_bev
from metdrive_sumo.sensors.bev import box_occupancy
from metdrive_sumo.types import Route


class RecordingError(UserError):
    """An MCAP file that is not a complete, readable episode recording."""


@dataclass(frozen=True)
class EpisodeInfo:
    """The ``episode`` metadata record: what was driven, by whom, at which rates."""

    net: str  # as given to the job: a town name or a net path
    town: str  # its short label
    seed: int
    route_id: str
    route_edges: tuple[str, ...]
    route_length_m: float
    traffic: str
    agent: str
    checkpoint: str
    version: str
    policy_hz: float
    step_length_s: float

    def to_metadata(self) -> dict[str, str]:
        """Strings as they are, everything else as JSON (MCAP metadata values are strings)."""
        return {f.name: v if isinstance(v, str) else json.dumps(v) for f in fields(self)
                for v in [getattr(self, f.name)]}

    @staticmethod
    def from_metadata(values: dict[str, str]) -> EpisodeInfo:
        parsed = {f.name: values[f.name] if f.type == "str" else json.loads(values[f.name])
                  for f in fields(EpisodeInfo)}
        return EpisodeInfo(**{**parsed, "route_edges": tuple(parsed["route_edges"])})


def rig_metadata(config: RigConfig) -> dict[str, str]:
    return {"camera": json.dumps(asdict(config.camera)), "lidar": json.dumps(asdict(config.lidar)),
            "bev": json.dumps(asdict(config.bev))}


def rig_from_metadata(values: dict[str, str]) -> RigConfig:
    return RigConfig(CameraConfig(**json.loads(values["camera"])), LidarConfig(**json.loads(values["lidar"])),
                     BevConfig(**json.loads(values["bev"])))


def decode_jpeg_rgb(data: bytes | np.ndarray) -> np.ndarray:
    """JPEG bytes -> (H, W, 3) uint8 RGB."""
    return cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR)[..., ::-1]


class _JsonDecoderFactory(McapDecoderFactory):
    def decoder_for(self, message_encoding: str, schema: Schema | None) -> Callable[[bytes], Any] | None:
        return json.loads if message_encoding == "json" else None


@dataclass(frozen=True)
class Episode:
    """One recording read back: per-frame arrays in frame order (N frames at the policy rate)."""

    path: Path
    info: EpisodeInfo
    rig: RigConfig
    route_xy_m: np.ndarray  # (M, 2) dense route points
    result: dict[str, str]  # the ``result`` metadata record ({} if the episode has none)
    states: np.ndarray  # (N, 11) float64 in EgoRecord field order (features.ego_records_to_array)
    route_index: np.ndarray  # (N,) int64 dense route point nearest the ego
    controls: np.ndarray  # (N, 3) steer, throttle, brake chosen on each frame; NaN where none was written
    perturbed: np.ndarray  # (N,) bool: the executed control of this frame was perturbed
    light_states: tuple[str, ...]  # (N,) SUMO letter of the governing light, "" if none
    light_distances_m: np.ndarray  # (N,) along the route to its stop line, NaN if none
    camera_jpeg: tuple[bytes, ...]  # (N,)
    lidar_xyzi: tuple[np.ndarray, ...]  # (N,) arrays (P, 4) float32 in the LiDAR frame
    actor_boxes: tuple[np.ndarray, ...]  # (N,) arrays (A, 5): x_m, y_m, heading_rad, length_m, width_m (no ego)
    ego_size_m: tuple[float, float]  # length, width

    def __len__(self) -> int:
        return len(self.states)

    def with_targets_of(self, route: Route) -> Episode:
        """This episode with every frame's target point and command those of ``route`` (the same
        route rebuilt by today's rules, see world.route), as the closed loop now hands them out."""
        if len(route.points_xy_m) != len(self.route_xy_m) or not np.allclose(route.points_xy_m, self.route_xy_m,
                                                                               atol=0.01):
            raise RecordingError(f"{self.path}: its route no longer matches the net's ({self.info.net})")
        states = self.states.copy()
        for frame, index in enumerate(self.route_index.tolist()):
            target_xy_m, command = next_target(route, index)
            states[frame, [COLUMNS["target_x_m"], COLUMNS["target_y_m"], COLUMNS["command"]]] = (*target_xy_m, command)
        return replace(self, states=states)

    def bev(self, frame: int) -> np.ndarray:
        """(C, H, W) float32 BEV of a frame, exactly as the rig computed it in the loop."""
        target_world = self.states[frame, [COLUMNS["target_x_m"], COLUMNS["target_y_m"]]]
        return lidar_to_bev(self.lidar_xyzi[frame], self.rig.bev, self._lidar_frame_xy(frame, target_world))

    def occupancy(self, frame: int) -> np.ndarray:
        """(rows, cols) uint8 ground-truth occupancy of the other actors on the BEV's extent (box_occupancy)."""
        boxes, heading = self.actor_boxes[frame], self.states[frame, COLUMNS["heading_rad"]]
        xy = self._lidar_frame_xy(frame, boxes[:, :2])
        return box_occupancy(np.column_stack([xy, boxes[:, 2] - heading, boxes[:, 3:5]]), self.rig.bev)

    def _lidar_frame_xy(self, frame: int, world_xy_m: np.ndarray) -> np.ndarray:
        """World points (..., 2) in the LiDAR frame of a frame's ego pose (x forward, y left)."""
        s, lidar = self.states[frame], self.rig.lidar
        ego_xy = to_ego_frame(world_xy_m, s[COLUMNS["x_m"]], s[COLUMNS["y_m"]], s[COLUMNS["heading_rad"]])
        return ego_xy - (lidar.mount_x_m, lidar.mount_y_m)


def read_episode(path: str | Path) -> Episode:
    """Read a recording; any truncation, corruption or missing part raises one RecordingError naming the file."""
    path = Path(path)
    try:
        with path.open("rb") as stream:
            return _read(path, stream)
    except RecordingError:
        raise
    except (McapError, zstandard.ZstdError, DecodeError, EOFError, struct.error, KeyError, ValueError,
            TypeError, IndexError) as error:
        raise RecordingError(f"{path}: not a complete episode recording ({type(error).__name__}: {error})") from error


def _read(path: Path, stream: BinaryIO) -> Episode:
    reader = make_reader(stream, validate_crcs=True,
                         decoder_factories=[ProtobufDecoderFactory(), _JsonDecoderFactory()])
    if reader.get_summary() is None:
        raise RecordingError(f"{path}: MCAP has no summary section (not finished writing?)")
    metadata = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
    info, rig = EpisodeInfo.from_metadata(metadata["episode"]), rig_from_metadata(metadata["rig"])
    topics = [CAMERA, LIDAR, SCENE, *STATE_TOPICS]
    by_topic: dict[str, dict[int, object]] = {topic: {} for topic in topics}
    for _, channel, message, decoded in reader.iter_decoded_messages(topics=topics):
        by_topic[channel.topic][message.log_time] = decoded
    times = sorted(by_topic[EGO])
    if not times:
        raise RecordingError(f"{path}: no frames")
    for topic in (CAMERA, LIDAR, SCENE, TARGET, LIGHT):
        if len(by_topic[topic]) != len(times):
            raise RecordingError(f"{path}: {len(times)} frames on {EGO} but {len(by_topic[topic])} on {topic}")
    ego, target, light, control = (by_topic[t] for t in STATE_TOPICS)
    pose_fields = ("time_s", "x_m", "y_m", "heading_rad", "speed_mps", "steer", "throttle", "brake")
    records = [EgoRecord(**{k: ego[t][k] for k in pose_fields}, target_x_m=target[t]["x_m"],
                         target_y_m=target[t]["y_m"], command=target[t]["command"]) for t in times]
    nan_control = {"steer": np.nan, "throttle": np.nan, "brake": np.nan, "perturbed": False}
    chosen = [control.get(t, nan_control) for t in times]
    route = json.loads(metadata["route"]["points_xy_m"])
    return Episode(
        path=path, info=info, rig=rig, route_xy_m=np.array(route, dtype=np.float64).reshape(-1, 2),
        result=metadata.get("result", {}),
        states=ego_records_to_array(records),
        route_index=np.array([ego[t]["route_index"] for t in times], dtype=np.int64),
        controls=np.array([[c["steer"], c["throttle"], c["brake"]] for c in chosen], dtype=np.float64),
        perturbed=np.array([c["perturbed"] for c in chosen], dtype=bool),
        light_states=tuple(light[t]["state"] or "" for t in times),
        light_distances_m=np.array([np.nan if light[t]["distance_m"] is None else light[t]["distance_m"]
                                    for t in times], dtype=np.float64),
        camera_jpeg=tuple(by_topic[CAMERA][t].data for t in times),
        lidar_xyzi=tuple(np.frombuffer(by_topic[LIDAR][t].data, np.float32).reshape(-1, 4) for t in times),
        actor_boxes=tuple(_actor_boxes(by_topic[SCENE][t]) for t in times),
        ego_size_m=(ego[times[0]]["length_m"], ego[times[0]]["width_m"]),
    )


def _actor_boxes(scene_update: object) -> np.ndarray:
    """The cubes of the scene's ``actors`` entity but the last (the ego) as (A, 5) boxes."""
    cubes = {e.id: e for e in scene_update.entities}[ACTORS_ENTITY].cubes[:-1]
    return np.array([[c.pose.position.x, c.pose.position.y, 2 * np.arctan2(c.pose.orientation.z, c.pose.orientation.w),
                      c.size.x, c.size.y] for c in cubes], dtype=np.float64).reshape(-1, 5)
