"""`metdrive-sumo report`: evaluation folders side by side, as a markdown + JSON table and PNG plots.

Input: evaluation folders, each holding one or more leaderboard ``simulation_results.json`` files
(below it at any depth) and, when the run ledger wrote one, ``manifest.json``. A folder given as
``LABEL=DIR`` is labelled LABEL; otherwise the manifest's agent names it, else the folder name.
Folders with the same label are several checkpoints (training seeds) of one variant.

Numbers:
- DS / RC / IS: the mean over routes of one evaluation of the suite; the spread is the std over
  training seeds (each seed's mean over its repetitions) when a variant has several, else over
  repetitions. A route id ending in ``_repN`` is repetition N of its route.
- Infractions per km: pooled, all infractions of a kind over all km driven (length x RC / 100),
  as carla_garage's result parser; ``outside_route_lanes`` counts routes with any such driving.
- Paired differences: per route, each variant's DS averaged over its seeds and repetitions; the mean
  difference over the routes both drove and a 95% paired bootstrap interval (routes resampled).
"""

from __future__ import annotations

import json
import re
import statistics
from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass
from itertools import combinations
from pathlib import Path

import numpy as np

from metdrive_sumo.atomic import write_text_atomic
from metdrive_sumo.errors import UserError
from metdrive_sumo.evaluation.results import ResultsError, read_results, write_json_atomic
from metdrive_sumo.evaluation.scoring import INFRACTION_KEYS, RouteRecord, driven_km

HELD_OUT_TOWNS = ("town02", "town05")  # not in data.collect.TRAINING_TOWNS, as the paper's setting
METRICS = (("DS", "score_composed"), ("RC", "score_route"), ("IS", "score_penalty"))
BOOTSTRAP_RESAMPLES = 10_000
BOOTSTRAP_SEED = 0
_REPETITION = re.compile(r"_rep(\d+)$")
_TOWN = re.compile(r"town\d+", re.IGNORECASE)


class ReportError(UserError):
    """An input folder the report cannot read; the message is one line."""


@dataclass(frozen=True)
class Drive:
    """One record of one route: which route, town and repetition it is."""

    route: str
    town: str
    repetition: int
    record: RouteRecord


@dataclass(frozen=True)
class Run:
    """One evaluation folder: one checkpoint of a variant over the suite (any repetitions)."""

    label: str
    folder: Path
    manifest: dict | None
    results_paths: tuple[Path, ...]
    drives: tuple[Drive, ...]
    complete: bool  # every results file has all its routes

    @property
    def route_specs(self) -> dict[str, str]:
        """Route id -> the route its manifest's jobs drive (canonical JSON, without its place in the
        suite); empty without a manifest. Equal ids of two suites are the same route only if these agree."""
        specs: dict[str, str] = {}
        for job in (self.manifest or {}).get("jobs", []):
            route = {key: value for key, value in job.get("route", {}).items() if key != "index"}
            specs.setdefault(str(route.get("route_id", job.get("id"))), json.dumps(route, sort_keys=True))
        return specs


def _drive(record: RouteRecord, folder_name: str) -> Drive:
    match = _REPETITION.search(record.route_id)
    route = record.route_id[:match.start()] if match else record.route_id
    town = _TOWN.search(route)
    return Drive(route, town.group(0).lower() if town else folder_name, int(match.group(1)) if match else 0, record)


