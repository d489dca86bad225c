"""The METDrive network, its variants, the TG loss and checkpoints, on small synthetic inputs."""

from __future__ import annotations

from pathlib import Path

import pytest
import torch

from metdrive_sumo.model import (VARIANTS, CheckpointError, ModelConfig, build_model, load_checkpoint,
                                 model_config, save_checkpoint)
from metdrive_sumo.model.losses import temporal_guidance_loss

MAX_OVERFIT_STEPS = 100  # about 25 are needed; a step budget, not a wall-clock one
SMALL = {"image_hw": (32, 128), "bev_hw": (64, 64), "dropout": 0.0}  # lite layout, faster to test


pytestmark = pytest.mark.usefixtures("one_torch_thread")


def make_batch(config: ModelConfig, batch: int, seed: int = 0) -> dict[str, torch.Tensor]:
    generator = torch.Generator().manual_seed(seed)
    history = torch.rand(batch, config.history_len, 5, generator=generator) * 2 - 1
    target = torch.rand(batch, 2, generator=generator) * torch.tensor([20.0, 10.0]) + torch.tensor([5.0, -5.0])
    steps = torch.arange(1, config.num_waypoints + 1, dtype=torch.float32)[None, :, None]
    waypoints = steps * (target / target.norm(dim=1, keepdim=True))[:, None, :] * (1.0 + history[:, -1:, 2:3])
    return {
        "image": torch.rand(batch, 3, *config.image_hw, generator=generator),
        "bev": torch.rand(batch, config.bev_channels, *config.bev_hw, generator=generator),
        "history": history,
        "target_point": target,
        "speed_mps": torch.rand(batch, generator=generator) * 8,
        "waypoints": waypoints,
    }


@pytest.mark.parametrize("variant", VARIANTS)
def test_every_variant_builds_runs_and_has_its_losses(variant: str) -> None:
    torch.manual_seed(0)
    model = build_model("lite", variant, **SMALL)
    batch = make_batch(model.config, 2)
    output = model.eval()(batch)
    assert set(output) == {"waypoints"} and output["waypoints"].shape == (2, 4, 2)
    losses = model.train().loss(batch)
    assert set(losses) == {"loss", "l1", "tg", "occupancy", "light", "path"} and all(torch.isfinite(v) for v in losses.values())
    assert losses["occupancy"] == losses["light"] == 0  # no auxiliary heads unless asked
    assert model.perception.occupancy_head is None and model.perception.light_head is None
    assert (losses["tg"] > 0) == model.config.uses_tg_loss
    if model.config.has_temporal_branch:
        partials = model(batch, with_partials=True)
        assert {k: v.shape for k, v in partials.items()} == {k: (2, 4, 2) for k in
                                                            ("waypoints", "waypoints_recent", "waypoints_past")}
    else:
        assert model.temporal is None
        with pytest.raises(ValueError, match="no temporal branch"):
            model(batch, with_partials=True)


def test_full_prediction_is_the_same_with_or_without_partials() -> None:
    torch.manual_seed(0)
    model = build_model("lite", "metdrive", **SMALL).eval()
    batch = make_batch(model.config, 3)
    with torch.no_grad():
        torch.testing.assert_close(model(batch)["waypoints"], model(batch, with_partials=True)["waypoints"])


def test_every_parameter_of_both_branches_gets_a_gradient() -> None:
    torch.manual_seed(0)
    model = build_model("lite", "metdrive", use_speed=True, **SMALL).train()
    model.loss(make_batch(model.config, 2))["loss"].backward()
    no_grad = [name for name, p in model.named_parameters() if p.grad is None or not p.grad.abs().sum() > 0]
    assert no_grad == []
    assert any(n.startswith("temporal.") for n, _ in model.named_parameters())
    assert any(n.startswith("perception.fusions.") for n, _ in model.named_parameters())


