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
