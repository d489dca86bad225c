"""The leaderboard 1.0 ``simulation_results.json``: layout, atomic writes, a validating reader.

Layout (keys sorted, 4-space indent, as the leaderboard's ``checkpoint_tools.save_dict``)::

    {"_checkpoint": {"global_record": {...}, "progress": [done, total], "records": [...]},
     "entry_status": str, "eligible": bool, "sensors": [str], "values": [str], "labels": [str]}

The global record, ``values`` and ``entry_status`` are derived from the records each time the file
is written, so the file is consistent after every route.
"""

from __future__ import annotations

import json
import tempfile
from dataclasses import dataclass
from pathlib import Path

from metdrive_sumo.atomic import write_text_atomic
from metdrive_sumo.errors import UserError
from metdrive_sumo.evaluation.scoring import INFRACTION_KEYS, RouteRecord, Scores, global_record

LABELS: tuple[str, ...] = (
    "Avg. driving score", "Avg. route completion", "Avg. infraction penalty",
    "Collisions with pedestrians", "Collisions with vehicles", "Collisions with layout",
    "Red lights infractions", "Stop sign infractions", "Off-road infractions",
    "Route deviations", "Route timeouts", "Agent blocked",
)
SCORE_KEYS: tuple[str, ...] = ("score_composed", "score_penalty", "score_route")
META_KEYS: tuple[str, ...] = ("duration_game", "duration_system", "route_length")


class ResultsError(UserError):
    """A results file that does not have the leaderboard layout."""


@dataclass(frozen=True)
class Results:
    """The content of one results file: the records of a run of `total_routes` routes."""

    total_routes: int
    records: tuple[RouteRecord, ...] = ()
    sensors: tuple[str, ...] = ()
    stopped: bool = False  # the run ended before every route was recorded

    def __post_init__(self) -> None:
        if self.total_routes < 1:
            raise ValueError(f"total_routes must be >= 1, got {self.total_routes}")
        indices = [r.index for r in self.records]
        if len(set(indices)) != len(indices) or any(i >= self.total_routes for i in indices):
            raise ValueError(f"record indices must be unique and < total_routes={self.total_routes}, got {indices}")

    @property
    def complete(self) -> bool:
        return len(self.records) == self.total_routes

    @property
    def entry_status(self) -> str:
        if self.complete:
            failed = any("Agent" in r.status for r in self.records)
            return "Finished with agent errors" if failed else "Finished"
        return "Finished with missing data" if self.stopped else "Started"

    @property
    def eligible(self) -> bool:
        return self.complete


# -------------------------------------------------------------------- to JSON
def _scores_json(scores: Scores) -> dict[str, float]:
    return {key: getattr(scores, key) for key in SCORE_KEYS}


def record_to_json(record: RouteRecord) -> dict[str, object]:
    return {
        "index": record.index,
        "route_id": record.route_id,
        "status": record.status,
        "timestamp": record.timestamp,
        "scores": _scores_json(record.scores),
        "infractions": {key: list(record.infractions[key]) for key in INFRACTION_KEYS},
        "meta": {"duration_game": record.duration_game_s, "duration_system": record.duration_system_s,
                 "route_length": record.route_length_m},
    }


def results_to_json(results: Results) -> dict[str, object]:
    """The leaderboard layout of `results`."""
    global_json: dict[str, object] = {}
    values: list[str] = []
    if results.records:
        g = global_record(results.records, results.total_routes)
        std_dev = (_scores_json(g.scores_std_dev) if g.scores_std_dev is not None
                   else dict.fromkeys(SCORE_KEYS, "NaN"))
        global_json = {
            "index": -1, "route_id": -1, "status": g.status,
            "scores": _scores_json(g.scores), "scores_std_dev": std_dev,
            "infractions": dict(g.infractions_per_km),
            "meta": {"exceptions": [list(e) for e in g.exceptions]} if g.exceptions else {},
        }
        numbers = [g.scores.score_composed, g.scores.score_route, g.scores.score_penalty,
                   *(g.infractions_per_km[key] for key in INFRACTION_KEYS)]
        values = [f"{value:.3f}" for value in numbers]
    return {
        "_checkpoint": {
            "global_record": global_json,
            "progress": [len(results.records), results.total_routes],
            "records": [record_to_json(r) for r in results.records],
        },
        "entry_status": results.entry_status,
        "eligible": results.eligible,
        "sensors": list(results.sensors),
        "values": values,
        "labels": list(LABELS),
    }


