"""CARLA leaderboard 1.0 scores: penalties, driving score, global means and infractions per km.

Follows leaderboard 1.0 ``statistics_manager.py``: a route's infraction score (``score_penalty``) is
the product of one penalty per infraction, times ``1 - pct/100`` for the share of the route driven
outside the route lanes; its driving score (``score_composed``) is ``max(RC * IS, 0)``. Global
scores are plain sums over the recorded routes divided by the total number of routes.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType

INFRACTION_KEYS: tuple[str, ...] = (
    "collisions_pedestrian",
    "collisions_vehicle",
    "collisions_layout",
    "red_light",
    "stop_infraction",
    "outside_route_lanes",
    "route_dev",
    "route_timeout",
    "vehicle_blocked",
)
"""The leaderboard's infraction keys, in the order of its ``values`` and ``labels``."""

PENALTIES: Mapping[str, float] = MappingProxyType({
    "collisions_pedestrian": 0.50,
    "collisions_vehicle": 0.60,
    "collisions_layout": 0.65,
    "red_light": 0.70,
    "stop_infraction": 0.80,
})
"""Multiplicative penalty per infraction (Longest6 scores stop signs with 1.0)."""

MIN_DRIVEN_KM = 0.001
"""The leaderboard's floor on the km a route counts for in infractions per km."""


@dataclass(frozen=True)
class Scores:
    """One route's (or the mean of all routes') leaderboard scores."""

    score_route: float  # route completion RC, percent
    score_penalty: float  # infraction score IS in [0, 1]
    score_composed: float  # driving score DS = RC * IS, percent


@dataclass(frozen=True)
class RouteRecord:
    """One route's entry of ``_checkpoint.records``."""

    index: int
    route_id: str
    status: str  # "Completed" or "Failed[ - reason]"
    scores: Scores
    infractions: Mapping[str, tuple[str, ...]]  # every key of INFRACTION_KEYS -> leaderboard texts
    duration_game_s: float
    duration_system_s: float
    route_length_m: float
    timestamp: str = ""  # when the route started (UTC, ISO 8601); carla_garage's parser needs one

    def __post_init__(self) -> None:
        if set(self.infractions) != set(INFRACTION_KEYS):
            raise ValueError(f"route record infractions must have exactly the keys {INFRACTION_KEYS}, "
                             f"got {tuple(self.infractions)}")
        if self.index < 0:
            raise ValueError(f"route record index must be >= 0, got {self.index}")


@dataclass(frozen=True)
class GlobalRecord:
    """``_checkpoint.global_record``: means over the routes, infractions per km, failed routes."""

    status: str  # "Completed" if every recorded route completed, else "Failed"
    scores: Scores
    scores_std_dev: Scores | None  # sample std dev; None for one route (the leaderboard writes "NaN")
    infractions_per_km: Mapping[str, float]
    exceptions: tuple[tuple[str, int, str], ...]  # (route_id, index, status) of every failed route


def infraction_penalty(counts: Mapping[str, int], outside_route_lanes_pct: float = 0.0,
                       penalties: Mapping[str, float] = PENALTIES) -> float:
    """The infraction score: product of ``penalties[key] ** count`` times ``1 - pct/100``."""
    unknown = set(counts) - set(INFRACTION_KEYS)
    if unknown:
        raise ValueError(f"unknown infraction keys {sorted(unknown)}; expected some of {INFRACTION_KEYS}")
    if any(count < 0 for count in counts.values()):
        raise ValueError(f"infraction counts must be >= 0, got {dict(counts)}")
    if not 0.0 <= outside_route_lanes_pct <= 100.0:
        raise ValueError(f"outside_route_lanes_pct must be in [0, 100], got {outside_route_lanes_pct}")
    penalty = 1.0
    for key, factor in penalties.items():
        penalty *= factor ** counts.get(key, 0)
    return penalty * (1.0 - outside_route_lanes_pct / 100.0)


def route_scores(route_completion_pct: float, counts: Mapping[str, int], outside_route_lanes_pct: float = 0.0,
                 penalties: Mapping[str, float] = PENALTIES) -> Scores:
    """RC, IS and DS = max(RC * IS, 0) of one route."""
    if not 0.0 <= route_completion_pct <= 100.0:
        raise ValueError(f"route_completion_pct must be in [0, 100], got {route_completion_pct}")
    penalty = infraction_penalty(counts, outside_route_lanes_pct, penalties)
    return Scores(route_completion_pct, penalty, max(route_completion_pct * penalty, 0.0))


def infraction_counts(record: RouteRecord) -> dict[str, int]:
    """Number of infractions of each key in one route record."""
    return {key: len(record.infractions[key]) for key in INFRACTION_KEYS}


def driven_km(record: RouteRecord) -> float:
    """The km a route counts for in infractions per km: length * RC/100, floored at 1 m."""
    return max(record.scores.score_route / 100.0 * record.route_length_m / 1000.0, MIN_DRIVEN_KM)


def infractions_per_km(records: Sequence[RouteRecord]) -> dict[str, float]:
    """Global infractions per km exactly as leaderboard 1.0 computes them.

    That is the sum over routes of each route's ``count / driven_km`` (not the pooled
    ``sum(count) / sum(driven_km)``); the two agree for a single route.
    """
    return {key: sum(len(r.infractions[key]) / driven_km(r) for r in records) for key in INFRACTION_KEYS}


def _check_total(records: Sequence[RouteRecord], total_routes: int) -> None:
    if total_routes < 1 or total_routes < len(records):
        raise ValueError(f"total_routes must be >= 1 and >= the {len(records)} records, got {total_routes}")


def mean_scores(records: Sequence[RouteRecord], total_routes: int) -> Scores:
    """Plain means of RC, IS and DS; routes not recorded yet count as zero (as the leaderboard)."""
    _check_total(records, total_routes)
    return Scores(*(sum(getattr(r.scores, name) for r in records) / total_routes
                    for name in ("score_route", "score_penalty", "score_composed")))


def std_dev_scores(records: Sequence[RouteRecord], total_routes: int) -> Scores | None:
    """Sample standard deviation of RC, IS and DS around `mean_scores`; None for a single route."""
    if total_routes == 1:
        return None
    mean = mean_scores(records, total_routes)
    return Scores(*(math.sqrt(sum((getattr(r.scores, name) - getattr(mean, name)) ** 2 for r in records)
                              / (total_routes - 1))
                    for name in ("score_route", "score_penalty", "score_composed")))


def global_record(records: Sequence[RouteRecord], total_routes: int | None = None) -> GlobalRecord:
    """The leaderboard's global record over `records` (``total_routes`` defaults to their number)."""
    total = len(records) if total_routes is None else total_routes
    _check_total(records, total)
    exceptions = tuple((r.route_id, r.index, r.status) for r in records if r.status != "Completed")
    return GlobalRecord(
        status="Failed" if exceptions else "Completed",
        scores=mean_scores(records, total),
        scores_std_dev=std_dev_scores(records, total),
        infractions_per_km=infractions_per_km(records),
        exceptions=exceptions,
    )
