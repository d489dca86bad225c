"""Each leaderboard detector fires on a staged drive and stays silent on a clean one.

Hand-built snapshot sequences along a straight route on the x axis (1 m points, goal at x = L).
The ego box is 4.6 m x 1.9 m, so its front bumper is at x + 2.3.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from metdrive_sumo.evaluation.criteria import (
    CriteriaConfig, CriteriaError, RouteCriteria, RouteEnd, boxes_overlap,
)
from metdrive_sumo.types import Actors, ActorKind, EgoState, LightInfo, Route, Snapshot

LANE, LANES = "e0_0", frozenset({"e0_0", "e0_1"})
NO_OBSTACLES = np.zeros((0, 5))
V, P, B = ActorKind.VEHICLE, ActorKind.PEDESTRIAN, ActorKind.BICYCLE


def straight_route(length_m: int = 200) -> Route:
    n = length_m + 1
    points = np.column_stack([np.arange(n, dtype=float), np.zeros(n)])
    return Route(edges=("e0",), points_xy_m=points, heading_rad=np.zeros(n), lane_ids=(LANE,) * n,
                 commands=np.full(n, 4, np.int8), target_xy_m=points[[-1]], target_commands=np.array([4], np.int8),
                 target_point_index=np.array([n - 1]))


def actors(*rows: tuple) -> Actors:
    """Rows of (id, kind, x, y, heading_rad, length_m, width_m[, speed_mps])."""
    if not rows:
        return Actors.empty()
    ids, kind, x, y, h, length, width, speed = zip(*(row if len(row) == 8 else (*row, 0.0) for row in rows))
    n = len(rows)
    return Actors(ids=tuple(ids), kind=np.array(kind, np.int8), xy_m=np.column_stack([x, y]).astype(float),
                  heading_rad=np.array(h, float), length_m=np.array(length, float), width_m=np.array(width, float),
                  height_m=np.full(n, 1.5), speed_mps=np.array(speed, float), color_rgb=np.zeros((n, 3), np.uint8))


def snap(t: float, x: float, y: float = 0.0, speed: float = 10.0, others: Actors | None = None,
         light: LightInfo | None = None, lane: str = LANE, heading: float = 0.0, length_m: int = 200) -> Snapshot:
    return Snapshot(time_s=t, ego=EgoState(x, y, heading, speed), actors=others or Actors.empty(), tls_states={},
                    ego_light=light, route_index=int(np.clip(math.floor(x), 0, length_m)), ego_lane_id=lane)


def criteria(length_m: int = 200, obstacles: np.ndarray = NO_OBSTACLES, dt_s: float = 0.05) -> RouteCriteria:
    return RouteCriteria(straight_route(length_m), LANES, obstacles, dt_s)


def keys(crit: RouteCriteria) -> list[str]:
    return [i.key for i in crit.infractions]


def test_clean_drive_completes_with_full_score() -> None:
    pole = np.array([[120.0, -3.5, 0.0, 0.3, 0.3]])
    crit = criteria(obstacles=pole)
    t, x = 0.0, 3.0
    while not crit.finished:
        others = actors(("beside", V, x, 3.2, 0.0, 4.6, 1.9),  # adjacent lane, 1.3 m gap
                        ("oncoming", V, 200 - x, 3.5, math.pi, 4.6, 1.9),
                        ("walker", P, 80.0, -5.0, math.pi / 2, 0.5, 0.5),
                        ("bike", B, x + 8.0, -2.2, 0.0, 1.8, 0.6))
        light = LightInfo("J1", 0, "G", 100.0 - (x + 2.3)) if x + 2.3 < 110 else None
        assert crit.update(snap(t, x, others=others, light=light)) == []
        t, x = t + 0.05, x + 0.5
    assert crit.end is RouteEnd.COMPLETED and crit.infractions == ()
    record = crit.record("RouteScenario_0", 0, duration_system_s=1.5)
    assert record.status == "Completed"
    assert (record.scores.score_route, record.scores.score_penalty, record.scores.score_composed) == (100, 1, 100)
    assert all(texts == () for texts in record.infractions.values())
    assert record.route_length_m == 200 and record.duration_game_s == pytest.approx(t - 0.05)


def test_rear_end_into_a_stopped_car_counts_once() -> None:
    crit = criteria()
    parked = actors(("veh1", V, 60.0, 0.0, 0.0, 4.6, 1.9))
    t = 0.0
    for x in [*np.arange(40.0, 58.0, 0.4), *[58.0] * 40]:  # drives into it, then stays pushed against it
        crit.update(snap(t, float(x), others=parked))
        t += 0.05
    assert keys(crit) == ["collisions_vehicle"]
    text = crit.infractions[0].text
    assert re.fullmatch(r"Agent collided against object with type=vehicle\.car and id=veh1 "
                        r"at \(x=55\.\d+, y=0\.0, z=0\.0\)", text), text


@pytest.mark.parametrize(("lateral_m", "hit"), [(1.8, True), (-1.8, True), (1.95, False), (3.2, False)])
def test_side_swipe_with_an_adjacent_lane_car(lateral_m: float, hit: bool) -> None:
    crit = criteria()
    for step in range(5):
        x = 50.0 + 0.5 * step
        crit.update(snap(0.05 * step, x, others=actors(("side", V, x + 1.0, lateral_m, 0.02, 4.6, 1.9))))
    assert keys(crit) == (["collisions_vehicle"] if hit else [])


def test_pedestrian_and_bicycle_and_layout_collisions() -> None:
    pole = np.array([[150.0, 1.0, 0.0, 0.4, 0.4]])
    crit = criteria(obstacles=pole)
    crit.update(snap(0.0, 50.0, others=actors(("ped7", P, 52.5, 0.5, 1.5, 0.5, 0.5))))
    crit.update(snap(1.0, 100.0, others=actors(("bike3", B, 100.0, -1.2, 0.0, 1.8, 0.6))))
    crit.update(snap(2.0, 150.0))
    assert keys(crit) == ["collisions_pedestrian", "collisions_vehicle", "collisions_layout"]
    assert "type=walker.pedestrian and id=ped7" in crit.infractions[0].text
    assert "type=vehicle.bicycle and id=bike3" in crit.infractions[1].text
    assert "type=static.obstacle and id=obstacle_0" in crit.infractions[2].text
    record = crit.record("r", 0, 0.0)
    assert record.scores.score_penalty == pytest.approx(0.5 * 0.6 * 0.65)


def test_collisions_near_an_earlier_one_are_ignored() -> None:
    crit = criteria()
    two = actors(("a", V, 50.0, 1.8, 0.0, 4.6, 1.9), ("b", V, 50.0, -1.8, 0.0, 4.6, 1.9))
    crit.update(snap(0.0, 50.0, others=two))  # both at once: the second is within 3 m of the first
    crit.update(snap(0.5, 52.0, others=actors(("c", V, 55.0, 0.0, 0.0, 4.6, 1.9))))  # 2 m on: ignored
    crit.update(snap(1.0, 54.0, others=actors(("d", V, 57.0, 0.0, 0.0, 4.6, 1.9))))  # 4 m on: counted
    assert [i.other_id for i in crit.infractions] == ["a", "d"]


def test_same_actor_is_ignored_for_5_s_after_the_hit() -> None:
    crit = criteria()
    t, x = 0.0, 20.0
    while t < 7.0:  # a truck grinds along the ego's side for 7 s
        crit.update(snap(t, x, others=actors(("truck", V, x, 1.9, 0.0, 12.0, 2.5))))
        t, x = t + 0.05, x + 0.5
    times = [i.time_s for i in crit.infractions]
    assert keys(crit) == ["collisions_vehicle"] * 2
    assert times[0] == 0.0 and times[1] == pytest.approx(5.05)


def test_fast_pass_between_updates_is_caught_by_sub_steps() -> None:
    walker = actors(("ped", P, 52.5, 0.0, 0.0, 0.5, 0.5))
    swept = criteria(dt_s=0.05)  # updates 0.5 s apart: 10 simulation steps checked in between
    swept.update(snap(0.0, 46.0, speed=28.0, others=walker))
    swept.update(snap(0.5, 60.0, speed=28.0, others=walker))
    assert keys(swept) == ["collisions_pedestrian"]
    assert swept.infractions[0].time_s == pytest.approx(0.15)
    unswept = criteria(dt_s=0.5)  # one check per update misses it: neither pose overlaps
    unswept.update(snap(0.0, 46.0, speed=28.0, others=walker))
    unswept.update(snap(0.5, 60.0, speed=28.0, others=walker))
    assert keys(unswept) == []


@pytest.mark.parametrize(("speed_mps", "hit"), [(40.0, True), (0.0, False)])
def test_actor_crossing_between_updates_is_swept_unless_it_jumped(speed_mps: float, hit: bool) -> None:
    crit = criteria(dt_s=0.05)
    crit.update(snap(0.0, 50.0, speed=0.0, others=actors(("car", V, 53.0, -10.0, math.pi / 2, 4.6, 1.9, speed_mps))))
    crit.update(snap(0.5, 50.0, speed=0.0, others=actors(("car", V, 53.0, 10.0, math.pi / 2, 4.6, 1.9, speed_mps))))
    # at 40 m/s it crossed the ego's nose; standing still it can only have been teleported
    assert keys(crit) == (["collisions_vehicle"] if hit else [])


def drive_through_light(states: str | list[str], xs: list[float]) -> RouteCriteria:
    """Ego front bumper against a stop line at x = 100 (reported until 10 m past it)."""
    crit = criteria()
    states = [states] * len(xs) if isinstance(states, str) else states
    for step, (x, state) in enumerate(zip(xs, states)):
        distance_m = 100.0 - (x + 2.3)
        light = LightInfo("J1", 2, state, distance_m) if distance_m >= -10 else None
        crit.update(snap(0.05 * step, x, light=light))
    return crit


def test_red_light_run_counts_once_at_the_stop_line() -> None:
    crit = drive_through_light("r", list(np.arange(80.0, 115.0, 0.5)))
    assert keys(crit) == ["red_light"]
    infraction = crit.infractions[0]
    assert infraction.other_id == "J1" and 100.0 <= infraction.x_m < 100.5
    assert re.fullmatch(r"Agent ran a red light J1 at \(x=100\.\d+, y=0\.0, z=0\.0\)", infraction.text)


@pytest.mark.parametrize("state", ["G", "g", "y", "o"])
def test_no_red_light_infraction_when_not_red(state: str) -> None:
    assert keys(drive_through_light(state, list(np.arange(80.0, 115.0, 0.5)))) == []


def test_stop_before_the_line_then_go_on_green() -> None:
    xs = [*np.arange(80.0, 96.5, 0.5), *[96.5] * 60, *np.arange(96.5, 115.0, 0.5)]
    states = ["r"] * (len(xs) - 37) + ["G"] * 37  # green once it starts moving again
    assert keys(drive_through_light(states, [float(x) for x in xs])) == []


def test_light_turning_red_after_the_ego_crossed_is_no_infraction() -> None:
    xs = list(np.arange(90.0, 110.0, 0.5))
    states = ["G" if x + 2.3 < 101.0 else "r" for x in xs]
    assert keys(drive_through_light(states, xs)) == []


def test_rocking_across_a_red_line_counts_once() -> None:
    xs = [96.0, 97.0, 98.0, 96.5, 98.0, 96.5, 98.0, 99.0]  # front bumper crosses x = 100 three times
    assert keys(drive_through_light("r", xs)) == ["red_light"]


def test_route_deviation_ends_the_route() -> None:
    crit = criteria()
    crit.update(snap(0.0, 50.0, y=29.0))
    assert not crit.finished
    crit.update(snap(0.05, 50.0, y=31.0))
    assert crit.end is RouteEnd.DEVIATED and keys(crit) == ["route_dev"]
    assert crit.infractions[0].text == "Agent deviated from the route at (x=50.0, y=31.0, z=0.0)"
    assert crit.record("r", 0, 0.0).status == "Failed - Agent deviated from the route"
    with pytest.raises(CriteriaError, match="already ended"):
        crit.update(snap(0.1, 50.0))


def test_driving_out_of_route_for_30_pct_of_it_is_a_deviation() -> None:
    crit = criteria()
    t, x = 0.0, 0.0
    while not crit.finished and x < 100:
        crit.update(snap(t, x, y=20.0))  # 20 m beside the route: past the 15 m safe distance
        t, x = t + 0.1, x + 1.0
    assert crit.end is RouteEnd.DEVIATED
    assert crit.infractions[0].x_m == 61.0  # more than 60 m (30 % of 200 m) out of route


def test_blocked_after_180_s_below_0_1_mps() -> None:
    crit = criteria(length_m=1000, dt_s=1.0)  # timeout 805 s
    for t in range(181):
        crit.update(snap(float(t), 50.0, speed=0.05, length_m=1000))
    assert not crit.finished  # 180 s is not yet more than 180 s
    crit.update(snap(181.0, 50.0, speed=0.0, length_m=1000))
    assert crit.end is RouteEnd.BLOCKED and keys(crit) == ["vehicle_blocked"]
    assert crit.infractions[0].text == "Agent got blocked at (x=50.0, y=0.0, z=0.0)"
    assert crit.record("r", 0, 0.0).status == "Failed - Agent got blocked"


def test_moving_in_between_resets_the_blocked_timer() -> None:
    crit = criteria(length_m=1000, dt_s=1.0)
    for t in range(340):
        crit.update(snap(float(t), 50.0, speed=0.2 if t == 170 else 0.0, length_m=1000))
    assert not crit.finished


def test_route_timeout() -> None:
    crit = criteria(dt_s=0.5)
    assert crit.timeout_s == int(0.8 * 200 + 5) == 165
    t = 0.0
    while not crit.finished:
        crit.update(snap(t, 3.0 + 0.5 * t, speed=0.5))
        t += 0.5
    assert t - 0.5 == 165.0 and crit.end is RouteEnd.TIMED_OUT
    record = crit.record("r", 3, 0.0)
    assert record.infractions["route_timeout"] == ("Route timeout.",)
    assert record.status == "Failed - Agent timed out"
    assert record.scores.score_route == pytest.approx(100 * math.floor(3.0 + 0.5 * 165) / 200)


def test_route_completion_below_100_and_outside_stop() -> None:
    crit = criteria()
    for step, x in enumerate(np.arange(3.0, 150.5, 0.5)):
        crit.update(snap(0.05 * step, float(x)))
    record = crit.record("r", 0, 0.0, failure="Simulation crashed")
    assert record.scores.score_route == 75.0 and record.scores.score_composed == 75.0
    assert record.status == "Failed - Simulation crashed" and crit.record("r", 0, 0.0).status == "Failed"


@pytest.mark.parametrize(("x", "y", "completed"), [(198.0, 0.0, False), (199.0, 0.0, True), (199.0, 12.0, False)])
def test_completion_needs_over_99_pct_and_10_m_from_the_goal(x: float, y: float, completed: bool) -> None:
    crit = criteria()
    crit.update(snap(0.0, x, y=y))
    assert crit.finished is completed
    assert crit.route_completion_pct == (100.0 if completed else math.floor(x) / 2)


def test_outside_route_lanes_share_and_penalty() -> None:
    crit = criteria()
    t, x = 0.0, 3.0
    while not crit.finished:
        lane = "" if 70 <= x < 75 else "-e0_0" if 50 <= x < 90 else LANE  # opposite lane, briefly off-road
        crit.update(snap(t, x, lane=lane))
        t, x = t + 0.05, x + 0.5
    assert crit.infractions == ()  # the outside share is reported once, in the record
    record = crit.record("r", 0, 0.0)
    assert record.infractions["outside_route_lanes"] == (
        "Agent went outside its route lanes for about 40.0 meters (20.1% of the completed route)",)
    assert record.scores.score_penalty == pytest.approx(1 - 40 / 199)
    assert record.scores.score_composed == pytest.approx(100 * (1 - 40 / 199))


def test_bad_inputs_raise_clear_errors() -> None:
    crit = criteria()
    crit.update(snap(1.0, 10.0))
    with pytest.raises(CriteriaError, match="does not follow"):
        crit.update(snap(1.0, 10.5))
    with pytest.raises(CriteriaError, match="route_index"):
        crit.update(Snapshot(2.0, EgoState(10.0, 0.0, 0.0, 1.0), Actors.empty(), {}, route_index=201))
    with pytest.raises(CriteriaError, match="obstacles"):
        RouteCriteria(straight_route(), LANES, np.zeros((3, 4)), 0.05)
    with pytest.raises(CriteriaError, match="on_route_lanes"):
        RouteCriteria(straight_route(), frozenset(), NO_OBSTACLES, 0.05)
    with pytest.raises(ValueError, match="blocked_time_s"):
        CriteriaConfig(blocked_time_s=0.0)


def test_boxes_overlap_uses_oriented_boxes() -> None:
    ego = np.array([0.0, 0.0, 0.0, 4.6, 1.9])
    diamond = lambda x, y: [x, y, math.pi / 4, 2.0, 2.0]  # noqa: E731  a 2 m square turned 45 degrees
    boxes = np.array([diamond(3.1, 1.7),  # its bounding box overlaps the ego's, the square does not
                      diamond(2.9, 1.5),  # corner cut into the ego's front corner
                      [0.0, 1.9, 0.0, 4.6, 1.9],  # touching side by side
                      [0.0, 1.85, 0.0, 4.6, 1.9],
                      [0.0, 0.0, math.pi / 2, 4.6, 1.9]])
    assert boxes_overlap(ego, boxes).tolist() == [False, True, False, True, True]
    assert boxes_overlap(ego, np.zeros((0, 5))).shape == (0,)
