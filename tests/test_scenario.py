"""Route suites in TOML: jobs from a file, one error line for a bad one, a suite run end to end."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from metdrive_sumo.evaluation.scenario import ScenarioError, load_scenario

REPO = Path(__file__).resolve().parents[1]


def test_the_shipped_scenario_loads() -> None:
    jobs = load_scenario(REPO / "scenarios" / "town02-demo.toml")
    assert [job.route_id for job in jobs] == ["town02-random-1km", "town02-random-600m-light"]
    assert jobs[0].traffic == "dense" and jobs[1].traffic == "light" and jobs[1].route_length_m == 600.0
    assert [job.index for job in jobs] == [0, 1]


@pytest.mark.parametrize("text, message", [
    ("[[route]\nnet = 'town02'", "malformed TOML"),
    ("[[route]]\nnet = 'town02'\nspeed = 3", "unknown key 'speed'"),
    ("[[route]]\nseed = 1", "missing key 'net'"),
    ("[[route]]\nnet = 'town02'\nseed = 'one'", "route[0].seed: wrong type"),
    ("[[route]]\nnet = 'town02'\ntraffic = 'rush'", "unknown density 'rush'"),
    ("name = 'empty'", "no [[route]] entries"),
    ("[[route]]\nnet = 'town02'\nid = 'a'\n[[route]]\nnet = 'town02'\nid = 'a'",
     "route[1].id: 'a' is already the id of route[0]"),
    ("[[route]]\nnet = 'town02'\n[[route]]\nnet = 'town02'\nid = '0'", "route[1].id: '0' is already the id"),
    ("[[route]]\nnet = 'town02'\nseed = 2147483648", "route[0]: route 0: seed 2147483648 is outside"),
])
def test_bad_scenarios_name_the_problem(tmp_path: Path, text: str, message: str) -> None:
    path = tmp_path / "suite.toml"
    path.write_text(text)
    with pytest.raises(ScenarioError, match=message.replace("[", r"\[")):
        load_scenario(path)


def test_eval_runs_a_suite_into_one_results_file(tmp_path: Path) -> None:
    suite = tmp_path / "mini.toml"
    suite.write_text("traffic = 'light'\n[[route]]\nnet = 'town02'\nseed = 3\nlength_m = 200.0\n"
                     "[[route]]\nnet = 'town02'\nseed = 4\nlength_m = 200.0\n")
    done = subprocess.run([sys.executable, "-m", "metdrive_sumo.cli", "eval", "--scenario", str(suite),
                           "--agent", "expert", "--workers", "2", "--out", "out"], cwd=tmp_path, capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr
    results = json.loads((tmp_path / "out" / "mini" / "simulation_results.json").read_text())
    assert results["_checkpoint"]["progress"] == [2, 2] and results["entry_status"] == "Finished"
    assert "| mini | 2 |" in (tmp_path / "out" / "summary.md").read_text()


def test_eval_with_a_malformed_scenario_is_one_error_line(tmp_path: Path) -> None:
    suite = tmp_path / "bad.toml"
    suite.write_text("[[route]]\nnet = 'town99'\n")
    done = subprocess.run([sys.executable, "-m", "metdrive_sumo.cli", "eval", "--scenario", str(suite),
                           "--out", "out"], cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert done.returncode == 2
    assert done.stderr.strip().count("\n") == 0 and "unknown town 'town99'" in done.stderr
    assert not (tmp_path / "out").exists()
