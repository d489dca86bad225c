"""Background traffic: a fixed, seeded population of vehicles and pedestrians kept topped up.

Vehicles never arrive: when one nears the end of its route it is given a new random destination,
so the population stays constant without a huge route file. Vehicles lost to teleports and
pedestrians that arrive are replaced.
"""

from __future__ import annotations

from dataclasses import dataclass

import libsumo
import numpy as np
import sumolib

from metdrive_sumo.errors import ConfigError
from metdrive_sumo.types import ActorKind

DENSITIES = ("empty", "light", "dense")
MAX_VEHICLES = 200  # keeps the big towns many times faster than real time
MAX_PEDESTRIANS = 120
# SUMO's lane changers accept gaps that are too small next to an ego it does not drive itself
LANE_CHANGE_PARAMETERS = {"lcSpeedGain": "0.3", "lcAssertive": "0.7"}


@dataclass(frozen=True)
class VehicleType:
    """A background vehicle type: SUMO class, size and colour."""

    type_id: str
    vclass: str
    length_m: float
    width_m: float
    height_m: float
    color_rgb: tuple[int, int, int]
    share: float
    kind: ActorKind = ActorKind.VEHICLE


VEHICLE_TYPES = (
    VehicleType("car_red", "passenger", 4.5, 1.8, 1.5, (180, 30, 30), 0.2),
    VehicleType("car_blue", "passenger", 4.5, 1.8, 1.5, (30, 60, 170), 0.2),
    VehicleType("car_white", "passenger", 4.4, 1.8, 1.45, (220, 220, 220), 0.2),
    VehicleType("car_black", "passenger", 4.7, 1.9, 1.45, (35, 35, 40), 0.15),
    VehicleType("van", "delivery", 5.5, 2.0, 2.3, (230, 200, 60), 0.1),
    VehicleType("truck", "truck", 8.5, 2.4, 3.2, (90, 110, 90), 0.05),
    VehicleType("bus", "bus", 12.0, 2.5, 3.1, (200, 120, 30), 0.03),
    VehicleType("motorbike", "motorcycle", 2.2, 0.8, 1.4, (120, 40, 160), 0.04),
    VehicleType("bicycle", "bicycle", 1.8, 0.65, 1.7, (40, 170, 170), 0.03, ActorKind.BICYCLE),
)
PEDESTRIAN_TYPE = VehicleType("walker", "pedestrian", 0.5, 0.6, 1.75, (230, 120, 170), 0.0, ActorKind.PEDESTRIAN)
EGO_TYPE = VehicleType("ego", "passenger", 4.6, 1.9, 1.5, (20, 200, 60), 0.0)


@dataclass(frozen=True)
class Population:
    vehicles: int
    pedestrians: int


def population_for(net: sumolib.net.Net, density: str) -> Population:
    """How many vehicles and pedestrians a town carries at a density preset, from its lane lengths."""
    if density not in DENSITIES:
        raise ConfigError(f"unknown traffic density {density!r} (known: {', '.join(DENSITIES)})")
    vehicles_per_lane_km, pedestrians_per_sidewalk_km = {"empty": (0, 0), "light": (4.0, 2.0),
                                                         "dense": (14.0, 5.0)}[density]
    driving_km = sidewalk_km = 0.0
    for edge in net.getEdges(withInternal=False):
        for lane in edge.getLanes():
            if lane.allows("passenger"):
                driving_km += lane.getLength() / 1000.0
            elif lane.allows("pedestrian"):
                sidewalk_km += lane.getLength() / 1000.0
    vehicles = min(round(vehicles_per_lane_km * driving_km), MAX_VEHICLES)
    return Population(vehicles, min(round(pedestrians_per_sidewalk_km * sidewalk_km), MAX_PEDESTRIANS))


