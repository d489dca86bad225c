"""The learned agent's safety rules: the corridor it checks and the brake they give in the closed loop."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import torch

from metdrive_sumo.agents.metdrive import MetDriveAgent
from metdrive_sumo.agents.registry import AgentSpec, make_agent
from metdrive_sumo.agents.safety import (SafetyConfig, corridor_mask, lidar_evidence, lidar_obstacle_in_corridor,
                                        obstacle_in_corridor)
from metdrive_sumo.evaluation.runner import RouteJob, run_route
from metdrive_sumo.model import build_model, save_checkpoint
from metdrive_sumo.sensors import BevConfig, LidarConfig
from metdrive_sumo.sensors.bev import box_occupancy, occupancy_cell_centres
from metdrive_sumo.training.spec import INPUT_SPEC_KEY, InputSpec

LIDAR, BEV = LidarConfig(), BevConfig()
EGO_LENGTH_M = 4.6


def test_corridor_runs_ahead_of_the_bumper_along_the_path_and_grows_with_speed() -> None:
    straight = np.column_stack([np.arange(1, 5) * 4.0, np.zeros(4)])
    standing = corridor_mask(np.zeros((4, 2)), 0.0, EGO_LENGTH_M, LIDAR, BEV)
    centres = occupancy_cell_centres(BEV) + (LIDAR.mount_x_m, LIDAR.mount_y_m)
    fast = corridor_mask(straight, 8.0, EGO_LENGTH_M, LIDAR, BEV)
    reach = lambda mask: centres[mask][:, 0].max()  # noqa: E731
    assert reach(standing) == pytest.approx(EGO_LENGTH_M / 2 + SafetyConfig().margin_m, abs=1.0)
    assert reach(fast) == pytest.approx(EGO_LENGTH_M / 2 + 2.5 + 8.0**2 / 6.0, abs=1.0)
    assert np.abs(centres[fast][:, 1]).max() <= SafetyConfig().corridor_half_width_m  # the own lane only
    left_turn = np.array([[3.0, 0.2], [5.5, 1.5], [7.0, 4.0], [7.5, 7.0]])
    turning = corridor_mask(left_turn, 6.0, EGO_LENGTH_M, LIDAR, BEV)
    assert (centres[turning][:, 1] > 3.0).any() and (centres[turning][:, 1] < -1.2).sum() == 0  # bends left
    probability = np.zeros(standing.shape)
    probability[np.argmin(np.abs(centres[:, 0, 0] - 10.0)), np.argmin(np.abs(centres[0, :, 1] - 0.0))] = 0.9
    assert obstacle_in_corridor(probability, fast) and not obstacle_in_corridor(probability, standing)
    noisy_stop = np.array([[0.3, 0.0], [0.6, 0.0], [0.6, 0.01], [0.598, -0.01]])  # centimetre noise at the end
    assert reach(corridor_mask(noisy_stop, 1.0, EGO_LENGTH_M, LIDAR, BEV)) == pytest.approx(reach(standing), abs=1.0)


def test_a_rasterised_car_in_the_lane_ahead_is_an_obstacle_and_one_in_the_next_lane_is_not() -> None:
    straight = np.column_stack([np.arange(1, 5) * 4.0, np.zeros(4)])
    corridor = corridor_mask(straight, 6.0, EGO_LENGTH_M, LIDAR, BEV)  # reaches 2.3 + 2.5 + 6 m ahead
    def car(ahead_m: float, left_m: float) -> np.ndarray:  # its centre, in the ego frame; 4.5 x 1.8 m
        box = [[ahead_m - LIDAR.mount_x_m, left_m - LIDAR.mount_y_m, 0.0, 4.5, 1.8]]
        return box_occupancy(np.array(box), BEV).astype(np.float32)

    assert obstacle_in_corridor(car(10.0, 0.0), corridor)  # rear bumper 7.75 m ahead of the centre
    assert not obstacle_in_corridor(car(10.0, 3.5), corridor)  # the next lane, 3.5 m to the left
    assert not obstacle_in_corridor(car(16.0, 0.0), corridor)  # beyond the look-ahead


def test_only_lidar_returns_at_road_user_height_confirm_a_predicted_obstacle() -> None:
    straight = np.column_stack([np.arange(1, 5) * 4.0, np.zeros(4)])
    corridor = corridor_mask(straight, 6.0, EGO_LENGTH_M, LIDAR, BEV)
    predicted = np.zeros(corridor.shape, np.float32)
    predicted[corridor] = 0.9  # the head sees something everywhere in the corridor

    def returns(ahead_m: float, height_m: float) -> np.ndarray:  # a few points 8 m ahead, in the sensor frame
        return np.array([[ahead_m - LIDAR.mount_x_m, dy, height_m - LIDAR.mount_z_m, 0.5] for dy in (-0.3, 0.0, 0.3)],
                        np.float32)

    for height_m, confirmed in [(1.0, True), (0.1, False), (4.5, False)]:  # a car; the road; a light head above
        evidence = lidar_evidence(returns(8.0, height_m), LIDAR, BEV)
        assert obstacle_in_corridor(predicted, corridor, evidence) == confirmed, height_m
    assert not obstacle_in_corridor(np.zeros(corridor.shape), corridor, lidar_evidence(returns(8.0, 1.0), LIDAR, BEV))


def car_returns(ahead_m: float, left_m: float, height_m: float = 1.0) -> np.ndarray:
    """Sensor-frame returns on the faces a LiDAR behind the ego sees of a 4.5 x 1.8 m car centred at
    (ahead_m, left_m) in the ego frame: its rear face, and its side facing the ego's lane."""
    rear = [(ahead_m - 2.25, y) for y in left_m + np.linspace(-0.9, 0.9, 7)]
    side_m = left_m - 0.9 if left_m > 0 else left_m + 0.9
    side = [(x, side_m) for x in ahead_m + np.linspace(-2.25, 2.25, 10)] if abs(left_m) > 1.0 else []
    return np.array([[x - LIDAR.mount_x_m, y - LIDAR.mount_y_m, height_m - LIDAR.mount_z_m, 0.6]
                     for x, y in rear + side], np.float32)


