"""The data that flows through the loop: world frame is SUMO's (x east, y north, metres).

Angles are radians, counter-clockwise from east (``heading_rad``). SUMO's degrees are converted
only in :mod:`metdrive_sumo.world.sumo`. Ego frame: x forward, y left.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

import numpy as np


class Command(enum.IntEnum):
    """High-level route command, numbered as CARLA's RoadOption."""

    LEFT = 1
    RIGHT = 2
    STRAIGHT = 3
    LANE_FOLLOW = 4


class ActorKind(enum.IntEnum):
    VEHICLE = 0
    PEDESTRIAN = 1
    BICYCLE = 2


@dataclass(frozen=True)
class Control:
    """Driver inputs: steer in [-1, 1] (positive = left), throttle and brake in [0, 1]."""

    steer: float = 0.0
    throttle: float = 0.0
    brake: float = 0.0


@dataclass(frozen=True)
class EgoState:
    """Ego pose at the box centre, with the last applied driver inputs."""

    x_m: float
    y_m: float
    heading_rad: float
    speed_mps: float
    steer_angle_rad: float = 0.0
    steer: float = 0.0
    throttle: float = 0.0
    brake: float = 0.0
    length_m: float = 4.6
    width_m: float = 1.9
    height_m: float = 1.5


@dataclass(frozen=True)
class Actors:
    """Every actor near the ego as parallel arrays (N rows). Poses are box centres."""

    ids: tuple[str, ...]
    kind: np.ndarray  # (N,) int8, ActorKind
    xy_m: np.ndarray  # (N, 2) float64
    heading_rad: np.ndarray  # (N,)
    length_m: np.ndarray  # (N,)
    width_m: np.ndarray  # (N,)
    height_m: np.ndarray  # (N,)
    speed_mps: np.ndarray  # (N,)
    color_rgb: np.ndarray  # (N, 3) uint8

    @staticmethod
    def empty() -> Actors:
        z = np.zeros(0)
        return Actors((), np.zeros(0, np.int8), np.zeros((0, 2)), z, z, z, z, z, np.zeros((0, 3), np.uint8))

    def __len__(self) -> int:
        return len(self.ids)


RED_LETTERS, YELLOW_LETTERS = "rRu", "yY"  # SUMO signal letters meaning stop, and about to turn red
GREEN_LETTERS = "gG"  # SUMO signal letters meaning go (g: yield to the priority stream)
STANDING_MPS = 0.1  # the leaderboard's blocked speed: below it the ego stands


@dataclass(frozen=True)
class LightInfo:
    """The traffic light governing the ego's next junction on its route, if any."""

    tls_id: str
    link_index: int
    state: str  # SUMO letter: 'r', 'y', 'g', 'G', 'o', 'O', 'u', 's'
    distance_m: float  # along the route from the ego to the stop line

    @property
    def is_red(self) -> bool:
        return self.state in RED_LETTERS

    @property
    def is_yellow(self) -> bool:
        return self.state in YELLOW_LETTERS


@dataclass(frozen=True)
class Snapshot:
    """The world at one simulation instant, as the sensors, agents and criteria see it."""

    time_s: float
    ego: EgoState
    actors: Actors
    tls_states: dict[str, str]  # traffic light id -> SUMO state string, one letter per link
    ego_light: LightInfo | None = None
    route_index: int = 0  # index of the dense route point nearest the ego
    ego_lane_id: str = ""  # SUMO lane the ego is on ("" if off-road)


POINT_SPACING_M = 1.0  # between a route's dense points, as world.route builds them


@dataclass(frozen=True)
class Route:
    """A route through the net: SUMO edges, dense points ``point_spacing_m`` apart and sparse target points.

    Dense point indices (``Snapshot.route_index``, ``target_point_index``) become metres along the
    route through :meth:`along_m`.
    """

    edges: tuple[str, ...]
    points_xy_m: np.ndarray  # (N, 2) point_spacing_m apart along the lane centre lines
    heading_rad: np.ndarray  # (N,)
    lane_ids: tuple[str, ...]  # (N,) lane (incl. internal junction lanes) of each point
    commands: np.ndarray  # (N,) int8, Command of each point
    target_xy_m: np.ndarray  # (M, 2) sparse target points, the last one is the goal
    target_commands: np.ndarray  # (M,) int8
    target_point_index: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))  # (M,) dense index
    target_handover_m: float = 4.0  # a target is handed on once it is nearer than this along the route
    point_spacing_m: float = POINT_SPACING_M

    def along_m(self, index: float) -> float:
        """Distance along the route from its first dense point to (fractional) dense point ``index``."""
        return float(index) * self.point_spacing_m

    @property
    def length_m(self) -> float:
        return self.along_m(len(self.points_xy_m) - 1)

    def offset_m(self, index: int, x_m: float, y_m: float, window_points: int = 4) -> float:
        """Signed distance (+ left) from (x_m, y_m) to the centre line within ``window_points`` of ``index``."""
        points = self.points_xy_m
        low, high = max(index - window_points, 0), min(index + window_points + 1, len(points) - 1)
        if high <= low:
            return 0.0
        start, direction = points[low:high], points[low + 1:high + 1] - points[low:high]
        rel = np.array([x_m, y_m]) - start
        t = np.clip((rel * direction).sum(1) / np.maximum((direction**2).sum(1), 1e-9), 0.0, 1.0)
        off = rel - t[:, None] * direction
        k = int(np.argmin(np.hypot(off[:, 0], off[:, 1])))
        side = 1.0 if direction[k, 0] * off[k, 1] - direction[k, 1] * off[k, 0] >= 0 else -1.0
        return side * float(np.hypot(*off[k]))
