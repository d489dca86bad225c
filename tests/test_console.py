"""Console output: whole lines in a pipe or log file, and a live infraction count equal to the record's."""

from __future__ import annotations

import dataclasses
import os
import subprocess
import sys

from metdrive_sumo.agents.expert import ExpertAgent
from metdrive_sumo.evaluation.progress import ProgressBar
from metdrive_sumo.evaluation.runner import RouteJob, run_route
from metdrive_sumo.types import Control, Snapshot


def _piped(*args: str, cwd) -> list[str]:
    """The command's stdout read through a pipe, as `... | cat` sees it (no $COLUMNS)."""
    env = {key: value for key, value in os.environ.items() if key != "COLUMNS"}
    done = subprocess.run([sys.executable, "-m", "metdrive_sumo.cli", *args], stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True, env=env, cwd=cwd, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout.splitlines()


def test_piped_run_and_eval_print_whole_lines(tmp_path):
    run = _piped("run", "--net", "town02", "--agent", "expert", "--seed", "1", "--route-length", "150",
                 "--out", str(tmp_path / "run"), cwd=tmp_path)
    bar = [line for line in run if "town02 route" in line]
    assert bar and "km/h" in bar[-1] and "infractions=" in bar[-1] and "…" not in bar[-1]
    assert any("DS " in line and "simulated in" in line for line in run)
    table = "\n".join(_piped("eval", "--agent", "expert", "--nets", "town02", "--routes", "1",
                             "--route-length", "150", "--workers", "1", "--out", str(tmp_path / "eval"), cwd=tmp_path))
    assert "town02" in table and "collisions" in table and "timeouts" in table and "…" not in table


class _SwervingExpert(ExpertAgent):
    """The expert with its wheel pulled left for one second: it crosses into the oncoming lane and back."""

    def reset(self, net, route) -> None:
        super().reset(net, route)
        self._start_s: float | None = None

    def act(self, snapshot: Snapshot) -> Control:
        control = super().act(snapshot)
        self._start_s = snapshot.time_s if self._start_s is None else self._start_s
        if 6.0 <= snapshot.time_s - self._start_s < 7.0:
            return dataclasses.replace(control, steer=min(1.0, control.steer + 0.5))
        return control


def test_live_infraction_count_is_the_records():
    bar = ProgressBar(transient=True)
    record = run_route(RouteJob(net="town02", seed=3, route_length_m=200.0, traffic="empty"),
                       _SwervingExpert(), [bar])
    assert record.infractions["outside_route_lanes"]  # the share that only the record used to count
    assert bar.infraction_count == sum(len(texts) for texts in record.infractions.values())