def test_auxiliary_heads_train_the_perception_branch_and_leave_the_driving_output_alone() -> None:
    torch.manual_seed(0)
    model = build_model("lite", "metdrive", occupancy_weight=1.0, light_weight=0.5, **SMALL)
    batch = make_batch(model.config, 2)
    batch["occupancy"] = (torch.rand(2, 1, 16, 16, generator=torch.Generator().manual_seed(1)) > 0.9).float()
    batch["light_hazard"] = torch.tensor([0.0, 1.0])
    with torch.no_grad():
        plain, with_aux = model.eval()(batch), model(batch, with_aux=True)
    assert with_aux["occupancy_logits"].shape == (2, 1, 16, 16)  # the 64x64 BEV's extent, 4x coarser
    assert with_aux["light_logits"].shape == (2,)
    torch.testing.assert_close(plain["waypoints"], with_aux["waypoints"])
    losses = model.train().loss(batch)
    assert losses["occupancy"] > 0 and losses["light"] > 0
    torch.testing.assert_close(losses["loss"], losses["l1"] + losses["tg"] + losses["occupancy"] + 0.5 * losses["light"])
    losses["occupancy"].backward(retain_graph=True)
    assert model.perception.lidar_encoder.stem[0].weight.grad.abs().sum() > 0
    assert model.perception.fusions[-1].position.grad.abs().sum() > 0  # through the fusion too
    model.zero_grad()
    losses["light"].backward()
    assert model.perception.image_encoder.stem[0].weight.grad.abs().sum() > 0  # the camera sees the lights
    with pytest.raises(ValueError, match="no auxiliary heads"):
        build_model("lite", "metdrive", **SMALL)(batch, with_aux=True)


def test_standing_at_a_green_light_weighs_the_light_loss_and_keeps_the_network() -> None:
    torch.manual_seed(0)
    plain = build_model("lite", "metdrive", light_weight=1.0, **SMALL)
    weighted = build_model("lite", "metdrive", light_weight=1.0, light_standing_green_weight=9.0, **SMALL)
    assert weighted.config.same_network(plain.config) and weighted.config != plain.config
    weighted.load_state_dict(plain.state_dict())
    batch = make_batch(plain.config, 4)
    batch["light_hazard"] = torch.tensor([0.0, 0.0, 0.0, 1.0])
    batch["light_green"] = torch.tensor([1.0, 1.0, 0.0, 0.0])  # the first stands at green, the second drives by it
    batch["speed_mps"] = torch.tensor([0.0, 5.0, 0.0, 0.0])
    per_sample = [plain.eval().loss({k: v[i:i + 1] for k, v in batch.items()})["light"] for i in range(4)]
    expected = (9 * per_sample[0] + sum(per_sample[1:])) / 12
    torch.testing.assert_close(weighted.eval().loss(batch)["light"], expected)
    torch.testing.assert_close(plain.loss(batch)["light"], sum(per_sample) / 4)


@pytest.mark.parametrize("variant", ["metdrive", "transfuser"])
def test_a_path_head_learns_its_points_only_where_the_label_is_known(variant: str) -> None:
    torch.manual_seed(0)
    model = build_model("lite", variant, num_path_points=6, path_weight=0.5, **SMALL)
    batch = make_batch(model.config, 3)
    batch["path"] = torch.arange(1.0, 7.0)[None, :, None] * torch.tensor([1.0, 0.0]).expand(3, 6, 2)
    batch["path"][1] = float("nan")  # unknown: the episode ended first, or the expert was perturbed
    output = model.eval()(batch)
    assert output["path"].shape == (3, 6, 2)
    torch.testing.assert_close(output["waypoints"], model(batch, with_partials=model.config.uses_tg_loss)["waypoints"])
    losses = model.train().loss(batch)
    assert torch.isfinite(losses["loss"]) and losses["path"] > 0
    torch.testing.assert_close(losses["loss"], losses["l1"] + losses["tg"] + 0.5 * losses["path"])
    losses["path"].backward()
    assert model.path_decoder.output.weight.grad.abs().sum() > 0
    assert model.perception.image_encoder.stem[0].weight.grad.abs().sum() > 0
    assert model.decoder.output.weight.grad is None  # the waypoint decoder is the other head's
    batch["path"][:] = float("nan")
    assert model.loss(batch)["path"] == 0.0
    assert "path" not in build_model("lite", variant, **SMALL).eval()(batch)  # older checkpoints have no head
    with pytest.raises(ValueError, match="num_path_points"):
        model_config("lite", num_path_points=1)


def test_tg_loss_zero_when_halves_agree_and_positive_otherwise() -> None:
    full = torch.randn(3, 4, 2)
    recent, past = full.clone(), full.clone()
    recent[:, 2:] += 5.0  # outside the compared half: ignored
    past[:, :2] += 5.0
    assert temporal_guidance_loss(full, recent, past, 1.0, 0.5).item() == 0.0
    near, far = recent.clone(), past.clone()
    near[:, 0, 0] += 2.0  # squared distance 4 on one of 2 near waypoints
    assert temporal_guidance_loss(full, near, past, 1.0, 0.5).item() == pytest.approx(1.0 * 4 / 2)
    far[:, 3, 1] += 2.0
    assert temporal_guidance_loss(full, recent, far, 1.0, 0.5).item() == pytest.approx(0.5 * 4 / 2)


