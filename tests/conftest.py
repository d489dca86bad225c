"""Fixtures shared by several test modules."""

from __future__ import annotations

import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import pytest
import torch

Cli = Callable[..., subprocess.CompletedProcess[str]]


@pytest.fixture
def one_torch_thread():
    """Tiny tensors: one thread is faster and immune to a busy shared machine."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)


@pytest.fixture
def cli() -> Cli:
    """``cli(*ARGS, cwd=DIR)``: `metdrive-sumo ARGS` run in a fresh process in DIR, as a user runs it."""
    def run(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
        return subprocess.run([sys.executable, "-m", "metdrive_sumo.cli", *args], cwd=cwd, capture_output=True,
                              text=True, timeout=300)
    return run


@pytest.fixture
def bad_input(cli: Cli) -> Cli:
    """``bad_input(*ARGS, cwd=DIR, message=TEXT)``: the command ends with exit 2 and one `error: ` line holding TEXT."""
    def run(*args: str, cwd: Path, message: str) -> subprocess.CompletedProcess[str]:
        done = cli(*args, cwd=cwd)
        lines = done.stderr.strip().splitlines()
        assert done.returncode == 2, done.stderr
        assert len(lines) == 1 and lines[0].startswith("error: ") and message in lines[0], done.stderr
        return done
    return run
