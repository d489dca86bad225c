"""Bad `run`, `eval` and `collect` input: one `error:` line, exit 2, before any route runs, and never
an existing result touched."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from metdrive_sumo.agents.registry import AgentSpec
from metdrive_sumo.cli import main
from metdrive_sumo.evaluation.ledger import Ledger, build_manifest
from metdrive_sumo.evaluation.suite import INFRA_RETRIES, TRAFFIC_SEED_RULE, random_route_jobs, suite_jobs
from metdrive_sumo.world.towns import resolve_net

EVAL = ("eval", "--agent", "expert", "--route-length", "150", "--traffic", "light", "--seed", "1")


def error_line(capsys: pytest.CaptureFixture[str], *argv: str) -> str:
    code = main(list(argv))
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and lines[0].startswith("error: "), captured.err
    assert "DS " not in captured.out  # no route was driven
    return lines[0]


def snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def test_a_folder_with_results_is_never_overwritten_whatever_the_options(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    old = tmp_path / "out" / "town02" / "simulation_results.json"  # as an eval before the ledger wrote it
    old.parent.mkdir(parents=True)
    old.write_text("{}")
    out = str(tmp_path / "out")
    assert "--workers: must be >= 1" in error_line(capsys, *EVAL, "--nets", "town02", "--routes", "1", "--workers", "0",
                                                "--out", out)
    assert "already holds results (simulation_results.json)" in \
        error_line(capsys, *EVAL, "--nets", "town02", "--routes", "1", "--out", out)
    assert snapshot(tmp_path / "out") == {"town02/simulation_results.json": b"{}"}


def test_resuming_with_other_options_is_refused_and_changes_nothing(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    routes = random_route_jobs(["town02"], 1, 150.0, "light", 1)
    jobs = suite_jobs(routes, lambda route: "town02")
    Ledger.start(tmp_path / "out", build_manifest("eval", jobs, AgentSpec("expert"), 1, TRAFFIC_SEED_RULE,
                                                  INFRA_RETRIES)).close()
    before = snapshot(tmp_path / "out")
    line = error_line(capsys, *EVAL, "--nets", "town02", "--routes", "1", "--repetitions", "2", "--resume",
                      "--out", str(tmp_path / "out"))
    assert "holds a run with a different manifest (suite.repetitions: 1 then, 2 now)" in line
    line = error_line(capsys, *EVAL, "--nets", "town02", "--routes", "1", "--seed", "7", "--resume",
                      "--out", str(tmp_path / "out"))
    assert "different manifest (jobs[0].route.seed: 1 then, 7 now)" in line
    assert snapshot(tmp_path / "out") == before
    assert "no run to resume" in error_line(capsys, *EVAL, "--nets", "town02", "--routes", "1", "--resume",
                                            "--out", str(tmp_path / "none"))


def test_suites_that_would_collide_or_be_empty_are_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    for folder in ("a", "b"):
        (tmp_path / folder).mkdir()
        shutil.copyfile(resolve_net("town02"), tmp_path / folder / "x.net.xml")
    out = str(tmp_path / "out")
    assert "net town02 is given 2 times" in error_line(capsys, *EVAL, "--nets", "town02", "town02", "--out", out)
    line = error_line(capsys, *EVAL, "--nets", str(tmp_path / "a/x.net.xml"), str(tmp_path / "b/x.net.xml"),
                      "--out", out)
    assert "have the same label 'x'" in line
    assert "at least 1 route per net" in error_line(capsys, *EVAL, "--nets", "town02", "--routes", "0", "--out", out)
    assert "at least 1 repetition" in error_line(capsys, *EVAL, "--nets", "town02", "--repetitions", "0",
                                                 "--out", out)
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("argv", [
    ("run", "--net", "town02", "--agent", "expert", "--seed", "2147483648"),
    ("run", "--net", "town02", "--agent", "expert", "--seed", "-1"),
    ("eval", "--nets", "town02", "--agent", "expert", "--routes", "2", "--seed", "2147483647"),
    ("collect", "--nets", "town02", "--routes", "1", "--seed", "2147483648"),
])
def test_seeds_sumo_cannot_take_are_refused_up_front(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                     argv: tuple[str, ...]) -> None:
    line = error_line(capsys, *argv, "--out", str(tmp_path / "out"))
    assert "is outside what SUMO takes (0 to 2147483647)" in line
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("command", [
    ("run", "--net", "town02", "--agent", "expert", "--route-length", "150", "--traffic", "light", "--quiet"),
    (*EVAL, "--nets", "town02", "--routes", "1"),
])
def test_an_unwritable_out_is_found_before_any_route_is_driven(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], command: tuple[str, ...]) -> None:
    (tmp_path / "file").write_text("not a folder")
    line = error_line(capsys, *command, "--out", str(tmp_path / "file" / "out"))
    assert "Not a directory" in line or "File exists" in line
