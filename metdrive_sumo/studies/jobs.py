"""What a job process hangs on a run ledger's job: the light stage its payload asks for, and the encounter log.

Every job logs its light encounters (`JobEpisode.encounters_json`, sent with its record and written
by the executor beside the group's results file); a job with a stage payload
(`traffic_lights.stage_payload`) is also staged, as `traffic_lights.run_study_job` stages it.
"""

from __future__ import annotations

from metdrive_sumo.evaluation.ledger import Job
from metdrive_sumo.studies.encounters import EncounterLog
from metdrive_sumo.studies.staging import LightStage
from metdrive_sumo.studies.traffic_lights import annotate, from_payload


class JobEpisode:
    """The callbacks of one ledger job's episode; `bind` it to the agent once made."""

    def __init__(self, job: Job) -> None:
        self.job = job
        self.study = None if job.stage is None else from_payload(job.route, job.stage)
        self.stage = None if self.study is None else LightStage(self.study.stage)
        self.log = EncounterLog()

    @property
    def callbacks(self) -> list:
        return [self.log] if self.stage is None else [self.stage, self.log]

    def bind(self, agent: object) -> None:
        self.log.agent = agent

    def encounters_json(self) -> list[dict]:
        if self.study is not None and hasattr(self.stage, "tls"):  # the stage started
            annotate(self.log.encounters, self.study, self.stage, self.log.agent)
        return [encounter.to_json() for encounter in self.log.encounters]
