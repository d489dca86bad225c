"""Files that are whole or absent: written through a temporary file beside them, then renamed over them."""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import IO, Any


@contextlib.contextmanager
def atomic_write(path: str | Path, mode: str = "wb", encoding: str | None = None) -> Iterator[IO[Any]]:
    """Open a temporary file in ``path``'s folder (made if missing) for writing; when the block ends
    without an error it is flushed to disk, made world-readable (0o644) and renamed over ``path``.
    On an error (or Ctrl-C) the temporary file is removed and ``path`` is left as it was."""
    if mode not in ("wb", "w"):
        raise ValueError(f"atomic_write writes a whole file: mode 'w' or 'wb', got {mode!r}")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(handle, mode, encoding=encoding if mode == "w" else None) as file:
            yield file
            file.flush()
            os.fsync(file.fileno())
        os.chmod(temporary, 0o644)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def write_text_atomic(path: str | Path, text: str) -> None:
    """``path`` holds ``text`` (UTF-8), written atomically."""
    with atomic_write(path, "w", encoding="utf-8") as file:
        file.write(text)


def copy_atomic(source: str | Path, path: str | Path) -> None:
    """``path`` becomes a copy of ``source``, written atomically."""
    with open(source, "rb") as original, atomic_write(path) as file:
        shutil.copyfileobj(original, file)
