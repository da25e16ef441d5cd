"""Helpers every backend shares, written once: seeds, torch threads, envelope fields.

Run folders are ``rlpick.runs``; plots ``rlpick.plots``; the result envelope and
``versions()`` ``rlpick.backends.envelope``; progress goes through the run's reporter.
"""

from __future__ import annotations

import secrets
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

#: Seeds are drawn below this, so every library (numpy, torch, Ray, gymnasium) takes them.
SEED_BOUND = 2**31 - 1


def draw_seed() -> int:
    """A fresh random seed for a run the user gave none for (it is saved with the run)."""
    return secrets.randbelow(SEED_BOUND)


@contextmanager
def torch_threads(threads: int | None) -> Iterator[int | None]:
    """Run the block with torch using ``threads`` threads (None: leave torch's default)."""
    if threads is None:
        yield None
        return
    import torch

    before = torch.get_num_threads()
    torch.set_num_threads(threads)
    try:
        yield threads
    finally:
        torch.set_num_threads(before)


class EnvelopeFromPlan:
    """The envelope's ``algorithm``, ``target`` and ``seed`` read from ``self.plan`` (which
    has ``algorithm``, ``target.text`` and ``seed``) and ``versions`` from
    ``self.found_versions``: a result class mixes this in for ``result_envelope``."""

    plan: Any
    found_versions: dict[str, str]

    @property
    def algorithm(self) -> str:
        return str(self.plan.algorithm)

    @property
    def target(self) -> str:
        return str(self.plan.target.text)

    @property
    def seed(self) -> int:
        return int(self.plan.seed)

    @property
    def versions(self) -> dict[str, str]:
        return self.found_versions


class EvaluationsMixin:
    """``best_eval`` and ``last_eval`` of a result's ``evaluations`` (points with ``mean``)."""

    evaluations: tuple[Any, ...]

    @property
    def best_eval(self) -> Any:
        return max(self.evaluations, key=lambda p: p.mean, default=None)

    @property
    def last_eval(self) -> Any:
        return self.evaluations[-1] if self.evaluations else None


class TrainingBar:
    """A bar over a run's env steps that shows the latest evaluation and one more line of
    news (the model's loss, the updates made), records the evaluations, and says when one
    reached the reward threshold (an early stop). Redrawn at most ten times a second.

    ``reporter`` is the run's ``Reporter``; ``threshold`` None or ``early_stop`` False: never
    stop early.
    """

    def __init__(
        self,
        reporter: Any,
        title: str,
        budget: int,
        *,
        threshold: float | None,
        early_stop: bool,
    ) -> None:
        self._bar = reporter.progress(title, budget, unit="steps")
        self._budget = budget
        self._stop_at = threshold if early_stop else None
        self._eval = self._news = ""
        self._steps = 0
        self._next_draw = 0.0
        self.evaluations: list[Any] = []

    def _draw(self, steps: int, *, now: bool = False) -> None:
        import time

        self._steps = min(steps, self._budget)
        clock = time.monotonic()
        if now or clock >= self._next_draw:
            info = " · ".join(part for part in (self._eval, self._news) if part)
            self._bar.update(self._steps, info)
            self._next_draw = clock + 0.1

    def news(self, steps: int, text: str | None = None) -> None:
        """Progress to ``steps``, with ``text`` as the news when given."""
        if text is not None:
            self._news = text
        self._draw(steps)

    def evaluated(self, point: Any) -> bool:
        """Record an evaluation (``timesteps``, ``mean``, ``std``); True: stop early."""
        self.evaluations.append(point)
        self._eval = f"eval {point.mean:.1f} ± {point.std:.1f}"
        self._draw(point.timesteps, now=True)
        return self._stop_at is not None and point.mean >= self._stop_at

    def close(self, steps: int | None = None) -> None:
        self._draw(self._steps if steps is None else steps, now=True)
        self._bar.close()
