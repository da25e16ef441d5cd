"""The question flow's schema: ``catalog/questions.yaml``, as frozen dataclasses.

Like ``rlpick.catalog.models`` these are plain dataclasses that pydantic validates when the
file is read (``extra="forbid"``: unknown keys are errors); a cached catalog never imports
pydantic. Every question also accepts ``unsure`` (no constraint); it is not listed in the
file, the flow adds it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import field
from typing import TYPE_CHECKING, Annotated, Any, ClassVar

from rlpick.catalog.models import STRICT, check_id
from rlpick.records import frozen

if TYPE_CHECKING:  # see rlpick.catalog.constraints
    import annotated_types as at

    from rlpick.catalog.constraints import Id, Text
    from rlpick.catalog.constraints import When as When
else:
    When = dict[str, tuple[str, ...]]

#: The answer every question accepts: "I don't know", which constrains nothing.
UNSURE = "unsure"

#: ``When``: conditions on earlier answers, question id -> the values for which it holds.
#: A question that was not asked (or not answered) counts as ``unsure``.


def holds(when: Mapping[str, tuple[str, ...]], answers: Mapping[str, str]) -> bool:
    """True when every condition holds; a missing answer counts as ``unsure``."""
    return all(answers.get(qid, UNSURE) in values for qid, values in when.items())


@frozen(kw_only=True)
class Choice:
    """One answer to a question, in the shared vocabulary (``continuous``, ``offline``)."""

    __pydantic_config__: ClassVar[dict[str, Any]] = STRICT
    value: Id
    label: Text
    help: Text

    def __post_init__(self) -> None:
        check_id(self.value, "value")
        if self.value == UNSURE:
            raise ValueError(f"{UNSURE!r} is added to every question; do not list it")


@frozen(kw_only=True)
class Question:
    """A question: asked when ``when`` holds for the answers so far."""

    __pydantic_config__: ClassVar[dict[str, Any]] = STRICT
    id: Id
    prompt: Text
    help: Text
    example: Text
    choices: Annotated[tuple[Choice, ...], at.MinLen(2)]
    unsure: Text = "Not sure: this answer constrains nothing."
    when: When = field(default_factory=dict)

    def __post_init__(self) -> None:
        check_id(self.id, "question id")
        seen: set[str] = set()
        for choice in self.choices:
            if choice.value in seen:
                raise ValueError(f"choice {choice.value!r} is listed twice")
            seen.add(choice.value)

    @property
    def values(self) -> tuple[str, ...]:
        """Every accepted answer, ``unsure`` last."""
        return (*(c.value for c in self.choices), UNSURE)

    def label(self, value: str) -> str:
        for choice in self.choices:
            if choice.value == value:
                return choice.label
        return "not sure" if value == UNSURE else value

    def asked(self, answers: Mapping[str, str]) -> bool:
        return holds(self.when, answers)

    def to_json(self) -> dict[str, Any]:
        """What ``rlpick questions --json`` prints for this question."""
        choices = [{"value": c.value, "label": c.label, "help": c.help} for c in self.choices]
        choices.append({"value": UNSURE, "label": "not sure", "help": self.unsure})
        return {
            "id": self.id,
            "prompt": self.prompt,
            "help": self.help,
            "example": self.example,
            "choices": choices,
            "values": list(self.values),
            "when": {qid: list(values) for qid, values in self.when.items()},
        }


@frozen(kw_only=True)
class QuestionsFile:
    __pydantic_config__: ClassVar[dict[str, Any]] = STRICT
    questions: Annotated[tuple[Question, ...], at.MinLen(1)]
