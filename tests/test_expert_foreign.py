"""The expert on nets the project did not author: each behaviour a foreign net broke, on a small net that reproduces it."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import libsumo
import numpy as np
import pytest

from metdrive_sumo.agents.expert import STEERABLE_RADIUS_M, ExpertAgent, curvature_per_m, steerable_path
from metdrive_sumo.evaluation.criteria import boxes_overlap
from metdrive_sumo.evaluation.runner import RouteJob, prepare, run_route
from metdrive_sumo.sensors.geometry import POLE_CLEARANCE_M, POLE_SIZE_M, TownGeometry, _clearance_m, _driving_segments
from metdrive_sumo.types import ActorKind, Actors, EgoState, Snapshot
from metdrive_sumo.world.sumo import read_net

BIN = Path(sys.executable).parent
FOREIGN = Path(__file__).parents[1] / "networks" / "foreign"


@pytest.fixture(scope="module")
def tight_corners(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A 2 x 2 grid of lights with 1 m corner radii and no sidewalks (as sumo-rl's grids): a right
    turn sweeps over the place past the stop line where a pole would stand."""
    path = tmp_path_factory.mktemp("nets") / "tight.net.xml"
    subprocess.run([BIN / "netgenerate", "--grid", "--grid.number", "2", "--grid.length", "100",
                    "--grid.attach-length", "50", "-L", "2", "--tls.guess", "true", "--no-turnarounds", "true",
                    "--default.junctions.radius", "1", "-o", str(path)], check=True, capture_output=True)
    return path


def test_light_poles_stand_clear_of_tight_right_turns(tight_corners: Path) -> None:
    net = read_net(tight_corners)
    segments = _driving_segments(net)
    poles = TownGeometry.from_sumolib(net).heads.pole_xy_m
    assert len(poles) == 16
    assert min(_clearance_m(pole, segments) for pole in poles) >= POLE_SIZE_M / 2 + POLE_CLEARANCE_M
    job = RouteJob(net=str(tight_corners), edges=("left1A1", "A1A0", "A0bottom0"), traffic="empty")
    record = run_route(job, ExpertAgent())  # two right turns at lights: it hit both poles before
    assert record.status == "Completed" and not record.infractions["collisions_layout"]


def test_a_pole_with_no_clear_place_behind_it_steps_away_from_the_road() -> None:
    """On Bologna's Pasubio scenario junction 9's lanes wrap around the corner of edge 56[1][1]: every
    place up to 9 m back along the approach lies inside a turning lane, and the expert turning right
    through :9_7_0 hit the pole that stayed there (DS 64.6 on this route)."""
    net_path = FOREIGN / "bologna-pasubio.net.xml"
    net = read_net(net_path)
    segments = _driving_segments(net)
    poles = TownGeometry.from_sumolib(net).heads.pole_xy_m
    assert min(_clearance_m(pole, segments) for pole in poles) >= POLE_SIZE_M / 2 + POLE_CLEARANCE_M
    job = RouteJob(net=str(net_path), edges=("56[1][1]", "70"), traffic="empty")
    record = run_route(job, ExpertAgent())
    assert record.status == "Completed" and not record.infractions["collisions_layout"]


def test_a_corner_tighter_than_the_ego_can_steer_is_taken_on_its_inside() -> None:
    """Bologna's Andrea Costa junction 47 bends route 58[0] -> 58[1] at about a 2 m radius; the ego
    turns no tighter than 4 m, swung wide onto the neighbouring edge 57[0] (5 m outside its route
    lanes, and in dense traffic into a car). The expert now steers along the route rounded off to
    a radius it can drive (`steerable_path`), which leaves a route without such corners as it is."""
    net_path = FOREIGN / "bologna-acosta.net.xml"
    job = RouteJob(net=str(net_path), edges=("58[0]", "58[1]"), traffic="empty")
    record = run_route(job, ExpertAgent())
    assert record.status == "Completed" and not record.infractions["outside_route_lanes"], record.infractions
    path = prepare(RouteJob(net="town02", seed=1)).route.points_xy_m
    assert np.array_equal(steerable_path(path), path)
    corner = prepare(job).route.points_xy_m
    assert 1 / curvature_per_m(steerable_path(corner)).max() >= STEERABLE_RADIUS_M > 1 / curvature_per_m(corner).max()


