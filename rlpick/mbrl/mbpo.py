"""The domain pieces of MBPO (Janner et al. 2019, arXiv 1906.08253): the rollout-length
schedule and short branched rollouts through the ensemble from real states.

The SAC side (the replay buffers, the real/model mix, the update-to-data ratio) lives with
the SB3 integration; this module only generates model transitions.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch

from rlpick.mbrl.ensemble import Ensemble
from rlpick.mbrl.known import DoneFn, RewardFn

Policy = Callable[[np.ndarray[Any, Any]], np.ndarray[Any, Any]]
Array = np.ndarray[Any, Any]


def rollout_length(epoch: int, schedule: tuple[int, int, int, int]) -> int:
    """The rollout length k at ``epoch`` under MBPO's linear schedule.

    ``schedule = (min_epoch, max_epoch, min_length, max_length)``: k is ``min_length`` up to
    ``min_epoch``, rises linearly to ``max_length`` at ``max_epoch`` and stays there,
    truncated to an int as MBPO's code does (paper, appendix C). For example ``(20, 100, 1,
    25)`` on Ant (MBPO's config), ``(20, 150, 1, 15)`` on Hopper and ``(1, 15, 1, 1)``, a
    constant 1, on InvertedPendulum (mbrl-lib's ``conf/overrides/mbpo_*.yaml``).
    """
    min_epoch, max_epoch, min_length, max_length = schedule
    if min_length < 1 or max_length < 1:
        raise ValueError(f"rollout schedule {schedule}: lengths must be >= 1")
    if max_epoch < min_epoch:
        raise ValueError(f"rollout schedule {schedule}: max_epoch must be >= min_epoch")
    if epoch <= min_epoch:
        return min_length
    if epoch >= max_epoch:
        return max_length
    fraction = (epoch - min_epoch) / (max_epoch - min_epoch)
    return int(min_length + fraction * (max_length - min_length))


@dataclass(frozen=True)
class Transitions:
    """Model-generated transitions, one per row: obs ``(N, obs_dim)``, act ``(N, act_dim)``,
    reward ``(N,)``, next_obs ``(N, obs_dim)``, terminated ``(N,)`` bool."""

    obs: Array
    act: Array
    reward: Array
    next_obs: Array
    terminated: Array

    def __len__(self) -> int:
        return len(self.obs)


def branched_rollout(
    ensemble: Ensemble,
    start_obs: Array,
    policy: Policy,
    length: int,
    *,
    done_fn: DoneFn,
    reward_fn: RewardFn | None = None,
    generator: torch.Generator,
) -> Transitions:
    """Roll ``length`` model steps from every row of ``start_obs`` (real states).

    Each step, each row goes through an elite drawn at random (MBPO's model sampling); the
    reward is ``reward_fn``'s when given, else the ensemble's. A row whose step terminates
    (``done_fn`` on the transition) is kept with ``terminated=True`` and not continued.
    """
    if length < 1:
        raise ValueError(f"branched_rollout: length must be >= 1, got {length}")
    if reward_fn is None and not ensemble.config.learn_reward:
        raise ValueError("branched_rollout: the ensemble does not learn the reward; give reward_fn")
    parts: list[tuple[Array, ...]] = []
    obs = np.asarray(start_obs, dtype=np.float32)
    for _ in range(length):
        if len(obs) == 0:
            break
        act = np.asarray(policy(obs), dtype=np.float32).reshape(len(obs), -1)
        member = ensemble.random_elites(len(obs), generator)
        next_t, reward_t = ensemble.sample(obs, act, member=member, generator=generator)
        obs_t, act_t = torch.as_tensor(obs), torch.as_tensor(act)
        if reward_fn is not None:
            reward_t = reward_fn(obs_t, act_t, next_t)
        assert reward_t is not None  # guaranteed by the check above
        done = done_fn(obs_t, act_t, next_t).cpu().numpy().astype(bool)
        next_obs = next_t.cpu().numpy()
        parts.append((obs, act, reward_t.cpu().numpy(), next_obs, done))
        obs = next_obs[~done]
    obs_dim, act_dim = np.shape(start_obs)[1], ensemble.act_dim
    if not parts:
        empty = np.zeros((0, obs_dim), dtype=np.float32)
        return Transitions(
            empty,
            np.zeros((0, act_dim), np.float32),
            np.zeros(0, np.float32),
            empty,
            np.zeros(0, bool),
        )
    columns = [np.concatenate(column) for column in zip(*parts, strict=True)]
    return Transitions(
        obs=columns[0],
        act=columns[1],
        reward=columns[2].astype(np.float32),
        next_obs=columns[3],
        terminated=columns[4],
    )
