"""The privileged expert: follows the route with pure pursuit and plans its speed from ground truth.

It slows for curves and speed limits, keeps a time gap to whatever is in its path, stops for red
(and for yellow when it can stop comfortably), and yields to vehicles and pedestrians whose
constant-velocity forecast crosses its path when it would get there.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import sumolib

from metdrive_sumo.types import ActorKind, Command, Control, Route, Snapshot
from metdrive_sumo.world.ego import EgoParams


@dataclass(frozen=True)
class ExpertConfig:
    cruise_speed_mps: float = 9.0
    max_lateral_accel_mps2: float = 2.0
    comfortable_decel_mps2: float = 2.5
    speed_gain_per_s: float = 1.5
    stop_margin_m: float = 1.5  # front bumper to stop line when waiting at a light
    standstill_gap_m: float = 4.0  # bumper to bumper behind a stopped actor
    time_gap_s: float = 1.2
    yellow_max_decel_mps2: float = 3.5  # stop for yellow only if this suffices
    corridor_margin_vehicle_m: float = 0.5
    corridor_margin_pedestrian_m: float = 1.2
    forecast_junction_s: float = 4.0
    forecast_road_s: float = 1.0
    forecast_step_s: float = 0.25
    conflict_window_s: float = 2.0
    min_lookahead_m: float = 4.0
    lookahead_per_mps: float = 0.7


class ExpertAgent:
    """A rule-based driver with access to SUMO's ground truth."""

    name = "expert"

    def __init__(self, config: ExpertConfig = ExpertConfig(), ego_params: EgoParams = EgoParams()) -> None:
        self.config = config
        self.ego_params = ego_params

    def reset(self, net: sumolib.net.Net, route: Route) -> None:
        self.route = route
        limits = np.array([net.getLane(lane).getSpeed() for lane in route.lane_ids])
        self._speed_cap_mps = np.minimum(limits, self.config.cruise_speed_mps)
        heading = np.unwrap(route.heading_rad)
        curvature = np.abs(np.gradient(heading)) if len(heading) > 1 else np.zeros(1)
        curvature = np.convolve(curvature, np.ones(5) / 5, mode="same")
        curve_speed = np.sqrt(self.config.max_lateral_accel_mps2 / np.maximum(curvature, 1e-4))
        self._speed_cap_mps = np.minimum(self._speed_cap_mps, curve_speed)
        self._near_junction = np.convolve(route.commands != Command.LANE_FOLLOW, np.ones(41), mode="same") > 0
        self._committed_yellow: tuple[str, int] | None = None

    def act(self, snapshot: Snapshot) -> Control:
        steer = self._steer(snapshot)
        target_speed_mps = self.target_speed(snapshot)
        return self._speed_control(snapshot.ego.speed_mps, target_speed_mps, steer)

    def _steer(self, snapshot: Snapshot) -> float:
        """Pure pursuit from the rear axle to a route point a speed-dependent distance ahead."""
        ego, p = snapshot.ego, self.ego_params
        lookahead_m = self.config.min_lookahead_m + self.config.lookahead_per_mps * ego.speed_mps
        index = min(snapshot.route_index + int(round(lookahead_m + p.rear_axle_to_centre_m)),
                    len(self.route.points_xy_m) - 1)
        rear_x = ego.x_m - math.cos(ego.heading_rad) * p.rear_axle_to_centre_m
        rear_y = ego.y_m - math.sin(ego.heading_rad) * p.rear_axle_to_centre_m
        dx, dy = self.route.points_xy_m[index] - (rear_x, rear_y)
        alpha = math.atan2(dy, dx) - ego.heading_rad
        distance_m = max(math.hypot(dx, dy), 1.0)
        steer_rad = math.atan2(2.0 * p.wheelbase_m * math.sin(alpha), distance_m)
        return float(np.clip(steer_rad / p.max_steer_rad, -1.0, 1.0))

    def target_speed(self, snapshot: Snapshot) -> float:
        """The highest speed from which every stop and slow-down ahead is still comfortable."""
        c, ego = self.config, snapshot.ego
        front_index = snapshot.route_index + int(round(ego.length_m / 2))
        horizon_m = int(max(40.0, ego.speed_mps**2 / (2 * c.comfortable_decel_mps2) + 30.0))
        ahead = slice(front_index, min(front_index + horizon_m, len(self.route.points_xy_m)))
        caps = self._speed_cap_mps[ahead]
        if len(caps) == 0:
            return 0.0
        distance_m = np.arange(len(caps), dtype=np.float64)
        speed = float(np.min(np.sqrt(caps**2 + 2 * c.comfortable_decel_mps2 * distance_m)))
        remaining_m = len(self.route.points_xy_m) - 1 - front_index
        speed = min(speed, self._stop_speed(remaining_m + 2.0))
        light_stop_m = self._light_stop_distance(snapshot)
        if light_stop_m is not None:
            speed = min(speed, self._stop_speed(light_stop_m))
        for gap_m, actor_speed_mps in self._obstacles(snapshot, front_index, ahead.stop - front_index):
            headway_m = c.standstill_gap_m + c.time_gap_s * actor_speed_mps
            speed = min(speed, math.sqrt(max(0.0, actor_speed_mps**2
                                             + 2 * c.comfortable_decel_mps2 * (gap_m - headway_m))))
        return speed

    def _stop_speed(self, distance_m: float) -> float:
        return math.sqrt(max(0.0, 2 * self.config.comfortable_decel_mps2 * distance_m))

    def _light_stop_distance(self, snapshot: Snapshot) -> float | None:
        light, c = snapshot.ego_light, self.config
        if light is None or light.distance_m < 0.0:
            return None
        key = (light.tls_id, light.link_index)
        if light.is_yellow and self._committed_yellow != key:
            needed_decel = snapshot.ego.speed_mps**2 / (2 * max(light.distance_m, 0.1))
            if needed_decel > c.yellow_max_decel_mps2:
                self._committed_yellow = key
        if light.is_red or (light.is_yellow and self._committed_yellow != key):
            return max(0.0, light.distance_m - c.stop_margin_m)
        return None

    def _obstacles(self, snapshot: Snapshot, front_index: int, horizon_m: int) -> list[tuple[float, float]]:
        """(gap along the route, speed) of actors in the path now or when the ego would get there."""
        actors, ego, c = snapshot.actors, snapshot.ego, self.config
        if len(actors) == 0 or horizon_m <= 1:
            return []
        path = self.route.points_xy_m[front_index:front_index + horizon_m]
        is_pedestrian = actors.kind == ActorKind.PEDESTRIAN
        margin = np.where(is_pedestrian, c.corridor_margin_pedestrian_m, c.corridor_margin_vehicle_m)
        half_width_m = ego.width_m / 2 + actors.width_m / 2 + margin

        forward = np.array([math.cos(ego.heading_rad), math.sin(ego.heading_rad)])
        relative = actors.xy_m - (ego.x_m, ego.y_m)
        ahead_m = relative @ forward
        same_direction = np.cos(actors.heading_rad - ego.heading_rad) > 0.85
        candidates = ~((ahead_m < -1.0) & same_direction) & (ahead_m > -ego.length_m)
        candidates &= np.hypot(relative[:, 0], relative[:, 1]) < horizon_m + 15.0
        obstacles: list[tuple[float, float]] = []
        if not np.any(candidates):
            return obstacles

        in_junction_zone = bool(self._near_junction[min(front_index, len(self._near_junction) - 1)])
        forecast_s = c.forecast_junction_s if in_junction_zone else c.forecast_road_s
        times_s = np.arange(0.0, forecast_s + 1e-9, c.forecast_step_s)
        idx = np.flatnonzero(candidates)
        direction = np.stack([np.cos(actors.heading_rad[idx]), np.sin(actors.heading_rad[idx])], axis=1)
        moving = (actors.speed_mps[idx] > 0.5)[:, None]
        speed_mps = np.where(moving[:, 0], actors.speed_mps[idx], 0.0)
        future = actors.xy_m[idx, None, :] + direction[:, None, :] * (speed_mps[:, None, None] * times_s[None, :, None])
        distances = np.linalg.norm(future[:, :, None, :] - path[None, None, :, :], axis=3)  # (n, T, P)
        nearest_point = np.argmin(distances, axis=2)
        nearest_distance = np.take_along_axis(distances, nearest_point[..., None], axis=2)[..., 0]
        inside = nearest_distance < half_width_m[idx, None]
        ego_speed_mps = max(ego.speed_mps, 3.0)
        for row, actor in enumerate(idx):
            hits = np.flatnonzero(inside[row])
            if len(hits) == 0:
                continue
            if hits[0] == 0:  # in the path now: follow it
                gap_m = nearest_point[row, 0] - actors.length_m[actor] / 2
                along = float(direction[row] @ forward)
                obstacles.append((float(gap_m), max(0.0, float(speed_mps[row]) * along)))
                continue
            entry_m = float(nearest_point[row, hits].min())
            ego_arrival_s = entry_m / ego_speed_mps
            enter_s, leave_s = times_s[hits[0]], times_s[hits[-1]]
            if enter_s - c.conflict_window_s <= ego_arrival_s <= leave_s + c.conflict_window_s:
                obstacles.append((entry_m - actors.length_m[actor] / 2, 0.0))
        return obstacles

    def _speed_control(self, speed_mps: float, target_speed_mps: float, steer: float) -> Control:
        p, c = self.ego_params, self.config
        if target_speed_mps < 0.2 and speed_mps < 0.5:
            return Control(steer=steer, brake=0.6)
        accel_mps2 = c.speed_gain_per_s * (target_speed_mps - speed_mps)
        if accel_mps2 >= -p.coast_decel_mps2:
            drive = p.max_accel_mps2 * max(0.05, 1.0 - speed_mps / p.max_speed_mps)
            return Control(steer=steer, throttle=float(np.clip((accel_mps2 + p.coast_decel_mps2) / drive, 0.0, 1.0)))
        return Control(steer=steer, brake=float(np.clip(-accel_mps2 / p.max_brake_mps2, 0.0, 1.0)))
