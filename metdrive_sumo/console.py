"""The one rich console the command line prints through, with whole lines in a terminal, a file or a pipe."""

from __future__ import annotations

import os

from rich.console import Console

LOG_WIDTH_COLUMNS = 200  # rich's 80 columns off a terminal would cut progress lines and tables


def make_console(**options: object) -> Console:
    """A rich Console that never wraps printed lines; off a terminal it lays out bars and tables at
    LOG_WIDTH_COLUMNS (or $COLUMNS when set) instead of 80."""
    console = Console(soft_wrap=True, **options)
    if not console.is_terminal and "COLUMNS" not in os.environ:
        console.width = LOG_WIDTH_COLUMNS
    return console
