"""TransFuser's waypoint-following controller: two PIDs, its brake rules, and the creep rule.

Per call (one policy step, ``step_dt_s`` apart), with waypoints in the ego frame (x forward,
y left, metres, ``waypoint_dt_s`` apart):

- desired speed = ‖wp0 − wp1‖ / waypoint_dt_s (TransFuser: 2·‖wp0 − wp1‖ for 0.5 s);
- brake if desired < 0.4 m/s or speed / desired > 1.1;
- throttle = speed PID(clip(desired − speed, 0, 0.25)) clipped to [0, 0.75], 0 when braking;
- aim = the point ``aim_index`` along the waypoints: TransFuser's (wp0 + wp1) / 2 by default
  (``aim_index=0.5``; 1.0 is wp1). Aiming at wp1 raised the held-out DS of both shipped agents but
  lowered METDrive's on training-town routes, within route-to-route noise (results/lite-checkpoints);
- steer = ``steer_gain`` · turn PID(deg(atan2(aim_y, aim_x)) / 90) clipped to [−1, 1]. TransFuser's gains
  were tuned on CARLA's lincoln.mkz2017, whose steer 1 turns the wheels 70°; our car's turns them 35°,
  so ``steer_gain`` 2 gives TransFuser's wheel angles (1, the default, gives half of them: even on
  perfect waypoints the car then leaves town02's turns up to 2.5 m wide). On learned waypoints gain 2
  drove far worse, whether the checkpoint was trained at 1 or at 2 (results/lite-checkpoints, the steer-gain-2 experiment).
  A checkpoint's input spec says which gain its history's steer was made with. The angle error is 0 when
  braking or standing (speed < 0.01 m/s) so the integral does not wind up. Our y is left and
  ``Control.steer`` positive is left, so the angle keeps its sign;
- steer along a path instead, when one is given (``path_ego``: points a fixed distance apart along the
  way ahead, a path head's output): pure pursuit from the rear axle, as the expert steers, to the path's
  point ``path_lookahead_m`` + ``path_lookahead_per_mps`` · speed ahead of the ego along it. Time-spaced
  waypoints bunch up when slow, so their aim angle, and with it the PID's steer, shrinks with speed
  (town02's slow, tight right turns came out wide); the path's geometry does not.
- creep: after ``stuck_time_s`` (55 s, TransFuser's 1100 frames at 20 Hz) below 0.1 m/s, the
  desired speed is forced to 4 m/s for ``creep_time_s`` (1.5 s), unless ``way_ahead_occupied``
  (TransFuser's LiDAR safety box): then it brakes and the stopped timer restarts (wait it out).
- standing start (``start_speed_mps`` > 0; 0, TransFuser's rule, is the default): once stopped (below
  0.1 m/s) it stays braked until the desired speed reaches ``start_speed_mps`` (or a creep begins).
  A network that predicts 0.4-1 m/s while standing at a red light otherwise starts and brakes in
  turn and inches across the stop line; held, the same network also halts at green while it yields
  (results/traffic-lights: red runs 3 -> 1, stalls at green 0 -> 9 at 1 m/s);
- ``must_stop`` (the agent's safety rules) brakes fully, except during a creep that began while it
  held: the creep rule is what ends a standoff, so only ``way_ahead_occupied`` holds that one back.
- ``way_clear`` (the safety rules see nothing ahead and no light to stop for) starts the creep after
  ``clear_stuck_time_s`` (2 s) stopped instead of 55 s: the network's own waypoints tend to stay at a
  standstill once stopped (the METDrive paper's halt at a green light). Such a creep gives way to
  ``must_stop`` as soon as it holds.

Both PIDs take an integral as the mean of the last 20 errors and a derivative as the last
difference, per call: their gains assume TransFuser's 10 Hz policy rate. Non-finite waypoints
give a full brake and ``non_finite_waypoints=True`` (nothing is raised, no state changes).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from metdrive_sumo.errors import ConfigError
from metdrive_sumo.types import Control
from metdrive_sumo.world.ego import EgoParams


class PIDController:
    """u = K_P·e + K_I·mean(last ``window`` errors) + K_D·(e − previous e); the window starts as zeros."""

    def __init__(self, k_p: float, k_i: float, k_d: float, window: int = 20) -> None:
        if window < 2:
            raise ConfigError(f"PID window must hold at least 2 errors, got {window}")
        self.k_p, self.k_i, self.k_d = k_p, k_i, k_d
        self.errors: deque[float] = deque([0.0] * window, maxlen=window)

    def step(self, error: float) -> float:
        self.errors.append(float(error))
        integral = sum(self.errors) / len(self.errors)
        derivative = self.errors[-1] - self.errors[-2]
        return self.k_p * error + self.k_i * integral + self.k_d * derivative


@dataclass(frozen=True)
class ControllerConfig:
    """TransFuser's gains and thresholds (team_code_transfuser/config.py)."""

    step_dt_s: float = 0.1  # time between calls (the policy period)
    waypoint_dt_s: float = 0.5
    turn_kp: float = 1.25
    turn_ki: float = 0.75
    turn_kd: float = 0.3
    aim_index: float = 0.5  # fractional waypoint index the turn PID aims at
    steer_gain: float = 1.0  # our steer command per unit of the turn PID's output (2: TransFuser's wheel angles)
    speed_kp: float = 5.0
    speed_ki: float = 0.5
    speed_kd: float = 1.0
    pid_window: int = 20
    brake_speed_mps: float = 0.4
    brake_ratio: float = 1.1
    clip_delta_mps: float = 0.25
    max_throttle: float = 0.75
    standing_speed_mps: float = 0.01  # below: no steering error is fed to the turn PID
    stopped_speed_mps: float = 0.1  # below: the stopped timer runs
    stuck_time_s: float = 55.0
    clear_stuck_time_s: float = 2.0  # with way_clear
    creep_time_s: float = 1.5
    creep_speed_mps: float = 4.0
    start_speed_mps: float = 0.0  # once stopped, brake until the desired speed reaches this (0: off)
    # steering along a path: the expert's pure pursuit (agents.expert), its aim measured from the ego's centre
    path_lookahead_m: float = 2.9
    path_lookahead_per_mps: float = 0.25
    wheelbase_m: float = EgoParams.wheelbase_m
    rear_axle_to_centre_m: float = EgoParams.rear_axle_to_centre_m
    max_steer_rad: float = EgoParams.max_steer_rad

    def __post_init__(self) -> None:
        if self.step_dt_s <= 0 or self.waypoint_dt_s <= 0:
            raise ConfigError("step_dt_s and waypoint_dt_s must be positive")
        if not self.steer_gain > 0:
            raise ConfigError(f"steer_gain must be positive, got {self.steer_gain}")
        if self.aim_index < 0:
            raise ConfigError(f"aim_index must be >= 0, got {self.aim_index}")
        if self.start_speed_mps < 0:
            raise ConfigError(f"start_speed_mps must be >= 0, got {self.start_speed_mps}")


