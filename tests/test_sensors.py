"""Sensor synthesizer on real SUMO nets: geometry from sumolib, camera, LiDAR and BEV on hand-built snapshots."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import sumolib

from metdrive_sumo.sensors import (
    BevConfig, Camera, CameraConfig, Lidar, LidarConfig, RigConfig, SensorRig, TownGeometry, lidar_to_bev,
)
from metdrive_sumo.sensors.bev import box_occupancy
from metdrive_sumo.sensors.camera import clip_near_plane, lamp_quads_m, lamps_lit
from metdrive_sumo.sensors.geometry import GeometryError
from metdrive_sumo.types import Actors, ActorKind, EgoState, Snapshot
from metdrive_sumo.world.towns import resolve_net

RED, BLUE = (220, 20, 20), (20, 40, 220)


@pytest.fixture(scope="module")
def town02() -> tuple[sumolib.net.Net, TownGeometry]:
    path = resolve_net("town02")
    net = sumolib.net.readNet(str(path), withInternal=True, withPedestrianConnections=True)
    return net, TownGeometry.from_net(path)


@pytest.fixture(scope="module")
def approach(town02: tuple[sumolib.net.Net, TownGeometry]) -> dict:
    """The longest signalized incoming lane: its end (stop line), direction and head index."""
    net, geometry = town02
    heads = geometry.heads
    lengths = [net.getLane(lane).getLength() for lane in heads.lane_ids]
    head = int(np.argmax(lengths))
    shape = np.array(net.getLane(heads.lane_ids[head]).getShape())
    direction = (shape[-1] - shape[-2]) / np.linalg.norm(shape[-1] - shape[-2])
    heading = float(np.arctan2(direction[1], direction[0]))
    return {"head": head, "end": shape[-1], "direction": direction, "heading": heading, "length": max(lengths)}


def ego_before_stop_line(approach: dict, distance_m: float) -> EgoState:
    xy = approach["end"] - approach["direction"] * distance_m
    return EgoState(float(xy[0]), float(xy[1]), approach["heading"], 0.0)


def actors(rows: list[tuple[np.ndarray, float, float, float, float, ActorKind, tuple[int, int, int]]]) -> Actors:
    """Actors from (centre_xy, heading, length, width, height, kind, rgb) rows."""
    return Actors(
        ids=tuple(f"a{i}" for i in range(len(rows))),
        kind=np.array([r[5] for r in rows], np.int8),
        xy_m=np.array([r[0] for r in rows], dtype=np.float64).reshape(-1, 2),
        heading_rad=np.array([r[1] for r in rows], dtype=np.float64),
        length_m=np.array([r[2] for r in rows], dtype=np.float64),
        width_m=np.array([r[3] for r in rows], dtype=np.float64),
        height_m=np.array([r[4] for r in rows], dtype=np.float64),
        speed_mps=np.zeros(len(rows)),
        color_rgb=np.array([r[6] for r in rows], np.uint8).reshape(-1, 3),
    )


def car_ahead(ego: EgoState, distance_m: float, rgb: tuple[int, int, int], height_m: float = 1.5,
              length_m: float = 4.5) -> tuple:
    """An actor row of a car in the ego's lane, distance_m ahead of the ego centre, same heading."""
    centre = np.array([ego.x_m, ego.y_m]) + np.array([np.cos(ego.heading_rad), np.sin(ego.heading_rad)]) * distance_m
    return (centre, ego.heading_rad, length_m, 1.9, height_m, ActorKind.VEHICLE, rgb)


def snapshot(ego: EgoState, rows: list, tls_states: dict[str, str] | None = None) -> Snapshot:
    return Snapshot(0.0, ego, actors(rows) if rows else Actors.empty(), tls_states or {})


def dominant(pixel: np.ndarray, channel: int) -> bool:
    others = [int(pixel[c]) for c in range(3) if c != channel]
    return int(pixel[channel]) > 100 and int(pixel[channel]) > 2 * max(others)


