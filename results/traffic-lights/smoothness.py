"""Speed smoothness at the staged light, paired episode by episode: per family the oscillating
verdicts, and the mean paired difference of speed reversals per minute and RMS jerk against the
first run, with a 95 % bootstrap interval over the episodes both runs finished.

    python results/traffic-lights/smoothness.py LABEL=RUN_DIR[:AGENT] LABEL=RUN_DIR[:AGENT] ...

The first run is the reference; AGENT defaults to metdrive.
"""

import argparse
from pathlib import Path

import numpy as np

from metdrive_sumo.studies.tables import load_episodes

BOOTSTRAP_DRAWS = 10_000


def staged_figures(spec: str) -> tuple[str, dict[str, tuple[str, bool, float, float]]]:
    """(label, route id -> (family, oscillating, reversals per minute, RMS jerk)) of one run."""
    label, _, where = spec.partition("=")
    run_dir, _, agent = where.partition(":")
    agent = agent or "metdrive"
    figures = {}
    for episode in load_episodes(Path(run_dir) / agent, agent):
        if episode.staged is not None:
            verdict = episode.staged.verdict()
            figures[episode.job.route.route_id] = (episode.job.family, "oscillating" in verdict.kinds,
                                                   verdict.reversals_per_min, verdict.rms_jerk_mps3)
    return label, figures


def paired(differences: np.ndarray, rng: np.random.Generator) -> str:
    """Mean and 95 % bootstrap interval of paired differences."""
    means = rng.choice(differences, (BOOTSTRAP_DRAWS, len(differences))).mean(axis=1)
    low, high = np.percentile(means, [2.5, 97.5])
    return f"{differences.mean():+.1f} ({low:+.1f} to {high:+.1f})"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="LABEL=RUN_DIR[:AGENT]; the first is the reference")
    parser.add_argument("--seed", type=int, default=0, help="of the bootstrap")
    args = parser.parse_args()
    runs = [staged_figures(spec) for spec in args.runs]
    (reference, base), others = runs[0], runs[1:]
    common = sorted(set(base).intersection(*(figures for _, figures in others)))
    rng = np.random.default_rng(args.seed)
    print(f"{len(common)} episodes in every run; Δ: paired against {reference}\n")
    header = " | ".join(f"{label}: oscillating, reversals/min, RMS jerk m/s³" for label, _ in runs)
    deltas = " | ".join(f"Δ reversals/min {label} | Δ RMS jerk {label}" for label, _ in others)
    print(f"| family | episodes | {header} | {deltas} |")
    print("|---|---|" + "---|" * (len(runs) + 2 * len(others)))
    for family in sorted({base[r][0] for r in common}) + ["all"]:
        routes = [r for r in common if family in ("all", base[r][0])]
        cells = []
        for _, figures in runs:
            rows = np.array([figures[r][1:] for r in routes], dtype=float)
            cells.append(f"{int(rows[:, 0].sum())}, {np.median(rows[:, 1]):.1f}, {np.median(rows[:, 2]):.1f}")
        for _, figures in others:
            for column in (2, 3):
                cells.append(paired(np.array([figures[r][column] - base[r][column] for r in routes]), rng))
        print(f"| {family} | {len(routes)} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
