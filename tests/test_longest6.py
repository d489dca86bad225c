"""SUMO-Longest6 (scenarios/longest6.toml): the frozen suite has the shape of CARLA's Longest6 and
its edge lists still plan to the frozen routes (route planning only, no simulation)."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest

from metdrive_sumo.evaluation.longest6 import (MIN_SIGNALIZED_JUNCTIONS, TOWNS, _town_routes,
                                               signalized_junctions)
from metdrive_sumo.evaluation.scenario import load_scenario
from metdrive_sumo.world.route import route_through
from metdrive_sumo.world.sumo import read_net
from metdrive_sumo.world.towns import resolve_net

SUITE = Path(__file__).resolve().parents[1] / "scenarios" / "longest6.toml"


@pytest.fixture(scope="module")
def jobs():
    return load_scenario(SUITE)


def test_the_suite_has_36_routes_6_per_town_each_with_its_own_seed(jobs) -> None:
    assert len(jobs) == 36
    assert Counter(job.net for job in jobs) == {town: 6 for town in TOWNS}
    assert all(job.edges and job.traffic == "dense" for job in jobs)
    assert len({job.seed for job in jobs}) == 36
    assert len({job.route_id for job in jobs}) == 36


def test_route_lengths_are_those_of_carlas_longest6(jobs) -> None:
    lengths_m = [job.route_length_m for job in jobs]
    assert 700.0 <= min(lengths_m) and max(lengths_m) <= 2800.0
    assert 1400.0 <= sum(lengths_m) / len(lengths_m) <= 1700.0


def test_every_route_still_plans_to_its_frozen_length_through_4_signalized_junctions(jobs) -> None:
    for town in TOWNS:
        net = read_net(resolve_net(town))
        for job in (job for job in jobs if job.net == town):
            route = route_through(net, list(job.edges))
            assert route.edges == job.edges, job.route_id  # the edges follow each other: nothing is filled in
            assert route.length_m == pytest.approx(job.route_length_m, abs=0.1), job.route_id
            assert signalized_junctions(net, route) >= MIN_SIGNALIZED_JUNCTIONS, job.route_id


def test_the_header_says_how_the_suite_was_made() -> None:
    header = SUITE.read_text(encoding="utf-8").split("[[route]]")[0]
    assert "python scenarios/make_longest6.py --out scenarios/longest6.toml --seed 0" in header
    assert "mean" in header and "signalized" in header


def test_the_maker_is_deterministic() -> None:
    assert _town_routes("town02", 0, 6) == _town_routes("town02", 0, 6)