def test_geometry_has_every_layer_and_one_head_per_signalized_lane(town02):
    net, geometry = town02
    layers = ("lanes", "junctions", "sidewalks", "crossings", "zebra_stripes", "solid_lines", "centre_lines",
              "stop_lines")
    for name in layers:
        assert len(getattr(geometry, name)) > 0, name
    assert len(geometry.dashed_lines) == 0  # town02 has one lane each way: no lane borders of one direction
    signalized = {
        c.getFromLane().getID()
        for e in net.getEdges() if e.getFunction() == ""
        for lane in e.getLanes() if lane.allows("passenger")
        for c in lane.getOutgoing() if c.getTLSID()
    }
    assert set(geometry.heads.lane_ids) == signalized
    links = {tls.getID(): {(lane.getID(), index) for lane, _, index in tls.getConnections()}
             for tls in net.getTrafficLights()}
    for tls_id, lane_id, link in zip(geometry.heads.tls_ids, geometry.heads.lane_ids, geometry.heads.link_index):
        assert (lane_id, int(link)) in links[tls_id]  # each head shows the signal of a link leaving its own lane
    poles = geometry.light_poles_boxes()
    assert poles.shape == (len(geometry.heads.pole_xy_m), 5) and np.all(poles[:, 3:] > 0)
    assert np.all(geometry.heads.z_m > 2.5)


def test_multi_lane_town_has_dashed_lane_borders():
    geometry = TownGeometry.from_net(resolve_net("town05"))
    assert len(geometry.dashed_lines) > 0 and len(geometry.centre_lines) > 0


def test_missing_net_is_a_clear_error(tmp_path):
    with pytest.raises(GeometryError, match="not found"):
        TownGeometry.from_net(tmp_path / "nope.net.xml")


def test_vehicle_ahead_is_drawn_where_project_puts_it(town02, approach):
    _, geometry = town02
    camera = Camera(CameraConfig(), geometry)
    ego = ego_before_stop_line(approach, 30.0)
    row = car_ahead(ego, 12.0, RED)
    image = camera.render(snapshot(ego, [row]))
    rear_centre = np.append(row[0] - approach["direction"] * row[2] / 2, row[4] / 2)
    u, v = camera.project(rear_centre[None], ego)[0]
    assert 0 <= u < image.shape[1] and 0 <= v < image.shape[0]
    assert dominant(image[int(v), int(u)], 0)
    empty = camera.render(snapshot(ego, []))
    assert not dominant(empty[int(v), int(u)], 0)
    assert image.dtype == np.uint8 and image.shape == (96, 320, 3)


def test_lidar_returns_of_vehicle_ahead_are_at_its_range(town02, approach):
    _, geometry = town02
    config = LidarConfig()
    ego = ego_before_stop_line(approach, 30.0)
    row = car_ahead(ego, 12.0, RED)
    points = Lidar(config, geometry).scan(snapshot(ego, [row]))
    assert points.dtype == np.float32 and points.shape[1] == 4
    ahead = points[(np.abs(points[:, 1]) < 0.2) & (points[:, 0] > 0) & (points[:, 2] > -2.3)]
    expected_m = 12.0 - row[2] / 2 - config.mount_x_m
    assert len(ahead) > 0
    assert abs(ahead[:, 0].min() - expected_m) < 0.2
    assert np.all(ahead[:, 2] <= row[4] - config.mount_z_m + 1e-3)


