"""The route options the benchmarks share, and the job they describe."""

from __future__ import annotations

import argparse

from metdrive_sumo.evaluation.runner import RouteJob
from metdrive_sumo.world.traffic import DENSITIES


def add_route_options(parser: argparse.ArgumentParser, route_length_m: float = 1000.0) -> None:
    """`--seed`, `--route-length` and `--traffic` of the seeded random route a benchmark drives."""
    parser.add_argument("--seed", type=int, default=1, help="the route's seed")
    parser.add_argument("--route-length", type=float, default=route_length_m, metavar="M",
                        help="length of the random route in metres")
    parser.add_argument("--traffic", choices=DENSITIES, default="dense", help="vehicles and pedestrians per lane-km")


def route_job(args: argparse.Namespace, net: str) -> RouteJob:
    """The job of the route the options describe, on `net`."""
    return RouteJob(net=net, seed=args.seed, route_length_m=args.route_length, traffic=args.traffic)
