"""SumoWorld: one libsumo simulation with background traffic and the ego pushed in every step.

libsumo runs one simulation per process, so a world is a context manager that owns it for its
lifetime; run routes in separate processes to run them in parallel. This is the only module that
speaks SUMO's angle convention (degrees, 0 = north, clockwise, positions at the front bumper).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path

import libsumo
import numpy as np
import sumolib

from metdrive_sumo.sensors.geometry import TownGeometry
from metdrive_sumo.types import Actors, ActorKind, Control, EgoState, LightInfo, Route, Snapshot
from metdrive_sumo.world.ego import BicycleModel, EgoParams
from metdrive_sumo.world.route import nearest_index
from metdrive_sumo.world.traffic import EGO_TYPE, Population, Traffic

EGO_ID = "ego"
LIGHT_LOOKBEHIND_M = 10.0
DEFAULT_LANE_CHANGE_MODE = 0b011001010101  # SUMO's default
NO_LANE_CHANGE_MODE = 0


@dataclass(frozen=True)
class WorldConfig:
    """Simulation settings; the policy rate lives with the episode runner."""

    step_length_s: float = 0.05
    context_radius_m: float = 80.0
    maintain_every_s: float = 1.0
    time_to_teleport_s: float = 60.0


def read_net(path: Path) -> sumolib.net.Net:
    """The net as the world, routes and sensors read it: with junction-internal lanes and crossings."""
    return sumolib.net.readNet(str(path), withInternal=True, withPedestrianConnections=True)


def sumo_angle_deg(heading_rad: float) -> float:
    return (90.0 - math.degrees(heading_rad)) % 360.0


def heading_from_sumo_deg(angle_deg: np.ndarray | float) -> np.ndarray | float:
    return np.radians(90.0 - np.asarray(angle_deg))


@dataclass(frozen=True)
class RouteSignal:
    """A signalized junction entry on the route."""

    stop_index: int  # dense route index of the stop line (first point inside the junction)
    tls_id: str
    link_index: int


def route_signals(net: sumolib.net.Net, route: Route) -> tuple[RouteSignal, ...]:
    """The traffic lights the route passes, in order, from its lane sequence."""
    via_to_signal: dict[str, tuple[str, int]] = {}
    for tls in net.getTrafficLights():
        for from_lane, to_lane, link_index in tls.getConnections():
            for conn in from_lane.getOutgoing():
                if conn.getToLane() == to_lane and conn.getViaLaneID():
                    via_to_signal[conn.getViaLaneID()] = (tls.getID(), link_index)
    signals = []
    previous_lane = ""
    for index, lane_id in enumerate(route.lane_ids):
        if lane_id != previous_lane and lane_id in via_to_signal:
            signals.append(RouteSignal(index, *via_to_signal[lane_id]))
        previous_lane = lane_id
    return tuple(signals)


class SumoWorld:
    """A running SUMO simulation of one town, one route and one ego."""

    def __init__(self, net_path: Path, net: sumolib.net.Net, route: Route, population: Population,
                 seed: int, config: WorldConfig = WorldConfig(), ego_params: EgoParams = EgoParams()) -> None:
        self.net_path = net_path
        self.net = net
        self.route = route
        self.config = config
        self.seed = seed
        self._population = population
        self._ego_params = ego_params
        self.signals = route_signals(net, route)
        self.static_obstacles = TownGeometry.from_sumolib(net).light_poles_boxes()
        self.tls_ids = tuple(tls.getID() for tls in net.getTrafficLights())
        self._steps_per_maintain = max(1, round(config.maintain_every_s / config.step_length_s))
        self._step_count = 0
        self._route_index = 0
        self._lane_keeping: set[str] = set()  # vehicles beside the ego, kept from changing lanes
        self._running = False
        self.sumo_step_wall_s = 0.0  # wall time spent inside SUMO's own stepping
        self.snapshot_wall_s = 0.0  # wall time spent reading the snapshots
        self.traffic: Traffic | None = None  # the rest exist while the simulation runs (inside `with`)
        self.ego: BicycleModel | None = None
        self._snapshot: Snapshot | None = None

    def __enter__(self) -> SumoWorld:
        """Start SUMO, the traffic and the ego; if any of it fails, SUMO is closed again before the error leaves."""
        libsumo.start(self._sumo_command())
        self._running = True
        try:
            Traffic.define_types()
            self.traffic = Traffic(self.net, self._population, np.random.default_rng(self.seed))
            self._add_ego()
            self.traffic.spawn_initial()
            self._subscribe_context()
            self._snapshot = self.step(Control(brake=1.0))
            self._clear_around_ego()
        except BaseException:
            self.close()
            raise
        return self

    def _subscribe_context(self) -> None:
        variables = [libsumo.VAR_POSITION, libsumo.VAR_ANGLE, libsumo.VAR_SPEED, libsumo.VAR_TYPE]
        for domain in (libsumo.CMD_GET_VEHICLE_VARIABLE, libsumo.CMD_GET_PERSON_VARIABLE):
            libsumo.vehicle.subscribeContext(EGO_ID, domain, self.config.context_radius_m, variables)

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        """End the simulation (once; later calls do nothing), so the process can start another."""
        if self._running:
            self._running = False
            libsumo.close()

    def _sumo_command(self) -> list[str]:
        """The SUMO command line, built in this one place."""
        return [
            "sumo", "--net-file", str(self.net_path),
            "--step-length", str(self.config.step_length_s),
            "--seed", str(self.seed),
            "--collision.action", "warn", "--collision.check-junctions", "true",
            "--time-to-teleport", str(self.config.time_to_teleport_s),
            "--time-to-teleport.remove", "true",  # a jammed car leaves (and is replaced) instead of jumping ahead
            "--ignore-route-errors", "true", "--no-step-log", "true", "--no-warnings", "true",
            "--pedestrian.model", "striping",
            "--pedestrian.striping.stripe-width", "1.0",  # 0.64 m stripes put walkers 1.6 m into lanes at corners
            "--default.carfollowmodel", "Krauss",
            "--lanechange.duration", "2",  # gradual lane changes, watched by the ego, not one-step jumps
        ]

    def _add_ego(self) -> None:
        start = min(3, len(self.route.points_xy_m) - 1)
        x_m, y_m = self.route.points_xy_m[start]
        self.ego = BicycleModel(EgoState(float(x_m), float(y_m), float(self.route.heading_rad[start]), 0.0),
                                self._ego_params)
        libsumo.route.add("ego_route", list(self.route.edges))
        self._insert_ego_vehicle()
        self._route_index = start
        self._push_ego()

    def _insert_ego_vehicle(self) -> None:
        libsumo.vehicle.add(EGO_ID, "ego_route", typeID=EGO_TYPE.type_id, depart="now", departSpeed="0")
        libsumo.vehicle.setSpeedMode(EGO_ID, 0)
        libsumo.vehicle.setLaneChangeMode(EGO_ID, 0)

    def _push_ego(self) -> None:
        s = self.ego.state
        front_x = s.x_m + math.cos(s.heading_rad) * s.length_m / 2
        front_y = s.y_m + math.sin(s.heading_rad) * s.length_m / 2
        libsumo.vehicle.moveToXY(EGO_ID, "", -1, front_x, front_y, sumo_angle_deg(s.heading_rad), keepRoute=2)

    def _clear_around_ego(self, radius_m: float = 12.0) -> None:
        ego = self.ego.state
        for vid in libsumo.vehicle.getIDList():
            if vid != EGO_ID and math.dist(libsumo.vehicle.getPosition(vid), (ego.x_m, ego.y_m)) < radius_m:
                libsumo.vehicle.remove(vid)

    @property
    def time_s(self) -> float:
        return libsumo.simulation.getTime()

    @property
    def snapshot(self) -> Snapshot:
        return self._snapshot

    def step(self, control: Control) -> Snapshot:
        """Advance the ego by its dynamics and SUMO by one step; return the new snapshot."""
        self.ego.step(control, self.config.step_length_s)
        self._push_ego()
        started_s = time.perf_counter()
        libsumo.simulationStep()
        self.sumo_step_wall_s += time.perf_counter() - started_s
        if EGO_ID in libsumo.simulation.getArrivedIDList():  # SUMO ended its SUMO-side trip: the ego drives on
            self._insert_ego_vehicle()
            self._push_ego()
            self._subscribe_context()
        self._step_count += 1
        if self._step_count % self._steps_per_maintain == 0:
            self.traffic.maintain()
        started_s = time.perf_counter()
        self._snapshot = self._read_snapshot()
        self.snapshot_wall_s += time.perf_counter() - started_s
        self._keep_lanes_beside_ego(self._snapshot.actors)
        return self._snapshot

    def _keep_lanes_beside_ego(self, actors: Actors) -> None:
        """Vehicles beside the ego keep their lane: SUMO's lane changer does not always see a moved ego."""
        ego = self.ego.state
        forward = np.array([math.cos(ego.heading_rad), math.sin(ego.heading_rad)])
        relative = actors.xy_m - (ego.x_m, ego.y_m)
        ahead_m = relative @ forward
        lateral_m = np.abs(relative @ np.array([-forward[1], forward[0]]))
        beside = ((actors.kind != ActorKind.PEDESTRIAN) & (lateral_m > 1.0) & (lateral_m < 5.0)
                  & (np.abs(ahead_m) < (ego.length_m + actors.length_m) / 2 + 3.0)
                  & (np.cos(actors.heading_rad - ego.heading_rad) > 0.5))
        now_beside = {actors.ids[i] for i in np.flatnonzero(beside)}
        for vid in now_beside - self._lane_keeping:
            libsumo.vehicle.setLaneChangeMode(vid, NO_LANE_CHANGE_MODE)
        seen = set(actors.ids)  # SUMO sometimes loses the ego's lane for a step: the unseen stay held
        for vid in (self._lane_keeping - now_beside) & seen:
            libsumo.vehicle.setLaneChangeMode(vid, DEFAULT_LANE_CHANGE_MODE)
        self._lane_keeping = now_beside | (self._lane_keeping - seen)

    def _read_snapshot(self) -> Snapshot:
        ego = self.ego.state
        self._route_index = nearest_index(self.route, np.array([ego.x_m, ego.y_m]), self._route_index)
        return Snapshot(
            time_s=self.time_s,
            ego=ego,
            actors=self._read_actors(),
            tls_states={tls: libsumo.trafficlight.getRedYellowGreenState(tls) for tls in self.tls_ids},
            ego_light=self._ego_light(),
            route_index=self._route_index,
            ego_lane_id=libsumo.vehicle.getLaneID(EGO_ID),
        )

    def _read_actors(self) -> Actors:
        results = libsumo.vehicle.getContextSubscriptionResults(EGO_ID)
        results.pop(EGO_ID, None)
        if not results:
            return Actors.empty()
        ids = tuple(results)
        types = [self.traffic.describe_type(r[libsumo.VAR_TYPE]) for r in results.values()]
        front_xy = np.array([r[libsumo.VAR_POSITION] for r in results.values()], dtype=np.float64)
        heading = heading_from_sumo_deg([r[libsumo.VAR_ANGLE] for r in results.values()])
        kind = np.array([t.kind for t in types], dtype=np.int8)
        length = np.array([t.length_m for t in types])
        is_vehicle = kind != ActorKind.PEDESTRIAN
        centre_offset = np.where(is_vehicle, length / 2, 0.0)
        xy = front_xy - np.stack([np.cos(heading), np.sin(heading)], axis=1) * centre_offset[:, None]
        return Actors(
            ids=ids,
            kind=kind,
            xy_m=xy,
            heading_rad=heading,
            length_m=length,
            width_m=np.array([t.width_m for t in types]),
            height_m=np.array([t.height_m for t in types]),
            speed_mps=np.array([r[libsumo.VAR_SPEED] for r in results.values()]),
            color_rgb=np.array([t.color_rgb for t in types], dtype=np.uint8),
        )

    def _ego_light(self) -> LightInfo | None:
        """The next light on the route, kept until the ego is LIGHT_LOOKBEHIND_M past its stop line."""
        front_m = self.route.along_m(self._route_index) + self.ego.state.length_m / 2
        for signal in self.signals:
            distance_m = self.route.along_m(signal.stop_index) - front_m
            if distance_m >= -LIGHT_LOOKBEHIND_M:
                state = libsumo.trafficlight.getRedYellowGreenState(signal.tls_id)[signal.link_index]
                return LightInfo(signal.tls_id, signal.link_index, state, float(distance_m))
        return None
