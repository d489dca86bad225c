"""`metdrive-sumo`: the command line. Bad input ends with one error line and exit code 2.

Each subcommand is one ``_add_<name>_parser`` function (listed in SUBCOMMAND_PARSERS) that declares its
options and names its handler; the option groups several subcommands share live in cli_options."""

from __future__ import annotations

import argparse
import os
import sys
from contextlib import nullcontext
from importlib import import_module
from importlib.metadata import version
from pathlib import Path
from typing import TYPE_CHECKING, Callable, Sequence

from rich.table import Table

from metdrive_sumo.cli_options import (CliParser, HelpFormatter, UsageError, add_agent_options, add_command,
                                       add_route_set_options, add_traffic_options, agent_spec,
                                       port_number, positive_float)
from metdrive_sumo.console import make_console
from metdrive_sumo.errors import UserError
from metdrive_sumo.evaluation.suite import net_label
from metdrive_sumo.sensors.rig import SENSOR_PRESETS

if TYPE_CHECKING:
    from metdrive_sumo.data.live import LiveServer
    from metdrive_sumo.data.recorder import Recorder

console = make_console()


def _add_run_parser(commands: argparse._SubParsersAction) -> None:
    from metdrive_sumo.data.live import DEFAULT_PORT as LIVE_PORT

    run = add_command(commands, "run", "drive one route and score it as the CARLA leaderboard", _run)
    run.add_argument("--net", required=True, help="town name (see `nets list`) or a .net.xml / .xodr path")
    add_agent_options(run)
    run.add_argument("--seed", type=int, default=0, help="seed of the route, the traffic and the agent")
    add_traffic_options(run)
    run.add_argument("--edges", nargs="+", metavar="EDGE",
                     help="drive through these edges instead (default: a random route of --route-length)")
    run.add_argument("--out", type=Path, default=None, help="results folder (default runs/<net>-seed<S>)")
    run.add_argument("--quiet", action="store_true", help="no progress bar")
    run.add_argument("--record", type=Path, metavar="PATH.mcap",
                     help="record the episode to this MCAP file (default: no recording)")
    run.add_argument("--video", type=Path, metavar="OUT.mp4",
                     help="render camera, BEV and map of the episode (default: no video)")
    run.add_argument("--preset", choices=SENSOR_PRESETS, default="lite",
                     help="sensor rig of --record / --video / --live")
    run.add_argument("--live", action="store_true",
                     help="serve the episode to the Foxglove app on a loopback WebSocket server, with the channels "
                          "of --record")
    run.add_argument("--live-port", type=int, default=LIVE_PORT, metavar="PORT",
                     help="port of --live; 0 picks a free one")
    run.add_argument("--realtime", action="store_true",
                     help="with --live, pace the simulation to the wall clock (default: off, as fast as it runs)")


def _add_eval_parser(commands: argparse._SubParsersAction) -> None:
    evaluate = add_command(commands, "eval", "many seeded random routes per net, in parallel workers", _eval)
    evaluate.add_argument("--nets", nargs="+", metavar="NET",
                          help="random routes on these nets (default: none; eval needs --nets or --scenario)")
    evaluate.add_argument("--scenario", type=Path, help="a route suite in TOML (scenarios/; default: none)")
    add_agent_options(evaluate)
    add_route_set_options(evaluate, "routes per net")
    evaluate.add_argument("--repetitions", type=int, default=1, metavar="N",
                          help="run every route N times, the traffic seed varied per repetition (the first "
                               "repetition keeps the route's own seed)")
    evaluate.add_argument("--out", type=Path, default=Path("runs/eval"),
                          help="the run folder: manifest.json, ledger.jsonl, a results file per net or suite, "
                               "summary.md; a folder that holds a run is never overwritten")
    evaluate.add_argument("--resume", action="store_true",
                          help="continue the stopped run in --out (same options); nothing that finished is rerun")


def _add_report_parser(commands: argparse._SubParsersAction) -> None:
    report = add_command(commands, "report", "evaluation folders side by side: markdown and JSON tables, PNG plots",
                         _report)
    report.add_argument("runs", nargs="+", metavar="RUN_DIR",
                        help="evaluation folders; LABEL=DIR names one (folders with one label are checkpoints of "
                             "one variant; default label: the manifest's agent, else the folder name)")
    report.add_argument("--out", type=Path, required=True, help="folder of report.md, report.json and the plots")


def _add_zenoh_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--zenoh-config", type=Path, metavar="FILE",
                        help="a zenoh JSON5 configuration (TLS, access control, a zenohd router) under the "
                             "endpoint options (default: none; multicast scouting stays off)")


