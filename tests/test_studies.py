"""Light encounters on real SUMO: each verdict on a staged drive, and each injected fault as SUMO shows it.

One short route of town01 (seed 0: a straight crossing of r2c4), no background traffic. Scripted
drivers use the expert's steering and speed, with their own pedals where the script says.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable

import libsumo
import pytest

from metdrive_sumo.agents.expert import ExpertAgent
from metdrive_sumo.evaluation.runner import RouteJob, prepare
from metdrive_sumo.studies.encounters import read_encounters, verdict_counts, write_encounters
from metdrive_sumo.studies.staging import LightStage, StageSpec
from metdrive_sumo.studies.traffic_lights import (StudyError, StudyJob, Expectation, check_expectation,
                                                  run_study_job, staged_route_edges, study_jobs)
from metdrive_sumo.types import Control, Snapshot
from metdrive_sumo.world.sumo import SumoWorld, read_net
from metdrive_sumo.world.towns import resolve_net
from metdrive_sumo.world.traffic import population_for

STUDY = Path(__file__).resolve().parents[1] / "scenarios" / "traffic_lights.toml"
NET = read_net(resolve_net("town01"))
EDGES = staged_route_edges(NET, 0, "straight")
ROUTE = RouteJob(net="town01", seed=0, route_id="staged", edges=EDGES, traffic="empty")


def job(kind: str, **params) -> StudyJob:
    return StudyJob(ROUTE, kind, StageSpec(kind, **params), Expectation("test"))


@dataclass
class Scripted:
    """The expert, with pedals overridden by ``pedals(snapshot, state)`` where it returns a Control."""

    pedals: Callable[[Snapshot, dict], Control | None]
    name: str = "scripted"

    def reset(self, net, route) -> None:
        self.expert, self.state = ExpertAgent(), {}
        self.expert.reset(net, route)

    def act(self, snapshot: Snapshot) -> Control:
        control = self.expert.act(snapshot)
        override = self.pedals(snapshot, self.state)
        return control if override is None else replace(override, steer=control.steer)


def staged(study_job: StudyJob, agent):
    record, encounters = run_study_job(study_job, agent)
    [encounter] = [e for e in encounters if e.meta["staged"]]
    return record, encounter


def test_a_smooth_approach_on_green_is_correct_and_the_same_seed_stages_the_same_episode() -> None:
    record, encounter = staged(job("green"), ExpertAgent())
    assert record.status == "Completed" and set(encounter.state) <= set("gG")
    assert encounter.verdict().kind == "correct" and encounter.verdict().longest_stall_s == 0.0
    _, again = staged(job("green"), ExpertAgent())
    assert again.series == encounter.series and again.state == encounter.state


def test_a_stall_at_green_with_a_clear_way_is_flagged() -> None:
    def stall(snapshot: Snapshot, state: dict) -> Control | None:
        light = snapshot.ego_light
        if light is not None and 0 < light.distance_m < 8.0 and "stopped_s" not in state:
            if snapshot.ego.speed_mps < 0.05:
                state["stopped_s"] = snapshot.time_s
            return Control(brake=1.0)
        if "stopped_s" in state and snapshot.time_s - state["stopped_s"] < 5.0:
            return Control(brake=1.0)
        return None

    record, encounter = staged(job("green"), Scripted(stall))
    verdict = encounter.verdict()
    assert verdict.kind == "stalled_at_green" and 4.5 <= verdict.longest_stall_s <= 5.5, verdict
    assert record.status == "Completed"


def test_a_late_start_on_green_is_flagged() -> None:
    def slow_start(snapshot: Snapshot, state: dict) -> Control | None:
        if snapshot.ego_light is not None and snapshot.ego_light.state in "gG":
            state.setdefault("green_s", snapshot.time_s)
        if "green_s" in state and snapshot.time_s - state["green_s"] < 2.5:
            return Control(brake=1.0)
        return None

    _, encounter = staged(job("red_release", wait_s=1.0), Scripted(slow_start))
    verdict = encounter.verdict()
    assert verdict.kind == "late_start" and 2.4 <= verdict.departure_delay_s <= 2.8, verdict
    _, prompt = staged(job("red_release", wait_s=1.0), ExpertAgent())
    assert prompt.verdict().kind == "correct" and prompt.verdict().departure_delay_s < 1.0


def test_a_creep_through_red_is_ran_red_as_the_leaderboard_counts_it(tmp_path: Path) -> None:
    def creep(snapshot: Snapshot, state: dict) -> Control | None:
        if snapshot.ego.speed_mps < 0.05 and snapshot.ego_light is not None and snapshot.ego_light.distance_m < 5:
            state["creeping"] = True
        if state.get("creeping"):
            return Control(throttle=0.3) if snapshot.ego.speed_mps < 1.0 else Control()
        return None

    record, encounters = run_study_job(job("red_release", wait_s=1000.0), Scripted(creep))
    staged_light = [e for e in encounters if e.meta["staged"]]
    assert staged_light[0].verdict().kind == "ran_red" and set(staged_light[0].state) == {"r"}
    assert len(record.infractions["red_light"]) == verdict_counts(encounters)["ran_red"] == 1
    write_encounters(tmp_path / "encounters.jsonl", encounters)
    again = read_encounters(tmp_path / "encounters.jsonl")
    assert [e.verdict() for e in again] == [e.verdict() for e in encounters]


def test_stopping_on_yellow_and_crossing_on_yellow_are_never_red_light_infractions() -> None:
    record, encounter = staged(job("yellow", trigger_m=30.0), ExpertAgent())
    assert "y" in encounter.state and min(encounter.series["speed_mps"]) < 0.1  # it stopped for the yellow
    assert encounter.verdict().kind == "correct" and not record.infractions["red_light"]

    def hold_8_mps(snapshot: Snapshot, state: dict) -> Control:
        return Control(throttle=0.5) if snapshot.ego.speed_mps < 8.0 else Control(throttle=0.1)

    record, encounter = staged(job("yellow", trigger_m=22.0), Scripted(hold_8_mps))
    assert not record.infractions["red_light"] and encounter.verdict().kind == "late_on_amber"


def test_stop_and_go_on_the_approach_is_oscillating() -> None:
    def bang_bang(snapshot: Snapshot, state: dict) -> Control:
        return Control(throttle=1.0) if int(snapshot.time_s / 1.5) % 2 == 0 else Control(brake=0.4)

    _, encounter = staged(job("green"), Scripted(bang_bang))
    verdict = encounter.verdict()
    assert verdict.kind == "oscillating" and verdict.reversals >= 4, verdict


# ---------------------------------------------------------------- injected faults, as SUMO shows them


def light_readback(spec: StageSpec, seconds: float, brake_after_trigger: bool = True) -> tuple[LightStage, list]:
    """Drive the expert to the trigger, then stand for ``seconds``; the staged light's state each step."""
    context = prepare(ROUTE)
    stage, expert, states = LightStage(spec), ExpertAgent(), []
    with SumoWorld(context.net_path, context.net, context.route, population_for(context.net, "empty"), 0) as world:
        stage.on_start(ROUTE, world)
        expert.reset(context.net, context.route)
        snapshot, stop_s = world.snapshot, None
        while stop_s is None or snapshot.time_s < stop_s:
            triggered = stage.triggered
            control = Control(brake=1.0) if triggered and brake_after_trigger else expert.act(snapshot)
            snapshot = world.step(control)
            stage.on_step(snapshot, control, [])
            if triggered and stop_s is None:
                stop_s = snapshot.time_s + seconds
            states.append((snapshot.time_s, libsumo.trafficlight.getRedYellowGreenState(stage.tls),
                           libsumo.trafficlight.getProgram(stage.tls), libsumo.trafficlight.getNextSwitch(stage.tls)))
            if snapshot.time_s > 120:
                raise AssertionError("the trigger never fired")
    return stage, states


