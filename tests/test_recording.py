"""MCAP episode recording, the dataset read from it, perturbed collection and the CLI, on real SUMO episodes."""

from __future__ import annotations

import dataclasses
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import cv2
import numpy as np
import pytest
from mcap.reader import make_reader

from metdrive_sumo.agents.expert import ExpertAgent
from metdrive_sumo.data.collect import PerturbationConfig, PerturbedAgent, TakeoverAgent, TakeoverConfig
from metdrive_sumo.data.dataset import DatasetError, EpisodeDataset, build_cache, rebuilt_route
from metdrive_sumo.data.episode import RecordingError, decode_jpeg_rgb, read_episode
from metdrive_sumo.data.features import COLUMNS, next_target, smooth_controls
from metdrive_sumo.data.recorder import Recorder
from metdrive_sumo.evaluation.runner import RouteJob, run_route
from metdrive_sumo.sensors import RigConfig, SensorRig, TownGeometry
from metdrive_sumo.types import Actors, Control, EgoState, Snapshot
from metdrive_sumo.world.route import TARGET_RULES, with_target_rule

AS_RECORDED = "junctions"  # the target rule of a route as world.route plans it, which the closed loop drives

JOB = RouteJob(net="town02", seed=4, route_length_m=150.0, traffic="light")  # a 207 m route, about 28 s


class LoggingAgent:
    """The expert, keeping every control it chose."""

    name = "expert"

    def __init__(self) -> None:
        self.expert, self.controls = ExpertAgent(), []

    def reset(self, net, route) -> None:
        self.expert.reset(net, route)

    def act(self, snapshot: Snapshot) -> Control:
        self.controls.append(self.expert.act(snapshot))
        return self.controls[-1]


class Capture:
    """What the recording should hold: every second snapshot (10 Hz) rendered by an independent rig."""

    def __init__(self) -> None:
        self.rows, self.rgb, self.lidar, self.bev, self.steps = [], [], [], [], 0

    def on_start(self, job: RouteJob, world) -> None:
        self.route = world.route
        self.rig = SensorRig(RigConfig.preset("lite"), TownGeometry.from_sumolib(world.net))
        self._keep(world.snapshot)

    def on_step(self, snapshot: Snapshot, control: Control, infractions: list) -> None:
        self.steps += 1
        if self.steps % 2 == 0:
            self._keep(snapshot)

    def on_end(self, record) -> None:
        self.record = record

    def _keep(self, snapshot: Snapshot) -> None:
        e = snapshot.ego
        target, command = next_target(self.route, snapshot.route_index)
        self.rows.append([snapshot.time_s, e.x_m, e.y_m, e.heading_rad, e.speed_mps, e.steer, e.throttle, e.brake,
                          *target, command])
        frame = self.rig.observe(snapshot, None, target)
        self.rgb.append(frame.rgb)
        self.lidar.append(frame.lidar_xyzi)
        self.bev.append(frame.bev)


@pytest.fixture(scope="module")
def recorded(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Capture, LoggingAgent]:
    folder = tmp_path_factory.mktemp("episodes")
    agent, capture = LoggingAgent(), Capture()
    with Recorder(folder / "town02-000.mcap", agent) as recorder:
        run_route(JOB, agent, [capture, recorder])
    return folder / "town02-000.mcap", capture, agent