def _add_coordinator_parser(commands: argparse._SubParsersAction) -> None:
    coordinator = add_command(commands, "coordinator", "hold a run ledger and hand its jobs to `worker`s over "
                              "zenoh; exits with eval's summary once every job has its record", _coordinator)
    for action in build_parser_for("eval")._actions:
        if action.dest not in ("help", "workers"):
            coordinator._add_action(action)
    coordinator.add_argument("--listen", default="tcp/127.0.0.1:7447", metavar="ENDPOINT",
                             help="zenoh endpoint the workers connect to (loopback by default; "
                                  "tcp/0.0.0.0:7447 for other machines)")
    coordinator.add_argument("--lease-s", type=positive_float, default=30.0,
                             help="a job whose worker renews nothing for this long is handed out again")
    _add_zenoh_options(coordinator)


def _add_worker_parser(commands: argparse._SubParsersAction) -> None:
    worker = add_command(commands, "worker", "pull jobs from a `coordinator` and drive each in its own process",
                         _worker)
    worker.add_argument("--connect", default="tcp/127.0.0.1:7447", metavar="ENDPOINT", help="the coordinator")
    worker.add_argument("--slots", type=int, default=1, help="jobs at a time (one process each)")
    worker.add_argument("--live-hz", type=positive_float, default=2.0, help="live samples per second and job")
    worker.add_argument("--frames-hz", type=positive_float, default=2.0,
                        help="frames per second of a job watched by `watch --foxglove` (none while unwatched)")
    worker.add_argument("--spool", type=Path, default=None,
                        help="results wait here until acknowledged (default ~/.cache/metdrive-sumo/worker-spool)")
    worker.add_argument("--forever", action="store_true", help="after a run is done, wait for the next")
    _add_zenoh_options(worker)


def _add_watch_parser(commands: argparse._SubParsersAction) -> None:
    from metdrive_sumo.data.live import DEFAULT_PORT as LIVE_PORT

    watch = add_command(commands, "watch", "a live table of the runs behind a coordinator, or a running job in "
                        "Foxglove", _watch)
    watch.add_argument("--connect", default="tcp/127.0.0.1:7447", metavar="ENDPOINT", help="the coordinator")
    watch.add_argument("--once", action="store_true", help="print one snapshot and exit")
    watch.add_argument("--foxglove", action="store_true", help="serve a running job's camera, LiDAR and states (the "
                       "channels of --record) on a loopback Foxglove WebSocket server, following its worker's jobs")
    chosen = watch.add_mutually_exclusive_group()
    chosen.add_argument("--job", metavar="JOB_ID", help="this running job, until it ends (default: the first to run)")
    chosen.add_argument("--worker", metavar="WORKER",
                        help="this worker's jobs, one after another (default: the worker of the first job to run)")
    watch.add_argument("--foxglove-port", type=port_number, default=LIVE_PORT, metavar="PORT",
                       help="port of --foxglove; 0 picks a free one")
    _add_zenoh_options(watch)


def _add_render_parser(commands: argparse._SubParsersAction) -> None:
    render = add_command(commands, "render", "render a recorded episode to an mp4 video", _render)
    render.add_argument("recording", type=Path, metavar="REC.mcap", help="the recording")
    render.add_argument("--out", type=Path, required=True, metavar="OUT.mp4", help="the video")


def _add_nets_parser(commands: argparse._SubParsersAction) -> None:
    nets = add_command(commands, "nets", "the SUMO towns", _nets)
    nets_commands = nets.add_subparsers(dest="nets_command", required=True, parser_class=CliParser)
    nets_commands.add_parser("list", help="name, size, junctions, lights, lane-km of every town",
                             formatter_class=HelpFormatter)
    build = nets_commands.add_parser("build", help="build (or reuse the cached) town nets",
                                     formatter_class=HelpFormatter)
    build.add_argument("names", nargs="*", help="towns to build (default: all)")


def _elsewhere(module: str, name: str) -> Callable[[argparse._SubParsersAction], None]:
    """The parser function `name` of `module`, imported when it is called: the training and ablation
    commands' modules load torch, which nothing else should pay for (a job process imports this module)."""
    def add_parser(commands: argparse._SubParsersAction) -> None:
        getattr(import_module(module), name)(commands)
    add_parser.__name__ = name
    return add_parser


