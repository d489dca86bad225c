"""Dataset cache build time: one decoding process against several, and a rebuild after a DAgger round.

Links the ``*.mcap`` files of a recorded folder into temporary folders and times ``build_cache``:
1. all episodes from nothing, with 1 process and with ``--workers`` processes;
2. the first half from nothing, then the whole folder: the rebuild decodes only the new half and
   puts the parts end to end, as a DAgger round's training does.

    python bench/bench_cache.py DIR [--workers 2] [--episodes 24]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from metdrive_sumo.data.dataset import build_cache, episode_files


def timed_build(folder: Path, files: list[Path], workers: int) -> float:
    """Link ``files`` into ``folder`` (beside those already there) and time the cache build."""
    for path in files:
        (folder / path.name).symlink_to(path.resolve())
    start = time.perf_counter()
    build_cache(folder, workers=workers)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folder", type=Path, help="a folder of recorded episodes")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--episodes", type=int, default=24, help="how many of its episodes to use")
    args = parser.parse_args()
    files = episode_files(args.folder)[:args.episodes]
    half = len(files) // 2
    with tempfile.TemporaryDirectory() as scratch:
        root = Path(scratch)
        rows = []
        for workers in (1, args.workers):
            (root / f"w{workers}").mkdir()
            rows.append((f"{len(files)} episodes from nothing, {workers} process(es)",
                         timed_build(root / f"w{workers}", files, workers)))
        (root / "grow").mkdir()
        first = timed_build(root / "grow", files[:half], args.workers)
        rows.append((f"{half} episodes from nothing, {args.workers} processes", first))
        rebuild = timed_build(root / "grow", files[half:], args.workers)
        rows.append((f"+ {len(files) - half} episodes: the rebuild", rebuild))
    bare = rows[0][1]
    for label, seconds in rows:
        print(f"{label:50s} {seconds:7.1f} s   {seconds / bare:5.2f} x the 1-process build")


if __name__ == "__main__":
    main()
