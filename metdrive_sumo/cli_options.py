"""The building blocks of `metdrive-sumo`'s parsers: the parser and help format, and the option groups
several subcommands share (who drives, random route sets, the training recipe).

Importing this module loads no torch (the training recipe's defaults come with the model, so they are
read when a parser with recipe options is built): a job process spawned by the `metdrive-sumo` script
imports the script's modules again, and the expert's job processes must not pay for torch."""

from __future__ import annotations

import argparse
import dataclasses
import math
from pathlib import Path
from typing import TYPE_CHECKING, Callable, NoReturn

from metdrive_sumo.agents.registry import AGENTS, BACKENDS, DEFAULT_AGENT, AgentSpec
from metdrive_sumo.errors import UserError
from metdrive_sumo.world.route import ROUTE_LENGTH_FACTOR, TARGET_RULES
from metdrive_sumo.world.traffic import DENSITIES

if TYPE_CHECKING:
    from metdrive_sumo.training.recipe import TrainRecipe


class UsageError(UserError):
    """A bad command line."""


class CliParser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        raise UsageError(f"{self.prog}: {message}")


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Every option's help ends with its default, unless the help already states it; flags read on/off."""

    def _get_help_string(self, action: argparse.Action) -> str:
        help_text = action.help or ""
        if "default" in help_text or action.default in (None, "", [], argparse.SUPPRESS):
            return help_text
        if isinstance(action.default, bool):
            return f"{help_text} (default: {'on' if action.default else 'off'})"
        return super()._get_help_string(action)


def non_negative_float(text: str) -> float:
    value = float(text)
    if not value >= 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {text}")
    return value


def positive_float(text: str) -> float:
    value = float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"must be positive, got {text}")
    return value


def positive_int(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {text}")
    return value


def port_number(text: str) -> int:
    value = int(text)
    if not 0 <= value <= 65535:
        raise argparse.ArgumentTypeError(f"must be a port from 0 to 65535, got {text}")
    return value


def add_agent_options(parser: argparse.ArgumentParser) -> None:
    """Who drives (`run`, `eval` and the bench tools): the options an AgentSpec is made of."""
    parser.add_argument("--agent", default=DEFAULT_AGENT, choices=AGENTS,
                        help="who drives (default: METDrive with the shipped checkpoint)")
    parser.add_argument("--checkpoint", type=Path, help="weights of a learned agent (default: the shipped one)")
    parser.add_argument("--ensemble", nargs="+", type=Path, default=[], metavar="PT",
                        help="a learned agent averages its waypoints and head outputs with these checkpoints' "
                             "(trained on the same inputs; default: none)")
    parser.add_argument("--no-safety", dest="safety", action="store_false",
                        help="a learned agent ignores what its auxiliary heads predict (default: it brakes for them)")
    parser.add_argument("--aim-index", type=float, default=AgentSpec.aim_index, metavar="I",
                        help="the waypoint index a learned agent's steering aims at (default 0.5: TransFuser's "
                             "(wp0 + wp1) / 2; 1.0: wp1)")
    parser.add_argument("--lidar-brake", action=argparse.BooleanOptionalAction, default=AgentSpec.lidar_brake,
                        help="a learned agent brakes for LiDAR returns at road-user height along its own waypoints "
                             "(default: on; it raised the shipped agent's held-out DS from 75.6 to 81.6)")
    add_backend_option(parser)
    add_start_speed_option(parser)
    add_light_threshold_options(parser)


def add_backend_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--backend", default=AgentSpec.backend, choices=BACKENDS,
                        help="what runs a learned agent's network: torch (default, the reference) or onnxruntime "
                             "(about 2.5x faster forward, outputs within 1e-5 of torch's; the 'fast' extra; exported "
                             "once per checkpoint into the user's cache, or $METDRIVE_SUMO_CACHE)")


def add_start_speed_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--start-speed", dest="start_speed_mps", type=non_negative_float,
                        default=AgentSpec.start_speed_mps, metavar="MPS",
                        help="a learned agent, once stopped, stays braked until its desired speed reaches this "
                             "(default 0: TransFuser's rules; 1 ran fewer red lights in the light study but "
                             "halted at green while yielding)")


def probability(text: str) -> float:
    value = float(text)
    if not 0 < value < 1:
        raise argparse.ArgumentTypeError(f"must be between 0 and 1, got {text}")
    return value


def probability_or_zero(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if value == 0:
        return 0.0
    if not 0 < value < 1:
        raise argparse.ArgumentTypeError(f"must be 0 or between 0 and 1, got {text}")
    return value


def add_light_threshold_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--light-threshold", type=probability, default=AgentSpec.light_threshold, metavar="P",
                        help="a learned agent with a light head stops while the head's probability of a light to "
                             f"stop for is above P (default {AgentSpec.light_threshold:g})")
    parser.add_argument("--clear-light-threshold", type=probability_or_zero,
                        default=AgentSpec.clear_light_threshold, metavar="P",
                        help="a learned agent with a light head, standing, starts off after 2 s instead of 55 s "
                             "while the head's probability is below P and nothing is within 10 m in its corridor "
                             f"(default {AgentSpec.clear_light_threshold:g}: never; 0.3 ended every staged stall "
                             "at green of a fine-tuned head, results/traffic-lights)")


def agent_spec(args: argparse.Namespace) -> AgentSpec:
    return AgentSpec(args.agent, args.checkpoint, args.safety, args.aim_index, args.lidar_brake, tuple(args.ensemble),
                     args.backend, args.start_speed_mps, args.light_threshold, args.clear_light_threshold)


