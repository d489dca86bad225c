"""`metdrive-sumo collect`, `train` and `pipeline`: the dataset and the training chain."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Sequence

from metdrive_sumo.cli_options import (UsageError, add_command, add_recipe_options, add_route_set_options,
                                       add_traffic_options, positive_float, positive_int, train_recipe)
from metdrive_sumo.console import make_console
from metdrive_sumo.sensors.rig import SENSOR_PRESETS
from metdrive_sumo.studies.command import STUDY_FILES
from metdrive_sumo.training.recipe import TrainRecipe

console = make_console()
DAGGER_SEED_STRIDE = 1000  # DAgger round r collects its routes from seed + r * this


def add_collect_parser(commands: argparse._SubParsersAction) -> None:
    collect = add_command(commands, "collect", "record expert episodes over many routes: the training dataset",
                       _collect)
    collect.add_argument("--nets", nargs="+", metavar="NET", required=True,
                         help="random routes on these nets; with --study, the towns every family drives")
    add_route_set_options(collect, "routes per net; with --study, episodes per family")
    collect.add_argument("--study", choices=sorted(STUDY_FILES),
                         help="record the study's staged light encounters (with --seed added to their seeds, as "
                              "`study` does) instead of random routes; --route-length and --traffic do not apply "
                              "(default: random routes)")
    collect.add_argument("--families", nargs="+", metavar="NAME",
                         help="with --study: only these families (default: all)")
    collect.add_argument("--out", type=Path, required=True, help="folder of the recorded episodes")
    collect.add_argument("--preset", choices=SENSOR_PRESETS, default="lite", help="sensor rig")
    collect.add_argument("--perturb", action="store_true",
                         help="inject seeded steering bursts (DART-style recovery data; bursts are flagged)")
    collect.add_argument("--learner", type=Path, metavar="PT",
                         help="DAgger: this checkpoint drives stretches and the expert takes over; "
                              "the expert's recoveries are the labels (default: the expert drives alone)")
    collect.add_argument("--hold-at-green", action="store_true",
                         help="stop and stand a few seconds at a seeded share of the green lights: light-head data "
                              "of standing at a green line; the held frames are flagged (default: off)")


def add_train_parser(commands: argparse._SubParsersAction) -> None:
    train = add_command(commands, "train", "train METDrive (or a baseline/ablation) on recorded episodes", _train)
    train.add_argument("--data", type=Path, required=True, help="folder of episodes from `collect`")
    train.add_argument("--out", type=Path, required=True, help="checkpoints, CSV log and loss curve")
    train.add_argument("--seed", type=int, default=TrainRecipe.seed,
                       help="seed of the initial weights, the validation split and the sample order")
    train.add_argument("--threads", type=int, default=None, help="torch threads (default: all cores)")
    train.add_argument("--resume", action="store_true", help="continue from OUT/last.pt")
    train.add_argument("--init", dest="init_from", type=str, default=TrainRecipe.init_from, metavar="PT",
                       help="start from these weights (fine-tune; default: fresh weights)")
    add_recipe_options(train)


def add_pipeline_parser(commands: argparse._SubParsersAction) -> None:
    pipeline = add_command(commands, "pipeline", "collect + train + install: an empty folder to a checkpoint "
                        "(the shipped chain by default)", _pipeline)
    pipeline.add_argument("--out", type=Path, required=True, help="episodes in OUT/episodes, training in OUT/MODEL")
    pipeline.add_argument("--nets", nargs="+", metavar="NET",
                          help="collect on these nets (default: the training towns)")
    pipeline.add_argument("--routes", type=int, default=4, help="perturbed expert routes per net")
    add_traffic_options(pipeline)
    pipeline.add_argument("--seed", type=int, default=TrainRecipe.seed,
                          help="seed of the first collection's routes and of training; DAgger round r collects "
                               f"from seed S + {DAGGER_SEED_STRIDE} r")
    pipeline.add_argument("--workers", type=positive_int, default=2, help="collect processes")
    pipeline.add_argument("--threads", type=int, default=None, help="torch threads (default: all cores)")
    add_recipe_options(pipeline)
    pipeline.add_argument("--dagger-rounds", type=int, default=1,
                          help="rounds of learner-driven collection and fine-tuning after the first training "
                               "(default 1: the shipped recipe)")
    pipeline.add_argument("--dagger-epochs", type=int, default=1, help="fine-tuning epochs per DAgger round")
    pipeline.add_argument("--dagger-lr", type=positive_float, default=5e-4, help="fine-tuning peak learning rate")
    pipeline.add_argument("--install", type=Path, metavar="PT",
                          help="copy the best checkpoint here (default: leave it in OUT)")


def _collect(args: argparse.Namespace) -> None:
    if args.families and not args.study:
        raise UsageError("collect --families needs --study")
    _collect_episodes(nets=args.nets, routes=args.routes, route_length_m=args.route_length, traffic=args.traffic,
                      seed=args.seed, workers=args.workers, out=args.out, preset=args.preset, perturb=args.perturb,
                      learner=args.learner, study=args.study, families=args.families, hold_at_green=args.hold_at_green)


def _collect_episodes(*, nets: Sequence[str], routes: int, route_length_m: float, traffic: str, seed: int,
                      workers: int, out: Path, preset: str, perturb: bool, learner: Path | None,
                      study: str | None = None, families: list[str] | None = None,
                      hold_at_green: bool = False) -> None:
    """`collect`: record the expert (perturbed, or taking turns with ``learner``, holding at green lights if
    asked) on seeded random routes, or on a study's staged encounters."""
    import time

    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from metdrive_sumo.data.collect import (CollectedEpisode, CollectJob, PerturbationConfig, TakeoverConfig, collect,
                                            missing_jobs)
    from metdrive_sumo.data.holds import HoldConfig
    from metdrive_sumo.evaluation.suite import random_route_jobs
    from metdrive_sumo.studies.traffic_lights import study_jobs
    from metdrive_sumo.world.towns import resolve_net

    if routes < 1:
        raise UsageError(f"collect needs --routes >= 1, got {routes}")
    for net in nets:
        resolve_net(net)  # an unknown or broken net fails before any worker starts
    takeover = None
    if learner:
        from metdrive_sumo.model.checkpoint import load_checkpoint

        load_checkpoint(learner)  # a missing or corrupt checkpoint fails before any worker starts
        takeover = TakeoverConfig(str(learner))
    jobs = (study_jobs(STUDY_FILES[study], routes, seed, families, list(nets)) if study
            else random_route_jobs(nets, routes, route_length_m, traffic, seed))
    holds = HoldConfig() if hold_at_green else None
    driver = (f"{'perturbed ' if perturb else ''}expert" + (f" taking turns with {learner}" if takeover else "")
              + (", holding at green lights" if holds else ""))
    missing = missing_jobs(jobs, out, takeover, holds)
    if not missing:
        console.print(f"all {len(jobs)} episodes are in {out}: nothing to record")
        return
    where = f"staged light encounters of {study}" if study else f"{traffic} traffic"
    console.print(f"{len(jobs)} episodes ({len(jobs) - len(missing)} on disk), {preset} sensors, {where}, "
                  f"{driver}, {workers} workers -> {out}")
    started_s, totals = time.perf_counter(), {"sim_s": 0.0, "frames": 0, "perturbed": 0}
    progress = Progress(TextColumn("[bold]collect"), BarColumn(), MofNCompleteColumn(),
                        TextColumn("{task.fields[status]}"), TimeElapsedColumn(), console=console)

    def on_episode(job: CollectJob, episode: CollectedEpisode) -> None:
        totals["sim_s"] += episode.sim_s
        totals["frames"] += episode.frames
        totals["perturbed"] += episode.perturbed_frames
        progress.console.print(f"{episode.path.name}: {episode.status}, {episode.frames} frames, "
                               f"{episode.sim_s:.0f} s simulated")
        progress.update(task, advance=1, status=f"{totals['sim_s']:.0f} s simulated")

    with progress:
        task = progress.add_task("collect", total=len(missing), status="")
        episodes = collect(jobs, out, preset=preset, perturbation=PerturbationConfig() if perturb else None,
                           workers=workers, on_episode=on_episode, takeover=takeover, holds=holds)
    wall_s = time.perf_counter() - started_s
    recorded = [episode for episode in episodes if episode.path.exists()]
    console.print(f"{len(recorded)} episodes recorded ({len(episodes) - len(recorded)} failed), "
                  f"{totals['frames']} frames ({totals['perturbed']} perturbed), "
                  f"{totals['sim_s']:.0f} s simulated in {wall_s:.0f} s wall "
                  f"({totals['sim_s'] / wall_s:.1f}x real time)")
    console.print(f"episodes: {out}")


