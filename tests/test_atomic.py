"""Files written whole or not at all (results, checkpoints, logs, installed checkpoints)."""

from __future__ import annotations

import stat
from pathlib import Path

import pytest

from metdrive_sumo.atomic import atomic_write, copy_atomic, write_text_atomic


def test_a_write_that_fails_midway_leaves_the_old_file_whole(tmp_path: Path) -> None:
    path = tmp_path / "results.json"
    write_text_atomic(path, "old")
    with pytest.raises(RuntimeError, match="interrupted"):
        with atomic_write(path, "w") as file:
            file.write("half of the new text")
            file.flush()
            raise RuntimeError("interrupted")
    assert path.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["results.json"]  # no temporary file left behind
    copy_atomic(path, tmp_path / "installed" / "copy.json")
    write_text_atomic(path, "new")
    assert path.read_text() == "new" and (tmp_path / "installed" / "copy.json").read_text() == "old"
    assert stat.S_IMODE(path.stat().st_mode) == 0o644
