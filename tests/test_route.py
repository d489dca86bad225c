"""Route planning on real SUMO nets built with netgenerate / netconvert."""

from __future__ import annotations

import math
import subprocess
import sys
from itertools import groupby, pairwise
from pathlib import Path

import numpy as np
import pytest
import sumolib

from metdrive_sumo.data.features import next_target, to_ego_frame
from metdrive_sumo.types import Command
from metdrive_sumo.world.route import (RouteError, nearest_index, plan_route, random_route, route_lane_ids,
                                       route_through, with_target_rule)

BIN = Path(sys.executable).parent


def _read(path: Path) -> sumolib.net.Net:
    return sumolib.net.readNet(str(path), withInternal=True, withPedestrianConnections=True)


def _grid(directory: Path, lanes: int, turnarounds: bool = False) -> sumolib.net.Net:
    path = directory / f"grid{lanes}{'t' if turnarounds else ''}.net.xml"
    subprocess.run([BIN / "netgenerate", "--grid", "--grid.number", "4", "--grid.length", "120", "-L", str(lanes),
                    "--tls.guess", "true", "--sidewalks.guess", "--no-turnarounds", str(not turnarounds).lower(),
                    "-o", str(path)], check=True, capture_output=True)
    return _read(path)


@pytest.fixture(scope="module")
def nets(tmp_path_factory: pytest.TempPathFactory) -> dict[str, sumolib.net.Net]:
    directory = tmp_path_factory.mktemp("nets")
    return {"two_lane": _grid(directory, 2), "one_lane": _grid(directory, 1),
            "turnarounds": _grid(directory, 1, turnarounds=True)}


@pytest.fixture(params=["two_lane", "one_lane"])
def net(request: pytest.FixtureRequest, nets: dict[str, sumolib.net.Net]) -> sumolib.net.Net:
    return nets[request.param]


def _check_geometry(net: sumolib.net.Net, route, lane_changes: bool = False) -> None:
    steps = np.hypot(*np.diff(route.points_xy_m, axis=0).T)
    np.testing.assert_allclose(steps[:-1], 1.0, atol=1e-6)
    assert 0.0 < steps[-1] <= 1.05
    turn = np.angle(np.exp(1j * np.diff(route.heading_rad)))
    assert np.abs(turn).max() < 0.5, "heading jumps"  # grid corners turn on a radius of ~3 m
    chord = np.arctan2(*np.diff(route.points_xy_m, axis=0)[:, ::-1].T)
    assert np.abs(np.angle(np.exp(1j * (route.heading_rad[1:] - chord)))).max() < 0.3
    assert len(route.lane_ids) == len(route.points_xy_m) == len(route.commands) == len(route.heading_rad)
    for lane_id, xy in zip(route.lane_ids, route.points_xy_m):
        lane = net.getLane(lane_id)
        assert lane.allows("passenger")
        distance = sumolib.geomhelper.distancePointToPolygon(tuple(xy), lane.getShape(), perpendicular=False)
        assert distance < (2.0 if lane_changes else 1e-6), lane_id
    assert [e for e, _ in groupby(lane_id.rsplit("_", 1)[0] for lane_id in route.lane_ids
                                  if not lane_id.startswith(":"))] == list(route.edges)


def _check_targets(route) -> None:
    index = route.target_point_index
    np.testing.assert_array_equal(route.target_xy_m, route.points_xy_m[index])
    np.testing.assert_array_equal(route.target_commands, route.commands[index])
    assert index[0] == 0 and index[-1] == len(route.points_xy_m) - 1
    assert np.all(np.diff(index) > 0)
    assert np.hypot(*np.diff(route.target_xy_m, axis=0).T).max() <= 50.0 + 0.05
    in_turning_junction = np.array([lane_id.startswith(":") for lane_id in route.lane_ids]) \
        & (route.commands != Command.LANE_FOLLOW)
    entries_and_exits = np.flatnonzero(in_turning_junction[1:] != in_turning_junction[:-1]) + 1
    assert set(entries_and_exits.tolist()) <= set(index.tolist())  # where CARLA's downsampled route has them


@pytest.mark.parametrize(("goal", "command"), [("B1A1", Command.LEFT), ("B1C1", Command.RIGHT),
                                               ("B1B2", Command.STRAIGHT)])
