"""Low-level control: TransFuser's PID waypoint follower."""

from __future__ import annotations

from .pid import ControllerConfig, ControllerState, ControlResult, PIDController, waypoints_to_control

__all__ = ["ControlResult", "ControllerConfig", "ControllerState", "PIDController", "waypoints_to_control"]
