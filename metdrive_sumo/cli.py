"""`metdrive-sumo`: the command line. Bad input ends with one error line and exit code 2."""

from __future__ import annotations

import argparse
import sys
from contextlib import nullcontext
from pathlib import Path
from typing import TYPE_CHECKING, NoReturn, Sequence

from rich.console import Console
from rich.table import Table

from metdrive_sumo.agents.registry import AGENTS, DEFAULT_AGENT, AgentSpec
from metdrive_sumo.data.features import HISTORY_CONTROLS
from metdrive_sumo.model.config import VARIANTS
from metdrive_sumo.model.presets import PRESETS
from metdrive_sumo.evaluation.scoring import RouteRecord
from metdrive_sumo.evaluation.suite import net_label
from metdrive_sumo.sensors.rig import SENSOR_PRESETS
from metdrive_sumo.world.route import TARGET_RULES
from metdrive_sumo.world.traffic import DENSITIES

if TYPE_CHECKING:
    from metdrive_sumo.data.recorder import Recorder

console = Console(soft_wrap=True)
DAGGER_SEED_STRIDE = 1000  # pipeline DAgger round r collects its routes from seed + r * this


class UsageError(ValueError):
    """A bad command line."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        raise UsageError(f"{self.prog}: {message}")


def _positive_float(text: str) -> float:
    value = float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"must be positive, got {text}")
    return value


def add_agent_options(parser: argparse.ArgumentParser) -> None:
    """Who drives (`run`, `eval` and the bench tools): the options an AgentSpec is made of."""
    parser.add_argument("--agent", default=DEFAULT_AGENT, choices=AGENTS,
                        help="who drives (default: METDrive with the shipped checkpoint)")
    parser.add_argument("--checkpoint", type=Path, help="weights of a learned agent (default: the shipped one)")
    parser.add_argument("--ensemble", nargs="+", type=Path, default=[], metavar="PT",
                        help="a learned agent averages its waypoints and head outputs with these checkpoints' "
                             "(trained on the same inputs)")
    parser.add_argument("--no-safety", dest="safety", action="store_false",
                        help="a learned agent ignores what its auxiliary heads predict (no safety brake)")
    parser.add_argument("--aim-index", type=float, default=AgentSpec.aim_index, metavar="I",
                        help="the waypoint index a learned agent's steering aims at (default 0.5: TransFuser's "
                             "(wp0 + wp1) / 2; 1.0: wp1)")
    parser.add_argument("--lidar-brake", action=argparse.BooleanOptionalAction, default=AgentSpec.lidar_brake,
                        help="a learned agent brakes for LiDAR returns at road-user height along its own waypoints "
                             "(default: on; it raised the shipped agent's held-out DS from 75.6 to 81.6)")


def agent_spec(args: argparse.Namespace) -> AgentSpec:
    return AgentSpec(args.agent, args.checkpoint, args.safety, args.aim_index, args.lidar_brake, tuple(args.ensemble))


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="metdrive-sumo", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    run = commands.add_parser("run", help="drive one route and score it as the CARLA leaderboard")
    run.add_argument("--net", required=True, help="town name (see `nets list`) or a .net.xml / .xodr path")
    add_agent_options(run)
    run.add_argument("--seed", type=int, default=0)
    run.add_argument("--route-length", type=_positive_float, default=1000.0, metavar="M",
                     help="length of the random route in metres")
    run.add_argument("--edges", nargs="+", metavar="EDGE", help="drive through these edges instead")
    run.add_argument("--traffic", choices=DENSITIES, default="dense")
    run.add_argument("--out", type=Path, default=None, help="results folder (default runs/<net>-seed<S>)")
    run.add_argument("--quiet", action="store_true", help="no progress bar")
    run.add_argument("--record", type=Path, metavar="PATH.mcap", help="record the episode to this MCAP file")
    run.add_argument("--video", type=Path, metavar="OUT.mp4", help="render camera, BEV and map of the episode")
    run.add_argument("--preset", choices=SENSOR_PRESETS, default="lite", help="sensor rig of --record / --video")

    evaluate = commands.add_parser("eval", help="many seeded random routes per net, in parallel workers")
    evaluate.add_argument("--nets", nargs="+", metavar="NET", help="random routes on these nets")
    evaluate.add_argument("--scenario", type=Path, help="a route suite in TOML (scenarios/)")
    add_agent_options(evaluate)
    evaluate.add_argument("--routes", type=int, default=10, help="routes per net")
    evaluate.add_argument("--route-length", type=_positive_float, default=1000.0, metavar="M")
    evaluate.add_argument("--traffic", choices=DENSITIES, default="dense")
    evaluate.add_argument("--seed", type=int, default=0, help="route i of a net uses seed S+i")
    evaluate.add_argument("--workers", type=int, default=2)
    evaluate.add_argument("--out", type=Path, default=Path("runs/eval"))

    collect = commands.add_parser("collect", help="record expert episodes over many routes: the training dataset")
    collect.add_argument("--nets", nargs="+", metavar="NET", required=True, help="random routes on these nets")
    collect.add_argument("--routes", type=int, default=10, help="routes per net")
    collect.add_argument("--route-length", type=_positive_float, default=1000.0, metavar="M")
    collect.add_argument("--traffic", choices=DENSITIES, default="dense")
    collect.add_argument("--seed", type=int, default=0, help="route i of a net uses seed S+i")
    collect.add_argument("--workers", type=int, default=2)
    collect.add_argument("--out", type=Path, required=True, help="folder of the recorded episodes")
    collect.add_argument("--preset", choices=SENSOR_PRESETS, default="lite", help="sensor rig")
    collect.add_argument("--perturb", action="store_true",
                         help="inject seeded steering bursts (DART-style recovery data; bursts are flagged)")
    collect.add_argument("--learner", type=Path, metavar="PT",
                         help="DAgger: this checkpoint drives stretches and the expert takes over; "
                              "the expert's recoveries are the labels")

    train = commands.add_parser("train", help="train METDrive (or a baseline/ablation) on recorded episodes")
    train.add_argument("--data", type=Path, required=True, help="folder of episodes from `collect`")
    train.add_argument("--out", type=Path, required=True, help="checkpoints, CSV log and loss curve")
    train.add_argument("--preset", choices=PRESETS, default="lite")
    train.add_argument("--model", default="metdrive", choices=VARIANTS, help="METDrive, baseline or ablation")
    train.add_argument("--epochs", type=int, default=4)
    train.add_argument("--batch-size", type=int, default=32)
    train.add_argument("--lr", type=_positive_float, default=1e-3)
    train.add_argument("--val-fraction", type=float, default=0.1, help="share of the episodes held out")
    train.add_argument("--seed", type=int, default=0)
    train.add_argument("--threads", type=int, default=None, help="torch threads (default: all cores)")
    train.add_argument("--resume", action="store_true", help="continue from OUT/last.pt")
    train.add_argument("--init", type=Path, metavar="PT", help="start from these weights (fine-tune) instead of fresh")
    train.add_argument("--eventful-weight", type=float, default=0.0, metavar="W",
                       help="draw samples that slow down, start off or turn with weight 1 + W (default 0: shuffle)")
    train.add_argument("--occupancy-weight", type=float, default=0.0, metavar="W",
                       help="train an auxiliary BEV occupancy head on the LiDAR branch with this loss weight "
                            "(TransFuser's auxiliary task; default 0: no head)")
    train.add_argument("--light-weight", type=float, default=0.0, metavar="W",
                       help="train an auxiliary head telling a light to stop for ahead, with this loss weight "
                            "(default 0: no head)")
    train.add_argument("--path-points", type=int, default=0, metavar="N",
                       help="train a path head predicting N points 1 m apart along the way ahead, and steer along "
                            "them (TransFuser++'s path checkpoints; default 0: no head, steer by the waypoints)")
    train.add_argument("--history-dropout", type=float, default=0.0, metavar="P",
                       help="zero the history's steer and throttle in this share of the training samples "
                            "(against copying past controls; default 0)")
    train.add_argument("--viewpoint-shift", type=float, default=0.0, metavar="P",
                       help="re-view this share of the training samples from a pose beside the recorded one, with "
                            "labels that steer back (against drifting off the lane; default 0)")
    train.add_argument("--viewpoint-lateral-m", type=float, metavar="M",
                       help="the shifted poses lie up to this far left or right (default 1)")
    train.add_argument("--viewpoint-yaw-deg", type=float, metavar="DEG",
                       help="and are turned by up to this much (default 5)")
    train.add_argument("--steer-gain", type=_positive_float, default=1.0, metavar="G",
                       help="TransFuser's controller multiplies its steer by G, in training's history and in the "
                            "closed loop (default 1; 2 gives the wheel angles of CARLA's 70° car its gains were tuned on, but "
                            "drove far worse: results/lite-checkpoints)")
    train.add_argument("--history-controls", choices=HISTORY_CONTROLS, default="controller",
                       help="the history's steer/throttle: TransFuser's controller on the recorded path, as in the "
                            "closed loop (default), or the recorded ones")
    train.add_argument("--target-rule", choices=TARGET_RULES, default="junctions-7.5m",
                       help="where the target points lie: at each junction's entry and exit, each handed on 7.5 m "
                            "before it is reached (default; junctions: 4 m), or, as the first rule did, past a turn's "
                            "junction from 20 m before it (the agent then does the same)")

    pipeline = commands.add_parser("pipeline", help="collect + train + install: an empty folder to a checkpoint")
    pipeline.add_argument("--out", type=Path, required=True, help="episodes in OUT/episodes, training in OUT/MODEL")
    pipeline.add_argument("--model", default="metdrive", choices=VARIANTS)
    pipeline.add_argument("--nets", nargs="+", metavar="NET", help="collect on these nets (default: the training towns)")
    pipeline.add_argument("--routes", type=int, default=4, help="perturbed expert routes per net")
    pipeline.add_argument("--route-length", type=_positive_float, default=1000.0, metavar="M")
    pipeline.add_argument("--epochs", type=int, default=4)
    pipeline.add_argument("--seed", type=int, default=0)
    pipeline.add_argument("--workers", type=int, default=2, help="collect processes")
    pipeline.add_argument("--threads", type=int, default=None, help="torch threads (default: all cores)")
    pipeline.add_argument("--eventful-weight", type=float, default=0.0, metavar="W", help="as `train --eventful-weight`")
    pipeline.add_argument("--occupancy-weight", type=float, default=0.0, metavar="W", help="as `train --occupancy-weight`")
    pipeline.add_argument("--light-weight", type=float, default=0.0, metavar="W", help="as `train --light-weight`")
    pipeline.add_argument("--path-points", type=int, default=10, metavar="N",
                          help="as `train --path-points` (default 10, the shipped recipe; 0: steer by the waypoints)")
    pipeline.add_argument("--history-dropout", type=float, default=0.0, metavar="P", help="as `train --history-dropout`")
    pipeline.add_argument("--viewpoint-shift", type=float, default=0.5, metavar="P",
                          help="as `train --viewpoint-shift` (default 0.5: the shipped recipe)")
    pipeline.add_argument("--steer-gain", type=_positive_float, default=1.0, metavar="G", help="as `train --steer-gain`")
    pipeline.add_argument("--history-controls", choices=HISTORY_CONTROLS, default="controller",
                          help="as `train --history-controls`")
    pipeline.add_argument("--target-rule", choices=TARGET_RULES, default="junctions-7.5m", help="as `train --target-rule`")
    pipeline.add_argument("--dagger-rounds", type=int, default=1,
                          help="rounds of learner-driven collection and fine-tuning after the first training "
                               "(default 1: the shipped recipe)")
    pipeline.add_argument("--dagger-epochs", type=int, default=1, help="fine-tuning epochs per DAgger round")
    pipeline.add_argument("--install", type=Path, metavar="PT", help="copy the best checkpoint here")

    render = commands.add_parser("render", help="render a recorded episode to an mp4 video")
    render.add_argument("recording", type=Path, metavar="REC.mcap")
    render.add_argument("--out", type=Path, required=True, metavar="OUT.mp4")

    nets = commands.add_parser("nets", help="the SUMO towns")
    nets_commands = nets.add_subparsers(dest="nets_command", required=True, parser_class=_Parser)
    nets_commands.add_parser("list", help="name, size, junctions, lights, lane-km of every town")
    build = nets_commands.add_parser("build", help="build (or reuse the cached) town nets")
    build.add_argument("names", nargs="*", help="towns to build (default: all)")
    return parser


def _run(args: argparse.Namespace) -> None:
    from metdrive_sumo.agents.registry import make_agent
    from metdrive_sumo.evaluation.progress import ProgressBar
    from metdrive_sumo.evaluation.results import append_record
    from metdrive_sumo.evaluation.runner import RouteJob, prepare, run_route

    job = RouteJob(net=args.net, seed=args.seed, edges=tuple(args.edges or ()), route_length_m=args.route_length,
                   traffic=args.traffic)
    agent = make_agent(agent_spec(args))
    recorder = _recorder(args, agent)  # bad paths fail before the net loads
    context = prepare(job)
    out_path = (args.out or Path("runs") / f"{net_label(args.net)}-seed{args.seed}") / "simulation_results.json"
    console.print(f"{args.net}: route of {context.route.length_m:.0f} m, {args.traffic} traffic, seed {args.seed}, "
                  f"agent {args.agent}")
    callbacks = [] if args.quiet else [ProgressBar()]
    try:
        with recorder or nullcontext():
            record = run_route(job, agent, callbacks + ([recorder] if recorder else []), context)
        out_path.unlink(missing_ok=True)
        append_record(out_path, record, total_routes=1)
        _print_record(record)
        console.print(f"results: {out_path}")
        if args.record:
            console.print(f"recording: {args.record}")
        if args.video:
            from metdrive_sumo.data.video import render

            console.print(f"video: {args.video} ({render(recorder.path, args.video)} frames)")
    finally:
        if recorder and not args.record:
            recorder.path.unlink(missing_ok=True)  # the temporary recording behind --video


def _recorder(args: argparse.Namespace, agent: object) -> Recorder | None:
    """A recorder for --record, or for --video alone one writing a temporary file next to the video."""
    if not (args.record or args.video):
        return None
    from metdrive_sumo.data.recorder import Recorder
    from metdrive_sumo.data.video import check_video_path
    from metdrive_sumo.sensors import RigConfig

    if args.video:
        check_video_path(args.video)
    path = args.record or args.video.with_name(f".{args.video.name}.mcap")
    return Recorder(path, agent, RigConfig.preset(args.preset))


def _print_record(record: RouteRecord) -> None:
    s = record.scores
    infractions = ", ".join(f"{key} {len(texts)}" for key, texts in record.infractions.items() if texts) or "none"
    console.print(f"[bold]{record.route_id}: {record.status}[/]  DS {s.score_composed:.2f}  RC {s.score_route:.2f}  "
                  f"IS {s.score_penalty:.3f}  infractions: {infractions}  "
                  f"({record.duration_game_s:.0f} s simulated in {record.duration_system_s:.1f} s)")


def _eval(args: argparse.Namespace) -> None:
    from metdrive_sumo.agents.registry import make_agent
    from metdrive_sumo.evaluation.runner import prepare
    from metdrive_sumo.evaluation.scenario import load_scenario
    from metdrive_sumo.evaluation.suite import SUMMARY_COLUMNS, random_route_jobs, run_jobs, summary_rows, write_summary

    if args.scenario:
        jobs = load_scenario(args.scenario)
        for job in jobs:
            prepare(job)  # every route must plan before any runs
        group = lambda job: args.scenario.stem  # noqa: E731  one leaderboard file for the whole suite
    elif args.nets:
        jobs = random_route_jobs(args.nets, args.routes, args.route_length, args.traffic, args.seed)
        group = lambda job: net_label(job.net)  # noqa: E731
    else:
        raise UsageError("eval needs --nets or --scenario")
    spec = agent_spec(args)
    make_agent(spec)  # a bad agent or checkpoint fails here, before any worker starts
    console.print(f"{len(jobs)} routes, agent {args.agent}, {args.workers} workers")
    paths = run_jobs(jobs, spec, args.out, args.workers, lambda job, record: _print_record(record), group)
    rows = summary_rows(paths)
    table = Table(*SUMMARY_COLUMNS)
    for row in rows:
        table.add_row(*row)
    console.print(table)
    write_summary(args.out / "summary.md", "metdrive-sumo " + " ".join(sys.argv[1:]), rows)
    console.print(f"results: {args.out}")


def _collect(args: argparse.Namespace) -> None:
    import time

    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from metdrive_sumo.data.collect import CollectedEpisode, PerturbationConfig, TakeoverConfig, collect
    from metdrive_sumo.evaluation.runner import RouteJob
    from metdrive_sumo.evaluation.suite import random_route_jobs
    from metdrive_sumo.world.towns import resolve_net

    if args.routes < 1:
        raise UsageError(f"collect needs --routes >= 1, got {args.routes}")
    for net in args.nets:
        resolve_net(net)  # an unknown or broken net fails before any worker starts
    takeover = None
    if args.learner:
        from metdrive_sumo.model.checkpoint import load_checkpoint

        load_checkpoint(args.learner)  # a missing or corrupt checkpoint fails before any worker starts
        takeover = TakeoverConfig(str(args.learner))
    jobs = random_route_jobs(args.nets, args.routes, args.route_length, args.traffic, args.seed)
    driver = f"{'perturbed ' if args.perturb else ''}expert" + (f" taking turns with {args.learner}" if takeover else "")
    console.print(f"{len(jobs)} episodes, {args.preset} sensors, {args.traffic} traffic, "
                  f"{driver}, {args.workers} workers -> {args.out}")
    started_s, totals = time.perf_counter(), {"sim_s": 0.0, "frames": 0, "perturbed": 0}
    progress = Progress(TextColumn("[bold]collect"), BarColumn(), MofNCompleteColumn(),
                        TextColumn("{task.fields[status]}"), TimeElapsedColumn(), console=console)

    def on_episode(job: RouteJob, episode: CollectedEpisode) -> None:
        totals["sim_s"] += episode.sim_s
        totals["frames"] += episode.frames
        totals["perturbed"] += episode.perturbed_frames
        progress.console.print(f"{episode.path.name}: {episode.status}, {episode.frames} frames, "
                               f"{episode.sim_s:.0f} s simulated")
        progress.update(task, advance=1, status=f"{totals['sim_s']:.0f} s simulated")

    with progress:
        task = progress.add_task("collect", total=len(jobs), status="")
        collect(jobs, args.out, args.preset, PerturbationConfig() if args.perturb else None, args.workers, on_episode,
                takeover)
    wall_s = time.perf_counter() - started_s
    console.print(f"{len(jobs)} episodes, {totals['frames']} frames ({totals['perturbed']} perturbed), "
                  f"{totals['sim_s']:.0f} s simulated in {wall_s:.0f} s wall "
                  f"({totals['sim_s'] / wall_s:.1f}x real time)")
    console.print(f"episodes: {args.out}")


def _render(args: argparse.Namespace) -> None:
    from metdrive_sumo.data.video import render

    console.print(f"video: {args.out} ({render(args.recording, args.out)} frames)")


def _nets(args: argparse.Namespace) -> None:
    from metdrive_sumo.world.towns import TOWNS, build_town, town_info

    if args.nets_command == "build":
        for name in args.names or TOWNS:
            console.print(f"{name}: {build_town(name)}")
        return
    table = Table("town", "size (m)", "junctions", "lights", "crossings", "lane-km", "max lanes")
    for name in TOWNS:
        info = town_info(name)
        table.add_row(name, f"{info.size_x_m:.0f} x {info.size_y_m:.0f}", str(info.junctions),
                      str(info.traffic_lights), str(info.crossings), f"{info.lane_km:.1f}",
                      str(info.max_driving_lanes))
    console.print(table)


def _train(args: argparse.Namespace) -> None:
    from metdrive_sumo.training.train import TrainSettings, train_folder

    aux_weights = {"occupancy_weight": args.occupancy_weight, "light_weight": args.light_weight}
    viewpoint_ranges = {"viewpoint_lateral_m": args.viewpoint_lateral_m, "viewpoint_yaw_deg": args.viewpoint_yaw_deg}
    settings = TrainSettings(preset=args.preset, variant=args.model, epochs=args.epochs, batch_size=args.batch_size,
                             lr=args.lr, val_fraction=args.val_fraction, seed=args.seed,
                             init_from=str(args.init) if args.init else "", eventful_weight=args.eventful_weight,
                             history_dropout=args.history_dropout, viewpoint_shift=args.viewpoint_shift,
                             **{key: value for key, value in viewpoint_ranges.items() if value is not None},
                             model_overrides={key: weight for key, weight in aux_weights.items() if weight}
                             | ({"num_path_points": args.path_points} if args.path_points else {}))
    result = train_folder(args.data, args.out, settings, history_controls=args.history_controls,
                          target_rule=args.target_rule, steer_gain=args.steer_gain, resume=args.resume,
                          threads=args.threads)
    last = result.history[-1] if result.history else {}
    console.print(f"best checkpoint: {result.best_path}  (last epoch: "
                  + ", ".join(f"{k} {v:.4g}" for k, v in last.items() if isinstance(v, float)) + ")")


def _pipeline(args: argparse.Namespace) -> None:
    """The lite recipe end to end: `collect` perturbed expert episodes on the training towns, `train`, then
    DAgger rounds (`collect --learner` with the best checkpoint so far, fine-tune on every episode with
    `train --init`), then install the last best checkpoint."""
    import shutil

    from metdrive_sumo.data.collect import TRAINING_TOWNS

    if args.dagger_rounds < 0 or args.dagger_epochs < 1:
        raise UsageError("pipeline needs --dagger-rounds >= 0 and --dagger-epochs >= 1")
    episodes, training = args.out / "episodes", args.out / args.model

    def collect_into_episodes(seed: int, learner: Path | None) -> None:
        _collect(argparse.Namespace(nets=args.nets or list(TRAINING_TOWNS), routes=args.routes,
                                    route_length=args.route_length, traffic="dense", seed=seed, workers=args.workers,
                                    out=episodes, preset="lite", perturb=learner is None, learner=learner))

    def train_on_episodes(out: Path, epochs: int, lr: float, init: Path | None) -> Path:
        _train(argparse.Namespace(data=episodes, out=out, preset="lite", model=args.model, epochs=epochs,
                                  batch_size=32, lr=lr, val_fraction=0.1, seed=args.seed, threads=args.threads,
                                  resume=False, init=init, eventful_weight=args.eventful_weight,
                                  history_dropout=args.history_dropout, history_controls=args.history_controls,
                                  target_rule=args.target_rule, steer_gain=args.steer_gain,
                                  viewpoint_shift=args.viewpoint_shift, viewpoint_lateral_m=None, viewpoint_yaw_deg=None,
                                  occupancy_weight=args.occupancy_weight, light_weight=args.light_weight,
                                  path_points=args.path_points))
        return out / "best.pt"

    collect_into_episodes(args.seed, None)
    best = train_on_episodes(training, args.epochs, 1e-3, None)
    for round_number in range(1, args.dagger_rounds + 1):
        collect_into_episodes(args.seed + DAGGER_SEED_STRIDE * round_number, best)
        best = train_on_episodes(args.out / f"{args.model}-dagger{round_number}", args.dagger_epochs, 5e-4, best)
    if args.install:
        args.install.parent.mkdir(parents=True, exist_ok=True)
        part = args.install.with_name(f".{args.install.name}.part")
        shutil.copyfile(best, part)
        part.replace(args.install)
        console.print(f"installed: {args.install}")


def main(argv: Sequence[str] | None = None) -> int:
    try:
        args = build_parser().parse_args(argv)
        {"run": _run, "eval": _eval, "collect": _collect, "train": _train, "pipeline": _pipeline, "render": _render,
         "nets": _nets}[args.command](args)
    except (ValueError, OSError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
