"""Matplotlib, imported lazily and headless: every PNG rlpick writes goes through here."""

from __future__ import annotations

from collections.abc import Sequence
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


def learning_curve(
    path: Path,
    title: str,
    *,
    episodes: tuple[Sequence[int], Sequence[float]] = ((), ()),
    means: tuple[Sequence[int], Sequence[float]] = ((), ()),
    evaluations: Sequence[tuple[int, float, float]] = (),
    threshold: float | None = None,
    others: Sequence[tuple[str, Sequence[tuple[int, float, float]]]] = (),
    label: str = "evaluation (deterministic)",
) -> Path:
    """Episode return against env steps, the one learning-curve figure every backend draws.

    ``episodes``: (steps, return) of single training episodes, drawn as dots with a moving
    mean; ``means``: returns already averaged by the library (a line); ``evaluations``:
    (steps, mean, std) of separate evaluations (a line and a band), named ``label``;
    ``others``: (name, evaluations) of other runs on the same axes (a baseline);
    ``threshold``: the env's reward threshold (dashed).
    """
    import numpy as np

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4))
    steps, returns = episodes
    if returns:
        ax.plot(steps, returns, ".", color="0.75", markersize=3, label="training episodes")
        window = max(1, min(50, len(returns) // 10))
        if window > 1:
            smooth = np.convolve(returns, np.ones(window) / window, mode="valid")
            ax.plot(steps[window - 1 :], smooth, color="0.35", label=f"training, mean of {window}")
    if means[1]:
        ax.plot(*means, "o-", color="0.35", label="mean training-episode return")
    colours = iter(("tab:red", "tab:purple", "tab:orange", "tab:brown"))
    for name, points, colour in [(label, evaluations, "tab:blue")] + [
        (name, points, next(colours, "tab:gray")) for name, points in others
    ]:
        if not points:
            continue
        x, mean, std = (np.array(column, dtype=float) for column in zip(*points, strict=True))
        ax.plot(x, mean, "o-", color=colour, markersize=3, label=name)
        ax.fill_between(x, mean - std, mean + std, color=colour, alpha=0.15)
    if threshold is not None:
        ax.axhline(threshold, color="tab:green", linestyle="--", label="reward threshold")
    ax.set_xlabel("env steps")
    ax.set_ylabel("episode return")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="lower right", fontsize="small")
    return save(fig, path)


def line_plot(
    path: Path,
    title: str,
    *,
    x: Sequence[float],
    series: dict[str, Sequence[float]],
    xlabel: str,
    ylabel: str,
    log_y: bool = False,
) -> Path:
    """One or more lines over the same x (a model's loss per refit, say)."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for name, values in series.items():
        ax.plot(x, values, "o-", markersize=3, label=name)
    if log_y and all(v > 0 for values in series.values() for v in values):
        ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    return save(fig, path)
