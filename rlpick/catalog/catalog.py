"""The loaded catalog: lookup by any name, filters, search and lineage. Pure, no I/O."""

from __future__ import annotations

import pickle
import re
from dataclasses import field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from rlpick.catalog.models import Algorithm, Family
from rlpick.errors import NotFoundError, RlpickError, UsageError
from rlpick.records import frozen

if TYPE_CHECKING:
    from rlpick.catalog.questions import Question
    from rlpick.catalog.rules import Rules


def normalise(name: str) -> str:
    """Fold case, spaces, hyphens and punctuation: 'Double-DQN' == 'double dqn' == 'double_dqn'."""
    return re.sub(r"[^a-z0-9+]+", "", name.lower())


_WORD = re.compile(r"[a-z0-9+]+")


@frozen
class SearchHit:
    algorithm: Algorithm
    score: float
    matched: tuple[str, ...]


class Flow:
    """The question flow and the recommender's rules, unpickled only when first used.

    The catalog cache stores them as an inner pickle, so that commands which never ask or
    recommend (``catalog list``) do not import and build the questions' and rules' types.
    """

    def __init__(self, questions: tuple[Question, ...] = (), rules: Rules | None = None) -> None:
        self._loaded: tuple[tuple[Question, ...], Rules | None] | None = (questions, rules)
        self._blob: bytes | None = None

    @classmethod
    def _from_blob(cls, blob: bytes) -> Flow:
        flow = cls.__new__(cls)
        flow._loaded, flow._blob = None, blob
        return flow

    def __reduce__(self) -> tuple[Any, tuple[bytes]]:
        blob = self._blob if self._blob is not None else pickle.dumps(self._loaded, protocol=5)
        return (Flow._from_blob, (blob,))

    def _get(self) -> tuple[tuple[Question, ...], Rules | None]:
        if self._loaded is None:
            assert self._blob is not None
            self._loaded = pickle.loads(self._blob)
        return self._loaded

    @property
    def questions(self) -> tuple[Question, ...]:
        return self._get()[0]

    @property
    def rules(self) -> Rules:
        rules = self._get()[1]
        if rules is None:
            from rlpick.catalog.rules import Rules

            return Rules()
        return rules


