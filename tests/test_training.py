"""Training on a tiny real dataset: two expert episodes in town02, recorded to MCAP and read by EpisodeDataset."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
import torch
from torch.utils.data import Subset

from metdrive_sumo.agents.expert import ExpertAgent
from metdrive_sumo.agents.metdrive import MetDriveAgent
from metdrive_sumo.data.episode import read_episode
from metdrive_sumo.data.features import COLUMNS, light_greens_near, light_hazards, to_ego_frame
from metdrive_sumo.data.recorder import Recorder
from metdrive_sumo.evaluation.runner import RouteJob, run_route
from metdrive_sumo.model import CheckpointError, build_model, load_checkpoint, model_config, save_checkpoint
from metdrive_sumo.training.data import TrainingData, collate, eventful_frames, open_training_data, split_by_episode
from metdrive_sumo.training.spec import INPUT_SPEC_KEY, InputSpec
from metdrive_sumo.training.recipe import TrainRecipe
from metdrive_sumo.training.train import drop_history_controls, epoch_order, lr_factor, train, train_folder

JOBS = (RouteJob(net="town02", seed=4, route_length_m=150.0, traffic="light"),  # 207 m, about 28 s
        RouteJob(net="town02", seed=4, route_length_m=150.0, traffic="empty", route_id="1", index=1))
SPEC = InputSpec()  # how the shadowed agent's checkpoint says its inputs were built; the samples are built alike
SHADOWED_FRAMES = 60  # the learned agent acts beside the expert on the first 6 s of the first episode


class ShadowedExpert:
    """The expert drives; an untrained learned agent acts on the same snapshots and keeps what it fed its network."""

    name = "expert"

    def __init__(self, learned: MetDriveAgent) -> None:
        self.expert, self.learned, self.inputs = ExpertAgent(), learned, []

    def reset(self, net, route) -> None:
        self.expert.reset(net, route)
        self.learned.reset(net, route)

    def act(self, snapshot):
        if len(self.inputs) < SHADOWED_FRAMES:
            self.learned.act(snapshot)
            self.inputs.append(self.learned.last_inputs)
        return self.expert.act(snapshot)


@pytest.fixture(scope="module")
def recorded(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, list[dict[str, torch.Tensor]]]:
    """The episode folder and the inputs the closed loop built on the shadowed frames."""
    root = tmp_path_factory.mktemp("training")
    torch.manual_seed(0)
    model = build_model("lite")
    save_checkpoint(root / "untrained.pt", model, model.config, {INPUT_SPEC_KEY: SPEC.to_dict()})
    shadow = ShadowedExpert(MetDriveAgent(root / "untrained.pt"))
    for job, agent in zip(JOBS, (shadow, ExpertAgent())):
        with Recorder(root / "episodes" / f"town02-{job.index:03d}.mcap", agent) as recorder:
            run_route(job, agent, [recorder])
    return root / "episodes", shadow.inputs


@pytest.fixture(scope="module")
def data(recorded) -> TrainingData:
    return open_training_data(recorded[0], model_config("lite"), history_controls=SPEC.history_controls,
                              target_rule=SPEC.target_rule)


def plain(**fields) -> TrainRecipe:
    """A recipe for ``data``'s samples: no path or light head, no re-viewing, other fields as given."""
    return TrainRecipe(**{"path_points": 0, "light_weight": 0.0, "viewpoint_shift": 0.0, **fields})


def tiny(data: TrainingData, per_episode: int) -> TrainingData:
    """``per_episode`` samples 2.5 s apart from each episode, from standstill to cruising."""
    rows = [i for name in sorted(set(data.episodes))
            for i in [j for j, e in enumerate(data.episodes) if e == name][:25 * per_episode:25]]
    return TrainingData(Subset(data.samples, rows), [data.episodes[i] for i in rows], data.manifest_hash, data.inputs)


pytestmark = pytest.mark.usefixtures("one_torch_thread")


def test_the_closed_loop_feeds_the_network_exactly_what_training_reads(recorded, data) -> None:
    _, closed_loop = recorded
    first_episode = [i for i, e in enumerate(data.episodes) if e == "town02-000.mcap"]
    assert data.inputs == InputSpec(sensor_preset="lite", history_stride=5, policy_dt_s=0.1)
    frames = data.samples.frames
    checked = 0
    for index in first_episode:
        frame = int(frames[index])
        if frame >= SHADOWED_FRAMES:
            break
        sample = data.samples[index]
        for key in ("image", "bev", "target_point", "speed_mps"):
            assert torch.equal(closed_loop[frame][key][0], sample[key]), (key, frame)
        torch.testing.assert_close(closed_loop[frame]["history"][0], sample["history"], rtol=0, atol=1e-6)
        checked += 1
    assert checked == SHADOWED_FRAMES  # every shadowed frame has labels and was compared


