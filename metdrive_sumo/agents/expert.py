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

from metdrive_sumo.control.pid import pursuit_steer
from metdrive_sumo.types import ActorKind, Control, Route, Snapshot
from metdrive_sumo.world.ego import EgoParams


JUNCTION_ZONE_M = 25  # forecasts look further ahead this close to a junction
TURN_CURVATURE_PER_M = 1 / 30  # route points curving tighter than a 30 m radius, and 8 m around them, are a turn
STEERABLE_RADIUS_M = 4.5  # the ego turns no tighter than 4.0 m (EgoParams: 2.8 m wheelbase, 35 degrees)
EXIT_FADE_M = 10  # after a rounded corner the path returns to the lane's centre over this many metres
ROUNDED_SHIFT_M = 0.02  # a route point moved further than this by the rounding is part of a rounded corner
EXIT_MARGIN_M = 0.1  # between the ego's inner side and its lane's edge on a rounded corner's exit


def curvature_per_m(points_xy_m: np.ndarray) -> np.ndarray:
    """|curvature| at each point of a polyline, from its points' own headings and spacing, averaged over
    5 points as the speed cap averages the route's."""
    if len(points_xy_m) < 3:
        return np.zeros(len(points_xy_m))
    dx, dy = np.gradient(points_xy_m[:, 0]), np.gradient(points_xy_m[:, 1])
    heading = np.unwrap(np.arctan2(dy, dx))
    curvature = np.abs(np.gradient(heading)) / np.maximum(np.hypot(dx, dy), 1e-6)
    return np.convolve(curvature, np.ones(5) / 5, mode="same")


def steerable_path(points_xy_m: np.ndarray, exit_room_m: np.ndarray | float = 0.0,
                   min_radius_m: float = STEERABLE_RADIUS_M, max_rounds: int = 300) -> np.ndarray:
    """The route's points with every corner tighter than the ego can steer rounded off on its inside
    (imported nets' junctions turn at 2-3 m radii; SUMO's cars follow them, a bicycle model cannot and
    swung wide into the opposite lanes). Each round moves the points of the tight stretches, and two
    on either side, halfway to their neighbours' mean; a route without such a corner comes back as is.

    A rounded corner's exit also stays on its inside, ``exit_room_m`` (per point: the room the lane
    leaves beside the ego) from the apex to the corner's end, fading out over ``EXIT_FADE_M``: a car
    still turning at its tightest sweeps its outer front corner past its own lane's edge, where cars
    wait at the opposite stop line."""
    route = np.array(points_xy_m, dtype=np.float64)
    path = route.copy()
    for _ in range(max_rounds):
        tight = curvature_per_m(path) > 1.0 / min_radius_m
        if not tight.any():
            break
        move = np.convolve(tight, np.ones(5), mode="same") > 0
        move[[0, -1]] = False
        moved = np.flatnonzero(move)
        path[moved] = 0.5 * path[moved] + 0.25 * (path[moved - 1] + path[moved + 1])
    return _hold_exits_inside(route, path, np.broadcast_to(np.asarray(exit_room_m, dtype=np.float64), len(route)))


def _hold_exits_inside(route_xy_m: np.ndarray, path_xy_m: np.ndarray, room_m: np.ndarray) -> np.ndarray:
    """``path_xy_m`` with each stretch where it leaves the route kept at least ``room_m`` inside the
    route from that stretch's apex (its largest shift) to its end, and less so over ``EXIT_FADE_M`` after."""
    shift_m = np.hypot(*(path_xy_m - route_xy_m).T)
    rounded = np.flatnonzero(np.diff(np.concatenate([[0], shift_m > ROUNDED_SHIFT_M, [0]]).astype(np.int8)))
    heading = np.unwrap(np.arctan2(np.gradient(route_xy_m[:, 1]), np.gradient(route_xy_m[:, 0])))
    left = np.stack([-np.sin(heading), np.cos(heading)], axis=1)
    held = path_xy_m.copy()
    for start, end in rounded.reshape(-1, 2):
        inside = np.sign(heading[end - 1] - heading[start])  # +1: a left turn, whose inside is on the left
        apex = start + int(np.argmax(shift_m[start:end]))
        index = np.arange(apex, min(len(route_xy_m), end + EXIT_FADE_M + 1))
        wanted_m = room_m[index] * np.clip(1.0 - (index - end) / EXIT_FADE_M, 0.0, 1.0)
        held[index] += (inside * np.maximum(0.0, wanted_m - shift_m[index]))[:, None] * left[index]
    return held


