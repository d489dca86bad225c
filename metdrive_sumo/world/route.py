"""Route planning on a SUMO net: edges -> dense 1 m points, commands and sparse target points.

The net must be read with ``sumolib.net.readNet(path, withInternal=True,
withPedestrianConnections=True)``. Routes are for passenger cars: sidewalks and turnarounds are
never used. Commands follow CARLA's RoadOption: a turn command covers the junction's internal lanes
and the approach before it; a junction whose incoming edge has only one way on is a road bend
(LANE_FOLLOW). Sparse target points lie where CARLA's downsampled route puts them: at each
junction's entry and exit (the approach does not move them) and at most ``TARGET_SPACING_M`` apart.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Sequence
from dataclasses import replace
from itertools import pairwise

import numpy as np
import sumolib

from metdrive_sumo.errors import UserError
from metdrive_sumo.types import POINT_SPACING_M, Command, Route

VCLASS = "passenger"
TARGET_SPACING_M = 50.0
APPROACH_M = 20.0  # a turn command starts this far before the junction
LANE_CHANGE_START_AFTER_M = 10.0  # a lane change starts this far into the edge (queues form at its end) ...
LANE_CHANGE_M = 30.0  # ... is spread over this distance ...
LANE_CHANGE_END_BEFORE_M = 20.0  # ... and ends at the latest this far before the end of the edge
END_SNAP_M = 0.05  # a remainder shorter than this moves the last point onto the goal

_DIRECTION_COMMAND = {"l": Command.LEFT, "L": Command.LEFT, "t": Command.LEFT,
                      "r": Command.RIGHT, "R": Command.RIGHT, "s": Command.STRAIGHT}

Net = sumolib.net.Net
Edge = sumolib.net.edge.Edge
Lane = sumolib.net.lane.Lane
Connection = sumolib.net.connection.Connection


class RouteError(UserError):
    """A route that cannot be planned: unknown edge, unreachable goal, impossible length."""


# ---------------------------------------------------------------- the road graph for cars


MAX_TURN_RAD = math.radians(135.0)  # sharper turns are hairpins no car takes in one sweep


def _is_u_turn(edge: Edge, to_edge: Edge) -> bool:
    if edge.getFromNode() is to_edge.getToNode() and edge.getToNode() is to_edge.getFromNode():
        return True
    (ax, ay), (bx, by) = edge.getShape()[-2:]
    (cx, cy), (dx, dy) = to_edge.getShape()[:2]
    turn_rad = math.atan2(dy - cy, dx - cx) - math.atan2(by - ay, bx - ax)
    return abs(math.atan2(math.sin(turn_rad), math.cos(turn_rad))) > MAX_TURN_RAD


def _connections(edge: Edge, to_edge: Edge) -> list[Connection]:
    """Car connections from ``edge`` to ``to_edge``, without turnarounds."""
    if _is_u_turn(edge, to_edge):
        return []
    return [c for c in edge.getConnections(to_edge) if c.getDirection() != "t"
            and c.allows(VCLASS) and c.getFromLane().allows(VCLASS) and c.getToLane().allows(VCLASS)]


def _successors(edge: Edge) -> dict[Edge, list[Connection]]:
    found = {to_edge: _connections(edge, to_edge) for to_edge in edge.getOutgoing()}
    return {to_edge: conns for to_edge, conns in found.items() if conns}


def _is_drivable(edge: Edge) -> bool:
    return edge.getFunction() == "" and any(lane.allows(VCLASS) for lane in edge.getLanes())


def _shape_length_m(shape: Sequence[tuple[float, float]]) -> float:
    return sum(math.dist(a, b) for a, b in pairwise(shape))


def _via_lanes(net: Net, conn: Connection) -> list[Lane]:
    """The internal junction lanes a connection drives through, in order."""
    lanes = []
    via_id = conn.getViaLaneID()
    while via_id:
        lane = net.getLane(via_id)
        lanes.append(lane)
        via_id = lane.getOutgoing()[0].getViaLaneID() if lane.getOutgoing() else ""
    return lanes


def _edge_length_m(edge: Edge) -> float:
    return _shape_length_m(next(lane for lane in edge.getLanes() if lane.allows(VCLASS)).getShape())


def _step_cost_m(net: Net, conns: list[Connection], to_edge: Edge) -> float:
    via_m = min(sum(_shape_length_m(lane.getShape()) for lane in _via_lanes(net, c)) for c in conns)
    return via_m + _edge_length_m(to_edge)


def _dijkstra(net: Net, start: Edge, goal: Edge | None = None, blocked: frozenset[Edge] = frozenset(),
              max_cost_m: float = math.inf) -> dict[Edge, tuple[float, Edge | None]]:
    """Shortest driving distances (m, from the end of ``start``, up to ``max_cost_m``) and predecessors."""
    best: dict[Edge, tuple[float, Edge | None]] = {start: (0.0, None)}
    queue = [(0.0, start.getID(), start)]
    done: set[Edge] = set()
    while queue:
        cost, _, edge = heapq.heappop(queue)
        if cost > max_cost_m:
            break
        if edge in done:
            continue
        done.add(edge)
        if edge is goal:
            break
        for to_edge, conns in _successors(edge).items():
            if to_edge in blocked or to_edge in done:
                continue
            new_cost = cost + _step_cost_m(net, conns, to_edge)
            if to_edge not in best or new_cost < best[to_edge][0]:
                best[to_edge] = (new_cost, edge)
                heapq.heappush(queue, (new_cost, to_edge.getID(), to_edge))
    return {edge: best[edge] for edge in done}


def _path_to(tree: dict[Edge, tuple[float, Edge | None]], goal: Edge) -> list[Edge]:
    path = [goal]
    while (pred := tree[path[-1]][1]) is not None:
        path.append(pred)
    return path[::-1]


def _drivable_edge(net: Net, edge_id: str) -> Edge:
    if not net.hasEdge(edge_id):
        raise RouteError(f"unknown edge {edge_id!r}")
    edge = net.getEdge(edge_id)
    if not _is_drivable(edge):
        raise RouteError(f"edge {edge_id!r} is not a road for passenger cars")
    return edge


# ---------------------------------------------------------------- public planning API


def plan_route(net: Net, start_edge: str, goal_edge: str, start_pos_m: float | None = None) -> Route:
    """The shortest car route from ``start_edge`` (at ``start_pos_m`` or its start) to the end of ``goal_edge``."""
    return route_through(net, (start_edge, goal_edge), start_pos_m)


def route_through(net: Net, edges: Sequence[str], start_pos_m: float | None = None) -> Route:
    """A route through ``edges`` in order: edges that do not follow each other are joined by
    shortest paths, a repeated edge counts once."""
    if not edges:
        raise RouteError("a route needs at least one edge")
    waypoints = [_drivable_edge(net, edge_id) for edge_id in edges]
    path = [waypoints[0]]
    for goal in waypoints[1:]:
        if goal in _successors(path[-1]):
            path.append(goal)
            continue
        tree = _dijkstra(net, path[-1], goal)
        if goal not in tree:
            raise RouteError(f"edge {goal.getID()!r} is unreachable by car from {path[-1].getID()!r}")
        path += _path_to(tree, goal)[1:]
    return _build_route(net, path, start_pos_m)


ROUTE_LENGTH_FACTOR = 1.6  # a random route of L metres is L to 1.6 L long
PATH_SEARCH_STEPS = 20_000  # edges a small net's exhaustive search expands at most


def random_route(net: Net, length_m: float, rng: np.random.Generator,
                 max_length_factor: float = ROUTE_LENGTH_FACTOR, attempts: int = 20) -> Route:
    """A random car route of ``length_m`` to ``max_length_factor * length_m``, no edge driven twice.

    Random shortest-path legs are tried first; if they find nothing (a small or odd net), every
    route the net has is searched (up to ``PATH_SEARCH_STEPS``) and one in the window is drawn, or
    the error names the lengths the net's routes have."""
    if not length_m > 0 or max_length_factor < 1:
        raise RouteError(f"route length must be > 0 and max_length_factor >= 1, got {length_m}, {max_length_factor}")
    max_length_m = length_m * max_length_factor
    starts = sorted((e for e in net.getEdges(withInternal=False) if _is_drivable(e) and _successors(e)),
                    key=Edge.getID)
    for _ in range(attempts if starts else 0):
        path = _random_path(net, starts[rng.integers(len(starts))], length_m, max_length_m, rng)
        if path is not None:
            route = _build_route(net, path, None)
            if length_m <= route.length_m <= max_length_m:
                return route
    fitting, shortest, longest = _search_paths(net, starts, length_m, max_length_m)
    routes = [route for route in (_build_route(net, path, None) for path in fitting)
              if length_m <= route.length_m <= max_length_m]
    if routes:
        return routes[rng.integers(len(routes))]
    found = "it has no car route" if longest is None else (
        f"its car routes found are {_build_route(net, shortest, None).length_m:.0f} to "
        f"{_build_route(net, longest, None).length_m:.0f} m long")
    raise RouteError(f"no car route of {length_m:.0f} to {max_length_m:.0f} m in this net: {found}")


