"""The run ledger on its own: first result wins, stale attempts rejected, retries bounded, torn lines
tolerated, a different manifest refused, and the leaderboard files derived from it."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from metdrive_sumo.agents.registry import AgentSpec
from metdrive_sumo.evaluation.ledger import CRASHED_STATUS, Ledger, LedgerError, build_manifest, write_results_files
from metdrive_sumo.evaluation.results import read_results
from metdrive_sumo.evaluation.runner import RouteJob
from metdrive_sumo.evaluation.scoring import INFRACTION_KEYS, RouteRecord, route_scores
from metdrive_sumo.evaluation.suite import (
    TRAFFIC_SEED_RULE, crashed_lines, random_route_jobs, suite_jobs, summary_rows,
)

ROUTES = [RouteJob(net="town02", seed=seed, route_id=f"town02-{i}", index=i, route_length_m=150.0, traffic="light")
          for i, seed in enumerate((1, 3))]


def manifest(repetitions: int = 1, agent: AgentSpec = AgentSpec("expert")) -> dict:
    jobs = suite_jobs(ROUTES, lambda route: "town02", repetitions)
    return build_manifest("unit", jobs, agent, repetitions, TRAFFIC_SEED_RULE, infra_retries=2)


def record_for(ledger: Ledger, job_id: str, rc: float = 100.0) -> RouteRecord:
    route = ledger.jobs[job_id].route
    return RouteRecord(index=route.index, route_id=route.route_id, status="Completed", scores=route_scores(rc, {}),
                       infractions={key: () for key in INFRACTION_KEYS}, duration_game_s=30.0,
                       duration_system_s=1.0, route_length_m=200.0)


def test_the_first_result_wins_and_stale_or_unknown_attempts_are_rejected(tmp_path: Path) -> None:
    ledger = Ledger.start(tmp_path, manifest())
    first, second = ledger.pending()
    a1 = ledger.claim(first.id, "host:1")
    a2 = ledger.claim(first.id, "host:2")  # the same job handed out twice (e.g. a lease that looked lost)
    assert a1 != a2
    assert ledger.finish(first.id, a2, record_for(ledger, first.id, rc=50.0))
    assert not ledger.finish(first.id, a1, record_for(ledger, first.id, rc=100.0))  # duplicate: the first won
    assert not ledger.finish(first.id, a2, record_for(ledger, first.id))  # the same result twice
    b1 = ledger.claim(second.id, "host:3")
    assert ledger.fail(second.id, b1, "worker killed by SIGKILL")
    assert not ledger.finish(second.id, b1, record_for(ledger, second.id))  # a stale attempt
    assert not ledger.fail(second.id, b1, "again")
    assert not ledger.finish(second.id, "made-up attempt", record_for(ledger, second.id))
    assert not ledger.finish(second.id, a2, record_for(ledger, second.id))  # another job's attempt
    with pytest.raises(LedgerError, match="not pending"):
        ledger.claim(first.id, "host:4")
    ledger.close()
    reopened = Ledger.open(tmp_path)
    assert reopened.results[first.id].record.scores.score_route == 50.0
    assert [job.id for job in reopened.pending()] == [second.id]
    assert reopened.infra_failures(second.id) == 1
    lines = (tmp_path / "ledger.jsonl").read_text().splitlines()
    assert [json.loads(line)["kind"] for line in lines] == ["claim", "claim", "result", "claim", "infra_failure"]
    assert json.loads(lines[2])["attempt"] == a2 and json.loads(lines[2])["job"] == first.id


def test_past_the_retry_budget_a_job_is_recorded_as_crashed_and_listed_apart(tmp_path: Path) -> None:
    ledger = Ledger.start(tmp_path, manifest())
    crashing, fine = ledger.pending()
    for attempt in range(3):  # the first try and 2 retries
        assert crashing.id not in ledger.results
        ledger.fail(crashing.id, ledger.claim(crashing.id, "host:1"), "worker killed by SIGSEGV")
    result = ledger.results[crashing.id]
    assert result.crashed and result.record.status == CRASHED_STATUS and result.record.scores.score_composed == 0
    log = [json.loads(line) for line in (tmp_path / "ledger.jsonl").read_text().splitlines()]
    assert [e["kind"] for e in log] == ["claim", "infra_failure"] * 2 + ["claim", "result"]
    assert log[-1]["crashed"] and log[-1]["reason"] == "worker killed by SIGSEGV"  # one entry: nothing half-done
    assert not ledger.fail(crashing.id, result.attempt, "again")
    ledger.finish(fine.id, ledger.claim(fine.id, "host:2"), record_for(ledger, fine.id))
    (row,) = summary_rows(ledger)
    assert row[:3] == ("town02", "2", "50.0") and row[-1] == "1"
    assert crashed_lines(ledger) == [f"{crashing.id}: {CRASHED_STATUS} after 3 attempts"]
    ledger.close()
    assert Ledger.open(tmp_path).results[crashing.id].crashed


def test_a_torn_last_line_is_dropped_and_a_corrupt_middle_line_refused(tmp_path: Path) -> None:
    ledger = Ledger.start(tmp_path, manifest())
    job = ledger.pending()[0]
    ledger.finish(job.id, ledger.claim(job.id, "host:1"), record_for(ledger, job.id))
    ledger.close()
    path = tmp_path / "ledger.jsonl"
    whole = path.read_bytes()
    path.write_bytes(whole + b'{"kind": "claim", "job": "town02/town02-1/r')  # killed while writing
    reopened = Ledger.open(tmp_path)
    assert list(reopened.results) == [job.id]
    other = reopened.pending()[0]
    reopened.claim(other.id, "host:2")
    reopened.close()
    lines = path.read_text().splitlines()
    assert len(lines) == 3 and json.loads(lines[-1])["job"] == other.id  # the torn text is gone
    path.write_bytes(whole.replace(b'"kind":"claim"', b'"kind":"claim', 1))
    with pytest.raises(LedgerError, match="ledger.jsonl:1: not a JSON line"):
        Ledger.open(tmp_path)


def test_an_existing_run_is_never_overwritten_and_resumed_only_with_its_own_manifest(tmp_path: Path) -> None:
    Ledger.start(tmp_path, manifest()).close()
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir() if p.is_file()}
    with pytest.raises(LedgerError, match="already holds results .*--resume"):
        Ledger.start(tmp_path, manifest())
    with pytest.raises(LedgerError, match=r"different manifest \(agent.name: \"expert\" then, \"metdrive\" now\)"):
        Ledger.start(tmp_path, manifest(agent=AgentSpec("metdrive")), resume=True)
    with pytest.raises(LedgerError, match=r"suite.repetitions: 1 then, 2 now"):
        Ledger.start(tmp_path, manifest(repetitions=2), resume=True)
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir() if p.is_file()} == before
    Ledger.start(tmp_path, manifest(), resume=True).close()  # the same manifest, made again: resumes
    with pytest.raises(LedgerError, match="no run to resume"):
        Ledger.start(tmp_path / "empty", manifest(), resume=True)


def test_repetitions_index_the_records_as_the_leaderboard_and_keep_the_first_seed(tmp_path: Path) -> None:
    jobs = suite_jobs(ROUTES, lambda route: "town02", repetitions=3)
    assert [(job.route.route_id, job.repetition, job.route.index) for job in jobs] == [
        ("town02-0", 0, 0), ("town02-0", 1, 1), ("town02-0", 2, 2),
        ("town02-1", 0, 3), ("town02-1", 1, 4), ("town02-1", 2, 5)]
    assert [job.route.world_seed for job in jobs if job.repetition == 0] == [1, 3]  # as without repetitions
    assert len({job.route.world_seed for job in jobs}) == 6
    assert suite_jobs(ROUTES, lambda route: "town02", repetitions=3) == jobs  # the same seeds every time
    assert [job.route for job in suite_jobs(ROUTES, lambda route: "town02")] == \
        [RouteJob(**{**vars(route), "traffic_seed": route.seed}) for route in ROUTES]
    ledger = Ledger.start(tmp_path, manifest(repetitions=3))
    for job in ledger.pending()[:4]:
        ledger.finish(job.id, ledger.claim(job.id, "host:1"), record_for(ledger, job.id))
    (path,) = write_results_files(ledger).values()
    results = read_results(path)
    assert results.total_routes == 6 and [r.index for r in results.records] == [0, 1, 2, 3]
    assert json.loads(path.read_text())["entry_status"] == "Started"


@pytest.mark.parametrize("call, message", [
    (lambda: suite_jobs([ROUTES[0], ROUTES[0]], lambda route: "g"), "route id 'town02-0' appears twice"),
    (lambda: suite_jobs(ROUTES, lambda route: "g", repetitions=0), "at least 1 repetition"),
    (lambda: random_route_jobs(["town02"], 0, 150.0, "light", 0), "at least 1 route per net"),
    (lambda: random_route_jobs(["town02", "town02"], 1, 150.0, "light", 0), "net town02 is given 2 times"),
    (lambda: random_route_jobs(["a/x.net.xml", "b/x.net.xml"], 1, 150.0, "light", 0), "same label 'x'"),
    (lambda: random_route_jobs(["town02"], 2, 150.0, "light", 2**31 - 1), "seed 2147483648 is outside"),
    (lambda: RouteJob(net="town02", seed=-1), "seed -1 is outside what SUMO takes"),
])
def test_suites_that_cannot_run_are_refused(call, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        call()