def add_traffic_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--route-length", type=positive_float, default=1000.0, metavar="M",
                        help="length of each random route in metres: a route is L to "
                             f"{ROUTE_LENGTH_FACTOR:g} L long and drives no edge twice; on a net without one, "
                             "the error names the lengths its routes have")
    parser.add_argument("--traffic", choices=DENSITIES, default="dense",
                        help="vehicles and pedestrians per lane-km of the town (world.traffic)")


def add_route_set_options(parser: argparse.ArgumentParser, routes_help: str, routes: int = 10) -> None:
    """Seeded random routes on some nets, run in parallel worker processes (`eval`, `collect`, `pipeline`)."""
    parser.add_argument("--routes", type=int, default=routes, help=routes_help)
    add_traffic_options(parser)
    parser.add_argument("--seed", type=int, default=0, help="route i of a net uses seed S+i")
    parser.add_argument("--workers", type=positive_int, default=2, help="parallel simulation processes")


def add_recipe_options(parser: argparse.ArgumentParser, with_model: bool = True) -> None:
    """The options of training.recipe.TrainRecipe (`train`, `pipeline`), each defaulting to its field;
    without `--model` where the command chooses the variants itself (`ablations`)."""
    from metdrive_sumo.data.features import HISTORY_CONTROLS
    from metdrive_sumo.model.config import VARIANTS
    from metdrive_sumo.model.presets import PRESETS
    from metdrive_sumo.training.recipe import TrainRecipe

    group = parser.add_argument_group("training recipe (defaults: the shipped chain's, training.recipe.TrainRecipe)")

    def option(flag: str, field: str, help_text: str, **kwargs: object) -> None:
        group.add_argument(flag, dest=field, default=getattr(TrainRecipe, field), help=help_text, **kwargs)

    option("--preset", "preset", "model size (model.presets); the episodes' sensor rig must fit it", choices=PRESETS)
    if with_model:
        option("--model", "variant", "METDrive, a baseline or an ablation", choices=VARIANTS)
    option("--epochs", "epochs", "passes over the training samples", type=int)
    option("--batch-size", "batch_size", "samples per optimizer step", type=int)
    option("--lr", "lr", "peak learning rate (AdamW; linear warm-up, then cosine)", type=positive_float)
    option("--val-fraction", "val_fraction", "share of the episodes held out for validation", type=float)
    option("--eventful-weight", "eventful_weight", "draw samples that slow down, start off or turn with weight 1 + W "
           "(0: a plain shuffle)", type=float, metavar="W")
    option("--occupancy-weight", "occupancy_weight", "train an auxiliary BEV occupancy head on the LiDAR branch with "
           "this loss weight (TransFuser's auxiliary task; 0: no head)", type=float, metavar="W")
    option("--light-weight", "light_weight", "train an auxiliary head telling a light to stop for ahead, with this "
           "loss weight (0: no head)", type=float, metavar="W")
    option("--light-green-weight", "light_green_weight", "weigh the light head's loss W times on frames standing at "
           "a green light's stop line (rare in the data: against reading a standstill as red)", type=float,
           metavar="W")
    option("--light-head-only", "light_head_only", "with --init: fine-tune the light head alone, every other "
           "weight frozen, on every frame including perturbed ones (a light label is the frame's own)",
           action="store_true")
    option("--path-points", "path_points", "train a path head predicting N points 1 m apart along the way ahead, and "
           "steer along them (TransFuser++'s path checkpoints; 0: no head, steer by the waypoints)", type=int,
           metavar="N")
    option("--history-dropout", "history_dropout", "zero the history's steer and throttle in this share of the "
           "training samples (against copying past controls)", type=float, metavar="P")
    option("--viewpoint-shift", "viewpoint_shift", "re-view this share of the training samples from a pose beside "
           "the recorded one, with labels that steer back (against drifting off the lane)", type=float, metavar="P")
    option("--viewpoint-lateral-m", "viewpoint_lateral_m", "the shifted poses lie up to this far left or right",
           type=float, metavar="M")
    option("--viewpoint-yaw-deg", "viewpoint_yaw_deg", "and are turned by up to this much", type=float, metavar="DEG")
    option("--steer-gain", "steer_gain", "TransFuser's controller multiplies its steer by G, in training's history "
           "and in the closed loop (2 gives the wheel angles of CARLA's 70° car its gains were tuned on, but drove "
           "far worse: results/lite-checkpoints)", type=positive_float, metavar="G")
    option("--history-controls", "history_controls", "the history's steer/throttle: TransFuser's controller on the "
           "recorded path, as in the closed loop, or the recorded ones", choices=HISTORY_CONTROLS)
    option("--target-rule", "target_rule", "where the target points lie: at each junction's entry and exit, each "
           "handed on 7.5 m (junctions: 4 m) before it is reached, or, as the first rule did, past a turn's junction "
           "from 20 m before it (the agent then does the same)", choices=TARGET_RULES)


def train_recipe(args: argparse.Namespace) -> TrainRecipe:
    """The recipe a `train` or `pipeline` command line asks for (its recipe options and --seed)."""
    from metdrive_sumo.training.recipe import TrainRecipe

    return TrainRecipe(**{field.name: getattr(args, field.name) for field in dataclasses.fields(TrainRecipe)
                          if hasattr(args, field.name)})


def add_command(commands: argparse._SubParsersAction, name: str, help_text: str,
             handler: Callable[[argparse.Namespace], None]) -> argparse.ArgumentParser:
    parser = commands.add_parser(name, help=help_text, description=help_text, formatter_class=HelpFormatter)
    parser.set_defaults(handler=handler)
    return parser
