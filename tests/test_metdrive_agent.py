"""The learned agent in the real closed loop (SUMO town02): finite controls, NaN safety, checkpoint errors."""

from __future__ import annotations

import hashlib
import logging
import math
from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np
import pytest
import torch

from metdrive_sumo.agents.metdrive import MetDriveAgent, SafetyBox, way_ahead_occupied
from metdrive_sumo.agents.registry import AGENTS, AgentSpec, default_checkpoint, make_agent
from metdrive_sumo.control.pid import pure_pursuit_steer
from metdrive_sumo.data.features import ego_records_to_array, history_features, smooth_controls, target_point_ego
from metdrive_sumo.evaluation.runner import RouteJob, run_route
from metdrive_sumo.model import CheckpointError, build_model, inference, load_checkpoint, save_checkpoint
from metdrive_sumo.model.inference import ONNX_TOLERANCE, FrozenDriver
from metdrive_sumo.sensors import LidarConfig, SensorRig, TownGeometry
from metdrive_sumo.training.spec import INPUT_SPEC_KEY, InputSpec
from metdrive_sumo.types import Control, EgoState
from metdrive_sumo.world.sumo import read_net
from metdrive_sumo.world.towns import resolve_net

JOB = RouteJob(net="town02", seed=1, route_length_m=300.0, traffic="dense")


class EpisodeCut(Exception):
    """Ends the drive after a few seconds (run_route drives to the route's end otherwise)."""


class ControlLog:
    """A run_route callback keeping every applied control, cutting the episode after ``seconds``."""

    def __init__(self, seconds: float) -> None:
        self.seconds, self.controls = seconds, []

    def on_start(self, job, world) -> None:
        pass

    def on_step(self, snapshot, control: Control, infractions) -> None:
        self.controls.append(control)
        if snapshot.time_s >= self.seconds:
            raise EpisodeCut

    def on_end(self, record) -> None:
        pass


def drive(agent, seconds: float) -> list[Control]:
    log = ControlLog(seconds)
    with pytest.raises(EpisodeCut):
        run_route(JOB, agent, [log])
    return log.controls


def write_checkpoint(path: Path, variant: str = "metdrive", nan: bool = False, spec: InputSpec | None = InputSpec(),
                     **overrides) -> Path:
    torch.manual_seed(0)
    model = build_model("lite", variant, **overrides)
    if nan:
        with torch.no_grad():
            for parameter in model.parameters():
                parameter.fill_(math.nan)
    save_checkpoint(path, model, model.config, {} if spec is None else {INPUT_SPEC_KEY: spec.to_dict()})
    return path


@pytest.mark.parametrize("variant", ["metdrive", "transfuser"])
def test_an_untrained_agent_drives_town02_with_finite_controls(tmp_path: Path, variant: str) -> None:
    threads = torch.get_num_threads()
    agent = make_agent(AgentSpec(variant, write_checkpoint(tmp_path / "untrained.pt", variant)))
    assert agent.name == variant and torch.get_num_threads() == threads  # no process-wide setting changed
    controls = drive(agent, seconds=3.0)
    assert len(controls) >= 55  # 0.05 s steps
    values = np.array([[c.steer, c.throttle, c.brake] for c in controls])
    assert np.isfinite(values).all() and (np.abs(values[:, 0]) <= 1).all() and (values[:, 1:] >= 0).all()
    assert agent.non_finite_events == 0
    assert agent.last_waypoints.shape == (4, 2) and np.isfinite(agent.last_waypoints).all()
    assert agent.last_inputs["image"].shape == (1, 3, 96, 320) and agent.last_inputs["bev"].shape == (1, 3, 128, 128)


def test_nan_network_output_brakes_fully_and_is_counted(tmp_path: Path, caplog: pytest.LogCaptureFixture) -> None:
    agent = MetDriveAgent(write_checkpoint(tmp_path / "nan.pt", nan=True))
    with caplog.at_level(logging.WARNING, logger="metdrive_sumo.agents.metdrive"):
        controls = drive(agent, seconds=1.0)
    assert controls and all(c == Control(steer=0.0, throttle=0.0, brake=1.0) for c in controls)
    assert agent.non_finite_events == 10  # one per policy step
    assert np.isnan(agent.last_waypoints).all() and agent.last_result.non_finite_waypoints
    assert len([r for r in caplog.records if "non-finite" in r.message]) == 1


