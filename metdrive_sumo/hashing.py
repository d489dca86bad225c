"""SHA-256 digests of files: checkpoints, recordings and nets, as run manifests and dataset manifests record them."""

from __future__ import annotations

import hashlib
from pathlib import Path

NETCONVERT_HEADER_START = b"<!-- generated on "  # netconvert's header comment: build time and input paths


def file_sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as stream:
        while block := stream.read(1 << 20):
            digest.update(block)
    return digest.hexdigest()


def net_sha256(path: Path) -> str:
    """SHA-256 of a net file without netconvert's header comment (when it starts with one), so that a
    net built in another checkout, on another machine or at another time hashes as the same net."""
    data = Path(path).read_bytes()
    start = data.find(NETCONVERT_HEADER_START, 0, 256)
    if start >= 0 and (end := data.find(b"-->", start)) >= 0:
        data = data[:start] + data[end + 3:]
    return hashlib.sha256(data).hexdigest()
