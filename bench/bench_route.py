"""Route planning time: a 2 km route built through given edges and drawn at random, against the bare
cost of its geometry (the first lanes' centre lines of its edges, joined and resampled to 1 m with numpy).

    python bench/bench_route.py [--net town05] [--length-m 2000] [--repeats 5] [--seed 3]
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable

import numpy as np
import sumolib

from metdrive_sumo.world.route import random_route, route_through
from metdrive_sumo.world.sumo import read_net
from metdrive_sumo.world.towns import resolve_net


def best_of(repeats: int, work: Callable[[], object]) -> float:
    """The fastest of ``repeats`` runs of ``work``, in seconds."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        work()
        times.append(time.perf_counter() - start)
    return min(times)


def bare_geometry(net: sumolib.net.Net, edges: tuple[str, ...]) -> np.ndarray:
    """The edges' first-lane centre lines joined and resampled to points 1 m apart."""
    points = np.concatenate([np.array(net.getEdge(edge).getLane(0).getShape()) for edge in edges])
    arc_m = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])
    at_m = np.arange(0.0, arc_m[-1], 1.0)
    return np.stack([np.interp(at_m, arc_m, points[:, 0]), np.interp(at_m, arc_m, points[:, 1])], axis=1)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--net", default="town05", help="town name or net path")
    parser.add_argument("--length-m", type=float, default=2000.0, help="route length")
    parser.add_argument("--repeats", type=int, default=5, help="runs per timing; the fastest counts")
    parser.add_argument("--seed", type=int, default=3, help="seed of the random route")
    args = parser.parse_args()
    net = read_net(resolve_net(args.net))
    route = random_route(net, args.length_m, np.random.default_rng(args.seed))
    bare_s = best_of(args.repeats, lambda: bare_geometry(net, route.edges))
    build_s = best_of(args.repeats, lambda: route_through(net, route.edges))
    random_s = best_of(args.repeats, lambda: random_route(net, args.length_m, np.random.default_rng(args.seed)))
    print(f"{args.net}: {route.length_m:.0f} m route over {len(route.edges)} edges")
    print(f"bare geometry          {bare_s * 1e3:8.2f} ms    1.0x")
    for name, seconds in (("route_through", build_s), ("random_route", random_s)):
        print(f"{name:<22} {seconds * 1e3:8.2f} ms  {seconds / bare_s:6.1f}x")


if __name__ == "__main__":
    main()
