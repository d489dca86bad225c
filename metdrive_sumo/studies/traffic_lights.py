"""The traffic-light study: families of staged light encounters and faults, as plain jobs.

    jobs = study_jobs("scenarios/traffic_lights.toml")
    record, encounters = run_study_job(jobs[0], ExpertAgent())
    problems = check_expectation(jobs[0], record, encounters)

A study file lists ``[[family]]`` tables; each expands over its towns and seeds into one
:class:`StudyJob` each (a :class:`RouteJob` plus its :class:`StageSpec` and :class:`Expectation`).
The route of a job is a short one through a signalized junction (``staged_route_edges``): the
approach edge, at least ``MIN_APPROACH_M`` long, and the edge after the junction, chosen by seed.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from pathlib import Path

import numpy as np
import sumolib

from metdrive_sumo.errors import UserError
from metdrive_sumo.evaluation.runner import RouteJob, prepare, run_route
from metdrive_sumo.evaluation.scenario import read_toml
from metdrive_sumo.evaluation.scoring import RouteRecord
from metdrive_sumo.studies.encounters import Encounter, EncounterLog
from metdrive_sumo.studies.staging import LightStage, StageSpec
from metdrive_sumo.studies.verdicts import KINDS
from metdrive_sumo.world.sumo import read_net
from metdrive_sumo.world.towns import resolve_net
from metdrive_sumo.world.traffic import DENSITIES

MIN_APPROACH_M = 80.0
MAX_EXIT_M = 200.0
TURN_DIRECTIONS = {"straight": "s", "left": "lL", "right": "rR"}
COLLISION_KEYS = ("collisions_vehicle", "collisions_pedestrian", "collisions_layout")


class StudyError(UserError):
    """A study file that cannot be read."""


@dataclass(frozen=True)
class Expectation:
    """The expected behaviour at the staged light, in words and as checks."""

    text: str
    allowed: tuple[str, ...] = ("correct",)  # verdict kinds allowed at the staged light
    status: tuple[str, ...] = ()  # the route's leaderboard status is one of these (empty: any)
    letters: str = ""  # letters the staged light must show the ego's link during the approach
    only_letters: str = ""  # ... and no other letters ("" = any)
    collisions: bool = False  # whether a collision is acceptable


@dataclass(frozen=True)
class StudyJob:
    """One staged episode: plain, picklable data."""

    route: RouteJob
    family: str
    stage: StageSpec
    expect: Expectation


def staged_route_edges(net: sumolib.net.Net, seed: int, turn: str) -> tuple[str, str]:
    """(approach edge, exit edge) of a signalized junction crossed with ``turn``, chosen by ``seed``."""
    directions = TURN_DIRECTIONS[turn]
    candidates = []
    for tls in net.getTrafficLights():
        for from_lane, to_lane, _ in tls.getConnections():
            approach, exit_edge = from_lane.getEdge(), to_lane.getEdge()
            if (approach.getFunction() or exit_edge.getFunction() or not from_lane.allows("passenger")
                    or approach.getLength() < MIN_APPROACH_M or exit_edge.getLength() > MAX_EXIT_M):
                continue
            if any(c.getToLane() is to_lane and c.getDirection() in directions for c in from_lane.getOutgoing()):
                candidates.append((approach.getID(), exit_edge.getID()))
    candidates = sorted(set(candidates))
    if not candidates:
        raise StudyError(f"no signalized {turn} turn with a {MIN_APPROACH_M:.0f} m approach in this net")
    return candidates[int(np.random.default_rng(seed).integers(len(candidates)))]


_FAMILY_KEYS = {"name": str, "stage": str, "towns": list, "seeds": list, "turn": str, "traffic": str,
                "expect": str, "allowed": list, "status": list, "letters": str, "only_letters": str,
                "collisions": bool}
_STAGE_KEYS = {f.name: f.type for f in fields(StageSpec) if f.name != "kind"}


def episode_seeds(seeds: list[int], count: int) -> list[int]:
    """The family's seeds, then the integers after its largest: ``count`` of them."""
    more = max(seeds) + 1
    return [seeds[j] if j < len(seeds) else more + j - len(seeds) for j in range(count)]


def _check_family(family: dict, where: str) -> None:
    for key, value in family.items():
        if key not in _FAMILY_KEYS and key not in _STAGE_KEYS:
            raise StudyError(f"{where}: unknown key '{key}'")
        if key in _FAMILY_KEYS and not isinstance(value, _FAMILY_KEYS[key]):
            raise StudyError(f"{where}.{key}: wrong type {type(value).__name__}")
    for key in ("name", "stage", "towns", "seeds", "expect"):
        if key not in family:
            raise StudyError(f"{where}: missing key '{key}'")
    if not family["towns"] or not family["seeds"] or not all(isinstance(s, int) for s in family["seeds"]):
        raise StudyError(f"{where}: towns and seeds must be non-empty lists (seeds of integers)")
    turn, traffic = family.get("turn", "straight"), family.get("traffic", "light")
    if turn not in TURN_DIRECTIONS:
        raise StudyError(f"{where}.turn: unknown turn '{turn}' (known: {', '.join(TURN_DIRECTIONS)})")
    if traffic not in DENSITIES:
        raise StudyError(f"{where}.traffic: unknown density '{traffic}' (known: {', '.join(DENSITIES)})")
    unknown = [kind for kind in family.get("allowed", ()) if kind not in KINDS]
    if unknown:
        raise StudyError(f"{where}.allowed: unknown verdicts {unknown} (known: {', '.join(KINDS)})")


