"""``metdrive_sumo/Drive-v0``: one seeded route in one SUMO town, driven step by step, scored as the leaderboard.

The world, the route and the leaderboard criteria are the episode loop's own
(:func:`metdrive_sumo.evaluation.runner.prepare`, ``job_world``, ``route_criteria``); one env step is
one policy step (0.1 s: two SUMO steps of 0.05 s), and the criteria score every SUMO step.

- ``reset(seed=s)`` plans the route of ``metdrive-sumo run --seed s`` (same route, same traffic);
  a reset without a seed draws the next route seed from the env's seeded generator.
- ``terminated`` when the criteria end the route: completed, deviated, blocked or timed out.
  ``truncated`` only if SUMO fails (the record's status then says so).
- ``info``: ``infractions`` (the step's :class:`~metdrive_sumo.evaluation.criteria.Infraction`
  tuple), ``route_completion_pct``, ``driving_score`` (so far) and, on the last step, ``record``
  (the route's leaderboard :class:`~metdrive_sumo.evaluation.scoring.RouteRecord`).
- reward (default :func:`driving_score_gain`): the step's gain of the route's driving score
  DS = RC * IS, in percent points: progress along the route (times the infraction score so far)
  minus, for each new infraction, the leaderboard's penalty on the score so far. Over a route
  the rewards sum to the route's DS. Pass ``reward_fn`` (a :class:`StepOutcome` -> float) for another.
- actions: ``"controls"`` (steer in [-1, 1], throttle and brake in [0, 1]), or ``"waypoints"``
  ((num_waypoints, 2) ego-frame points ``waypoint_dt_s`` apart, followed by TransFuser's PID
  controller, :func:`metdrive_sumo.control.pid.waypoints_to_control`, without the agent's safety rules).
- observations: :mod:`metdrive_sumo.envs.observations` (``sensors="lite"`` / ``"paper"``: the learned
  agent's inputs; ``sensors=None``: a low-dimensional state).

libsumo runs one simulation per process: ``reset`` and ``close`` close the running world, and the
reset of a second env in the same process closes the first's (whose ``step`` then says so); run
several with :func:`metdrive_sumo.envs.make_vec`.
"""

from __future__ import annotations

import time
from collections import Counter, deque
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any, ClassVar

import gymnasium as gym
import libsumo
import numpy as np
from gymnasium import spaces

from metdrive_sumo.agents.metdrive import ego_record
from metdrive_sumo.control.pid import ControllerConfig, ControllerState, waypoints_to_control
from metdrive_sumo.data.features import next_target
from metdrive_sumo.errors import UserError
from metdrive_sumo.envs.observations import sensor_observation, sensor_space, state_observation, state_space
from metdrive_sumo.evaluation.criteria import Infraction, RouteCriteria, RouteEnd
from metdrive_sumo.evaluation.runner import RouteJob, job_world, prepare, route_criteria
from metdrive_sumo.evaluation.scoring import route_scores
from metdrive_sumo.sensors.rig import SENSOR_PRESETS, RigConfig, SensorRig
from metdrive_sumo.training.spec import InputSpec
from metdrive_sumo.types import Control, Snapshot
from metdrive_sumo.world.route import with_target_rule
from metdrive_sumo.world.sumo import SumoWorld
from metdrive_sumo.world.traffic import DENSITIES, population_for

ACTIONS = ("controls", "waypoints")


class EnvError(UserError):
    """A bad option of the environment, or a call it cannot answer (a step after the end)."""


@dataclass(frozen=True)
class StepOutcome:
    """What one env step did: what a reward function reads."""

    snapshot: Snapshot  # the world after the step
    infractions: tuple[Infraction, ...]  # the step's new infractions
    progress_m: float  # route gained this step
    route_completion_pct: float  # after the step
    driving_score: float  # RC * IS after the step, percent
    previous_driving_score: float  # before the step
    end: RouteEnd | None  # why the route ended, None while it runs


