"""Where a model-based run's imagined rewards and terminations come from, said in words.

``--reward`` is ``learned`` (the ensemble predicts it), ``known`` (rlpick's formula for a
standard env, :mod:`rlpick.mbrl.known`) or ``module:function``; ``--termination`` is
``known``, ``learned`` (a classifier), ``never`` or ``module:function``. Choosing is cheap
and imports nothing heavy; :func:`load` turns a choice into the torch function.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Literal

from rlpick.errors import UsageError

SourceKind = Literal["learned", "known", "function", "never"]
REWARD_CHOICES = ("learned", "known")
TERMINATION_CHOICES = ("known", "learned", "never")


@dataclass(frozen=True)
class Source:
    """One choice: its kind, the function it names (``module:function``) and what to say."""

    kind: SourceKind
    text: str
    spec: str = ""

    def to_json(self) -> dict[str, Any]:
        return {"kind": self.kind, "source": self.text}


def _known_ids() -> list[str]:
    from rlpick.mbrl.known import KNOWN

    return sorted(KNOWN)


def _known(env_id: str | None) -> Any:
    from rlpick.mbrl.known import KNOWN

    return KNOWN.get(env_id or "")


def _function(flag: str, choice: str, what: str) -> Source:
    module, sep, name = choice.partition(":")
    if not sep or not module or not name:
        raise UsageError(
            f"{flag} {choice!r}: expected one of {what} or module:function",
            hint=f"for example {flag} mypackage.model:{flag.removeprefix('--')}",
        )
    return Source("function", f"{choice} (given with {flag})", choice)


def reward_source(choice: str | None, env_id: str | None, *, default: str) -> Source:
    """The reward of imagined steps. ``default`` (``known`` or ``learned``) applies when the
    user chose nothing; a default of ``known`` falls back to ``learned`` for envs rlpick has
    no formula for, and says so."""
    known = _known(env_id)
    picked = choice or default
    if picked == "learned":
        how = "--reward" if choice else "default"
        return Source("learned", f"learned by the dynamics ensemble ({how})")
    if picked == "known":
        if known is not None:
            return Source("known", f"known: {known.source}")
        if choice:
            raise UsageError(
                f"--reward known: rlpick has no reward formula for {env_id}",
                hint="use --reward learned, or --reward module:function; rlpick knows: "
                + ", ".join(_known_ids()),
            )
        return Source(
            "learned", f"learned by the dynamics ensemble (rlpick has no formula for {env_id})"
        )
    return _function("--reward", picked, "learned, known")


def termination_source(choice: str | None, env_id: str | None, *, can_learn: bool = True) -> Source:
    """When imagined episodes end: the user's choice, else the env's known rule, else a
    learned classifier (``never``, with a warning, where the backend cannot learn one)."""
    known = _known(env_id)
    if choice is None:
        if known is not None:
            return Source("known", f"known: {_done_text(known, env_id)}")
        if can_learn:
            return Source("learned", f"learned by a classifier (rlpick has no rule for {env_id})")
        return Source(
            "never",
            f"never: rlpick has no rule for {env_id}; if it can end early, give --termination "
            "module:function",
        )
    if choice == "known":
        if known is None:
            raise UsageError(
                f"--termination known: rlpick has no termination rule for {env_id}",
                hint="use --termination learned, never or module:function; rlpick knows: "
                + ", ".join(_known_ids()),
            )
        return Source("known", f"known: {_done_text(known, env_id)}")
    if choice == "learned":
        if not can_learn:
            raise UsageError(
                "--termination learned: pets plans with a known rule, never, or "
                "module:function (mbpo can learn a classifier)",
                hint="give --termination never or --termination module:function",
            )
        return Source("learned", "learned by a classifier (--termination)")
    if choice == "never":
        return Source("never", "never: imagined episodes run to their horizon (--termination)")
    return _function("--termination", choice, "known, learned, never")


def load(
    source: Source, env_id: str | None, part: Literal["reward", "done"]
) -> Callable[..., Any] | None:
    """The torch function of a known or given source (``None`` for learned and never)."""
    if source.kind == "known":
        known = _known(env_id)
        return known.reward if part == "reward" else known.done  # type: ignore[no-any-return]
    if source.kind == "function":
        from rlpick.mbrl.known import load_function

        return load_function(source.spec)
    return None


def _done_text(known: Any, env_id: str | None) -> str:
    return f"rlpick's termination rule for {env_id} ({known.done.__name__})"
