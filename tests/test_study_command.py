"""`metdrive-sumo study traffic-lights` and `metdrive-sumo mine` on real SUMO: tables, intervals and
speed profiles from a small study; Ctrl-C then --resume; bad input; a staged red-light run found
again in its recorded clip."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from metdrive_sumo.agents.registry import AgentSpec
from metdrive_sumo.cli import main
from metdrive_sumo.data.episode import read_episode
from metdrive_sumo.evaluation.runner import RouteJob
from metdrive_sumo.studies.clips import record_failure_clip
from metdrive_sumo.studies.mining import mine
from metdrive_sumo.studies.staging import StageSpec
from metdrive_sumo.studies.traffic_lights import Expectation, StudyJob, staged_route_edges
from metdrive_sumo.world.sumo import read_net
from metdrive_sumo.world.towns import resolve_net

CLI = [sys.executable, "-c", "import sys; from metdrive_sumo.cli import main; sys.exit(main())"]
STUDY = ["study", "traffic-lights", "--agents", "expert", "--families", "green-approach", "fault-stuck-green",
         "--episodes", "2", "--workers", "2", "--out", "study"]
EPISODES = 4


def start(folder: Path, *extra: str) -> subprocess.Popen[str]:
    """The study command as a user starts it: with Ctrl-C on (also when the tests run in a background job)."""
    return subprocess.Popen([*CLI, *STUDY, *extra], cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, start_new_session=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))


def finish(process: subprocess.Popen[str]) -> tuple[int, str]:
    out, err = process.communicate(timeout=600)
    return process.returncode, out + err


def ledger_entries(folder: Path) -> list[dict]:
    path = folder / "study" / "expert" / "ledger.jsonl"
    text = path.read_text() if path.exists() else ""
    return [json.loads(line) for line in text.splitlines(keepends=True) if line.endswith("\n")]


def results(folder: Path) -> list[str]:
    return [entry["job"] for entry in ledger_entries(folder) if entry["kind"] == "result"]


def claims(folder: Path) -> int:
    return sum(entry["kind"] == "claim" for entry in ledger_entries(folder))


def rows(folder: Path) -> list[dict]:
    return json.loads((folder / "study" / "tables.json").read_text())["rows"]


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("study")
    code, output = finish(start(folder))
    assert code == 0, output
    return folder


def test_a_small_study_gives_tables_with_intervals_and_speed_profiles(uninterrupted: Path) -> None:
    table = rows(uninterrupted)
    assert [(row["family"], row["agent"], row["episodes"]) for row in table] == [
        ("green-approach", "expert", 2), ("fault-stuck-green", "expert", 2)]
    for row in table:
        assert row["staged_encounters"] == 2
        assert row["ran_red"]["count"] == 0 and row["stalled_at_green"]["count"] == 0
        assert row["correct"]["count"] == 2 and row["expectation_met"]["count"] == 2
        assert row["correct"]["low"] == pytest.approx(0.342, abs=1e-3) and row["correct"]["high"] == 1.0  # Wilson
        assert row["ran_red"]["high"] == pytest.approx(0.658, abs=1e-3)
        assert row["rms_jerk_mps3"]["n"] == 2 and row["rms_jerk_mps3"]["median"] >= 0
    markdown = (uninterrupted / "study" / "tables.md").read_text()
    assert "| green-approach | expert | 2 | 2/2 (34–100 %) | 0/2 (0–66 %)" in markdown
    for family in ("green-approach", "fault-stuck-green"):
        assert (uninterrupted / "study" / "plots" / f"{family}.png").read_bytes()[:4] == b"\x89PNG"
    assert json.loads((uninterrupted / "study" / "clips.json").read_text()) == []  # no failures, no clips
    events = mine([uninterrupted / "study"], include_correct=True)  # a study folder is minable as it is
    assert {event.route_id for event in events if event.kind == "correct"} >= {
        job.split("/")[1] for job in results(uninterrupted)}


def test_ctrl_c_then_resume_reruns_nothing_finished_and_gives_the_same_tables(
        tmp_path: Path, uninterrupted: Path) -> None:
    process = start(tmp_path)
    deadline = time.monotonic() + 300
    # Ctrl-C once a job has finished and the next one has been claimed: the executor ignores SIGINT
    # while it starts a job process (which must start with it ignored)
    while not (results(tmp_path) and claims(tmp_path) > len(results(tmp_path)) + 1):
        assert process.poll() is None, finish(process)[1]
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.05)
    os.killpg(process.pid, signal.SIGINT)
    code, output = finish(process)
    done_at_stop = results(tmp_path)
    assert code == 130 and f"stopped: {len(done_at_stop)} of {EPISODES} jobs done" in output, output
    assert sum(row["episodes"] for row in rows(tmp_path)) == len(done_at_stop)  # the tables of what finished
    code, output = finish(start(tmp_path, "--resume"))
    assert code == 0, output
    log = ledger_entries(tmp_path)
    for job in done_at_stop:  # nothing that finished was claimed again
        done_at = next(i for i, e in enumerate(log) if e["kind"] == "result" and e["job"] == job)
        assert not [e for e in log[done_at:] if e["kind"] == "claim" and e["job"] == job]
    assert sorted(results(tmp_path)) == sorted(set(results(tmp_path))) and len(results(tmp_path)) == EPISODES
    assert rows(tmp_path) == rows(uninterrupted)


@pytest.mark.parametrize("arguments, message", [
    (["--agents", "expert", "pilot"], "invalid choice: 'pilot'"),
    (["--families", "green-approach", "purple-light"], "no family 'purple-light'"),
    (["--agents", "metdrive", "--checkpoint", "metdrive=missing.pt"], "checkpoint not found"),
    (["--agents", "expert", "--checkpoint", "metdrive=missing.pt"], "metdrive is not among --agents"),
    (["--episodes", "0"], "--episodes: must be >= 1"),
])
def test_bad_input_is_one_error_line_before_any_work(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                     arguments: list[str], message: str) -> None:
    assert main(["study", "traffic-lights", "--out", str(tmp_path / "out"), *arguments]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1 and message in err, err
    assert not (tmp_path / "out").exists()


def test_a_study_folder_is_not_overwritten_without_resume(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "out" / "expert").mkdir(parents=True)
    (tmp_path / "out" / "expert" / "manifest.json").write_text("{}")
    assert main(["study", "traffic-lights", "--families", "green-approach", "--out", str(tmp_path / "out")]) == 2
    assert "already holds a study run" in capsys.readouterr().err
    assert (tmp_path / "out" / "expert" / "manifest.json").read_text() == "{}"


def test_mine_finds_a_staged_red_light_run_in_its_recorded_clip(tmp_path: Path) -> None:
    edges = staged_route_edges(read_net(resolve_net("town01")), 0, "straight")
    route = RouteJob(net="town01", seed=0, route_id="staged", edges=edges, traffic="empty")
    job = StudyJob(route, "jump", StageSpec("phase_jump", trigger_m=3.0), Expectation("too near to stop"))
    clip = record_failure_clip(job, AgentSpec("expert"), tmp_path / "clip.mcap", "ran_red")
    assert clip["reproduced"] and clip["messages"] > 0
    assert len(read_episode(tmp_path / "clip.mcap")) > 10  # a complete recording, as Foxglove opens it
    assert main(["mine", str(tmp_path / "clip.mcap"), "--out", str(tmp_path / "events.jsonl"),
                    "--clips", str(tmp_path / "cut")]) == 0
    [event] = [json.loads(line) for line in (tmp_path / "events.jsonl").read_text().splitlines()]
    assert event["kind"] == "ran_red" and event["tls_id"] == "r2c4"  # the staged light of this route
    assert clip["start_s"] <= event["crossed_s"] <= clip["end_s"]
    assert read_episode(event["clip"]).states[0][0] >= event["start_s"] - 2.0 - 1e-6  # the cut starts at its window
    assert main(["mine", str(tmp_path / "events.jsonl")]) == 2