def _search_paths(net: Net, starts: list[Edge], length_m: float, max_length_m: float,
                  keep: int = 100) -> tuple[list[list[Edge]], list[Edge] | None, list[Edge] | None]:
    """Depth-first over the routes of two or more edges (no edge twice, none extended past the
    window): up to ``keep`` that end in the window, and the shortest and the longest found, in at
    most ``PATH_SEARCH_STEPS`` expansions."""
    steps: dict[Edge, list[tuple[Edge, float]]] = {}
    fitting: list[list[Edge]] = []
    shortest: tuple[float, list[Edge]] | None = None
    longest: tuple[float, list[Edge]] | None = None
    budget = PATH_SEARCH_STEPS
    stack = [([start], _edge_length_m(start)) for start in reversed(starts)]
    while stack and budget > 0:
        path, total_m = stack.pop()
        budget -= 1
        if len(path) > 1:
            if shortest is None or total_m < shortest[0]:
                shortest = (total_m, path)
            if longest is None or total_m > longest[0]:
                longest = (total_m, path)
            if length_m <= total_m <= max_length_m and len(fitting) < keep:
                fitting.append(path)
        if total_m > max_length_m:
            continue
        if path[-1] not in steps:
            steps[path[-1]] = sorted(((to_edge, _step_cost_m(net, conns, to_edge))
                                      for to_edge, conns in _successors(path[-1]).items()),
                                     key=lambda step: step[0].getID(), reverse=True)
        for to_edge, cost_m in steps[path[-1]]:
            if to_edge not in path:
                stack.append((path + [to_edge], total_m + cost_m))
    return fitting, shortest and shortest[1], longest and longest[1]


