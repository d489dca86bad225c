"""Make the frozen foreign-net suite: `python scenarios/make_foreign.py --out scenarios/foreign.toml`.

Ten nets the project did not author (networks/foreign/README.md: sources and licences), five
routes each, drawn by the project's random-route code and frozen as explicit edge lists, so the
suite never changes when that code does. Deterministic: the same --seed gives the same file. Run
from the repository root (the nets are named by their paths relative to it).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from metdrive_sumo.atomic import write_text_atomic
from metdrive_sumo.evaluation.longest6 import signalized_junctions, suite_stats
from metdrive_sumo.evaluation.route_xml import leaderboard_route_id
from metdrive_sumo.world.route import RouteError, random_route
from metdrive_sumo.world.sumo import read_net
from metdrive_sumo.world.towns import resolve_net

# net name -> route length (m): 800 m where the net allows it; the one-junction map has routes of 119 to 433 m
NETS: dict[str, float] = {
    "gen-grid": 800.0, "gen-spider": 800.0, "gen-random": 800.0, "bologna-acosta": 800.0,
    "bologna-pasubio": 800.0, "ingolstadt7": 800.0, "sumo-rl-3x3grid": 800.0,
    "esmini-multi-intersections": 800.0, "esmini-fabriksgatan": 300.0, "carla-town01": 800.0,
}
HELD_OUT = ("gen-spider", "bologna-pasubio", "carla-town01")  # never looked at while tuning anything
ROUTES_PER_NET = 5
SEEDS_TRIED = 50
TRAFFIC_SEED_BASE = 7000  # route k of the suite drives with traffic seed 7000 + k


def net_path(name: str) -> str:
    """The net's path relative to the repository root."""
    folder = Path("networks/foreign")
    return (folder / f"{name}.net.xml").as_posix() if (folder / f"{name}.net.xml").is_file() \
        else (folder / f"{name}.xodr").as_posix()


def net_routes(name: str, length_m: float, seed: int) -> list[tuple[int, tuple[str, ...], float, int]]:
    """(route seed, edges, length, signalized junctions) of a net's distinct routes."""
    path = net_path(name)
    net = read_net(resolve_net(path))
    found: list[tuple[int, tuple[str, ...], float, int]] = []
    for route_seed in range(seed, seed + SEEDS_TRIED):
        try:
            route = random_route(net, length_m, np.random.default_rng(route_seed))
        except RouteError:
            continue
        if all(route.edges != edges for _, edges, _, _ in found):
            found.append((route_seed, route.edges, round(route.length_m, 1), signalized_junctions(net, route)))
        if len(found) == ROUTES_PER_NET:
            return found
    raise RouteError(f"{name}: only {len(found)} distinct routes of {length_m:.0f} m in {SEEDS_TRIED} seeds")


def suite_toml(seed: int, command: str) -> tuple[str, list[float]]:
    lines = [
        f"# Foreign nets: {len(NETS)} nets the project did not author x {ROUTES_PER_NET} routes, dense traffic and",
        "# pedestrians, one traffic seed per route; sources and licences in networks/foreign/README.md.",
        f"# Held out of any tuning: {', '.join(HELD_OUT)}. Frozen as explicit edge lists. Made by",
        f"#   {command}",
        "# Evaluate from the repository root: metdrive-sumo eval --scenario scenarios/foreign.toml --out DIR",
        'name = "foreign"',
        'traffic = "dense"',
    ]
    drawn = {name: net_routes(name, length_m, seed) for name, length_m in NETS.items()}
    lengths, k = [], 0
    for index in range(ROUTES_PER_NET):  # round robin: a part of the suite covers every net
        for name, routes in drawn.items():
            route_seed, edges, route_m, lights = routes[index]
            held = ", held out" if name in HELD_OUT else ""
            lines += ["", f"# {route_m:.0f} m, {lights} signalized junctions, route seed {route_seed}{held}",
                      "[[route]]", f'id = "{name}-{k:02d}"', f'net = "{net_path(name)}"',
                      f"seed = {TRAFFIC_SEED_BASE + k}", f"length_m = {route_m}",
                      "edges = [" + ", ".join(f'"{edge}"' for edge in edges) + "]"]
            lengths.append(route_m)
            k += 1
    ids = [leaderboard_route_id(line[6:-1]) for line in lines if line.startswith("id = ")]
    assert len(set(ids)) == len(ids), "route ids must differ in their digits (leaderboard route files)"
    return "\n".join(lines) + "\n", lengths


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=Path, required=True, help="the scenario file to write")
    parser.add_argument("--seed", type=int, default=0, help="first random-route seed tried on every net")
    args = parser.parse_args()
    command = f"python scenarios/make_foreign.py --out {args.out.as_posix()} --seed {args.seed}"
    text, lengths = suite_toml(args.seed, command)
    write_text_atomic(args.out, text)
    stats = suite_stats(lengths)
    print(f"{args.out}: {stats['routes']} routes, {stats['min_m']:.0f} / {stats['mean_m']:.0f} / "
          f"{stats['max_m']:.0f} m (min / mean / max)", file=sys.stderr)


if __name__ == "__main__":
    main()
