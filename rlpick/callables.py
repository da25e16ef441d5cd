"""A user's ``module:function``, imported and checked, for every flag that takes one
(``--cost``, ``--reward``, ``--termination``): one set of messages for all of them."""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Any

from rlpick.errors import UsageError


def load_callable(spec: str, *, flag: str, example: str, signature: str) -> Callable[..., Any]:
    """The callable that ``module:function`` names; a :class:`UsageError` when it is not one.

    ``flag`` names the option in the messages, ``example`` is a spec to show, and
    ``signature`` (``f(obs, act, next_obs) -> float``) says what the function must look like.
    """
    module_name, sep, attr = spec.partition(":")
    if not sep or not module_name or not attr:
        raise UsageError(
            f"{flag} {spec!r}: expected module:function",
            hint=f"for example {flag} {example} ({example.partition(':')[0]}.py on PYTHONPATH)",
        )
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise UsageError(
            f"{flag} {spec!r}: cannot import module {module_name!r}: {exc}",
            hint="make sure the module is on PYTHONPATH (run from its folder or pip install it)",
        ) from None
    fn = getattr(module, attr, None)
    if fn is None:
        raise UsageError(f"{flag} {spec!r}: module {module_name!r} has no attribute {attr!r}")
    if not callable(fn):
        raise UsageError(
            f"{flag} {spec!r}: {attr!r} is a {type(fn).__name__}, not a function",
            hint=f"it must be callable as {signature}",
        )
    return fn  # type: ignore[no-any-return]
