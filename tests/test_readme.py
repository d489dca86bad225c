"""README's quick commands run and print what README shows (wall-clock figures aside)."""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"
SETUP = ("python3 -m venv .venv && . .venv/bin/activate && pip install torch==2.13.0 -e '.[test,fast]' "
         "&& metdrive-sumo run --net town02")
TESTS = ". .venv/bin/activate && python -m pytest -q"  # CI runs exactly this
WALL_CLOCK = [(re.compile(r"simulated in [\d.]+ s"), "simulated in _ s"),
              (re.compile(r" \d+:\d\d:\d\d$"), " _:_:_")]  # the progress bar's elapsed time


def shown_commands(text: str) -> list[tuple[str, list[str]]]:
    """Every `$ metdrive-sumo ...` line in README's console blocks, with the lines shown after it."""
    shown: list[tuple[str, list[str]]] = []
    for block in re.findall(r"```console\n(.*?)```", text, re.S):
        for line in block.splitlines():
            if line.startswith("$ "):
                shown.append((line[2:], []))
            elif shown:
                shown[-1][1].append(line)
    return shown


def quick(command: str) -> bool:
    """Commands that take seconds: the town list, and the expert on a short route."""
    words = shlex.split(command)
    if words[1:3] == ["nets", "list"]:
        return True
    length = words[words.index("--route-length") + 1] if "--route-length" in words else None
    return words[1] == "run" and "expert" in words and length is not None and float(length) <= 300


def without_wall_clock(lines: list[str]) -> list[str]:
    for pattern, mask in WALL_CLOCK:
        lines = [pattern.sub(mask, line.rstrip()) for line in lines]
    return lines


TEXT = README.read_text()
QUICK = [(command, output) for command, output in shown_commands(TEXT) if quick(command)]


def test_readme_is_a_short_guide_with_the_set_up_commands():
    assert len(TEXT.splitlines()) <= 250
    assert SETUP in TEXT and TESTS in TEXT
    assert any(words.startswith("metdrive-sumo nets list") for words, _ in QUICK)
    assert any(" run " in f" {words} " for words, _ in QUICK)


@pytest.mark.parametrize("command, shown", QUICK, ids=[command for command, _ in QUICK])
def test_readme_command_prints_what_readme_shows(command, shown, tmp_path):
    env = {key: value for key, value in os.environ.items() if key != "COLUMNS"}
    args = shlex.split(command)[1:]
    done = subprocess.run([sys.executable, "-m", "metdrive_sumo.cli", *args], cwd=tmp_path, env=env,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert without_wall_clock(done.stdout.splitlines()) == without_wall_clock(shown)
    if "--record" in args:
        assert (tmp_path / args[args.index("--record") + 1]).stat().st_size > 0