def test_the_input_spec_carries_the_target_rule_and_older_checkpoints_read_as_the_junction_rule() -> None:
    older = {key: value for key, value in InputSpec().to_dict().items() if key != "target_rule"}
    assert InputSpec.from_checkpoint_extra({INPUT_SPEC_KEY: older}, "old.pt").target_rule == "junctions"
    spec = InputSpec(target_rule="approaches")
    assert InputSpec.from_checkpoint_extra({INPUT_SPEC_KEY: spec.to_dict()}, "new.pt") == spec
    with pytest.raises(ValueError, match="unknown target_rule"):
        InputSpec(target_rule="nearest")


def test_history_controls_can_be_the_controllers_on_the_recorded_path(recorded, data) -> None:
    relabelled = open_training_data(recorded[0], model_config("lite"), history_controls="controller",
                                    target_rule=SPEC.target_rule)
    assert relabelled.inputs == InputSpec(history_controls="controller")
    recorded_states, states = data.samples.states, relabelled.samples.states
    pose = [COLUMNS[name] for name in ("time_s", "x_m", "y_m", "heading_rad", "speed_mps", "target_x_m", "target_y_m")]
    np.testing.assert_array_equal(states[:, pose], recorded_states[:, pose])
    assert torch.equal(relabelled.samples[200]["waypoints"], data.samples[200]["waypoints"])
    after = relabelled.samples.frames + 1  # rows whose previous row has labels: they hold the controller's choice
    steer, throttle, brake = (states[after, COLUMNS[name]] for name in ("steer", "throttle", "brake"))
    # the controller's pedals: throttle up to 0.75 or a full brake, never both; the expert's are smooth
    assert set(np.unique(brake)) == {0.0, 1.0} and not np.any((brake == 1.0) & (throttle > 0.0))
    assert throttle.max() == 0.75 > recorded_states[:, COLUMNS["throttle"]].max()
    # it steers the way the expert steered (both follow the same path)
    assert np.corrcoef(steer, recorded_states[after, COLUMNS["steer"]])[0, 1] > 0.7
    assert torch.equal(relabelled.samples[200]["history"][:, 1:3], torch.from_numpy(
        states[relabelled.samples.frames[200] - 35:relabelled.samples.frames[200] + 1:5][:, [COLUMNS["steer"],
                                                                                        COLUMNS["throttle"]]]).float())
    with pytest.raises(ValueError, match="history_controls must be one of"):
        open_training_data(recorded[0], model_config("lite"), history_controls="expert")


def test_the_steer_gain_makes_the_historys_steer_and_travels_in_the_input_spec(recorded) -> None:
    runs = {gain: open_training_data(recorded[0], model_config("lite"), history_controls="controller",
                                     target_rule=SPEC.target_rule, steer_gain=gain) for gain in (1.0, 2.0)}
    assert runs[2.0].inputs == InputSpec(history_controls="controller", steer_gain=2.0)
    steer = {gain: run.samples.states[run.samples.frames + 1, COLUMNS["steer"]] for gain, run in runs.items()}
    turning = np.abs(steer[1.0]) > 0.02
    assert turning.sum() > 20
    assert np.median(np.abs(steer[2.0][turning]) / np.abs(steer[1.0][turning])) > 1.5  # the steer the closed loop gives
    older = {key: value for key, value in InputSpec().to_dict().items() if key != "steer_gain"}
    assert InputSpec.from_checkpoint_extra({INPUT_SPEC_KEY: older}, "old.pt").steer_gain == 1.0


