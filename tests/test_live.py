"""`run --live` as a viewer sees it: a real subprocess, a real WebSocket client, the recording's channels."""

from __future__ import annotations

import json
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from mcap.reader import make_reader

from foxglove_client import receive
from metdrive_sumo.cli import main
from metdrive_sumo.data.channels import JSON_SCHEMAS
from metdrive_sumo.data.topics import CAMERA, EGO, LIDAR, SCENE, TF, WAYPOINTS
from metdrive_sumo.data.live import RealtimePacer
from metdrive_sumo.types import Actors, EgoState, Snapshot

ROUTE = ("--net", "town02", "--seed", "4", "--route-length", "200", "--traffic", "light", "--quiet")
LAYOUT = Path(__file__).parents[1] / "docs" / "foxglove-layout.json"


def run_live(cwd: Path, *args: str, wanted: set[str]) -> tuple[subprocess.CompletedProcess, dict, dict]:
    """`metdrive-sumo run ... --live --live-port 0` with a viewer connected as soon as it prints its URL."""
    process = subprocess.Popen([sys.executable, "-m", "metdrive_sumo.cli", "run", *args, "--live", "--live-port", "0"],
                               cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        first = process.stdout.readline()
        assert first.startswith("live: open foxglove://open?ds=foxglove-websocket&ds.url=ws://127.0.0.1:"), first
        url = first.split()[-1]
        assert url.startswith("ws://127.0.0.1:") and f"ds.url={url} " in first
        channels, counts = receive(url, wanted, timeout_s=120)
        stdout, stderr = process.communicate(timeout=300)
    finally:
        process.kill()
    return subprocess.CompletedProcess(process.args, process.returncode, first + stdout, stderr), channels, counts


def run(cwd: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "metdrive_sumo.cli", "run", *args], cwd=cwd, capture_output=True,
                          text=True, timeout=300)


def route_record(results: Path) -> dict:
    """The results file without the fields of when and how fast it ran."""
    data = json.loads(results.read_text())
    for record in data["_checkpoint"]["records"]:
        del record["meta"]["duration_system"]
        del record["timestamp"]
    return data


def mcap_channels(path: Path) -> dict[str, tuple[str, str, str]]:
    summary = make_reader(path.open("rb")).get_summary()
    return {c.topic: (c.message_encoding, summary.schemas[c.schema_id].name, summary.schemas[c.schema_id].encoding)
            for c in summary.channels.values()}


def test_live_serves_the_recordings_channels_and_drives_the_same_route(tmp_path: Path) -> None:
    done, channels, counts = run_live(tmp_path, *ROUTE, "--agent", "expert", "--out", "live", "--record", "ep.mcap",
                                      wanted={CAMERA, LIDAR, EGO, TF, SCENE})
    assert done.returncode == 0, done.stderr
    assert all(counts[topic] >= 1 for topic in (CAMERA, LIDAR, EGO, TF, SCENE)), counts
    assert channels[CAMERA]["schemaName"] == "foxglove.CompressedImage"
    assert channels[LIDAR]["schemaName"] == "foxglove.PointCloud"
    assert channels[EGO]["schemaName"] == "metdrive.EgoState" and channels[EGO]["encoding"] == "json"
    assert json.loads(channels[EGO]["schema"]) == JSON_SCHEMAS[EGO]
    recorded = mcap_channels(tmp_path / "ep.mcap")
    served = {t: (c["encoding"], c["schemaName"], c["schemaEncoding"]) for t, c in channels.items()}
    assert {t: c for t, c in served.items() if t in recorded} == recorded
    assert set(served) - set(recorded) == {WAYPOINTS} and not counts.get(WAYPOINTS)  # the file holds channels in use

    plain = run(tmp_path, *ROUTE, "--agent", "expert", "--out", "plain")
    assert plain.returncode == 0, plain.stderr
    assert route_record(tmp_path / "live" / "simulation_results.json") == route_record(
        tmp_path / "plain" / "simulation_results.json")


def test_live_serves_a_learned_agents_waypoints(tmp_path: Path) -> None:
    short = (*ROUTE[:5], "100", *ROUTE[6:])
    done, channels, counts = run_live(tmp_path, *short, "--out", "live", wanted={CAMERA, WAYPOINTS})
    assert done.returncode == 0, done.stderr
    assert channels[WAYPOINTS]["schemaName"] == "metdrive.Waypoints" and counts[WAYPOINTS] >= 1, counts


@pytest.mark.parametrize("args, message", [(("--live", "--live-port", "{taken}"), "127.0.0.1:{taken}"),
                                           (("--realtime",), "--live")])
def test_a_taken_port_or_realtime_alone_is_one_error_line(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                         capsys: pytest.CaptureFixture, args: tuple[str, ...],
                                                         message: str) -> None:
    monkeypatch.chdir(tmp_path)
    with socket.create_server(("127.0.0.1", 0)) as listening:
        taken = listening.getsockname()[1]
        code = main(["run", *ROUTE, *(a.format(taken=taken) for a in args)])
    lines = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and lines[0].startswith("error: "), lines
    assert message.format(taken=taken) in lines[0]
    assert not list(tmp_path.iterdir())


def test_realtime_pacing_holds_the_loop_to_the_wall_clock() -> None:
    pacer = RealtimePacer()

    class World:
        snapshot = Snapshot(10.0, EgoState(0.0, 0.0, 0.0, 0.0), Actors.empty(), {})

    started = time.monotonic()
    pacer.on_start(None, World())
    for step in range(1, 11):
        pacer.on_step(Snapshot(10.0 + 0.05 * step, World.snapshot.ego, Actors.empty(), {}), None, [])
        assert time.monotonic() - started >= 0.05 * step
    assert time.monotonic() - started < 2.0


def _layout_topics(node: object) -> set[str]:
    """Every topic (the part before a message path's first '.') a layout's panels name."""
    found = set()
    if isinstance(node, dict):
        for key, value in node.items():
            if key in ("value", "imageTopic", "topicName") and isinstance(value, str):
                found.add(value.split(".")[0].split("{")[0])
            found |= _layout_topics(value) | ({key} if key.startswith("/") else set())
    elif isinstance(node, list):
        for item in node:
            found |= _layout_topics(item)
    return found


def test_the_foxglove_layout_names_only_channels_and_fields_that_exist() -> None:
    layout = json.loads(LAYOUT.read_text())
    panels = layout["configById"]
    assert {name.split("!")[0] for name in panels} >= {"Image", "3D", "Plot", "StateTransitions"}
    topics = _layout_topics(panels)
    assert {CAMERA, LIDAR, SCENE, EGO} <= topics <= {CAMERA, LIDAR, TF, SCENE, *JSON_SCHEMAS}
    paths = [p["value"] for config in panels.values() for p in config.get("paths", [])]
    for path in paths:
        topic, field = path.split(".", 1)
        assert field.split("[")[0] in JSON_SCHEMAS[topic]["properties"], path
    assert {"/ego.speed_mps", "/control.throttle", "/control.brake", "/control.steer", "/light.state"} <= set(paths)

    def leaves(node: object) -> list[str]:
        return [node] if isinstance(node, str) else leaves(node["first"]) + leaves(node["second"])
    assert sorted(leaves(layout["layout"])) == sorted(panels)
