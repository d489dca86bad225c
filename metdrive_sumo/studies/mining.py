"""Mining light encounters: the verdicts of :mod:`.verdicts` over any recordings and run folders.

A run folder (``eval``, ``coordinator`` or one agent's ``study`` folder) holds its jobs' encounters
beside each group's results file (``GROUP/encounters/*.jsonl``). A recording holds the ego
(``/ego``), the governing light (``/light``) and the actors (``/scene``) at the policy rate; its
encounters are cut from them as `EncounterLog` cuts them in the loop. A recording has no actor
speeds, so there "the way is clear" means nobody on the path within ``CLEAR_GAP_M`` and nobody in
the junction part of the path now (the loop also forecasts who enters it within 3 s).
"""

from __future__ import annotations

import json
import struct
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np
import zstandard
from mcap.exceptions import McapError
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory as ProtobufDecoderFactory

from metdrive_sumo.agents.registry import AgentSpec
from metdrive_sumo.atomic import write_text_atomic
from metdrive_sumo.data.episode import _actor_boxes
from metdrive_sumo.data.topics import EGO, LIGHT, SCENE
from metdrive_sumo.errors import UserError
from metdrive_sumo.evaluation.ledger import Job, agent_from_json
from metdrive_sumo.studies.clips import MARGIN_S, cut_mcap, encounter_window_s
from metdrive_sumo.studies.encounters import (APPROACH_M, JUNCTION_AFTER_M, PATH_AHEAD_M, PATH_MARGIN_M, SERIES,
                                              Encounter, job_encounters_path, read_encounters)
from metdrive_sumo.studies.verdicts import crossing_index

JUNCTION_SPAN_M = 20.0  # a recording has no lane ids: the junction part of the path is this long past the line


class MiningError(UserError):
    """A source that cannot be mined."""


@dataclass(frozen=True)
class Event:
    """One encounter found, where and when, and how to see it again."""

    source: str
    route_id: str
    agent: str
    tls_id: str
    link_index: int
    kind: str
    kinds: tuple[str, ...]
    start_s: float
    end_s: float
    crossed_s: float | None  # the front bumper passed the stop line
    clip: str  # a command (or a file) that shows it

    def to_json(self) -> dict:
        return {**asdict(self), "kinds": list(self.kinds)}


# ------------------------------------------------------------------ sources
def find_sources(paths: list[Path]) -> tuple[list[Path], list[Path]]:
    """(run folders, recordings) named by ``paths`` or found under them; raises MiningError if a path
    is neither or nothing is found. Recordings inside a run folder (a study's clips) are its own."""
    runs, recordings = [], []
    for path in paths:
        if path.is_file():
            if path.suffix != ".mcap":
                raise MiningError(f"{path}: not an .mcap recording")
            recordings.append(path)
        elif (path / "manifest.json").is_file():
            runs.append(path)
        elif path.is_dir():
            found = sorted(p.parent for p in path.rglob("manifest.json"))
            runs += found
            recordings += [p for p in sorted(path.rglob("*.mcap"))
                           if not p.name.startswith(".") and not any(run in p.parents for run in found)]
        else:
            raise MiningError(f"{path}: no such file or folder")
    if not runs and not recordings:
        raise MiningError(f"no recordings or run folders in {', '.join(map(str, paths))}")
    return list(dict.fromkeys(runs)), list(dict.fromkeys(recordings))


def mine(paths: list[Path], include_correct: bool = False) -> list[Event]:
    """The encounters (failures only unless ``include_correct``) of every source, in source order."""
    runs, recordings = find_sources(paths)
    events = [event for run in runs for event in run_events(run)]
    events += [event for path in recordings for event in recording_events(path)]
    return [event for event in events if include_correct or event.kind != "correct"]


def _event(source: str, encounter: Encounter, agent: str, clip: str) -> Event:
    verdict, timeline = encounter.verdict(), encounter.timeline()
    crossed = crossing_index(timeline)
    return Event(source, encounter.route_id, agent, encounter.tls_id, encounter.link_index, verdict.kind,
                 verdict.kinds, round(float(timeline.time_s[0]), 2), round(float(timeline.time_s[-1]), 2),
                 None if crossed is None else round(float(timeline.time_s[crossed]), 2), clip)