def test_the_lidar_brake_sees_a_queue_the_path_runs_into_and_not_one_beside_the_lane() -> None:
    straight = np.column_stack([np.arange(1, 5) * 3.5, np.zeros(4)])  # 7 m/s straight on
    brake = lambda points, path=straight: lidar_obstacle_in_corridor(  # noqa: E731
        points, path, 7.0, EGO_LENGTH_M, LIDAR)
    oncoming_queue = car_returns(9.0, 3.3)  # standing in the other lane: its side 2.4 m left
    assert not brake(oncoming_queue)
    assert brake(oncoming_queue, straight + (0.0, 1.3))  # the ego 1.3 m left of its lane: it would graze it
    assert brake(car_returns(12.0, 0.0))  # a car standing in the lane ahead
    assert not brake(car_returns(30.0, 0.0))  # beyond braking distance + margin at 7 m/s
    assert not brake(car_returns(9.0, 0.0, height_m=0.1))  # returns from the road or a kerb
    assert not brake(car_returns(9.0, 0.0, height_m=4.5))  # a light head over the lane
    assert not brake(np.zeros((0, 4), np.float32))


def aux_checkpoint(path: Path, occupancy_bias: float, light_bias: float) -> Path:
    """An untrained METDrive whose auxiliary heads say "occupied" / "red light" (bias +) or never (bias -)."""
    torch.manual_seed(0)
    model = build_model("lite", occupancy_weight=1.0, light_weight=1.0)
    with torch.no_grad():
        model.perception.occupancy_head.refine[-1].weight.zero_()
        model.perception.occupancy_head.refine[-1].bias.fill_(occupancy_bias)
        model.perception.light_head.mlp[-1].weight.zero_()
        model.perception.light_head.mlp[-1].bias.fill_(light_bias)
    save_checkpoint(path, model, model.config, {INPUT_SPEC_KEY: InputSpec().to_dict()})
    return path


class EpisodeCut(Exception):
    """Ends the drive after a few steps."""


