"""Per-step infraction detectors of one route, as CARLA leaderboard 1.0 counts them.

Drive it from the loop::

    criteria = RouteCriteria(route, on_route_lanes, obstacles, dt_s)
    while not criteria.finished:
        snapshot = world.step(control)
        new_infractions = criteria.update(snapshot)
    record = criteria.record(route_id, index, duration_system_s)

Call `update` every simulation step (0.05 s). Called less often, it checks collisions at every
simulation step in between on poses interpolated between the two snapshots. Texts follow
scenario_runner's ``atomic_criteria.py``; z is always 0.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from datetime import datetime, timezone

import numpy as np

from metdrive_sumo.errors import ConfigError
from metdrive_sumo.evaluation.scoring import INFRACTION_KEYS, RouteRecord, route_scores
from metdrive_sumo.types import STANDING_MPS, ActorKind, Route, Snapshot

__all__ = ["CriteriaConfig", "CriteriaError", "Infraction", "RouteCriteria", "RouteEnd", "RouteRecord",
           "boxes_overlap"]


class CriteriaError(RuntimeError):
    """A snapshot or an input the criteria cannot score."""


@dataclass(frozen=True)
class CriteriaConfig:
    """Thresholds of leaderboard 1.0 (``route_scenario.py``, ``atomic_criteria.py``)."""

    deviation_max_m: float = 30.0  # ego centre this far from the route: route deviation, route ends
    deviation_safe_m: float = 15.0  # beyond this the route driven counts as out of route ...
    deviation_max_route_pct: float = 30.0  # ... and more than this share of the route ends it too
    deviation_window_points: int = 5  # dense points either side of route_index searched
    blocked_speed_mps: float = STANDING_MPS
    blocked_time_s: float = 180.0  # below blocked_speed_mps for longer than this: blocked, route ends
    timeout_s_per_m: float = 0.8  # timeout = int(timeout_s_per_m * length + timeout_delay_s)
    timeout_delay_s: float = 5.0
    collision_ignore_radius_m: float = 3.0  # a collision this near an earlier one is ignored
    collision_forget_radius_m: float = 5.0  # earlier collisions are forgotten once the ego is this far
    collision_same_actor_s: float = 5.0  # the last actor hit is ignored until this long after the hit
    completion_min_pct: float = 99.0  # completed when RC > this ...
    completion_goal_radius_m: float = 10.0  # ... and the ego centre is nearer than this to the goal

    def __post_init__(self) -> None:
        for name, value in vars(self).items():
            if not value > 0:
                raise ConfigError(f"CriteriaConfig.{name} must be > 0, got {value}")


class RouteEnd(enum.Enum):
    """Why a route ended; the value is the leaderboard status."""

    COMPLETED = "Completed"
    DEVIATED = "Failed - Agent deviated from the route"
    BLOCKED = "Failed - Agent got blocked"
    TIMED_OUT = "Failed - Agent timed out"


@dataclass(frozen=True)
class Infraction:
    """One infraction: leaderboard key, leaderboard text, when and where (ego position)."""

    key: str  # one of scoring.INFRACTION_KEYS
    text: str
    time_s: float
    x_m: float
    y_m: float
    other_id: str = ""  # the actor or obstacle hit, the traffic light run


def boxes_overlap(box: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """Which oriented boxes (N, 5: cx, cy, heading_rad, length_m, width_m) overlap `box` (5,).

    Separating-axis theorem on the four edge normals; touching boxes do not overlap.
    """
    cx, cy, heading, length, width = (float(v) for v in box)
    boxes = np.asarray(boxes, float).reshape(-1, 5)
    dx, dy = boxes[:, 0] - cx, boxes[:, 1] - cy
    c1, s1 = math.cos(heading), math.sin(heading)
    c2, s2 = np.cos(boxes[:, 2]), np.sin(boxes[:, 2])
    cos_d, sin_d = np.abs(c1 * c2 + s1 * s2), np.abs(c1 * s2 - s1 * c2)  # of the heading difference
    hl1, hw1, hl2, hw2 = length / 2, width / 2, boxes[:, 3] / 2, boxes[:, 4] / 2
    return ((np.abs(dx * c1 + dy * s1) < hl1 + hl2 * cos_d + hw2 * sin_d)
            & (np.abs(dy * c1 - dx * s1) < hw1 + hl2 * sin_d + hw2 * cos_d)
            & (np.abs(dx * c2 + dy * s2) < hl2 + hl1 * cos_d + hw1 * sin_d)
            & (np.abs(dy * c2 - dx * s2) < hw2 + hl1 * sin_d + hw1 * cos_d))


def _at(x_m: float, y_m: float) -> str:
    return f"(x={round(float(x_m), 3)}, y={round(float(y_m), 3)}, z=0.0)"


_KIND_TYPE = {ActorKind.VEHICLE: "vehicle.car", ActorKind.BICYCLE: "vehicle.bicycle",
              ActorKind.PEDESTRIAN: "walker.pedestrian"}
_OBSTACLE_TYPE = "static.obstacle"
MOVE_MARGIN_M = 1.0
"""An actor may move speed * dt + this between two updates; a longer jump is a teleport, not swept."""


def _collision_key(type_id: str) -> str:
    if type_id.startswith("walker"):
        return "collisions_pedestrian"
    return "collisions_vehicle" if type_id.startswith("vehicle") else "collisions_layout"


def _wrap_rad(angle_rad: np.ndarray | float) -> np.ndarray | float:
    return (angle_rad + math.pi) % (2 * math.pi) - math.pi


class RouteCriteria:
    """Route completion and infractions of one route, updated snapshot by snapshot.

    Route progress is the highest ``snapshot.route_index`` reached, in metres by ``Route.along_m``.

    Args:
        route: the route driven; ``route.length_m`` is the length scored and timed.
        on_route_lanes: lanes counted as inside the route lanes (include every lane of the route
            edges in the route direction: CARLA lets the ego change to a parallel lane).
        obstacles: static obstacles (K, 5): cx, cy, heading_rad, length_m, width_m.
        dt_s: the simulation step.
    """

    def __init__(self, route: Route, on_route_lanes: frozenset[str], obstacles: np.ndarray, dt_s: float,
                 config: CriteriaConfig = CriteriaConfig()) -> None:
        obstacles = np.asarray(obstacles, float)
        if len(route.points_xy_m) < 2:
            raise CriteriaError(f"route needs at least 2 dense points, got {len(route.points_xy_m)}")
        if not on_route_lanes:
            raise CriteriaError("on_route_lanes is empty")
        if obstacles.ndim != 2 or obstacles.shape[1] != 5:
            raise CriteriaError(f"obstacles must be an array (K, 5), got shape {obstacles.shape}")
        if not dt_s > 0:
            raise CriteriaError(f"dt_s must be > 0, got {dt_s}")
        self.route, self.config, self.dt_s = route, config, dt_s
        self._started_utc = datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
        self._on_route_lanes = frozenset(on_route_lanes)
        self._obstacles = obstacles
        self._obstacle_ids = tuple(f"obstacle_{k}" for k in range(len(obstacles)))
        self.route_length_m = route.length_m
        self.timeout_s = float(int(config.timeout_s_per_m * self.route_length_m + config.timeout_delay_s))
        self._infractions: list[Infraction] = []
        self._end: RouteEnd | None = None
        self._last: Snapshot | None = None
        self._start_s = 0.0
        self._max_index = 0
        self._driven_route_m = 0.0
        self._outside_route_lanes_m = 0.0
        self._out_of_route_m = 0.0
        self._in_safe_route = True
        self._collision_xy: list[np.ndarray] = []
        self._last_hit_id: str | None = None
        self._last_hit_s = 0.0
        self._light_fired = False
        self._last_valid_speed_s = 0.0

    # ---------------------------------------------------------------- state
    @property
    def end(self) -> RouteEnd | None:
        """Why the route ended, None while it runs."""
        return self._end

    @property
    def finished(self) -> bool:
        """The route has ended: completed, deviated, blocked or timed out."""
        return self._end is not None

    @property
    def infractions(self) -> tuple[Infraction, ...]:
        """Every infraction so far, in order (the outside-route-lanes share is in `record`)."""
        return tuple(self._infractions)

    @property
    def route_completion_pct(self) -> float:
        """Share of the route passed so far (100 once completed)."""
        if self._end is RouteEnd.COMPLETED:
            return 100.0
        return min(100.0, 100.0 * self.route.along_m(self._max_index) / self.route_length_m)

    @property
    def outside_route_lanes_pct(self) -> float:
        """Share of the route distance driven so far outside the route lanes."""
        if self._driven_route_m == 0:
            return 0.0
        return 100.0 * self._outside_route_lanes_m / self._driven_route_m

    @property
    def duration_game_s(self) -> float:
        return 0.0 if self._last is None else self._last.time_s - self._start_s

    # ---------------------------------------------------------------- update
    def update(self, snapshot: Snapshot) -> list[Infraction]:
        """Score one more snapshot; returns the infractions it adds."""
        if self.finished:
            raise CriteriaError(f"route already ended ({self._end.value}); update called again")
        if not 0 <= snapshot.route_index < len(self.route.points_xy_m):
            raise CriteriaError(f"snapshot.route_index {snapshot.route_index} outside the route's "
                                f"{len(self.route.points_xy_m)} points")
        if self._last is None:
            self._start_s = self._last_valid_speed_s = snapshot.time_s
        elif snapshot.time_s <= self._last.time_s:
            raise CriteriaError(f"snapshot time {snapshot.time_s} s does not follow {self._last.time_s} s")
        count = len(self._infractions)
        self._check_collisions(snapshot)
        self._check_red_light(snapshot)
        route_m = self._route_distance_m(snapshot)
        if route_m < self.config.deviation_max_m:
            self._in_safe_route = route_m < self.config.deviation_safe_m
        self._advance_route(snapshot)
        self._check_route_end(snapshot, route_m)
        self._last = snapshot
        return self._infractions[count:]

    def _add(self, key: str, text: str, time_s: float, x_m: float, y_m: float, other_id: str = "") -> None:
        self._infractions.append(Infraction(key, text, time_s, float(x_m), float(y_m), other_id))

    def _check_collisions(self, snapshot: Snapshot) -> None:
        """Ego box against every actor and obstacle, at each simulation step since the last update."""
        actors, ego = snapshot.actors, snapshot.ego
        previous = self._last or snapshot
        elapsed_s = snapshot.time_s - previous.time_s
        ego_now = np.array([ego.x_m, ego.y_m, ego.heading_rad])
        ego_before = np.array([previous.ego.x_m, previous.ego.y_m, previous.ego.heading_rad])
        actor_boxes = np.column_stack([actors.xy_m, actors.heading_rad, actors.length_m, actors.width_m])
        boxes = np.concatenate([actor_boxes.reshape(-1, 5), self._obstacles])
        move_m = np.concatenate([actors.speed_mps * elapsed_s + MOVE_MARGIN_M, np.zeros(len(self._obstacles))])
        reach_m = (math.hypot(ego.length_m, ego.width_m) / 2 + np.hypot(boxes[:, 3], boxes[:, 4]) / 2
                   + math.dist(ego_now[:2], ego_before[:2]) + move_m)
        near = np.flatnonzero(np.hypot(boxes[:, 0] - ego.x_m, boxes[:, 1] - ego.y_m) < reach_m)
        if near.size == 0:
            return
        actor_rows, obstacle_rows = near[near < len(actors)], near[near >= len(actors)] - len(actors)
        ids = [actors.ids[i] for i in actor_rows] + [self._obstacle_ids[k] for k in obstacle_rows]
        type_ids = [_KIND_TYPE[k] for k in actors.kind[actor_rows].tolist()] + [_OBSTACLE_TYPE] * len(obstacle_rows)
        now = boxes[near]  # the actor rows first
        before = now.copy()
        steps = max(1, round(elapsed_s / self.dt_s))
        if steps > 1 and len(actor_rows):  # actors move from their previous poses unless they jumped (teleport)
            previous_row = dict(zip(previous.actors.ids, range(len(previous.actors))))
            j = np.array([previous_row.get(actor_id, -1) for actor_id in ids[:len(actor_rows)]])
            matched = np.flatnonzero(j >= 0)
            pose = np.column_stack([previous.actors.xy_m[j[matched]], previous.actors.heading_rad[j[matched]]])
            moved_m = np.hypot(*(pose[:, :2] - now[matched, :2]).T)
            plausible = moved_m <= move_m[actor_rows[matched]]
            before[matched[plausible], :3] = pose[plausible]
        for step in range(1, steps + 1):
            f = step / steps
            boxes_f = before + f * (now - before)
            boxes_f[:, 2] = before[:, 2] + f * _wrap_rad(now[:, 2] - before[:, 2])
            ego_f = ego_before + f * (ego_now - ego_before)
            ego_f[2] = ego_before[2] + f * _wrap_rad(ego_now[2] - ego_before[2])
            hits = np.flatnonzero(boxes_overlap(np.array([*ego_f, ego.length_m, ego.width_m]), boxes_f))
            self._register_collisions(previous.time_s + f * elapsed_s, ego_f[:2],
                                      [(ids[k], type_ids[k]) for k in hits])

    def _register_collisions(self, time_s: float, ego_xy: np.ndarray, hits: list[tuple[str, str]]) -> None:
        """CARLA's CollisionTest dedupe: near an earlier collision, or the last actor hit, is ignored."""
        c = self.config
        self._collision_xy = [xy for xy in self._collision_xy
                              if np.hypot(*(ego_xy - xy)) <= c.collision_forget_radius_m]
        if self._last_hit_id is not None and time_s - self._last_hit_s > c.collision_same_actor_s:
            self._last_hit_id = None
        for other_id, type_id in hits:
            if other_id == self._last_hit_id:
                continue
            if any(np.hypot(*(ego_xy - xy)) <= c.collision_ignore_radius_m for xy in self._collision_xy):
                continue
            text = f"Agent collided against object with type={type_id} and id={other_id} at {_at(*ego_xy)}"
            self._add(_collision_key(type_id), text, time_s, *ego_xy, other_id)
            self._collision_xy.append(ego_xy.copy())
            self._last_hit_id, self._last_hit_s = other_id, time_s

    def _check_red_light(self, snapshot: Snapshot) -> None:
        """The front bumper crossing the stop line of the light ahead while it is red, once per pass."""
        light, before = snapshot.ego_light, self._last.ego_light if self._last else None
        same_light = (light is not None and before is not None
                      and (light.tls_id, light.link_index) == (before.tls_id, before.link_index))
        if not same_light:
            self._light_fired = False
            return
        if before.distance_m > 0 >= light.distance_m and light.is_red and not self._light_fired:
            ego = snapshot.ego
            x_m = ego.x_m + math.cos(ego.heading_rad) * ego.length_m / 2
            y_m = ego.y_m + math.sin(ego.heading_rad) * ego.length_m / 2
            self._add("red_light", f"Agent ran a red light {light.tls_id} at {_at(x_m, y_m)}",
                      snapshot.time_s, x_m, y_m, light.tls_id)
            self._light_fired = True

    def _advance_route(self, snapshot: Snapshot) -> None:
        """Route progress, and the share of it driven outside the route lanes or out of the route."""
        if snapshot.route_index <= self._max_index:
            return
        gained_m = self.route.along_m(snapshot.route_index - self._max_index)
        self._max_index = snapshot.route_index
        self._driven_route_m += gained_m
        if snapshot.ego_lane_id not in self._on_route_lanes:
            self._outside_route_lanes_m += gained_m
        if not self._in_safe_route:
            self._out_of_route_m += gained_m

    def _route_distance_m(self, snapshot: Snapshot) -> float:
        """Distance of the ego centre to the nearest dense route point around route_index."""
        w, i = self.config.deviation_window_points, snapshot.route_index
        near = self.route.points_xy_m[max(0, i - w):i + w + 1]
        return float(np.min(np.hypot(near[:, 0] - snapshot.ego.x_m, near[:, 1] - snapshot.ego.y_m)))

    def _check_route_end(self, snapshot: Snapshot, route_m: float) -> None:
        """Completion first, then route deviation, blocked, timeout; each ends the route."""
        c, ego, t = self.config, snapshot.ego, snapshot.time_s
        goal_m = math.dist((ego.x_m, ego.y_m), self.route.points_xy_m[-1])
        if self.route_completion_pct > c.completion_min_pct and goal_m < c.completion_goal_radius_m:
            self._end = RouteEnd.COMPLETED
            return
        out_pct = 100.0 * self._out_of_route_m / self.route_length_m
        if route_m >= c.deviation_max_m or out_pct > c.deviation_max_route_pct:
            self._add("route_dev", f"Agent deviated from the route at {_at(ego.x_m, ego.y_m)}", t, ego.x_m, ego.y_m)
            self._end = RouteEnd.DEVIATED
            return
        if ego.speed_mps >= c.blocked_speed_mps:
            self._last_valid_speed_s = t
        elif t - self._last_valid_speed_s > c.blocked_time_s:
            self._add("vehicle_blocked", f"Agent got blocked at {_at(ego.x_m, ego.y_m)}", t, ego.x_m, ego.y_m)
            self._end = RouteEnd.BLOCKED
            return
        if t - self._start_s >= self.timeout_s:
            self._add("route_timeout", "Route timeout.", t, ego.x_m, ego.y_m)
            self._end = RouteEnd.TIMED_OUT

    # ---------------------------------------------------------------- record
    def _outside_route_lanes_text(self) -> str | None:
        """The leaderboard's outside-route-lanes text, or None if the ego never left them."""
        if self._outside_route_lanes_m == 0:
            return None
        return (f"Agent went outside its route lanes for about {round(self._outside_route_lanes_m, 3)} meters "
                f"({round(self.outside_route_lanes_pct, 2)}% of the completed route)")

    def record(self, route_id: str, index: int, duration_system_s: float, failure: str = "") -> RouteRecord:
        """The leaderboard record so far; `failure` names an outside stop (e.g. "Simulation crashed")."""
        texts: dict[str, list[str]] = {key: [] for key in INFRACTION_KEYS}
        for infraction in self._infractions:
            texts[infraction.key].append(infraction.text)
        outside = self._outside_route_lanes_text()
        if outside is not None:
            texts["outside_route_lanes"].append(outside)
        counts = {key: len(value) for key, value in texts.items()}
        scores = route_scores(self.route_completion_pct, counts, self.outside_route_lanes_pct)
        if self._end is not None:
            status = self._end.value
        else:
            status = f"Failed - {failure}" if failure else "Failed"
        return RouteRecord(index=index, route_id=route_id, status=status, scores=scores,
                           infractions={key: tuple(value) for key, value in texts.items()},
                           duration_game_s=self.duration_game_s, duration_system_s=duration_system_s,
                           route_length_m=self.route_length_m, timestamp=self._started_utc)