def test_tg_target_is_detached_by_default() -> None:
    full, partial = torch.randn(2, 4, 2, requires_grad=True), torch.zeros(2, 4, 2, requires_grad=True)
    temporal_guidance_loss(full, partial, partial, 1.0, 0.5).backward()
    assert full.grad is None and partial.grad.abs().sum() > 0
    temporal_guidance_loss(full, partial, partial, 1.0, 0.5, detach_full=False).backward()
    assert full.grad.abs().sum() > 0


@pytest.mark.parametrize("variant", ["metdrive", "metdrive-raw-angle", "metdrive-raw-vector"])
def test_masked_features_respect_the_time_split(variant: str) -> None:
    torch.manual_seed(0)
    model = build_model("lite", variant, **SMALL).eval()
    batch = make_batch(model.config, 2)
    half = model.config.history_len // 2
    changed_recent = {**batch, "history": batch["history"].clone()}
    changed_recent["history"][:, half:] += 0.7
    changed_past = {**batch, "history": batch["history"].clone()}
    changed_past["history"][:, :half] -= 0.7
    with torch.no_grad():
        base, new_recent, new_past = (model(b, with_partials=True) for b in (batch, changed_recent, changed_past))
    torch.testing.assert_close(new_recent["waypoints_past"], base["waypoints_past"], atol=1e-6, rtol=0)
    torch.testing.assert_close(new_past["waypoints_recent"], base["waypoints_recent"], atol=1e-6, rtol=0)
    for changed, key in ((new_recent, "waypoints_recent"), (new_past, "waypoints_past")):
        assert (changed[key] - base[key]).abs().max() > 1e-4
        assert (changed["waypoints"] - base["waypoints"]).abs().max() > 1e-4


def test_overfits_a_tiny_synthetic_dataset() -> None:
    torch.manual_seed(0)
    model = build_model("lite", "metdrive", **SMALL).train()
    batch = make_batch(model.config, 8, seed=1)
    optimizer = torch.optim.AdamW(model.parameters(), lr=3e-3)
    first = model.loss(batch)["l1"].item()
    for _ in range(MAX_OVERFIT_STEPS):
        losses = model.loss(batch)
        if losses["l1"].item() < 0.1:
            break
        optimizer.zero_grad()
        losses["loss"].backward()
        optimizer.step()
    assert first > 1.0 and losses["l1"].item() < 0.1


def test_config_round_trips_through_a_plain_dict(tmp_path: Path) -> None:
    config = model_config("paper", "metdrive-raw-vector", use_speed=True)
    plain = config.to_dict()
    assert all(isinstance(v, (int, float, str, bool, list)) for v in plain.values())
    torch.save(plain, tmp_path / "c.pt")
    assert ModelConfig.from_dict(torch.load(tmp_path / "c.pt", weights_only=True)) == config
    with pytest.raises(ValueError, match="unknown model config key"):
        config.replace(wdths=(1, 2, 3, 4))
    with pytest.raises(ValueError, match="unknown model variant"):
        build_model("lite", "metdrive-xl")
    with pytest.raises(ValueError, match="unknown model preset"):
        build_model("huge")
    with pytest.raises(ValueError, match="history_len"):
        model_config("lite", history_len=7)


def test_lite_image_feature_keeps_the_grid_and_older_checkpoints_keep_the_global_pool() -> None:
    lite = build_model("lite")
    assert lite.config.image_pool_hw == (3, 10)  # the 96x320 image's stride-32 grid, whole
    assert lite.perception.image_projection.in_features == 64 * 3 * 10
    before = {k: v for k, v in lite.config.to_dict().items() if k != "image_pool_hw"}  # a config from before image_pool_hw existed
    assert ModelConfig.from_dict(before).image_pool_hw == (1, 1)
    assert model_config("paper").image_pool_hw == (1, 1)  # TransFuser's global pool
    with pytest.raises(ValueError, match="image_pool_hw"):
        model_config("lite", image_pool_hw=(0, 10))


