"""The closed loop on real SUMO: ego dynamics, traffic reacting to the ego, staged infractions, determinism."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import libsumo
import pytest

from metdrive_sumo.agents.expert import ExpertAgent
from metdrive_sumo.evaluation.runner import RouteJob, prepare, run_route
from metdrive_sumo.types import Control, EgoState, Snapshot
from metdrive_sumo.world.ego import BicycleModel, EgoParams
from metdrive_sumo.world.sumo import SumoWorld
from metdrive_sumo.world.traffic import Population, population_for


@dataclass
class ScriptedAgent:
    """Drives the expert's steering with a fixed pedal script, or a fixed control."""

    throttle: float = 0.0
    brake: float = 0.0
    steer: float | None = None  # None: follow the route
    hold_speed_mps: float | None = None  # throttle only below this speed
    name: str = "scripted"

    def reset(self, net, route) -> None:
        self._expert = ExpertAgent()
        self._expert.reset(net, route)

    def act(self, snapshot: Snapshot) -> Control:
        steer = self._expert.act(snapshot).steer if self.steer is None else self.steer
        if self.hold_speed_mps is not None and snapshot.ego.speed_mps > self.hold_speed_mps:
            return Control(steer=steer)
        return Control(steer=steer, throttle=self.throttle, brake=self.brake)


def test_bicycle_model_respects_its_limits() -> None:
    params = EgoParams()
    car = BicycleModel(EgoState(0.0, 0.0, 0.0, 0.0), params)
    for _ in range(20):  # 1 s of full throttle from rest
        state = car.step(Control(throttle=1.0), 0.05)
    assert 0.5 * params.max_accel_mps2 < state.speed_mps <= params.max_accel_mps2
    assert abs(state.y_m) < 1e-9 and state.x_m > 0
    for _ in range(2):  # steering follows at a bounded rate
        state = car.step(Control(steer=1.0, throttle=0.5), 0.05)
    assert state.steer_angle_rad == pytest.approx(2 * 0.05 * params.max_steer_rate_radps)
    for _ in range(200):  # full lock: a circle of the car's turning radius, turning left
        state = car.step(Control(steer=1.0, throttle=0.2), 0.05)
    assert state.steer_angle_rad == pytest.approx(params.max_steer_rad)
    for _ in range(100):
        state = car.step(Control(brake=1.0), 0.05)
    assert state.speed_mps == 0.0


def test_ego_turns_left_for_positive_steer() -> None:
    car = BicycleModel(EgoState(0.0, 0.0, 0.0, 5.0))
    for _ in range(20):
        state = car.step(Control(steer=0.5, throttle=0.3), 0.05)
    assert state.heading_rad > 0.1 and state.y_m > 0


def drive_then_stop(world: SumoWorld, context, route_index: int) -> Snapshot:
    """The expert drives to ``route_index``, then the ego brakes to a standstill."""
    expert = ExpertAgent()
    expert.reset(context.net, context.route)
    snapshot = world.snapshot
    while snapshot.route_index < route_index:
        snapshot = world.step(expert.act(snapshot))
    while snapshot.ego.speed_mps > 0.0:
        snapshot = world.step(Control(brake=1.0))
    return snapshot


def test_traffic_brakes_behind_a_stopped_ego() -> None:
    context = prepare(RouteJob(net="town02", seed=3, route_length_m=300.0))
    edge = context.route.edges[0]
    with SumoWorld(context.net_path, context.net, context.route, population_for(context.net, "empty"), 3) as world:
        snapshot = drive_then_stop(world, context, route_index=40)
        assert snapshot.ego_lane_id.startswith(edge)
        libsumo.route.add("probe_route", list(context.route.edges))
        libsumo.vehicle.add("probe", "probe_route", typeID="car_red", departPos="0", departSpeed="max",
                            departLane=snapshot.ego_lane_id.rsplit("_", 1)[1])
        gaps_m = []
        for _ in range(600):  # 30 s
            snapshot = world.step(Control(brake=1.0))
            if "probe" in snapshot.actors.ids:
                k = snapshot.actors.ids.index("probe")
                gaps_m.append(math.dist(snapshot.actors.xy_m[k], (snapshot.ego.x_m, snapshot.ego.y_m))
                              - (snapshot.ego.length_m + snapshot.actors.length_m[k]) / 2)
        probe_speed_mps = libsumo.vehicle.getSpeed("probe")
    assert gaps_m, "the probe vehicle never came near the ego"
    assert probe_speed_mps < 0.1  # it waits behind the ego
    assert 0.5 < gaps_m[-1] < 10.0 and min(gaps_m) > 0.0  # with a gap, never touching