def own_letters(stage: LightStage, states: list) -> str:
    return "".join(state[stage.link] for _, state, _, _ in states)


def test_stuck_red_holds_red_across_phases() -> None:
    stage, states = light_readback(StageSpec("stuck_red"), 50.0)  # longer than the 45 s cycle
    assert set(own_letters(stage, states)) == {"r"} and {s for _, s, _, _ in states} == {stage.states[stage.phases.red]}
    assert {program for _, _, program, _ in states} == {"online"}


def test_stuck_green_holds_green_across_phases() -> None:
    stage, states = light_readback(StageSpec("stuck_green", trigger_m=40.0), 50.0)
    assert set(own_letters(stage, states)) <= set("gG") and len({s for _, s, _, _ in states}) == 1


def test_blackout_switches_the_program_off() -> None:
    stage, states = light_readback(StageSpec("blackout", trigger_m=40.0), 2.0)
    letters = own_letters(stage, states)
    assert letters[0] in "gG" and set(letters[-10:]) <= set("oO") and states[-1][2] == "off"


def test_flashing_amber_toggles_yellow_and_off() -> None:
    stage, states = light_readback(StageSpec("flashing_amber", trigger_m=40.0, flash_period_s=1.0), 4.0)
    tail = [state for _, state, _, _ in states[-80:]]  # the last 4 s
    assert {frozenset(state) for state in tail} == {frozenset("y"), frozenset("o")}
    switches = sum(a != b for a, b in zip(tail, tail[1:]))
    assert 7 <= switches <= 8  # every half second


