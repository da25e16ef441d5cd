"""Hyperparameters as layered data, each final value carrying its source.

Precedence, lowest first: the SB3 class's own default < the catalog entry's ``run.defaults``
< the env preset (``run.presets[<env>]``) < ``--hyperparam key=value`` < the dedicated
options (``--timesteps``, ``--n-envs``). Keys are the SB3 constructor's keyword arguments
plus a few run keys the Zoo also uses (``n_timesteps``, ``policy``, ``n_envs``,
``normalize``). A key nobody knows is an error that lists the valid ones.

Values stay plain YAML data until ``to_sb3`` turns the structured forms into SB3 objects:

* schedules: ``learning_rate: {schedule: linear, start: 1.0e-3, end: 0.0}`` (the Zoo's
  ``lin_0.001``), for ``learning_rate``, ``clip_range``, ``clip_range_vf``, ``delta_std``;
* ``policy_kwargs: {net_arch: [64, 64], activation_fn: relu, optimizer_class: rmsprop}``;
* ``action_noise: {type: normal, sigma: 0.1}`` (or ``ornstein_uhlenbeck``), sized to the env;
* ``train_freq: [1, episode]``; ``normalize: true`` or ``{norm_obs: true, norm_reward: false}``.

Nothing is evaluated as code.
"""

from __future__ import annotations

import difflib
import inspect
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from rlpick.errors import RlpickError, UsageError

#: Keys that are not constructor arguments, with what they mean.
RUN_KEYS: dict[str, str] = {
    "n_timesteps": "training budget in env steps",
    "policy": "SB3 policy name (MlpPolicy, MultiInputPolicy, MlpLstmPolicy, LinearPolicy, ...)",
    "n_envs": "parallel training envs",
    "normalize": "VecNormalize: true, or a mapping of its options",
}
#: Constructor arguments rlpick sets itself (or that have their own option).
NOT_HYPERPARAMETERS = frozenset(
    {"self", "policy", "env", "seed", "device", "verbose", "_init_setup_model"}
)
SCHEDULE_KEYS = frozenset({"learning_rate", "clip_range", "clip_range_vf", "delta_std"})
NORMALIZE_KEYS = frozenset({"norm_obs", "norm_reward", "clip_obs", "clip_reward", "epsilon"})
ACTIVATIONS = {
    "relu": "ReLU",
    "tanh": "Tanh",
    "elu": "ELU",
    "leaky_relu": "LeakyReLU",
    "gelu": "GELU",
    "silu": "SiLU",
    "selu": "SELU",
}
OPTIMIZERS = {"adam": "Adam", "adamw": "AdamW", "rmsprop": "RMSprop", "sgd": "SGD"}
NOISES = ("normal", "ornstein_uhlenbeck")

_NUMBER_TEXT = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)[eE][+-]?\d+$")

SB3_DEFAULT = "SB3 default"
CATALOG_DEFAULT = "catalog default"
CLI = "--hyperparam"
RLPICK = "rlpick"
#: Run keys' values when no layer gives one (SB3 has no default for them).
_RUN_DEFAULTS: dict[str, Any] = {
    "n_timesteps": 100_000,
    "policy": "MlpPolicy",
    "n_envs": 1,
    "normalize": False,
}


@dataclass(frozen=True)
class Layer:
    """One source of values; ``where`` names it in error messages."""

    source: str
    values: Mapping[str, Any]
    where: str
    user: bool = False


@dataclass(frozen=True)
class Setting:
    key: str
    value: Any
    source: str


@dataclass(frozen=True)
class Config:
    """The final configuration: every key once, with the layer it came from."""

    settings: tuple[Setting, ...]
    _index: dict[str, Setting] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_index", {s.key: s for s in self.settings})

    def __getitem__(self, key: str) -> Any:
        return self._index[key].value

    def __contains__(self, key: object) -> bool:
        return key in self._index

    def source(self, key: str) -> str:
        return self._index[key].source

    def values(self) -> dict[str, Any]:
        return {s.key: s.value for s in self.settings}

    def chosen(self) -> dict[str, Any]:
        """Values that differ in origin from SB3's defaults: what ``config.yml`` holds."""
        return {s.key: s.value for s in self.settings if s.source != SB3_DEFAULT}

    def constructor_kwargs(self) -> dict[str, Any]:
        return {s.key: s.value for s in self.settings if s.key not in RUN_KEYS}

    def with_value(self, key: str, value: Any, source: str) -> Config:
        """A copy with ``key`` set (appended when new); sources other than ours stay."""
        settings = [s for s in self.settings if s.key != key]
        settings.append(Setting(key, value, source))
        return Config(tuple(sorted(settings, key=lambda s: s.key)))


