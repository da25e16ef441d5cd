"""Matplotlib, imported lazily and headless: every PNG rlpick writes goes through here."""

from __future__ import annotations

from pathlib import Path
from typing import Any


def pyplot() -> Any:
    """``matplotlib.pyplot`` on the non-interactive Agg backend (no display needed)."""
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def save(fig: Any, path: Path) -> Path:
    if fig.get_layout_engine() is None:  # a figure may bring its own (constrained)
        fig.tight_layout()
    fig.savefig(path, dpi=120)
    pyplot().close(fig)
    return path
