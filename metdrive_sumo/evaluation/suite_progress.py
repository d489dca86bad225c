"""The live view of a suite: a line per finished job and a bar with the ETA and the running mean DS."""

from __future__ import annotations

import time

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from metdrive_sumo.evaluation.ledger import Ledger
from metdrive_sumo.evaluation.scoring import RouteRecord


def record_line(name: str, record: RouteRecord) -> str:
    """One finished route: status, scores, infractions and how long it took."""
    s = record.scores
    infractions = ", ".join(f"{key} {len(texts)}" for key, texts in record.infractions.items() if texts) or "none"
    return (f"[bold]{name}: {record.status}[/]  DS {s.score_composed:.2f}  RC {s.score_route:.2f}  "
            f"IS {s.score_penalty:.3f}  infractions: {infractions}  "
            f"({record.duration_game_s:.0f} s simulated in {record.duration_system_s:.1f} s)")


class SuiteProgress:
    """Listens to a ledger (`Ledger.subscribe(progress.on_entry)`) while used as a context manager."""

    def __init__(self, ledger: Ledger, console: Console | None = None) -> None:
        self._ledger = ledger
        self._progress = Progress(TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(),
                                  TextColumn("mean DS {task.fields[mean_ds]}"), TimeElapsedColumn(),
                                  TextColumn("ETA {task.fields[eta]}"), console=console)
        self._done_before = len(ledger.results)
        self._task = self._progress.add_task(ledger.manifest["suite"]["name"], total=ledger.total,
                                             completed=self._done_before, mean_ds=self._mean_ds(), eta="-")
        self._started_s = time.monotonic()

    def __enter__(self) -> SuiteProgress:
        self._progress.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._progress.stop()

    def on_entry(self, entry: dict) -> None:
        console = self._progress.console
        if entry["kind"] == "infra_failure" or entry.get("crashed"):
            used, budget = self._ledger.infra_failures(entry["job"]), self._ledger.infra_retries + 1
            then = "no retries left: recorded as crashed" if entry.get("crashed") else "retrying"
            console.print(f"[red]{entry['attempt']}: {entry['reason']} (infrastructure failure {used} of {budget}); "
                          f"{then}")
        if entry["kind"] == "result":
            console.print(record_line(entry["job"], self._ledger.results[entry["job"]].record))
            done = len(self._ledger.results)
            finished_here = done - self._done_before
            left_s = (time.monotonic() - self._started_s) / finished_here * (self._ledger.total - done)
            self._progress.update(self._task, completed=done, mean_ds=self._mean_ds(), eta=_clock(left_s))

    def _mean_ds(self) -> str:
        results = self._ledger.results.values()
        return f"{sum(r.record.scores.score_composed for r in results) / len(results):.1f}" if results else "-"


def _clock(seconds: float) -> str:
    minutes, s = divmod(round(seconds), 60)
    return f"{minutes // 60}:{minutes % 60:02d}:{s:02d}"
