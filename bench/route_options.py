"""The route options the benchmarks share, and the job they describe."""

from __future__ import annotations

import argparse

from metdrive_sumo.cli_options import add_traffic_options
from metdrive_sumo.evaluation.runner import RouteJob


def add_route_options(parser: argparse.ArgumentParser, route_length_m: float = 1000.0) -> None:
    """`--seed`, and `run`'s own `--route-length` and `--traffic`, of the seeded random route a benchmark drives."""
    parser.add_argument("--seed", type=int, default=1, help="the route's seed")
    add_traffic_options(parser)
    parser.set_defaults(route_length=route_length_m)


def route_job(args: argparse.Namespace, net: str) -> RouteJob:
    """The job of the route the options describe, on `net`."""
    return RouteJob(net=net, seed=args.seed, route_length_m=args.route_length, traffic=args.traffic)