def test_nearer_vehicle_occludes_farther_one(town02, approach):
    _, geometry = town02
    camera, lidar = Camera(CameraConfig(), geometry), Lidar(LidarConfig(), geometry)
    ego = ego_before_stop_line(approach, 40.0)
    near, far = car_ahead(ego, 10.0, RED), car_ahead(ego, 25.0, BLUE, height_m=4.0, length_m=8.0)
    scene = snapshot(ego, [far, near])
    image = camera.render(scene)
    hidden = np.append(far[0] - approach["direction"] * far[2] / 2, 0.8)  # low on the far rear face
    u, v = camera.project(hidden[None], ego)[0]
    assert dominant(image[int(v), int(u)], 0)
    top = np.append(far[0] - approach["direction"] * far[2] / 2, 3.8)  # above the near car
    u, v = camera.project(top[None], ego)[0]
    assert dominant(image[int(v), int(u)], 2)
    points = lidar.scan(scene)
    ahead = points[(np.abs(points[:, 1]) < 0.5) & (points[:, 0] > 0) & (points[:, 2] > -2.3)]
    mount_x, mount_z = LidarConfig().mount_x_m, LidarConfig().mount_z_m
    near_rear, near_front = 10.0 - 4.5 / 2 - mount_x, 10.0 + 4.5 / 2 - mount_x
    assert abs(ahead[:, 0].min() - near_rear) < 0.2
    beyond = ahead[ahead[:, 0] > near_front + 0.5]
    assert len(beyond) > 0  # the taller truck is seen over the near car ...
    height_over_near_front = beyond[:, 2] * near_front / beyond[:, 0]  # each ray's height there
    assert np.all(height_over_near_front >= 1.5 - mount_z - 1e-3)  # ... by rays that pass above its roof


def test_light_head_shows_the_state_of_its_link(town02, approach):
    _, geometry = town02
    camera = Camera(CameraConfig(width_px=1024, height_px=256, range_m=100.0), geometry)
    ego = ego_before_stop_line(approach, 25.0)
    head = approach["head"]
    tls_id, link = geometry.heads.tls_ids[head], int(geometry.heads.link_index[head])
    centres = lamp_quads_m(geometry)[head].mean(axis=1)  # (3, 3) red, yellow, green
    pixels = camera.project(centres, ego)
    assert np.all(np.isfinite(pixels)) and np.all(pixels[:, 0] < 1024) and np.all(pixels[:, 1] >= 0)
    for letter, lit_lamp, channel in (("r", 0, 0), ("y", 1, None), ("G", 2, 1)):
        state = "O" * link + letter + "O" * 3
        image = camera.render(snapshot(ego, [], {tls_id: state}))
        lamp = image[int(pixels[lit_lamp, 1]), int(pixels[lit_lamp, 0])].astype(int)
        if channel is None:  # yellow: red and green high, blue low
            assert lamp[0] > 200 and lamp[1] > 150 and lamp[2] < 80
        else:
            assert dominant(lamp, channel)
        for other in {0, 1, 2} - {lit_lamp}:
            assert image[int(pixels[other, 1]), int(pixels[other, 0])].max() < 100
    assert lamps_lit("rGy", 1, 0.0) == (False, False, True) and lamps_lit("", 0, 0.0) == (False, False, False)
    # SUMO's "o" is off and blinking: a yellow that flashes; "O" is off and dark
    assert [lamps_lit("oO", 0, t_s)[1] for t_s in (0.0, 0.4, 0.5, 0.9, 1.2)] == [True, True, False, False, True]
    assert not any(lamps_lit("oO", 1, t_s)[1] for t_s in (0.0, 0.5))


def test_nothing_behind_the_camera_is_drawn(town02, approach):
    _, geometry = town02
    camera = Camera(CameraConfig(), geometry)
    ego = ego_before_stop_line(approach, 30.0)
    behind = [car_ahead(ego, -4.0, RED), car_ahead(ego, -15.0, BLUE, height_m=6.0)]
    assert np.array_equal(camera.render(snapshot(ego, behind)), camera.render(snapshot(ego, [])))
    back = np.array([[ego.x_m - 10 * np.cos(ego.heading_rad), ego.y_m - 10 * np.sin(ego.heading_rad), 1.0]])
    assert np.all(np.isnan(camera.project(back, ego)))
    alongside = car_ahead(ego, -1.5, RED)  # in the left lane, level with the camera: straddles the near plane
    left = np.array([-np.sin(ego.heading_rad), np.cos(ego.heading_rad)])
    image = camera.render(snapshot(ego, [(alongside[0] + 3.3 * left, *alongside[1:])]))
    red = (image[:, :, 0] > 100) & (image[:, :, 1] < 40) & (image[:, :, 2] < 40)
    assert red[:, :160].sum() > 200 and red[:, 160:].sum() == 0  # clipped to its front part, on the left