def load_run(argument: str) -> Run:
    """The run of one ``DIR`` or ``LABEL=DIR`` argument; raises ReportError naming the problem."""
    label, _, folder_text = argument.rpartition("=") if "=" in argument else ("", "", argument)
    folder = Path(folder_text)
    if not folder.is_dir():
        raise ReportError(f"not an evaluation folder: {folder}")
    paths = tuple(sorted(folder.rglob("simulation_results.json")))
    if not paths:
        raise ReportError(f"{folder}: no simulation_results.json below it")
    manifest = None
    if (folder / "manifest.json").is_file():
        try:
            manifest = json.loads((folder / "manifest.json").read_text(encoding="utf-8"))
        except json.JSONDecodeError as error:
            raise ReportError(f"{folder / 'manifest.json'}: not valid JSON ({error.msg})") from error
    drives, complete = [], True
    for path in paths:
        try:
            results = read_results(path)
        except ResultsError as error:
            raise ReportError(str(error)) from error
        complete &= results.complete
        drives += [_drive(record, path.parent.name) for record in results.records]
    if not drives:
        raise ReportError(f"{folder}: its results files hold no finished route")
    seen = [(d.route, d.repetition) for d in drives]
    if len(set(seen)) != len(seen):
        raise ReportError(f"{folder}: a route appears twice in one repetition (two runs in one folder?)")
    return Run(label or _manifest_label(manifest) or folder.resolve().name, folder, manifest, paths, tuple(drives),
               complete)


def _manifest_label(manifest: dict | None) -> str:
    agent = (manifest or {}).get("agent")
    if isinstance(agent, dict):
        agent = agent.get("label") or agent.get("name")
    return agent if isinstance(agent, str) else ""


# -------------------------------------------------------------------- numbers
def _mean_std(values: Sequence[float]) -> dict[str, float | None]:
    return {"mean": statistics.fmean(values), "std": statistics.stdev(values) if len(values) > 1 else None}


def _suite_means(drives: Sequence[Drive]) -> dict[str, float]:
    return {name: statistics.fmean(getattr(d.record.scores, key) for d in drives) for name, key in METRICS}


def _by(drives: Sequence[Drive], attribute: str) -> dict:
    groups: dict = defaultdict(list)
    for drive in drives:
        groups[getattr(drive, attribute)].append(drive)
    return dict(sorted(groups.items()))


def _manifest_facts(run: Run) -> dict[str, object]:
    """Where a run came from, as its manifest (evaluation.ledger) says."""
    manifest = run.manifest or {}
    suite = manifest.get("suite") if isinstance(manifest.get("suite"), dict) else {}
    return {"folder": str(run.folder), "manifest": str(run.folder / "manifest.json") if run.manifest else None,
            "results": [str(p) for p in run.results_paths], "complete": run.complete,
            "checkpoint_sha256": (manifest.get("checkpoints_sha256") or [None])[0], "suite_hash": suite.get("sha256"),
            "repetitions": suite.get("repetitions", len(_by(run.drives, "repetition")))}


def variant_summary(label: str, runs: Sequence[Run]) -> dict[str, object]:
    """Scores, infractions and per-town / per-route DS of one variant over its runs."""
    drives = [d for run in runs for d in run.drives]
    if len(runs) > 1:  # several training seeds: the spread over seeds of each seed's mean
        samples = [_suite_means(run.drives) for run in runs]
        spread_over = "training seeds"
    else:
        samples = [_suite_means(rep) for rep in _by(runs[0].drives, "repetition").values()]
        spread_over = "repetitions"
    km = sum(driven_km(d.record) for d in drives)
    counts = {key: sum(len(d.record.infractions[key]) for d in drives) for key in INFRACTION_KEYS}
    evaluations = sum(len(_by(run.drives, "repetition")) for run in runs)
    towns = {town: {"held_out": town in HELD_OUT_TOWNS, "routes": len(_by(group, "route")),
                    **_suite_means(group)} for town, group in _by(drives, "town").items()}
    return {
        "label": label, "seeds": len(runs), "repetitions": [len(_by(r.drives, "repetition")) for r in runs],
        "routes": len(_by(drives, "route")), "spread_over": spread_over,
        **{name: _mean_std([s[name] for s in samples]) for name, _ in METRICS},
        "km_driven": km, "infractions_per_km": {key: counts[key] / km for key in INFRACTION_KEYS} if km else {},
        "infractions_per_evaluation": {key: counts[key] / evaluations for key in INFRACTION_KEYS},
        "towns": towns,
        "route_ds": {route: statistics.fmean(d.record.scores.score_composed for d in group)
                     for route, group in _by(drives, "route").items()},
        "sources": [_manifest_facts(run) for run in runs],
    }