def driving_score_gain(outcome: StepOutcome) -> float:
    """The default reward: the step's change of the route's driving score, in percent points."""
    return outcome.driving_score - outcome.previous_driving_score


def _choice(name: str, value: object, known: tuple) -> None:
    if value not in known:
        raise EnvError(f"unknown {name} {value!r} (choose one of: {', '.join(map(str, known))})")


class DriveEnv(gym.Env):
    """One route at a time through a SUMO town; see the module docstring for the interface."""

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array"], "render_fps": 10}
    _open: ClassVar[DriveEnv | None] = None  # the env whose world runs in this process

    def __init__(self, net: str = "town02", traffic: str = "dense", route_length_m: float = 300.0,
                 sensors: str | None = "lite", action: str = "controls", render_mode: str | None = None,
                 reward_fn: Callable[[StepOutcome], float] = driving_score_gain,
                 input_spec: InputSpec | None = None, history_len: int = 8, num_waypoints: int = 4,
                 waypoint_dt_s: float = 0.5) -> None:
        _choice("traffic", traffic, DENSITIES)
        _choice("sensors", sensors, (*SENSOR_PRESETS, None))
        _choice("action", action, ACTIONS)
        _choice("render_mode", render_mode, (*self.metadata["render_modes"], None))
        if not route_length_m > 0 or not history_len >= 1 or not num_waypoints >= 2 or not waypoint_dt_s > 0:
            raise EnvError(f"need route_length_m > 0, history_len >= 1, num_waypoints >= 2 and "
                                 f"waypoint_dt_s > 0, got {route_length_m}, {history_len}, {num_waypoints}, "
                                 f"{waypoint_dt_s}")
        if not callable(reward_fn):
            raise EnvError(f"reward_fn must be callable, got {reward_fn!r}")
        self.input_spec = input_spec or InputSpec(sensor_preset=sensors or "lite")
        if sensors is not None and self.input_spec.sensor_preset != sensors:
            raise EnvError(f"sensors={sensors!r} but input_spec has sensor_preset "
                                 f"{self.input_spec.sensor_preset!r}")
        self.job = RouteJob(net=net, route_length_m=float(route_length_m), traffic=traffic,
                            policy_hz=1.0 / self.input_spec.policy_dt_s)
        self.net = prepare(self.job).net  # bad net or route length: NetError / RouteError now, before any reset
        population_for(self.net, traffic)
        self.sensors, self.action, self.render_mode, self.reward_fn = sensors, action, render_mode, reward_fn
        self.history_len = history_len
        self.controller_config = ControllerConfig(step_dt_s=self.input_spec.policy_dt_s, waypoint_dt_s=waypoint_dt_s,
                                                  steer_gain=self.input_spec.steer_gain)
        self.rig = SensorRig.shared(RigConfig.preset(sensors), self.net) if sensors else None
        self.observation_space = sensor_space(self.rig.config, history_len) if sensors else state_space()
        if action == "controls":
            self.action_space = spaces.Box(np.array([-1, 0, 0], np.float32), np.array([1, 1, 1], np.float32))
        else:
            self.action_space = spaces.Box(-100.0, 100.0, (num_waypoints, 2), np.float32)
        self.world: SumoWorld | None = None
        self.criteria: RouteCriteria | None = None
        self._displaced = False  # another env's reset closed this one's world

    # ---------------------------------------------------------------- episode
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None
              ) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        super().reset(seed=seed)
        self.close()
        other = DriveEnv._open
        if other is not None:  # libsumo runs one simulation per process: the other env's world ends
            other.close()
            other._displaced = True
        route_seed = seed if seed is not None else int(self.np_random.integers(2**31 - 1))
        self.route_job = replace(self.job, seed=route_seed, route_id=str(route_seed))
        context = prepare(self.route_job, self.net)
        self.route = with_target_rule(context.route, self.input_spec.target_rule)  # targets as the agent's
        self.world = job_world(self.route_job, context)
        self.world.__enter__()
        DriveEnv._open, self._displaced = self, False
        self.criteria = route_criteria(self.route_job, context, self.world)
        self._history: deque = deque(maxlen=self.input_spec.history_rows_for(self.history_len))
        self._controller = ControllerState(self.controller_config)
        self._rng = np.random.default_rng(route_seed)  # LiDAR noise, as the agent seeds it
        self._driving_score, self._failure, self._started_s = 0.0, "", time.perf_counter()
        return self._observe(self.world.snapshot), self._info(())

    def step(self, action: np.ndarray) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        if self._displaced:
            raise EnvError("another environment in this process was reset and closed this one's world "
                                 "(libsumo runs one simulation per process): use metdrive_sumo.envs.make_vec")
        if self.world is None or self.criteria.finished or self._failure:
            raise EnvError("the episode has ended (or never began): call reset()")
        control = self._control(np.asarray(action, np.float64))
        completion_pct = self.criteria.route_completion_pct
        infractions: list[Infraction] = []
        try:
            for _ in range(self.route_job.steps_per_action):
                snapshot = self.world.step(control)
                infractions += self.criteria.update(snapshot)
                if self.criteria.finished:
                    break
        except libsumo.TraCIException as error:
            self._failure = f"Simulation crashed ({error})"
        snapshot = self.world.snapshot
        previous, self._driving_score = self._driving_score, self._current_driving_score()
        outcome = StepOutcome(snapshot, tuple(infractions),
                              (self.criteria.route_completion_pct - completion_pct) / 100 * self.criteria.route_length_m,
                              self.criteria.route_completion_pct, self._driving_score, previous, self.criteria.end)
        terminated, truncated = self.criteria.finished, bool(self._failure)
        info = self._info(outcome.infractions)
        if terminated or truncated:
            info["record"] = self.criteria.record(self.route_job.route_id, 0, time.perf_counter() - self._started_s,
                                                  self._failure)
        return self._observe(snapshot), float(self.reward_fn(outcome)), terminated, truncated, info

    def render(self) -> np.ndarray | None:
        """The ego camera's (H, W, 3) uint8 view of the current snapshot (``render_mode="rgb_array"``)."""
        if self.render_mode is None or self.world is None:
            return None
        rig = self.rig or SensorRig.shared(RigConfig.preset("lite"), self.net)
        return np.array(rig.image(self.world.snapshot))

    def close(self) -> None:
        """Close the running world, if any (libsumo then can start another in this process)."""
        if self.world is not None:
            self.world.__exit__(None, None, None)
            self.world = None
        if DriveEnv._open is self:
            DriveEnv._open = None

    # ---------------------------------------------------------------- parts
    def _control(self, action: np.ndarray) -> Control:
        if self.action == "controls":
            steer, throttle, brake = np.clip(action.reshape(3), self.action_space.low, self.action_space.high)
            return Control(float(steer), float(throttle), float(brake))
        waypoints = action.reshape(self.action_space.shape)
        return waypoints_to_control(waypoints, self.world.snapshot.ego.speed_mps, self._controller).control

    def _observe(self, snapshot: Snapshot) -> dict[str, np.ndarray]:
        target_xy_m, command = next_target(self.route, snapshot.route_index)
        if self.rig is None:
            return state_observation(snapshot, self.route, target_xy_m, self.criteria.route_completion_pct)
        self._history.append(ego_record(snapshot, target_xy_m, command))
        frame = self.rig.observe(snapshot, self._rng, target_world_xy_m=target_xy_m)
        return sensor_observation(frame, list(self._history), self.history_len, self.input_spec,
                                  snapshot.ego.speed_mps)

    def _current_driving_score(self) -> float:
        counts = Counter(infraction.key for infraction in self.criteria.infractions)
        return route_scores(self.criteria.route_completion_pct, counts,
                            self.criteria.outside_route_lanes_pct).score_composed

    def _info(self, infractions: tuple[Infraction, ...]) -> dict[str, Any]:
        return {"infractions": infractions, "route_completion_pct": self.criteria.route_completion_pct,
                "driving_score": self._driving_score, "time_s": self.world.snapshot.time_s}