def test_history_dropout_zeroes_the_controls_of_a_seeded_share_of_samples(data) -> None:
    batch = collate([data.samples[i] for i in range(0, len(data.samples), 4)])
    torch.manual_seed(0)
    dropped = drop_history_controls(batch, 0.5)
    torch.manual_seed(0)
    assert torch.equal(drop_history_controls(batch, 0.5)["history"], dropped["history"])
    controls, kept = [1, 2], [0, 3, 4]  # steer, throttle; theta, dx, dy
    assert torch.equal(dropped["history"][:, :, kept], batch["history"][:, :, kept])
    assert torch.equal(dropped["waypoints"], batch["waypoints"]) and torch.equal(dropped["image"], batch["image"])
    had_controls = (batch["history"][:, :, controls] != 0).any(dim=(1, 2))
    zeroed = had_controls & (dropped["history"][:, :, controls] == 0).all(dim=(1, 2))
    assert had_controls.sum() > 60 and 0.3 < zeroed.sum() / had_controls.sum() < 0.7
    assert drop_history_controls(batch, 0.0) is batch
    with pytest.raises(ValueError, match="history_dropout must be in"):
        TrainRecipe(history_dropout=1.0)


def test_occupancy_labels_mark_the_recorded_actors(recorded, data) -> None:
    episode = read_episode(recorded[0] / "town02-000.mcap")
    lidar, bev = episode.rig.lidar, episode.rig.bev
    checked = 0
    for frame in range(len(episode)):
        s = episode.states[frame]
        centres = to_ego_frame(episode.actor_boxes[frame][:, :2], s[COLUMNS["x_m"]], s[COLUMNS["y_m"]],
                               s[COLUMNS["heading_rad"]]) - (lidar.mount_x_m, lidar.mount_y_m)
        cells = np.floor(np.column_stack([bev.forward_m - centres[:, 0], bev.half_width_m - centres[:, 1]])
                         * bev.pixels_per_m / 4).astype(int)  # 1 m cells on the lite BEV
        inside = (cells >= 0).all(axis=1) & (cells < 32).all(axis=1)
        near = (cells >= -7).all(axis=1) & (cells < 39).all(axis=1)  # may reach into the grid (a 12 m bus: 6 m)
        grid = episode.occupancy(frame)
        assert grid[cells[inside, 0], cells[inside, 1]].all()  # every actor's centre cell is occupied ...
        length_m, width_m = episode.actor_boxes[frame][near, 3], episode.actor_boxes[frame][near, 4]
        assert grid.sum() <= np.sum((np.ceil(length_m) + 2) * (np.ceil(width_m) + 2))  # ... and little else
        checked += int(inside.sum())
    assert checked > 20
    sample_frame = int(data.samples.frames[100])
    assert torch.equal(data.samples[100]["occupancy"][0], torch.from_numpy(episode.occupancy(sample_frame)).float())


def test_light_hazard_labels_mark_lights_to_stop_for_just_ahead(recorded, data) -> None:
    cases = [("r", 10.0, 8.0, True), ("r", 25.0, 8.0, False), ("r", -2.0, 3.0, False), ("u", 1.0, 0.0, True),
             ("G", 5.0, 5.0, False), ("y", 15.0, 8.0, True), ("y", 3.0, 8.0, False), ("", np.nan, 5.0, False)]
    states = np.zeros((len(cases), len(COLUMNS)))
    states[:, COLUMNS["speed_mps"]] = [speed for _, _, speed, _ in cases]
    hazard = light_hazards(states, tuple(c[0] for c in cases), np.array([c[1] for c in cases]))
    assert hazard.tolist() == [expected for *_, expected in cases]  # a yellow only if stoppable at 3.5 m/s²
    episodes = [read_episode(path) for path in sorted(recorded[0].glob("*.mcap"))]
    labels = np.concatenate([light_hazards(e.states, e.light_states, e.light_distances_m) for e in episodes])
    rows = range(0, len(data.samples), 7)
    assert [data.samples[i]["light_hazard"].item() for i in rows] == [float(labels[data.samples.frames[i]]) for i in rows]
    greens = light_greens_near(("G", "g", "G", "G", "r"), np.array([5.0, 19.0, 25.0, np.nan, 5.0]))
    assert greens.tolist() == [True, True, False, False, False]
    greens = np.concatenate([light_greens_near(e.light_states, e.light_distances_m) for e in episodes])
    assert [data.samples[i]["light_green"].item() for i in rows] == [float(greens[data.samples.frames[i]]) for i in rows]