def test_near_plane_clipping_of_flat_polygons():
    near = 0.5
    front = np.array([[0, 0, 2.0], [1, 0, 2.0], [1, 1, 3.0]])
    straddling = np.array([[-1, 1, -1.0], [1, 1, -1.0], [1, 1, 3.0], [-1, 1, 3.0]])  # a floor quad under the camera
    behind = np.array([[0, 0, -1.0], [1, 0, -2.0], [1, 1, -1.0]])
    vertices, counts = clip_near_plane(np.concatenate([front, straddling, behind]), np.array([3, 4, 3]), near)
    assert counts.tolist() == [3, 4, 0]
    assert np.array_equal(vertices[:3], front)
    clipped = vertices[3:]
    assert np.all(clipped[:, 2] >= near - 1e-12)
    assert sorted(map(tuple, np.round(clipped, 9))) == [(-1, 1, 0.5), (-1, 1, 3), (1, 1, 0.5), (1, 1, 3)]


def test_box_occupancy_marks_the_cells_under_each_box_on_the_bev_extent():
    config = BevConfig(pixels_per_m=4.0)  # 32 m ahead, 16 m to each side: 32 x 32 cells of 1 m
    car_ahead = [10.0, -3.0, 0.0, 4.5, 1.8]  # 10 m ahead, 3 m to the right, same heading
    crossing = [20.0, 6.0, np.pi / 2, 4.0, 2.0]  # 20 m ahead, 6 m to the left, across
    behind = [-5.0, 0.0, 0.0, 4.5, 1.8]
    grid = box_occupancy(np.array([car_ahead, crossing, behind]), config)
    assert grid.shape == (32, 32) and grid.dtype == np.uint8
    assert grid[20:24, 19].all() and grid[18, 19] == 0 and grid[25, 19] == 0  # x 7.75..12.25 m: rows 20-23 and the outline's
    assert grid[12, 9:12].all() and grid[12, 5] == 0 and grid[12, 14] == 0  # across: 4 m along y
    assert grid[28:].sum() == 0 and grid.sum() < 40
    assert box_occupancy(np.zeros((0, 5)), config).sum() == 0


def test_bev_counts_match_the_points():
    config = BevConfig(pixels_per_m=4.0, target_channel=True)
    ground = np.array([[10.0, 5.0, -2.45, 0.2]] * 3)  # 3 ground points in one cell
    obstacle = np.array([[9.9, 4.9, -1.0, 0.6]] * 7)  # 7 obstacle points in the same cell: capped at 5
    outside = np.array([[-1.0, 0.0, -1.0, 0.5], [40.0, 0.0, -1.0, 0.5], [5.0, 17.0, -1.0, 0.5]])
    bev = lidar_to_bev(np.concatenate([ground, obstacle, outside]).astype(np.float32), config, np.array([20.0, -4.0]))
    assert bev.shape == (3, 128, 128) and bev.dtype == np.float32
    row, col = int((32 - 10.0) * 4), int((16 - 5.0) * 4)  # forward is up, left is left
    assert bev[0, row, col] == pytest.approx(3 / 5) and bev[1, row, col] == pytest.approx(1.0)
    assert bev[0].sum() == pytest.approx(3 / 5) and bev[1].sum() == pytest.approx(1.0)
    assert bev[2, int((32 - 20.0) * 4), int((16 + 4.0) * 4)] == 1.0 and bev[2].sum() > 50
    with pytest.raises(ValueError, match="target"):
        lidar_to_bev(ground, config)


