"""The zenoh protocol of a distributed run: every key expression and payload, in one place.

Every key lives under ``metdrive/<run-id>/``; the run id is derived from the run manifest (the same
after ``--resume``), so messages of other runs never match. Payloads are JSON objects.

=====================================  ===========  ========================================================
key                                    primitive    payload
=====================================  ===========  ========================================================
``metdrive/<run>/run``                 queryable    reply ``{"run", "agent", "checkpoints_sha256",
                                       (coord.)     "source_sha256", "lease_s", "total", "done", "running"}``
``metdrive/<run>/claim``               queryable    query ``{"worker"}``; reply ``{"job", "attempt", "token",
                                       (coord.)     "checkpoints_sha256", "source_sha256", "lease_s"}``, or
                                                    ``{"wait": true}`` (all handed out) or ``{"done": true}``
``metdrive/<run>/renew``               queryable    query ``{"attempt"}``; reply ``{"ok": bool}`` (false: the
                                       (coord.)     attempt lost its lease or its job has a result)
``metdrive/<run>/result``              queryable    query ``{"job", "attempt", "record"}``; reply
                                       (coord.)     ``{"status": "accepted" | "rejected"}``
``metdrive/<run>/attempt/<token>``     liveliness   held by the worker while it runs the attempt
``metdrive/<run>/worker/<worker>``     liveliness   held by a worker while it is connected
``metdrive/<run>/live/<worker>/<job>`` put          ``{"job", "worker", "time_s", "wall_s", "x_m", "y_m",
                                                    "speed_mps", "route_m", "route_length_m", "progress_pct",
                                                    "score_pct", "infractions": {key: count}}`` at ``--live-hz``
=====================================  ===========  ========================================================

Frames of a job for ``watch --foxglove`` (`distributed.bridge`), with ``<f>`` standing for
``metdrive/<run>/frames/<worker>/<job>``:

===============  ===========  ==================================================================
key              primitive    payload
===============  ===========  ==================================================================
``<f>``          liveliness   held by a job process while its frames can be watched
``<f>/<topic>``  put          one message of the recording's channel ``/<topic>`` (`data.channels`:
                              protobuf or JSON bytes, as in the MCAP file), attachment: its log
                              time (ns, u64 little-endian); sent only while a subscriber matches,
                              a frame at most ``--frames-hz`` times a second, dropped under congestion
===============  ===========  ==================================================================

``<token>`` is the first 16 hex digits of the SHA-256 of the ledger attempt id; ``<worker>`` is
``host-pid``; ``<job>`` is the ledger job id (``GROUP/ROUTE_ID/repN``, several chunks).
"""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path

import zenoh

PREFIX = "metdrive"
DEFAULT_ENDPOINT = "tcp/127.0.0.1:7447"
QUERY_TIMEOUT_S = 3.0
CONNECT_RETRY = {"period_init_ms": 50, "period_max_ms": 500, "period_increase_factor": 2}  # zenoh's: 1 s to 4 s
_UNSAFE = re.compile(r"[^A-Za-z0-9_.\-/]")


def run_id(manifest: dict) -> str:
    """A run's id: from what the manifest fixes (suite, agent, code, creation time), stable across resumes."""
    fixed = {key: manifest.get(key) for key in ("suite", "agent", "checkpoints_sha256", "code", "created_utc")}
    return hashlib.sha256(json.dumps(fixed, sort_keys=True, default=str).encode()).hexdigest()[:12]


def key(run: str, *chunks: str) -> str:
    """``metdrive/<run>/<chunks...>``; in a chunk other than the wildcards ``*`` and ``**``, characters
    zenoh reserves (``* $ # ?``, spaces) are replaced."""
    return "/".join([PREFIX, run, *(chunk if chunk in ("*", "**") else _UNSAFE.sub("_", chunk).strip("/")
                                    for chunk in chunks)])


def run_of(key_expr: object) -> str:
    """The run id of a key under ``metdrive/<run>/``."""
    return str(key_expr).split("/")[1]


def frames_of(key_expr: object) -> tuple[str, str, str]:
    """(run, worker, job) of a job's frames token ``metdrive/<run>/frames/<worker>/<job>``."""
    _, run, _, worker, *job = str(key_expr).split("/")
    return run, worker, "/".join(job)


def attempt_token(attempt: str) -> str:
    return hashlib.sha256(attempt.encode()).hexdigest()[:16]


def encode(data: dict) -> bytes:
    return json.dumps(data, separators=(",", ":")).encode()


def decode(payload: zenoh.ZBytes | None) -> dict:
    return json.loads(bytes(payload)) if payload is not None else {}


def zenoh_config(*, listen: str | None = None, connect: str | None = None, config_file: Path | None = None,
                 connect_timeout_s: float | None = None) -> zenoh.Config:
    """The session configuration: a router listening on `listen` (the coordinator) or a client of
    `connect` (waiting for it `connect_timeout_s`, default: as long as it takes); multicast scouting off. A `config_file` (zenoh JSON5: TLS, access control, a zenohd
    router) is the base, the endpoints given on the command line override its own."""
    config = zenoh.Config.from_file(str(config_file)) if config_file else zenoh.Config()
    config.insert_json5("scouting/multicast/enabled", "false")
    if listen:
        config.insert_json5("mode", '"router"')
        config.insert_json5("listen/endpoints", json.dumps([listen]))
        config.insert_json5("scouting/delay", "0")  # without scouting, opening would wait 0.5 s for nothing
    if connect:
        config.insert_json5("mode", '"client"')
        config.insert_json5("connect/endpoints", json.dumps([connect]))
        timeout_ms = -1 if connect_timeout_s is None else int(connect_timeout_s * 1000)
        config.insert_json5("connect/timeout_ms", str(timeout_ms))  # wait for a router that is not up yet
        config.insert_json5("connect/retry", json.dumps(CONNECT_RETRY))
    return config


def query(session: zenoh.Session, key_expr: str, request: dict, timeout_s: float = QUERY_TIMEOUT_S) -> dict | None:
    """The first ok reply to a get, or None (no queryable answered in time)."""
    for reply in session.get(key_expr, payload=encode(request), timeout=timeout_s):
        if reply.ok is not None:
            return decode(reply.ok.payload)
    return None
