"""MBPO in the SB3 backend: SAC trained on real and imagined transitions (Janner et al. 2019).

MBPO is SB3's own SAC with two additions, neither a fork of SAC: a replay buffer whose
batches mix real transitions with model-generated ones in a set ratio, and a callback that
refits a probabilistic dynamics ensemble (:mod:`rlpick.mbrl.ensemble`) every
``model_train_freq`` env steps and fills the model buffer with short rollouts branched from
real states. So the run folder, presets, evaluation, early stop, Ctrl-C saving and ``rlpick
eval`` are the SB3 backend's. This module plans the model part of a run (light); the buffer
and the callback are in :mod:`rlpick.backends.sb3.model_training`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from rlpick.backends.sb3 import algorithms as algos
from rlpick.backends.sb3.hyperparams import Layer, split_keys
from rlpick.errors import RlpickError, UsageError
from rlpick.mbrl.sources import Source, reward_source, termination_source

if TYPE_CHECKING:
    from rlpick.backends.api import RunRequest

#: Run-block and ``-p`` keys of the model part (not SAC's constructor arguments), with the
#: value MBPO's paper and code use (Janner et al. 2019, appendix C; the authors' default
#: config) and what each means.
MODEL_KEYS: dict[str, tuple[Any, str]] = {
    "model_train_freq": (250, "env steps between refits of the dynamics ensemble"),
    "rollout_batch_size": (100_000, "model rollouts branched from real states at each refit"),
    "rollout_schedule": (
        [20, 100, 1, 15],
        "[min_epoch, max_epoch, min_length, max_length]: the rollout length grows linearly "
        "from min_length to max_length between these epochs",
    ),
    "epoch_length": (1000, "env steps per epoch of rollout_schedule"),
    "model_retain_epochs": (1, "epochs of model rollouts the model buffer keeps"),
    "real_ratio": (0.05, "share of real transitions in each SAC batch"),
    "ensemble_size": (7, "members of the dynamics ensemble"),
    "elites": (5, "members used for rollouts: the best on held-out data"),
    "model_hidden": (200, "units per hidden layer of each member"),
    "model_layers": (4, "hidden layers of each member"),
    "model_lr": (1.0e-3, "learning rate of the dynamics ensemble"),
}
PAPER = "MBPO paper (Janner et al. 2019, appendix C)"
MODEL_FILE = "dynamics_model.pt"
TERMINATION_FILE = "termination_model.pt"


@dataclass(frozen=True)
class ModelPlan:
    """The model part of an MBPO run: its settings (each with a source), where imagined
    rewards and terminations come from, and the model-free run to draw beside it."""

    values: dict[str, Any]
    sources: dict[str, str]
    reward: Source
    termination: Source
    env_id: str | None
    baseline: Any = None  # the Plan of the model-free run drawn beside this one
    notes: tuple[str, ...] = field(default=())

    def __getitem__(self, key: str) -> Any:
        return self.values[key]

    @property
    def model_capacity(self) -> int:
        """Model-buffer rows: the largest rollout yield of ``model_retain_epochs`` epochs."""
        refits = max(1, math.ceil(self["epoch_length"] / self["model_train_freq"]))
        longest = max(self["rollout_schedule"][2], self["rollout_schedule"][3])
        return int(self["rollout_batch_size"] * longest * refits * self["model_retain_epochs"])

    def to_json(self) -> dict[str, Any]:
        return {
            "settings": {
                k: {"value": v, "source": self.sources[k]} for k, v in self.values.items()
            },
            "reward": self.reward.to_json(),
            "termination": self.termination.to_json(),
        }


def check_model_value(key: str, value: Any, where: str) -> Any:
    """``value`` of the model key ``key`` (from ``where``), checked; a UsageError if bad."""

    def fail(expected: str) -> UsageError:
        return UsageError(f"{key} (from {where}) must be {expected}, got {value!r}")

    if key == "rollout_schedule":
        if (
            not isinstance(value, Sequence)
            or isinstance(value, str)
            or len(value) != 4
            or not all(isinstance(v, int) and not isinstance(v, bool) for v in value)
        ):
            raise fail("[min_epoch, max_epoch, min_length, max_length], four whole numbers")
        if value[0] < 0 or value[1] < value[0] or min(value[2], value[3]) < 1:
            raise fail("epochs 0 <= min_epoch <= max_epoch and lengths >= 1")
        return list(value)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise fail("a number")
    if key in ("real_ratio",):
        if not 0 < value <= 1:
            raise fail("in (0, 1]")
        return float(value)
    if key == "model_lr":
        if value <= 0:
            raise fail("> 0")
        return float(value)
    if value != int(value) or value < 1:
        raise fail("a whole number >= 1")
    return int(value)


def default_eval_freq(budget: int) -> int:
    """Ten evaluations per run, at least 100 steps apart: model-based runs are short, and
    their point is the curve over the first few thousand steps."""
    return min(budget, max(100, budget // 10))


def plan_model(
    algorithm: algos.Sb3Algorithm,
    request: RunRequest,
    env_id: str | None,
    layers: Sequence[Layer],
) -> tuple[ModelPlan | None, list[Layer]]:
    """Check MBPO's model settings and take them out of the hyperparameter layers."""
    if not algorithm.model_based:
        for name in ("reward", "termination"):
            if request.option(name) is not None:
                raise UsageError(
                    f"--{name} applies to the model-based algorithms (mbpo, pets), "
                    f"not to {algorithm.id}",
                    hint=f"for example: rlpick run mbpo Pendulum-v1 --{name} known",
                )
        return None, list(layers)  # a model key in -p stays and is refused as unknown
    stripped, found = split_keys(layers, MODEL_KEYS)
    values = {k: default for k, (default, _) in MODEL_KEYS.items()}
    sources = dict.fromkeys(MODEL_KEYS, PAPER)
    for key, (value, where) in found.items():
        values[key] = check_model_value(key, value, where)
        sources[key] = where
    if values["elites"] > values["ensemble_size"]:
        raise UsageError(
            f"elites ({values['elites']}, from {sources['elites']}) cannot exceed ensemble_size "
            f"({values['ensemble_size']}, from {sources['ensemble_size']})",
            hint="for example -p ensemble_size=7 -p elites=5",
        )
    reward = reward_source(request.option("reward"), env_id, default="learned")
    termination = termination_source(request.option("termination"), env_id)
    notes = [f"imagined rewards: {reward.text}", f"imagined terminations: {termination.text}"]
    plan = ModelPlan(values, sources, reward, termination, env_id, notes=tuple(notes))
    if plan.model_capacity > 20_000_000:
        raise UsageError(
            f"the model buffer would hold {plan.model_capacity:,} transitions "
            "(rollout_batch_size x longest rollout x refits per epoch x model_retain_epochs)",
            hint="lower rollout_batch_size or the schedule's max_length with -p",
        )
    return plan, stripped


def check_model_config(config: Mapping[str, Any]) -> None:
    """What MBPO cannot combine with: observation normalisation (the model and the policy
    would see different observations) and several envs."""
    if config.get("normalize") not in (False, None):
        raise RlpickError(
            "mbpo does not run with normalize: its dynamics model normalises its own inputs, "
            "and model rollouts start from the raw observations in the replay buffer",
            hint="drop normalize (-p normalize=false)",
        )


# -- the baseline ---------------------------------------------------------------------------
def model_free_baselines(action_kind: str) -> list[str]:
    """Off-policy model-free SB3 algorithms for these actions: what ``--baseline`` can be."""
    return [
        a.id
        for a in algos.ALGORITHMS.values()
        if not a.on_policy
        and not a.model_based
        and not a.goal_relabelling
        and a.supports(action_kind)
    ]


def check_baseline(name: str, action_kind: str) -> str:
    chosen = name.strip().lower().replace("-", "_")
    fitting = model_free_baselines(action_kind)
    if chosen not in fitting:
        raise UsageError(
            f"--baseline {name}: the baseline of a model-based run must be a model-free "
            f"off-policy algorithm for {action_kind.replace('_', '-')} actions",
            hint="choose one of: " + ", ".join(fitting),
        )
    return chosen