def _random_path(net: Net, start: Edge, length_m: float, max_length_m: float,
                 rng: np.random.Generator) -> list[Edge] | None:
    """Shortest-path legs to random goals, never re-entering an edge, until the length is reached."""
    path, total_m = [start], _edge_length_m(start)
    while True:
        tree = _dijkstra(net, path[-1], blocked=frozenset(path), max_cost_m=max_length_m - total_m)
        reachable = sorted((e for e, (cost, _) in tree.items() if e is not path[-1] and total_m + cost <= max_length_m),
                           key=Edge.getID)
        finishing = [e for e in reachable if total_m + tree[e][0] >= length_m + 2 * END_SNAP_M]
        pool = finishing or reachable
        if not pool:
            return None
        goal = pool[rng.integers(len(pool))]
        path += _path_to(tree, goal)[1:]
        total_m += tree[goal][0]
        if finishing:
            return path


# ---------------------------------------------------------------- geometry of the dense line


def _choose_connections(edges: list[Edge]) -> list[Connection]:
    """One connection per edge transition, keeping lane changes few (greedy, rightmost first)."""
    chosen: list[Connection] = []
    for edge, to_edge in pairwise(edges):
        entered = chosen[-1].getToLane().getIndex() if chosen else 0
        chosen.append(min(_connections(edge, to_edge),
                          key=lambda c: (abs(c.getFromLane().getIndex() - entered), c.getFromLane().getIndex())))
    return chosen


