"""Leaderboard 1.0 arithmetic against hand-computed cases."""

from __future__ import annotations

import math

import pytest

from metdrive_sumo.evaluation.scoring import (
    INFRACTION_KEYS, RouteRecord, Scores, driven_km, global_record, infraction_penalty, infractions_per_km,
    mean_scores, route_scores,
)


def make_record(index: int, rc: float, counts: dict[str, int] | None = None, length_m: float = 1000.0,
                status: str = "Completed", outside_pct: float = 0.0) -> RouteRecord:
    counts = counts or {}
    texts = {key: tuple(f"{key} {i}" for i in range(counts.get(key, 0))) for key in INFRACTION_KEYS}
    return RouteRecord(index=index, route_id=f"RouteScenario_{index}", status=status,
                       scores=route_scores(rc, counts, outside_pct), infractions=texts,
                       duration_game_s=10.0, duration_system_s=20.0, route_length_m=length_m)


@pytest.mark.parametrize(("counts", "outside_pct", "expected"), [
    ({}, 0.0, 1.0),
    ({"collisions_pedestrian": 1, "collisions_vehicle": 2, "red_light": 1}, 0.0, 0.5 * 0.6 * 0.6 * 0.7),
    ({"collisions_layout": 1, "stop_infraction": 1}, 0.0, 0.65 * 0.8),
    ({"red_light": 3}, 0.0, 0.7 ** 3),
    ({"collisions_vehicle": 1}, 20.0, 0.6 * 0.8),
    ({}, 12.5, 0.875),
    # ending infractions carry no penalty of their own
    ({"route_dev": 1, "route_timeout": 1, "vehicle_blocked": 1, "outside_route_lanes": 1}, 0.0, 1.0),
])
def test_infraction_penalty_is_the_product_of_penalties(counts: dict[str, int], outside_pct: float,
                                                         expected: float) -> None:
    assert infraction_penalty(counts, outside_pct) == pytest.approx(expected, rel=1e-12)


def test_route_scores_match_a_leaderboard_record() -> None:
    # 1 pedestrian, 2 vehicle collisions, 1 red light at RC 63.0877 %: IS 0.126, DS 7.949
    scores = route_scores(63.08768703721207, {"collisions_pedestrian": 1, "collisions_vehicle": 2, "red_light": 1})
    assert scores.score_penalty == pytest.approx(0.126)
    assert scores.score_composed == pytest.approx(7.949048566688721)
    assert scores.score_route == 63.08768703721207


def test_driving_score_scales_with_route_completion_below_100() -> None:
    scores = route_scores(40.0, {"collisions_layout": 2}, outside_route_lanes_pct=10.0)
    assert scores.score_penalty == pytest.approx(0.65 ** 2 * 0.9)
    assert scores.score_composed == pytest.approx(40.0 * 0.65 ** 2 * 0.9)


def test_longest6_stop_penalty_override() -> None:
    penalties = {"collisions_pedestrian": 0.5, "collisions_vehicle": 0.6, "collisions_layout": 0.65,
                 "red_light": 0.7, "stop_infraction": 1.0}
    assert infraction_penalty({"stop_infraction": 4, "red_light": 1}, penalties=penalties) == pytest.approx(0.7)


@pytest.mark.parametrize("bad", [
    lambda: infraction_penalty({"collision_car": 1}),
    lambda: infraction_penalty({"red_light": -1}),
    lambda: infraction_penalty({}, 101.0),
    lambda: route_scores(100.5, {}),
])
def test_bad_inputs_raise(bad) -> None:
    with pytest.raises(ValueError):
        bad()


def test_global_scores_are_plain_means_over_total_routes() -> None:
    records = [make_record(0, 100.0),
               make_record(1, 50.0, {"collisions_vehicle": 1}, status="Failed - Agent got blocked"),
               make_record(2, 80.0, {"red_light": 1, "collisions_pedestrian": 1})]
    g = global_record(records)
    assert g.scores.score_route == pytest.approx((100 + 50 + 80) / 3)
    assert g.scores.score_penalty == pytest.approx((1.0 + 0.6 + 0.35) / 3)
    assert g.scores.score_composed == pytest.approx((100 + 30 + 28) / 3)
    assert g.status == "Failed"
    assert g.exceptions == (("RouteScenario_1", 1, "Failed - Agent got blocked"),)
    # routes not recorded yet count as zero, as the leaderboard divides by the total
    assert mean_scores(records, 6).score_route == pytest.approx(230 / 6)
    with pytest.raises(ValueError):
        mean_scores(records, 2)


def test_all_completed_has_no_exceptions_and_std_dev_is_sample_std() -> None:
    records = [make_record(0, 100.0), make_record(1, 100.0, {"collisions_vehicle": 1})]
    g = global_record(records)
    assert g.status == "Completed" and g.exceptions == ()
    # means RC 100, IS 0.8, DS 80; deviations 0.2 and 20 each way, over n - 1 = 1
    assert g.scores_std_dev == Scores(0.0, pytest.approx(math.sqrt(2 * 0.2 ** 2)),
                                      pytest.approx(math.sqrt(2 * 20.0 ** 2)))
    assert global_record(records[:1]).scores_std_dev is None


def test_infractions_per_km_single_route_matches_a_leaderboard_file() -> None:
    record = make_record(0, 63.08768703721207, {"collisions_pedestrian": 1, "collisions_vehicle": 2, "red_light": 1,
                                                "vehicle_blocked": 1}, length_m=737.4217028017997)
    per_km = infractions_per_km([record])
    assert per_km["collisions_pedestrian"] == pytest.approx(2.149510048380469)
    assert per_km["collisions_vehicle"] == pytest.approx(4.299020096760938)
    assert per_km["vehicle_blocked"] == pytest.approx(2.149510048380469)
    assert per_km["collisions_layout"] == 0.0


def test_infractions_per_km_sums_per_route_rates_with_a_1_m_floor() -> None:
    a = make_record(0, 50.0, {"red_light": 1}, length_m=2000.0)  # 1 km driven
    b = make_record(1, 100.0, {"red_light": 1}, length_m=500.0)  # 0.5 km driven
    c = make_record(2, 0.0, {"collisions_vehicle": 1}, length_m=800.0)  # 0 km -> counts as 0.001 km
    assert driven_km(a) == pytest.approx(1.0) and driven_km(c) == pytest.approx(0.001)
    per_km = infractions_per_km([a, b, c])
    assert per_km["red_light"] == pytest.approx(1 / 1.0 + 1 / 0.5)
    assert per_km["collisions_vehicle"] == pytest.approx(1000.0)
