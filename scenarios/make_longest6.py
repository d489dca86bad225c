"""Make the frozen SUMO-Longest6 suite: `python scenarios/make_longest6.py --out scenarios/longest6.toml`.

Deterministic: the same --seed gives the same file. Run once; the file is then the benchmark.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from metdrive_sumo.evaluation.longest6 import make_routes, suite_stats, suite_toml
from metdrive_sumo.atomic import write_text_atomic


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=Path, required=True, help="the scenario file to write")
    parser.add_argument("--seed", type=int, default=0, help="first random-route seed of every length slot")
    args = parser.parse_args()
    routes = make_routes(args.seed)
    command = f"python scenarios/make_longest6.py --out {args.out.as_posix()} --seed {args.seed}"
    write_text_atomic(args.out, suite_toml(routes, command))
    stats = suite_stats([r.length_m for r in routes])
    print(f"{args.out}: {stats['routes']} routes, {stats['min_m']:.0f} / {stats['mean_m']:.0f} / "
          f"{stats['max_m']:.0f} m (min / mean / max)", file=sys.stderr)


if __name__ == "__main__":
    main()