def test_bad_input_shape_is_a_clear_error() -> None:
    model = build_model("lite", "metdrive", **SMALL).eval()
    batch = make_batch(model.config, 1)
    with pytest.raises(ValueError, match="'image' has shape"):
        model({**batch, "image": torch.rand(1, 3, 64, 64)})
    with pytest.raises(ValueError, match="'history' is missing"):
        model({k: v for k, v in batch.items() if k != "history"})


def test_checkpoint_round_trip_gives_identical_outputs(tmp_path: Path) -> None:
    torch.manual_seed(0)
    model = build_model("lite", "metdrive-raw-angle", use_speed=True, **SMALL)
    batch = make_batch(model.config, 2)
    model.train().loss(batch)["loss"].backward()  # move BN statistics off their defaults
    path = tmp_path / "sub" / "model.pt"
    save_checkpoint(path, model, model.config, {"epoch": 3, "metrics": {"l1": [0.5, 0.25]}, "note": None})
    loaded, config, extra = load_checkpoint(path)
    assert config == model.config and extra == {"epoch": 3, "metrics": {"l1": [0.5, 0.25]}, "note": None}
    assert not loaded.training
    with torch.no_grad():
        assert torch.equal(loaded(batch)["waypoints"], model.eval()(batch)["waypoints"])
    assert [p.name for p in path.parent.iterdir()] == ["model.pt"]  # no temporary left behind


def test_bad_checkpoints_raise_checkpoint_error(tmp_path: Path) -> None:
    model = build_model("lite", "transfuser", **SMALL)
    good = tmp_path / "good.pt"
    save_checkpoint(good, model, model.config, {})
    with pytest.raises(CheckpointError, match="not found"):
        load_checkpoint(tmp_path / "missing.pt")
    truncated = tmp_path / "truncated.pt"
    truncated.write_bytes(good.read_bytes()[: good.stat().st_size // 2])
    with pytest.raises(CheckpointError, match="truncated or corrupt"):
        load_checkpoint(truncated)
    garbage = tmp_path / "garbage.pt"
    garbage.write_bytes(b"\x00not a checkpoint" * 100)
    with pytest.raises(CheckpointError, match="truncated or corrupt"):
        load_checkpoint(garbage)
    payload = torch.load(good, weights_only=True)
    for name, change in (("wider", {"widths": [32, 64, 128, 256]}), ("unknown", {"colour": "red"}),
                         ("variant", {"variant": "metdrive"})):
        torch.save({**payload, "config": {**payload["config"], **change}}, tmp_path / f"{name}.pt")
        with pytest.raises(CheckpointError, match="does not match its config"):
            load_checkpoint(tmp_path / f"{name}.pt")
    with pytest.raises(ValueError, match="plain types"):
        save_checkpoint(tmp_path / "x.pt", model, model.config, {"path": Path("x")})


@pytest.mark.parametrize("variant, aux", [("metdrive", {}), ("transfuser", {}),
                                          ("metdrive", {"occupancy_weight": 1.0, "light_weight": 1.0})])
@pytest.mark.parametrize("path_points", [0, 10])
def test_the_frozen_driver_predicts_what_the_network_does(variant: str, aux: dict[str, float], path_points: int) -> None:
    from metdrive_sumo.model.inference import FrozenDriver

    torch.manual_seed(0)
    model = build_model("lite", variant, num_path_points=path_points, **aux).eval()
    example = make_batch(model.config, 1)
    driver = FrozenDriver(model, example)
    for seed in (1, 2):  # inputs other than the traced ones
        inputs = make_batch(model.config, 1, seed)
        with torch.inference_mode():
            expected = model(inputs, with_aux=bool(aux))
        outputs = driver(inputs)
        path = {"path"} if path_points else set()
        assert set(outputs) == ({"waypoints", "occupancy", "light"} if aux else {"waypoints"}) | path
        assert outputs["waypoints"].shape == expected["waypoints"].shape
        assert torch.allclose(outputs["waypoints"], expected["waypoints"], atol=1e-5)
        if path_points:
            assert torch.allclose(outputs["path"], expected["path"], atol=1e-5)
        if aux:  # probabilities, not logits
            assert outputs["occupancy"].shape == (1, 1, 32, 32) and outputs["light"].shape == (1,)
            assert torch.allclose(outputs["occupancy"], torch.sigmoid(expected["occupancy_logits"]), atol=1e-5)
            assert torch.allclose(outputs["light"], torch.sigmoid(expected["light_logits"]), atol=1e-5)
    with pytest.raises(ValueError, match="traced"):
        driver(make_batch(model.config, 2))