@dataclass(frozen=True)
class ExpertConfig:
    cruise_speed_mps: float = 9.0
    max_lateral_accel_mps2: float = 2.0
    max_accel_mps2: float = 1.5
    comfortable_decel_mps2: float = 2.5
    stop_margin_m: float = 2.5  # front bumper to stop line when waiting at a light
    standstill_gap_m: float = 4.0  # bumper to bumper behind a stopped actor
    time_gap_s: float = 1.2
    yellow_max_decel_mps2: float = 3.5  # stop for yellow only if this suffices
    corridor_margin_vehicle_m: float = 0.5
    corridor_margin_pedestrian_m: float = 0.2
    corridor_margin_pedestrian_turning_m: float = 0.7  # in a turn the box's corners sweep wider than the path
    forecast_junction_s: float = 4.0
    forecast_road_s: float = 1.0
    forecast_step_s: float = 0.25
    conflict_window_s: float = 2.0
    # Pure pursuit aims this far past the ego's route point, so 2.8 m more from the rear axle. A longer
    # 3 m + 0.4 s·v cut 8 m corners and overshot their exits by 0.75 m (results/lite-checkpoints).
    min_lookahead_m: float = 1.5
    lookahead_per_mps: float = 0.25
    junction_exit_room_m: float = 2.0  # free room behind the junction exit needed before entering
    junction_wait_limit_s: float = 20.0  # after this long stopped, enter anyway: SUMO may be waiting for the ego