def test_commands_at_a_grid_junction(net: sumolib.net.Net, goal: str, command: Command) -> None:
    route = plan_route(net, "B0B1", goal)
    assert route.edges == ("B0B1", goal)
    _check_geometry(net, route)
    _check_targets(route)
    in_junction = np.array([lane_id.startswith(":B1_") for lane_id in route.lane_ids])
    first, last = np.flatnonzero(in_junction)[[0, -1]]
    assert np.all(route.commands[in_junction] == command)
    approach = 20 if command != Command.STRAIGHT else 0
    assert np.all(route.commands[first - approach:first] == command)
    assert np.all(route.commands[:first - approach] == Command.LANE_FOLLOW)
    assert np.all(route.commands[last + 1:] == Command.LANE_FOLLOW)
    assert [c for c, _ in groupby(route.target_commands.tolist())] == [Command.LANE_FOLLOW, command,
                                                                       Command.LANE_FOLLOW]
    ahead_of_the_junction = route.target_point_index[route.target_point_index < first]
    assert not np.isin(ahead_of_the_junction, np.arange(first - approach, first)).any()  # not at the approach
    assert first in route.target_point_index and last + 1 in route.target_point_index
    start_lane = net.getLane(route.lane_ids[0]).getShape()
    goal_lane = net.getLane(route.lane_ids[-1]).getShape()
    np.testing.assert_allclose(route.points_xy_m[0], start_lane[0])
    np.testing.assert_allclose(route.target_xy_m[-1], goal_lane[-1])


@pytest.mark.parametrize(("goal", "moves"), [("B1C1", True), ("B1B2", False)])
def test_the_approach_rule_moves_a_turn_target_past_the_junction_20_m_before_it(
        net: sumolib.net.Net, goal: str, moves: bool) -> None:
    route = plan_route(net, "B0B1", goal)
    old = with_target_rule(route, "approaches")
    assert with_target_rule(route, "junctions") is route
    first = int(np.flatnonzero([lane_id.startswith(":B1_") for lane_id in route.lane_ids])[0])
    np.testing.assert_array_equal(old.target_xy_m, old.points_xy_m[old.target_point_index])
    assert (first - 20 in old.target_point_index) == moves  # the right turn's approach starts a target ...
    assert (first in old.target_point_index) != moves  # ... instead of the junction's entry; straight: unchanged
    with pytest.raises(ValueError, match="unknown target rule"):
        with_target_rule(route, "nearest")


def test_the_7_5_m_rule_keeps_the_junction_targets_and_hands_each_on_7_5_m_before_it(net: sumolib.net.Net) -> None:
    route = plan_route(net, "B0B1", "B1C1")
    early = with_target_rule(route, "junctions-7.5m")
    np.testing.assert_array_equal(early.target_xy_m, route.target_xy_m)
    entry = int(np.flatnonzero([lane_id.startswith(":B1_") for lane_id in route.lane_ids])[0])
    entry_target = int(np.flatnonzero(route.target_point_index == entry)[0])
    five_m_before = entry - 5  # where a car waiting at the stop line has its centre
    np.testing.assert_array_equal(next_target(route, five_m_before)[0], route.target_xy_m[entry_target])
    np.testing.assert_array_equal(next_target(early, five_m_before)[0], route.target_xy_m[entry_target + 1])
    np.testing.assert_array_equal(next_target(early, entry - 8)[0], route.target_xy_m[entry_target])


def test_a_bend_without_choice_is_lane_follow(net: sumolib.net.Net) -> None:
    route = plan_route(net, "A1A0", "A0B0")  # the grid corner A0 turns left, but it is the only way on
    assert any(lane_id.startswith(":A0_") for lane_id in route.lane_ids)
    assert np.all(route.commands == Command.LANE_FOLLOW)
    assert len(route.target_commands) == 6 and np.all(route.target_commands == Command.LANE_FOLLOW)


def test_lane_change_before_a_left_turn_is_smooth(nets: dict[str, sumolib.net.Net]) -> None:
    net = nets["two_lane"]
    route = route_through(net, ["B0B1", "B1B2", "B2A2"])  # enters B1B2 on the right lane, turns left at B2
    _check_geometry(net, route, lane_changes=True)
    on_edge = np.array([lane_id.startswith("B1B2_") for lane_id in route.lane_ids])
    lanes = [lane_id for lane_id, _ in groupby(np.array(route.lane_ids)[on_edge].tolist())]
    assert lanes == ["B1B2_1", "B1B2_2"]
    x = route.points_xy_m[on_edge, 0]
    assert np.all(np.diff(x) <= 1e-9) and np.abs(np.diff(x)).max() < 0.2  # drifts left, no jump
    y = route.points_xy_m[on_edge, 1]
    start_y = net.getLane("B1B2_1").getShape()[0][1]
    assert x[0] != x[-1]  # early in the edge: 10 m in, over 30 m, far from the queue at its end
    assert np.allclose(x[y <= start_y + 10.0 - 1e-6], x[0]) and np.allclose(x[y >= start_y + 40.0 + 1e-6], x[-1])


