"""A live progress bar for one route: sim time, speed, route completion, infractions."""

from __future__ import annotations

from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

from metdrive_sumo.evaluation.criteria import Infraction, RouteRecord
from metdrive_sumo.evaluation.runner import RouteJob
from metdrive_sumo.types import Control, Snapshot
from metdrive_sumo.world.sumo import SumoWorld


class ProgressBar:
    """Shows route completion as a bar; refreshes about four times a second of wall time."""

    def __init__(self, transient: bool = False) -> None:
        self._progress = Progress(
            TextColumn("[bold]{task.description}"), BarColumn(), TextColumn("{task.percentage:>5.1f}%"),
            TextColumn("{task.fields[status]}"), TimeElapsedColumn(), transient=transient,
        )
        self._infractions = 0

    def on_start(self, job: RouteJob, world: SumoWorld) -> None:
        self._route_points = len(world.route.points_xy_m)
        self._progress.start()
        self._task = self._progress.add_task(f"{job.net} route {job.route_id}", total=self._route_points - 1,
                                             status="")

    def on_step(self, snapshot: Snapshot, control: Control, infractions: list[Infraction]) -> None:
        self._infractions += len(infractions)
        for infraction in infractions:
            self._progress.console.print(f"[yellow]{snapshot.time_s:7.1f} s  {infraction.text}")
        status = (f"t={snapshot.time_s:6.1f} s  v={snapshot.ego.speed_mps * 3.6:5.1f} km/h  "
                  f"infractions={self._infractions}")
        self._progress.update(self._task, completed=snapshot.route_index, status=status)

    def on_end(self, record: RouteRecord) -> None:
        self._progress.update(self._task, completed=record.scores.score_route / 100 * (self._route_points - 1))
        self._progress.stop()