def _train(args: argparse.Namespace) -> None:
    _train_recipe(args.data, args.out, train_recipe(args), resume=args.resume, threads=args.threads)


def _train_recipe(data: Path, out: Path, recipe: TrainRecipe, *, resume: bool = False,
                  threads: int | None = None) -> Path:
    """`train`: ``recipe`` on the episodes in ``data``; the path of the best checkpoint."""
    from metdrive_sumo.training.train import train_folder

    result = train_folder(data, out, recipe, resume=resume, threads=threads)
    last = result.history[-1] if result.history else {}
    console.print(f"best checkpoint: {result.best_path}  (last epoch: "
                  + ", ".join(f"{k} {v:.4g}" for k, v in last.items() if isinstance(v, float)) + ")")
    return result.best_path


def _pipeline(args: argparse.Namespace) -> None:
    """The lite recipe end to end: `collect` perturbed expert episodes on the training towns, `train`, then
    DAgger rounds (`collect --learner` with the best checkpoint so far, fine-tune on every episode with
    `train --init`), then install the last best checkpoint."""
    from metdrive_sumo.atomic import copy_atomic
    from metdrive_sumo.data.collect import TRAINING_TOWNS

    if args.dagger_rounds < 0 or args.dagger_epochs < 1:
        raise UsageError("pipeline needs --dagger-rounds >= 0 and --dagger-epochs >= 1")
    recipe = train_recipe(args)
    episodes = args.out / "episodes"

    def collect_into_episodes(seed: int, learner: Path | None) -> None:
        _collect_episodes(nets=args.nets or list(TRAINING_TOWNS), routes=args.routes,
                          route_length_m=args.route_length, traffic=args.traffic, seed=seed, workers=args.workers,
                          out=episodes, preset=recipe.preset, perturb=learner is None, learner=learner)

    collect_into_episodes(args.seed, None)
    best = _train_recipe(episodes, args.out / recipe.variant, recipe, threads=args.threads)
    for round_number in range(1, args.dagger_rounds + 1):
        collect_into_episodes(args.seed + DAGGER_SEED_STRIDE * round_number, best)
        fine_tuning = recipe.replace(epochs=args.dagger_epochs, lr=args.dagger_lr, init_from=str(best))
        best = _train_recipe(episodes, args.out / f"{recipe.variant}-dagger{round_number}", fine_tuning,
                             threads=args.threads)
    if args.install:
        copy_atomic(best, args.install)
        console.print(f"installed: {args.install}")
