"""User-facing errors. The CLI turns each into a message on stderr and an exit code.

Exit codes (documented in the README): 0 ok, 1 error, 2 usage, 3 optional dependency
missing, 130 interrupted.
"""

from __future__ import annotations

from collections.abc import Sequence


class RlpickError(Exception):
    """Something the user can fix: the message says what was wrong, the hint what to do."""

    exit_code = 1

    def __init__(self, message: str, hint: str | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.hint = hint


class UsageError(RlpickError):
    """A bad option, answer or argument (exit 2, like Click's usage errors)."""

    exit_code = 2


class MissingDependencyError(RlpickError):
    """An optional extra is not installed (exit 3); the hint holds the install command."""

    exit_code = 3


class NotFoundError(RlpickError):
    """A name that matches nothing; carries close matches for did-you-mean."""

    def __init__(
        self, what: str, name: str, suggestions: Sequence[str] = (), hint: str | None = None
    ):
        message = f"unknown {what} {name!r}"
        if suggestions:
            message += "; did you mean " + ", ".join(repr(s) for s in suggestions) + "?"
        super().__init__(message, hint)
        self.name = name
        self.suggestions = tuple(suggestions)


class CatalogInvalid(RlpickError):
    """The catalog has problems; every one of them is listed."""

    def __init__(self, problems: Sequence[object]) -> None:
        lines = [str(p) for p in problems]
        noun = "problem" if len(lines) == 1 else "problems"
        super().__init__(
            f"the catalog has {len(lines)} {noun}:\n" + "\n".join(lines),
            hint="fix them, then check with `rlpick catalog validate`",
        )
        self.problems = tuple(problems)

    def __reduce__(self) -> tuple[type[CatalogInvalid], tuple[tuple[object, ...]]]:
        # across processes (benchmark and comparison workers) rebuild from the problems,
        # not from the message, which the default would pass as ``problems``
        return (type(self), (self.problems,))
