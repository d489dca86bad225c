"""Drive-v0 on real SUMO: the episode loop's records, the agent's features, seeds, processes, bad options."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import metdrive_sumo.envs
from metdrive_sumo.agents.metdrive import MetDriveAgent
from metdrive_sumo.agents.registry import default_checkpoint
from metdrive_sumo.envs import ENV_ID, EnvError, make_vec
from metdrive_sumo.envs.policy import CheckpointPolicy
from metdrive_sumo.evaluation.runner import RouteJob, prepare, run_route
from metdrive_sumo.types import Control

SHORT = {"net": "town02", "traffic": "light", "route_length_m": 120.0, "sensors": None}
STRAIGHT_ON = np.array([0.0, 0.6, 0.0], np.float32)  # steer, throttle, brake


class ConstantAgent:
    """The episode loop's driver that always applies one control."""

    name = "constant"

    def __init__(self, control: Control) -> None:
        self.control = control

    def reset(self, net: object, route: object) -> None:
        pass

    def act(self, snapshot: object) -> Control:
        return self.control


def drive(env: gymnasium.Env, seed: int, action: np.ndarray, max_steps: int = 10_000) -> tuple[list, list, list]:
    """Observations, rewards and infos of one episode under a constant action."""
    observation, info = env.reset(seed=seed)
    observations, rewards, infos = [observation], [], [info]
    for _ in range(max_steps):
        observation, reward, terminated, truncated, info = env.step(action)
        observations.append(observation)
        rewards.append(reward)
        infos.append(info)
        if terminated or truncated:
            break
    return observations, rewards, infos


def test_an_episode_is_the_episode_loops_route_with_its_record_and_rewards_summing_to_its_driving_score():
    env = gymnasium.make(ENV_ID, **SHORT)
    _, rewards, infos = drive(env, 3, STRAIGHT_ON)
    env.close()
    job = RouteJob("town02", seed=3, route_id="3", route_length_m=120.0, traffic="light")
    expected = run_route(job, ConstantAgent(Control(0.0, 0.6, 0.0)))
    record = infos[-1]["record"]
    assert all("record" not in info for info in infos[:-1])
    assert (record.status, record.scores, record.infractions) == (expected.status, expected.scores,
                                                                  expected.infractions)
    assert record.duration_game_s == pytest.approx(expected.duration_game_s)
    assert sum(rewards) == pytest.approx(record.scores.score_composed)
    step_texts = [infraction.text for info in infos for infraction in info["infractions"]]
    assert step_texts == [text for key, texts in record.infractions.items() if key != "outside_route_lanes"
                          for text in texts]
    assert infos[-1]["route_completion_pct"] == record.scores.score_route


def test_a_standing_ego_times_out_as_the_criteria_end_the_route():
    env = gymnasium.make(ENV_ID, **{**SHORT, "traffic": "empty"})
    _, rewards, infos = drive(env, 1, np.array([0.0, 0.0, 1.0], np.float32))
    env.close()
    record, timeout_s = infos[-1]["record"], env.unwrapped.criteria.timeout_s
    assert record.status == "Failed - Agent timed out"  # int(0.8 s/m * length + 5 s), long before blocked (180 s)
    assert abs(len(rewards) * 0.1 - timeout_s) <= 0.1 + 1e-9  # the clock starts at the first SUMO step
    assert [i.key for i in infos[-1]["infractions"]] == ["route_timeout"]
    assert sum(rewards) == pytest.approx(record.scores.score_composed)  # the start point's few metres


def test_check_env_passes_on_the_default_sensor_observations():
    env = gymnasium.make(ENV_ID, net="town02")
    check_env(env.unwrapped)
    env.close()


def test_the_state_observations_and_the_waypoints_action_pass_check_env():
    env = gymnasium.make(ENV_ID, **SHORT, action="waypoints", render_mode="rgb_array")
    check_env(env.unwrapped)
    env.reset(seed=1)
    frame = env.render()
    env.close()
    assert frame.dtype == np.uint8 and frame.ndim == 3