def test_bad_checkpoints_give_one_clear_error(tmp_path: Path) -> None:
    with pytest.raises(CheckpointError, match="checkpoint not found"):
        make_agent(AgentSpec("metdrive", tmp_path / "missing.pt"))
    corrupt = tmp_path / "corrupt.pt"
    corrupt.write_bytes(write_checkpoint(tmp_path / "good.pt").read_bytes()[:5000])
    with pytest.raises(CheckpointError, match="truncated or corrupt"):
        make_agent(AgentSpec("metdrive", corrupt))
    with pytest.raises(CheckpointError, match="carries no input spec"):
        make_agent(AgentSpec("metdrive", write_checkpoint(tmp_path / "no-spec.pt", spec=None)))
    with pytest.raises(CheckpointError, match="sensor preset 'paper'"):
        make_agent(AgentSpec("transfuser", write_checkpoint(tmp_path / "paper-rig.pt", spec=InputSpec(sensor_preset="paper"))))
    with pytest.raises(CheckpointError, match="bad input spec"):
        make_agent(AgentSpec("metdrive", _bad_spec_checkpoint(tmp_path)))
    with pytest.raises(ValueError, match="takes no checkpoint"):
        make_agent(AgentSpec("expert", tmp_path / "good.pt"))
    with pytest.raises(ValueError, match="takes no checkpoint, backend, start speed or light threshold"):
        make_agent(AgentSpec("expert", backend="onnxruntime"))
    with pytest.raises(ValueError, match="takes no checkpoint, backend, start speed or light threshold"):
        make_agent(AgentSpec("expert", start_speed_mps=1.0))
    with pytest.raises(ValueError, match="unknown backend"):
        make_agent(AgentSpec("metdrive", tmp_path / "good.pt", backend="tensorrt"))
    with pytest.raises(ValueError, match="unknown agent"):
        make_agent(AgentSpec("autopilot"))


def test_the_agent_steers_with_the_gain_its_checkpoint_was_trained_with(tmp_path: Path) -> None:
    """The shipped TransFuser weights (waypoint steering, no path head) under an input spec of steer gain
    2 steer twice as hard: identical until the first step that steers at all (standing, the controller
    does not), which then steers 2x."""
    model, config, extra = load_checkpoint(default_checkpoint("transfuser"))
    spec = InputSpec.from_checkpoint_extra(extra, "shipped")
    assert spec.steer_gain == 1.0 and config.num_path_points == 0
    save_checkpoint(tmp_path / "g2.pt", model, config, {INPUT_SPEC_KEY: replace(spec, steer_gain=2.0).to_dict()})
    single, double = (drive(make_agent(AgentSpec("transfuser", path)), seconds=2.5)
                      for path in (default_checkpoint("transfuser"), tmp_path / "g2.pt"))
    first = next(i for i, control in enumerate(single) if control.steer != 0.0)
    assert single[:first] == double[:first] and abs(single[first].steer) < 0.5
    assert double[first].steer == pytest.approx(2.0 * single[first].steer, rel=1e-9)


def test_a_path_head_agent_steers_along_its_predicted_path(tmp_path: Path) -> None:
    agent = make_agent(AgentSpec("metdrive", write_checkpoint(tmp_path / "path.pt", num_path_points=10)))
    drive(agent, seconds=1.0)
    config, path = agent.controller_config, agent.last_outputs["path"][0].numpy()
    speed_mps = float(agent.last_inputs["speed_mps"])  # the last step's
    lookahead_m = config.path_lookahead_m + config.path_lookahead_per_mps * speed_mps
    assert path.shape == (10, 2) and agent.non_finite_events == 0
    assert agent.last_result.control.steer == pytest.approx(pure_pursuit_steer(path, lookahead_m, config))
    with pytest.raises(CheckpointError, match="other inputs or waypoints"):
        make_agent(AgentSpec("metdrive", tmp_path / "path.pt", ensemble=(write_checkpoint(tmp_path / "plain.pt"),)))


