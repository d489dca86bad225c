"""A live progress bar for one route: sim time, speed, route completion, infractions."""

from __future__ import annotations

from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

from metdrive_sumo.console import make_console
from metdrive_sumo.evaluation.criteria import Infraction, RouteRecord
from metdrive_sumo.evaluation.runner import RouteJob
from metdrive_sumo.types import Control, Snapshot
from metdrive_sumo.world.route import route_lane_ids
from metdrive_sumo.world.sumo import SumoWorld


class ProgressBar:
    """Shows route completion as a bar; refreshes about four times a second of wall time.

    Its infraction count is the record's: the criteria's infractions, plus one outside-route-lanes
    entry from the first route progress made off the route lanes (as `RouteCriteria` accounts it)."""

    def __init__(self, transient: bool = False) -> None:
        self._progress = Progress(
            TextColumn("[bold]{task.description}"), BarColumn(), TextColumn("{task.percentage:>5.1f}%"),
            TextColumn("{task.fields[status]}"), TimeElapsedColumn(), transient=transient, console=make_console(),
        )

    @property
    def infraction_count(self) -> int:
        """Infractions so far, counted as the route's record counts them."""
        return self._infractions + self._outside_route_lanes

    def on_start(self, job: RouteJob, world: SumoWorld) -> None:
        self._route_points = len(world.route.points_xy_m)
        self._on_route_lanes = route_lane_ids(world.net, world.route)
        self._max_index, self._infractions, self._outside_route_lanes = 0, 0, 0
        self._progress.start()
        self._task = self._progress.add_task(f"{job.net} route {job.route_id}", total=self._route_points - 1,
                                             status="")

    def on_step(self, snapshot: Snapshot, control: Control, infractions: list[Infraction]) -> None:
        self._infractions += len(infractions)
        for infraction in infractions:
            self._progress.console.print(f"[yellow]{snapshot.time_s:7.1f} s  {infraction.text}")
        if snapshot.route_index > self._max_index:
            self._max_index = snapshot.route_index
            if not self._outside_route_lanes and snapshot.ego_lane_id not in self._on_route_lanes:
                self._outside_route_lanes = 1
                self._progress.console.print(f"[yellow]{snapshot.time_s:7.1f} s  Agent went outside its route lanes")
        status = (f"t={snapshot.time_s:6.1f} s  v={snapshot.ego.speed_mps * 3.6:5.1f} km/h  "
                  f"infractions={self.infraction_count}")
        self._progress.update(self._task, completed=snapshot.route_index, status=status)

    def on_end(self, record: RouteRecord) -> None:
        self._progress.update(self._task, completed=record.scores.score_route / 100 * (self._route_points - 1))
        self._progress.stop()
