"""The leaderboard 1.0 simulation_results.json: exact layout, atomic writes, validating reader."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from metdrive_sumo.evaluation.results import (
    Results, ResultsError, read_results, results_from_json, results_to_json, write_json_atomic, write_results,
    write_text_atomic,
)
from metdrive_sumo.evaluation.scoring import INFRACTION_KEYS, RouteRecord, route_scores

LEADERBOARD_LABELS = [
    "Avg. driving score", "Avg. route completion", "Avg. infraction penalty", "Collisions with pedestrians",
    "Collisions with vehicles", "Collisions with layout", "Red lights infractions", "Stop sign infractions",
    "Off-road infractions", "Route deviations", "Route timeouts", "Agent blocked",
]


def make_record(index: int, status: str = "Completed", rc: float = 100.0, **counts: int) -> RouteRecord:
    texts = {key: tuple(f"{key} #{i}" for i in range(counts.get(key, 0))) for key in INFRACTION_KEYS}
    return RouteRecord(index=index, route_id=f"RouteScenario_{index}", status=status,
                       scores=route_scores(rc, counts), infractions=texts, duration_game_s=61.5,
                       duration_system_s=12.25, route_length_m=500.0)


def two_of_three() -> Results:
    return Results(total_routes=3, sensors=("camera", "lidar"), records=(
        make_record(0, collisions_vehicle=1),
        make_record(1, "Failed - Agent got blocked", rc=40.0, red_light=1, vehicle_blocked=1),
    ))


def test_layout_has_exactly_the_leaderboard_keys() -> None:
    data = results_to_json(two_of_three())
    assert set(data) == {"_checkpoint", "entry_status", "eligible", "sensors", "values", "labels"}
    checkpoint = data["_checkpoint"]
    assert set(checkpoint) == {"global_record", "progress", "records"}
    g = checkpoint["global_record"]
    assert set(g) == {"index", "route_id", "status", "scores", "scores_std_dev", "infractions", "meta"}
    assert (g["index"], g["route_id"], g["status"]) == (-1, -1, "Failed")
    assert set(g["scores"]) == set(g["scores_std_dev"]) == {"score_composed", "score_penalty", "score_route"}
    assert set(g["infractions"]) == set(INFRACTION_KEYS) and len(INFRACTION_KEYS) == 9
    assert g["meta"] == {"exceptions": [["RouteScenario_1", 1, "Failed - Agent got blocked"]]}
    for record in checkpoint["records"]:
        # carla_garage's statistics_manager_local.py adds "timestamp", which its result parser needs
        assert set(record) == {"index", "route_id", "status", "timestamp", "scores", "infractions", "meta"}
        assert set(record["meta"]) == {"duration_game", "duration_system", "route_length"}
        assert set(record["infractions"]) == set(INFRACTION_KEYS)
    assert checkpoint["progress"] == [2, 3]
    assert data["labels"] == LEADERBOARD_LABELS
    assert (data["entry_status"], data["eligible"], data["sensors"]) == ("Started", False, ["camera", "lidar"])


def test_values_are_the_global_numbers_as_3_decimal_strings() -> None:
    data = results_to_json(two_of_three())
    # means over 3 routes: RC (100 + 40) / 3, IS (0.6 + 0.7) / 3, DS (60 + 28) / 3
    assert data["values"][:3] == [f"{88 / 3:.3f}", f"{140 / 3:.3f}", f"{1.3 / 3:.3f}"]
    # per km: route 0 drove 0.5 km, route 1 drove 0.2 km
    assert data["values"][4] == f"{1 / 0.5:.3f}" and data["values"][6] == f"{1 / 0.2:.3f}"
    assert data["values"][11] == f"{1 / 0.2:.3f}" and data["values"][3] == "0.000"
    record = data["_checkpoint"]["records"][1]
    assert record["infractions"]["red_light"] == ["red_light #0"]
    assert record["scores"] == {"score_composed": 28.0, "score_penalty": 0.7, "score_route": 40.0}
    assert record["meta"] == {"duration_game": 61.5, "duration_system": 12.25, "route_length": 500.0}


def test_single_route_std_dev_is_nan_text_and_no_records_means_empty_global() -> None:
    single = results_to_json(Results(total_routes=1, records=(make_record(0),)))
    g = single["_checkpoint"]["global_record"]
    assert g["scores_std_dev"] == dict.fromkeys(("score_composed", "score_penalty", "score_route"), "NaN")
    assert g["meta"] == {} and g["status"] == "Completed"
    assert (single["entry_status"], single["eligible"]) == ("Finished", True)
    empty = results_to_json(Results(total_routes=4))
    assert empty["_checkpoint"] == {"global_record": {}, "progress": [0, 4], "records": []}
    assert empty["values"] == []


def test_write_read_round_trip_and_file_format(tmp_path: Path) -> None:
    path = tmp_path / "simulation_results.json"
    results = two_of_three()
    write_results(path, results)
    assert read_results(path) == results
    text = path.read_text()
    assert text.startswith('{\n    "_checkpoint": {\n        "global_record": {')  # sorted keys, indent 4
    assert json.loads(text) == results_to_json(results)


def test_entry_status_follows_the_records(tmp_path: Path) -> None:
    path = tmp_path / "simulation_results.json"
    for results, status, eligible in [
        (Results(total_routes=2, records=(make_record(1),)), "Started", False),
        (Results(total_routes=2, records=(make_record(1),), stopped=True), "Finished with missing data", False),
        (Results(total_routes=2, records=(make_record(0), make_record(1, "Failed - Agent timed out"))),
         "Finished with agent errors", True),
        (Results(total_routes=1, records=(make_record(0),)), "Finished", True),
    ]:
        write_results(path, results)
        data = json.loads(path.read_text())
        assert (data["entry_status"], data["eligible"]) == (status, eligible)
        assert read_results(path) == results
    with pytest.raises(ValueError, match="indices must be unique and < total_routes=2"):
        Results(total_routes=2, records=(make_record(2),))


def test_atomic_write_keeps_the_old_file_when_writing_fails_midway(tmp_path: Path) -> None:
    path = tmp_path / "simulation_results.json"
    write_results(path, two_of_three())
    before = path.read_bytes()
    # text that cannot be encoded fails while being written, after the target would have been opened
    # (a writer that opens the target itself has truncated it by then)
    unwritable = "{" + " " * 100_000 + "\udc80}"
    with pytest.raises(UnicodeEncodeError):
        write_text_atomic(path, unwritable)
    assert path.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == [path.name]
    fresh = tmp_path / "fresh.json"
    with pytest.raises(UnicodeEncodeError):
        write_text_atomic(fresh, unwritable)
    assert not fresh.exists() and [p.name for p in tmp_path.iterdir()] == [path.name]
    with pytest.raises(TypeError):  # and JSON that cannot be made leaves everything as it was
        write_json_atomic(path, {"a": list(range(10)), "z": object()})
    assert path.read_bytes() == before


def test_reader_accepts_a_leaderboard_written_file() -> None:
    data = {
        "_checkpoint": {
            "global_record": {
                "index": -1, "route_id": -1, "status": "Failed",
                "infractions": dict.fromkeys(INFRACTION_KEYS, 0.0) | {"collisions_vehicle": 2.5},
                "meta": {"exceptions": [["RouteScenario_0", 0, "Failed - Agent got blocked"]]},
                "scores": {"score_composed": 31.2, "score_penalty": 0.6, "score_route": 52.0},
                "scores_std_dev": {"score_composed": "NaN", "score_penalty": "NaN", "score_route": "NaN"},
            },
            "progress": [1, 1],
            "records": [{
                "index": 0, "route_id": "RouteScenario_0", "status": "Failed - Agent got blocked",
                "infractions": {key: [] for key in INFRACTION_KEYS} | {
                    "collisions_vehicle": ["Agent collided against object with type=vehicle.audi.tt and id=42 "
                                           "at (x=1.0, y=2.0, z=0.1)"],
                    "vehicle_blocked": ["Agent got blocked at (x=8.5, y=326.0, z=0.0)"]},
                "meta": {"duration_game": 351, "duration_system": 832.6, "route_length": 769.2},
                "scores": {"score_composed": 31.2, "score_penalty": 0.6, "score_route": 52},
            }],
        },
        "eligible": True, "entry_status": "Finished with agent errors", "labels": LEADERBOARD_LABELS,
        "sensors": ["carla_camera"], "values": ["31.200"] + ["0.000"] * 11,
    }
    results = results_from_json(data)
    assert results.total_routes == 1 and results.sensors == ("carla_camera",)
    (record,) = results.records
    assert record.scores.score_route == 52.0 and record.duration_game_s == 351.0
    assert record.infractions["vehicle_blocked"] == ("Agent got blocked at (x=8.5, y=326.0, z=0.0)",)
    assert results.entry_status == "Finished with agent errors"


@pytest.mark.parametrize(("edit", "message"), [
    (lambda d: d.pop("sensors"), r"missing key 'sensors'"),
    (lambda d: d["_checkpoint"]["records"][1]["scores"].pop("score_route"),
     r"_checkpoint\.records\[1\]\.scores: missing key 'score_route'"),
    (lambda d: d["_checkpoint"]["records"][0]["infractions"].update(red_light="x"),
     r"records\[0\]\.infractions\.red_light: expected list"),
    (lambda d: d["_checkpoint"]["records"][0]["meta"].update(route_length=True),
     r"records\[0\]\.meta\.route_length: expected int or float, got bool"),
    (lambda d: d["_checkpoint"].update(progress=[4, 3]), r"progress: expected \[done, total\]"),
    (lambda d: d["_checkpoint"]["records"][1].update(index=0), r"record indices must be unique"),
    (lambda d: d["_checkpoint"]["global_record"].pop("infractions"), r"global_record: missing key 'infractions'"),
    (lambda d: d.update(eligible="yes"), r"eligible: expected bool"),
])
def test_reader_names_what_is_malformed(tmp_path: Path, edit, message: str) -> None:
    data = results_to_json(two_of_three())
    edit(data)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data))
    with pytest.raises(ResultsError, match=message) as error:
        read_results(path)
    assert str(path) in str(error.value)


def test_reader_rejects_files_that_are_not_json_or_missing(tmp_path: Path) -> None:
    path = tmp_path / "cut.json"
    path.write_text(json.dumps(results_to_json(two_of_three()))[:200])
    with pytest.raises(ResultsError, match=r"not valid JSON \(line 1"):
        read_results(path)
    with pytest.raises(ResultsError, match="cannot read"):
        read_results(tmp_path / "absent.json")
