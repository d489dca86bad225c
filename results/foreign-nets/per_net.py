"""The per-net table of foreign-suite runs: `python results/foreign-nets/per_net.py [LABEL=]RUN_DIR ...`.

Each RUN_DIR is an `eval --scenario scenarios/foreign.toml` folder (finished or not: the routes it
holds are counted). Prints one markdown row per net: held out or not, then per run the routes
driven and their mean DS, RC and IS and the infractions of every kind that occurred.
"""

from __future__ import annotations

import sys
from collections import Counter, defaultdict

import numpy as np

from metdrive_sumo.evaluation.report import load_run

sys.path.insert(0, "scenarios")
from make_foreign import HELD_OUT, NETS  # noqa: E402  the suite's own list of nets

SHORT = {"collisions_pedestrian": "ped", "collisions_vehicle": "veh", "collisions_layout": "layout",
         "red_light": "red", "stop_infraction": "stop", "outside_route_lanes": "off-lane", "route_dev": "dev",
         "route_timeout": "timeout", "vehicle_blocked": "blocked"}


def main(arguments: list[str]) -> None:
    runs = [load_run(argument) for argument in arguments]
    header = ["net", "held out"] + [f"{run.label}: {column}" for run in runs for column in ("routes", "DS / RC / IS",
                                                                                        "infractions")]
    print("| " + " | ".join(header) + " |\n|" + "---|" * len(header))
    totals: dict[str, list[float]] = defaultdict(list)
    for net in NETS:
        row = [net, "yes" if net in HELD_OUT else ""]
        for run in runs:
            records = [d.record for d in run.drives if d.route.rsplit("-", 1)[0] == net]
            scores = np.array([(r.scores.score_composed, r.scores.score_route, r.scores.score_penalty)
                               for r in records]).reshape(-1, 3)
            totals[run.label] += scores[:, 0].tolist()
            counts = Counter(key for r in records for key, texts in r.infractions.items() for _ in texts)
            row += [str(len(records)), "—" if not records else " / ".join(
                        f"{v:.{d}f}" for v, d in zip(scores.mean(axis=0), (1, 1, 3))),
                    ", ".join(f"{n} {SHORT[k]}" for k, n in sorted(counts.items())) or "none"]
        print("| " + " | ".join(row) + " |")
    print("\n" + "; ".join(f"{label}: mean DS {np.mean(ds):.1f} over {len(ds)} routes, lowest net "
                            f"{_lowest(runs[i], ds)}" for i, (label, ds) in enumerate(totals.items())))


def _lowest(run, ds: list[float]) -> str:
    per_net = {net: np.mean([d.record.scores.score_composed for d in run.drives if d.route.rsplit("-", 1)[0] == net])
               for net in NETS if any(d.route.rsplit("-", 1)[0] == net for d in run.drives)}
    net = min(per_net, key=per_net.get)
    return f"{net} {per_net[net]:.1f}"


if __name__ == "__main__":
    main(sys.argv[1:])
