"""Run an ablation plan stage by stage; every stage skips what a stopped run already finished.

Stages: the shared expert collect (an episode on disk is finished: the recorder writes it under a
temporary name and renames it at the end), the expert's evaluation, then per training run its
training (resumed from ``last.pt``), DAgger rounds (collect, fine-tune) and its evaluation on the
suite (resumed from its ledger). After every evaluation the report and the tables are rewritten.
"""

from __future__ import annotations

import csv
import os
from pathlib import Path

from rich.console import Console

from metdrive_sumo.ablations.plan import AblationPlan, TrainingRun
from metdrive_sumo.ablations.tables import finished_jobs, write_tables
from metdrive_sumo.agents.registry import AgentSpec
from metdrive_sumo.data.collect import PerturbationConfig, TakeoverConfig, collect, missing_jobs
from metdrive_sumo.evaluation.runner import RouteJob
from metdrive_sumo.evaluation.scenario import load_scenario
from metdrive_sumo.evaluation.suite import evaluate, random_route_jobs, summary_rows, write_summary
from metdrive_sumo.training.commands import DAGGER_SEED_STRIDE
from metdrive_sumo.training.recipe import TrainRecipe


def run_ablations(plan: AblationPlan, *, workers: int, threads: int | None, console: Console,
                  command: str) -> Path | None:
    """Every stage of ``plan`` not finished yet; the path of the tables (None if no evaluation finished)."""
    plan.check_folder()
    routes = load_scenario(plan.scenario)  # a broken suite fails before any work
    expert_jobs = random_route_jobs(plan.collect_nets, plan.collect_routes, plan.route_length_m, plan.traffic,
                                    plan.collect_seed)
    _collect_missing(expert_jobs, plan.episodes, None, workers, console, "expert collect")
    if plan.expert:
        _evaluate(routes, AgentSpec("expert"), plan.out / "expert" / "suite", plan, workers, console, command)
    for run in plan.runs():
        best = _train(plan.episodes, run.folder / "train", plan.recipe_of(run), threads, console, run.label)
        for round_number in range(1, plan.dagger_rounds + 1):
            best = _dagger_round(plan, run, round_number, best, workers, threads, console)
        _evaluate(routes, AgentSpec(run.agent, checkpoint=best), run.folder / "suite", plan, workers, console, command)
    return write_tables(plan, console)


def _collect_missing(jobs: list[RouteJob], out: Path, takeover: TakeoverConfig | None, workers: int,
                     console: Console, what: str) -> None:
    missing = missing_jobs(jobs, out, takeover)
    console.print(f"{what}: {len(jobs) - len(missing)} of {len(jobs)} episodes on disk, {len(missing)} to record")
    if missing:
        collect(missing, out, perturbation=None if takeover else PerturbationConfig(), workers=workers,
                takeover=takeover, on_episode=lambda job, episode: console.print(
                    f"  {episode.path.name}: {episode.status}, {episode.frames} frames"))


def _trained_epochs(folder: Path) -> int:
    log = folder / "train_log.csv"  # training.train.LOG_CSV: one row per finished epoch
    if not log.exists():
        return 0
    with log.open(newline="") as file:
        return sum(1 for _ in csv.DictReader(file))


def _train(episodes: Path, folder: Path, recipe: TrainRecipe, threads: int | None, console: Console,
           label: str) -> Path:
    from metdrive_sumo.training.train import BEST, LAST, train_folder

    if _trained_epochs(folder) >= recipe.epochs and (folder / BEST).exists():
        console.print(f"{label}: {folder.name} done ({recipe.epochs} epochs)")
        return folder / BEST
    console.print(f"{label}: training {folder.name} ({recipe.variant}, seed {recipe.seed})")
    return train_folder(episodes, folder, recipe, resume=(folder / LAST).exists(), threads=threads).best_path


def _dagger_round(plan: AblationPlan, run: TrainingRun, round_number: int, best: Path, workers: int,
                  threads: int | None, console: Console) -> Path:
    """Link the shared episodes into the run's own folder, collect with the learner, fine-tune on all."""
    episodes = run.folder / "episodes"
    episodes.mkdir(parents=True, exist_ok=True)
    for shared in sorted(plan.episodes.glob("*.mcap")):
        link = episodes / shared.name
        if not link.exists():
            link.symlink_to(os.path.relpath(shared, episodes))
    takeover = TakeoverConfig(str(best))
    jobs = random_route_jobs(plan.collect_nets, plan.collect_routes, plan.route_length_m, plan.traffic,
                             plan.collect_seed + DAGGER_SEED_STRIDE * round_number)
    _collect_missing(jobs, episodes, takeover, workers, console, f"{run.label}: DAgger round {round_number} collect")
    fine_tuning = plan.recipe_of(run).replace(epochs=plan.dagger_epochs, lr=plan.dagger_lr, init_from=str(best))
    return _train(episodes, run.folder / f"dagger{round_number}", fine_tuning, threads, console, run.label)


def _evaluate(routes: list[RouteJob], agent: AgentSpec, folder: Path, plan: AblationPlan, workers: int,
              console: Console, command: str) -> None:
    """Evaluate (or continue evaluating) one checkpoint on the suite; the tables follow each new evaluation."""
    where = folder.relative_to(plan.out)
    if (jobs := finished_jobs(folder)) is not None:
        console.print(f"{where}: evaluated ({jobs} jobs)")
        return
    console.print(f"{where}: evaluating {agent.name} on {plan.scenario.name}")
    outcome = evaluate(routes, plan.scenario.stem, agent, folder, group=lambda route: plan.scenario.stem,
                       workers=workers, resume=(folder / "manifest.json").exists(), console=console, command=command)
    write_summary(folder / "summary.md", command, summary_rows(outcome.ledger))
    write_tables(plan, console)