def _cumulative_fraction(shape: np.ndarray) -> np.ndarray:
    cum = np.r_[0.0, np.cumsum(np.hypot(*np.diff(shape, axis=0).T))]
    return cum / cum[-1]


def _at_fraction(shape: np.ndarray, fraction: np.ndarray, f: np.ndarray) -> np.ndarray:
    return np.column_stack([np.interp(f, fraction, shape[:, 0]), np.interp(f, fraction, shape[:, 1])])


def _edge_line(lane_in: Lane, lane_out: Lane, start_frac: float) -> tuple[np.ndarray, np.ndarray]:
    """The centre line over one edge from ``start_frac`` of its length, changing lanes smoothly
    from ``lane_in`` to ``lane_out``; returns points and, per point, 0 (lane_in) or 1 (lane_out)."""
    shape_a = np.asarray(lane_in.getShape(), float)
    frac_a = _cumulative_fraction(shape_a)
    if lane_in is lane_out:
        keep = frac_a > start_frac
        line = np.vstack([_at_fraction(shape_a, frac_a, np.array([start_frac])), shape_a[keep]])
        return line, np.zeros(len(line), np.int64)
    shape_b = np.asarray(lane_out.getShape(), float)
    frac_b = _cumulative_fraction(shape_b)
    length_m = _shape_length_m(lane_in.getShape())
    end_limit = max(1.0 - LANE_CHANGE_END_BEFORE_M / length_m, 0.7)
    begin_f = max(start_frac, min(LANE_CHANGE_START_AFTER_M / length_m, 0.3))
    end_f = min(begin_f + LANE_CHANGE_M / length_m, end_limit)
    if end_f - begin_f < 1.0 / length_m:  # no room left on this edge: change over what remains
        begin_f, end_f = start_frac, max(end_limit, min(start_frac + 1.0 / length_m, 1.0))
    f = np.linspace(begin_f, end_f, max(2, math.ceil((end_f - begin_f) * length_m / 0.5) + 1))
    u = (f - begin_f) / (end_f - begin_f)
    w = (u * u * (3.0 - 2.0 * u))[:, None]
    blend = (1.0 - w) * _at_fraction(shape_a, frac_a, f) + w * _at_fraction(shape_b, frac_b, f)
    before = shape_a[(frac_a > start_frac) & (frac_a < begin_f)]
    after = shape_b[frac_b > end_f]
    if start_frac < begin_f:
        before = np.vstack([_at_fraction(shape_a, frac_a, np.array([start_frac])), before])
    line = np.vstack([before, blend, after])
    owner = np.r_[np.zeros(len(before), np.int64), (w[:, 0] >= 0.5).astype(np.int64), np.ones(len(after), np.int64)]
    return line, owner


