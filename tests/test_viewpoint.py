"""Viewpoint augmentation against the renderer itself: a recorded view, re-viewed from a shifted pose,
looks like what the camera and LiDAR render from that pose; labels leave from it and rejoin the path."""

from __future__ import annotations

import numpy as np
import pytest
import sumolib
import torch

from metdrive_sumo.sensors import RigConfig, SensorRig, TownGeometry
from metdrive_sumo.training.recipe import TrainRecipe
from metdrive_sumo.training.viewpoint import ViewpointShift, shift_viewpoints, to_pose_frame, view_from
from metdrive_sumo.types import ActorKind, Actors, EgoState, Snapshot
from metdrive_sumo.world.towns import resolve_net

RIG = RigConfig.preset("lite")
pytestmark = pytest.mark.usefixtures("one_torch_thread")


@pytest.fixture(scope="module")
def scene() -> tuple[SensorRig, np.ndarray, float, Actors]:
    """The lite rig on town02, a pose 20 m into the longest straight lane and two cars ahead on it."""
    path = resolve_net("town02")
    net = sumolib.net.readNet(str(path), withInternal=True, withPedestrianConnections=True)
    lanes = [lane for edge in net.getEdges() for lane in edge.getLanes() if lane.allows("passenger")]
    shape = np.array(max(lanes, key=lambda lane: np.linalg.norm(np.diff(lane.getShape()[:2], axis=0))).getShape())
    direction = (shape[1] - shape[0]) / np.linalg.norm(shape[1] - shape[0])
    heading = float(np.arctan2(direction[1], direction[0]))
    start = shape[0] + 20 * direction
    cars = [start + 12 * direction, start + 25 * direction + 3 * np.array([-direction[1], direction[0]])]
    actors = Actors(ids=("a", "b"), kind=np.full(2, int(ActorKind.VEHICLE), np.int8), xy_m=np.array(cars),
                    heading_rad=np.full(2, heading), length_m=np.full(2, 4.5), width_m=np.full(2, 1.9),
                    height_m=np.full(2, 1.5), speed_mps=np.zeros(2), color_rgb=np.array([[200, 30, 30], [30, 40, 200]],
                                                                                         np.uint8))
    return SensorRig(RIG, TownGeometry.from_net(path)), start, heading, actors


def observe(scene, lateral_m: float, yaw_rad: float) -> dict[str, torch.Tensor]:
    """A one-sample batch of what the rig sees from the pose (lateral_m, yaw_rad) of the scene's ego."""
    rig, start, heading, actors = scene
    xy = start + lateral_m * np.array([-np.sin(heading), np.cos(heading)])
    snapshot = Snapshot(0.0, EgoState(float(xy[0]), float(xy[1]), heading + yaw_rad, 0.0), actors, {})
    target = start + 20 * np.array([np.cos(heading), np.sin(heading)])
    frame = rig.observe(snapshot, target_world_xy_m=target)
    return {"image": torch.from_numpy(frame.rgb.copy()).permute(2, 0, 1).float()[None] / 255,
            "bev": torch.from_numpy(frame.bev)[None], "waypoints": torch.zeros(1, 4, 2),
            "target_point": torch.zeros(1, 2)}


@pytest.mark.parametrize("lateral_m, yaw_deg", [(1.0, 0.0), (-1.0, 0.0), (0.0, 5.0), (0.8, -4.0)])
def test_a_shifted_view_looks_like_the_render_from_the_shifted_pose(scene, lateral_m: float, yaw_deg: float) -> None:
    yaw_rad = float(np.radians(yaw_deg))
    recorded, truth = observe(scene, 0.0, 0.0), observe(scene, lateral_m, yaw_rad)
    shifted = view_from(recorded, torch.tensor([lateral_m]), torch.tensor([yaw_rad]), RIG, rejoin_m=10.0)
    ground = slice(RIG.camera.height_px // 2, None)
    before = (recorded["image"] - truth["image"])[..., ground, :].abs().mean()
    after = (shifted["image"] - truth["image"])[..., ground, :].abs().mean()
    assert after < 0.3 * before
    obstacles_and_target = slice(1, None)  # the ground channel's rings stay around the sensor: kept as recorded
    bev_before = (recorded["bev"] - truth["bev"])[:, obstacles_and_target].abs().sum()
    bev_after = (shifted["bev"] - truth["bev"])[:, obstacles_and_target].abs().sum()
    assert bev_after < 0.5 * bev_before
    assert torch.equal(shifted["bev"][:, 0], recorded["bev"][:, 0])


def test_labels_leave_from_the_new_pose_and_rejoin_the_recorded_path() -> None:
    cruising = torch.tensor([[[4.0, 0.0], [8.0, 0.0], [12.0, 0.0], [16.0, 0.0]]])  # 8 m/s, 0.5 s apart
    batch = {"image": torch.rand(2, 3, 96, 320), "bev": torch.rand(2, 3, 128, 128),
             "waypoints": torch.cat([cruising, torch.zeros(1, 4, 2)]), "target_point": torch.tensor([[30.0, 0.0]] * 2),
             "history": torch.zeros(2, 8, 5)}
    lateral, yaw = torch.tensor([1.0, 1.0]), torch.tensor([0.1, 0.1])
    shifted = view_from(batch, lateral, yaw, RIG, rejoin_m=10.0)
    moving, standing = shifted["waypoints"]
    back = to_pose_frame(moving[None], *(-value for value in (torch.tensor([0.0]), yaw[:1])))[0]  # undo the yaw
    back[:, 1] += 1.0  # and the shift: back in the recorded ego frame
    assert torch.allclose(back[:, 1], torch.tensor([0.6, 0.2, 0.0, 0.0]), atol=1e-5)  # 1 m pulled 10 m back
    assert torch.allclose(back[:, 0], cruising[0, :, 0], atol=1e-5)
    assert torch.allclose(standing, torch.zeros(4, 2), atol=1e-6)  # standing still stays standing still
    assert torch.allclose(shifted["target_point"][0], to_pose_frame(torch.tensor([[[30.0, 0.0]]]), lateral[:1],
                                                                    yaw[:1])[0, 0])
    assert torch.allclose(shifted["history"][:, :-1, 0], torch.full((2, 7), -0.1)) and (shifted["history"][:, -1, 0] == 0).all()
    unshifted = view_from(batch, torch.zeros(2), torch.zeros(2), RIG, rejoin_m=10.0)
    for key in batch:
        assert torch.allclose(unshifted[key], batch[key], atol=1e-4), key


def test_a_seeded_share_of_the_batch_is_shifted() -> None:
    batch = {"image": torch.rand(64, 3, 96, 320), "bev": torch.rand(64, 3, 128, 128),
             "waypoints": torch.rand(64, 4, 2) * 10, "target_point": torch.rand(64, 2) * 30}
    shift = ViewpointShift(probability=0.5)
    torch.manual_seed(0)
    first = shift_viewpoints(batch, RIG, shift)
    torch.manual_seed(0)
    assert all(torch.equal(first[key], value) for key, value in shift_viewpoints(batch, RIG, shift).items())
    changed = (first["waypoints"] != batch["waypoints"]).any(dim=(1, 2))
    assert 20 <= changed.sum() <= 44
    assert torch.equal(first["image"][~changed], batch["image"][~changed])
    assert shift_viewpoints(batch, RIG, ViewpointShift()) is batch
    with pytest.raises(ValueError, match="viewpoint shift probability"):
        TrainRecipe(viewpoint_shift=1.5)
