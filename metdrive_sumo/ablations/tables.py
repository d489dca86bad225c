"""The paper's Tables I–III beside ours, from every evaluation of an ablation run that has finished."""

from __future__ import annotations

from pathlib import Path

from rich.console import Console

from metdrive_sumo.ablations.plan import PAPER_ROWS, AblationPlan
from metdrive_sumo.atomic import write_text_atomic
from metdrive_sumo.evaluation.ledger import Ledger
from metdrive_sumo.evaluation.report import write_report

TABLE_TITLES = {"I": "Table I: METDrive against TransFuser(++)", "II": "Table II: without the temporal-guidance loss",
                "III": "Table III: ego-state sequences without decomposition"}


def finished_jobs(folder: Path) -> int | None:
    """The number of jobs of the finished evaluation in ``folder``; None while one lacks its result."""
    if not (folder / "manifest.json").exists():
        return None
    ledger = Ledger.open(folder)
    ledger.close()
    return ledger.total if len(ledger.results) == ledger.total else None


def finished_evaluations(plan: AblationPlan) -> list[tuple[str, Path]]:
    """(label, folder) of every finished evaluation: the expert, then each training run's by variant."""
    found = [("expert", plan.out / "expert" / "suite")] if plan.expert else []
    found += [(run.variant, run.folder / "suite") for run in plan.runs()]
    return [(label, folder) for label, folder in found if finished_jobs(folder) is not None]


def write_tables(plan: AblationPlan, console: Console) -> Path | None:
    """The report of the finished evaluations and ``tables.md``; None while nothing has finished."""
    evaluations = finished_evaluations(plan)
    if not evaluations:
        return None
    report = write_report([f"{label}={folder}" for label, folder in evaluations], plan.out / "report",
                          f"metdrive-sumo ablations --out {plan.out}")
    path = plan.out / "tables.md"
    write_text_atomic(path, tables_markdown(plan, report))
    console.print(f"tables: {path} ({len(evaluations)} evaluations finished)")
    return path


def _cell(agent: dict | None, metric: str, digits: int) -> str:
    if agent is None:
        return "—"
    stat = agent[metric]
    return f"{stat['mean']:.{digits}f}" + (f" ± {stat['std']:.{digits}f}" if stat["std"] is not None else "")


def _paired(report: dict, label: str, reference: str) -> str:
    for pair in report["paired"]:
        if {pair["a"], pair["b"]} == {label, reference}:
            sign = 1 if pair["a"] == label else -1
            low, high = sorted(sign * bound for bound in pair["ci95"])
            return f"{sign * pair['mean']:+.1f} [{low:+.1f}, {high:+.1f}]"
    return "—"


def tables_markdown(plan: AblationPlan, report: dict) -> str:
    agents = {agent["label"]: agent for agent in report["agents"]}
    lines = ["# The paper's Tables I–III in SUMO", "",
             f"Suite: `{plan.scenario}`. Ours: DS / RC / IS as the mean over the suite's routes, ± the std over "
             "training seeds; ΔDS: the paired per-route DS difference against METDrive with its 95% bootstrap "
             "interval. Paper: CARLA Longest6.", ""]
    if "expert" in agents:
        expert = agents["expert"]
        lines += [f"Expert (privileged): DS {_cell(expert, 'DS', 1)}, RC {_cell(expert, 'RC', 1)}, "
                  f"IS {_cell(expert, 'IS', 3)}.", ""]
    for table, title in TABLE_TITLES.items():
        variants = [v for v, row in PAPER_ROWS.items() if row.table == table and v in plan.seeds]
        if not variants:
            continue
        if table != "I" and "metdrive" in plan.seeds:
            variants.insert(0, "metdrive")  # the reference row of each ablation table
        lines += [f"## {title}", "", "| method (paper) | variant | seeds done | paper DS | paper RC | paper IS "
                  "| DS | RC | IS | ΔDS vs metdrive |", "|" + "---|" * 10]
        for variant in variants:
            paper, agent = PAPER_ROWS[variant], agents.get(variant)
            lines.append(f"| {paper.method} | {variant} | {agent['seeds'] if agent else 0} of {plan.seeds[variant]} "
                         f"| {paper.ds:g} | {paper.rc:g} | {paper.infraction_score:.2f} | {_cell(agent, 'DS', 1)} "
                         f"| {_cell(agent, 'RC', 1)} | {_cell(agent, 'IS', 3)} "
                         f"| {'—' if variant == 'metdrive' else _paired(report, variant, 'metdrive')} |")
        lines.append("")
    lines += ["The full report (infractions per km, per town, every pair, sources): `report/report.md`.", ""]
    return "\n".join(lines)