def test_path_labels_lie_a_metre_apart_along_the_recorded_track(recorded) -> None:
    paths = open_training_data(recorded[0], model_config("lite", num_path_points=8), history_controls="controller",
                               target_rule=SPEC.target_rule)
    samples = paths.samples
    labels = np.stack([samples[i]["path"].numpy() for i in range(0, len(samples), 10)])
    known = np.isfinite(labels).all(axis=(1, 2))
    assert known.mean() > 0.5 and np.isnan(labels[~known]).all()  # a label is known whole or not at all
    for i in range(0, len(samples), 10):
        frame, path = samples.frames[i], samples[i]["path"].numpy()
        if not np.isfinite(path).all():
            continue
        episode = int(np.searchsorted(samples.starts, frame, side="right")) - 1
        ahead = samples.states[frame:samples.starts[episode + 1]]
        track = to_ego_frame(ahead[:, [COLUMNS["x_m"], COLUMNS["y_m"]]], *ahead[0, [COLUMNS["x_m"], COLUMNS["y_m"],
                                                                                   COLUMNS["heading_rad"]]])
        steps_m = np.linalg.norm(np.diff(np.vstack([[0.0, 0.0], path]), axis=0), axis=1)
        assert np.all((steps_m > 0.97) & (steps_m < 1.0 + 1e-4))  # chords of 1 m of track
        assert np.linalg.norm(track[:, None] - path[None], axis=2).min(axis=0).max() < 0.5  # on the track
    end = samples.starts[1] - 1  # the first episode's last frame: no track ahead
    assert not samples.path_known[end] and not samples.path_known[samples.starts[0]: samples.starts[1]].all()
    steer = samples.states[samples.frames + 1, COLUMNS["steer"]]  # the controller's, steering along the path
    assert np.isfinite(steer).all() and np.abs(steer).max() <= 1.0


def test_training_samples_follow_the_contract(data) -> None:
    batch = collate([data.samples[i] for i in (0, 50, 100)])
    config = model_config("lite")
    assert batch["image"].shape == (3, 3, *config.image_hw) and 0 <= batch["image"].min() <= batch["image"].max() <= 1
    assert batch["bev"].shape == (3, config.bev_channels, *config.bev_hw)
    assert batch["history"].shape == (3, config.history_len, 5) and batch["waypoints"].shape == (3, 4, 2)
    assert batch["waypoints"][-1, -1, 0] > 5.0  # under way: 2 s ahead lies metres forward
    with pytest.raises(ValueError, match="lack 'waypoints'"):
        collate([{key: value for key, value in data.samples[0].items() if key != "waypoints"}])


def test_validation_split_holds_out_whole_episodes() -> None:
    episodes = [f"e{i // 7}" for i in range(70)]  # 10 episodes of 7 samples
    train_rows, val_rows = split_by_episode(episodes, 0.2, seed=3)
    assert len(val_rows) == 14 and len(train_rows) == 56
    assert not {episodes[i] for i in train_rows} & {episodes[i] for i in val_rows}
    assert np.array_equal(split_by_episode(episodes, 0.2, seed=3)[1], val_rows)
    assert not np.array_equal(split_by_episode(episodes, 0.2, seed=4)[1], val_rows)
    with pytest.raises(ValueError, match="at least 2 episodes"):
        split_by_episode(["only"] * 5, 0.2, seed=0)


def test_eventful_frames_are_those_that_slow_start_or_turn_and_weigh_more_in_an_epoch() -> None:
    states = np.zeros((40, 11))
    states[:, 4] = 8.0
    states[10:, 4] = 2.0  # slows down at row 10
    states[30:, 3] = 0.5  # turns at row 30 (about 29 degrees)
    eventful = eventful_frames(states, np.arange(20), horizon_rows=20)
    assert eventful.tolist() == [True] * 20 and not eventful_frames(states, np.array([10]), 19).any()
    flags = np.arange(1000) % 5 == 0  # a fifth eventful
    rows = np.arange(1000)
    shuffled = epoch_order(rows, flags, 0.0, seed=3)
    assert sorted(shuffled.tolist()) == rows.tolist() and shuffled.tolist() == epoch_order(rows, flags, 0.0, 3).tolist()
    weighted = epoch_order(rows, flags, 3.0, seed=3)
    assert len(weighted) == 1000 and weighted.tolist() == epoch_order(rows, flags, 3.0, 3).tolist()
    assert 0.4 < flags[weighted].mean() < 0.6  # 0.2 * 4 / (0.2 * 4 + 0.8) = 0.5


def test_learning_rate_warms_up_then_follows_a_cosine() -> None:
    factors = [lr_factor(step, total_steps=100, warmup_steps=10, final_fraction=0.1) for step in range(100)]
    assert factors[0] == pytest.approx(0.1) and factors[9] == pytest.approx(1.0)
    assert factors[10] == pytest.approx(1.0) and factors[55] == pytest.approx(0.55)
    assert all(a >= b for a, b in zip(factors[10:], factors[11:])) and factors[-1] > 0.1
    assert lr_factor(100, 100, 10, 0.1) == pytest.approx(0.1)


