"""The towns with real netconvert, sumolib and sumo: character, connectivity, cache and errors."""

from __future__ import annotations

import random
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import sumolib

from metdrive_sumo.control import ControllerConfig
from metdrive_sumo.hashing import file_sha256, net_sha256
from metdrive_sumo.world.towns import (NETWORKS_DIR, TOWNS, NetError, build_town, netconvert_binary, resolve_net,
                                       sumo_home, town_info)

MIN_LIGHTS = {"town01": 6, "town02": 6, "town03": 10, "town05": 10, "town10": 10}  # the others: 2
ONE_LANE_TOWNS = ("town01", "town02")
MULTI_LANE_TOWNS = ("town03", "town05", "town10")
HIGHWAY_TOWNS = ("town04", "town06")


@pytest.fixture(scope="session")
def nets() -> dict[str, sumolib.net.Net]:
    return {name: sumolib.net.readNet(str(build_town(name)), withInternal=True) for name in TOWNS}


def car_edges(net: sumolib.net.Net) -> list[sumolib.net.edge.Edge]:
    return [e for e in net.getEdges() if e.getFunction() == "" and e.allows("passenger")]


def driving_lanes(edge: sumolib.net.edge.Edge) -> list[sumolib.net.lane.Lane]:
    return [lane for lane in edge.getLanes() if lane.allows("passenger")]


def test_sources_are_what_the_generator_writes(tmp_path: Path) -> None:
    subprocess.run([sys.executable, str(NETWORKS_DIR / "generate.py"), "--out", str(tmp_path)], check=True)
    generated = sorted(p.name for p in tmp_path.iterdir())
    assert generated == ["roads.typ.xml"] + sorted(f"{t}.{k}.xml" for t in TOWNS for k in ("edg", "nod"))
    for name in generated:
        assert (tmp_path / name).read_text() == (NETWORKS_DIR / name).read_text(), f"rerun generate.py: {name}"


@pytest.mark.parametrize("name", TOWNS)
def test_signalized_junctions_with_crossings_and_sidewalks(nets: dict[str, sumolib.net.Net], name: str) -> None:
    net = nets[name]
    signalized = [n for n in net.getNodes() if n.getType() == "traffic_light"]
    assert len(net.getTrafficLights()) == len(signalized) >= MIN_LIGHTS.get(name, 2)
    crossings_at = {e.getFromNode().getID() for e in net.getEdges() if e.getFunction() == "crossing"}
    assert {n.getID() for n in signalized} <= crossings_at
    sidewalks = [lane for e in net.getEdges() if e.getFunction() == "" for lane in e.getLanes()
                 if lane.allows("pedestrian") and not lane.allows("passenger")]
    assert sum(lane.getLength() for lane in sidewalks) > 500.0


@pytest.mark.parametrize("name", TOWNS)
def test_lanes_and_speeds_match_the_character(nets: dict[str, sumolib.net.Net], name: str) -> None:
    edges = car_edges(nets[name])
    lanes_per_edge = {len(driving_lanes(e)) for e in edges}
    if name in ONE_LANE_TOWNS:
        assert lanes_per_edge == {1}
        for e in edges:  # one lane each way: every street has its opposite edge
            assert any(o.getToNode() == e.getFromNode() for o in e.getToNode().getOutgoing())
    if name in MULTI_LANE_TOWNS:
        assert max(lanes_per_edge) >= 2
        assert sum(len(driving_lanes(e)) >= 2 for e in edges) > len(edges) / 2
    widths = {lane.getWidth() for e in edges for lane in driving_lanes(e)}
    assert 3.2 <= min(widths) and max(widths) <= 3.5
    speeds = {round(e.getSpeed(), 2) for e in edges}
    assert 13.89 in speeds and max(speeds) <= 30.0
    assert (max(speeds) >= 25.0) == (name in HIGHWAY_TOWNS)


def reachable(start: sumolib.net.edge.Edge, allowed: set, forward: bool) -> set:
    seen, todo = {start}, [start]
    while todo:
        edge = todo.pop()
        for nxt in (edge.getAllowedOutgoing if forward else edge.getAllowedIncoming)("passenger"):
            if nxt in allowed and nxt not in seen:
                seen.add(nxt)
                todo.append(nxt)
    return seen


@pytest.mark.parametrize("name", TOWNS)
def test_strongly_connected_for_cars_without_turnarounds(nets: dict[str, sumolib.net.Net], name: str) -> None:
    edges = set(car_edges(nets[name]))
    start = min(edges, key=lambda e: e.getID())
    assert reachable(start, edges, forward=True) == edges
    assert reachable(start, edges, forward=False) == edges
    directions = {c.getDirection() for e in edges for conns in e.getOutgoing().values() for c in conns}
    assert not directions & {"t", "T"}