class ControllerState:
    """Everything the controller remembers within one episode; make a new one per episode."""

    def __init__(self, config: ControllerConfig | None = None) -> None:
        self.config = config or ControllerConfig()
        c = self.config
        self.turn = PIDController(c.turn_kp, c.turn_ki, c.turn_kd, c.pid_window)
        self.speed = PIDController(c.speed_kp, c.speed_ki, c.speed_kd, c.pid_window)
        self.stopped_s = 0.0
        self.creep_left_s = 0.0
        self.creep_overrides_stop = False  # the running creep began while must_stop held
        self.held_at_stop = False  # stopped, and the desired speed has not reached start_speed_mps since


@dataclass(frozen=True)
class ControlResult:
    """The control to apply and why: what the caller logs."""

    control: Control
    desired_speed_mps: float
    creeping: bool = False
    creep_blocked: bool = False  # a creep was cancelled because the way ahead is occupied
    safety_stop: bool = False  # braked because the caller said must_stop
    non_finite_waypoints: bool = False


FULL_BRAKE = Control(steer=0.0, throttle=0.0, brake=1.0)


def waypoints_to_control(waypoints_ego: object, speed_mps: float, state: ControllerState,
                         way_ahead_occupied: bool = False, must_stop: bool = False,
                         way_clear: bool = False, path_ego: object | None = None) -> ControlResult:
    """Follow (K >= 2, 2) ego-frame waypoints (array or tensor) at the measured ``speed_mps``, steering
    along the (P >= 2, 2) ``path_ego`` points instead of the waypoints when given."""
    points = _as_points(waypoints_ego)
    path = _as_points(path_ego) if path_ego is not None else None
    if not math.isfinite(speed_mps):
        raise ValueError(f"speed_mps must be finite, got {speed_mps}")
    if not np.isfinite(points).all() or (path is not None and not np.isfinite(path).all()):
        return ControlResult(FULL_BRAKE, 0.0, non_finite_waypoints=True)
    c = state.config
    if state.creep_left_s <= 0.0 and state.stopped_s >= (c.clear_stuck_time_s if way_clear else c.stuck_time_s):
        state.creep_left_s, state.stopped_s, state.creep_overrides_stop = c.creep_time_s, 0.0, must_stop
    creeping = state.creep_left_s > 0.0
    creep_blocked = creeping and (way_ahead_occupied or (must_stop and not state.creep_overrides_stop))
    if creep_blocked:
        state.creep_left_s, creeping = 0.0, False

    safety_stop = must_stop and not creeping
    desired_mps = c.creep_speed_mps if creeping else float(np.linalg.norm(points[0] - points[1])) / c.waypoint_dt_s
    if c.start_speed_mps > 0.0 and speed_mps < c.stopped_speed_mps:
        state.held_at_stop = True
    if creeping or desired_mps >= c.start_speed_mps:
        state.held_at_stop = False
    brake = (creep_blocked or safety_stop or state.held_at_stop or desired_mps < c.brake_speed_mps
             or speed_mps / desired_mps > c.brake_ratio)
    delta_mps = min(max(desired_mps - speed_mps, 0.0), c.clip_delta_mps)
    throttle = min(max(state.speed.step(delta_mps), 0.0), c.max_throttle)
    if path is not None:
        steer = pure_pursuit_steer(path, c.path_lookahead_m + c.path_lookahead_per_mps * speed_mps, c)
    else:
        aim = _point_at(points, c.aim_index)
        angle = math.degrees(math.atan2(aim[1], aim[0])) / 90.0
        if brake or speed_mps < c.standing_speed_mps:
            angle = 0.0
        steer = min(max(c.steer_gain * state.turn.step(angle), -1.0), 1.0)

    if creeping:
        state.creep_left_s -= c.step_dt_s
    state.stopped_s = state.stopped_s + c.step_dt_s if speed_mps < c.stopped_speed_mps else 0.0
    control = Control(steer=steer, throttle=0.0 if brake else throttle, brake=1.0 if brake else 0.0)
    return ControlResult(control, desired_mps, creeping=creeping, creep_blocked=creep_blocked, safety_stop=safety_stop)


