"""`metdrive-sumo ablations`: the paper's Tables I–III in SUMO, one resumable command."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from metdrive_sumo.ablations.plan import DEFAULT_SEEDS, PAPER_ROWS, AblationPlan
from metdrive_sumo.cli_options import (add_command, add_recipe_options, add_traffic_options, positive_float,
                                       positive_int, train_recipe)
from metdrive_sumo.console import make_console
from metdrive_sumo.data.collect import TRAINING_TOWNS

LONGEST6 = Path(__file__).resolve().parents[2] / "scenarios" / "longest6.toml"


def add_ablations_parser(commands: argparse._SubParsersAction) -> None:
    ablations = add_command(commands, "ablations", "the paper's Tables I-III: train every variant from several "
                            "seeds on one expert collect, evaluate each on a suite; rerun to continue", _ablations)
    ablations.add_argument("--out", type=Path, required=True,
                           help="the run folder (ablations.json, episodes/, runs/, report/, tables.md)")
    ablations.add_argument("--scenario", type=Path, default=LONGEST6,
                           help="the suite every checkpoint drives (default: scenarios/longest6.toml)")
    ablations.add_argument("--variants", nargs="+", choices=PAPER_ROWS, default=list(DEFAULT_SEEDS), metavar="V",
                           help=f"variants to train (default: all of {', '.join(PAPER_ROWS)})")
    ablations.add_argument("--seeds", type=positive_int, default=None, metavar="N",
                           help="training seeds of every variant (default: 3 for metdrive and transfuser, 2 for "
                                "the ablations)")
    ablations.add_argument("--nets", nargs="+", default=list(TRAINING_TOWNS), metavar="NET",
                           help="the expert collect's nets (default: the training towns)")
    ablations.add_argument("--routes", type=positive_int, default=4, help="perturbed expert routes per net")
    add_traffic_options(ablations)
    ablations.add_argument("--collect-seed", type=int, default=0,
                           help="seed of the expert collect's routes; DAgger round r collects from it + 1000 r")
    ablations.add_argument("--dagger-rounds", type=int, default=1, help="learner-driven rounds per training run")
    ablations.add_argument("--dagger-epochs", type=positive_int, default=1, help="fine-tuning epochs per round")
    ablations.add_argument("--dagger-lr", type=positive_float, default=5e-4, help="fine-tuning peak learning rate")
    ablations.add_argument("--no-expert", dest="expert", action="store_false",
                           help="do not evaluate the expert on the suite (default: it is, for reference)")
    ablations.add_argument("--workers", type=positive_int, default=2, help="collect and evaluation processes")
    ablations.add_argument("--threads", type=int, default=None, help="torch threads (default: all cores)")
    add_recipe_options(ablations, with_model=False)


def _ablations(args: argparse.Namespace) -> None:
    from metdrive_sumo.ablations.runner import run_ablations

    seeds = {variant: args.seeds or DEFAULT_SEEDS[variant] for variant in dict.fromkeys(args.variants)}
    plan = AblationPlan(out=args.out, scenario=args.scenario, seeds=seeds, collect_nets=tuple(args.nets),
                        collect_routes=args.routes,
                        route_length_m=args.route_length, traffic=args.traffic, collect_seed=args.collect_seed,
                        dagger_rounds=args.dagger_rounds, dagger_epochs=args.dagger_epochs, dagger_lr=args.dagger_lr,
                        recipe=train_recipe(args), expert=args.expert)
    run_ablations(plan, workers=args.workers, threads=args.threads, console=make_console(),
                  command="metdrive-sumo " + " ".join(sys.argv[1:]))  # it prints where the tables are
