"""The learned driver: a METDrive (or TransFuser baseline) checkpoint behind TransFuser's PID controller.

Every policy step, from the snapshot alone:

1. the route's next target point (:func:`next_target` at the snapshot's ``route_index``, as the
   leaderboard hands it out) feeds the BEV's target disc and the ``target_point`` input;
2. the rig of the checkpoint's sensor preset renders camera, LiDAR and BEV; the camera image goes
   through JPEG at the recordings' quality, as every training image did;
3. the ego's :class:`EgoRecord` joins a rolling history, from which :mod:`metdrive_sumo.data.features`
   builds the temporal input exactly as for training (stride and control smoothing from the
   checkpoint's :class:`InputSpec`);
4. the network (a frozen TorchScript trace of it, :mod:`metdrive_sumo.model.inference`, built on
   the first step; with ``backend="onnxruntime"`` its ONNX export under ONNX Runtime) predicts ego-frame waypoints, and :func:`waypoints_to_control` follows them (steering
   along the predicted path instead when the checkpoint has a path head), with
   TransFuser++'s LiDAR safety box guarding the creep rule. An ensemble (more checkpoints trained
   on the same inputs, as TransFuser's leaderboard entries drove) averages its members' outputs;
5. a checkpoint with auxiliary heads also predicts occupancy and a light hazard, and unless the
   agent was made with ``safety=False`` the rules of :mod:`.safety` brake for them; without an
   occupancy head, the LiDAR brake (``lidar_brake``, on by default) brakes for LiDAR returns at
   road-user height in the corridor along the waypoints.

A non-finite prediction brakes fully (the controller's rule); the agent counts it in
``non_finite_events`` and logs the first of each episode. It never raises for it.
"""

from __future__ import annotations

import logging
import time
from collections import deque
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import sumolib
import torch

from metdrive_sumo.agents.safety import (SafetyConfig, corridor_mask, lidar_evidence, lidar_obstacle_in_corridor,
                                         obstacle_in_corridor)
from metdrive_sumo.control.pid import ControllerConfig, ControllerState, ControlResult, waypoints_to_control
from metdrive_sumo.data.features import (EgoRecord, ego_records_to_array, history_features, next_target,
                                         render_camera_input, smooth_controls, target_point_ego)
from metdrive_sumo.errors import UserError
from metdrive_sumo.model.checkpoint import CheckpointError, load_checkpoint
from metdrive_sumo.model.inference import FrozenDriver, OnnxDriver
from metdrive_sumo.model.metdrive import METDrive
from metdrive_sumo.sensors.lidar import LidarConfig
from metdrive_sumo.sensors.rig import SensorFrame, SensorRig
from metdrive_sumo.training.spec import InputSpec
from metdrive_sumo.types import Control, EgoState, Route, Snapshot
from metdrive_sumo.world.route import with_target_rule

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class SafetyBox:
    """TransFuser++'s creep check: LiDAR returns in this box just ahead of the front bumper block a creep."""

    ahead_m: float = 2.5  # beyond the front bumper
    half_width_fraction: float = 0.8  # of the ego's half width
    min_height_m: float = 0.5  # above the ground
    max_height_m: float = 1.5


def way_ahead_occupied(points_xyzi: np.ndarray, lidar: LidarConfig, ego: EgoState,
                       box: SafetyBox = SafetyBox()) -> bool:
    """True if any sensor-frame LiDAR point (N, >=3) lies in ``box`` in front of ``ego``."""
    forward_m = points_xyzi[:, 0] + lidar.mount_x_m - ego.length_m / 2
    left_m = points_xyzi[:, 1] + lidar.mount_y_m
    height_m = points_xyzi[:, 2] + lidar.mount_z_m
    inside = ((forward_m > 0.0) & (forward_m < box.ahead_m)
              & (np.abs(left_m) < box.half_width_fraction * ego.width_m / 2)
              & (height_m > box.min_height_m) & (height_m < box.max_height_m))
    return bool(inside.any())


def ego_record(snapshot: Snapshot, target_xy_m: np.ndarray, command: int) -> EgoRecord:
    """The ego of a snapshot as a history row: its pose, speed, last applied inputs and current target."""
    ego = snapshot.ego
    return EgoRecord(snapshot.time_s, ego.x_m, ego.y_m, ego.heading_rad, ego.speed_mps, ego.steer, ego.throttle,
                     ego.brake, float(target_xy_m[0]), float(target_xy_m[1]), int(command))


class PhaseClock:
    """Wall and this thread's CPU seconds summed per named phase: ``lap(name)`` charges the time since the
    previous lap to ``name`` (CPU time tells work from waiting for a core on a loaded machine)."""

    def __init__(self) -> None:
        self.wall_s: dict[str, float] = {}
        self.cpu_s: dict[str, float] = {}
        self.start()

    def start(self) -> None:
        self._last_s, self._last_cpu_s = time.perf_counter(), time.thread_time()

    def lap(self, name: str) -> None:
        now_s, now_cpu_s = time.perf_counter(), time.thread_time()
        self.wall_s[name] = self.wall_s.get(name, 0.0) + now_s - self._last_s
        self.cpu_s[name] = self.cpu_s.get(name, 0.0) + now_cpu_s - self._last_cpu_s
        self._last_s, self._last_cpu_s = now_s, now_cpu_s


