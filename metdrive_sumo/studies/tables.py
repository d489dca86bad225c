"""The study's outputs: per family and agent the verdict rates (95 % Wilson intervals), departure
delays, speed oscillation, jerk and expectation checks, as markdown and JSON; speed profiles as PNG.

Everything is derived from the run folders (ledger records and encounter files), so a resumed study
writes the same tables as one that never stopped.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from metdrive_sumo.evaluation.ledger import Ledger
from metdrive_sumo.evaluation.results import write_text_atomic
from metdrive_sumo.evaluation.scoring import RouteRecord
from metdrive_sumo.studies.encounters import Encounter, job_encounters_path, read_encounters
from metdrive_sumo.studies.traffic_lights import StudyJob, check_expectation, from_payload
from metdrive_sumo.studies.verdicts import KINDS
from metdrive_sumo.types import GREEN_LETTERS, RED_LETTERS, YELLOW_LETTERS

WILSON_Z = 1.959963984540054  # the 97.5 % normal quantile: a 95 % interval
FAILURE_KINDS = KINDS[:-1]  # every kind but "correct"


@dataclass(frozen=True)
class StudyEpisode:
    """One finished staged episode of one agent."""

    agent: str
    job: StudyJob
    record: RouteRecord
    encounters: list[Encounter]
    problems: list[str]  # how it departs from the family's expectation (empty: as expected)

    @property
    def staged(self) -> Encounter | None:
        return next((e for e in self.encounters if e.meta.get("staged")), None)

    @property
    def failed(self) -> bool:
        staged = self.staged
        return bool(self.problems) or staged is None or staged.verdict().kind != "correct"


def load_episodes(run_dir: Path, agent: str) -> list[StudyEpisode]:
    """The finished episodes of one agent's study run, in job order."""
    ledger = Ledger.open(run_dir)
    ledger.close()
    episodes = []
    for job in ledger.jobs.values():
        if job.id not in ledger.results or job.stage is None:
            continue
        record, path = ledger.results[job.id].record, job_encounters_path(run_dir, job)
        encounters = read_encounters(path) if path.exists() else []
        study_job = from_payload(job.route, job.stage)
        episodes.append(StudyEpisode(agent, study_job, record, encounters,
                                     check_expectation(study_job, record, encounters)))
    return episodes


def wilson_interval(successes: int, trials: int, z: float = WILSON_Z) -> tuple[float, float]:
    """Wilson's score interval of a proportion (no trials: the whole of [0, 1])."""
    if trials == 0:
        return 0.0, 1.0
    p = successes / trials
    denominator = 1 + z * z / trials
    centre = (p + z * z / (2 * trials)) / denominator
    half = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / denominator
    return max(0.0, centre - half), min(1.0, centre + half)


def _rate(count: int, trials: int) -> dict:
    low, high = wilson_interval(count, trials)
    return {"count": count, "n": trials, "rate": round(count / trials, 4) if trials else None,
            "low": round(low, 4), "high": round(high, 4)}


def _spread(values: list[float]) -> dict:
    if not values:
        return {"n": 0, "median": None, "q25": None, "q75": None, "max": None}
    q25, median, q75 = np.percentile(values, [25, 50, 75])
    return {"n": len(values), "median": round(float(median), 3), "q25": round(float(q25), 3),
            "q75": round(float(q75), 3), "max": round(float(max(values)), 3)}


def family_row(episodes: list[StudyEpisode]) -> dict:
    """The figures of one family and one agent."""
    verdicts = [e.staged.verdict() for e in episodes if e.staged is not None]
    n = len(verdicts)
    return {
        "family": episodes[0].job.family, "agent": episodes[0].agent, "episodes": len(episodes),
        "staged_encounters": n,
        "correct": _rate(sum(v.kind == "correct" for v in verdicts), n),
        **{kind: _rate(sum(kind in v.kinds for v in verdicts), n) for kind in FAILURE_KINDS},
        "departure_delay_s": _spread([v.departure_delay_s for v in verdicts if v.departure_delay_s is not None]),
        "reversals_per_min": _spread([v.reversals_per_min for v in verdicts]),
        "rms_jerk_mps3": _spread([v.rms_jerk_mps3 for v in verdicts]),
        "expectation_met": _rate(sum(not e.problems for e in episodes), len(episodes)),
        "expectation_text": episodes[0].job.expect.text,
        "problems": {e.job.route.route_id: e.problems for e in episodes if e.problems},
    }


def study_rows(episodes: list[StudyEpisode]) -> list[dict]:
    """One row per (family, agent), families in file order, agents in the order given."""
    groups: dict[tuple[str, str], list[StudyEpisode]] = {}
    for episode in episodes:
        groups.setdefault((episode.job.family, episode.agent), []).append(episode)
    order = {family: i for i, family in enumerate(dict.fromkeys(e.job.family for e in episodes))}
    return [family_row(group) for _, group in sorted(groups.items(), key=lambda item: order[item[0][0]])]