SUBCOMMAND_PARSERS = (_add_run_parser, _add_eval_parser, _add_report_parser, _add_coordinator_parser,
                      _add_worker_parser, _add_watch_parser,
                      _elsewhere("metdrive_sumo.training.commands", "add_collect_parser"),
                      _elsewhere("metdrive_sumo.training.commands", "add_train_parser"),
                      _elsewhere("metdrive_sumo.training.commands", "add_pipeline_parser"),
                      _elsewhere("metdrive_sumo.ablations.command", "add_ablations_parser"),
                      _elsewhere("metdrive_sumo.studies.command", "add_study_parser"),
                      _elsewhere("metdrive_sumo.studies.command", "add_mine_parser"),
                      _add_render_parser, _add_nets_parser)  # one function per subcommand, in --help order


def _parser_of(name: str) -> Callable[[argparse._SubParsersAction], None] | None:
    return next((add for add in SUBCOMMAND_PARSERS if add.__name__.lstrip("_") == f"add_{name}_parser"), None)


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The command line's parser; with a known subcommand `command`, only that one's."""
    parser = CliParser(prog="metdrive-sumo", description=__doc__.splitlines()[0], formatter_class=HelpFormatter)
    parser.add_argument("--version", action="version", version=f"%(prog)s {version('metdrive-sumo')}")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=CliParser)
    chosen = _parser_of(command) if command else None
    for add_parser in [chosen] if chosen else SUBCOMMAND_PARSERS:
        add_parser(commands)
    return parser


def _run(args: argparse.Namespace) -> None:
    from metdrive_sumo.agents.registry import make_agent
    from metdrive_sumo.evaluation.progress import ProgressBar
    from metdrive_sumo.evaluation.results import Results, check_writable_dir, write_results
    from metdrive_sumo.evaluation.runner import RouteJob, prepare, run_route
    from metdrive_sumo.evaluation.suite_progress import record_line

    job = RouteJob(net=args.net, seed=args.seed, edges=tuple(args.edges or ()), route_length_m=args.route_length,
                   traffic=args.traffic)
    if args.realtime and not args.live:
        raise UsageError("--realtime paces a --live episode: add --live")
    live = _live_server(args)
    if args.agent != "expert":  # torch only where a learned agent drives
        from metdrive_sumo.model.inference import use_driving_threads

        use_driving_threads()
    agent = make_agent(agent_spec(args))
    recorder = _recorder(args, agent, live)  # bad paths fail before the net loads
    context = prepare(job)
    out_path = (args.out or Path("runs") / f"{net_label(args.net)}-seed{args.seed}") / "simulation_results.json"
    check_writable_dir(out_path.parent)  # before the route is driven, not after
    console.print(f"{args.net}: route of {context.route.length_m:.0f} m, {args.traffic} traffic, seed {args.seed}, "
                  f"agent {args.agent}")
    callbacks = [] if args.quiet else [ProgressBar()]
    if args.realtime:
        from metdrive_sumo.data.live import RealtimePacer

        callbacks.append(RealtimePacer())
    try:
        with recorder or nullcontext(), live or nullcontext():
            record = run_route(job, agent, callbacks + ([recorder] if recorder else []), context)
        write_results(out_path, Results(total_routes=1, records=(record,)))
        console.print(record_line(record.route_id, record))
        console.print(f"results: {out_path}")
        if args.record:
            console.print(f"recording: {args.record}")
        if args.video:
            from metdrive_sumo.data.video import render

            console.print(f"video: {args.video} ({render(recorder.path, args.video)} frames)")
    finally:
        if recorder and recorder.path and not args.record:
            recorder.path.unlink(missing_ok=True)  # the temporary recording behind --video


def _live_server(args: argparse.Namespace) -> LiveServer | None:
    """The server of --live, started before the net loads so that a viewer can connect at once."""
    if not args.live:
        return None
    from metdrive_sumo.data.live import LiveServer

    live = LiveServer(args.live_port)
    console.print(f"live: open {live.app_url} in the Foxglove app, or connect it to {live.url}")
    console.file.flush()
    return live


def _recorder(args: argparse.Namespace, agent: object, live: LiveServer | None) -> Recorder | None:
    """A recorder for --record and/or --live, or for --video alone one writing a temporary file next to the video."""
    if not (args.record or args.video or live):
        return None
    from metdrive_sumo.data.recorder import Recorder
    from metdrive_sumo.data.video import check_video_path
    from metdrive_sumo.sensors import RigConfig

    if args.video:
        check_video_path(args.video)
    path = args.record or (args.video and args.video.with_name(f".{args.video.name}.mcap"))
    return Recorder(path, agent, RigConfig.preset(args.preset), live=live)


def build_parser_for(name: str) -> argparse.ArgumentParser:
    """The parser of one subcommand (to share its options)."""
    commands = CliParser(prog="metdrive-sumo").add_subparsers(parser_class=CliParser)
    _parser_of(name)(commands)
    return commands.choices[name]


def _eval(args: argparse.Namespace, executor: object = None) -> None:
    from metdrive_sumo.evaluation.scenario import load_scenario
    from metdrive_sumo.evaluation.suite import (
        SUMMARY_COLUMNS, crashed_lines, evaluate, random_route_jobs, summary_rows, write_summary,
    )

    if args.scenario:
        routes, name = load_scenario(args.scenario), args.scenario.stem
        group = lambda route: name  # noqa: E731  one leaderboard file for the whole suite
    elif args.nets:
        routes, name = random_route_jobs(args.nets, args.routes, args.route_length, args.traffic, args.seed), "eval"
        group = lambda route: net_label(route.net)  # noqa: E731
    else:
        raise UsageError("eval needs --nets or --scenario")
    command = "metdrive-sumo " + " ".join(sys.argv[1:])
    workers = f"{args.workers} workers" if executor is None else f"workers over zenoh on {args.listen}"
    console.print(f"{len(routes)} routes x {args.repetitions} repetitions, agent {args.agent}, {workers}")
    outcome = evaluate(routes, name, agent_spec(args), args.out, group=group, repetitions=args.repetitions,
                       workers=getattr(args, "workers", 1), resume=args.resume, console=console, command=command,
                       executor=executor)
    rows, crashed = summary_rows(outcome.ledger), crashed_lines(outcome.ledger)
    table = Table(*SUMMARY_COLUMNS)
    for row in rows:
        table.add_row(*row)
    console.print(table)
    for line in crashed:
        console.print(f"[red]simulation crashed: {line}")
    write_summary(args.out / "summary.md", command, rows, crashed)
    console.print(f"results: {args.out}")


def _report(args: argparse.Namespace) -> None:
    from metdrive_sumo.evaluation.report import write_report

    report = write_report(args.runs, args.out, "metdrive-sumo " + " ".join(sys.argv[1:]))
    table = Table("agent", "seeds", "routes", "DS", "RC", "IS")
    for agent in report["agents"]:
        table.add_row(agent["label"], str(agent["seeds"]), str(agent["routes"]), f"{agent['DS']['mean']:.1f}",
                      f"{agent['RC']['mean']:.1f}", f"{agent['IS']['mean']:.3f}")
    console.print(table)
    console.print(f"report: {args.out / 'report.md'}")


def _coordinator(args: argparse.Namespace) -> None:
    from metdrive_sumo.distributed.coordinator import ZenohExecutor

    ready = lambda run: console.print(f"run {run}: serving jobs on {args.listen}")  # noqa: E731
    _eval(args, ZenohExecutor(args.listen, args.lease_s, args.zenoh_config, ready))


def _worker(args: argparse.Namespace) -> None:
    import zenoh

    from metdrive_sumo.distributed import keys
    from metdrive_sumo.distributed.worker import DEFAULT_SPOOL, Worker, work_for_runs

    config = keys.zenoh_config(connect=args.connect, config_file=args.zenoh_config)
    job_config = str(config)  # the job processes' own sessions, sending frames to watchers
    with zenoh.open(config) as session:
        worker = Worker(session, args.slots, args.live_hz, args.spool or DEFAULT_SPOOL,
                        log=lambda line: console.print(line, highlight=False), frames=(job_config, args.frames_hz))
        work_for_runs(session, worker, args.forever)


def _watch(args: argparse.Namespace) -> None:
    from metdrive_sumo.distributed.bridge import watch

    watch(args, console)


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


def _names_a_user_path(error: OSError, args: argparse.Namespace | None) -> bool:
    """The OS error concerns a path of the command line, or a file inside a folder it names."""
    named = [Path(value).absolute() for value in _path_arguments(args)]
    for filename in (error.filename, error.filename2):
        if isinstance(filename, (str, bytes, Path)):
            path = Path(os.fsdecode(filename)).absolute()
            if any(path == folder or folder in path.parents for folder in named):
                return True
    return False


def _path_arguments(args: argparse.Namespace | None) -> list[Path]:
    values = list(vars(args).values()) if args is not None else []
    return [item for value in values for item in (value if isinstance(value, list) else [value])
            if isinstance(item, Path)]


def main(argv: Sequence[str] | None = None) -> int:
    """Run one command line; a UserError, or an OS error on a path it names, is one `error:` line and exit 2.
    Anything else is a bug and shows its traceback."""
    args = None
    try:
        argv = sys.argv[1:] if argv is None else list(argv)
        args = build_parser(argv[0] if argv else None).parse_args(argv)
        args.handler(args)
    except UserError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    except OSError as error:
        if not _names_a_user_path(error, args):
            raise
        print(f"error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