class ExpertAgent:
    """A rule-based driver with access to SUMO's ground truth."""

    name = "expert"

    def __init__(self, config: ExpertConfig = ExpertConfig(), ego_params: EgoParams = EgoParams()) -> None:
        self.config = config
        self.ego_params = ego_params

    def reset(self, net: sumolib.net.Net, route: Route) -> None:
        self.route = route
        lanes = [net.getLane(lane) for lane in route.lane_ids]
        widths_m = np.array([lane.getWidth() for lane in lanes])
        exit_room_m = np.maximum(0.0, (widths_m - self.ego_params.width_m) / 2 - EXIT_MARGIN_M)
        self._path_xy_m = steerable_path(route.points_xy_m, exit_room_m)
        limits = np.array([lane.getSpeed() for lane in lanes])
        self._speed_cap_mps = np.minimum(limits, self.config.cruise_speed_mps)
        heading = np.unwrap(route.heading_rad)
        curvature = np.abs(np.gradient(heading)) if len(heading) > 1 else np.zeros(1)
        curvature = np.convolve(curvature, np.ones(5) / 5, mode="same")
        curve_speed = np.sqrt(self.config.max_lateral_accel_mps2 / np.maximum(curvature, 1e-4))
        self._speed_cap_mps = np.minimum(self._speed_cap_mps, curve_speed)
        self._turning = np.convolve(curvature > TURN_CURVATURE_PER_M, np.ones(17), mode="same") > 0
        inside = np.array([lane.startswith(":") for lane in route.lane_ids])
        lane_change = np.array([a != b and not a.startswith(":") and not b.startswith(":")
                                for a, b in zip(route.lane_ids, route.lane_ids[1:] + route.lane_ids[-1:])])
        self._near_junction = np.convolve(inside | lane_change, np.ones(2 * JUNCTION_ZONE_M + 1), mode="same") > 0
        self._moving_time_s = 0.0  # last time the ego moved
        self._yellow_decisions: dict[tuple[str, int], bool] = {}  # light -> stop for this yellow
        changes = np.flatnonzero(np.diff(np.concatenate([[False], inside, [False]]).astype(np.int8)))
        self._junctions = changes.reshape(-1, 2)  # [entry, exit) dense indices of each junction crossing

    def act(self, snapshot: Snapshot) -> Control:
        return self._pedals(snapshot.ego.speed_mps, self.acceleration(snapshot), self._steer(snapshot))

    def _steer(self, snapshot: Snapshot) -> float:
        """Pure pursuit from the rear axle to a point of the steerable path a speed-dependent distance ahead."""
        ego, p = snapshot.ego, self.ego_params
        lookahead_m = self.config.min_lookahead_m + self.config.lookahead_per_mps * ego.speed_mps
        index = min(snapshot.route_index + int(round(lookahead_m + p.rear_axle_to_centre_m)),
                    len(self._path_xy_m) - 1)
        rear_x = ego.x_m - math.cos(ego.heading_rad) * p.rear_axle_to_centre_m
        rear_y = ego.y_m - math.sin(ego.heading_rad) * p.rear_axle_to_centre_m
        dx, dy = self._path_xy_m[index] - (rear_x, rear_y)
        return pursuit_steer(math.atan2(dy, dx) - ego.heading_rad, math.hypot(dx, dy), p.wheelbase_m, p.max_steer_rad)

    def acceleration(self, snapshot: Snapshot) -> float:
        """Intelligent-driver-model acceleration: towards the speed cap ahead, behind every stop ahead."""
        c, ego = self.config, snapshot.ego
        speed_mps = ego.speed_mps
        if speed_mps > 0.5:
            self._moving_time_s = snapshot.time_s
        front_index = snapshot.route_index + int(round(ego.length_m / 2))
        horizon_m = int(max(40.0, speed_mps**2 / (2 * c.comfortable_decel_mps2) + 30.0))
        ahead = slice(front_index, min(front_index + horizon_m, len(self.route.points_xy_m)))
        caps = self._speed_cap_mps[ahead]
        if len(caps) == 0:
            return -c.comfortable_decel_mps2
        distance_m = np.arange(len(caps), dtype=np.float64)
        desired_mps = max(float(np.min(np.sqrt(caps**2 + 2 * c.comfortable_decel_mps2 * distance_m))), 0.5)
        free_road = 1.0 - (speed_mps / desired_mps) ** 4
        # (gap to the stop point, its speed, time gap, standstill gap)
        # the route ends when the ego's centre reaches the goal
        stops = [(len(self.route.points_xy_m) - 1.0 - snapshot.route_index + 1.0, 0.0, 0.0, 0.5)]
        light_distance_m = self._light_stop_distance(snapshot)
        if light_distance_m is not None:
            stops.append((light_distance_m, 0.0, 0.0, c.stop_margin_m))
        for gap_m, actor_speed_mps in self._obstacles(snapshot, front_index, ahead.stop - front_index):
            stops.append((gap_m, actor_speed_mps, c.time_gap_s, c.standstill_gap_m))
            entry_m = self._blocked_junction_entry(front_index, gap_m, actor_speed_mps, ego.length_m)
            if entry_m is not None and snapshot.time_s - self._moving_time_s < c.junction_wait_limit_s:
                stops.append((entry_m, 0.0, 0.0, c.stop_margin_m))
        interaction = 0.0
        for gap_m, stop_speed_mps, time_gap_s, standstill_m in stops:
            wanted_gap_m = standstill_m + max(0.0, speed_mps * time_gap_s + speed_mps * (speed_mps - stop_speed_mps)
                                              / (2 * math.sqrt(c.max_accel_mps2 * c.comfortable_decel_mps2)))
            interaction = max(interaction, (wanted_gap_m / max(gap_m, 0.1)) ** 2)
        accel_mps2 = c.max_accel_mps2 * (free_road - interaction)
        for gap_m, stop_speed_mps, time_gap_s, standstill_m in stops:
            if stop_speed_mps == 0.0 and time_gap_s == 0.0:  # a fixed stop point: never roll past it
                room_m = gap_m - standstill_m
                needed_mps2 = speed_mps**2 / (2 * max(room_m, 0.05))
                if room_m <= 0.05 or needed_mps2 > 0.5 * c.comfortable_decel_mps2:
                    accel_mps2 = min(accel_mps2, -needed_mps2)
        return accel_mps2

    def _light_stop_distance(self, snapshot: Snapshot) -> float | None:
        """Distance to a stop line the ego must stop at: red, or yellow first seen where stopping is comfortable."""
        light, c = snapshot.ego_light, self.config
        if light is None or light.distance_m < 0.0:
            return None
        key = (light.tls_id, light.link_index)
        if light.is_yellow and key not in self._yellow_decisions:
            needed_decel = snapshot.ego.speed_mps**2 / (2 * max(light.distance_m - c.stop_margin_m, 0.1))
            self._yellow_decisions[key] = needed_decel <= c.yellow_max_decel_mps2
        if not light.is_yellow:
            self._yellow_decisions.pop(key, None)
        if light.is_red or (light.is_yellow and self._yellow_decisions[key]):
            return light.distance_m
        return None

    def _blocked_junction_entry(self, front_index: int, gap_m: float, actor_speed_mps: float,
                                length_m: float) -> float | None:
        """Distance to the next junction entry if a slow actor beyond it leaves no room to clear the junction."""
        if actor_speed_mps > 2.0:
            return None
        for entry, exit_ in self._junctions:
            if entry >= front_index:
                needed_m = exit_ - front_index + length_m + self.config.junction_exit_room_m
                return float(entry - front_index) if gap_m < needed_m else None
        return None

    def _obstacles(self, snapshot: Snapshot, front_index: int, horizon_m: int) -> list[tuple[float, float]]:
        """(gap along the route, speed) of actors in the path now or when the ego would get there."""
        actors, ego, c = snapshot.actors, snapshot.ego, self.config
        if len(actors) == 0 or horizon_m <= 1:
            return []
        path = self.route.points_xy_m[front_index:front_index + horizon_m]
        is_pedestrian = actors.kind == ActorKind.PEDESTRIAN
        turning = bool(self._turning[min(front_index, len(self._turning) - 1)])
        pedestrian_margin_m = c.corridor_margin_pedestrian_turning_m if turning else c.corridor_margin_pedestrian_m
        margin = np.where(is_pedestrian, pedestrian_margin_m, c.corridor_margin_vehicle_m)
        half_width_m = ego.width_m / 2 + actors.width_m / 2 + margin

        forward = np.array([math.cos(ego.heading_rad), math.sin(ego.heading_rad)])
        relative = actors.xy_m - (ego.x_m, ego.y_m)
        ahead_m = relative @ forward
        lateral_m = relative @ np.array([-forward[1], forward[0]])
        same_direction = np.cos(actors.heading_rad - ego.heading_rad) > 0.85
        follower = (ahead_m < -1.0) & same_direction & (np.abs(lateral_m) < ego.width_m)
        # vehicles behind in other lanes stay: the route may change lanes in front of them
        candidates = ~follower & ((ahead_m > -ego.length_m) | (same_direction & (ahead_m > -30.0)))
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
        # committed once its centre is inside: a front just past the entry can still stop at the line
        in_junction = self.route.lane_ids[min(snapshot.route_index, len(self.route.lane_ids) - 1)].startswith(":")
        for row, actor in enumerate(idx):
            hits = np.flatnonzero(inside[row])
            if len(hits) == 0:
                continue
            if hits[0] == 0:  # in the path now: follow it
                gap_m = nearest_point[row, 0] - actors.length_m[actor] / 2
                along = float(direction[row] @ forward)
                obstacles.append((float(gap_m), max(0.0, float(speed_mps[row]) * along)))
                continue
            if in_junction and not is_pedestrian[actor]:
                continue  # once inside, clearing the junction beats stopping in a crossing lane
            entry_m = float(nearest_point[row, hits].min())
            ego_arrival_s = entry_m / ego_speed_mps
            enter_s, leave_s = times_s[hits[0]], times_s[hits[-1]]
            if enter_s - c.conflict_window_s <= ego_arrival_s <= leave_s + c.conflict_window_s:
                obstacles.append((entry_m - actors.length_m[actor] / 2, 0.0))
        return obstacles

    def _pedals(self, speed_mps: float, accel_mps2: float, steer: float) -> Control:
        """Throttle or brake that gives the wanted acceleration on the ego's bicycle model."""
        p = self.ego_params
        if speed_mps < 0.3 and accel_mps2 < 0.0:
            return Control(steer=steer, brake=0.6)
        if accel_mps2 >= -p.coast_decel_mps2:
            drive_mps2 = p.max_accel_mps2 * max(0.05, 1.0 - speed_mps / p.max_speed_mps)
            throttle = (accel_mps2 + p.coast_decel_mps2) / drive_mps2
            return Control(steer=steer, throttle=float(np.clip(throttle, 0.0, 1.0)))
        return Control(steer=steer, brake=float(np.clip(-(accel_mps2 + p.coast_decel_mps2) / p.max_brake_mps2, 0.0, 1.0)))