def test_lidar_ground_ring_and_seeded_noise(town02, approach):
    _, geometry = town02
    ego = ego_before_stop_line(approach, 30.0)
    clean = Lidar(LidarConfig(), geometry).scan(snapshot(ego, []))
    on_ground = clean[clean[:, 2] < -2.4]
    assert np.allclose(on_ground[:, 2], -LidarConfig().mount_z_m, atol=1e-4)
    noisy = Lidar(LidarConfig(range_noise_std_m=0.05, dropout_probability=0.1), geometry)
    a = noisy.scan(snapshot(ego, []), np.random.default_rng(3))
    b = noisy.scan(snapshot(ego, []), np.random.default_rng(3))
    c = noisy.scan(snapshot(ego, []), np.random.default_rng(4))
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert 0.8 * len(clean) < len(a) < 0.97 * len(clean)
    with pytest.raises(ValueError, match="rng"):
        noisy.scan(snapshot(ego, []))


@pytest.mark.parametrize("preset", ["lite", "paper"])
def test_rig_presets_observe(town02, approach, preset):
    _, geometry = town02
    config = RigConfig.preset(preset)
    rig = SensorRig(config, geometry)
    ego = ego_before_stop_line(approach, 30.0)
    frame = rig.observe(snapshot(ego, [car_ahead(ego, 12.0, RED)]), target_world_xy_m=approach["end"])
    assert frame.rgb.shape == (config.camera.height_px, config.camera.width_px, 3)
    assert frame.bev.shape == config.bev.shape
    assert frame.bev[1].sum() > 0 and frame.bev[2].sum() > 0  # the car ahead, the target disc
    target = rig.world_to_lidar_xy(snapshot(ego, []), approach["end"][None])[0]
    assert target == pytest.approx([30.0 - config.lidar.mount_x_m, 0.0], abs=1e-6)


def test_bad_configs_raise_clear_errors():
    with pytest.raises(ValueError, match="hfov"):
        CameraConfig(hfov_deg=200.0)
    with pytest.raises(ValueError, match="channels"):
        LidarConfig(channels=0)
    with pytest.raises(ValueError, match="max_count"):
        BevConfig(max_count=0)
    with pytest.raises(ValueError, match="unknown sensor preset"):
        RigConfig.preset("huge")
    with pytest.raises(ValueError, match="at least 8x8 px"):
        dataclasses.replace(CameraConfig(), width_px=4)  # a config derived from a valid one is checked too


def test_light_and_pole_are_seen_from_the_stop_line(town02, approach):
    _, geometry = town02
    config = RigConfig.preset("paper")
    rig = SensorRig(config, geometry)
    ego = ego_before_stop_line(approach, 2.3)  # front bumper at the stop line
    head = approach["head"]
    pixels = rig.camera.project(lamp_quads_m(geometry)[head].reshape(-1, 3), ego)
    assert np.all(pixels >= 0) and np.all(pixels[:, 0] < 1024) and np.all(pixels[:, 1] < 256)
    pole = geometry.light_poles_boxes()[geometry.heads.pole_index[head]]
    points = rig.lidar.scan(snapshot(ego, []))
    c, s = np.cos(ego.heading_rad), np.sin(ego.heading_rad)
    sensor_xy = np.array([ego.x_m + c * config.lidar.mount_x_m, ego.y_m + s * config.lidar.mount_x_m])
    world = sensor_xy + points[:, :1] * [c, s] + points[:, 1:2] * [-s, c]
    on_pole = np.all(np.abs(world - pole[:2]) <= pole[3] / 2 + 0.01, axis=1)
    assert on_pole.sum() > 3 and np.all(points[on_pole, 2] > -config.lidar.mount_z_m)