def _run(agent, net: str = "town02", seed: int = 5, length_m: float = 400.0, traffic: str = "empty"):
    return run_route(RouteJob(net=net, seed=seed, route_length_m=length_m, traffic=traffic), agent)


def test_expert_drives_a_clean_route_in_dense_traffic() -> None:
    record = _run(ExpertAgent(), seed=2, length_m=500.0, traffic="dense")
    assert record.status == "Completed"
    assert record.scores.score_route == 100.0
    assert not record.infractions["red_light"] and not record.infractions["collisions_vehicle"]


def test_running_a_red_light_is_detected() -> None:
    record = _run(ScriptedAgent(throttle=0.5), seed=5, length_m=600.0)
    assert record.infractions["red_light"], record.infractions


def test_a_stopped_ego_gets_blocked() -> None:
    record = _run(ScriptedAgent(brake=1.0))
    assert record.status == "Failed - Agent got blocked"
    assert record.infractions["vehicle_blocked"] and record.duration_game_s == pytest.approx(180.0, abs=1.0)


def test_driving_off_the_route_is_a_deviation() -> None:
    record = _run(ScriptedAgent(throttle=0.4, steer=0.15))
    assert record.status == "Failed - Agent deviated from the route"
    assert record.infractions["route_dev"] and record.scores.score_route < 100.0


def test_a_slow_ego_times_out() -> None:
    record = _run(ScriptedAgent(throttle=0.4, hold_speed_mps=0.6), length_m=300.0)
    assert record.status == "Failed - Agent timed out"
    assert record.infractions["route_timeout"]


def test_hitting_a_stopped_car_is_a_vehicle_collision() -> None:
    context = prepare(RouteJob(net="town02", seed=3, route_length_m=300.0))

    class Obstacle:
        def on_start(self, job, world) -> None:
            libsumo.route.add("parked_route", list(context.route.edges))
            libsumo.vehicle.add("parked", "parked_route", typeID="car_blue", departPos="40", departSpeed="0",
                                departLane=str(world.snapshot.ego_lane_id.rsplit("_", 1)[1]))
            libsumo.vehicle.setSpeed("parked", 0.0)

        def on_step(self, snapshot, control, infractions) -> None: ...

        def on_end(self, record) -> None: ...

    record = run_route(RouteJob(net="town02", seed=3, route_length_m=300.0, traffic="empty"),
                       ScriptedAgent(throttle=0.4), [Obstacle()], context)
    assert any("id=parked" in text for text in record.infractions["collisions_vehicle"])


def test_the_same_seed_gives_the_same_record() -> None:
    first = _run(ExpertAgent(), seed=7, length_m=300.0, traffic="light")
    second = _run(ExpertAgent(), seed=7, length_m=300.0, traffic="light")
    assert first.scores == second.scores and first.infractions == second.infractions
    assert first.duration_game_s == second.duration_game_s


def test_dense_traffic_populates_the_town() -> None:
    context = prepare(RouteJob(net="town02", seed=1, route_length_m=300.0))
    population = population_for(context.net, "dense")
    assert population.vehicles >= 60 and population.pedestrians > 0
    with SumoWorld(context.net_path, context.net, context.route, population, 1) as world:
        for _ in range(200):
            world.step(Control(brake=1.0))
        assert libsumo.vehicle.getIDCount() - 1 >= 0.9 * population.vehicles
        assert libsumo.person.getIDCount() >= 0.9 * population.pedestrians
        kinds = {libsumo.vehicle.getTypeID(v) for v in libsumo.vehicle.getIDList()}
    assert len(kinds) >= 4  # several vehicle types


def test_population_grows_with_density() -> None:
    context = prepare(RouteJob(net="town05", seed=1, route_length_m=300.0))
    light, dense = population_for(context.net, "light"), population_for(context.net, "dense")
    assert dense.vehicles >= 150 and light.vehicles < dense.vehicles
    assert 0 < light.pedestrians < dense.pedestrians  # pedestrians grow with density too
    assert population_for(context.net, "empty") == Population(vehicles=0, pedestrians=0)
    with pytest.raises(ValueError, match="unknown traffic density"):
        population_for(context.net, "rush-hour")


