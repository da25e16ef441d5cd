"""A problem found in a catalog file, printed as ``file: location: message``."""

from __future__ import annotations

import os
from pathlib import Path

from rlpick.records import frozen


def display_path(path: Path) -> str:
    """``path`` relative to the working directory when it lies below it, else absolute."""
    try:
        relative = os.path.relpath(path)
    except ValueError:
        return str(path)
    return str(path) if relative.startswith("..") else relative


@frozen
class Problem:
    file: Path
    location: str
    message: str

    @property
    def display_file(self) -> str:
        return display_path(self.file)

    def __str__(self) -> str:
        where = f"{self.location}: " if self.location else ""
        return f"{self.display_file}: {where}{self.message}"