@pytest.mark.parametrize("name", TOWNS)
def test_one_km_routes_without_repeating_an_edge(nets: dict[str, sumolib.net.Net], name: str) -> None:
    edges = sorted(car_edges(nets[name]), key=lambda e: e.getID())
    rng = random.Random(0)
    for start in rng.sample(edges, 5):
        route, length_m = [start], start.getLength()
        while length_m < 1000.0:  # greedy walk to the successor not yet used, never turning around
            options = sorted((e for e in start.getAllowedOutgoing("passenger") if e not in route),
                             key=lambda e: e.getID())
            assert options, f"{name}: walk from {route[0].getID()} stuck after {length_m:.0f} m"
            start = rng.choice(options)
            route.append(start)
            length_m += start.getLength()


def longest_stop_s(phases: list, link: int) -> float:
    """The longest cyclic run of yellow and red of one link: what a car stopping at yellow waits."""
    longest_s = run_s = 0.0
    for phase in phases * 2:
        run_s = run_s + phase.duration if phase.state[link] in "yr" else 0.0
        longest_s = max(longest_s, run_s)
    return min(longest_s, sum(phase.duration for phase in phases))


@pytest.mark.parametrize("name", ["town01", "town02", "town05", "town10"])  # T and cross junctions only
def test_lights_turn_green_before_the_creep_rule_drives_on(name: str) -> None:
    net = sumolib.net.readNet(str(build_town(name)), withPrograms=True)
    for light in net.getTrafficLights():
        for program in light.getPrograms().values():
            phases = program.getPhases()
            longest_s = max(longest_stop_s(phases, link) for link in range(len(phases[0].state)))
            assert longest_s < ControllerConfig.stuck_time_s, f"{light.getID()} holds a car {longest_s:.0f} s"


def test_town_info_reports_the_character() -> None:
    infos = {name: town_info(name) for name in TOWNS}
    assert infos["town02"].size_x_m * infos["town02"].size_y_m < infos["town01"].size_x_m * infos["town01"].size_y_m
    assert 400 <= infos["town02"].size_x_m <= 600 and 200 <= infos["town02"].size_y_m <= 400
    assert infos["town07"].traffic_lights < min(i.traffic_lights for n, i in infos.items() if n != "town07")
    for name, info in infos.items():
        assert info.name == name and info.junctions >= info.traffic_lights and info.crossings > 0
        assert info.lane_km > 4.0 and max(info.size_x_m, info.size_y_m) >= 400.0
        assert (info.max_driving_lanes == 1) == (name in ONE_LANE_TOWNS + ("town07",))
    assert town_info("Town02") == infos["town02"]


def test_cache_is_reused() -> None:
    first = build_town("town02")
    before = first.stat()
    second = build_town("town02")
    assert second == first and second.stat().st_ino == before.st_ino and second.stat().st_mtime_ns == before.st_mtime_ns
    assert resolve_net("town02") == first and resolve_net(first) == first


def copy_town(name: str, networks_dir: Path) -> None:
    for source in ("roads.typ.xml", f"{name}.nod.xml", f"{name}.edg.xml"):
        shutil.copy(NETWORKS_DIR / source, networks_dir / source)


def test_cache_is_invalidated_by_a_source_change(tmp_path: Path) -> None:
    copy_town("town02", tmp_path)
    first = build_town("town02", tmp_path)
    nodes = tmp_path / "town02.nod.xml"
    nodes.write_text(nodes.read_text().replace('x="400.0" y="0.0"', 'x="380.0" y="0.0"', 1))
    second = build_town("town02", tmp_path)
    assert second != first and second.parent == tmp_path / ".cache"
    assert not first.exists()  # the stale build is removed
    moved = sumolib.net.readNet(str(second)).getNode("r0c1").getCoord()
    original = sumolib.net.readNet(str(build_town("town02"))).getNode("r0c1").getCoord()
    assert moved[0] == pytest.approx(original[0] - 20.0)


def test_the_same_town_built_in_two_checkouts_hashes_alike(tmp_path: Path) -> None:
    """Run manifests hash nets without netconvert's header (build time, input paths): a run started in
    one checkout resumes in another, or after the net cache was rebuilt."""
    builds = []
    for checkout in ("a", "b"):
        (tmp_path / checkout).mkdir()
        copy_town("town02", tmp_path / checkout)
        builds.append(build_town("town02", tmp_path / checkout))
    assert file_sha256(builds[0]) != file_sha256(builds[1])
    assert net_sha256(builds[0]) == net_sha256(builds[1]) == net_sha256(build_town("town02"))
    copy_town("town01", tmp_path / "a")
    assert net_sha256(build_town("town01", tmp_path / "a")) != net_sha256(builds[0])


