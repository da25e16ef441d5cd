"""``@frozen``: a frozen dataclass that costs almost nothing to define.

The catalog, the rules and the recommender's results are frozen dataclasses, and every
command that reads the catalog defines them at start-up. On Python 3.11 ``@dataclass(
frozen=True)`` compiles six methods per class with ``exec``, about 1 ms a class: some
30 ms of a 200 ms start. ``@frozen`` lets ``dataclasses`` collect the fields (so
``fields()``, ``asdict()``, ``replace()`` and pydantic see an ordinary dataclass) and gives
every class the same ``__init__``, ``__repr__``, ``__eq__``, ``__hash__`` and read-only
``__setattr__``, written once below instead of compiled per class.

Use it like ``@dataclass(frozen=True)``: ``@frozen`` or ``@frozen(kw_only=True)``, with
``dataclasses.field`` for defaults, ``__post_init__`` for checks (assign derived fields with
``object.__setattr__``, as with any frozen dataclass). The types that are not on the
start-up path (runners, solvers) keep plain ``@dataclass``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, TypeVar, overload

if TYPE_CHECKING:
    from typing_extensions import dataclass_transform
else:

    def dataclass_transform(**_: Any) -> Callable[[Any], Any]:
        return lambda function: function


T = TypeVar("T", bound=type)
_MISSING = dataclasses.MISSING
_set = object.__setattr__


class _Spec:
    """What the shared methods need to know about one record class."""

    __slots__ = ("compare", "hashed", "init", "later", "name", "positional", "shown")

    def __init__(self, cls: type) -> None:
        fields = dataclasses.fields(cls)
        init = [f for f in fields if f.init]
        # dataclasses puts keyword-only fields after the positional ones.
        ordered = [f for f in init if not f.kw_only] + [f for f in init if f.kw_only]
        self.name = cls.__name__
        self.init = tuple((f.name, f.default, f.default_factory) for f in ordered)
        self.positional = sum(1 for f in init if not f.kw_only)
        self.later = tuple(
            (f.name, f.default, f.default_factory)
            for f in fields
            if not f.init and (f.default is not _MISSING or f.default_factory is not _MISSING)
        )
        self.compare = tuple(f.name for f in fields if f.compare)
        self.hashed = tuple(f.name for f in fields if (f.compare if f.hash is None else f.hash))
        self.shown = tuple(f.name for f in fields if f.repr)


def _value(default: Any, factory: Any) -> Any:
    return default if default is not _MISSING else factory()


def _init(self: Any, *args: Any, **kwargs: Any) -> None:
    spec: _Spec = type(self)._record_spec
    if len(args) > spec.positional:
        raise TypeError(
            f"{spec.name}() takes {spec.positional} positional arguments but {len(args)} were given"
        )
    for (name, _, _), value in zip(spec.init, args, strict=False):
        if name in kwargs:
            raise TypeError(f"{spec.name}() got multiple values for argument {name!r}")
        _set(self, name, value)
    used = 0
    missing = []
    for name, default, factory in spec.init[len(args) :]:
        if name in kwargs:
            _set(self, name, kwargs[name])
            used += 1
        elif default is _MISSING and factory is _MISSING:
            missing.append(name)
        else:
            _set(self, name, _value(default, factory))
    if used != len(kwargs):
        known = {name for name, _, _ in spec.init}
        unexpected = next(k for k in kwargs if k not in known)
        raise TypeError(f"{spec.name}() got an unexpected keyword argument {unexpected!r}")
    if missing:
        raise TypeError(f"{spec.name}() missing required arguments: {', '.join(missing)}")
    for name, default, factory in spec.later:
        _set(self, name, _value(default, factory))
    post_init = getattr(self, "__post_init__", None)
    if post_init is not None:
        post_init()


def _repr(self: Any) -> str:
    shown = ", ".join(f"{name}={getattr(self, name)!r}" for name in self._record_spec.shown)
    return f"{type(self).__qualname__}({shown})"


def _eq(self: Any, other: Any) -> Any:
    if other.__class__ is not self.__class__:
        return NotImplemented
    names = self._record_spec.compare
    return all(getattr(self, name) == getattr(other, name) for name in names)


def _hash(self: Any) -> int:
    return hash(tuple(getattr(self, name) for name in self._record_spec.hashed))


def _read_only(self: Any, name: str, *_: Any) -> None:
    raise dataclasses.FrozenInstanceError(f"cannot assign to field {name!r}")


_METHODS: dict[str, Callable[..., Any]] = {
    "__init__": _init,
    "__repr__": _repr,
    "__eq__": _eq,
    "__hash__": _hash,
    "__setattr__": _read_only,
    "__delattr__": _read_only,
}


def _make(cls: T, kw_only: bool) -> T:
    if not cls.__doc__:  # else dataclasses builds one with inspect.signature (slow)
        cls.__doc__ = cls.__name__
    dataclasses.dataclass(init=False, repr=False, eq=False, kw_only=kw_only)(cls)
    cls._record_spec = _Spec(cls)  # type: ignore[attr-defined]
    for name, method in _METHODS.items():
        if name not in cls.__dict__:
            setattr(cls, name, method)
    return cls


@overload
def frozen(cls: T, /) -> T: ...
@overload
def frozen(*, kw_only: bool = False) -> Callable[[T], T]: ...
@dataclass_transform(frozen_default=True, field_specifiers=(dataclasses.field,))
def frozen(cls: Any = None, /, *, kw_only: bool = False) -> Any:
    """Make ``cls`` a frozen dataclass with shared methods (see the module docstring)."""
    if cls is None:
        return lambda inner: _make(inner, kw_only)
    return _make(cls, kw_only)
