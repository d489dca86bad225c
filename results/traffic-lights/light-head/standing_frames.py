"""Count the frames of a training folder whose governing light's stop line is 0-20 m ahead (the light
head's range), and of those the frames standing still (below 0.1 m/s), by the light's colour: how
often the data show a car standing near a line at a green light.

    python results/traffic-lights/light-head/standing_frames.py DATA_DIR/lhp/episodes

Expert episodes and DAgger episodes (``dagger-*.mcap``) are counted apart.
"""

import collections
import sys
from pathlib import Path

import numpy as np

from metdrive_sumo.data.episode import read_episode
from metdrive_sumo.data.features import COLUMNS, LIGHT_HAZARD_RANGE_M, light_hazards

STANDING_MPS = 0.1
GREEN_LETTERS = ("g", "G")


def main() -> None:
    counts: collections.Counter = collections.Counter()
    for path in sorted(Path(sys.argv[1]).glob("*.mcap")):
        episode = read_episode(path)
        speed_mps = episode.states[:, COLUMNS["speed_mps"]]
        distance_m = np.nan_to_num(episode.light_distances_m, nan=-1.0)
        near = (distance_m >= 0) & (distance_m <= LIGHT_HAZARD_RANGE_M)
        hazard = light_hazards(episode.states, episode.light_states, episode.light_distances_m)
        green = np.isin([s[:1] for s in episode.light_states], GREEN_LETTERS)
        kind = "dagger" if path.name.startswith("dagger") else "expert"
        counts[kind, "frames"] += len(speed_mps)
        for name, mask in (("near", near), ("standing near", near & (speed_mps < STANDING_MPS))):
            counts[kind, name] += int(mask.sum())
            counts[kind, name + ", stop label"] += int((mask & hazard).sum())
            counts[kind, name + ", green"] += int((mask & green).sum())
    for (kind, name), count in sorted(counts.items()):
        print(f"{kind:7s} {name:28s} {count:7d}")


if __name__ == "__main__":
    main()