def test_route_through_joins_distant_edges_and_start_position(net: sumolib.net.Net) -> None:
    route = route_through(net, ["A0A1", "C2C3"], start_pos_m=30.0)
    assert route.edges[0] == "A0A1" and route.edges[-1] == "C2C3"
    assert all(net.getEdge(a).getToNode() is net.getEdge(b).getFromNode() for a, b in pairwise(route.edges))
    _check_geometry(net, route, lane_changes=True)
    _check_targets(route)
    lane = net.getLane(route.lane_ids[0])
    position, distance = lane.getClosestLanePosAndDist(tuple(route.points_xy_m[0]))
    assert distance < 1e-6 and position == pytest.approx(30.0, abs=1e-6)


def test_routes_never_turn_around(nets: dict[str, sumolib.net.Net]) -> None:
    net = nets["turnarounds"]
    assert any(c.getDirection() == "t" for e in net.getEdges() for cs in e.getOutgoing().values() for c in cs)
    route = plan_route(net, "B0B1", "B1B0")  # a U-turn at B1 would be the shortest
    assert len(route.edges) > 3
    for seed in range(5):
        edges = [net.getEdge(e) for e in random_route(net, 800.0, np.random.default_rng(seed)).edges]
        assert not any(a.getFromNode() is b.getToNode() and a.getToNode() is b.getFromNode()
                       for a, b in pairwise(edges))


def test_random_route_length_and_determinism(net: sumolib.net.Net) -> None:
    routes = [random_route(net, 1000.0, np.random.default_rng(seed)) for seed in (7, 7, 8, 9)]
    assert routes[0].edges == routes[1].edges
    np.testing.assert_array_equal(routes[0].points_xy_m, routes[1].points_xy_m)
    assert len({r.edges for r in routes}) >= 3
    for route in routes:
        assert 1000.0 <= route.length_m <= 1600.0
        assert len(set(route.edges)) == len(route.edges)
        _check_geometry(net, route, lane_changes=True)
        _check_targets(route)


def test_route_errors(net: sumolib.net.Net, tmp_path: Path) -> None:
    with pytest.raises(RouteError, match="unknown edge 'nope'"):
        plan_route(net, "nope", "B1B2")
    with pytest.raises(RouteError, match="not a road"):
        plan_route(net, ":B1_0", "B1B2")
    with pytest.raises(RouteError, match="outside edge"):
        plan_route(net, "B0B1", "B1B2", start_pos_m=500.0)
    with pytest.raises(RouteError, match="no car route of 50000"):
        random_route(net, 50_000.0, np.random.default_rng(0))
    (tmp_path / "n.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="100" y="0"/>'
                                        '<node id="c" x="0" y="50"/><node id="d" x="100" y="50"/></nodes>')
    (tmp_path / "n.edg.xml").write_text('<edges><edge id="ab" from="a" to="b"/><edge id="cd" from="c" to="d"/>'
                                        '</edges>')
    subprocess.run([BIN / "netconvert", "-n", tmp_path / "n.nod.xml", "-e", tmp_path / "n.edg.xml",
                    "-o", tmp_path / "n.net.xml"], check=True, capture_output=True)
    split = _read(tmp_path / "n.net.xml")
    with pytest.raises(RouteError, match="'cd' is unreachable by car from 'ab'"):
        plan_route(split, "ab", "cd")
    with pytest.raises(RouteError, match="no car route"):
        random_route(split, 50.0, np.random.default_rng(0))
    assert plan_route(split, "ab", "ab").length_m == pytest.approx(100.0, abs=1.0)