def test_an_ensemble_drives_on_its_members_mean_and_refuses_a_member_of_other_inputs(tmp_path: Path) -> None:
    own = write_checkpoint(tmp_path / "own.pt")
    torch.manual_seed(1)
    other = build_model("lite", light_weight=1.0)  # another init, and a light head the first lacks
    save_checkpoint(tmp_path / "other.pt", other, other.config, {INPUT_SPEC_KEY: InputSpec().to_dict()})
    agent = make_agent(AgentSpec("metdrive", own, ensemble=(tmp_path / "other.pt",)))
    controls = drive(agent, seconds=1.0)
    assert controls and agent.non_finite_events == 0
    with torch.no_grad():
        outputs = [model(agent.last_inputs, with_aux=model.has_aux_heads) for model in agent.members]
    mean = (outputs[0]["waypoints"] + outputs[1]["waypoints"]) / 2
    assert torch.allclose(agent.last_outputs["waypoints"], mean, atol=1e-5)
    assert not torch.allclose(outputs[0]["waypoints"], outputs[1]["waypoints"], atol=1e-3)
    assert torch.allclose(agent.last_outputs["light"], torch.sigmoid(outputs[1]["light_logits"]), atol=1e-5)
    with pytest.raises(CheckpointError, match="other inputs or waypoints"):
        make_agent(AgentSpec("metdrive", own, ensemble=(write_checkpoint(tmp_path / "g2.pt", spec=InputSpec(steer_gain=2.0)),)))
    with pytest.raises(ValueError, match="takes no checkpoint"):
        make_agent(AgentSpec("expert", ensemble=(own,)))


def _bad_spec_checkpoint(tmp_path: Path) -> Path:
    torch.manual_seed(0)
    model = build_model("lite")
    path = tmp_path / "bad-spec.pt"
    save_checkpoint(path, model, model.config, {INPUT_SPEC_KEY: {**InputSpec().to_dict(), "history_stride": 0}})
    return path


def test_registry_names_the_learned_agents_and_their_shipped_checkpoints() -> None:
    assert AGENTS == ("expert", "metdrive", "transfuser")
    assert default_checkpoint("metdrive").name == "metdrive-lite.pt"
    assert default_checkpoint("transfuser").parts[-2:] == ("checkpoints", "transfuser-lite.pt")
    for name in ("metdrive", "transfuser"):  # both ship, and load as their variant
        assert make_agent(AgentSpec(name)).config.variant == name
    with pytest.raises(ValueError, match="no checkpoint"):
        default_checkpoint("expert")
    experiment = make_agent(AgentSpec("metdrive", default_checkpoint("metdrive").with_name("metdrive-lite-aux.pt")))
    assert experiment.model.aux_output_keys == ("occupancy_logits", "light_logits")  # the safety rules' inputs


def test_creep_safety_box_sees_only_points_just_ahead_above_the_ground() -> None:
    lidar, ego = LidarConfig(), EgoState(0.0, 0.0, 0.0, 0.0, length_m=4.6, width_m=1.9)
    front_m = ego.length_m / 2 - lidar.mount_x_m  # the front bumper in the sensor frame

    def point(forward_m: float, left_m: float, height_m: float) -> np.ndarray:
        return np.array([[front_m + forward_m, left_m, height_m - lidar.mount_z_m, 0.5]], np.float32)

    assert way_ahead_occupied(point(1.0, 0.0, 1.0), lidar, ego)
    assert not way_ahead_occupied(np.zeros((0, 4), np.float32), lidar, ego)
    for forward_m, left_m, height_m in [(-0.5, 0.0, 1.0), (SafetyBox().ahead_m + 0.5, 0.0, 1.0), (1.0, 1.5, 1.0),
                                        (1.0, 0.0, 0.1), (1.0, 0.0, 2.0)]:
        assert not way_ahead_occupied(point(forward_m, left_m, height_m), lidar, ego), (forward_m, left_m, height_m)


