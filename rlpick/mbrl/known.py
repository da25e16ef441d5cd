"""Known reward and termination functions of standard gymnasium envs, batched in torch.

A planner that knows the reward only has to learn the dynamics, which is how PETS was run on
its benchmark tasks (Chua et al. 2018). Each function takes ``(obs, act, next_obs)`` as
``(N, ·)`` tensors and returns ``(N,)``: rewards as floats, termination as bools. They are
transcriptions of gymnasium 1.x's ``step`` code (the ``source`` of each model says which),
checked against the real envs in ``tests/test_mbrl_known.py``.

A user's own function is named ``module:function`` and loaded by :func:`load_function`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import torch
from torch import Tensor

from rlpick.callables import load_callable

RewardFn = Callable[[Tensor, Tensor, Tensor], Tensor]
DoneFn = Callable[[Tensor, Tensor, Tensor], Tensor]


@dataclass(frozen=True)
class KnownModel:
    """An env's reward and termination as functions of ``(obs, act, next_obs)``."""

    reward: RewardFn
    done: DoneFn
    source: str


def never_done(obs: Tensor, act: Tensor, next_obs: Tensor) -> Tensor:
    """Termination for envs that only truncate (a time limit): always False."""
    return torch.zeros(len(obs), dtype=torch.bool, device=obs.device)


# Pendulum-v1: obs = (cos theta, sin theta, theta_dot) of the state *before* the step, and
# the cost is of that state and the torque clipped to [-2, 2].
PENDULUM_MAX_TORQUE = 2.0


def pendulum_reward(obs: Tensor, act: Tensor, next_obs: Tensor) -> Tensor:
    """``-(theta^2 + 0.1 theta_dot^2 + 0.001 u^2)``, theta in [-pi, pi] (atan2 normalises it)."""
    theta = torch.atan2(obs[:, 1], obs[:, 0])
    torque = act[:, 0].clamp(-PENDULUM_MAX_TORQUE, PENDULUM_MAX_TORQUE)
    return -(theta**2 + 0.1 * obs[:, 2] ** 2 + 0.001 * torque**2)


# MountainCarContinuous-v0 (default goal_velocity=0): the step that reaches the goal
# terminates and pays +100; every step costs 0.1 a^2 of the *unclipped* action, as gymnasium
# computes it.
MOUNTAIN_CAR_GOAL_POSITION = 0.45
MOUNTAIN_CAR_GOAL_VELOCITY = 0.0


def mountain_car_done(obs: Tensor, act: Tensor, next_obs: Tensor) -> Tensor:
    """The car is at the goal position with a non-negative velocity."""
    return (next_obs[:, 0] >= MOUNTAIN_CAR_GOAL_POSITION) & (
        next_obs[:, 1] >= MOUNTAIN_CAR_GOAL_VELOCITY
    )


def mountain_car_reward(obs: Tensor, act: Tensor, next_obs: Tensor) -> Tensor:
    """+100 on reaching the goal, minus ``0.1 * action^2``."""
    bonus = mountain_car_done(obs, act, next_obs).to(act.dtype) * 100.0
    return bonus - 0.1 * act[:, 0] ** 2


# InvertedPendulum-v5: alive (+1) while the pole angle (obs[1]) is within 0.2 rad and the
# observation is finite; the step that leaves that region terminates and pays 0.
INVERTED_PENDULUM_MAX_ANGLE = 0.2


def inverted_pendulum_done(obs: Tensor, act: Tensor, next_obs: Tensor) -> Tensor:
    """The pole fell past 0.2 rad, or the simulation produced a non-finite observation."""
    finite = torch.isfinite(next_obs).all(dim=1)
    return ~finite | (next_obs[:, 1].abs() > INVERTED_PENDULUM_MAX_ANGLE)


def inverted_pendulum_reward(obs: Tensor, act: Tensor, next_obs: Tensor) -> Tensor:
    """1 for every step that does not terminate, else 0."""
    return (~inverted_pendulum_done(obs, act, next_obs)).to(act.dtype)


KNOWN: dict[str, KnownModel] = {
    "Pendulum-v1": KnownModel(
        pendulum_reward, never_done, "gymnasium's Pendulum-v1 reward formula (never terminates)"
    ),
    "MountainCarContinuous-v0": KnownModel(
        mountain_car_reward,
        mountain_car_done,
        "gymnasium's MountainCarContinuous-v0 reward and goal test (goal_velocity=0)",
    ),
    "InvertedPendulum-v5": KnownModel(
        inverted_pendulum_reward,
        inverted_pendulum_done,
        "gymnasium's InvertedPendulum-v5 alive reward and termination (|angle| > 0.2)",
    ),
}


def load_function(spec: str, *, flag: str = "--reward", signature: str = "") -> Callable[..., Any]:
    """The callable that ``module:function`` names; a :class:`UsageError` when it is not one.

    ``flag`` names the option in the messages; ``signature`` (e.g. ``f(obs, act, next_obs)
    -> Tensor[N]``) tells the user what the function must look like.
    """
    return load_callable(
        spec,
        flag=flag,
        example=f"myenv_model:{flag.removeprefix('--')}",
        signature=signature or "f(obs, act, next_obs) -> a tensor with one value per row",
    )