@pytest.fixture(scope="module")
def perturbed(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("perturbed") / "town02-000.mcap"
    agent = PerturbedAgent(ExpertAgent(), seed=2, config=PerturbationConfig(bursts_per_min=30.0))
    with Recorder(path, agent) as recorder:
        run_route(JOB, agent, [recorder])
    assert recorder.perturbed_frames > 0
    return path


def test_round_trip_gives_back_the_recorded_arrays(recorded: tuple[Path, Capture, LoggingAgent]) -> None:
    path, capture, agent = recorded
    episode = read_episode(path)
    assert len(episode) == len(capture.rows) > 200
    np.testing.assert_array_equal(episode.states, np.array(capture.rows))
    for i in range(len(episode)):
        np.testing.assert_array_equal(episode.lidar_xyzi[i], capture.lidar[i])
        np.testing.assert_array_equal(episode.bev(i), capture.bev[i])
    errors = [np.abs(decode_jpeg_rgb(j).astype(int) - rgb).mean() for j, rgb in zip(episode.camera_jpeg, capture.rgb)]
    assert max(errors) < 3.0  # JPEG quality 90: a few grey levels on average
    chosen = np.array([[c.steer, c.throttle, c.brake] for c in agent.controls])
    np.testing.assert_array_equal(episode.controls[: len(chosen)], chosen)
    assert np.isnan(episode.controls[len(chosen):]).all() and not episode.perturbed.any()
    assert (episode.info.town, episode.info.seed, episode.info.agent) == ("town02", 4, "expert")
    assert episode.info.route_edges == capture.route.edges and episode.info.policy_hz == 10.0
    assert episode.result["status"] == capture.record.status
    np.testing.assert_allclose(episode.route_xy_m, capture.route.points_xy_m, atol=1e-3)
    assert not list(path.parent.glob(".*.part"))


def test_json_channels_carry_named_schemas_their_messages_follow(recorded: tuple[Path, Capture, LoggingAgent]) -> None:
    """Each JSON channel's schema is named for what it holds and documents every field its messages have."""
    kinds = {"number": (int, float), "integer": int, "string": str, "boolean": bool, "null": type(None), "array": list}
    with recorded[0].open("rb") as stream:
        reader = make_reader(stream)
        summary = reader.get_summary()
        schemas = {c.topic: summary.schemas[c.schema_id] for c in summary.channels.values()
                   if c.message_encoding == "json"}
        assert {t: s.name for t, s in schemas.items()} == {
            "/ego": "metdrive.EgoState", "/target": "metdrive.RouteTarget", "/light": "metdrive.TrafficLight",
            "/control": "metdrive.Control"}  # the expert predicts no /waypoints
        for _, channel, message in reader.iter_messages(topics=list(schemas)):
            schema = json.loads(schemas[channel.topic].data)
            fields = json.loads(message.data)
            assert set(fields) == set(schema["properties"]) == set(schema["required"]), channel.topic
            for name, value in fields.items():
                spec = schema["properties"][name]
                assert spec["description"]
                types = spec["type"] if isinstance(spec["type"], list) else [spec["type"]]
                assert isinstance(value, tuple(kinds[t] for t in types)), (channel.topic, name, value)


def test_targets_are_re_derived_from_the_rebuilt_route(recorded: tuple[Path, Capture, LoggingAgent]) -> None:
    """The dataset hands out the targets today's route rules give; on a fresh recording they are the recorded ones."""
    path, capture, _ = recorded
    episode = read_episode(path)
    route = rebuilt_route(episode.info)
    np.testing.assert_array_equal(route.target_xy_m, capture.route.target_xy_m)
    np.testing.assert_array_equal(episode.with_targets_of(route).states, episode.states)
    moved = dataclasses.replace(route, target_xy_m=route.target_xy_m + 1.0)
    shifted = episode.with_targets_of(moved).states - episode.states
    assert np.allclose(shifted[:, [COLUMNS["target_x_m"], COLUMNS["target_y_m"]]], 1.0)
    other = dataclasses.replace(route, points_xy_m=route.points_xy_m + 5.0)
    with pytest.raises(RecordingError, match="no longer matches"):
        episode.with_targets_of(other)


@pytest.mark.parametrize("damage", ["truncate", "corrupt", "text"])
def test_a_damaged_recording_gives_one_clear_error(recorded: tuple[Path, Capture, LoggingAgent], tmp_path: Path,
                                                  damage: str) -> None:
    data = bytearray(recorded[0].read_bytes())
    if damage == "truncate":
        data = data[: len(data) // 2]
    elif damage == "corrupt":
        data[len(data) // 3: len(data) // 3 + 64] = bytes(64)
    else:
        data = bytearray(b"not an mcap file\n")
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(bytes(data))
    with pytest.raises(RecordingError, match="bad.mcap"):
        read_episode(bad)
    with pytest.raises(RecordingError, match="bad.mcap"):
        EpisodeDataset(tmp_path)


def test_dataset_samples_have_the_model_shapes_and_future_poses_as_labels(
        recorded: tuple[Path, Capture, LoggingAgent]) -> None:
    path, capture, _ = recorded
    dataset = EpisodeDataset(path.parent, target_rule=AS_RECORDED)  # the BEV's target channel as the run drew it
    states = np.array(capture.rows)
    assert len(dataset) == len(states) - 4 * 5  # every frame with four waypoints 0.5 s ahead
    for index in (0, len(dataset) // 2, len(dataset) - 1):
        sample, frame = dataset[index], int(dataset.frames[index])
        assert sample["image"].shape == (3, 96, 320) and sample["bev"].shape == (3, 128, 128)
        assert sample["history"].shape == (8, 5) and sample["target_point"].shape == (2,)
        assert sample["waypoints"].shape == (4, 2) and sample["speed_mps"].shape == ()
        assert all(v.dtype.is_floating_point for v in sample.values())
        x, y, heading = states[frame, 1:4]
        future = states[frame + 5: frame + 21: 5, 1:3] - (x, y)
        forward = future @ [np.cos(heading), np.sin(heading)]
        left = future @ [-np.sin(heading), np.cos(heading)]
        np.testing.assert_allclose(sample["waypoints"].numpy(), np.column_stack([forward, left]), atol=1e-4)
        np.testing.assert_array_equal(sample["bev"].numpy(), capture.bev[frame])
        assert np.abs(sample["image"].numpy().transpose(1, 2, 0) * 255 - capture.rgb[frame]).mean() < 3.0
        assert float(sample["speed_mps"]) == pytest.approx(states[frame, 4])


def test_control_smoothing_is_a_causal_trailing_mean() -> None:
    states = np.zeros((6, 11))
    states[:, 5], states[:, 6] = [0, 1, 0, 1, 0, 1], np.arange(6)
    smoothed = smooth_controls(states, 2)
    np.testing.assert_allclose(smoothed[:, 5], [0, 0.5, 0.5, 0.5, 0.5, 0.5])
    np.testing.assert_allclose(smoothed[:, 6], [0, 0.5, 1.5, 2.5, 3.5, 4.5])
    later_changed = states.copy()
    later_changed[4:, 5:8] = 9.0
    np.testing.assert_array_equal(smooth_controls(later_changed, 3)[:4], smooth_controls(states, 3)[:4])
    np.testing.assert_array_equal(smooth_controls(states, 1), states)
    with pytest.raises(ValueError, match="window"):
        smooth_controls(states, 0)


def test_dataset_history_can_average_the_recorded_controls(recorded: tuple[Path, Capture, LoggingAgent]) -> None:
    path, capture, _ = recorded
    states = np.array(capture.rows)
    dataset = EpisodeDataset(path.parent, history_len=4, history_dt_s=0.5, control_smoothing_rows=5,
                             history_controls="recorded")
    index = len(dataset) // 2
    frame, history = int(dataset.frames[index]), dataset[index]["history"].numpy()
    rows = frame - 5 * np.arange(3, -1, -1)
    expected = [states[max(0, r - 4): r + 1, 6].mean() for r in rows]  # throttle over the last 0.5 s
    np.testing.assert_allclose(history[:, 2], expected, atol=1e-6)


def test_manifest_hash_is_stable_for_the_same_files_and_changes_with_them(
        recorded: tuple[Path, Capture, LoggingAgent], perturbed: Path, tmp_path: Path) -> None:
    first = tmp_path / "a"
    first.mkdir()
    shutil.copy(recorded[0], first / "x.mcap")
    manifest = build_cache(first)
    assert json.loads((first / "cache" / "manifest.json").read_text())["content_hash"] == manifest["content_hash"]
    copy = tmp_path / "b"
    shutil.copytree(first, copy, ignore=shutil.ignore_patterns("cache"))
    assert build_cache(copy)["content_hash"] == manifest["content_hash"]
    assert build_cache(first, force=True)["content_hash"] == manifest["content_hash"]
    shutil.copy(perturbed, copy / "x.mcap")  # same name, another episode
    changed = EpisodeDataset(copy)
    assert changed.content_hash != manifest["content_hash"]
    assert changed.manifest["episodes"][0]["perturbed_frames"] > 0


def test_a_folder_that_gains_an_episode_decodes_only_that_one_and_caches_as_if_from_nothing(
        recorded: tuple[Path, Capture, LoggingAgent], perturbed: Path, tmp_path: Path) -> None:
    grown, fresh = tmp_path / "grown", tmp_path / "fresh"
    for folder in (grown, fresh):
        folder.mkdir()
    shutil.copy(recorded[0], grown / "a.mcap")
    build_cache(grown)
    kept = (grown / "cache.parts" / "a" / "part.json").stat().st_mtime_ns
    shutil.copy(perturbed, grown / "b.mcap")  # a DAgger round adds an episode
    manifest = build_cache(grown)
    assert (grown / "cache.parts" / "a" / "part.json").stat().st_mtime_ns == kept  # not decoded again
    for name in ("a.mcap", "b.mcap"):
        shutil.copy(grown / name, fresh / name)
    assert build_cache(fresh, workers=1)["content_hash"] == manifest["content_hash"]
    for name in ("states.npy", "episodes.npy", "camera_index.npy", "bev_index.npy"):
        np.testing.assert_array_equal(np.load(grown / "cache" / name), np.load(fresh / "cache" / name))
    (grown / "a.mcap").unlink()
    assert [e["file"] for e in build_cache(grown)["episodes"]] == ["b.mcap"]
    assert sorted(p.name for p in (grown / "cache.parts").iterdir()) == ["b"]  # the gone episode's part too


def test_the_cache_places_targets_by_the_rule_asked_for_and_rebuilds_for_another(tmp_path: Path) -> None:
    turning = RouteJob(net="town02", seed=2, route_length_m=150.0, traffic="light")  # 200 m with a right turn
    expert = ExpertAgent()
    with Recorder(tmp_path / "a.mcap", expert) as recorder:
        run_route(turning, expert, [recorder])
    episode = read_episode(tmp_path / "a.mcap")
    route = rebuilt_route(episode.info)
    targets = {rule: episode.with_targets_of(with_target_rule(route, rule)).states for rule in TARGET_RULES}
    columns = [COLUMNS["target_x_m"], COLUMNS["target_y_m"]]
    assert (targets["approaches"][:, columns] != targets["junctions"][:, columns]).any(axis=1).mean() > 0.05
    assert (targets["junctions-7.5m"][:, columns] != targets["junctions"][:, columns]).any()  # handed on earlier
    for rule in TARGET_RULES:
        assert build_cache(tmp_path, target_rule=rule)["target_rule"] == rule
        np.testing.assert_array_equal(np.load(tmp_path / "cache" / "states.npy"), targets[rule])


def test_samples_never_take_labels_from_a_perturbation_but_keep_the_recovery(perturbed: Path) -> None:
    episode = read_episode(perturbed)
    flags = episode.perturbed
    assert 0 < flags.sum() < len(flags) // 2
    assert episode.info.agent == "expert+perturbed"
    dataset = EpisodeDataset(perturbed.parent)
    frames = dataset.frames
    assert all(not flags[f: f + 20].any() for f in frames)
    burst_ends = np.flatnonzero(flags[:-1] & ~flags[1:]) + 1
    assert any(end in frames for end in burst_ends), "the frame right after a burst is a sample"
    clean = [f for f in range(len(flags) - 20) if not flags[f: f + 20].any()]
    np.testing.assert_array_equal(frames, clean)


def test_perturbed_agent_is_seeded_and_flags_bursts_and_their_settling() -> None:
    class Straight:
        name = "straight"

        def reset(self, net, route) -> None: ...

        def act(self, snapshot: Snapshot) -> Control:
            return Control(steer=0.0, throttle=0.5)

    snapshot = Snapshot(0.0, EgoState(0.0, 0.0, 0.0, 8.0), Actors.empty(), {})
    config = PerturbationConfig(bursts_per_min=20.0, duration_s=(0.5, 0.5), settle_s=0.3)

    def drive(seed: int) -> tuple[list[float], list[bool]]:
        agent = PerturbedAgent(Straight(), seed, config)
        agent.reset(None, None)
        steps = [(agent.act(snapshot).steer, agent.perturbed) for _ in range(3000)]
        return [s for s, _ in steps], [p for _, p in steps]

    steers, flags = drive(7)
    assert (steers, flags) == drive(7) and steers != drive(8)[0]
    steered = np.abs(steers)[np.array(steers) != 0.0]
    assert len(steered) > 100 and 0.1 < steered.mean() < 0.3 and steered.max() < 0.3 + 5 * 0.05
    assert np.array(flags)[np.array(steers) != 0.0].all()
    edges = np.diff(np.concatenate([[0], np.array(flags, int), [0]]))
    runs = np.flatnonzero(edges == -1) - np.flatnonzero(edges == 1)
    assert len(runs) > 10 and np.all(runs % (5 + 3) == 0)  # bursts of 0.5 s, each settling 0.3 s, at 10 Hz


def test_takeover_agent_alternates_seeded_stretches_and_flags_the_learners() -> None:
    class Constant:
        def __init__(self, name: str, steer: float) -> None:
            self.name, self.steer, self.calls = name, steer, 0

        def reset(self, net, route) -> None: ...

        def act(self, snapshot: Snapshot) -> Control:
            self.calls += 1
            return Control(steer=self.steer, throttle=0.5)

    snapshot = Snapshot(0.0, EgoState(0.0, 0.0, 0.0, 8.0), Actors.empty(), {})
    config = TakeoverConfig("learner.pt", learner_s=(1.0, 2.0), expert_s=(3.0, 3.0))

    def drive(seed: int) -> tuple[list[float], list[bool], Constant]:
        expert, learner = Constant("expert", 0.0), Constant("learner", 0.5)
        agent = TakeoverAgent(expert, learner, seed, config)
        agent.reset(None, None)
        steps = [(agent.act(snapshot).steer, agent.perturbed) for _ in range(2000)]
        assert expert.calls == learner.calls == 2000  # both keep their state current
        return [s for s, _ in steps], [p for _, p in steps], agent

    steers, flags, agent = drive(3)
    assert (steers, flags) == drive(3)[:2] and flags != drive(4)[1]
    assert agent.name == "expert+learner" and agent.checkpoint == "learner.pt"
    assert [s == 0.5 for s in steers] == flags  # flagged exactly while the learner drives
    edges = np.diff(np.concatenate([[0], np.array(flags, int), [0]]))
    learner_runs = (np.flatnonzero(edges == -1) - np.flatnonzero(edges == 1))[1:-1]
    expert_runs = (np.flatnonzero(edges == 1)[1:] - np.flatnonzero(edges == -1)[:-1])
    assert len(learner_runs) > 40 and learner_runs.min() >= 10 and learner_runs.max() <= 20
    assert set(expert_runs.tolist()) == {30}


def test_cli_run_records_and_renders(cli, tmp_path: Path) -> None:
    done = cli("run", "--net", "town02", "--agent", "expert", "--seed", "4", "--route-length", "150", "--traffic",
               "light", "--quiet", "--record", "rec/ep.mcap", "--video", "ep.mp4", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    episode = read_episode(tmp_path / "rec" / "ep.mcap")
    video = cv2.VideoCapture(str(tmp_path / "ep.mp4"))
    assert int(video.get(cv2.CAP_PROP_FRAME_COUNT)) == len(episode) > 200
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ep.mp4", "rec", "runs"]


def test_cli_collect_writes_one_episode_per_route_and_a_dataset(cli, tmp_path: Path) -> None:
    done = cli("collect", "--nets", "town02", "--routes", "2", "--route-length", "150", "--traffic", "light",
               "--seed", "4", "--workers", "2", "--out", "data", "--perturb", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert sorted(p.name for p in (tmp_path / "data").iterdir()) == ["town02-000.mcap", "town02-001.mcap"]
    assert "2 episodes" in done.stdout
    dataset = EpisodeDataset(tmp_path / "data")
    assert [e["seed"] for e in dataset.manifest["episodes"]] == [4, 5] and len(dataset) > 100


def test_cli_collect_study_records_the_staged_light_of_each_encounter(cli, tmp_path: Path) -> None:
    done = cli("collect", "--study", "traffic-lights", "--families", "red-wait-green", "--nets", "town01",
               "--routes", "1", "--seed", "500", "--out", "data", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert [p.name for p in (tmp_path / "data").iterdir()] == ["red-wait-green-town01-500.mcap"]
    episode = read_episode(tmp_path / "data" / "red-wait-green-town01-500.mcap")
    assert episode.info.route_id == "red-wait-green-town01-500" and len(episode.info.route_edges) == 2
    near = [letter for letter, distance_m in zip(episode.light_states, episode.light_distances_m) if distance_m < 30]
    speed_mps = episode.states[:, COLUMNS["speed_mps"]]
    assert set(near) == {"r", "G"} and near.index("G") > near.index("r")  # held at red, then released to green
    assert speed_mps[[i for i, letter in enumerate(episode.light_states) if letter == "r"][-1]] < 0.1  # waited
    assert len(EpisodeDataset(tmp_path / "data")) > 100


def test_holds_at_green_stand_the_ego_at_a_green_line_on_flagged_frames_the_light_head_may_use(cli, tmp_path: Path) -> None:
    done = cli("collect", "--study", "traffic-lights", "--families", "red-wait-green", "--nets", "town01",
               "--routes", "1", "--seed", "602", "--hold-at-green", "--out", "data", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    path = tmp_path / "data" / "hold-red-wait-green-town01-602.mcap"
    episode = read_episode(path)
    speed_mps = episode.states[:, COLUMNS["speed_mps"]]
    standing_at_green = np.array([letter in "gG" and 0 <= distance_m < 20 for letter, distance_m in
                                  zip(episode.light_states, episode.light_distances_m)]) & (speed_mps < 0.1)
    held = standing_at_green & episode.perturbed
    assert held.sum() >= 20  # at least 2 s standing at a green line, every such frame flagged
    assert episode.perturbed[~standing_at_green].sum() < 10  # only the braking before the stand besides
    assert episode.result["status"] == "Completed" and speed_mps[np.flatnonzero(held)[-1]:].max() > 3.0  # drove on
    plain, every = EpisodeDataset(tmp_path / "data"), EpisodeDataset(tmp_path / "data", keep_perturbed=True)
    assert not set(np.flatnonzero(held)) & set(plain.frames.tolist())  # no trajectory label holds the stand
    assert set(np.flatnonzero(held)[:-40]) <= set(every.frames.tolist())
    assert all(every[i]["light_hazard"] == 0 for i in np.searchsorted(every.frames, np.flatnonzero(held)[:5]))


def recording_workers(pid: int) -> list[int]:
    """The child processes of ``pid`` that have loaded libsumo: collect's workers."""
    children = [int(c) for task in Path(f"/proc/{pid}/task").iterdir()
                for c in (task / "children").read_text().split()]
    workers = []
    for child in children:
        try:
            if "libsumo" in Path(f"/proc/{child}/maps").read_text():
                workers.append(child)
        except (FileNotFoundError, ProcessLookupError):
            pass
    return workers


def start_collect(folder: Path, routes: int) -> subprocess.Popen[str]:
    return subprocess.Popen([sys.executable, "-m", "metdrive_sumo.cli", "collect", "--nets", "town02", "--routes",
                             str(routes), "--route-length", "300", "--traffic", "light", "--seed", "4", "--workers",
                             "2", "--out", "data"], cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, start_new_session=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))  # Ctrl-C on


def wait_for(condition, process: subprocess.Popen[str], timeout_s: float = 120.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        assert process.poll() is None, process.communicate()
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.05)


def test_collect_survives_a_killed_worker_stops_on_ctrl_c_and_resumes_with_the_missing_episodes(
        tmp_path: Path) -> None:
    data = tmp_path / "data"
    process = start_collect(tmp_path, 3)
    wait_for(lambda: data.is_dir() and any(data.glob(".*.part")) and recording_workers(process.pid), process)
    os.kill(recording_workers(process.pid)[0], signal.SIGKILL)  # a worker dies mid-episode
    out, err = process.communicate(timeout=300)
    assert process.returncode == 0, err
    assert "worker killed by SIGKILL; recording it again" in out + err
    assert sorted(p.name for p in data.iterdir()) == [f"town02-00{i}.mcap" for i in range(3)]  # no .part left
    frames = [len(read_episode(data / f"town02-00{i}.mcap")) for i in range(3)]

    (data / "town02-001.mcap").unlink()
    (data / "town02-002.mcap").unlink()
    process = start_collect(tmp_path, 3)
    wait_for(lambda: any(data.glob(".*.part")), process)
    os.killpg(process.pid, signal.SIGINT)  # Ctrl-C: the whole process group gets it
    out, err = process.communicate(timeout=15)
    assert process.returncode == 130 and "interrupted" in err
    assert not list(data.glob(".*.part"))  # the stopped episodes left nothing behind

    done = subprocess.run([sys.executable, "-m", "metdrive_sumo.cli", "collect", "--nets", "town02", "--routes", "3",
                           "--route-length", "300", "--traffic", "light", "--seed", "4", "--workers", "2", "--out",
                           "data"], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "(1 on disk)" in done.stdout or "(2 on disk)" in done.stdout or "(3 on disk)" in done.stdout
    assert [len(read_episode(data / f"town02-00{i}.mcap")) for i in range(3)] == frames  # as recorded at first


@pytest.mark.parametrize("args, message", [
    (("run", "--net", "town02", "--record", "ep.txt"), "must end in .mcap"),
    (("run", "--net", "town02", "--record", "afile/ep.mcap"), "afile"),
    (("run", "--net", "town02", "--video", "ep.avi"), ".mp4"),
    (("render", "missing.mcap", "--out", "x.mp4"), "missing.mcap"),
    (("render", "afile", "--out", "x.mp4"), "afile"),
    (("collect", "--nets", "town99", "--out", "data"), "town99"),
    (("collect", "--nets", "town02", "--out", "afile"), "afile"),
    (("collect", "--nets", "town02", "--out", "data", "--preset", "huge"), "invalid choice"),
    (("collect", "--nets", "town02", "--out", "data", "--families", "dilemma-zone"), "--families needs --study"),
    (("collect", "--study", "traffic-lights", "--families", "nope", "--nets", "town01", "--out", "data"), "nope"),
    (("collect", "--study", "traffic-lights", "--nets", "town06", "--out", "data"), "no signalized"),
])
def test_bad_paths_give_one_error_line(bad_input, tmp_path: Path, args: tuple[str, ...], message: str) -> None:
    (tmp_path / "afile").write_text("not a folder, not a recording")
    bad_input(*args, cwd=tmp_path, message=message)
    assert not (tmp_path / "x.mp4").exists() and not (tmp_path / "data").exists()


def test_an_empty_folder_is_not_a_dataset(tmp_path: Path) -> None:
    with pytest.raises(DatasetError, match="no .mcap episodes"):
        EpisodeDataset(tmp_path)