def paired_difference(a: dict[str, float], b: dict[str, float]) -> dict[str, object] | None:
    """Mean per-route DS difference a - b over their common routes, with a 95% paired bootstrap interval."""
    routes = sorted(set(a) & set(b))
    if not routes:
        return None
    diffs = np.array([a[route] - b[route] for route in routes])
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    means = diffs[rng.integers(len(diffs), size=(BOOTSTRAP_RESAMPLES, len(diffs)))].mean(axis=1)
    low, high = np.percentile(means, [2.5, 97.5])
    return {"routes": len(routes), "mean": float(diffs.mean()), "ci95": [float(low), float(high)]}


def _route_specs(runs: Sequence[Run]) -> dict[str, str]:
    """The routes the runs' manifests drive, by id; runs of one variant must not drive two routes under one id."""
    specs: dict[str, str] = {}
    for run in runs:
        for route, spec in run.route_specs.items():
            if specs.setdefault(route, spec) != spec:
                raise ReportError(f"the runs labelled {runs[0].label!r} drive different routes named {route!r}")
    return specs


def build_report(runs: Sequence[Run]) -> dict[str, object]:
    """The report's content: one summary per label (in first-seen order) and every pairwise difference."""
    labels: dict[str, list[Run]] = {}
    for run in runs:
        labels.setdefault(run.label, []).append(run)
    specs = {label: _route_specs(group) for label, group in labels.items()}
    agents = [variant_summary(label, group) for label, group in labels.items()]
    paired = []
    for a, b in combinations(agents, 2):
        specs_a, specs_b = specs[a["label"]], specs[b["label"]]
        same = {route for route in set(a["route_ds"]) & set(b["route_ds"])  # equal ids of other suites may differ
                if route not in specs_a or route not in specs_b or specs_a[route] == specs_b[route]}
        difference = paired_difference({r: a["route_ds"][r] for r in same}, {r: b["route_ds"][r] for r in same})
        if difference is not None:
            paired.append({"a": a["label"], "b": b["label"], **difference})
    return {"agents": agents, "paired": paired, "held_out_towns": list(HELD_OUT_TOWNS)}


# -------------------------------------------------------------------- markdown
def _pm(stat: dict[str, float | None], digits: int) -> str:
    return f"{stat['mean']:.{digits}f}" + (f" ± {stat['std']:.{digits}f}" if stat["std"] is not None else "")


def _table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    return ["| " + " | ".join(header) + " |", "|" + "---|" * len(header), *("| " + " | ".join(r) + " |" for r in rows)]


def report_markdown(report: dict, command: str, plots: Sequence[str]) -> str:
    agents = report["agents"]
    lines = ["# Evaluation report", "", f"Produced by: `{command}`", "",
             "DS / RC / IS: mean over the routes of one evaluation; ± the std over training seeds where a "
             "variant has several checkpoints, else over repetitions (none shown for one).", ""]
    lines += _table(["agent", "seeds", "repetitions", "routes", "DS", "RC", "IS", "spread over"],
                    [[a["label"], str(a["seeds"]), "/".join(map(str, a["repetitions"])), str(a["routes"]),
                      _pm(a["DS"], 1), _pm(a["RC"], 1), _pm(a["IS"], 3), a["spread_over"]] for a in agents])
    lines += ["", "## Infractions per km", "",
              "Pooled: all infractions of a kind over all km driven (route length × RC / 100).", ""]
    lines += _table(["agent", "km driven", *INFRACTION_KEYS],
                    [[a["label"], f"{a['km_driven']:.1f}",
                      *(f"{a['infractions_per_km'].get(k, 0.0):.3f}" for k in INFRACTION_KEYS)] for a in agents])
    towns = sorted({town for a in agents for town in a["towns"]})
    lines += ["", "## Per town (DS / RC / IS)", "", "Held-out towns (never in the training data) are marked.", ""]
    lines += _table(["town", *(a["label"] for a in agents)],
                    [[town + (" (held out)" if town in HELD_OUT_TOWNS else ""),
                      *(_town_cell(a["towns"].get(town)) for a in agents)] for town in towns])
    if report["paired"]:
        lines += ["", "## Paired DS differences on the same routes", "",
                  f"Per route DS averaged over seeds and repetitions; 95% paired bootstrap interval "
                  f"({BOOTSTRAP_RESAMPLES} resamples of the routes, seed {BOOTSTRAP_SEED}).", ""]
        lines += _table(["A − B", "routes", "mean ΔDS", "95% interval"],
                        [[f"{p['a']} − {p['b']}", str(p["routes"]), f"{p['mean']:+.1f}",
                          f"[{p['ci95'][0]:+.1f}, {p['ci95'][1]:+.1f}]"] for p in report["paired"]])
    lines += ["", "## Sources", ""]
    lines += _table(["agent", "folder", "manifest", "checkpoint SHA-256", "suite hash", "complete"],
                    [[a["label"], s["folder"], s["manifest"] or "none",
                      (s["checkpoint_sha256"] or "—")[:16], (s["suite_hash"] or "—")[:16], "yes" if s["complete"] else "no"]
                     for a in agents for s in a["sources"]])
    lines += ["", *(f"![{name}]({name})" for name in plots)]
    return "\n".join(lines) + "\n"