@frozen
class Catalog:
    root: Path
    families: tuple[Family, ...]
    algorithms: tuple[Algorithm, ...]
    #: The question flow (``questions.yaml``) and the recommender's rules (``rules.yaml``);
    #: empty for a catalog that has neither file.
    flow: Flow = field(default_factory=Flow, repr=False, compare=False)
    _by_id: dict[str, Algorithm] = field(init=False, repr=False, compare=False)
    _by_name: dict[str, str] = field(init=False, repr=False, compare=False)

    @property
    def questions(self) -> tuple[Question, ...]:
        return self.flow.questions

    def require_questions(self) -> tuple[Question, ...]:
        """The question flow; a RlpickError for a catalog without ``questions.yaml``."""
        if not self.questions:
            raise RlpickError(
                f"the catalog at {self.root} has no questions.yaml",
                hint="use the bundled catalog, or add questions.yaml and rules.yaml to yours",
            )
        return self.questions

    @property
    def rules(self) -> Rules:
        return self.flow.rules

    def __post_init__(self) -> None:
        by_id = {a.id: a for a in self.algorithms}
        by_name: dict[str, str] = {}
        for algorithm in self.algorithms:
            for name in algorithm.names:
                by_name.setdefault(normalise(name), algorithm.id)
        object.__setattr__(self, "_by_id", by_id)
        object.__setattr__(self, "_by_name", by_name)

    # -- lookup -----------------------------------------------------------------
    @property
    def ids(self) -> tuple[str, ...]:
        return tuple(self._by_id)

    def __contains__(self, algorithm_id: object) -> bool:
        return algorithm_id in self._by_id

    def __len__(self) -> int:
        return len(self.algorithms)

    def get(self, algorithm_id: str) -> Algorithm:
        return self._by_id[algorithm_id]

    def family(self, family_id: str) -> Family:
        for family in self.families:
            if family.id == family_id:
                return family
        raise NotFoundError("family", family_id, self.suggest_family(family_id))

    # -- the question flow ------------------------------------------------------
    def question(self, question_id: str) -> Question:
        """The question with this id; a UsageError listing the valid ids otherwise."""
        for question in self.questions:
            if question.id == question_id:
                return question
        import difflib

        close = difflib.get_close_matches(question_id, [q.id for q in self.questions], n=1)
        guess = f"; did you mean {close[0]!r}?" if close else ""
        raise UsageError(
            f"unknown question {question_id!r}{guess}",
            hint="valid question ids: " + ", ".join(q.id for q in self.questions),
        )

    def suggest_family(self, name: str) -> list[str]:
        import difflib

        return difflib.get_close_matches(name, [f.id for f in self.families], n=3, cutoff=0.5)

    def resolve(self, name: str) -> Algorithm:
        """Find an entry by id, name or alias, ignoring case and punctuation."""
        algorithm_id = self._by_name.get(normalise(name))
        if algorithm_id is None:
            raise NotFoundError(
                "algorithm",
                name,
                self.suggest(name),
                hint="`rlpick catalog search WORDS` searches names and descriptions",
            )
        return self._by_id[algorithm_id]

    def suggest(self, name: str, n: int = 3) -> list[str]:
        """Close matches (as ids) for a name that matched nothing."""
        import difflib  # only for names that matched nothing

        key = normalise(name)
        close = difflib.get_close_matches(key, list(self._by_name), n=n * 3, cutoff=0.6)
        ids: list[str] = []
        for match in close:
            algorithm_id = self._by_name[match]
            if algorithm_id not in ids:
                ids.append(algorithm_id)
        return ids[:n]

    # -- views ------------------------------------------------------------------
    def in_family(self, family_id: str) -> tuple[Algorithm, ...]:
        return tuple(a for a in self.algorithms if a.family == family_id)

    def improved_by(self, algorithm_id: str) -> tuple[Algorithm, ...]:
        """Entries that name ``algorithm_id`` with ``improves_on``: its descendants."""
        return tuple(a for a in self.algorithms if algorithm_id in a.related_ids("improves_on"))

    def search(self, query: str, limit: int = 20) -> list[SearchHit]:
        """Rank entries by how well ids, names, aliases, summaries and descriptions match."""
        phrase = " ".join(_WORD.findall(query.lower()))
        words = phrase.split()
        if not words:
            return []
        hits: list[SearchHit] = []
        for algorithm in self.algorithms:
            score, matched = _score(algorithm, phrase, words)
            if score > 0:
                hits.append(SearchHit(algorithm, score, matched))
        hits.sort(key=lambda h: (-h.score, h.algorithm.year, h.algorithm.id))
        return hits[:limit]


def _text_words(text: str) -> set[str]:
    return set(_WORD.findall(text.lower()))


def _score(algorithm: Algorithm, phrase: str, words: list[str]) -> tuple[float, tuple[str, ...]]:
    names = [" ".join(_WORD.findall(n.lower())) for n in algorithm.names]
    fields: list[tuple[str, float, list[str]]] = [
        ("name", 10.0, names),
        ("summary", 3.0, [algorithm.summary.lower()]),
        ("properties", 3.0, [f.replace("_", " ") for f in algorithm.properties.flags]),
        ("description", 1.5, [algorithm.description.lower()]),
    ]
    score = 0.0
    matched: list[str] = []
    seen: set[str] = set()  # every word of every field
    if phrase in names or normalise(phrase) in {normalise(n) for n in names}:
        score += 50.0
        matched.append("name")
    for label, weight, texts in fields:
        joined = " ".join(" ".join(_WORD.findall(t)) for t in texts)
        found = _text_words(joined)
        seen |= found
        present = [w for w in words if w in found]
        if not present:
            continue
        field_score = weight * len(present) / len(words)
        if len(words) > 1 and phrase in joined:
            field_score += 2 * weight
        score += field_score
        if label not in matched:
            matched.append(label)
    if score and not all(w in seen for w in words):
        score *= 0.5
    return score, tuple(matched)
