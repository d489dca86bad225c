"""TransFuser PID controller on hand-built waypoints (pure functions of their inputs)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from metdrive_sumo.control import ControllerConfig, ControllerState, PIDController, waypoints_to_control
from metdrive_sumo.control.pid import pure_pursuit_steer
from metdrive_sumo.data.features import to_ego_frame
from metdrive_sumo.errors import ConfigError
from metdrive_sumo.types import EgoState
from metdrive_sumo.world.ego import BicycleModel


def straight(speed_mps: float, k: int = 4, dt_s: float = 0.5) -> np.ndarray:
    return np.array([[speed_mps * dt_s * (i + 1), 0.0] for i in range(k)])


def arc(speed_mps: float, yaw_rate_rps: float, k: int = 4, dt_s: float = 0.5) -> np.ndarray:
    radius = speed_mps / yaw_rate_rps
    angles = yaw_rate_rps * dt_s * np.arange(1, k + 1)
    return np.stack([radius * np.sin(angles), radius * (1 - np.cos(angles))], axis=1)  # y left


def test_pid_integral_is_window_mean_and_derivative_last_difference() -> None:
    pid = PIDController(1.0, 2.0, 3.0, window=4)
    assert pid.step(1.0) == pytest.approx(1.0 + 2.0 * 0.25 + 3.0 * 1.0)
    assert pid.step(3.0) == pytest.approx(3.0 + 2.0 * 1.0 + 3.0 * 2.0)
    for _ in range(4):
        pid.step(2.0)
    assert pid.step(2.0) == pytest.approx(2.0 + 2.0 * 2.0)  # window full of 2.0, no change


def test_straight_waypoints_give_no_steer_and_throttle_when_slow() -> None:
    state = ControllerState()
    for _ in range(10):
        result = waypoints_to_control(straight(5.0), 3.0, state)
    assert result.control.steer == pytest.approx(0.0, abs=1e-9)
    assert result.desired_speed_mps == pytest.approx(5.0)
    assert 0.0 < result.control.throttle <= 0.75 and result.control.brake == 0.0


def test_the_steer_gain_multiplies_the_turn_pids_steer_up_to_full_lock() -> None:
    steer = {gain: waypoints_to_control(arc(5.0, 0.3), 5.0, ControllerState(ControllerConfig(steer_gain=gain))).control.steer
             for gain in (1.0, 2.0, 50.0)}
    assert 0.0 < steer[1.0] < 0.5 and steer[2.0] == pytest.approx(2.0 * steer[1.0]) and steer[50.0] == 1.0
    with pytest.raises(ValueError, match="steer_gain"):
        ControllerConfig(steer_gain=0.0)


def test_left_curve_steers_left_and_right_curve_right() -> None:
    left = waypoints_to_control(arc(5.0, 0.5), 5.0, ControllerState()).control
    right = waypoints_to_control(arc(5.0, -0.5), 5.0, ControllerState()).control
    assert left.steer > 0.05 and right.steer < -0.05
    assert left.steer == pytest.approx(-right.steer)


def test_aim_index_picks_the_point_the_turn_pid_aims_at() -> None:
    waypoints = np.array([[2.0, 0.0], [4.0, 2.0], [6.0, 4.0], [8.0, 6.0]])
    for aim_index, aim in ((0.5, (3.0, 1.0)), (1.0, (4.0, 2.0)), (9.0, (8.0, 6.0))):  # past the end: the last
        config = ControllerConfig(turn_kp=1.0, turn_ki=0.0, turn_kd=0.0, aim_index=aim_index)
        steer = waypoints_to_control(waypoints, 2.0, ControllerState(config)).control.steer
        assert steer == pytest.approx(math.degrees(math.atan2(aim[1], aim[0])) / 90.0)
    with pytest.raises(ValueError, match="aim_index"):
        ControllerConfig(aim_index=-0.5)


def test_stopped_waypoints_brake() -> None:
    result = waypoints_to_control(np.zeros((4, 2)), 2.0, ControllerState())
    assert result.control.brake == 1.0 and result.control.throttle == 0.0
    assert result.desired_speed_mps == 0.0


def test_too_fast_for_waypoints_brakes() -> None:
    result = waypoints_to_control(straight(4.0), 4.0 * 1.2, ControllerState())
    assert result.control.brake == 1.0


def test_non_finite_waypoints_give_full_brake_flag() -> None:
    state = ControllerState()
    waypoints = torch.tensor(straight(5.0), requires_grad=True) * torch.tensor([[1.0, float("nan")]] * 4)
    result = waypoints_to_control(waypoints, 5.0, state)
    assert result.non_finite_waypoints
    assert result.control.brake == 1.0 and result.control.throttle == 0.0 and result.control.steer == 0.0
    assert list(state.turn.errors) == [0.0] * 20  # nothing stepped
    result = waypoints_to_control(np.full((4, 2), np.inf), 5.0, state)
    assert result.non_finite_waypoints


def test_bad_waypoint_shape_or_speed_raise() -> None:
    with pytest.raises(ValueError, match="shape"):
        waypoints_to_control(np.zeros((1, 2)), 1.0, ControllerState())
    with pytest.raises(ValueError, match="speed_mps"):
        waypoints_to_control(straight(2.0), math.nan, ControllerState())


def run_stopped(state: ControllerState, seconds: float, occupied: bool = False) -> list:
    steps = round(seconds / state.config.step_dt_s)
    return [waypoints_to_control(np.zeros((4, 2)), 0.0, state, way_ahead_occupied=occupied) for _ in range(steps)]


def test_creep_after_stuck_time_then_stops_creeping() -> None:
    state = ControllerState(ControllerConfig(step_dt_s=0.5, stuck_time_s=10.0, creep_time_s=1.5))
    results = run_stopped(state, 10.0)
    assert not any(r.creeping for r in results)
    creep = run_stopped(state, 1.5)
    assert all(r.creeping for r in creep)
    assert all(r.control.brake == 0.0 and r.control.throttle > 0.0 for r in creep)
    assert all(r.desired_speed_mps == 4.0 for r in creep)
    assert not run_stopped(state, 0.5)[0].creeping  # creep over, waiting again


def test_creep_cancelled_when_way_ahead_occupied() -> None:
    state = ControllerState(ControllerConfig(step_dt_s=0.5, stuck_time_s=10.0))
    run_stopped(state, 10.0, occupied=True)
    blocked = run_stopped(state, 0.5, occupied=True)[0]
    assert blocked.creep_blocked and not blocked.creeping and blocked.control.brake == 1.0
    assert not any(r.creeping for r in run_stopped(state, 9.0))  # the stopped timer restarted


def test_moving_resets_stopped_timer() -> None:
    state = ControllerState(ControllerConfig(step_dt_s=0.5, stuck_time_s=10.0))
    run_stopped(state, 9.5)
    waypoints_to_control(straight(3.0), 3.0, state)
    assert state.stopped_s == 0.0
    assert not any(r.creeping for r in run_stopped(state, 9.5))


def distance_driven_m(config: ControllerConfig, desired_mps: float, seconds: float,
                       car: BicycleModel | None = None) -> tuple[float, BicycleModel]:
    """(metres driven, the car) with waypoints that ask for ``desired_mps``, from a standstill by default."""
    car = car or BicycleModel(EgoState(0.0, 0.0, 0.0, 0.0))
    state, start_m = ControllerState(config), car.state.x_m
    for _ in range(round(seconds / config.step_dt_s)):
        car.step(waypoints_to_control(straight(desired_mps), car.state.speed_mps, state).control, config.step_dt_s)
    return car.state.x_m - start_m, car


def test_a_standing_start_keeps_a_stopped_car_from_inching_on_until_the_waypoints_ask_to_go() -> None:
    transfuser, held = ControllerConfig(), ControllerConfig(start_speed_mps=1.0)
    inched_m, _ = distance_driven_m(transfuser, 0.7, 20.0)  # a network's noise while it stands at a red light
    assert inched_m > 2.0  # TransFuser's rules start and brake in turn: over a stop line
    standing_m, car = distance_driven_m(held, 0.7, 20.0)
    assert standing_m == 0.0
    driven_m, car = distance_driven_m(held, 5.0, 3.0, car)  # the waypoints say go
    assert driven_m > 5.0 and car.state.speed_mps > 3.0
    assert distance_driven_m(held, 0.7, 3.0, car)[0] > 0.5  # under way it follows a slow plan as before
    with pytest.raises(ConfigError, match="start_speed_mps"):
        ControllerConfig(start_speed_mps=-1.0)


def test_must_stop_brakes_except_while_creeping() -> None:
    state = ControllerState(ControllerConfig(step_dt_s=0.5, stuck_time_s=10.0))
    stopped = waypoints_to_control(straight(5.0), 5.0, state, must_stop=True)
    assert stopped.safety_stop and stopped.control.brake == 1.0 and stopped.control.throttle == 0.0
    assert not waypoints_to_control(straight(5.0), 5.0, state).safety_stop
    stuck = [waypoints_to_control(straight(5.0), 0.0, state, must_stop=True) for _ in range(21)]
    assert all(r.safety_stop for r in stuck[:20]) and stuck[-1].creeping  # the creep ends a standoff ...
    assert not stuck[-1].safety_stop and stuck[-1].control.throttle > 0.0
    state = ControllerState(ControllerConfig(step_dt_s=0.5, stuck_time_s=10.0))
    blocked = [waypoints_to_control(straight(5.0), 0.0, state, way_ahead_occupied=True, must_stop=True)
               for _ in range(21)]
    assert not any(r.creeping for r in blocked) and blocked[-1].control.brake == 1.0  # ... unless held back


def test_a_clear_way_ends_a_standstill_after_seconds_and_yields_to_a_new_stop() -> None:
    state = ControllerState(ControllerConfig(step_dt_s=0.5, clear_stuck_time_s=2.0))
    waiting = [waypoints_to_control(np.zeros((4, 2)), 0.0, state, way_clear=True) for _ in range(5)]
    assert not any(r.creeping for r in waiting[:4]) and waiting[4].creeping  # 2 s standing, then off it goes
    assert waiting[4].control.throttle > 0.0
    stopped = waypoints_to_control(np.zeros((4, 2)), 1.0, state, must_stop=True)
    assert stopped.creep_blocked and stopped.control.brake == 1.0  # an obstacle appears: brake at once
    state = ControllerState(ControllerConfig(step_dt_s=0.5, clear_stuck_time_s=2.0))
    assert not any(waypoints_to_control(np.zeros((4, 2)), 0.0, state).creeping for _ in range(20))  # not clear: wait


def corner_track(radius_m: float) -> np.ndarray:
    """(N, 2) points 5 cm apart: 15 m straight on along +x, a right quarter turn of ``radius_m``, 20 m on."""
    into = np.stack([np.arange(-15.0, 0.0, 0.05), np.zeros(300)], axis=1)
    angles = np.arange(0.0, math.pi / 2, 0.05 / radius_m)
    turn = np.stack([radius_m * np.sin(angles), radius_m * (np.cos(angles) - 1)], axis=1)
    out = np.stack([np.full(400, radius_m), -radius_m - np.arange(0.0, 20.0, 0.05)], axis=1)
    return np.concatenate([into, turn, out])


def drive_corner(radius_m: float, speed_mps: float, along_path: bool) -> float:
    """Largest distance (m) of the car's centre from :func:`corner_track` while it follows the track's perfect
    waypoints at ``speed_mps`` (``along_path``: steering along its perfect path points 1 m apart)."""
    track = corner_track(radius_m)
    car = BicycleModel(EgoState(-15.0, 0.0, 0.0, speed_mps))
    state, worst_m = ControllerState(), 0.0
    while car.state.y_m > -radius_m - 10.0:
        ego = car.state
        distances_m = np.linalg.norm(track - (ego.x_m, ego.y_m), axis=1)
        worst_m = max(worst_m, float(distances_m.min()))
        nearest = int(np.argmin(distances_m))
        ahead = lambda arc_m: track[np.minimum(nearest + np.round(arc_m / 0.05).astype(int), len(track) - 1)]  # noqa: E731
        waypoints = to_ego_frame(ahead(speed_mps * 0.5 * np.arange(1, 5)), ego.x_m, ego.y_m, ego.heading_rad)
        path = to_ego_frame(ahead(np.arange(1.0, 11.0)), ego.x_m, ego.y_m, ego.heading_rad) if along_path else None
        car.step(waypoints_to_control(waypoints, ego.speed_mps, state, path_ego=path).control, state.config.step_dt_s)
    return worst_m


def test_steering_along_the_path_holds_a_tight_turn_as_the_waypoints_do() -> None:
    for speed_mps in (4.0, 7.0):  # town02's corners, at the speeds the agent turns
        assert drive_corner(10.0, speed_mps, along_path=True) < 0.5
        assert drive_corner(10.0, speed_mps, along_path=False) < 0.5


def test_pure_pursuit_steers_toward_the_path_point_at_the_lookahead() -> None:
    config = ControllerConfig()
    straight_path = np.stack([np.arange(1.0, 11.0), np.zeros(10)], axis=1)
    assert pure_pursuit_steer(straight_path, 4.0, config) == pytest.approx(0.0)
    left = straight_path + [0.0, 1.0]  # a parallel lane 1 m to the left
    assert 0.0 < pure_pursuit_steer(left, 4.0, config) < pure_pursuit_steer(left, 2.0, config)
    assert pure_pursuit_steer(left * [1.0, -1.0], 4.0, config) == pytest.approx(-pure_pursuit_steer(left, 4.0, config))
    nan_path = straight_path.copy()
    nan_path[3] = np.nan
    result = waypoints_to_control(straight(5.0), 5.0, ControllerState(), path_ego=nan_path)
    assert result.non_finite_waypoints and result.control.brake == 1.0