def test_the_same_seed_gives_the_same_observations_and_rewards_and_another_seed_another_route():
    env = gymnasium.make(ENV_ID, **{**SHORT, "traffic": "dense"})
    runs = [drive(env, seed, STRAIGHT_ON, max_steps=40) for seed in (5, 5, 6)]
    env.close()
    (obs_a, rewards_a, _), (obs_b, rewards_b, _), (obs_c, _, _) = runs
    assert rewards_a == rewards_b
    for a, b in zip(obs_a, obs_b):
        for key in a:
            np.testing.assert_array_equal(a[key], b[key])
    assert not np.array_equal(obs_a[0]["route_ahead"], obs_c[0]["route_ahead"])
    assert np.array_equal(env.unwrapped.route.points_xy_m,
                          prepare(RouteJob("town02", seed=6, route_length_m=120.0)).route.points_xy_m)


def test_two_envs_run_in_two_processes_each_as_the_single_env_of_its_seed():
    envs = make_vec(2, **SHORT)
    try:
        observations, _ = envs.reset(seed=10)
        vector_rewards = []
        for _ in range(15):
            observations, rewards, *_ = envs.step(np.stack([STRAIGHT_ON, STRAIGHT_ON]))
            vector_rewards.append(rewards)
    finally:
        envs.close()
    env = gymnasium.make(ENV_ID, **SHORT)
    for i in range(2):
        single_obs, single_rewards, _ = drive(env, 10 + i, STRAIGHT_ON, max_steps=15)
        np.testing.assert_array_equal(observations["route_ahead"][i], single_obs[-1]["route_ahead"])
        assert [float(r[i]) for r in vector_rewards] == pytest.approx(single_rewards)
    env.close()


def test_the_sensor_observations_are_the_agents_inputs_and_a_checkpoint_drives_through_the_env(one_torch_thread):
    policy = CheckpointPolicy(default_checkpoint("metdrive"))
    env = gymnasium.make(ENV_ID, net="town02", traffic="light", route_length_m=150.0, **policy.env_options())
    agent = MetDriveAgent(default_checkpoint("metdrive"), seed=2)
    observation, info = env.reset(seed=2)
    agent.reset(env.unwrapped.net, env.unwrapped.world.route)
    for _ in range(15):
        agent.act(env.unwrapped.world.snapshot)
        for key, value in agent.last_inputs.items():
            np.testing.assert_array_equal(observation[key], value[0].numpy().reshape(observation[key].shape))
        observation, _, terminated, truncated, info = env.step(policy(observation))
        assert not (terminated or truncated)
    env.close()
    assert observation["speed_mps"][0] > 0.5  # the checkpoint's waypoints drove it off


@pytest.mark.parametrize("options, message", [
    ({"action": "steer"}, "unknown action 'steer'"),
    ({"traffic": "heavy"}, "unknown traffic 'heavy'"),
    ({"sensors": "radar"}, "unknown sensors 'radar'"),
    ({"net": "town99"}, "unknown town 'town99'"),
    ({"route_length_m": -5.0}, "need route_length_m > 0"),
])
def test_a_bad_option_is_one_clear_error_before_any_simulation(options, message):
    with pytest.raises(ValueError, match=message) as error:
        gymnasium.make(ENV_ID, **{"net": "town02", **options})
    assert "\n" not in str(error.value)
    with pytest.raises(ValueError, match=message):
        make_vec(2, **{"net": "town02", **options})


def test_a_second_env_in_one_process_closes_the_first_ones_world():
    first, second = (gymnasium.make(ENV_ID, **SHORT) for _ in range(2))
    first.reset(seed=1)
    second.reset(seed=2)
    with pytest.raises(EnvError, match="one simulation per process"):
        first.step(STRAIGHT_ON)
    second.step(STRAIGHT_ON)
    second.close()
    assert metdrive_sumo.envs.DriveEnv._open is None
