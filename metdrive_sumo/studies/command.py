"""`metdrive-sumo study traffic-lights` and `metdrive-sumo mine`: their parsers and handlers.

A study runs each agent's staged episodes as one evaluation on the run ledger (`evaluation.suite.
evaluate`, the jobs carrying their stage: `ledger.Job.stage`), in ``OUT/AGENT/`` (manifest, ledger,
one results file and encounters folder per family), so it resumes and survives dead workers as
`eval` does. From those folders it writes ``OUT/tables.md|json``, ``OUT/plots/FAMILY.png`` and, for
every failure, ``OUT/AGENT/clips/FAMILY/ROUTE_ID.mcap`` listed in ``OUT/clips.md|json``.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from metdrive_sumo.agents.registry import AGENTS, DEFAULT_CHECKPOINTS
from metdrive_sumo.cli_options import (UsageError, add_backend_option, add_command, add_light_threshold_options,
                                       add_start_speed_option, positive_int)

STUDY_FILES = {"traffic-lights": Path(__file__).resolve().parents[2] / "scenarios" / "traffic_lights.toml"}


def add_study_parser(commands: argparse._SubParsersAction) -> None:
    study = add_command(commands, "study", "a traffic-light failure-case study: staged light encounters and signal "
                        "faults, per family and agent", study_command)
    study.add_argument("name", choices=sorted(STUDY_FILES), help="the study (scenarios/traffic_lights.toml)")
    study.add_argument("--agents", nargs="+", choices=AGENTS, default=["expert"], help="who drives, each in turn")
    study.add_argument("--checkpoint", nargs="+", default=[], metavar="AGENT=PT",
                       help="a learned agent's weights (default: the shipped ones)")
    add_backend_option(study)
    add_start_speed_option(study)
    add_light_threshold_options(study)
    study.add_argument("--families", nargs="+", metavar="NAME", help="only these families (default: all)")
    study.add_argument("--episodes", type=positive_int, metavar="N",
                       help="episodes per family, rotating over its towns and seeds (default: towns x seeds)")
    study.add_argument("--seed", type=int, default=0, help="added to every family's seeds")
    study.add_argument("--workers", type=positive_int, default=2, help="parallel simulation processes")
    study.add_argument("--out", type=Path, required=True, help="the study folder")
    study.add_argument("--resume", action="store_true", help="continue a stopped study in --out; nothing finished "
                       "is driven again")
    study.add_argument("--clips", action=argparse.BooleanOptionalAction, default=True,
                       help="record an MCAP clip of every failure (its episode driven again with the recorder on)")


def add_mine_parser(commands: argparse._SubParsersAction) -> None:
    mine = add_command(commands, "mine", "list the light encounters (failures by default) in recordings and "
                       "evaluation or study folders, with time stamps and clip commands", mine_command)
    mine.add_argument("sources", nargs="+", type=Path, metavar="RECORDING_OR_RUN_DIR",
                      help=".mcap recordings, run folders (with manifest.json), or folders holding either")
    mine.add_argument("--all", action="store_true", help="list correct encounters too")
    mine.add_argument("--out", type=Path, help="also write the events as JSON lines here (default: none)")
    mine.add_argument("--clips", type=Path, metavar="DIR",
                      help="cut each listed event of a recording into DIR/NAME-tTIME.mcap (default: none)")


def parse_checkpoints(items: list[str], agents: list[str]) -> dict[str, Path]:
    checkpoints = {}
    for item in items:
        name, sep, path = item.partition("=")
        if not sep or not path:
            raise UsageError(f"--checkpoint takes AGENT=PT, got {item!r}")
        if name not in DEFAULT_CHECKPOINTS:
            raise UsageError(f"--checkpoint {item}: {name!r} is not a learned agent ({', '.join(DEFAULT_CHECKPOINTS)})")
        if name not in agents:
            raise UsageError(f"--checkpoint {item}: {name} is not among --agents")
        checkpoints[name] = Path(path)
    return checkpoints


def study_command(args: argparse.Namespace) -> None:
    from metdrive_sumo.agents.registry import AgentSpec, make_agent
    from metdrive_sumo.console import make_console
    from metdrive_sumo.evaluation.suite import evaluate
    from metdrive_sumo.studies.traffic_lights import stage_payload, study_jobs

    console = make_console()
    agents = list(dict.fromkeys(args.agents))
    checkpoints = parse_checkpoints(args.checkpoint, agents)
    specs = [AgentSpec(name, checkpoints.get(name)) if name == "expert" else
             AgentSpec(name, checkpoints.get(name), backend=args.backend, start_speed_mps=args.start_speed_mps,
                       light_threshold=args.light_threshold, clear_light_threshold=args.clear_light_threshold)
             for name in agents]
    for spec in specs:
        make_agent(spec)  # a bad agent or checkpoint fails here, before any episode
        manifest = args.out / spec.name / "manifest.json"
        if manifest.exists() and not args.resume:
            raise UsageError(f"{args.out / spec.name} already holds a study run: continue it with --resume, or "
                             f"choose another --out (nothing is deleted)")
    jobs = study_jobs(STUDY_FILES[args.name], args.episodes, args.seed, args.families)
    payloads = {job.route.route_id: stage_payload(job) for job in jobs}
    family_of = {job.route.route_id: job.family for job in jobs}
    command = "metdrive-sumo " + " ".join(sys.argv[1:])
    families = len(set(family_of.values()))
    try:
        for spec in specs:
            console.print(f"study {args.name}: {len(jobs)} episodes ({families} families), agent {spec.name}, "
                          f"{args.workers} workers")
            evaluate([job.route for job in jobs], args.name, spec, args.out / spec.name,
                     group=lambda route: family_of[route.route_id], workers=args.workers,
                     resume=args.resume and (args.out / spec.name / "manifest.json").exists(), console=console,
                     command=command, stage=lambda route: payloads[route.route_id])
    except KeyboardInterrupt:
        write_outputs(args.out, specs, command, console, clips=False)  # what finished; clips when it is done
        raise
    write_outputs(args.out, specs, command, console, clips=args.clips)


def write_outputs(out_dir: Path, specs: list, command: str, console, clips: bool) -> None:
    """Tables, speed profiles and (with ``clips``) failure clips of every finished episode in the study folder."""
    from rich.table import Table

    from metdrive_sumo.studies.tables import load_episodes, study_rows, write_tables

    episodes = {spec.name: load_episodes(out_dir / spec.name, spec.name) for spec in specs
                if (out_dir / spec.name / "manifest.json").exists()}
    rows = study_rows([episode for found in episodes.values() for episode in found])
    tables = write_tables(out_dir, rows, command)
    plots = write_plots(out_dir, episodes)
    found_clips = write_clips(out_dir, episodes, [s for s in specs if s.name in episodes], console) if clips else []
    table = Table("family", "agent", "episodes", "correct", "ran_red", "stalled_at_green", "expectation met")
    for row in rows:
        table.add_row(row["family"], row["agent"], str(row["episodes"]),
                      *(f"{row[key]['count']}/{row[key]['n']}" for key in ("correct", "ran_red", "stalled_at_green",
                                                                             "expectation_met")))
    console.print(table)
    console.print(f"tables: {tables[0]}; {len(plots)} speed profiles in {out_dir / 'plots'}"
                  + (f"; {len(found_clips)} failure clips ({out_dir / 'clips.md'})" if clips else ""))


def write_plots(out_dir: Path, episodes: dict[str, list]) -> list[Path]:
    """One PNG per family: its first episode, one panel per agent."""
    from metdrive_sumo.studies.tables import plot_profiles

    firsts: dict[str, list] = {}
    for agent, found in episodes.items():
        seen = set()
        for episode in found:
            if episode.job.family not in seen:
                seen.add(episode.job.family)
                firsts.setdefault(episode.job.family, []).append((agent, episode))
    return [plot_profiles(out_dir / "plots" / f"{family}.png", family, panels) for family, panels in firsts.items()]


def write_clips(out_dir: Path, episodes: dict[str, list], specs: list, console) -> list[dict]:
    """An MCAP clip of every failure (kept across resumes), and their list in ``OUT/clips.md|json``."""
    from metdrive_sumo.studies.clips import record_failure_clip

    index_path = out_dir / "clips.json"
    known = {c["path"]: c for c in json.loads(index_path.read_text())} if index_path.exists() else {}
    clips: list[dict] = []
    for spec in specs:
        for episode in (e for e in episodes[spec.name] if e.failed):
            relative = f"{spec.name}/clips/{episode.job.family}/{episode.job.route.route_id}.mcap"
            staged = episode.staged
            kind = "no staged encounter" if staged is None else staged.verdict().kind
            clip = known.get(relative) if (out_dir / relative).exists() or relative in known else None
            if clip is None:
                console.print(f"clip: {relative} ({kind}) ...")
                clip = {"path": relative, "agent": spec.name, "family": episode.job.family,
                        "route_id": episode.job.route.route_id, "verdict": kind, "problems": episode.problems,
                        "status": episode.record.status}
                try:
                    clip.update(record_failure_clip(episode.job, spec, out_dir / relative, kind))
                except Exception as error:  # noqa: BLE001  an episode that cannot be driven again has no clip
                    clip.update(start_s=None, end_s=None, reproduced=False,
                                verdict_again=f"not driven again ({type(error).__name__}: {error})")
            clips.append(clip)
            _write_clip_index(out_dir, clips)  # after each: a stopped study keeps the clips it made
    _write_clip_index(out_dir, clips)
    return clips


def _write_clip_index(out_dir: Path, clips: list[dict]) -> None:
    from metdrive_sumo.evaluation.results import write_text_atomic

    write_text_atomic(out_dir / "clips.json", json.dumps(clips, indent=1) + "\n")
    lines = ["| clip | verdict | expectation | window (s) | the same verdict again |", "|---|---|---|---|---|"]
    lines += [f"| {c['path']} | {c['verdict']} | {'; '.join(c['problems']) or 'met'} | {c['start_s']}–{c['end_s']} | "
              f"{'yes' if c['reproduced'] else 'no: ' + c['verdict_again']} |" for c in clips]
    write_text_atomic(out_dir / "clips.md", "\n".join(lines) + "\n")


def mine_command(args: argparse.Namespace) -> None:
    from metdrive_sumo.console import make_console
    from metdrive_sumo.studies.mining import mine, print_events, write_event_clips, write_events

    console = make_console()

    events = mine(args.sources, include_correct=args.all)
    if args.clips:
        events = write_event_clips(events, args.clips)
    print_events(events, console)
    if args.out:
        write_events(args.out, events)
        console.print(f"events: {args.out}")
