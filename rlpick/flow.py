"""The question flow: which question comes next, given the answers so far. Pure, no I/O.

Questions are asked in file order; a question is asked when its ``when`` conditions hold
for the answers so far (an unanswered question counts as ``unsure``). Answers to questions
the flow would no longer ask (after going back and changing an earlier answer) are dropped
by ``prune``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Literal

from rlpick.catalog.questions import UNSURE, Question
from rlpick.records import frozen

__all__ = ["UNSURE", "Reply", "asked", "next_question", "parse_reply", "prune", "unmet"]


def next_question(questions: Sequence[Question], answers: Mapping[str, str]) -> Question | None:
    """The first question not yet answered whose conditions hold; None when the flow is done."""
    for question in questions:
        if question.id not in answers and question.asked(answers):
            return question
    return None


def asked(questions: Sequence[Question], answers: Mapping[str, str]) -> tuple[Question, ...]:
    """The questions the flow asks (or asked) for these answers, in order."""
    return tuple(q for q in questions if q.asked(answers))


def prune(questions: Sequence[Question], answers: Mapping[str, str]) -> dict[str, str]:
    """The answers whose questions the flow still asks, in question order."""
    kept: dict[str, str] = {}
    for question in questions:
        if question.id in answers and question.asked(kept):
            kept[question.id] = answers[question.id]
    return kept


def unmet(question: Question, answers: Mapping[str, str]) -> dict[str, tuple[str, ...]]:
    """The conditions of ``question`` that ``answers`` fail (empty when it would be asked)."""
    return {
        qid: values
        for qid, values in question.when.items()
        if answers.get(qid, UNSURE) not in values
    }


@frozen
class Reply:
    """What a line typed at a question means."""

    kind: Literal["answer", "back", "help", "invalid"]
    value: str | None = None
    message: str | None = None


_BACK = {"b", "back"}
_HELP = {"?", "h", "help"}


def parse_reply(question: Question, text: str) -> Reply:
    """A number (1-based, ``unsure`` last), a value or a label's first word; ``?``; ``b``.

    An empty line means ``unsure``.
    """
    raw = text.strip().lower()
    values = question.values
    if raw == "":
        return Reply("answer", UNSURE)
    if raw in _BACK:
        return Reply("back")
    if raw in _HELP:
        return Reply("help")
    if raw.isdigit():
        index = int(raw)
        if 1 <= index <= len(values):
            return Reply("answer", values[index - 1])
    key = raw.replace("-", "_").replace(" ", "_")
    if key in values:
        return Reply("answer", key)
    starts = [v for v in values if v.startswith(key)]
    if len(starts) == 1:
        return Reply("answer", starts[0])
    return Reply(
        "invalid",
        message=f"type a number from 1 to {len(values)} (or one of: {', '.join(values)}), "
        "? for help, b to go back",
    )