def test_failed_build_names_the_error_and_leaves_no_file(tmp_path: Path) -> None:
    copy_town("town02", tmp_path)
    edges = tmp_path / "town02.edg.xml"
    edges.write_text(edges.read_text().replace('to="r0c1"', 'to="nowhere"', 1))
    with pytest.raises(NetError, match=r"^netconvert failed on town02: Error: .*nowhere") as err:
        build_town("town02", tmp_path)
    assert "\n" not in str(err.value)
    assert list((tmp_path / ".cache").iterdir()) == []


def test_xodr_is_converted_and_cached(tmp_path: Path) -> None:
    xodr = tmp_path / "town02.xodr"
    subprocess.run([str(netconvert_binary()), "--sumo-net-file", str(build_town("town02")),
                    "--opendrive-output", str(xodr)], check=True, capture_output=True)
    net_path = resolve_net(xodr, tmp_path)
    assert net_path.parent == tmp_path / ".cache" and resolve_net(xodr, tmp_path) == net_path
    converted, original = town_info(net_path), town_info("town02")
    assert converted.traffic_lights == original.traffic_lights and converted.crossings > 0
    assert converted.max_driving_lanes == 1
    assert converted.lane_km == pytest.approx(original.lane_km, rel=0.1)


@pytest.mark.parametrize(("content", "spec", "message"), [
    (None, "town99", r"^unknown town 'town99' \(known: town01, .*town10\)$"),
    (None, "missing.net.xml", r"^net file not found: .*missing\.net\.xml$"),
    (None, "missing.xodr", r"^net file not found: .*missing\.xodr$"),
    ("<net version='1.20'><edge id='a'", "broken.net.xml", r"^cannot read net .*broken\.net\.xml: SAXParseException"),
    ("<net><edge id='a'/></net>", "old.net.xml", r"^cannot read net .*old\.net\.xml: KeyError 'version'$"),
    ("<routes/>", "routes.net.xml", r"^cannot read net .*routes\.net\.xml: it has no edges$"),
    ("not xml at all", "junk.xodr", r"^netconvert failed on .*junk\.xodr: Error: "),
    ("<nodes/>", "town02.nod.xml", r"^unsupported net .*town02\.nod\.xml.*: expected a town name"),
])
def test_bad_specs_raise_one_line_net_errors(tmp_path: Path, content: str | None, spec: str, message: str) -> None:
    path = tmp_path / spec
    if content is not None:
        path.write_text(content)
    with pytest.raises(NetError, match=message) as err:
        resolve_net(spec if spec == "town99" else path, tmp_path)
    assert "\n" not in str(err.value) and isinstance(err.value, ValueError)


@pytest.mark.parametrize("name", TOWNS)
def test_sixty_seconds_of_dense_traffic_without_teleports(nets: dict[str, sumolib.net.Net], name: str,
                                                          tmp_path: Path) -> None:
    edges = sorted((e.getID() for e in car_edges(nets[name])))
    rng = random.Random(1)
    vehicles = round(10 * town_info(name).lane_km)  # 10 cars per lane-km, inserted over the minute
    trips = [f'  <trip id="v{i}" depart="{60.0 * i / vehicles:.2f}" from="{a}" to="{b}" departLane="best" '
             f'departPos="random" departSpeed="max"/>'
             for i, (a, b) in enumerate(rng.sample(edges, 2) for _ in range(vehicles))]
    (tmp_path / "trips.xml").write_text("<routes>\n" + "\n".join(trips) + "\n</routes>\n")
    subprocess.run([str(sumo_home() / "bin" / "sumo"), "-n", str(build_town(name)), "-r", str(tmp_path / "trips.xml"),
                    "--end", "60", "--step-length", "0.1", "--seed", "1", "--no-step-log", "--no-warnings",
                    "--collision.check-junctions", "true", "--statistic-output", str(tmp_path / "stats.xml"),
                    "--summary-output", str(tmp_path / "summary.xml")], check=True, capture_output=True)
    stats = ET.parse(tmp_path / "stats.xml").getroot()
    last = ET.parse(tmp_path / "summary.xml").getroot().findall("step")[-1]
    assert stats.find("teleports").get("total") == "0"
    assert int(stats.find("vehicles").get("inserted")) >= 0.9 * vehicles
    assert float(last.get("meanSpeed")) > 1.5  # moving, not gridlocked (town10, its 8 m corners and 10 s greens: 2 m/s)
