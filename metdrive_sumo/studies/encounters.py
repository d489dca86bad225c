"""The per-encounter log: one record each time the ego approaches a signalized junction on its route.

A loop callback (``run_route(job, agent, [EncounterLog(agent)])``). It follows the world's own
governing light (``Snapshot.ego_light``: the route's next light, kept until the ego is 10 m past its
stop line) and opens an encounter once the ego is within ``APPROACH_M`` of the stop line. Every
simulation step adds a sample: the light's letter, the distance to the stop line, speed,
acceleration, controls, how clear the way is, and what a learned agent's heads said. Verdicts
(:mod:`.verdicts`) are pure functions of those samples, so any recording can be judged the same way.
"""

from __future__ import annotations

import json
import os
import tempfile
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from metdrive_sumo.types import Control, Route, Snapshot
from metdrive_sumo.studies.verdicts import KINDS, Timeline, Verdict, classify

APPROACH_M = 60.0  # an encounter opens this far before the stop line
PATH_AHEAD_M = 40  # the path searched for road users ahead
PATH_MARGIN_M = 0.5  # beside the two half widths
JUNCTION_AFTER_M = 5  # the junction part of the path runs this far past the junction exit
FORECAST_S = (0.0, 1.0, 2.0, 3.0)  # constant-velocity forecasts of who enters the junction part
SERIES = ("time_s", "distance_m", "speed_mps", "accel_mps2", "steer", "throttle", "brake", "gap_ahead_m",
          "junction_busy")


def junction_exit_index(route: Route, stop_index: int) -> int:
    """The first dense index past the junction that starts at ``stop_index``."""
    index = stop_index
    while index < len(route.lane_ids) - 1 and route.lane_ids[index].startswith(":"):
        index += 1
    return index


def way_ahead(route: Route, snapshot: Snapshot, stop_index: int) -> tuple[float | None, bool]:
    """(gap in m to the nearest road user on the path ahead, None if none within PATH_AHEAD_M;
    whether a road user is in, or within 3 s enters, the junction part of the path)."""
    actors, ego = snapshot.actors, snapshot.ego
    if len(actors) == 0:
        return None, False
    front = snapshot.route_index + int(round(ego.length_m / 2))
    points = route.points_xy_m
    half_width = ego.width_m / 2 + actors.width_m / 2 + PATH_MARGIN_M
    path = points[front:front + PATH_AHEAD_M]
    gap_m = None
    if len(path):
        distance = np.linalg.norm(actors.xy_m[:, None, :] - path[None], axis=2)
        nearest = np.argmin(distance, axis=1)
        on_path = distance[np.arange(len(actors)), nearest] < half_width
        if on_path.any():
            gap_m = float(np.min(nearest[on_path] - actors.length_m[on_path] / 2))
    junction = points[max(stop_index - 1, front):junction_exit_index(route, stop_index) + JUNCTION_AFTER_M]
    if len(junction) == 0:
        return gap_m, False
    direction = np.stack([np.cos(actors.heading_rad), np.sin(actors.heading_rad)], axis=1)
    moving = np.where(actors.speed_mps > 0.5, actors.speed_mps, 0.0)
    for t_s in FORECAST_S:
        future = actors.xy_m + direction * (moving * t_s)[:, None]
        distance = np.min(np.linalg.norm(future[:, None, :] - junction[None], axis=2), axis=1)
        if np.any(distance < half_width):
            return gap_m, True
    return gap_m, False


def agent_heads(agent: object) -> dict[str, float]:
    """What a learned agent's heads said at its last step: the light hazard probability (a checkpoint
    with a light head), the controller's desired speed from the predicted waypoints, and whether the
    creep rule or a safety stop acted (1.0 / 0.0)."""
    heads = {}
    outputs = getattr(agent, "last_outputs", None)
    if outputs and "light" in outputs:
        heads["light_prob"] = float(outputs["light"][0])
    result = getattr(agent, "last_result", None)
    if result is not None:
        heads["desired_speed_mps"] = float(result.desired_speed_mps)
        heads["creeping"] = float(result.creeping)
        heads["safety_stop"] = float(result.safety_stop)
    return heads