# ------------------------------------------------------------------ run folders
def run_command(job: Job, agent: dict) -> str:
    """The `run` command that drives a run's job again with the recorder on, or why there is none."""
    route, spec = job.route, agent_from_json(agent)
    if job.stage is not None:
        return "a staged episode: `study ... --resume` records failures' clips in RUN_DIR/clips"
    if route.traffic_seed is not None and route.traffic_seed != route.seed:
        return f"repetition {job.repetition} (traffic seed {route.traffic_seed}): `run` drives repetition 0 only"
    words = ["metdrive-sumo run", f"--net {route.net}", f"--agent {spec.name}", f"--seed {route.seed}",
             f"--traffic {route.traffic}"]
    words += [f"--edges {' '.join(route.edges)}"] if route.edges else [f"--route-length {route.route_length_m:g}"]
    if spec.checkpoint is not None:
        words.append(f"--checkpoint {spec.checkpoint}")
    words += [f"--ensemble {' '.join(map(str, spec.ensemble))}"] if spec.ensemble else []
    words += [] if spec.safety else ["--no-safety"]
    words += [] if spec.lidar_brake else ["--no-lidar-brake"]
    words += [f"--start-speed {spec.start_speed_mps:g}"] if spec.start_speed_mps else []
    if spec.light_threshold != AgentSpec.light_threshold:
        words.append(f"--light-threshold {spec.light_threshold:g}")
    if spec.clear_light_threshold != AgentSpec.clear_light_threshold:
        words.append(f"--clear-light-threshold {spec.clear_light_threshold:g}")
    words.append(f"--aim-index {spec.aim_index:g} --quiet --record {route.route_id}-rep{job.repetition}.mcap")
    return " ".join(words)


def run_events(run_dir: Path) -> list[Event]:
    """The encounters of a run folder's jobs, read only (the run may still be going)."""
    try:
        manifest = json.loads((run_dir / "manifest.json").read_text(encoding="utf-8"))
        agent, jobs = manifest["agent"], [Job.from_json(job) for job in manifest["jobs"]]
    except (OSError, ValueError, KeyError, TypeError) as error:
        raise MiningError(f"{run_dir / 'manifest.json'}: not a run manifest ({type(error).__name__}: {error})") from error
    events = []
    for job in jobs:
        path = job_encounters_path(run_dir, job)
        if not path.exists():
            continue
        family_clip = run_dir / "clips" / job.group / f"{job.route.route_id}.mcap"
        clip = str(family_clip) if job.stage is not None and family_clip.exists() else run_command(job, agent)
        events += [_event(f"{run_dir}:{job.id}", encounter, agent["name"], clip) for encounter in read_encounters(path)]
    return events


# ------------------------------------------------------------------ recordings
def recorded_way_ahead(route_xy_m: np.ndarray, route_index: int, ego_length_m: float, ego_width_m: float,
                       boxes: np.ndarray, distance_m: float) -> tuple[float | None, bool]:
    """(gap to the nearest actor on the path ahead, whether an actor is in the junction part of the path)
    from a recorded frame: actor boxes (A, 5: x, y, heading, length, width)."""
    if len(boxes) == 0:
        return None, False
    front = route_index + int(round(ego_length_m / 2))
    half_width = ego_width_m / 2 + boxes[:, 4] / 2 + PATH_MARGIN_M
    gap_m, path = None, route_xy_m[front:front + PATH_AHEAD_M]
    if len(path):
        distance = np.linalg.norm(boxes[:, None, :2] - path[None], axis=2)
        nearest = np.argmin(distance, axis=1)
        on_path = distance[np.arange(len(boxes)), nearest] < half_width
        if on_path.any():
            gap_m = float(np.min(nearest[on_path] - boxes[on_path, 3] / 2))
    stop = front + int(round(distance_m))
    junction = route_xy_m[max(stop - 1, front):stop + int(JUNCTION_SPAN_M + JUNCTION_AFTER_M)]
    if len(junction) == 0:
        return gap_m, False
    return gap_m, bool(np.any(np.min(np.linalg.norm(boxes[:, None, :2] - junction[None], axis=2), axis=1)
                              < half_width))


