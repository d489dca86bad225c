"""Route suites as TOML: a list of routes, each a job that can run anywhere.

    name = "town02-demo"
    traffic = "dense"            # default for every route

    [[route]]
    net = "town02"
    seed = 1
    length_m = 1000.0            # a seeded random route ...

    [[route]]
    net = "town05"
    edges = ["e1", "e2"]         # ... or an explicit one (edges joined by shortest paths)

An unknown key, a wrong type or a missing `net` is an error naming its place in the file.
"""

from __future__ import annotations

import tomllib
from pathlib import Path

from metdrive_sumo.errors import UserError
from metdrive_sumo.evaluation.runner import RouteJob
from metdrive_sumo.world.traffic import DENSITIES


class ScenarioError(UserError):
    """A scenario file that cannot be read."""


_ROUTE_KEYS = {"net": str, "seed": int, "length_m": (int, float), "edges": list, "traffic": str, "id": str}
_TOP_KEYS = {"name": str, "traffic": str, "route": list}


def _check(table: dict, allowed: dict, where: str) -> None:
    for key, value in table.items():
        if key not in allowed:
            raise ScenarioError(f"{where}: unknown key '{key}' (known: {', '.join(allowed)})")
        if not isinstance(value, allowed[key]) or isinstance(value, bool):
            raise ScenarioError(f"{where}.{key}: wrong type {type(value).__name__}")


def read_toml(path: str | Path, error: type[Exception], kind: str) -> dict:
    """A TOML file's contents; a missing or malformed file raises `error` naming it as `kind`."""
    try:
        return tomllib.loads(Path(path).read_text(encoding="utf-8"))
    except FileNotFoundError as cause:
        raise error(f"{kind} file not found: {path}") from cause
    except tomllib.TOMLDecodeError as cause:
        raise error(f"{path}: malformed TOML ({cause})") from cause


def load_scenario(path: Path) -> list[RouteJob]:
    """The route jobs of a scenario file."""
    data = read_toml(path, ScenarioError, "scenario")
    _check(data, _TOP_KEYS, str(path))
    default_traffic = data.get("traffic", "dense")
    routes = data.get("route", [])
    if not routes:
        raise ScenarioError(f"{path}: no [[route]] entries")
    jobs = []
    for index, route in enumerate(routes):
        where = f"{path}: route[{index}]"
        if not isinstance(route, dict):
            raise ScenarioError(f"{where}: must be a table")
        _check(route, _ROUTE_KEYS, where)
        if "net" not in route:
            raise ScenarioError(f"{where}: missing key 'net'")
        traffic = route.get("traffic", default_traffic)
        if traffic not in DENSITIES:
            raise ScenarioError(f"{where}.traffic: unknown density '{traffic}' (known: {', '.join(DENSITIES)})")
        edges = route.get("edges", [])
        if not all(isinstance(edge, str) for edge in edges):
            raise ScenarioError(f"{where}.edges: must be a list of edge ids")
        length_m = float(route.get("length_m", 1000.0))
        if length_m <= 0:
            raise ScenarioError(f"{where}.length_m: must be positive")
        route_id = route.get("id", str(index))
        if (first := next((job.index for job in jobs if job.route_id == route_id), None)) is not None:
            raise ScenarioError(f"{where}.id: '{route_id}' is already the id of route[{first}]")
        try:
            jobs.append(RouteJob(net=route["net"], seed=route.get("seed", index), route_id=route_id,
                                 index=index, edges=tuple(edges), route_length_m=length_m, traffic=traffic))
        except ValueError as error:
            raise ScenarioError(f"{where}: {error}") from error
    return jobs