def _family_jobs(family: dict, where: str, nets: dict[str, sumolib.net.Net], episodes: int | None,
                 seed: int, towns: list[str] | None) -> list[StudyJob]:
    _check_family(family, where)
    turn, traffic = family.get("turn", "straight"), family.get("traffic", "light")
    expect = Expectation(family["expect"], tuple(family.get("allowed", ("correct",))), tuple(family.get("status", ())),
                         family.get("letters", ""), family.get("only_letters", ""), family.get("collisions", False))
    towns = towns or family["towns"]
    count = episodes or len(towns) * len(family["seeds"])
    seeds = episode_seeds(family["seeds"], -(-count // len(towns)))
    jobs = []
    for k in range(count):
        town, route_seed = towns[k % len(towns)], seed + seeds[k // len(towns)]
        params = {key: (value[k % len(value)] if isinstance(value, list) else value)
                  for key, value in family.items() if key in _STAGE_KEYS}
        try:
            stage = StageSpec(family["stage"], **params)
        except (TypeError, ValueError) as error:
            raise StudyError(f"{where}: {error}") from error
        if town not in nets:
            nets[town] = read_net(resolve_net(town))
        edges = staged_route_edges(nets[town], route_seed, turn)
        route_id = f"{family['name']}-{town}-{route_seed}"
        jobs.append(StudyJob(RouteJob(net=town, seed=route_seed, route_id=route_id, edges=edges, traffic=traffic),
                             family["name"], stage, expect))
    return jobs


def study_jobs(path: str | Path, episodes: int | None = None, seed: int = 0,
               families: list[str] | None = None, towns: list[str] | None = None) -> list[StudyJob]:
    """Every job of a study file (or of the named ``families``), numbered in file order.

    Episode k of a family drives town ``towns[k mod T]`` (the family's towns, or ``towns`` for all) with
    seed ``seed + seeds'[k div T]`` (seeds': the family's seeds, then the integers after its largest) and
    the k-th value of each list-valued stage parameter; ``episodes`` (default: towns x seeds) per family."""
    data = read_toml(path, StudyError, "study")
    found = data.get("family", [])
    if not found:
        raise StudyError(f"{path}: no [[family]] entries")
    names = [family.get("name") for family in found]
    unknown = [name for name in families or () if name not in names]
    if unknown:
        raise StudyError(f"{path}: no family {unknown[0]!r} (known: {', '.join(map(str, names))})")
    nets: dict[str, sumolib.net.Net] = {}
    jobs = [job for index, family in enumerate(found) if families is None or family.get("name") in families
            for job in _family_jobs(family, f"{path}: family[{index}]", nets, episodes, seed, towns)]
    return [StudyJob(RouteJob(**{**vars(job.route), "index": index}), job.family, job.stage, job.expect)
            for index, job in enumerate(jobs)]


def stage_payload(job: StudyJob) -> dict:
    """A study job's stage as a ledger job's JSON payload (`ledger.Job.stage`)."""
    return {"family": job.family, "stage": asdict(job.stage), "expect": asdict(job.expect)}


def from_payload(route: RouteJob, payload: dict) -> StudyJob:
    """The study job of a ledger job's route and stage payload."""
    expect = {key: tuple(value) if isinstance(value, list) else value for key, value in payload["expect"].items()}
    return StudyJob(route, payload["family"], StageSpec(**payload["stage"]), Expectation(**expect))


def annotate(encounters: list[Encounter], job: StudyJob, stage: LightStage, agent: object) -> None:
    """Mark each encounter with the study family, stage, agent, whether it is the staged light and the
    light actions."""
    for encounter in encounters:
        encounter.meta.update(family=job.family, stage=job.stage.kind, agent=getattr(agent, "name", ""),
                              staged=(encounter.tls_id, encounter.link_index) == (stage.tls, stage.link),
                              actions=stage.actions)


def run_study_job(job: StudyJob, agent, callbacks: list = ()) -> tuple[RouteRecord, list[Encounter]]:
    """Drive one staged episode; its encounters carry the family, stage, agent and the light actions."""
    context = prepare(job.route)
    stage, log = LightStage(job.stage), EncounterLog(agent)
    record = run_route(job.route, agent, [stage, log, *callbacks], context)
    annotate(log.encounters, job, stage, agent)
    return record, log.encounters


def check_expectation(job: StudyJob, record: RouteRecord, encounters: list[Encounter]) -> list[str]:
    """How the episode departs from the job's expectation (empty: as expected)."""
    expect, problems = job.expect, []
    staged = [e for e in encounters if e.meta.get("staged")]
    if not staged:
        return ["the ego never approached the staged light"]
    for encounter in staged:
        verdict = encounter.verdict()
        if not set(verdict.kinds) <= set(expect.allowed):
            problems.append(f"verdicts {list(verdict.kinds)} at {encounter.tls_id} beyond {list(expect.allowed)}")
        seen = set(encounter.state)
        if expect.letters and not set(expect.letters) <= seen:
            problems.append(f"the light showed {''.join(sorted(seen))}, not all of {expect.letters}")
        if expect.only_letters and not seen <= set(expect.only_letters):
            problems.append(f"the light showed {''.join(sorted(seen))}, beyond {expect.only_letters}")
    if expect.status and record.status not in expect.status:
        problems.append(f"status {record.status!r}, expected one of {list(expect.status)}")
    if record.infractions["red_light"] and "ran_red" not in expect.allowed:
        problems.append(f"red-light infractions: {list(record.infractions['red_light'])}")
    collisions = [text for key in COLLISION_KEYS for text in record.infractions[key]]
    if collisions and not expect.collisions:
        problems.append(f"collisions: {collisions}")
    return problems