def pure_pursuit_steer(path_ego: np.ndarray, lookahead_m: float, config: ControllerConfig) -> float:
    """The steer in [-1, 1] that puts the rear axle on a circle through the path's point ``lookahead_m``
    along it from the ego's centre (the path's last point if it is shorter)."""
    polyline = np.vstack([np.zeros((1, 2)), path_ego])
    arc_m = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(polyline, axis=0), axis=1))])
    aim_x = float(np.interp(lookahead_m, arc_m, polyline[:, 0])) + config.rear_axle_to_centre_m
    aim_y = float(np.interp(lookahead_m, arc_m, polyline[:, 1]))
    return pursuit_steer(math.atan2(aim_y, aim_x), math.hypot(aim_x, aim_y), config.wheelbase_m, config.max_steer_rad)


def pursuit_steer(alpha_rad: float, distance_m: float, wheelbase_m: float, max_steer_rad: float) -> float:
    """Pure pursuit's steer in [-1, 1] toward an aim point ``distance_m`` from the rear axle, ``alpha_rad``
    off the heading (distances under 1 m count as 1 m); the expert's law as well as the path's."""
    steer_rad = math.atan2(2.0 * wheelbase_m * math.sin(alpha_rad), max(distance_m, 1.0))
    return min(max(steer_rad / max_steer_rad, -1.0), 1.0)


def _point_at(points: np.ndarray, index: float) -> np.ndarray:
    """The point a fractional ``index`` along a polyline of waypoints (clamped to the last)."""
    low = min(int(index), len(points) - 1)
    high = min(low + 1, len(points) - 1)
    fraction = min(index - low, 1.0)
    return points[low] + fraction * (points[high] - points[low])


def _as_points(waypoints_ego: object) -> np.ndarray:
    detach = getattr(waypoints_ego, "detach", None)  # a torch tensor, without importing torch here
    values = detach().cpu().numpy() if detach is not None else waypoints_ego
    points = np.asarray(values, dtype=np.float64)
    if points.ndim != 2 or points.shape[0] < 2 or points.shape[1] != 2:
        raise ValueError(f"waypoints must have shape (K >= 2, 2), got {points.shape}")
    return points