def _percent(rate: dict) -> str:
    if not rate["n"]:
        return "–"
    return f"{rate['count']}/{rate['n']} ({100 * rate['low']:.0f}–{100 * rate['high']:.0f} %)"


def _median_iqr(spread: dict) -> str:
    return "–" if not spread["n"] else f"{spread['median']:.2f} [{spread['q25']:.2f}, {spread['q75']:.2f}]"


COLUMNS = ("family", "agent", "episodes", "correct", *FAILURE_KINDS, "departure delay s", "reversals / min",
           "RMS jerk m/s³", "expectation met")


def markdown_table(rows: list[dict]) -> list[str]:
    lines = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    for row in rows:
        cells = [row["family"], row["agent"], str(row["episodes"]), _percent(row["correct"]),
                 *(_percent(row[kind]) for kind in FAILURE_KINDS), _median_iqr(row["departure_delay_s"]),
                 _median_iqr(row["reversals_per_min"]), _median_iqr(row["rms_jerk_mps3"]),
                 _percent(row["expectation_met"])]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def write_tables(out_dir: Path, rows: list[dict], command: str) -> tuple[Path, Path]:
    """``OUT/tables.md`` and ``OUT/tables.json``, atomically."""
    md, js = Path(out_dir) / "tables.md", Path(out_dir) / "tables.json"
    lines = [f"Produced by: `{command}`", "",
             "Verdicts at the staged light: count / encounters (95 % Wilson interval); a verdict counts every kind "
             "that applies. Departure delay, reversals and RMS jerk: median [IQR] over the staged encounters.", "",
             *markdown_table(rows), ""]
    failed = [(row, route_id, problems) for row in rows for route_id, problems in row["problems"].items()]
    if failed:
        lines += ["Expectations not met:", ""]
        lines += [f"- {row['agent']} {route_id}: {'; '.join(problems)}" for row, route_id, problems in failed]
    write_text_atomic(md, "\n".join(lines) + "\n")
    write_text_atomic(js, json.dumps({"command": command, "rows": rows}, indent=1) + "\n")
    return md, js


# ------------------------------------------------------------------ speed profiles
def light_colour(letter: str) -> str:
    if letter in GREEN_LETTERS:
        return "tab:green"
    if letter in YELLOW_LETTERS:
        return "gold"
    if letter in RED_LETTERS:
        return "tab:red"
    return "lightgrey"  # off (o, O) and anything else


def plot_profiles(path: Path, family: str, panels: list[tuple[str, StudyEpisode]]) -> Path:
    """Speed over time at the staged light, its state as coloured bands, one panel per agent (the
    style of the METDrive paper's Figs. 5 and 6); the stop-line crossing dashed."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from metdrive_sumo.studies.verdicts import crossing_index

    figure, axes = plt.subplots(len(panels), 1, figsize=(8, 2.4 * len(panels)), squeeze=False, sharex=True)
    for axis, (agent, episode) in zip(axes[:, 0], panels):
        staged = episode.staged
        if staged is None:
            axis.set_title(f"{agent}: never reached the staged light")
            continue
        timeline = staged.timeline()
        t_s = timeline.time_s - timeline.time_s[0]
        start = 0
        for i in range(1, len(timeline.state) + 1):
            if i == len(timeline.state) or timeline.state[i] != timeline.state[start]:
                end_s = t_s[i] if i < len(t_s) else t_s[-1]
                axis.axvspan(t_s[start], end_s, color=light_colour(timeline.state[start]), alpha=0.25, lw=0)
                start = i
        axis.plot(t_s, timeline.speed_mps * 3.6, color="black", lw=1.5)
        crossing = crossing_index(timeline)
        if crossing is not None:
            axis.axvline(t_s[crossing], color="black", ls="--", lw=0.8)
        verdict = staged.verdict()
        axis.set_title(f"{agent}: {verdict.kind} ({verdict.reversals_per_min:.1f} reversals/min, "
                       f"RMS jerk {verdict.rms_jerk_mps3:.2f} m/s³)", fontsize=9)
        axis.set_ylabel("speed (km/h)")
        axis.set_ylim(bottom=0)
    axes[-1, 0].set_xlabel("time since the approach began (s); dashed: stop line crossed")
    first = panels[0][1].job
    figure.suptitle(f"{family}: {first.route.route_id} ({first.stage.kind})", fontsize=10)
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp.png")
    figure.savefig(tmp, dpi=110)
    plt.close(figure)
    tmp.replace(path)
    return path
