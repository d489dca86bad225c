"""The ego's own vehicle dynamics: a kinematic bicycle with actuator limits."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from metdrive_sumo.types import Control, EgoState


@dataclass(frozen=True)
class EgoParams:
    """A mid-size passenger car."""

    length_m: float = 4.6
    width_m: float = 1.9
    height_m: float = 1.5
    wheelbase_m: float = 2.8
    rear_axle_to_centre_m: float = 1.4
    max_steer_rad: float = math.radians(35.0)
    max_steer_rate_radps: float = math.radians(120.0)
    max_accel_mps2: float = 3.5
    max_brake_mps2: float = 8.0
    coast_decel_mps2: float = 0.3
    max_speed_mps: float = 30.0
    throttle_lag_s: float = 0.15


class BicycleModel:
    """Integrates steer/throttle/brake into pose and speed.

    The pose is the box centre; the bicycle's reference point is the rear axle. Steering follows the
    command at a bounded rate; throttle and brake act through a first-order lag.
    """

    def __init__(self, state: EgoState, params: EgoParams = EgoParams()) -> None:
        self.params = params
        self.state = replace(
            state, length_m=params.length_m, width_m=params.width_m, height_m=params.height_m
        )
        self._accel_mps2 = 0.0

    def step(self, control: Control, dt_s: float) -> EgoState:
        p, s = self.params, self.state
        steer = min(max(control.steer, -1.0), 1.0)
        throttle = min(max(control.throttle, 0.0), 1.0)
        brake = min(max(control.brake, 0.0), 1.0)

        max_delta = p.max_steer_rate_radps * dt_s
        target_steer_rad = steer * p.max_steer_rad
        steer_rad = s.steer_angle_rad + min(max(target_steer_rad - s.steer_angle_rad, -max_delta), max_delta)

        drive_mps2 = throttle * p.max_accel_mps2 * max(0.0, 1.0 - s.speed_mps / p.max_speed_mps)
        target_accel_mps2 = drive_mps2 - brake * p.max_brake_mps2 - p.coast_decel_mps2
        blend = min(1.0, dt_s / p.throttle_lag_s)
        self._accel_mps2 += blend * (target_accel_mps2 - self._accel_mps2)
        speed_mps = min(max(s.speed_mps + self._accel_mps2 * dt_s, 0.0), p.max_speed_mps)
        if speed_mps == 0.0:
            self._accel_mps2 = max(self._accel_mps2, 0.0)

        # Integrate the rear axle with the mean speed over the step, then return to the centre.
        mean_speed_mps = 0.5 * (s.speed_mps + speed_mps)
        c, sn = math.cos(s.heading_rad), math.sin(s.heading_rad)
        rear_x = s.x_m - c * p.rear_axle_to_centre_m
        rear_y = s.y_m - sn * p.rear_axle_to_centre_m
        yaw_rate_radps = mean_speed_mps * math.tan(steer_rad) / p.wheelbase_m
        heading_rad = s.heading_rad + yaw_rate_radps * dt_s
        mid_heading = s.heading_rad + 0.5 * yaw_rate_radps * dt_s
        rear_x += mean_speed_mps * math.cos(mid_heading) * dt_s
        rear_y += mean_speed_mps * math.sin(mid_heading) * dt_s
        heading_rad = math.atan2(math.sin(heading_rad), math.cos(heading_rad))
        self.state = replace(
            s,
            x_m=rear_x + math.cos(heading_rad) * p.rear_axle_to_centre_m,
            y_m=rear_y + math.sin(heading_rad) * p.rear_axle_to_centre_m,
            heading_rad=heading_rad,
            speed_mps=speed_mps,
            steer_angle_rad=steer_rad,
            steer=steer,
            throttle=throttle,
            brake=brake,
        )
        return self.state

    @property
    def accel_mps2(self) -> float:
        return self._accel_mps2
