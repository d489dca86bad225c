"""`metdrive-sumo ablations`: a tiny real run (collect, train, evaluate, tables), rerun without redoing
anything, and a rerun with other settings refused."""

from __future__ import annotations

from pathlib import Path

SUITE = """name = "tiny"
traffic = "empty"

[[route]]
id = "town02-0"
net = "town02"
seed = 5
length_m = 120.0
"""
TINY = ("--variants", "metdrive", "--seeds", "1", "--nets", "town02", "--routes", "2", "--route-length", "150",
        "--traffic", "empty", "--dagger-rounds", "0", "--epochs", "1", "--batch-size", "8", "--no-expert",
        "--workers", "2", "--threads", "1")


def test_a_tiny_ablation_run_writes_the_tables_and_a_rerun_redoes_nothing(cli, tmp_path: Path) -> None:
    (tmp_path / "tiny.toml").write_text(SUITE)
    first = cli("ablations", "--out", "abl", "--scenario", "tiny.toml", *TINY, cwd=tmp_path)
    assert first.returncode == 0, first.stderr
    run = tmp_path / "abl" / "runs" / "metdrive-s0"
    assert sorted(p.name for p in (tmp_path / "abl" / "episodes").glob("*.mcap")) == ["town02-000.mcap",
                                                                                       "town02-001.mcap"]
    assert (run / "train" / "best.pt").exists() and (run / "suite" / "tiny" / "simulation_results.json").exists()
    tables = (tmp_path / "abl" / "tables.md").read_text()
    assert "| METDrive (ours in the paper) | metdrive | 1 of 1 | 70 | 94 | 0.78 |" in tables
    trained = {p: p.stat().st_mtime_ns for p in [run / "train" / "best.pt", *(tmp_path / "abl" / "episodes").iterdir()]}

    again = cli("ablations", "--out", "abl", "--scenario", "tiny.toml", *TINY, cwd=tmp_path)
    assert again.returncode == 0, again.stderr
    assert "2 of 2 episodes on disk, 0 to record" in again.stdout
    assert "train done (1 epochs)" in again.stdout and "evaluated (1 jobs)" in again.stdout
    assert {p: p.stat().st_mtime_ns for p in trained} == trained

    other = cli("ablations", "--out", "abl", "--scenario", "tiny.toml", *TINY, "--lr", "0.01", cwd=tmp_path)
    assert other.returncode == 2
    assert other.stderr.strip().startswith("error: ") and "other settings (recipe)" in other.stderr
    assert len(other.stderr.strip().splitlines()) == 1
