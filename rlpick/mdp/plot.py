"""PNG views of a solution: a heat map of V with policy arrows for grid worlds, else V per state.

A finite-horizon solution (V with shape (T+1, S), pi with shape (T, S)) is drawn at a few
time steps side by side on one colour scale for grid worlds, and as (t, s) images otherwise.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from rlpick.mdp.model import FloatArray, IntArray, TabularMDP
from rlpick.plots import pyplot, save

_MARKS = {"hole": "H", "cliff": "C", "goal": "G", "wall": "#"}
#: Time steps drawn for a finite horizon on a grid world (evenly spaced, first and last).
_PANELS = 4


def plot_solution(mdp: TabularMDP, V: FloatArray, policy: IntArray, path: Path, title: str) -> Path:
    """Write the plot for V and policy: (S,) each, or (T+1, S) and (T, S) for a finite horizon."""
    plt = pyplot()
    timed = policy.ndim == 2
    if mdp.grid is not None:
        steps = _panel_steps(policy.shape[0]) if timed else [None]
        rows, cols = mdp.grid.shape
        fig, axes = plt.subplots(
            1,
            len(steps),
            figsize=(len(steps) * max(4.0, 0.6 * cols + 1.2) + 1.5, max(3.5, 0.6 * rows + 1.2)),
            squeeze=False,
            layout="constrained",
        )
        low, high = float(np.min(V)), float(np.max(V))
        for ax, t in zip(axes[0], steps, strict=True):
            image = _grid(
                ax, plt, mdp, V if t is None else V[t], policy if t is None else policy[t]
            )
            image.set_clim(low, high)
            if t is not None:
                left = policy.shape[0] - t
                ax.set_title(f"t = {t} ({left} step{'' if left == 1 else 's'} to go)", fontsize=9)
        fig.colorbar(image, ax=list(axes[0]), label="V(s)")
        fig.suptitle(title, fontsize=10)
    elif timed:
        fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
        shown = top.imshow(V[:-1], aspect="auto", cmap="viridis", interpolation="nearest")
        fig.colorbar(shown, ax=top, label="V_t(s)")
        top.set_ylabel("t")
        n = mdp.n_actions
        chosen = bottom.imshow(
            policy,
            aspect="auto",
            cmap=plt.get_cmap("tab10" if n <= 10 else "tab20", n),
            vmin=-0.5,
            vmax=n - 0.5,
            interpolation="nearest",
        )
        legend = fig.colorbar(chosen, ax=bottom, label="action", ticks=range(n))
        if mdp.action_names and n <= 20:
            legend.set_ticklabels(mdp.action_names)
        bottom.set_ylabel("t")
        bottom.set_xlabel("state")
        top.set_title(title, fontsize=10)
    else:
        fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
        states = np.arange(mdp.n_states)
        top.plot(states, V, lw=1)
        top.set_ylabel("V(s)")
        bottom.scatter(states, policy, s=4)
        bottom.set_ylabel("action")
        bottom.set_xlabel("state")
        if mdp.action_names and mdp.n_actions <= 12:
            bottom.set_yticks(range(mdp.n_actions), mdp.action_names)
        top.set_title(title, fontsize=10)
    return save(fig, path)


def _panel_steps(horizon: int) -> list[int]:
    return sorted({round(i * (horizon - 1) / (_PANELS - 1)) for i in range(_PANELS)})


def _grid(ax: Any, plt: Any, mdp: TabularMDP, V: FloatArray, policy: IntArray) -> Any:
    """One heat map of V with the policy's arrows and the grid's marked cells."""
    assert mdp.grid is not None
    grid = mdp.grid
    rows, cols = grid.shape
    image = ax.imshow(np.asarray(V[: rows * cols]).reshape(rows, cols), cmap="viridis")
    for s, kind in enumerate(grid.cells):
        r, c = divmod(s, cols)
        if kind in _MARKS:
            ax.add_patch(plt.Rectangle((c - 0.5, r - 0.5), 1, 1, color="black", alpha=0.55))
            ax.text(c, r, _MARKS[kind], ha="center", va="center", color="white", fontsize=11)
        else:
            label = grid.arrows[int(policy[s])] if int(policy[s]) < len(grid.arrows) else "?"
            if kind == "start":
                label = "S " + label
            ax.text(c, r, label, ha="center", va="center", color="white", fontsize=12)
    ax.set_xticks(range(cols))
    ax.set_yticks(range(rows))
    return image