def test_hitting_a_pedestrian_on_the_road_is_a_pedestrian_collision() -> None:
    context = prepare(RouteJob(net="town02", seed=3, route_length_m=300.0))
    walk_edge = next(e.getID() for e in context.net.getEdges(withInternal=False) if e.allows("pedestrian"))
    x_m, y_m = context.route.points_xy_m[40]

    class StandingPedestrian:
        def on_start(self, job, world) -> None:
            libsumo.person.add("walker0", walk_edge, 0.0)
            libsumo.person.appendWaitingStage("walker0", 1000.0)

        def on_step(self, snapshot, control, infractions) -> None:
            libsumo.person.moveToXY("walker0", "", float(x_m), float(y_m), keepRoute=2)

        def on_end(self, record) -> None: ...

    record = run_route(RouteJob(net="town02", seed=3, route_length_m=300.0, traffic="empty"),
                       ScriptedAgent(throttle=0.4), [StandingPedestrian()], context)
    assert any("id=walker0" in text for text in record.infractions["collisions_pedestrian"]), record.infractions


def test_a_vehicle_beside_the_ego_may_not_change_lanes_until_it_is_clear() -> None:
    # a probe in the lane beside the ego's, on a route that only the ego's lane leads on to
    context = prepare(RouteJob(net="town05", seed=0, route_length_m=300.0))
    with SumoWorld(context.net_path, context.net, context.route, population_for(context.net, "empty"), 0) as world:
        snapshot = drive_then_stop(world, context, route_index=30)
        ego_lane = context.net.getLane(snapshot.ego_lane_id)
        edge = ego_lane.getEdge()
        next_edge = context.net.getEdge(context.route.edges[context.route.edges.index(edge.getID()) + 1])
        leads_on = {lane.getID() for lane in edge.getLanes()
                    if any(c.getToLane().getEdge() == next_edge for c in lane.getOutgoing())}
        beside = [lane for lane in edge.getLanes()
                  if abs(lane.getIndex() - ego_lane.getIndex()) == 1 and lane.getID() not in leads_on]
        assert ego_lane.getID() in leads_on and beside, "the route must start where only the ego's lane leads on"
        probe_lane, junction = beside[0], edge.getToNode().getID()
        libsumo.route.add("probe_route", [edge.getID(), next_edge.getID()])  # it must change into the ego's lane
        libsumo.vehicle.add("probe", "probe_route", typeID="car_red", departLane=str(probe_lane.getIndex()),
                            departSpeed="0", departPos=str(libsumo.vehicle.getLanePosition("ego") - 1.0))
        libsumo.vehicle.setSpeed("probe", 0.0)
        lanes_beside, modes_beside = set(), set()
        for _ in range(100):  # 5 s side by side
            world.step(Control(brake=1.0))
            lanes_beside.add(libsumo.vehicle.getLaneID("probe"))
            modes_beside.add(libsumo.vehicle.getLaneChangeMode("probe"))
        libsumo.vehicle.setSpeed("probe", -1)  # let it go
        lanes_after = []
        for _ in range(300):
            world.step(Control(brake=1.0))
            lanes_after.append(libsumo.vehicle.getLaneID("probe"))
    assert lanes_beside == {probe_lane.getID()} and modes_beside == {0}  # no lane changes while beside the ego
    assert ego_lane.getID() in lanes_after or any(lane.startswith(f":{junction}_") for lane in lanes_after)


def test_a_world_that_fails_after_sumo_started_closes_it_and_the_next_one_starts() -> None:
    context = prepare(RouteJob(net="town02", seed=1, route_length_m=300.0))
    empty = population_for(context.net, "empty")
    broken = dataclasses.replace(context.route, edges=("no_such_edge",))  # SUMO refuses the ego's route
    world = SumoWorld(context.net_path, context.net, broken, empty, 0)
    assert (world.traffic, world.ego, world.snapshot) == (None, None, None)
    with pytest.raises(libsumo.TraCIException, match="no_such_edge"):
        with world:
            pass
    assert not libsumo.simulation.isLoaded()  # closed, not left running until the next start
    with SumoWorld(context.net_path, context.net, context.route, empty, 0) as world:
        for _ in range(20):
            snapshot = world.step(Control(throttle=0.5))
        assert snapshot.ego.speed_mps > 0.5 and snapshot.ego_lane_id.startswith(context.route.edges[0])