class Traffic:
    """Owns the background actors of one running simulation."""

    def __init__(self, net: sumolib.net.Net, population: Population, rng: np.random.Generator) -> None:
        self.population = population
        self._rng = rng
        self._road_edges = [
            e.getID() for e in net.getEdges(withInternal=False) if e.allows("passenger") and len(e.getOutgoing()) > 0
        ]
        self._walk_edges = [e.getID() for e in net.getEdges(withInternal=False) if e.allows("pedestrian")]
        self._edge_length_m = {e.getID(): e.getLength() for e in net.getEdges(withInternal=False)}
        self._next_id = 0
        self._shares = np.array([t.share for t in VEHICLE_TYPES]) / sum(t.share for t in VEHICLE_TYPES)
        self.type_by_id = {t.type_id: t for t in (*VEHICLE_TYPES, PEDESTRIAN_TYPE, EGO_TYPE)}

    def describe_type(self, type_id: str) -> VehicleType:
        """The project's description of a SUMO type; types made elsewhere are read from SUMO once."""
        known = self.type_by_id.get(type_id)
        if known is None:
            vclass = libsumo.vehicletype.getVehicleClass(type_id)
            kind = {"pedestrian": ActorKind.PEDESTRIAN, "bicycle": ActorKind.BICYCLE}.get(vclass, ActorKind.VEHICLE)
            known = VehicleType(type_id, vclass, libsumo.vehicletype.getLength(type_id),
                                libsumo.vehicletype.getWidth(type_id), libsumo.vehicletype.getHeight(type_id),
                                tuple(libsumo.vehicletype.getColor(type_id)[:3]), 0.0, kind)
            self.type_by_id[type_id] = known
        return known

    @staticmethod
    def define_types() -> None:
        """Create the vehicle and pedestrian types in the running simulation."""
        for t in (*VEHICLE_TYPES, EGO_TYPE):
            libsumo.vehicletype.copy("DEFAULT_VEHTYPE", t.type_id)
            libsumo.vehicletype.setVehicleClass(t.type_id, t.vclass)
            libsumo.vehicletype.setLength(t.type_id, t.length_m)
            libsumo.vehicletype.setWidth(t.type_id, t.width_m)
            libsumo.vehicletype.setHeight(t.type_id, t.height_m)
            libsumo.vehicletype.setColor(t.type_id, (*t.color_rgb, 255))
            libsumo.vehicletype.setImperfection(t.type_id, 0.2)
        libsumo.vehicletype.setMaxSpeed("bicycle", 5.5)
        libsumo.vehicletype.copy("DEFAULT_PEDTYPE", PEDESTRIAN_TYPE.type_id)
        libsumo.vehicletype.setColor(PEDESTRIAN_TYPE.type_id, (*PEDESTRIAN_TYPE.color_rgb, 255))

    def spawn_initial(self) -> None:
        """Insert the whole population at random free positions."""
        for _ in range(self.population.vehicles):
            self._add_vehicle()
        for _ in range(self.population.pedestrians):
            self._add_pedestrian(random_start=True)

    def _random_road_edge(self) -> str:
        return self._road_edges[int(self._rng.integers(len(self._road_edges)))]

    def _add_vehicle(self) -> None:
        vtype = VEHICLE_TYPES[int(self._rng.choice(len(VEHICLE_TYPES), p=self._shares))]
        for _ in range(10):
            start, goal = self._random_road_edge(), self._random_road_edge()
            try:
                route = libsumo.simulation.findRoute(start, goal, vType=vtype.type_id)
            except libsumo.TraCIException:  # the type may not use these edges (bicycles on highways)
                continue
            if len(route.edges) >= 2:
                break
        else:
            return
        vid = f"bg{self._next_id}"
        self._next_id += 1
        libsumo.route.add(f"{vid}_r", route.edges)
        libsumo.vehicle.add(vid, f"{vid}_r", typeID=vtype.type_id, depart="now", departPos="random_free",
                            departLane="best", departSpeed="max")
        for key, value in LANE_CHANGE_PARAMETERS.items():
            libsumo.vehicle.setParameter(vid, f"laneChangeModel.{key}", value)

    def _add_pedestrian(self, random_start: bool) -> None:
        for _ in range(10):
            start = self._walk_edges[int(self._rng.integers(len(self._walk_edges)))]
            goal = self._walk_edges[int(self._rng.integers(len(self._walk_edges)))]
            if start == goal:
                continue
            stages = libsumo.simulation.findIntermodalRoute(start, goal, pType=PEDESTRIAN_TYPE.type_id)
            if stages and stages[0].edges:
                break
        else:
            return
        pid = f"ped{self._next_id}"
        self._next_id += 1
        start_pos_m = float(self._rng.uniform(0.0, self._edge_length_m[start])) if random_start else 0.0
        libsumo.person.add(pid, start, start_pos_m, typeID=PEDESTRIAN_TYPE.type_id)
        for stage in stages:
            libsumo.person.appendStage(pid, stage)

    def maintain(self) -> None:
        """Re-target vehicles near the end of their route and replace lost actors (call every ~1 s)."""
        vehicle_ids = [v for v in libsumo.vehicle.getIDList() if v.startswith("bg")]
        for vid in vehicle_ids:
            route = libsumo.vehicle.getRoute(vid)
            if libsumo.vehicle.getRouteIndex(vid) >= len(route) - 2:
                try:
                    libsumo.vehicle.changeTarget(vid, self._random_road_edge())
                except libsumo.TraCIException:
                    pass
        missing_vehicles = self.population.vehicles - len(vehicle_ids) - len(libsumo.simulation.getPendingVehicles())
        for _ in range(max(0, missing_vehicles)):
            self._add_vehicle()
        missing_pedestrians = self.population.pedestrians - libsumo.person.getIDCount()
        for _ in range(max(0, missing_pedestrians)):
            self._add_pedestrian(random_start=False)