def test_recording_a_learned_agent_renders_each_frame_once(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from metdrive_sumo.data.recorder import Recorder
    from metdrive_sumo.sensors.camera import Camera

    renders = []
    render = Camera.render
    monkeypatch.setattr(Camera, "render", lambda self, snapshot: renders.append(1) or render(self, snapshot))
    agent = MetDriveAgent(write_checkpoint(tmp_path / "untrained.pt"))
    log = ControlLog(2.0)
    with Recorder(tmp_path / "episode.mcap", agent, agent.rig_config) as recorder, pytest.raises(EpisodeCut):
        run_route(JOB, agent, [recorder, log])
    assert recorder.frames >= 20 and len(renders) == recorder.frames  # the agent reads the recorder's render


class InputLog:
    """The agent, keeping each step's snapshot, history, inputs and outputs."""

    def __init__(self, agent: MetDriveAgent) -> None:
        self.agent, self.name, self.steps = agent, agent.name, []

    def reset(self, *args) -> None:
        self.agent.reset(*args)

    def act(self, snapshot) -> Control:
        control = self.agent.act(snapshot)
        self.steps.append((snapshot, list(self.agent._history), self.agent.last_inputs, self.agent.last_outputs))
        return control


def reference_inputs(rgb: np.ndarray, bev: np.ndarray, records: list, agent: MetDriveAgent) -> dict:
    """The batch of one as the agent built it at commit 350465a: JPEG of a view, transposed, scaled."""
    spec = agent.spec
    _, jpeg = cv2.imencode(".jpg", rgb[..., ::-1], [cv2.IMWRITE_JPEG_QUALITY, spec.jpeg_quality])
    image = cv2.imdecode(jpeg, cv2.IMREAD_COLOR)[..., ::-1].transpose(2, 0, 1).astype(np.float32)
    image *= 1.0 / 255.0
    states = smooth_controls(ego_records_to_array(records), spec.control_smoothing_rows)
    sample = {"image": image, "bev": bev,
              "history": history_features(states, len(states) - 1, agent.config.history_len, spec.history_stride),
              "target_point": target_point_ego(states, len(states) - 1), "speed_mps": np.float32(records[-1].speed_mps)}
    return {key: torch.as_tensor(np.asarray(value, dtype=np.float32))[None] for key, value in sample.items()}


def test_the_agent_outputs_equal_the_reference_path_bit_for_bit_on_a_real_episode() -> None:
    """The shipped agent's inputs and frozen-network outputs over 3 s of town02 dense traffic equal, to the
    bit, those of the plain input path (reference_inputs of a fresh rig's render and BEV) through a
    network frozen on its own."""
    log = InputLog(make_agent(AgentSpec()))
    drive(log, seconds=3.0)
    agent = log.agent
    rig = SensorRig(agent.rig_config, TownGeometry.from_sumolib(read_net(resolve_net(JOB.net))))
    reference = None
    for snapshot, records, inputs, outputs in log.steps:
        frame = rig.observe(snapshot, None, np.array([records[-1].target_x_m, records[-1].target_y_m]))
        expected = reference_inputs(frame.rgb, frame.bev, records, agent)
        reference = reference or FrozenDriver(agent.model, expected)
        assert all(torch.equal(inputs[key], expected[key]) for key in expected)
        expected_outputs = reference(expected)
        assert outputs.keys() == expected_outputs.keys()
        assert all(torch.equal(outputs[key], expected_outputs[key]) for key in outputs)
    assert len(log.steps) >= 30 and float(log.steps[-1][2]["speed_mps"]) > 0.5  # it drove off


def test_the_onnxruntime_backend_drives_within_1e_5_of_torch_and_exports_each_checkpoint_once(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """An untrained network of the shipped architecture (path head and all) under ONNX Runtime: on every
    recorded input of 2 s of town02 its outputs lie within 1e-5 of the frozen torch network's; the export
    is kept under the checkpoint's SHA-256 and a second agent reads it instead of exporting again."""
    pytest.importorskip("onnxruntime")
    monkeypatch.setenv("METDRIVE_SUMO_CACHE", str(tmp_path / "cache"))
    checkpoint = write_checkpoint(tmp_path / "untrained.pt", num_path_points=10)
    log = InputLog(make_agent(AgentSpec("metdrive", checkpoint, backend="onnxruntime")))
    drive(log, seconds=2.0)
    digest = hashlib.sha256(checkpoint.read_bytes()).hexdigest()
    assert [path.name for path in (tmp_path / "cache" / "onnx").iterdir()] == [f"{digest}.onnx"]
    reference = FrozenDriver(log.agent.model, log.steps[0][2])
    for _, _, inputs, outputs in log.steps:
        expected = reference(inputs)
        assert outputs.keys() == expected.keys() == {"waypoints", "path"}
        assert all(float((outputs[key] - expected[key]).abs().max()) <= ONNX_TOLERANCE for key in outputs)
    assert len(log.steps) >= 20 and log.agent.non_finite_events == 0

    def no_export(*args) -> None:
        raise AssertionError("exported again")

    monkeypatch.setattr(inference, "export_onnx", no_export)
    assert make_agent(AgentSpec("metdrive", checkpoint, backend="onnxruntime"))._drivers