# -------------------------------------------------------------------- from JSON
def _field(obj: object, key: str, kind: type | tuple[type, ...], where: str) -> object:
    """obj[key], checked to be of `kind` (a bool is no number)."""
    kinds = kind if isinstance(kind, tuple) else (kind,)
    if not isinstance(obj, dict):
        raise ResultsError(f"{where}: expected an object, got {type(obj).__name__}")
    if key not in obj:
        raise ResultsError(f"{where}: missing key '{key}'")
    value = obj[key]
    if not isinstance(value, kinds) or (isinstance(value, bool) and bool not in kinds):
        names = " or ".join(k.__name__ for k in kinds)
        raise ResultsError(f"{where}.{key}: expected {names}, got {type(value).__name__}")
    return value


def _number(obj: object, key: str, where: str) -> float:
    return float(_field(obj, key, (int, float), where))


def _strings(obj: object, key: str, where: str) -> tuple[str, ...]:
    items = _field(obj, key, list, where)
    for i, item in enumerate(items):
        if not isinstance(item, str):
            raise ResultsError(f"{where}.{key}[{i}]: expected str, got {type(item).__name__}")
    return tuple(items)


def record_from_json(data: object, where: str) -> RouteRecord:
    """One ``_checkpoint.records`` entry, validated."""
    scores = _field(data, "scores", dict, where)
    infractions = _field(data, "infractions", dict, where)
    meta = _field(data, "meta", dict, where)
    index = _field(data, "index", int, where)
    if index < 0:
        raise ResultsError(f"{where}.index: must be >= 0, got {index}")
    return RouteRecord(
        index=index,
        route_id=str(_field(data, "route_id", (str, int), where)),
        status=_field(data, "status", str, where),
        scores=Scores(**{key: _number(scores, key, f"{where}.scores") for key in SCORE_KEYS}),
        infractions={key: _strings(infractions, key, f"{where}.infractions") for key in INFRACTION_KEYS},
        duration_game_s=_number(meta, "duration_game", f"{where}.meta"),
        duration_system_s=_number(meta, "duration_system", f"{where}.meta"),
        route_length_m=_number(meta, "route_length", f"{where}.meta"),
        timestamp=str(data.get("timestamp", "")),  # absent in leaderboard 1.0's own files
    )


def _check_global_record(data: object, where: str) -> None:
    for key in ("index", "route_id"):
        _field(data, key, int, where)
    _field(data, "status", str, where)
    for key in SCORE_KEYS:
        _number(_field(data, "scores", dict, where), key, f"{where}.scores")
    for key in INFRACTION_KEYS:
        _number(_field(data, "infractions", dict, where), key, f"{where}.infractions")
    _field(data, "meta", dict, where)


def results_from_json(data: object, source: str = "results") -> Results:
    """Validate the leaderboard layout and return its content; raises ResultsError naming the key."""
    checkpoint = _field(data, "_checkpoint", dict, source)
    where = f"{source}: _checkpoint"
    progress = _field(checkpoint, "progress", list, where)
    if len(progress) != 2 or not all(isinstance(p, int) and not isinstance(p, bool) for p in progress) \
            or not 0 <= progress[0] <= progress[1] or progress[1] < 1:
        raise ResultsError(f"{where}.progress: expected [done, total] with 0 <= done <= total, total >= 1, "
                           f"got {progress}")
    raw_records = _field(checkpoint, "records", list, where)
    records = tuple(record_from_json(r, f"{where}.records[{i}]") for i, r in enumerate(raw_records))
    global_json = _field(checkpoint, "global_record", dict, where)
    if global_json or records:
        _check_global_record(global_json, f"{where}.global_record")
    entry_status = _field(data, "entry_status", str, source)
    _field(data, "eligible", bool, source)
    _strings(data, "values", source)
    sensors = _strings(data, "sensors", source)
    try:
        return Results(total_routes=progress[1], records=records, sensors=sensors,
                       stopped=entry_status == "Finished with missing data")
    except ValueError as error:
        raise ResultsError(f"{where}.records: {error}") from error


# -------------------------------------------------------------------- files
def check_writable_dir(path: str | Path) -> None:
    """Create the folder `path` if needed and check a file can be made in it (raises OSError)."""
    Path(path).mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryFile(dir=path):
        pass


def write_json_atomic(path: str | Path, data: object) -> None:
    """Write `data` as JSON atomically (atomic.write_text_atomic)."""
    write_text_atomic(path, json.dumps(data, indent=4, sort_keys=True, allow_nan=False))


def write_results(path: str | Path, results: Results) -> None:
    write_json_atomic(path, results_to_json(results))


def read_results(path: str | Path) -> Results:
    """Read and validate a results file; raises ResultsError with the file and the bad key."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as error:
        raise ResultsError(f"{path}: cannot read results file ({error.strerror})") from error
    try:
        data = json.loads(text)
    except json.JSONDecodeError as error:
        raise ResultsError(f"{path}: not valid JSON (line {error.lineno} column {error.colno}: {error.msg})") \
            from error
    return results_from_json(data, str(path))
