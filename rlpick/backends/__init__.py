"""The backend registry: the one place that names every backend ``rlpick run`` can use.

A catalog entry names its backend by key (``run: [{runner: sb3}]``); the catalog checks the
key against ``BACKENDS``. This module imports nothing but the standard library:
``get(key)`` imports the backend's light package (``rlpick.backends.<key>``, which exports
``BACKEND``), and that package imports its heavy modules only when a run starts.

Adding a backend is one line in ``BACKENDS`` (and, when it adds top-level commands, their
names in ``COMMANDS``); see docs/architecture.md.
"""

from __future__ import annotations

import importlib
from collections.abc import Iterator
from functools import cache
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from rlpick.backends.api import Backend

#: Backend key -> the package whose ``BACKEND`` implements it.
BACKENDS: dict[str, str] = {
    "exact": "rlpick.backends.exact",
    "bandit": "rlpick.backends.bandit",
    "tabular": "rlpick.backends.tabular",
    "sb3": "rlpick.backends.sb3",
    "rllib": "rlpick.backends.rllib",
    "tianshou": "rlpick.backends.tianshou",
    "imitation": "rlpick.backends.imitation",
    "marl": "rlpick.backends.marl",
    "mbrl": "rlpick.backends.mbrl",
    "dreamer": "rlpick.backends.dreamer",
}

#: Top-level ``rlpick`` commands that backends add -> the backends that add to them (a
#: command with a group, such as ``export rllib``, is listed under its group). The CLI
#: reads this to mount them without importing a backend; a test checks it against every
#: ``BACKEND.commands``.
COMMANDS: dict[str, tuple[str, ...]] = {
    "eval": ("sb3",),
    "export": ("rllib",),
}


@cache
def get(key: str) -> Backend:
    """The backend registered as ``key``; a UsageError listing the keys when unknown."""
    module = BACKENDS.get(key)
    if module is None:
        from rlpick.errors import UsageError

        raise UsageError(f"unknown runner {key!r}; known runners: {', '.join(BACKENDS)}")
    backend: Backend = importlib.import_module(module).BACKEND
    return backend


def all_backends() -> Iterator[Backend]:
    """Every registered backend, in registry order."""
    return (get(key) for key in BACKENDS)