def test_all_red_holds_then_the_program_resumes() -> None:
    stage, states = light_readback(StageSpec("all_red", trigger_m=40.0, hold_s=3.0), 12.0)
    start = next(i for i, (_, s, _, _) in enumerate(states) if set(s) == {"r"} and states[i][2] == "online")
    held = [t for t, s, program, _ in states if program == "online"]
    assert all(set(states[i][1]) == {"r"} for i in range(start, start + len(held)))
    assert held[-1] - held[0] == pytest.approx(3.0, abs=0.1)
    assert states[-1][2] == "0" and "G" in own_letters(stage, states[start + len(held):]).upper()


def test_a_phase_jump_goes_from_green_to_red_without_yellow() -> None:
    stage, states = light_readback(StageSpec("phase_jump", trigger_m=30.0), 2.0)
    letters = own_letters(stage, states).replace("G", "g")
    assert "gr" in letters and "y" not in letters


def test_a_phase_offset_stretches_the_running_phase() -> None:
    stage, states = light_readback(StageSpec("phase_offset", trigger_m=40.0, offset_s=10.0), 1.0)
    switches = [next_s for _, _, _, next_s in states]
    jumps = [b - a for a, b in zip(switches, switches[1:]) if b != a]
    assert any(jump == pytest.approx(10.0) for jump in jumps), jumps


def test_a_shortened_yellow_lasts_yellow_s() -> None:
    stage, states = light_readback(StageSpec("yellow", trigger_m=30.0, yellow_s=1.0), 3.0)
    letters = own_letters(stage, states)
    assert letters.count("y") in (20, 21) and "yr" in letters  # 1 s of 0.05 s steps (+1: SUMO switches a step on)


def test_red_runners_cross_on_red() -> None:
    context = prepare(ROUTE)
    spec = StageSpec("red_runners", wait_s=1.0)
    stage, expert = LightStage(spec), ExpertAgent()
    ran_red = set()
    with SumoWorld(context.net_path, context.net, context.route, population_for(context.net, "empty"), 0) as world:
        stage.on_start(ROUTE, world)
        expert.reset(context.net, context.route)
        snapshot = world.snapshot
        while snapshot.time_s < 60 and not ran_red:
            snapshot = world.step(Control(brake=1.0) if stage.released else expert.act(snapshot))
            stage.on_step(snapshot, Control(), [])
            state = libsumo.trafficlight.getRedYellowGreenState(stage.tls)
            for vid in (v for v in libsumo.vehicle.getIDList() if v.startswith("runner")):
                links = libsumo.trafficlight.getControlledLinks(stage.tls)
                lane = libsumo.vehicle.getLaneID(vid)
                if any(link and link[0][2] == lane and state[i] == "r" for i, link in enumerate(links)):
                    ran_red.add(vid)
    assert ran_red


def test_a_conflict_on_roads_without_sidewalks_stages_no_walk_and_drives_to_the_end(cli, tmp_path: Path) -> None:
    """town07's rural roads have no sidewalk; a staged walk across them segfaulted SUMO every time."""
    done = cli("collect", "--study", "traffic-lights", "--families", "turn-left-oncoming", "--nets", "town07",
               "--routes", "1", "--seed", "501", "--workers", "1", "--out", "data", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "turn-left-oncoming-town07-501.mcap: Completed" in done.stdout


# ---------------------------------------------------------------- the study file


def test_the_study_file_expands_into_jobs_of_every_family() -> None:
    jobs = study_jobs(STUDY)
    families = {j.family for j in jobs}
    assert len(families) >= 15 and {j.stage.kind for j in jobs} >= {"green", "yellow", "red_release", "queue",
                                                                      "conflict", "stuck_red", "blackout"}
    assert [j.route.index for j in jobs] == list(range(len(jobs)))
    assert len({j.route.route_id for j in jobs}) == len(jobs)
    dilemma = [j.stage.trigger_m for j in jobs if j.family == "dilemma-zone"]
    assert len(set(dilemma)) >= 4  # a range of distances


def test_a_bad_study_file_is_one_clear_error(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    family = '[[family]]\nname = "x"\ntowns = ["town01"]\nseeds = [0]\nexpect = "."\n'
    bad.write_text(family + 'stage = "green"\nspeed = 3\n')
    with pytest.raises(StudyError, match="unknown key 'speed'"):
        study_jobs(bad)
    bad.write_text(family + 'stage = "greenish"\n')
    with pytest.raises(StudyError, match="unknown stage 'greenish'"):
        study_jobs(bad)


def test_an_expectation_check_reports_what_differs() -> None:
    study_job = StudyJob(ROUTE, "stuck", StageSpec("green"), Expectation("never green", only_letters="r"))
    record, encounters = run_study_job(study_job, ExpertAgent())
    problems = check_expectation(study_job, record, encounters)
    assert len(problems) == 1 and "beyond r" in problems[0]
