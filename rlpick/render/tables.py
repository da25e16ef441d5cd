"""The two-column "what: value" table that run summaries and reports share."""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from rich.markup import escape
from rich.table import Table


def summary_table(title: str, rows: Iterable[tuple[str, str]]) -> Table:
    """A borderless table titled ``title`` (escaped), one bold label and one value per row."""
    table = Table(title=escape(title), show_header=False, title_justify="left", show_edge=False)
    table.add_column("what", style="bold")
    table.add_column("value", overflow="fold")
    for what, value in rows:
        table.add_row(what, escape(value))
    return table


def eval_point_text(point: Any) -> str:
    """``mean ± std (N episodes, at T steps)`` of an evaluation point, ``-`` for none."""
    if point is None:
        return "-"
    return (
        f"{point.mean:.2f} ± {point.std:.2f} ({point.episodes} episodes, "
        f"at {point.timesteps:,} steps)"
    )