def test_nearest_index_follows_the_hint_on_a_self_crossing_route(nets: dict[str, sumolib.net.Net]) -> None:
    net = nets["one_lane"]
    route = route_through(net, ["A1B1", "B1C1", "C1C2", "C2B2", "B2B1", "B1B0"])  # crosses junction B1 twice
    centre = np.array(net.getNode("B1").getCoord())
    d = np.hypot(*(route.points_xy_m - centre).T)
    first_pass = int(np.argmin(np.where(np.arange(len(d)) < len(d) // 2, d, np.inf)))
    second_pass = int(np.argmin(np.where(np.arange(len(d)) >= len(d) // 2, d, np.inf)))
    assert second_pass - first_pass > 300
    assert abs(nearest_index(route, centre, hint_index=second_pass - 10) - second_pass) <= 3
    assert abs(nearest_index(route, centre, hint_index=first_pass + 10) - first_pass) <= 3
    point = route.points_xy_m[first_pass + 17] + [0.3, -0.2]
    assert nearest_index(route, point, hint_index=first_pass) == first_pass + 17
    assert nearest_index(route, route.points_xy_m[-1], hint_index=len(d) + 50) == len(d) - 1


def test_to_ego_frame() -> None:
    ego = np.array([10.0, 5.0])
    points = np.array([[10.0, 7.0], [8.0, 5.0], [13.0, 5.0]])
    np.testing.assert_allclose(to_ego_frame(points, *ego, math.pi / 2), [[2, 0], [0, 2], [0, -3]], atol=1e-12)
    np.testing.assert_allclose(to_ego_frame(points[0], *ego, 0.0), [0, 2], atol=1e-12)


def test_offset_from_the_centre_line_is_signed_and_between_points(net: sumolib.net.Net) -> None:
    route = route_through(net, ["A0A1", "C2C3"], start_pos_m=30.0)
    i = 20
    (x_m, y_m), heading_rad = route.points_xy_m[i], route.heading_rad[i]
    left = np.array([-math.sin(heading_rad), math.cos(heading_rad)])
    assert route.offset_m(i, x_m, y_m) == pytest.approx(0.0, abs=1e-9)
    assert route.offset_m(i, *(route.points_xy_m[i] + 0.7 * left)) == pytest.approx(0.7, abs=1e-6)
    assert route.offset_m(i, *(route.points_xy_m[i] - 1.2 * left)) == pytest.approx(-1.2, abs=1e-6)
    halfway = (route.points_xy_m[i] + route.points_xy_m[i + 1]) / 2  # on the line, not at a point
    assert route.offset_m(i, *halfway) == pytest.approx(0.0, abs=1e-6)


def test_route_lane_ids(nets: dict[str, sumolib.net.Net]) -> None:
    net = nets["two_lane"]
    route = plan_route(net, "B0B1", "B1B2")
    lanes = route_lane_ids(net, route)
    assert {"B0B1_1", "B0B1_2", "B1B2_1", "B1B2_2"} <= lanes and "B0B1_0" not in lanes  # 0 is the sidewalk
    straight_vias = {c.getViaLaneID() for c in net.getEdge("B0B1").getConnections(net.getEdge("B1B2"))}
    assert len(straight_vias) == 2 and straight_vias <= lanes
    left_vias = {c.getViaLaneID() for c in net.getEdge("B0B1").getConnections(net.getEdge("B1A1"))}
    assert left_vias <= lanes  # inside a crossed junction every car lane counts, as CARLA does not judge there
    assert not {lane.getID() for lane in net.getEdge("B1B0").getLanes()} & lanes  # the opposite direction
    assert not any(lane.startswith(":C1_") for lane in lanes)  # a junction the route does not reach
    assert set(route.lane_ids) <= lanes


def test_a_net_too_small_for_the_length_names_the_lengths_its_routes_have(tmp_path: Path, bad_input) -> None:
    path = tmp_path / "one_junction.net.xml"  # one light, four 60 m arms: every route is 115-120 m
    subprocess.run([BIN / "netgenerate", "--grid", "--grid.x-number", "1", "--grid.y-number", "1",
                    "--grid.attach-length", "60", "--tls.guess", "true", "--no-turnarounds", "true", "-o", str(path)],
                   check=True, capture_output=True)
    net = _read(path)
    with pytest.raises(RouteError, match="no car route of 300 to 480 m in this net: its car routes found are "
                                         "115 to 120 m long"):
        random_route(net, 300.0, np.random.default_rng(0))
    with pytest.raises(RouteError, match="its car routes found are 115 to 120 m long"):
        random_route(net, 50.0, np.random.default_rng(0))  # too short for it, too
    routes = [random_route(net, 118.0, np.random.default_rng(seed)) for seed in range(4)]  # only the 120 m ones fit
    assert all(118.0 <= route.length_m <= 121.0 and len(route.edges) == 2 for route in routes)
    bad_input("run", "--net", str(path), "--route-length", "300", "--agent", "expert", cwd=tmp_path,
              message="no car route of 300 to 480 m in this net: its car routes found are 115 to 120 m long")
