"""``@frozen`` behaves like ``@dataclass(frozen=True)`` wherever rlpick relies on it."""

from __future__ import annotations

import copy
import dataclasses
import pickle

import pytest

from rlpick.records import frozen


@frozen
class Point:
    """A point."""

    x: int
    y: int = 0
    tags: tuple[str, ...] = ()
    cache: dict[str, int] = dataclasses.field(default_factory=dict, compare=False, repr=False)


@frozen(kw_only=True)
class Checked:
    low: int
    high: int
    width: int = dataclasses.field(init=False, default=0)

    def __post_init__(self) -> None:
        if self.low > self.high:
            raise ValueError("low above high")
        object.__setattr__(self, "width", self.high - self.low)


def test_init_positional_keyword_defaults_and_factories() -> None:
    p = Point(1, tags=("a",))
    assert (p.x, p.y, p.tags, p.cache) == (1, 0, ("a",), {})
    assert Point(1).cache is not Point(1).cache  # a fresh default per instance
    assert Point(x=2, y=3) == Point(2, 3)


@pytest.mark.parametrize(
    ("args", "kwargs", "message"),
    [
        ((), {}, "missing required arguments: x"),
        ((1, 2, (), {}, 5), {}, "takes 4 positional arguments but 5 were given"),
        ((1,), {"x": 2}, "multiple values for argument 'x'"),
        ((1,), {"z": 2}, "unexpected keyword argument 'z'"),
    ],
)
def test_init_rejects_what_a_dataclass_rejects(
    args: tuple[object, ...], kwargs: dict[str, object], message: str
) -> None:
    with pytest.raises(TypeError, match=message):
        Point(*args, **kwargs)


def test_kw_only_post_init_and_init_false_fields() -> None:
    c = Checked(low=1, high=4)
    assert c.width == 3
    with pytest.raises(TypeError, match="positional"):
        Checked(1, 4)  # type: ignore[call-arg]
    with pytest.raises(ValueError, match="low above high"):
        Checked(low=5, high=4)
    with pytest.raises(TypeError, match="unexpected keyword argument 'width'"):
        Checked(low=1, high=2, width=9)  # type: ignore[call-arg]


def test_read_only() -> None:
    p = Point(1)
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.x = 2  # type: ignore[misc]
    with pytest.raises(dataclasses.FrozenInstanceError):
        del p.x


def test_eq_hash_repr_follow_the_field_options() -> None:
    a, b = Point(1, 2), Point(1, 2)
    b.cache["k"] = 1  # compare=False: not part of equality or the hash
    assert a == b and hash(a) == hash(b) and len({a, b}) == 1
    assert a != Point(1, 3) and a != object()
    assert repr(a) == "Point(x=1, y=2, tags=())"
    assert Checked(low=1, high=2) == Checked(low=1, high=2)


def test_dataclass_helpers_pickle_and_copy() -> None:
    p = Point(1, 2, ("t",))
    assert dataclasses.is_dataclass(p)
    assert [f.name for f in dataclasses.fields(p)] == ["x", "y", "tags", "cache"]
    assert dataclasses.asdict(p) == {"x": 1, "y": 2, "tags": ("t",), "cache": {}}
    assert dataclasses.replace(p, y=5) == Point(1, 5, ("t",))
    assert dataclasses.replace(Checked(low=1, high=3), high=9).width == 8
    assert pickle.loads(pickle.dumps(p)) == p
    assert copy.deepcopy(p) == p and copy.copy(p) == p
    assert Point.__doc__ == "A point." and Checked.__doc__ == "Checked"