@pytest.fixture(scope="module")
def spider(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """netgenerate's spider with two rings of lights, as the suite's gen-spider: a ring road turns
    120 degrees into an arm at a 3 m radius, inside a 3.2 m lane with a sidewalk."""
    path = tmp_path_factory.mktemp("nets") / "spider.net.xml"
    subprocess.run([BIN / "netgenerate", "--spider", "--spider.arm-number", "6", "--spider.circle-number", "2",
                    "--spider.space-radius", "110", "--default.lanenumber", "1",
                    "--default-junction-type", "traffic_light", "--tls.guess", "true", "--sidewalks.guess", "true",
                    "--no-turnarounds", "true", "--junctions.corner-detail", "5", "-o", str(path)],
                   check=True, capture_output=True)
    return path


class _WaitingAtTheOppositeStopLine:
    """A car standing at the end of ``edge``'s driving lane all episode; ``touched`` says whether the ego's
    box ever overlapped that car's box grown by ``clearance_m`` on every side."""

    def __init__(self, edge: str, clearance_m: float) -> None:
        self.edge, self.clearance_m, self.touched = edge, clearance_m, False

    def on_start(self, job: RouteJob, world: object) -> None:
        length_m = libsumo.lane.getLength(f"{self.edge}_1")
        libsumo.route.add("waiting", [self.edge])
        libsumo.vehicle.add("waiting", "waiting", departLane="1", departPos=str(length_m - 0.1), departSpeed="0")
        libsumo.vehicle.setStop("waiting", self.edge, pos=length_m - 0.1, laneIndex=1, duration=3600)

    def on_step(self, snapshot: Snapshot, control: object, infractions: object) -> None:
        if "waiting" in snapshot.actors.ids:
            k, ego, actors = snapshot.actors.ids.index("waiting"), snapshot.ego, snapshot.actors
            grown = (*actors.xy_m[k], actors.heading_rad[k], actors.length_m[k] + 2 * self.clearance_m,
                     actors.width_m[k] + 2 * self.clearance_m)
            ego_box = np.array([ego.x_m, ego.y_m, ego.heading_rad, ego.length_m, ego.width_m])
            self.touched |= bool(boxes_overlap(ego_box, np.array(grown))[0])

    def on_end(self, record: object) -> None: ...


def test_the_exit_of_a_rounded_corner_passes_a_car_waiting_at_the_opposite_stop_line(spider: Path) -> None:
    """On gen-spider the expert hit cars standing at the opposite stop line as it left 120-degree right
    turns (routes 01 and 21): still turning at its tightest, its outer front corner swept past its
    lane's edge. It now holds the exit of a rounded corner on the lane's inside (0.06 m to spare
    here before, 0.40 m now)."""
    waiting = _WaitingAtTheOppositeStopLine("B1C1", clearance_m=0.3)
    record = run_route(RouteJob(net=str(spider), edges=("C2C1", "C1B1"), traffic="empty"), ExpertAgent(), [waiting])
    assert record.status == "Completed" and not record.infractions["collisions_vehicle"]
    assert not waiting.touched


def test_a_nose_just_past_the_entry_of_a_junction_still_yields_to_a_car_with_the_right_of_way() -> None:
    """On Bologna's Andrea Costa junction 7 (route 33 -> 10, a right turn into the main road) the expert
    braked to 2 m/s at the entry for a car coming along 212 at 15 m/s, then drove on as soon as its
    front was inside: crossing cars counted for nothing once it was "in the junction", and it was hit
    (bologna-acosta-23). It now commits only once its centre is inside."""
    context = prepare(RouteJob(net=str(FOREIGN / "bologna-acosta.net.xml"), edges=("33", "10"), traffic="empty"))
    route, expert = context.route, ExpertAgent()
    expert.reset(context.net, route)
    centre = next(i for i, lane in enumerate(route.lane_ids) if lane.startswith(":")) - 2  # the front is inside
    ego = EgoState(x_m=float(route.points_xy_m[centre, 0]), y_m=float(route.points_xy_m[centre, 1]),
                   heading_rad=float(route.heading_rad[centre]), speed_mps=2.2)
    shape = np.array(context.net.getLane("212_0").getShape()[-2:])
    direction = (shape[1] - shape[0]) / np.linalg.norm(shape[1] - shape[0])
    car = Actors(("car",), np.array([ActorKind.VEHICLE], np.int8), (shape[1] - 15.0 * direction)[None, :],
                 np.array([math.atan2(direction[1], direction[0])]), np.array([4.5]), np.array([1.8]), np.array([1.5]),
                 np.array([14.0]), np.zeros((1, 3), np.uint8))

    def acceleration(actors: Actors) -> float:
        return expert.acceleration(Snapshot(time_s=100.0, ego=ego, actors=actors, tls_states={}, route_index=centre,
                                            ego_lane_id=route.lane_ids[centre]))

    assert acceleration(Actors.empty()) > 0 > acceleration(car)
