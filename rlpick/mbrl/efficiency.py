"""Sample efficiency of a model-based run beside a model-free one, from evaluation curves.

The comparison asks what the model bought in env steps: the target is the better return
*both* runs reached (the lower of their best evaluation means), and each run's figure is the
env steps of its first evaluation at or above it. Pure functions over (steps, mean) points.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any


def first_reaching(points: Sequence[tuple[int, float]], target: float) -> int | None:
    """Env steps of the first evaluation whose mean is >= ``target`` (None: never)."""
    return next((steps for steps, mean in points if mean >= target), None)


def compare(
    model: Sequence[tuple[int, float]], baseline: Sequence[tuple[int, float]]
) -> dict[str, Any] | None:
    """Steps each run needed to reach the return both reached, and their ratio."""
    if not model or not baseline:
        return None
    target = min(max(mean for _, mean in model), max(mean for _, mean in baseline))
    mine, theirs = first_reaching(model, target), first_reaching(baseline, target)
    return {
        "target_return": target,
        "steps": mine,
        "baseline_steps": theirs,
        "fewer_steps_factor": None if not mine or theirs is None else theirs / mine,
        # reached at the first evaluation: the factor is a lower bound (evaluations are apart)
        "at_first_evaluation": mine == model[0][0],
    }