@dataclass
class Encounter:
    """One approach to one light; ``series`` holds parallel lists, ``state`` one letter per sample."""

    route_id: str
    tls_id: str
    link_index: int
    state: str = ""
    series: dict[str, list] = field(default_factory=lambda: {name: [] for name in SERIES})
    heads: dict[str, list[float | None]] = field(default_factory=dict)
    meta: dict[str, object] = field(default_factory=dict)  # e.g. the study family, agent, fault

    def timeline(self) -> Timeline:
        return Timeline.of({**self.series, "state": self.state})

    def verdict(self) -> Verdict:
        return classify(self.timeline())

    def to_json(self) -> dict:
        return {"route_id": self.route_id, "tls_id": self.tls_id, "link_index": self.link_index, **self.meta,
                "verdict": self.verdict().to_json(), "state": self.state, "series": self.series, "heads": self.heads}

    @staticmethod
    def from_json(data: dict) -> Encounter:
        known = {"route_id", "tls_id", "link_index", "verdict", "state", "series", "heads"}
        return Encounter(data["route_id"], data["tls_id"], data["link_index"], data["state"], data["series"],
                         data["heads"], {key: value for key, value in data.items() if key not in known})


class EncounterLog:
    """Loop callback that collects the encounters of one episode in ``encounters``."""

    def __init__(self, agent: object = None) -> None:
        self.agent = agent
        self.encounters: list[Encounter] = []

    def on_start(self, job, world) -> None:
        self._route, self._route_id = world.route, job.route_id
        self._dt_s = job.step_length_s
        self._stop_index = {(s.tls_id, s.link_index): s.stop_index for s in world.signals}
        self._open: Encounter | None = None
        self._last_speed_mps = world.snapshot.ego.speed_mps

    def on_step(self, snapshot: Snapshot, control: Control, infractions: list) -> None:
        light = snapshot.ego_light
        key = None if light is None else (light.tls_id, light.link_index)
        if self._open is not None and key != (self._open.tls_id, self._open.link_index):
            self._open = None
        if self._open is None and light is not None and light.distance_m <= APPROACH_M:
            self._open = Encounter(self._route_id, light.tls_id, light.link_index)
            self.encounters.append(self._open)
        speed_mps = snapshot.ego.speed_mps
        if self._open is not None:
            self._add(snapshot, control, key)
        self._last_speed_mps = speed_mps

    def _add(self, snapshot: Snapshot, control: Control, key: tuple[str, int]) -> None:
        encounter, ego = self._open, snapshot.ego
        gap_m, busy = way_ahead(self._route, snapshot, self._stop_index[key])
        values = (snapshot.time_s, snapshot.ego_light.distance_m, ego.speed_mps,
                  (ego.speed_mps - self._last_speed_mps) / self._dt_s, control.steer, control.throttle,
                  control.brake, gap_m, busy)
        for name, value in zip(SERIES, values):
            encounter.series[name].append(value if isinstance(value, bool) or value is None else round(value, 4))
        encounter.state += snapshot.ego_light.state
        samples = len(encounter.state)
        for name, value in agent_heads(self.agent).items():
            encounter.heads.setdefault(name, [None] * (samples - 1)).append(round(value, 4))
        for series in encounter.heads.values():
            series.extend([None] * (samples - len(series)))

    def on_end(self, record) -> None:
        self._open = None


def write_encounters(path: Path, encounters: list[Encounter]) -> None:
    """All encounters as JSON lines, atomically (a temp file renamed over ``path``)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as out:
            for encounter in encounters:
                out.write(json.dumps(encounter.to_json(), allow_nan=False) + "\n")
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def read_encounters(path: Path) -> list[Encounter]:
    return [Encounter.from_json(json.loads(line)) for line in Path(path).read_text(encoding="utf-8").splitlines()
            if line.strip()]


def verdict_counts(encounters: list[Encounter]) -> dict[str, int]:
    """Encounters per verdict kind (every kind listed, zeros included), for a run summary."""
    counts = Counter(encounter.verdict().kind for encounter in encounters)
    return {kind: counts.get(kind, 0) for kind in KINDS}


def job_encounters_path(run_dir: Path, job) -> Path:
    """Where a run ledger's job (`evaluation.ledger.Job`) keeps its encounters: beside its group's
    results file, ``RUN_DIR/GROUP/encounters/ROUTE_ID.repN.jsonl``."""
    return Path(run_dir) / job.group / "encounters" / f"{job.route.route_id}.rep{job.repetition}.jsonl"


def write_job_encounters(run_dir: Path, job, encounters_json: list[dict]) -> Path:
    """A job's encounters as its job process sent them (``Encounter.to_json`` each), atomically."""
    path = job_encounters_path(run_dir, job)
    write_encounters(path, [Encounter.from_json(data) for data in encounters_json])
    return path