def _town_cell(town: dict | None) -> str:
    return "—" if town is None else f"{town['DS']:.1f} / {town['RC']:.1f} / {town['IS']:.2f} ({town['routes']})"


# -------------------------------------------------------------------- plots
def write_plots(report: dict, out_dir: Path) -> list[str]:
    """DS per agent with error bars, a route x agent DS heat map and stacked infraction counts."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    agents = report["agents"]
    labels = [a["label"] for a in agents]
    figures = {}
    fig, ax = plt.subplots(figsize=(1.2 + 1.1 * len(agents), 3.5))
    ax.bar(labels, [a["DS"]["mean"] for a in agents], yerr=[a["DS"]["std"] or 0.0 for a in agents], capsize=4,
           color="tab:blue")
    ax.set_ylabel("driving score"), ax.set_ylim(0, 105), ax.set_title("DS per agent (± std)")
    figures["ds_per_agent.png"] = fig

    routes = sorted({r for a in agents for r in a["route_ds"]})
    grid = np.array([[a["route_ds"].get(r, np.nan) for a in agents] for r in routes])
    fig, ax = plt.subplots(figsize=(1.5 + 1.0 * len(agents), 1.0 + 0.22 * len(routes)))
    image = ax.imshow(grid, cmap="RdYlGn", vmin=0, vmax=100, aspect="auto")
    ax.set_xticks(range(len(labels)), labels, rotation=30, ha="right")
    ax.set_yticks(range(len(routes)), routes, fontsize=7)
    fig.colorbar(image, ax=ax, label="DS"), ax.set_title("DS per route")
    figures["ds_heatmap.png"] = fig

    fig, ax = plt.subplots(figsize=(1.5 + 1.1 * len(agents), 3.8))
    bottom = np.zeros(len(agents))
    for key in INFRACTION_KEYS:
        counts = np.array([a["infractions_per_evaluation"][key] for a in agents])
        if counts.any():
            ax.bar(labels, counts, bottom=bottom, label=key)
            bottom += counts
    ax.set_ylabel("infractions per evaluation of the suite"), ax.set_title("Infractions by kind")
    if bottom.any():
        ax.legend(fontsize=7)
    figures["infractions.png"] = fig

    for name, figure in figures.items():
        figure.tight_layout()
        tmp = out_dir / f".{name}.tmp.png"
        figure.savefig(tmp, dpi=110)
        plt.close(figure)
        tmp.replace(out_dir / name)
    return list(figures)


def write_report(arguments: Sequence[str], out_dir: Path, command: str) -> dict[str, object]:
    """Read every folder (all before any output), then write report.md, report.json and the plots."""
    runs = [load_run(argument) for argument in arguments]
    report = build_report(runs)
    out_dir.mkdir(parents=True, exist_ok=True)
    plots = write_plots(report, out_dir)
    write_json_atomic(out_dir / "report.json", {"command": command, **report})
    write_text_atomic(out_dir / "report.md", report_markdown(report, command, plots))
    return report
