"""Paired comparison of two METDrive-lite study runs on the same staged episodes: the staged verdict
per family, the red encounters (the staged light red at some sample before the ego's stop line) and
the episodes whose verdict changed.

    python results/traffic-lights/light-head/compare.py BEFORE_RUN_DIR AFTER_RUN_DIR [--agent metdrive]
"""

import argparse
from collections import Counter
from pathlib import Path

import numpy as np

from metdrive_sumo.studies.tables import FAILURE_KINDS, load_episodes
from metdrive_sumo.studies.verdicts import RED_LETTERS

KINDS = ("red encounter", *FAILURE_KINDS)


def staged_kinds(run_dir: Path, agent: str) -> dict[str, tuple[str, tuple[str, ...]]]:
    """Route id -> (family, the staged encounter's verdict kinds, plus "red encounter" where its light
    was red before the ego reached the line) of every finished episode."""
    kinds = {}
    for episode in load_episodes(run_dir, agent):
        staged = episode.staged
        if staged is None:
            kinds[episode.job.route.route_id] = (episode.job.family, ("not reached",))
            continue
        timeline = staged.timeline()
        red = np.array([letter in RED_LETTERS for letter in timeline.state]) & (timeline.distance_m > 0)
        kinds[episode.job.route.route_id] = (episode.job.family,
                                             (*staged.verdict().kinds, *(("red encounter",) if red.any() else ())))
    return kinds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before", type=Path)
    parser.add_argument("after", type=Path)
    parser.add_argument("--agent", default="metdrive")
    args = parser.parse_args()
    before = staged_kinds(args.before / args.agent, args.agent)
    after = staged_kinds(args.after / args.agent, args.agent)
    common = sorted(set(before) & set(after))
    print(f"{len(common)} episodes in both runs\n")
    print("| family | episodes | " + " | ".join(f"{kind} before → after" for kind in KINDS) + " |")
    print("|---|---|" + "---|" * len(KINDS))
    families = sorted({before[route][0] for route in common})
    totals: dict[str, Counter] = {"before": Counter(), "after": Counter()}
    for family in families + ["all"]:
        routes = [r for r in common if family in ("all", before[r][0])]
        counts = {side: Counter(k for r in routes for k in kinds[r][1])
                  for side, kinds in (("before", before), ("after", after))}
        print(f"| {family} | {len(routes)} | "
              + " | ".join(f"{counts['before'][k]} → {counts['after'][k]}" for k in KINDS) + " |")
    print("\nchanged verdicts:")
    for route in common:
        if set(before[route][1]) - {"red encounter"} != set(after[route][1]) - {"red encounter"}:
            print(f"  {route}: {', '.join(before[route][1])} → {', '.join(after[route][1])}")


if __name__ == "__main__":
    main()