def recording_encounters(path: Path) -> tuple[list[Encounter], dict[str, str]]:
    """The encounters of a recording and its episode metadata."""
    try:
        with open(path, "rb") as stream:
            reader = make_reader(stream, decoder_factories=[ProtobufDecoderFactory()])
            metadata = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
            frames: dict[int, dict] = {}
            for _, channel, message in reader.iter_messages(topics=[EGO, LIGHT]):
                frames.setdefault(message.log_time, {})[channel.topic] = json.loads(message.data)
            for _, channel, message, decoded in reader.iter_decoded_messages(topics=[SCENE]):
                frames.setdefault(message.log_time, {})[SCENE] = _actor_boxes(decoded)
        route_xy_m = np.array(json.loads(metadata["route"]["points_xy_m"]), float).reshape(-1, 2)
    except (OSError, McapError, zstandard.ZstdError, struct.error, KeyError, ValueError, EOFError) as error:
        raise MiningError(f"{path}: not a readable episode recording ({type(error).__name__}: {error})") from error
    info = metadata.get("episode", {})
    encounters, current, last = [], None, None  # last: the previous frame's (time_s, speed_mps)
    for log_time in sorted(frames):
        frame = frames[log_time]
        ego, light = frame.get(EGO), frame.get(LIGHT)
        if ego is None or light is None:
            continue
        key = None if light["tls_id"] is None else (light["tls_id"], light["link_index"])
        if current is not None and key != (current.tls_id, current.link_index):
            current = None
        if current is None and key is not None and light["distance_m"] <= APPROACH_M:
            current = Encounter(info.get("route_id", path.stem), *key)
            encounters.append(current)
        if current is not None:
            accel = 0.0 if last is None else (ego["speed_mps"] - last[1]) / max(ego["time_s"] - last[0], 1e-9)
            gap_m, busy = recorded_way_ahead(route_xy_m, ego["route_index"], ego["length_m"], ego["width_m"],
                                             frame.get(SCENE, np.zeros((0, 5))), light["distance_m"])
            values = (ego["time_s"], light["distance_m"], ego["speed_mps"], accel, ego["steer"], ego["throttle"],
                      ego["brake"], gap_m, busy)
            for name, value in zip(SERIES, values):
                current.series[name].append(value if isinstance(value, bool) or value is None else round(value, 4))
            current.state += light["state"]
        last = ego["time_s"], ego["speed_mps"]
    return encounters, info


def recording_events(path: Path) -> list[Event]:
    encounters, info = recording_encounters(path)
    events = []
    for encounter in encounters:
        start_s, end_s = encounter_window_s(encounter)
        clip = f"{path} [{start_s:.1f} s, {end_s:.1f} s]: `metdrive-sumo mine {path} --clips DIR` cuts it"
        events.append(_event(str(path), encounter, info.get("agent", ""), clip))
    return events


# ------------------------------------------------------------------ output
def write_event_clips(events: list[Event], clips_dir: Path) -> list[Event]:
    """Cut the window of every event found in a recording into ``clips_dir``; the events with their clips."""
    clipped = []
    for event in events:
        path = Path(event.source)
        if path.suffix == ".mcap" and path.is_file():
            target = clips_dir / f"{path.stem}-t{event.start_s:07.1f}.mcap"
            cut_mcap(path, target, max(0.0, event.start_s - MARGIN_S), event.end_s + MARGIN_S,
                     {"verdict": event.kind, "tls_id": event.tls_id})
            event = replace(event, clip=str(target))
        clipped.append(event)
    return clipped


def write_events(path: Path, events: list[Event]) -> None:
    write_text_atomic(path, "".join(json.dumps(event.to_json()) + "\n" for event in events))


def print_events(events: list[Event], console) -> None:
    from collections import Counter

    from rich.table import Table

    table = Table("source", "route", "light", "verdict", "window (s)", "crossed (s)", "clip")
    for event in events:
        table.add_row(event.source, event.route_id, f"{event.tls_id}:{event.link_index}", ",".join(event.kinds),
                      f"{event.start_s:.1f}–{event.end_s:.1f}", "–" if event.crossed_s is None else f"{event.crossed_s:.1f}",
                      event.clip)
    console.print(table)
    counts = Counter(kind for event in events for kind in event.kinds)
    console.print(f"{len(events)} encounters: " + (", ".join(f"{k} {n}" for k, n in sorted(counts.items())) or "none"))
