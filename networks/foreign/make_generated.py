"""Make the suite's generated nets with SUMO's netgenerate: `python networks/foreign/make_generated.py`.

Deterministic: netgenerate's --seed; the same SUMO version writes the same nets (the header's date aside). Each net has
traffic lights at its junctions (--tls.guess), sidewalks and crossings, and no turnarounds.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

from metdrive_sumo.world.towns import sumo_home

HERE = Path(__file__).resolve().parent
COMMON = ("--tls.guess", "true", "--tls.default-type", "static", "--sidewalks.guess", "true",
          "--crossings.guess", "true", "--no-turnarounds", "true", "--default.speed", "13.89",
          "--junctions.corner-detail", "5", "--no-warnings", "true")
GENERATED: dict[str, tuple[str, ...]] = {
    "gen-grid": ("--grid", "--grid.number", "5", "--grid.length", "150", "--default.lanenumber", "2",
                 "--grid.attach-length", "80"),
    "gen-spider": ("--spider", "--spider.arm-number", "6", "--spider.circle-number", "3",
                   "--spider.space-radius", "110", "--default.lanenumber", "1",
                   "--default-junction-type", "traffic_light"),
    "gen-random": ("--rand", "--rand.iterations", "60", "--rand.min-distance", "90", "--rand.max-distance", "220",
                   "--rand.min-angle", "45", "--default.lanenumber", "2", "--rand.random-lanenumber", "true"),
}


def make(name: str, out_dir: Path, seed: int) -> Path:
    """Write out_dir/<name>.net.xml with netgenerate."""
    out = out_dir / f"{name}.net.xml"
    command = [str(sumo_home() / "bin" / "netgenerate"), *GENERATED[name], *COMMON, "--seed", str(seed),
               "--output-file", out.name]  # relative: the file's header repeats the command
    subprocess.run(command, check=True, capture_output=True, text=True, cwd=out_dir)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=Path, default=HERE, help="folder to write the nets to (default: this one)")
    parser.add_argument("--seed", type=int, default=0, help="netgenerate's random seed")
    args = parser.parse_args()
    for name in GENERATED:
        path = make(name, args.out, args.seed)
        print(f"{path.name}: {path.stat().st_size // 1024} KiB", file=sys.stderr)


if __name__ == "__main__":
    main()