def split_keys(
    layers: Sequence[Layer], keys: Iterable[str]
) -> tuple[list[Layer], dict[str, tuple[Any, str]]]:
    """The layers without ``keys`` (a part of the run that is not the SB3 class's, such as
    safety or MBPO's model), and those keys' values with the layer they came from."""
    keys = frozenset(keys)
    stripped, found = [], {}
    for layer in layers:
        found.update(
            {k: (v, layer.where or layer.source) for k, v in layer.values.items() if k in keys}
        )
        stripped.append(
            replace(layer, values={k: v for k, v in layer.values.items() if k not in keys})
        )
    return stripped, found


def constructor_defaults(cls: Any) -> dict[str, Any]:
    """The SB3 class's keyword arguments and their defaults (what 'SB3 default' means)."""
    params = inspect.signature(cls.__init__).parameters
    return {
        name: (None if p.default is inspect.Parameter.empty else p.default)
        for name, p in params.items()
        if name not in NOT_HYPERPARAMETERS
        and p.kind in (inspect.Parameter.POSITIONAL_OR_KEYWORD, inspect.Parameter.KEYWORD_ONLY)
    }


def _unknown_text(key: str, names: Sequence[str], class_name: str, where: str = "") -> str:
    close = difflib.get_close_matches(key, names, n=3, cutoff=0.6)
    message = f"unknown hyperparameter {key!r} for {class_name}"
    if where:
        message += f" (from {where})"
    if close:
        message += "; did you mean " + ", ".join(repr(c) for c in close) + "?"
    return message


def _unknown_key(key: str, valid: Iterable[str], layer: Layer, class_name: str) -> RlpickError:
    names = sorted(valid)
    message = _unknown_text(key, names, class_name, layer.where)
    hint = "valid hyperparameters: " + ", ".join(names)
    return UsageError(message, hint=hint) if layer.user else RlpickError(message, hint=hint)


def check_values(
    values: Mapping[str, Any], valid: Iterable[str], class_name: str
) -> list[tuple[str, str]]:
    """(key, problem) for every value a run would refuse: unknown names and malformed
    structured values (schedules, policy_kwargs, ...), checked without SB3."""
    names = sorted(valid)
    found = []
    for key, value in values.items():
        if key not in names:
            found.append((key, _unknown_text(key, names, class_name)))
            continue
        try:
            _checked(key, value, _DATA)
        except RlpickError as exc:
            found.append((key, exc.message))
    return found


def resolve(
    cls: Any,
    layers: Sequence[Layer],
    *,
    class_name: str,
    fixed: Mapping[str, Any] | None = None,
    elsewhere: Iterable[str] = (),
) -> Config:
    """Merge the layers over the class's defaults; ``fixed`` keys are rlpick's and locked.
    ``elsewhere``: keys another part of the run takes (MBPO's model), offered as
    corrections for a misspelt key."""
    fixed = dict(fixed or {})
    defaults = constructor_defaults(cls)
    valid = (set(defaults) | set(RUN_KEYS)) - set(fixed)
    merged: dict[str, Setting] = {k: Setting(k, v, SB3_DEFAULT) for k, v in defaults.items()}
    merged.update({k: Setting(k, v, RLPICK) for k, v in _RUN_DEFAULTS.items()})
    for layer in layers:
        for key, value in layer.values.items():
            if key in fixed:
                raise _fail(layer, f"{key} is set by rlpick for this run and cannot be changed")
            if key not in valid:
                raise _unknown_key(key, valid | set(elsewhere), layer, class_name)
            merged[key] = Setting(key, _checked(key, value, layer), layer.source)
    merged.update({k: Setting(k, v, RLPICK) for k, v in fixed.items()})
    return Config(tuple(merged[k] for k in sorted(merged)))


#: The layer of values checked as data (a catalog run block), outside any run.
_DATA = Layer(CATALOG_DEFAULT, {}, "")


def _fail(layer: Layer, message: str) -> RlpickError:
    text = f"{message} (from {layer.where})" if layer.where else message
    return UsageError(text) if layer.user else RlpickError(text)


def _positive_int(key: str, value: Any, layer: Layer) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or value != int(value):
        raise _fail(layer, f"{key} must be a whole number, got {value!r}")
    if value < 1:
        raise _fail(layer, f"{key} must be at least 1, got {value!r}")
    return int(value)


