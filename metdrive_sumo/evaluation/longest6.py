"""SUMO-Longest6: 36 long routes, 6 in each of town01-town06, frozen as explicit edge lists.

CARLA's Longest6 has 36 routes of 686-2842 m (mean 1545 m), 6 per Town01-06. Here each town gets
one route per entry of ``LENGTH_SLOTS_M``, drawn by `random_route` from seeds tried in order, and
kept when it runs through at least ``MIN_SIGNALIZED_JUNCTIONS`` signalized junctions, stays within
``LENGTH_RANGE_M`` and differs from the town's other routes. A town whose slot finds no such route
in ``SEEDS_PER_SLOT`` seeds retries it ``GROWTH`` times longer (town04 and town06 have few lights).
The routes are then written out as edge lists (`suite_toml`), so the suite never changes when the
random-route code does.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from metdrive_sumo.world.route import Net, RouteError, random_route
from metdrive_sumo.world.sumo import read_net
from metdrive_sumo.world.towns import resolve_net
from metdrive_sumo.types import Route

TOWNS: tuple[str, ...] = ("town01", "town02", "town03", "town04", "town05", "town06")
LENGTH_SLOTS_M: tuple[float, ...] = (700.0, 900.0, 1200.0, 1500.0, 1800.0, 2300.0)
LENGTH_RANGE_M = (700.0, 2800.0)
MAX_LENGTH_FACTOR = 1.1  # a slot's route is L to 1.1 L long
MIN_SIGNALIZED_JUNCTIONS = 4
SEEDS_PER_SLOT = 50
GROWTH = 1.25
TRAFFIC = "dense"
TRAFFIC_SEED_BASE = 6000  # route k of the suite drives with traffic seed 6000 + k


@dataclass(frozen=True)
class SuiteRoute:
    """One frozen route of the suite."""

    route_id: str
    net: str
    seed: int  # the traffic seed
    edges: tuple[str, ...]
    length_m: float
    signalized_junctions: int
    route_seed: int  # the random_route seed it was drawn from (for the record)


def signalized_junctions(net: Net, route: Route) -> int:
    """How many junctions the route crosses on a connection controlled by a traffic light."""
    count = 0
    for from_id, to_id in zip(route.edges, route.edges[1:]):
        connections = net.getEdge(from_id).getConnections(net.getEdge(to_id))
        count += any(connection.getTLSID() for connection in connections)
    return count


def _town_routes(town: str, seed: int, first_index: int) -> list[SuiteRoute]:
    net = read_net(resolve_net(town))
    routes: list[SuiteRoute] = []
    for slot, slot_length_m in enumerate(LENGTH_SLOTS_M):
        length_m = slot_length_m
        while length_m * MAX_LENGTH_FACTOR <= LENGTH_RANGE_M[1]:
            found = _draw(net, town, length_m, seed + 1000 * slot, routes)
            if found is not None:
                route_seed, route = found
                k = first_index + slot
                routes.append(SuiteRoute(f"{town}-{slot}", town, TRAFFIC_SEED_BASE + k, route.edges,
                                         round(route.length_m, 1), signalized_junctions(net, route), route_seed))
                break
            length_m *= GROWTH
        else:
            raise RouteError(f"{town}: no route of {slot_length_m:.0f} m or longer through "
                             f"{MIN_SIGNALIZED_JUNCTIONS} signalized junctions")
    return routes


def _draw(net: Net, town: str, length_m: float, first_seed: int,
          taken: Sequence[SuiteRoute]) -> tuple[int, Route] | None:
    for route_seed in range(first_seed, first_seed + SEEDS_PER_SLOT):
        try:
            route = random_route(net, length_m, np.random.default_rng(route_seed), MAX_LENGTH_FACTOR)
        except RouteError:
            continue
        if (signalized_junctions(net, route) >= MIN_SIGNALIZED_JUNCTIONS
                and LENGTH_RANGE_M[0] <= route.length_m <= LENGTH_RANGE_M[1]
                and all(route.edges != other.edges for other in taken)):
            return route_seed, route
    return None


def make_routes(seed: int = 0) -> list[SuiteRoute]:
    """The suite's 36 routes, town by town; the same seed gives the same routes."""
    routes: list[SuiteRoute] = []
    for town in TOWNS:
        routes += _town_routes(town, seed, len(routes))
    return routes


def suite_stats(lengths_m: Sequence[float]) -> dict[str, float]:
    """Number, min, mean and max length (m) of a suite's routes."""
    lengths = np.asarray(lengths_m, float)
    return {"routes": len(lengths), "min_m": float(lengths.min()), "mean_m": float(lengths.mean()),
            "max_m": float(lengths.max())}


def suite_toml(routes: Sequence[SuiteRoute], command: str) -> str:
    """The suite as a scenario file (`evaluation/scenario.py`), with a header saying how it was made."""
    stats = suite_stats([r.length_m for r in routes])
    junctions = [r.signalized_junctions for r in routes]
    lines = [
        "# SUMO-Longest6: 36 routes, 6 in each of town01-town06, dense traffic and pedestrians, one",
        "# traffic seed per route. Frozen: the routes are explicit edge lists, so a change of the",
        "# random-route code cannot change the benchmark. Made by",
        f"#   {command}",
        "# (metdrive_sumo/evaluation/longest6.py: seeded random routes, kept with >= 4 signalized junctions).",
        f"# Lengths: min {stats['min_m']:.0f} m, mean {stats['mean_m']:.0f} m, max {stats['max_m']:.0f} m"
        " (CARLA's Longest6: 686 / 1545 / 2842 m).",
        f"# Signalized junctions per route: {min(junctions)} to {max(junctions)}, mean {np.mean(junctions):.1f}.",
        "# Route timeout and blocked rules are the leaderboard's (0.8 s/m + 5 s; 180 s below 0.1 m/s).",
        'name = "longest6"',
        f'traffic = "{TRAFFIC}"',
    ]
    for route in routes:
        lines += ["", f"# {route.length_m:.0f} m, {route.signalized_junctions} signalized junctions, "
                      f"drawn with route seed {route.route_seed}",
                  "[[route]]", f'id = "{route.route_id}"', f'net = "{route.net}"', f"seed = {route.seed}",
                  f"length_m = {route.length_m}",
                  "edges = [" + ", ".join(f'"{edge}"' for edge in route.edges) + "]"]
    return "\n".join(lines) + "\n"