def _resample(line: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points exactly ``POINT_SPACING_M`` apart (straight-line distance) along a polyline, and the
    index of the polyline segment each lies on. The last point is the polyline's end."""
    xs, ys = line[:, 0].tolist(), line[:, 1].tolist()
    r2 = POINT_SPACING_M * POINT_SPACING_M
    px, py = xs[0], ys[0]
    ax, ay = px, py
    out_x, out_y, out_seg = [px], [py], [0]
    j, last = 0, len(xs) - 1
    while True:
        while j < last and (xs[j + 1] - px) ** 2 + (ys[j + 1] - py) ** 2 < r2:
            j += 1
            ax, ay = xs[j], ys[j]
        if j == last:
            break
        dx, dy, fx, fy = xs[j + 1] - ax, ys[j + 1] - ay, ax - px, ay - py
        a, b, c = dx * dx + dy * dy, 2.0 * (fx * dx + fy * dy), fx * fx + fy * fy - r2
        t = (-b + math.sqrt(max(b * b - 4.0 * a * c, 0.0))) / (2.0 * a)
        px, py = ax + t * dx, ay + t * dy
        ax, ay = px, py
        out_x.append(px), out_y.append(py), out_seg.append(j)
    if math.hypot(xs[-1] - px, ys[-1] - py) < END_SNAP_M and len(out_x) > 1:
        out_x.pop(), out_y.pop(), out_seg.pop()
    out_x.append(xs[-1]), out_y.append(ys[-1]), out_seg.append(max(last - 1, 0))
    return np.column_stack([out_x, out_y]), np.asarray(out_seg)


def _build_route(net: Net, edges: list[Edge], start_pos_m: float | None) -> Route:
    conns = _choose_connections(edges)
    first = conns[0].getFromLane() if conns else next(lane for lane in edges[0].getLanes() if lane.allows(VCLASS))
    start_frac = 0.0
    if start_pos_m is not None:
        if not 0.0 <= start_pos_m < first.getLength():
            raise RouteError(f"start position {start_pos_m} m is outside edge {edges[0].getID()!r} "
                             f"(length {first.getLength():.1f} m)")
        start_frac = start_pos_m / first.getLength()
    lanes: list[Lane] = []  # every lane the line passes, indexed by ``owner``
    lane_commands: list[Command] = []
    lines, owners = [], []
    lane_in = first
    for i, edge in enumerate(edges):
        lane_out = conns[i].getFromLane() if i < len(conns) else lane_in
        line, owner = _edge_line(lane_in, lane_out, start_frac if i == 0 else 0.0)
        lines.append(line)
        owners.append(owner + len(lanes))
        edge_lanes = [lane_in] if lane_in is lane_out else [lane_in, lane_out]
        lanes += edge_lanes
        lane_commands += [Command.LANE_FOLLOW] * len(edge_lanes)
        if i < len(conns):
            command = Command.LANE_FOLLOW  # a junction without a choice is a bend of the road
            if len(_successors(edge)) > 1:
                command = _DIRECTION_COMMAND.get(conns[i].getDirection(), Command.STRAIGHT)
            for via in _via_lanes(net, conns[i]):
                lines.append(np.asarray(via.getShape(), float))
                owners.append(np.full(len(lines[-1]), len(lanes)))
                lanes.append(via)
                lane_commands.append(command)
            lane_in = conns[i].getToLane()
    points, segment = _resample(np.vstack(lines))
    owner = np.concatenate(owners)[segment + 1]
    commands = np.asarray(lane_commands, np.int8)[owner]
    target_index = _target_indices(commands)  # before the approaches: targets at the junctions themselves
    _extend_turn_approaches(commands)
    step = np.gradient(points, axis=0)
    lane_ids = [lane.getID() for lane in lanes]
    return Route(
        edges=tuple(edge.getID() for edge in edges),
        points_xy_m=points,
        heading_rad=np.arctan2(step[:, 1], step[:, 0]),
        lane_ids=tuple(lane_ids[k] for k in owner.tolist()),
        commands=commands,
        target_xy_m=points[target_index],
        target_commands=commands[target_index],
        target_point_index=target_index,
        point_spacing_m=POINT_SPACING_M,
    )


def _extend_turn_approaches(commands: np.ndarray) -> None:
    """Give the ``APPROACH_M`` of lane following before each turn the turn's command (in place)."""
    follow = commands == Command.LANE_FOLLOW
    approach = int(round(APPROACH_M / POINT_SPACING_M))
    for start in (np.flatnonzero(~follow[1:] & follow[:-1]) + 1).tolist():
        if commands[start] in (Command.LEFT, Command.RIGHT):
            lo = max(start - approach, 0)
            other = np.flatnonzero(~follow[lo:start])
            commands[lo + (other[-1] + 1 if len(other) else 0):start] = commands[start]


TARGET_RULES = ("junctions", "approaches", "junctions-7.5m")
LEADERBOARD_HANDOVER_M = 7.5  # TransFuser's route planner hands a target on within its min_distance of 7.5 m


def with_target_rule(route: Route, rule: str) -> Route:
    """``route`` with its sparse targets placed by ``rule``: "junctions" (as planned: at each junction's
    entry and exit, as CARLA's downsampled route) or "approaches" (the project's first rule: at the command changes
    once each turn's command covers its ``APPROACH_M`` approach, so a turn's target moves past the
    junction that far before it; straight crossings keep theirs at the entry) or "junctions-7.5m" (the
    junction targets, each handed on ``LEADERBOARD_HANDOVER_M`` before it is reached instead of 4 m: a
    car waiting at a stop line, its centre about 5 m before it, then always holds the junction's exit)."""
    if rule not in TARGET_RULES:
        raise ValueError(f"unknown target rule {rule!r}; choose one of {', '.join(TARGET_RULES)}")
    if rule == "junctions":
        return route
    if rule == "junctions-7.5m":
        return replace(route, target_handover_m=LEADERBOARD_HANDOVER_M)
    index = _target_indices(route.commands)
    return replace(route, target_xy_m=route.points_xy_m[index], target_commands=route.commands[index],
                   target_point_index=index)


def _target_indices(commands: np.ndarray) -> np.ndarray:
    """Dense indices of the sparse targets: the start, every command change, the goal, and
    evenly spaced points in between so that none is more than ``TARGET_SPACING_M`` from the next."""
    changes = np.flatnonzero(commands[1:] != commands[:-1]) + 1
    anchors = np.unique(np.r_[0, changes, len(commands) - 1])
    max_gap = int(TARGET_SPACING_M / POINT_SPACING_M)
    pieces = [np.linspace(a, b, math.ceil((b - a) / max_gap) + 1).round().astype(np.int64)[:-1]
              for a, b in pairwise(anchors.tolist())]
    return np.r_[np.concatenate(pieces) if pieces else np.zeros(0, np.int64), anchors[-1]].astype(np.int64)


# ---------------------------------------------------------------- helpers for the loop


def nearest_index(route: Route, xy_m: np.ndarray, hint_index: int, window_m: float = 30.0) -> int:
    """Index of the dense point nearest ``xy_m`` within ``window_m`` of ``hint_index`` along the route."""
    window = int(math.ceil(window_m / POINT_SPACING_M))
    hint_index = min(max(hint_index, 0), len(route.points_xy_m) - 1)
    lo = max(0, hint_index - window)
    near = route.points_xy_m[lo:hint_index + window + 1]
    return lo + int(np.argmin(np.sum((near - np.asarray(xy_m, float)) ** 2, axis=1)))


def route_lane_ids(net: Net, route: Route) -> frozenset[str]:
    """Lanes counted as on route: every car lane of the route's edges and every car lane inside the
    junctions it crosses or ends at (SUMO may place the ego on any overlapping internal lane; CARLA does not
    judge lanes inside junctions either)."""
    edges = [net.getEdge(edge_id) for edge_id in route.edges]
    lanes = {lane.getID() for edge in edges for lane in edge.getLanes() if lane.allows(VCLASS)}
    crossed = {edge.getToNode().getID() for edge in edges}  # the last: the ego's front ends inside it
    for edge in net.getEdges(withInternal=True):
        if edge.getFunction() == "internal" and edge.getID()[1:].rsplit("_", 1)[0] in crossed:
            lanes.update(lane.getID() for lane in edge.getLanes() if lane.allows(VCLASS))
    return frozenset(lanes | set(route.lane_ids))