def _checked(key: str, value: Any, layer: Layer) -> Any:
    """Shape checks for the structured forms; SB3 checks the rest when the model is built."""
    if isinstance(value, str) and _NUMBER_TEXT.match(value):
        raise _fail(
            layer,
            f"{key}: {value!r} was read as text, not a number (PyYAML needs a signed "
            f"exponent or a dot: write {float(value):g} or 1.0e+5)",
        )
    if key in ("n_timesteps", "n_envs"):
        return _positive_int(key, value, layer)
    if key == "policy" and not isinstance(value, str):
        raise _fail(layer, f"policy must be a policy name such as MlpPolicy, got {value!r}")
    if key == "normalize":
        if isinstance(value, Mapping):
            stray = sorted(set(value) - NORMALIZE_KEYS)
            if stray:
                raise _fail(
                    layer,
                    f"normalize has unknown options {stray}; valid: {sorted(NORMALIZE_KEYS)}",
                )
            return dict(value)
        if not isinstance(value, bool):
            raise _fail(layer, f"normalize must be true, false or a mapping, got {value!r}")
    if key in SCHEDULE_KEYS and isinstance(value, Mapping):
        _check_schedule(key, value, layer)
    if key == "policy_kwargs" and value is not None:
        if not isinstance(value, Mapping):
            raise _fail(layer, f"policy_kwargs must be a mapping, got {value!r}")
        _check_names(value, "activation_fn", ACTIVATIONS, layer)
        _check_names(value, "optimizer_class", OPTIMIZERS, layer)
        return dict(value)
    if key == "action_noise" and value is not None:
        if not isinstance(value, Mapping) or value.get("type") not in NOISES:
            raise _fail(
                layer,
                f"action_noise must look like {{type: normal, sigma: 0.1}} "
                f"(type one of {', '.join(NOISES)}), got {value!r}",
            )
        if not isinstance(value.get("sigma"), (int, float)) or isinstance(value["sigma"], bool):
            raise _fail(layer, f"action_noise needs a numeric sigma, got {value!r}")
    if key == "train_freq" and isinstance(value, (list, tuple)):
        if len(value) != 2 or not isinstance(value[0], int) or value[1] not in ("step", "episode"):
            raise _fail(layer, f"train_freq must be N or [N, step|episode], got {value!r}")
        return [value[0], value[1]]
    return value


def _check_schedule(key: str, value: Mapping[str, Any], layer: Layer) -> None:
    if value.get("schedule") != "linear" or set(value) - {"schedule", "start", "end"}:
        raise _fail(
            layer, f"{key} schedule must look like {{schedule: linear, start: 0.001, end: 0.0}}"
        )
    for part in ("start", "end"):
        number = value.get(part, 0.0)
        if isinstance(number, bool) or not isinstance(number, (int, float)):
            raise _fail(layer, f"{key} schedule {part} must be a number, got {number!r}")


def _check_names(
    value: Mapping[str, Any], key: str, names: Mapping[str, str], layer: Layer
) -> None:
    if key in value and value[key] not in names:
        raise _fail(
            layer,
            f"policy_kwargs.{key} must be one of {', '.join(names)}, got {value[key]!r}",
        )


# -- conversion into SB3 objects (imports torch / SB3) ---------------------------------
def to_sb3(config: Config, action_shape: tuple[int, ...] | None) -> dict[str, Any]:
    """Constructor kwargs with schedules, names and noise specs turned into SB3 objects."""
    kwargs = config.constructor_kwargs()
    for key in SCHEDULE_KEYS & set(kwargs):
        if isinstance(kwargs[key], Mapping):
            kwargs[key] = _schedule(kwargs[key])
    if isinstance(kwargs.get("policy_kwargs"), Mapping):
        kwargs["policy_kwargs"] = _policy_kwargs(kwargs["policy_kwargs"])
    if isinstance(kwargs.get("action_noise"), Mapping):
        kwargs["action_noise"] = _action_noise(kwargs["action_noise"], action_shape)
    if isinstance(kwargs.get("train_freq"), list):
        kwargs["train_freq"] = tuple(kwargs["train_freq"])
    return kwargs


def _schedule(spec: Mapping[str, Any]) -> Any:
    from stable_baselines3.common.utils import LinearSchedule

    return LinearSchedule(float(spec["start"]), float(spec.get("end", 0.0)), 1.0)


def _policy_kwargs(spec: Mapping[str, Any]) -> dict[str, Any]:
    import torch

    kwargs = dict(spec)
    if "activation_fn" in kwargs:
        kwargs["activation_fn"] = getattr(torch.nn, ACTIVATIONS[kwargs["activation_fn"]])
    if "optimizer_class" in kwargs:
        kwargs["optimizer_class"] = getattr(torch.optim, OPTIMIZERS[kwargs["optimizer_class"]])
    return kwargs


def _action_noise(spec: Mapping[str, Any], shape: tuple[int, ...] | None) -> Any:
    import numpy as np
    from stable_baselines3.common.noise import NormalActionNoise, OrnsteinUhlenbeckActionNoise

    if shape is None:
        raise RlpickError("action_noise needs a continuous (Box) action space")
    mean = np.zeros(shape, dtype=np.float64)
    sigma = float(spec["sigma"]) * np.ones(shape, dtype=np.float64)
    if spec["type"] == "normal":
        return NormalActionNoise(mean=mean, sigma=sigma)
    return OrnsteinUhlenbeckActionNoise(mean=mean, sigma=sigma)


def normalize_kwargs(config: Config) -> dict[str, Any] | None:
    """VecNormalize options (gamma copied from the agent, as the Zoo does), or None when off."""
    value = config["normalize"]
    if value is False:
        return None
    options: dict[str, Any] = dict(value) if isinstance(value, Mapping) else {}
    gamma = config.values().get("gamma")
    if isinstance(gamma, (int, float)) and not isinstance(gamma, bool):
        options.setdefault("gamma", float(gamma))
    return options
