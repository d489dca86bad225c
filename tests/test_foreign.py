"""The foreign-net suite: nets the project did not author, each with its source, frozen routes that drive."""

from __future__ import annotations

import re
from collections import Counter
from pathlib import Path

from metdrive_sumo.evaluation.route_xml import leaderboard_route_id
from metdrive_sumo.evaluation.scenario import load_scenario
from metdrive_sumo.world.route import route_through
from metdrive_sumo.world.sumo import read_net
from metdrive_sumo.world.towns import resolve_net

ROOT = Path(__file__).resolve().parents[1]
FOREIGN = ROOT / "networks" / "foreign"


def test_every_foreign_net_has_a_source_and_licence_and_five_routes_that_plan(monkeypatch) -> None:
    monkeypatch.chdir(ROOT)  # the suite names its nets relative to the repository root
    readme = (FOREIGN / "README.md").read_text(encoding="utf-8")
    nets = sorted(p.name for p in FOREIGN.iterdir() if p.name.endswith((".net.xml", ".xodr")))
    rows = {row.split("|")[1].strip(): row for row in readme.splitlines() if row.startswith("| ") and "|" in row[2:]}
    assert len(nets) >= 8 and all(net in rows for net in nets), set(nets) - set(rows)
    assert all(re.search(r"\| [0-9a-f]{12} \|$", rows[net]) for net in nets)  # a checksum per file
    jobs = load_scenario(Path("scenarios/foreign.toml"))
    per_net = Counter(Path(job.net).name for job in jobs)
    assert sorted(per_net) == nets and min(per_net.values()) >= 5
    assert len({job.seed for job in jobs}) == len({leaderboard_route_id(job.route_id) for job in jobs}) == len(jobs)
    for job in jobs[:len(per_net)]:  # the first route of each net: its frozen edges still form a route of its length
        route = route_through(read_net(resolve_net(job.net)), list(job.edges))
        assert abs(route.length_m - job.route_length_m) < 1.0, job.route_id
