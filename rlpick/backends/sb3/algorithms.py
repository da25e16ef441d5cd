"""Which Stable-Baselines3 / sb3-contrib class runs each catalog id, and on which spaces.

The table is the runner's own truth about what it can do (SB3's algorithm table in
``docs/guide/algos.md``); the catalog describes algorithms, this says how they are run.
Importing this module is cheap: classes are imported by ``load_class``.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from typing import Any

from rlpick.errors import RlpickError, UsageError

#: Action-space kinds, named like the catalog vocabulary (plus SB3's MultiBinary).
SpaceKind = str
DISCRETE = "discrete"
CONTINUOUS = "continuous"
MULTI_DISCRETE = "multi_discrete"
MULTI_BINARY = "multi_binary"
_ALL = (DISCRETE, CONTINUOUS, MULTI_DISCRETE, MULTI_BINARY)


@dataclass(frozen=True)
class Sb3Algorithm:
    """How one catalog id is run: the class, the action spaces it takes, its kind."""

    id: str
    path: str
    action_spaces: tuple[SpaceKind, ...]
    on_policy: bool
    masking: bool = False
    recurrent: bool = False
    goal_relabelling: bool = False
    #: Safe RL: the Lagrange multiplier rule ("gradient" or "pid"); None = unconstrained.
    safety: str | None = None
    #: MBPO: trained on real and model-generated transitions (rlpick.backends.sb3.mbpo).
    model_based: bool = False

    @property
    def class_name(self) -> str:
        return self.path.rpartition(".")[2]

    def supports(self, kind: SpaceKind) -> bool:
        return kind in self.action_spaces


ALGORITHMS: dict[str, Sb3Algorithm] = {
    a.id: a
    for a in (
        Sb3Algorithm("ppo", "stable_baselines3.PPO", _ALL, on_policy=True),
        Sb3Algorithm("sac", "stable_baselines3.SAC", (CONTINUOUS,), on_policy=False),
        Sb3Algorithm("dqn", "stable_baselines3.DQN", (DISCRETE,), on_policy=False),
        Sb3Algorithm("a2c", "stable_baselines3.A2C", _ALL, on_policy=True),
        Sb3Algorithm("td3", "stable_baselines3.TD3", (CONTINUOUS,), on_policy=False),
        Sb3Algorithm("ddpg", "stable_baselines3.DDPG", (CONTINUOUS,), on_policy=False),
        Sb3Algorithm("tqc", "sb3_contrib.TQC", (CONTINUOUS,), on_policy=False),
        Sb3Algorithm("crossq", "sb3_contrib.CrossQ", (CONTINUOUS,), on_policy=False),
        Sb3Algorithm("qr_dqn", "sb3_contrib.QRDQN", (DISCRETE,), on_policy=False),
        Sb3Algorithm("trpo", "sb3_contrib.TRPO", _ALL, on_policy=True),
        Sb3Algorithm(
            "recurrent_ppo", "sb3_contrib.RecurrentPPO", _ALL, on_policy=True, recurrent=True
        ),
        Sb3Algorithm(
            "maskable_ppo",
            "sb3_contrib.MaskablePPO",
            (DISCRETE, MULTI_DISCRETE, MULTI_BINARY),
            on_policy=True,
            masking=True,
        ),
        Sb3Algorithm("ars", "sb3_contrib.ARS", (CONTINUOUS, DISCRETE), on_policy=True),
        # Safe RL: PPO / TRPO with rlpick's cost critic and multiplier (rlpick.safe).
        Sb3Algorithm(
            "ppo_lagrangian", "stable_baselines3.PPO", _ALL, on_policy=True, safety="gradient"
        ),
        Sb3Algorithm("pid_lagrangian", "stable_baselines3.PPO", _ALL, on_policy=True, safety="pid"),
        Sb3Algorithm(
            "trpo_lagrangian", "sb3_contrib.TRPO", _ALL, on_policy=True, safety="gradient"
        ),
        # MBPO: SAC on real and imagined data from a dynamics ensemble (rlpick.mbrl).
        Sb3Algorithm(
            "mbpo", "stable_baselines3.SAC", (CONTINUOUS,), on_policy=False, model_based=True
        ),
        # HER is a replay buffer under an off-policy algorithm (--base); the class is the base's.
        Sb3Algorithm(
            "her",
            "stable_baselines3.HerReplayBuffer",
            (CONTINUOUS, DISCRETE),
            on_policy=False,
            goal_relabelling=True,
        ),
    )
}

#: Off-policy algorithms HER can sit on, in the order they are suggested.
HER_BASES: tuple[str, ...] = ("sac", "td3", "ddpg", "tqc", "crossq", "dqn", "qr_dqn")


def get(algorithm_id: str) -> Sb3Algorithm:
    try:
        return ALGORITHMS[algorithm_id]
    except KeyError:
        raise RlpickError(
            f"the sb3 runner has no class for {algorithm_id!r}",
            hint="runnable with sb3: " + ", ".join(ALGORITHMS),
        ) from None


def load_class(algorithm: Sb3Algorithm) -> Any:
    """The SB3 class itself (imports stable_baselines3 or sb3_contrib)."""
    module_name, _, name = algorithm.path.rpartition(".")
    return getattr(importlib.import_module(module_name), name)


def default_her_base(kind: SpaceKind) -> str:
    """SAC for continuous actions, DQN for discrete ones (what SB3's HER docs use)."""
    return "dqn" if kind == DISCRETE else "sac"


def her_base(base: str | None, kind: SpaceKind) -> Sb3Algorithm:
    """The off-policy algorithm under HER: ``--base`` or the default for the action space."""
    chosen = default_her_base(kind) if base is None else base.strip().lower().replace("-", "_")
    if chosen not in HER_BASES:
        raise UsageError(
            f"--base {base} cannot carry HER; it needs an off-policy algorithm with a replay buffer",
            hint="choose one of: " + ", ".join(HER_BASES),
        )
    algorithm = ALGORITHMS[chosen]
    if not algorithm.supports(kind):
        fitting = [b for b in HER_BASES if ALGORITHMS[b].supports(kind)]
        raise UsageError(
            f"--base {chosen} does not handle {kind.replace('_', '-')} actions",
            hint=f"for {kind.replace('_', '-')} actions choose one of: " + ", ".join(fitting),
        )
    return algorithm


def runnable_for(kind: SpaceKind) -> list[str]:
    """Catalog ids the runner can train on this action-space kind (HER aside)."""
    return [
        a.id
        for a in ALGORITHMS.values()
        if a.supports(kind) and not a.goal_relabelling and a.safety is None and not a.model_based
    ]