def mean_outputs(outputs: list[dict[str, torch.Tensor]]) -> dict[str, torch.Tensor]:
    """Ensemble members' outputs averaged key by key, each over the members that predict it; one member's as is."""
    if len(outputs) == 1:
        return outputs[0]
    keys = dict.fromkeys(key for output in outputs for key in output)
    return {key: torch.stack([output[key] for output in outputs if key in output]).mean(0) for key in keys}


def model_inputs(frame: SensorFrame, records: list[EgoRecord], history_len: int, spec: InputSpec,
                 speed_mps: float) -> dict[str, torch.Tensor]:
    """A batch of one in the training sample layout, for the last of ``records`` (oldest first)."""
    states = smooth_controls(ego_records_to_array(records), spec.control_smoothing_rows)
    current = len(states) - 1
    sample = {
        "image": render_camera_input(frame.rgb, spec.jpeg_quality),
        "bev": frame.bev,
        "history": history_features(states, current, history_len, spec.history_stride),
        "target_point": target_point_ego(states, current),
        "speed_mps": np.float32(speed_mps),
    }
    return {key: torch.as_tensor(np.asarray(value, dtype=np.float32))[None] for key, value in sample.items()}


class MetDriveAgent:
    """Drives with a trained checkpoint (any variant); ``reset`` once per episode.

    The agent leaves torch's process-wide thread count alone: a driving process sets it once where it
    starts (:func:`~metdrive_sumo.model.inference.use_driving_threads`). After each ``act``:
    ``last_waypoints`` is the (K, 2) float32 prediction in the ego frame of that step's snapshot
    (x forward, y left, metres, ``waypoint_dt_s`` apart; NaN if the network produced NaN),
    ``last_inputs`` the batch of one the network read, ``last_outputs`` what the network returned
    (:class:`FrozenDriver`; with ``ensemble`` checkpoints, the members' mean) and ``last_result`` the
    controller's :class:`ControlResult` (desired speed, creeping, safety stop, ...). ``clock.wall_s``
    (and ``clock.cpu_s``) sums the episode's wall (and CPU) time per part of ``act``: rig, inputs, forward,
    safety (rules and LiDAR box), control.
    """

    def __init__(self, checkpoint: str | Path, name: str = "metdrive", seed: int = 0,
                 safety: bool = True, safety_config: SafetyConfig = SafetyConfig(),
                 aim_index: float = ControllerConfig.aim_index, lidar_brake: bool = True,
                 ensemble: tuple[str | Path, ...] = (), backend: str = "torch",
                 start_speed_mps: float = ControllerConfig.start_speed_mps) -> None:
        self.name = name
        self.checkpoint = Path(checkpoint)
        self.model, self.config, extra = load_checkpoint(self.checkpoint)
        self.spec = InputSpec.from_checkpoint_extra(extra, str(self.checkpoint))
        self.members = [self.model, *(self._ensemble_member(Path(path)) for path in ensemble)]
        try:
            self.rig_config = self.spec.rig_config(self.config)
        except ValueError as error:
            raise CheckpointError(f"checkpoint {self.checkpoint}: {error}") from error
        self.controller_config = ControllerConfig(step_dt_s=self.spec.policy_dt_s,
                                                  waypoint_dt_s=self.config.waypoint_dt_s, aim_index=aim_index,
                                                  steer_gain=self.spec.steer_gain, start_speed_mps=start_speed_mps)
        self.seed = seed
        self.safety, self.safety_config, self.lidar_brake = safety, safety_config, lidar_brake
        if backend not in ("torch", "onnxruntime"):
            raise UserError(f"unknown backend {backend!r}: choose torch or onnxruntime")
        self.backend = backend
        # one driver per member: a TorchScript trace of the first step's inputs, or exported (or read) here
        self._drivers: list[FrozenDriver | OnnxDriver] = [] if backend == "torch" else [
            OnnxDriver(member, path) for member, path in zip(self.members, (self.checkpoint, *map(Path, ensemble)))]
        self._net: sumolib.net.Net | None = None
        self.non_finite_events = 0
        self.last_waypoints: np.ndarray | None = None
        self.last_inputs: dict[str, torch.Tensor] | None = None
        self.last_outputs: dict[str, torch.Tensor] | None = None
        self.last_result: ControlResult | None = None
        self.clock = PhaseClock()

    def _ensemble_member(self, path: Path) -> METDrive:
        """The network of another checkpoint of the same inputs and waypoints; CheckpointError if not."""
        model, config, extra = load_checkpoint(path)
        alike = ("history_len", "num_waypoints", "waypoint_dt_s", "num_path_points", "path_spacing_m", "image_hw",
                 "bev_channels", "bev_hw")
        if (InputSpec.from_checkpoint_extra(extra, str(path)) != self.spec
                or any(getattr(config, key) != getattr(self.config, key) for key in alike)):
            raise CheckpointError(f"ensemble member {path} was trained on other inputs or waypoints than "
                                  f"{self.checkpoint}")
        return model

    def reset(self, net: sumolib.net.Net, route: Route) -> None:
        if net is not self._net:
            self._rig = SensorRig.shared(self.rig_config, net)
            self._net = net
        self._route = with_target_rule(route, self.spec.target_rule)  # as the checkpoint was trained
        self._history: deque[EgoRecord] = deque(maxlen=self.spec.history_rows_for(self.config.history_len))
        self._controller = ControllerState(self.controller_config)
        self._rng = np.random.default_rng(self.seed)
        self.non_finite_events = 0
        self.last_waypoints = self.last_inputs = self.last_outputs = self.last_result = None
        self.clock = PhaseClock()

    def act(self, snapshot: Snapshot) -> Control:
        self.clock.start()
        target_xy_m, command = next_target(self._route, snapshot.route_index)
        self._history.append(ego_record(snapshot, target_xy_m, command))
        frame = self._rig.observe(snapshot, self._rng, target_world_xy_m=target_xy_m)
        self.clock.lap("rig")
        inputs = model_inputs(frame, list(self._history), self.config.history_len, self.spec, snapshot.ego.speed_mps)
        self.clock.lap("inputs")
        if not self._drivers:
            self._drivers = [FrozenDriver(member, inputs) for member in self.members]
            self.clock.start()  # tracing is not driving
        outputs = mean_outputs([driver(inputs) for driver in self._drivers])
        self.clock.lap("forward")
        waypoints = outputs["waypoints"][0].numpy()
        path = outputs["path"][0].numpy() if "path" in outputs else None
        occupied = way_ahead_occupied(frame.lidar_xyzi, self.rig_config.lidar, snapshot.ego)
        light_stop, obstacle, clear = self._safety_rules(outputs, waypoints, snapshot.ego, frame.lidar_xyzi)
        self.clock.lap("safety")
        result = waypoints_to_control(waypoints, snapshot.ego.speed_mps, self._controller,
                                      way_ahead_occupied=occupied or light_stop, must_stop=light_stop or obstacle,
                                      way_clear=clear and not occupied, path_ego=path)
        if result.non_finite_waypoints:
            self.non_finite_events += 1
            if self.non_finite_events == 1:
                log.warning("%s: non-finite waypoints at t=%.1f s: full brake (counted in non_finite_events)",
                            self.name, snapshot.time_s)
        self.last_waypoints, self.last_inputs, self.last_outputs, self.last_result = waypoints, inputs, outputs, result
        self.clock.lap("control")
        return result.control

    def _safety_rules(self, outputs: dict[str, torch.Tensor], waypoints: np.ndarray, ego: EgoState,
                      lidar_xyzi: np.ndarray) -> tuple[bool, bool, bool]:
        """(a light to stop for, an obstacle in the corridor, the way clear to start off) as the auxiliary
        heads predict them (agents.safety); the way is clear only to a standing model with a light head
        and something that watches the corridor (the occupancy head or the LiDAR brake). Standing, the
        corridor runs straight on: the standing waypoints do not show the turn, and a creep that meets
        an obstacle brakes for it."""
        if not self.safety or not np.isfinite(waypoints).all():
            return False, False, False
        c = self.safety_config
        light_prob = float(outputs["light"][0]) if "light" in outputs else None
        light_stop = light_prob is not None and light_prob > c.light_threshold
        obstacle = self._obstacle(outputs, waypoints, ego, lidar_xyzi, c)
        may_clear = (light_prob is not None and light_prob < c.clear_light_threshold and not obstacle
                     and ego.speed_mps < self._controller.config.stopped_speed_mps
                     and ("occupancy" in outputs or self.lidar_brake))
        clear = may_clear and not self._obstacle(outputs, waypoints, ego, lidar_xyzi,
                                                 replace(c, margin_m=c.clear_ahead_m))
        return light_stop, obstacle, clear

    def _obstacle(self, outputs: dict[str, torch.Tensor], waypoints: np.ndarray, ego: EgoState,
                  lidar_xyzi: np.ndarray, c: SafetyConfig) -> bool:
        """A road user in the corridor of ``c``: occupancy the LiDAR confirms, or without that head
        LiDAR returns (the LiDAR brake, when on)."""
        lidar, bev = self.rig_config.lidar, self.rig_config.bev
        if "occupancy" in outputs:
            corridor = corridor_mask(waypoints, ego.speed_mps, ego.length_m, lidar, bev, c)
            return obstacle_in_corridor(outputs["occupancy"][0, 0].numpy(), corridor,
                                        lidar_evidence(lidar_xyzi, lidar, bev, c), c)
        return self.lidar_brake and lidar_obstacle_in_corridor(lidar_xyzi, waypoints, ego.speed_mps, ego.length_m,
                                                               lidar, c)