def test_training_overfits_a_tiny_real_dataset(data, tmp_path) -> None:
    """4 frames, one full batch per epoch: the fit ends far better than any constant trajectory could."""
    small = tiny(data, per_episode=4)
    settings = plain(epochs=24, batch_size=4, lr=2e-3, final_lr_fraction=1.0, val_fraction=0.5, seed=0,
                     model_overrides={"dropout": 0.0})
    result = train(small, tmp_path, settings, threads=1, quiet=True)
    held_out = load_checkpoint(result.last_path)[2]["dataset"]["val_episodes"]
    waypoints = torch.stack([small.samples[i]["waypoints"] for i, e in enumerate(small.episodes) if e not in held_out])
    best_constant_l1 = (waypoints - waypoints.median(dim=0).values).abs().mean().item()
    assert result.history[0]["train_l1"] > 2.0
    assert result.history[-1]["train_l1"] < 0.4 * best_constant_l1
    assert all(np.isfinite(row["val_ade_m"]) and row["train_tg"] < 1.0 for row in result.history)


def test_checkpoints_carry_config_inputs_dataset_and_revision(data, tmp_path) -> None:
    small = tiny(data, per_episode=4)
    result = train(small, tmp_path, plain(epochs=2, batch_size=4, val_fraction=0.5, variant="transfuser"),
                   threads=1, quiet=True)
    for path in (result.best_path, result.last_path):
        model, config, extra = load_checkpoint(path)
        assert config == model_config("lite", "transfuser") and model.temporal is None
        assert extra["dataset"]["manifest_hash"] == data.manifest_hash == data.samples.content_hash
        assert InputSpec.from_checkpoint_extra(extra, str(path)) == data.inputs
        assert extra["settings"]["variant"] == "transfuser" and len(extra["code_revision"]) >= 7
    best_epoch = min(result.history, key=lambda row: row["val_ade_m"])["epoch"]
    best_extra = load_checkpoint(result.best_path)[2]
    assert best_extra["epoch"] == best_epoch and "training_state" not in best_extra
    with open(tmp_path / "train_log.csv", newline="") as file:
        rows = list(csv.DictReader(file))
    assert [int(row["epoch"]) for row in rows] == [1, 2]
    assert float(rows[-1]["val_ade_m"]) == pytest.approx(result.history[-1]["val_ade_m"], rel=1e-5)
    assert (tmp_path / "loss_curve.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_resume_continues_exactly_as_an_uninterrupted_run(data, tmp_path) -> None:
    small = tiny(data, per_episode=4)
    settings = plain(epochs=2, batch_size=2, val_fraction=0.5, seed=5)
    whole = train(small, tmp_path / "whole", settings, threads=1, quiet=True)
    train(small, tmp_path / "parts", settings, threads=1, stop_after=1, quiet=True)
    assert load_checkpoint(tmp_path / "parts" / "last.pt")[2]["epoch"] == 1
    resumed = train(small, tmp_path / "parts", settings, resume=True, threads=1, quiet=True)
    timing = ("train_samples_per_s", "epoch_s")
    assert [{k: v for k, v in row.items() if k not in timing} for row in resumed.history] == \
           [{k: v for k, v in row.items() if k not in timing} for row in whole.history]
    whole_weights = load_checkpoint(whole.last_path)[0].state_dict()
    resumed_weights = load_checkpoint(resumed.last_path)[0].state_dict()
    assert all(torch.equal(whole_weights[name], resumed_weights[name]) for name in whole_weights)

    with pytest.raises(CheckpointError, match="settings differ"):
        train(small, tmp_path / "parts", plain(epochs=2, batch_size=2, val_fraction=0.5, seed=6),
              resume=True, threads=1, quiet=True)
    with pytest.raises(CheckpointError, match="not found"):
        train(small, tmp_path / "nothing", settings, resume=True, threads=1, quiet=True)


def test_fine_tuning_starts_from_the_given_weights(data, tmp_path) -> None:
    small = tiny(data, per_episode=4)
    settings = plain(epochs=3, batch_size=4, lr=2e-3, val_fraction=0.5, seed=0)
    first = train(small, tmp_path / "first", settings, threads=1, quiet=True)
    tuned = train(small, tmp_path / "tuned", plain(epochs=1, batch_size=4, lr=1e-9, val_fraction=0.5,
                                                   seed=0, init_from=str(first.last_path)),
                  threads=1, quiet=True)
    start, tuned_model = load_checkpoint(first.last_path)[0].state_dict(), load_checkpoint(tuned.last_path)[0]
    assert all(torch.allclose(start[name], value, atol=1e-6) for name, value in tuned_model.named_parameters())
    assert load_checkpoint(tuned.last_path)[2]["settings"]["init_from"] == str(first.last_path)
    with pytest.raises(CheckpointError, match="network differs"):
        train(small, tmp_path / "other", plain(epochs=1, batch_size=4, val_fraction=0.5, variant="transfuser",
                                               init_from=str(first.last_path)), threads=1, quiet=True)


def test_the_light_head_alone_can_be_fine_tuned_with_every_other_weight_kept(data, tmp_path) -> None:
    small = tiny(data, per_episode=4)
    first = train(small, tmp_path / "first", plain(epochs=1, batch_size=4, val_fraction=0.5, light_weight=1.0),
                  threads=1, quiet=True)
    tuned = train(small, tmp_path / "tuned", plain(epochs=2, batch_size=4, lr=1e-2, val_fraction=0.5, light_weight=1.0,
                                                   init_from=str(first.last_path), light_head_only=True),
                  threads=1, quiet=True)
    start, after = load_checkpoint(first.last_path)[0].state_dict(), load_checkpoint(tuned.last_path)[0].state_dict()
    changed = {name for name in start if not torch.equal(start[name], after[name])}
    assert changed and all(name.startswith("perception.light_head.") for name in changed)  # BatchNorm stats too
    best_epoch = min(tuned.history, key=lambda row: row["val_light"])["epoch"]
    assert load_checkpoint(tuned.best_path)[2]["epoch"] == best_epoch
    with pytest.raises(ValueError, match="needs init_from"):
        TrainRecipe(light_head_only=True)


def test_bad_training_input_is_a_clear_error(data, tmp_path) -> None:
    small = tiny(data, per_episode=4)
    with pytest.raises(ValueError, match="do not fill one batch"):
        train(small, tmp_path, plain(batch_size=64, val_fraction=0.5), threads=1, quiet=True)
    paper = TrainingData(small.samples, small.episodes, small.manifest_hash, InputSpec(sensor_preset="paper"))
    with pytest.raises(ValueError, match="sensor preset 'paper'"):
        train(paper, tmp_path, plain(val_fraction=0.5), threads=1, quiet=True)
    with pytest.raises(ValueError, match="unknown model preset"):
        train(small, tmp_path, plain(preset="huge", val_fraction=0.5), threads=1, quiet=True)
    with pytest.raises(ValueError, match="no .mcap episodes"):
        train_folder(tmp_path, tmp_path / "out", quiet=True)


def test_pipeline_goes_from_an_empty_folder_to_an_installed_checkpoint(tmp_path: Path) -> None:
    import subprocess
    import sys

    done = subprocess.run([sys.executable, "-m", "metdrive_sumo.cli", "pipeline", "--out", "run", "--nets", "town02",
                           "--routes", "2", "--route-length", "100", "--epochs", "1", "--threads", "1", "--dagger-rounds", "1",
                           "--viewpoint-shift", "0.5", "--install", "ck/tiny.pt"], cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    assert sorted(p.name for p in (tmp_path / "run" / "episodes").glob("*.mcap")) == [
        "dagger-s1000-town02-000.mcap", "dagger-s1000-town02-001.mcap", "town02-000.mcap", "town02-001.mcap"]
    assert read_episode(tmp_path / "run" / "episodes" / "dagger-s1000-town02-000.mcap").perturbed.any()
    assert (tmp_path / "run" / "metdrive" / "train_log.csv").is_file()
    assert (tmp_path / "run" / "metdrive-dagger1" / "train_log.csv").is_file()
    assert sorted(p.name for p in (tmp_path / "ck").iterdir()) == ["tiny.pt"]
    installed = MetDriveAgent(tmp_path / "ck" / "tiny.pt")
    assert installed.config.variant == "metdrive" and installed.spec.history_controls == "controller"
    assert load_checkpoint(tmp_path / "ck" / "tiny.pt")[2]["settings"]["viewpoint_shift"] == 0.5
