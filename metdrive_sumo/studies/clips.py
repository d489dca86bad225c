"""MCAP clips of light encounters: a time window of a recording, and a failing staged episode recorded again.

Failures are rare, and recording (rendering camera and LiDAR every policy step) costs more than the
drive itself, so a study drives without recording and drives each failing episode once more, seeded
as before, with the recorder on; the clip keeps the encounter's window of that recording.
"""

from __future__ import annotations

import os
from pathlib import Path

from mcap.reader import make_reader
from mcap.writer import CompressionType, Writer

from metdrive_sumo.agents.registry import AgentSpec, make_agent
from metdrive_sumo.studies.encounters import Encounter
from metdrive_sumo.studies.traffic_lights import StudyJob, run_study_job

MARGIN_S = 2.0  # a clip starts this long before the encounter and ends this long after it


def encounter_window_s(encounter: Encounter, margin_s: float = MARGIN_S) -> tuple[float, float]:
    times = encounter.series["time_s"]
    return max(0.0, times[0] - margin_s), times[-1] + margin_s


def cut_mcap(source: Path, target: Path, start_s: float, end_s: float, note: dict[str, str] | None = None) -> int:
    """Copy the messages of ``source`` logged in [start_s, end_s] (simulation time), its schemas,
    channels and metadata (and a ``clip`` metadata record: the window and ``note``) into ``target``,
    atomically; returns the number of messages."""
    target.parent.mkdir(parents=True, exist_ok=True)
    part = target.with_name(f".{target.name}.part")
    count = 0
    try:
        with open(source, "rb") as stream, open(part, "wb") as out:
            reader, writer = make_reader(stream), Writer(out, compression=CompressionType.ZSTD)
            writer.start(profile="", library="metdrive-sumo clip")
            summary = reader.get_summary()
            schema_ids = {sid: writer.register_schema(s.name, s.encoding, s.data) for sid, s in summary.schemas.items()}
            channel_ids = {cid: writer.register_channel(c.topic, c.message_encoding, schema_ids.get(c.schema_id, 0),
                                                        dict(c.metadata)) for cid, c in summary.channels.items()}
            for metadata in reader.iter_metadata():
                writer.add_metadata(metadata.name, dict(metadata.metadata))
            writer.add_metadata("clip", {"start_s": f"{start_s:.3f}", "end_s": f"{end_s:.3f}",
                                         "source": source.name, **(note or {})})
            for _, channel, message in reader.iter_messages(starting_at=round(start_s * 1e9),
                                                            ending_at=round(end_s * 1e9)):
                writer.add_message(channel_ids[channel.id], message.log_time, message.data, message.publish_time,
                                   message.sequence)
                count += 1
            writer.finish()
        os.replace(part, target)
    finally:
        part.unlink(missing_ok=True)
    return count


def record_failure_clip(job: StudyJob, agent: AgentSpec, target: Path, expected_kind: str) -> dict:
    """Drive ``job`` again with the recorder on and keep the staged encounter's window in ``target``.
    Returns what the clip holds: its window, the verdict seen again and whether it is the one expected."""
    from metdrive_sumo.data.recorder import Recorder

    if agent.name != "expert":
        from metdrive_sumo.model.inference import use_driving_threads

        use_driving_threads()
    driver = make_agent(agent)
    full = target.with_name(f".{target.stem}.full.mcap")
    try:
        with Recorder(full, driver) as recorder:
            record, encounters = run_study_job(job, driver, [recorder])
        staged = next((e for e in encounters if e.meta.get("staged")), None)
        if staged is None:
            start_s, end_s, kind = 0.0, record.duration_game_s, "no staged encounter"
        else:
            (start_s, end_s), kind = encounter_window_s(staged), staged.verdict().kind
        messages = cut_mcap(full, target, start_s, end_s, {"route_id": job.route.route_id, "verdict": kind,
                                                            "agent": agent.name, "family": job.family})
    finally:
        full.unlink(missing_ok=True)
    return {"clip": target.name, "start_s": round(start_s, 2), "end_s": round(end_s, 2), "messages": messages,
            "verdict_again": kind, "reproduced": kind == expected_kind, "status_again": record.status}
