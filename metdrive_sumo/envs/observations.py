"""What the environment observes: the learned agent's sensor inputs, or a low-dimensional state.

``sensors="lite"`` (or ``"paper"``): the inputs METDrive reads, built by the agent's own code
(:func:`metdrive_sumo.agents.metdrive.model_inputs` over the rig's frame and the ego history):

- ``image`` (3, H, W) float32 in [0, 1], the camera after the recordings' JPEG;
- ``bev`` (C, H, W) float32, the LiDAR BEV with the target channel;
- ``history`` (history_len, 5) float32, :data:`metdrive_sumo.data.features.HISTORY_FEATURES`;
- ``target_point`` (2,) float32, the route's next target point in the ego frame (metres);
- ``speed_mps`` (1,) float32.

``sensors=None``: the low-dimensional state, for fast reinforcement learning (ego frame: x forward,
y left, metres):

- ``ego`` (7,): speed_mps, steer, throttle, brake, lateral offset from the route centre line (m, +
  left), heading error to the route (rad, + the route turns left), route completion (fraction);
- ``target_point`` (2,): the same next target point as the agent's;
- ``route_ahead`` (ROUTE_AHEAD_POINTS, 2): dense route points ROUTE_AHEAD_SPACING_M apart ahead;
- ``light`` (3,): distance to the stop line of the light ahead (m, NO_LIGHT_M if none), red, yellow;
- ``actors`` (NEAREST_ACTORS, 6): the nearest actors, nearest first: x, y, cos and sin of their
  heading relative to the ego's, speed_mps, and 1 (rows without an actor are zeros).
"""

from __future__ import annotations

import math

import numpy as np
from gymnasium import spaces

from metdrive_sumo.agents.metdrive import model_inputs
from metdrive_sumo.data.features import HISTORY_FEATURES, EgoRecord, to_ego_frame
from metdrive_sumo.sensors.rig import RigConfig, SensorFrame
from metdrive_sumo.training.spec import InputSpec
from metdrive_sumo.types import Route, Snapshot

ROUTE_AHEAD_POINTS = 10
ROUTE_AHEAD_SPACING_M = 3.0
NEAREST_ACTORS = 8
NO_LIGHT_M = 100.0  # the light distance observed when no light lies ahead
ACTOR_COLUMNS = ("x_m", "y_m", "cos_heading", "sin_heading", "speed_mps", "present")
LIMIT = 1e4  # bound of the metric entries (m, m/s): far beyond any town


def _box(shape: tuple[int, ...], low: float = -LIMIT, high: float = LIMIT) -> spaces.Box:
    return spaces.Box(low, high, shape, np.float32)


def sensor_space(rig: RigConfig, history_len: int) -> spaces.Dict:
    """The observation space of the sensor mode for a rig and a history length."""
    camera = rig.camera
    return spaces.Dict({
        "image": _box((3, camera.height_px, camera.width_px), 0.0, 1.0),
        "bev": _box(rig.bev.shape, 0.0, 1.0),
        "history": _box((history_len, len(HISTORY_FEATURES)), -np.pi, np.pi),
        "target_point": _box((2,)),
        "speed_mps": _box((1,), 0.0, LIMIT),
    })


def sensor_observation(frame: SensorFrame, records: list[EgoRecord], history_len: int, spec: InputSpec,
                       speed_mps: float) -> dict[str, np.ndarray]:
    """The agent's batch of one, unbatched into numpy arrays."""
    inputs = model_inputs(frame, records, history_len, spec, speed_mps)
    observation = {key: value[0].numpy() for key, value in inputs.items()}
    observation["speed_mps"] = observation["speed_mps"].reshape(1)
    return observation


def state_space() -> spaces.Dict:
    """The observation space of the low-dimensional mode."""
    return spaces.Dict({
        "ego": _box((7,)),
        "target_point": _box((2,)),
        "route_ahead": _box((ROUTE_AHEAD_POINTS, 2)),
        "light": _box((3,)),
        "actors": _box((NEAREST_ACTORS, len(ACTOR_COLUMNS))),
    })


def state_observation(snapshot: Snapshot, route: Route, target_xy_m: np.ndarray,
                      route_completion_pct: float) -> dict[str, np.ndarray]:
    """The low-dimensional observation of one snapshot on its route."""
    ego, index = snapshot.ego, snapshot.route_index
    pose = (ego.x_m, ego.y_m, ego.heading_rad)
    heading_error = math.remainder(float(route.heading_rad[index]) - ego.heading_rad, math.tau)
    ego_row = [ego.speed_mps, ego.steer, ego.throttle, ego.brake, route.offset_m(index, ego.x_m, ego.y_m),
               heading_error, route_completion_pct / 100.0]
    ahead = np.minimum(index + np.round(ROUTE_AHEAD_SPACING_M * np.arange(1, ROUTE_AHEAD_POINTS + 1)).astype(int),
                       len(route.points_xy_m) - 1)
    light = snapshot.ego_light
    light_row = ([NO_LIGHT_M, 0.0, 0.0] if light is None
                 else [min(light.distance_m, NO_LIGHT_M), float(light.is_red), float(light.is_yellow)])
    return {
        "ego": np.array(ego_row, np.float32),
        "target_point": np.clip(to_ego_frame(target_xy_m, *pose), -LIMIT, LIMIT).astype(np.float32),
        "route_ahead": to_ego_frame(route.points_xy_m[ahead], *pose).astype(np.float32),
        "light": np.array(light_row, np.float32),
        "actors": _nearest_actors(snapshot),
    }


def _nearest_actors(snapshot: Snapshot) -> np.ndarray:
    ego, actors = snapshot.ego, snapshot.actors
    rows = np.zeros((NEAREST_ACTORS, len(ACTOR_COLUMNS)), np.float32)
    if not len(actors):
        return rows
    xy = to_ego_frame(actors.xy_m, ego.x_m, ego.y_m, ego.heading_rad)
    nearest = np.argsort(np.hypot(xy[:, 0], xy[:, 1]), kind="stable")[:NEAREST_ACTORS]
    relative_rad = actors.heading_rad[nearest] - ego.heading_rad
    rows[:len(nearest)] = np.column_stack([xy[nearest], np.cos(relative_rad), np.sin(relative_rad),
                                           actors.speed_mps[nearest], np.ones(len(nearest))])
    return rows