class Results:
    def __init__(self, agent: MetDriveAgent, steps: int) -> None:
        self.agent, self.steps, self.results = agent, steps, []

    def on_start(self, job, world) -> None:
        pass

    def on_step(self, snapshot, control, infractions) -> None:
        self.results.append(self.agent.last_result)
        if len(self.results) >= self.steps:
            raise EpisodeCut


@pytest.mark.parametrize("occupancy_bias, light_bias, stops", [(10.0, -10.0, False), (-10.0, 10.0, True)])
def test_a_predicted_light_brakes_the_agent_and_an_unconfirmed_obstacle_does_not(
        tmp_path: Path, occupancy_bias: float, light_bias: float, stops: bool) -> None:
    checkpoint = aux_checkpoint(tmp_path / "aux.pt", occupancy_bias, light_bias)
    job = RouteJob(net="town02", seed=1, route_length_m=200.0, traffic="empty")  # nothing ahead to confirm
    for safety in (True, False):
        agent = MetDriveAgent(checkpoint, safety=safety)
        log = Results(agent, 20)
        with pytest.raises(EpisodeCut):
            run_route(job, agent, [log])
        stopped = [r.safety_stop for r in log.results]
        assert all(stopped) if safety and stops else not any(stopped)


@pytest.mark.parametrize("light_threshold, stops", [(0.5, True), (0.8, False)])
def test_the_light_threshold_decides_which_predicted_lights_stop_the_agent(
        tmp_path: Path, light_threshold: float, stops: bool) -> None:
    """A light head that says 70 % stops an agent made with `--light-threshold 0.5`, not one with 0.8."""
    checkpoint = aux_checkpoint(tmp_path / "aux.pt", occupancy_bias=-10.0, light_bias=math.log(0.7 / 0.3))
    agent = make_agent(AgentSpec("metdrive", checkpoint, light_threshold=light_threshold))
    log = Results(agent, 10)
    with pytest.raises(EpisodeCut):
        run_route(RouteJob(net="town02", seed=1, route_length_m=200.0, traffic="empty"), agent, [log])
    assert float(agent.last_outputs["light"][0]) == pytest.approx(0.7, abs=1e-5)
    assert all(r.safety_stop == stops for r in log.results)


def standing_light_checkpoint(path: Path, light_prob: float) -> Path:
    """A METDrive with a light head and no occupancy head whose waypoints stay at the ego (a standstill
    prediction) and whose light head always says ``light_prob``."""
    torch.manual_seed(0)
    model = build_model("lite", light_weight=1.0)
    with torch.no_grad():
        model.decoder.output.weight.zero_()
        model.decoder.output.bias.zero_()
        model.perception.light_head.mlp[-1].weight.zero_()
        model.perception.light_head.mlp[-1].bias.fill_(math.log(light_prob / (1 - light_prob)))
    save_checkpoint(path, model, model.config, {INPUT_SPEC_KEY: InputSpec().to_dict()})
    return path


@pytest.mark.parametrize("light_prob, clear_light_threshold, creeps", [(0.1, 0.3, True), (0.5, 0.3, False),
                                                                       (0.1, 0.0, False)])
def test_standing_with_no_light_to_stop_for_and_an_empty_corridor_the_agent_creeps_off_after_2_s(
        tmp_path: Path, light_prob: float, clear_light_threshold: float, creeps: bool) -> None:
    """A light-head checkpoint whose network stays at a standstill (the halt at green) creeps off
    after 2 s while its head is below `--clear-light-threshold` and LiDAR sees nothing ahead, not before."""
    checkpoint = standing_light_checkpoint(tmp_path / "light.pt", light_prob)
    agent = make_agent(AgentSpec("metdrive", checkpoint, clear_light_threshold=clear_light_threshold))
    log = Results(agent, 80)  # 4 s of 0.05 s steps
    with pytest.raises(EpisodeCut):
        run_route(RouteJob(net="town02", seed=1, route_length_m=200.0, traffic="empty"), agent, [log])
    creeping = [i for i, r in enumerate(log.results) if r.creeping]
    assert bool(creeping) == creeps
    if creeps:
        assert creeping[0] * 0.05 >= 2.0
