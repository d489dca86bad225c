"""`metdrive-sumo report` on the results files of real short evaluations (the expert on two routes,
METDrive-lite on one of them), checked against the records; and the leaderboard route file that
lets CARLA tools read an evaluation folder."""

from __future__ import annotations

import json
import shutil
import statistics
import subprocess
import sys
import xml.etree.ElementTree as ET
from datetime import datetime
from pathlib import Path

import pytest

from metdrive_sumo.agents.registry import default_checkpoint
from metdrive_sumo.evaluation.report import ReportError, write_report
from metdrive_sumo.evaluation.results import Results, write_results
from metdrive_sumo.evaluation.route_xml import leaderboard_route_id, route_xml
from metdrive_sumo.evaluation.runner import RouteJob
from metdrive_sumo.evaluation.scoring import INFRACTION_KEYS, RouteRecord, route_scores
from metdrive_sumo.hashing import file_sha256


def cli(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    """`metdrive-sumo ARGS` in a fresh process (the module-scoped evaluations cannot use conftest's fixture)."""
    return subprocess.run([sys.executable, "-m", "metdrive_sumo.cli", *args], cwd=cwd, capture_output=True,
                          text=True, timeout=600)


@pytest.fixture(scope="module")
def evals(tmp_path_factory) -> Path:
    """Two real evaluation folders: expert/ (routes town02-0, town02-1) and metdrive/ (town02-0)."""
    root = tmp_path_factory.mktemp("evals")
    common = ("--nets", "town02", "--route-length", "100", "--traffic", "empty", "--seed", "1", "--workers", "2")
    for agent, routes in (("expert", "2"), ("metdrive", "1")):
        done = cli("eval", *common, "--agent", agent, "--routes", routes, "--out", agent, cwd=root)
        assert done.returncode == 0, done.stderr
    return root


def records(folder: Path) -> list[dict]:
    return json.loads((folder / "town02" / "simulation_results.json").read_text())["_checkpoint"]["records"]


def test_report_table_matches_the_records(evals: Path, tmp_path: Path) -> None:
    done = cli("report", str(evals / "expert"), str(evals / "metdrive"), "--out", "report", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    report = json.loads((tmp_path / "report" / "report.json").read_text())
    expert, metdrive = report["agents"]
    assert (expert["label"], metdrive["label"]) == ("expert", "metdrive")  # no manifest: the folder names
    for summary, folder in ((expert, evals / "expert"), (metdrive, evals / "metdrive")):
        recs = records(folder)
        assert summary["routes"] == len(recs) and summary["seeds"] == 1 and summary["repetitions"] == [1]
        assert summary["DS"]["mean"] == pytest.approx(statistics.fmean(r["scores"]["score_composed"] for r in recs))
        assert summary["RC"]["mean"] == pytest.approx(statistics.fmean(r["scores"]["score_route"] for r in recs))
        km = sum(r["scores"]["score_route"] / 100 * r["meta"]["route_length"] / 1000 for r in recs)
        assert summary["km_driven"] == pytest.approx(km)
        for key, per_km in summary["infractions_per_km"].items():
            assert per_km == pytest.approx(sum(len(r["infractions"][key]) for r in recs) / km)
        assert summary["towns"]["town02"]["held_out"] is True
    (pair,) = report["paired"]
    ds = {name: {r["route_id"]: r["scores"]["score_composed"] for r in records(evals / name)}
          for name in ("expert", "metdrive")}
    assert (pair["a"], pair["b"], pair["routes"]) == ("expert", "metdrive", 1)
    assert pair["mean"] == pytest.approx(ds["expert"]["town02-0"] - ds["metdrive"]["town02-0"])
    markdown = (tmp_path / "report" / "report.md").read_text()
    assert f"| expert | 1 | 1 | 2 | {expert['DS']['mean']:.1f} |" in markdown
    assert "town02 (held out)" in markdown and str(evals / "metdrive") in markdown
    for name in ("ds_per_agent.png", "ds_heatmap.png", "infractions.png"):
        assert (tmp_path / "report" / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_folders_with_one_label_are_checkpoints_of_one_variant(evals: Path, tmp_path: Path) -> None:
    report = write_report([f"v={evals / 'expert'}", f"v={evals / 'metdrive'}"], tmp_path, "metdrive-sumo report")
    (variant,) = report["agents"]
    means = [statistics.fmean(r["scores"]["score_composed"] for r in records(evals / name))
             for name in ("expert", "metdrive")]
    assert (variant["seeds"], variant["spread_over"]) == (2, "training seeds")
    assert variant["DS"]["mean"] == pytest.approx(statistics.fmean(means))
    assert variant["DS"]["std"] == pytest.approx(statistics.stdev(means))
    assert report["paired"] == []


def test_a_manifest_names_the_column_and_is_cited(evals: Path, tmp_path: Path) -> None:
    folder = shutil.copytree(evals / "metdrive", tmp_path / "run-7")
    manifest = json.loads((folder / "manifest.json").read_text())
    report = write_report([str(folder)], tmp_path / "out", "metdrive-sumo report")
    (source,) = report["agents"][0]["sources"]
    assert report["agents"][0]["label"] == "metdrive"
    assert source["manifest"] == str(folder / "manifest.json")
    assert source["checkpoint_sha256"] == file_sha256(default_checkpoint("metdrive"))
    assert source["suite_hash"] == manifest["suite"]["sha256"] and source["repetitions"] == 1
    assert source["checkpoint_sha256"][:16] in (tmp_path / "out" / "report.md").read_text()


def test_routes_are_paired_only_where_both_manifests_drive_the_same_route(evals: Path, tmp_path: Path) -> None:
    other = shutil.copytree(evals / "expert", tmp_path / "expert-other")
    manifest = json.loads((other / "manifest.json").read_text())
    manifest["jobs"][0]["route"]["seed"] += 1  # another suite's route under the same id
    (other / "manifest.json").write_text(json.dumps(manifest))
    assert write_report([str(evals / "expert"), str(evals / "metdrive")], tmp_path / "a", "r")["paired"]
    assert write_report([str(other), str(evals / "metdrive")], tmp_path / "b", "r")["paired"] == []
    with pytest.raises(ReportError, match="different routes named 'town02-0'"):  # as two seeds of one variant
        write_report([f"v={other}", f"v={evals / 'expert'}"], tmp_path / "c", "r")


def test_a_folder_without_results_is_one_error_line_and_no_report(tmp_path: Path, bad_input) -> None:
    (tmp_path / "empty").mkdir()
    for folder, message in (("empty", "no simulation_results.json"), ("missing", "not an evaluation folder")):
        bad_input("report", folder, "--out", "report", cwd=tmp_path, message=message)
        assert not (tmp_path / "report").exists()


def test_records_carry_a_timestamp_and_the_route_file_maps_every_record(evals: Path) -> None:
    """What carla_garage's result parser needs: a timestamp per record, and a route file whose ids are
    the digits of the records' route ids (eval writes it beside the results file)."""
    recs = records(evals / "expert")
    for record in recs:
        datetime.strptime(record["timestamp"], "%Y-%m-%dT%H:%M:%SZ")
    routes = ET.parse(evals / "expert" / "town02" / "routes.xml").getroot().findall("route")
    assert [r.get("id") for r in routes] == [leaderboard_route_id(r["route_id"]) for r in recs] == ["020", "021"]
    assert all(r.get("town") == "town02" and len(r.findall("waypoint")) >= 2 for r in routes)


def test_route_ids_whose_digits_clash_are_refused() -> None:
    with pytest.raises(ValueError, match="share the digits"):
        route_xml([RouteJob(net="town02", route_id="town02-1"), RouteJob(net="town02", route_id="town021")])


def _record(index: int, length_m: float, rc_pct: float, vehicle_collisions: int) -> RouteRecord:
    infractions = {key: () for key in INFRACTION_KEYS} | {"collisions_vehicle": ("hit",) * vehicle_collisions}
    scores = route_scores(rc_pct, {"collisions_vehicle": vehicle_collisions})
    return RouteRecord(index, f"town05-{index}", "Completed", scores, infractions, 100.0, 10.0, length_m)


def test_infractions_per_km_are_pooled_over_all_km_driven(tmp_path: Path) -> None:
    """1 collision on a 1 km route driven fully, none on a 3 km route driven halfway: 1 / 2.5 km
    (leaderboard 1.0 sums the per-route rates: 1 / 1 + 0 / 1.5 = 1.0)."""
    path = tmp_path / "run" / "town05" / "simulation_results.json"
    path.parent.mkdir(parents=True)
    write_results(path, Results(total_routes=2, records=(_record(0, 1000.0, 100.0, 1), _record(1, 3000.0, 50.0, 0))))
    (summary,) = write_report([str(tmp_path / "run")], tmp_path / "out", "metdrive-sumo report")["agents"]
    assert summary["km_driven"] == pytest.approx(2.5)
    assert summary["infractions_per_km"]["collisions_vehicle"] == pytest.approx(0.4)
    assert summary["towns"]["town05"]["held_out"] and summary["DS"]["mean"] == pytest.approx((60.0 + 50.0) / 2)
