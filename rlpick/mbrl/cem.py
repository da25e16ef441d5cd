"""The cross-entropy method over action sequences, and trajectory sampling through a model.

CEM (as PETS uses it, Chua et al. 2018, arXiv 1805.12114, section 5 and appendix A.7):
sample ``population`` sequences of ``horizon`` actions from a Gaussian clipped to the action
bounds (its variance also capped so that two standard deviations stay inside them), keep
the ``elites`` with the highest predicted return, move the Gaussian towards their mean and
variance with smoothing ``alpha``, repeat ``iterations`` times; act with the first action of
the final mean (mbrl-lib's ``return_mean_elites``) and warm-start the next step's mean from
this plan shifted by one step.

The predicted return of a sequence (``trajectory_returns``) is the mean over ``particles``
sampled trajectories. ``ts_inf`` keeps each particle on one elite for the whole horizon
(PETS's TS-inf; particle p uses elite p mod #elites); ``ts_1`` draws a new elite for each
particle at every step (TS-1). Rewards after a predicted termination count as zero.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Literal, Protocol

import numpy as np
import torch
from torch import Tensor

from rlpick.mbrl.known import DoneFn, RewardFn, never_done

Propagation = Literal["ts_inf", "ts_1"]
#: Predicted returns of ``(K, H, act_dim)`` action sequences, ``(K,)``; higher is better.
Objective = Callable[[Tensor], Tensor]


@dataclass(frozen=True)
class CEMConfig:
    """CEM and trajectory-sampling settings.

    The defaults are rlpick's, chosen on Pendulum-v1 for a planning step of some 25 ms on
    one CPU core (``benchmarks/mbrl_pets_probe.py`` has the measurement):

    * ``horizon=25``: with the *true* Pendulum dynamics, CEM-MPC at horizon 15 left 1 of 3
      evaluation episodes hanging at the bottom (population 100 or 200); 20 to 30 swung up
      all 9. rl-blox's PETS Pendulum-v1 example (``examples/pets_example.py``) plans 25 too.
    * ``population=100, elites=10`` (PETS's elite ratio 0.1), ``iterations=3``: with the true
      dynamics 3 iterations did as well as 5, and each iteration is ``horizon`` model calls.
    * ``particles=5``: one TS-inf particle per member of the 5-member ensemble.

    PETS's published settings, for comparison (mbrl-lib ``conf/algorithm/pets.yaml`` and
    ``conf/overrides/pets_cartpole_paper_version.yaml``): population 500, elite ratio 0.1,
    5 iterations, alpha 0.1, horizon 30 (cartpole), 20 particles with TS-inf; some 40x the
    model evaluations per step.
    """

    horizon: int = 25
    population: int = 100
    elites: int = 10
    iterations: int = 3
    alpha: float = 0.1  # weight of the previous mean and variance in each update
    particles: int = 5  # one per member of PETS's 5-member ensemble
    propagation: Propagation = "ts_inf"

    def __post_init__(self) -> None:
        checks = (
            (self.horizon >= 1, "horizon must be >= 1"),
            (self.population >= 2, "population must be >= 2"),
            (1 <= self.elites <= self.population, "elites must be between 1 and population"),
            (self.iterations >= 1, "iterations must be >= 1"),
            (0 <= self.alpha < 1, "alpha must be in [0, 1)"),
            (self.particles >= 1, "particles must be >= 1"),
            (self.propagation in ("ts_inf", "ts_1"), "propagation must be ts_inf or ts_1"),
        )
        for ok, message in checks:
            if not ok:
                raise ValueError(f"CEMConfig: {message}")


def optimise(
    objective: Objective,
    initial_mean: Tensor,
    low: Tensor,
    high: Tensor,
    config: CEMConfig,
    generator: torch.Generator,
) -> Tensor:
    """CEM from ``initial_mean`` ``(H, act_dim)`` within ``[low, high]``; the final mean."""
    mean = initial_mean.clone()
    # PETS starts every step's search with variance ((high - low) / 4)^2.
    var = ((high - low) / 4).expand_as(mean).pow(2).clone()
    shape = (config.population, *mean.shape)
    for _ in range(config.iterations):
        # Cap the variance so that two standard deviations stay within the bounds.
        room = torch.minimum(mean - low, high - mean).clamp_min(0) / 2
        std = torch.minimum(var, room.pow(2)).sqrt()
        noise = torch.randn(shape, generator=generator).clamp(-2.0, 2.0)
        population = (mean + std * noise).clamp(low, high)
        returns = objective(population)
        # NaN (a diverging model) must never be chosen as an elite.
        returns = torch.nan_to_num(returns, nan=-torch.inf)
        elite = population[torch.topk(returns, config.elites).indices]
        mean = config.alpha * mean + (1 - config.alpha) * elite.mean(0)
        var = config.alpha * var + (1 - config.alpha) * elite.var(0, unbiased=False)
    return mean


class CEMPlanner:
    """Model-predictive control with CEM: one call to :meth:`plan` per env step."""

    def __init__(
        self,
        config: CEMConfig,
        low: np.ndarray[Any, Any],
        high: np.ndarray[Any, Any],
        *,
        generator: torch.Generator,
    ) -> None:
        self.config = config
        self.low = torch.as_tensor(np.asarray(low, dtype=np.float32))
        self.high = torch.as_tensor(np.asarray(high, dtype=np.float32))
        self.generator = generator
        self._middle = (self.low + self.high) / 2
        self._previous: Tensor | None = None

    def reset(self) -> None:
        """Forget the previous plan (at the start of an episode)."""
        self._previous = None

    def plan(self, objective: Objective) -> np.ndarray[Any, Any]:
        """The first action of the optimised sequence; the rest warm-starts the next call."""
        horizon = self.config.horizon
        if self._previous is None:
            initial = self._middle.expand(horizon, -1).clone()
        else:
            initial = torch.cat([self._previous[1:], self._middle[None]], dim=0)
        best = optimise(objective, initial, self.low, self.high, self.config, self.generator)
        self._previous = best
        action: np.ndarray[Any, Any] = best[0].numpy().astype(np.float32)
        return action


class Dynamics(Protocol):
    """What trajectory sampling needs from a model (:class:`~rlpick.mbrl.ensemble.Ensemble`
    is one): its elites and one sampled step for grouped inputs."""

    @property
    def elites(self) -> tuple[int, ...]: ...

    def sample_grouped(
        self, obs: Tensor, act: Tensor, *, members: Tensor, generator: torch.Generator
    ) -> tuple[Tensor, Tensor | None]: ...


def trajectory_returns(
    model: Dynamics,
    obs: np.ndarray[Any, Any] | Tensor,
    actions: Tensor,
    *,
    particles: int,
    propagation: Propagation,
    reward_fn: RewardFn | None,
    done_fn: DoneFn,
    generator: torch.Generator,
) -> Tensor:
    """Mean predicted return of each ``(K, H, act_dim)`` action sequence from ``obs``.

    Particles are the groups of the model's grouped step: ``(P, K, ·)``, so one batched pass
    per horizon step covers every particle of every sequence.
    """
    n_seq, horizon, _ = actions.shape
    elites = torch.tensor(model.elites)
    start = torch.as_tensor(obs, dtype=torch.float32).reshape(1, 1, -1)
    state = start.expand(particles, n_seq, -1)
    members = elites[torch.arange(particles) % len(elites)]
    total = torch.zeros(particles, n_seq)
    alive = torch.ones(particles, n_seq, dtype=torch.bool)
    for t in range(horizon):
        act = actions[:, t].expand(particles, -1, -1)
        if propagation == "ts_1":
            members = elites[torch.randint(len(elites), (particles,), generator=generator)]
        next_state, model_reward = model.sample_grouped(
            state, act, members=members, generator=generator
        )
        flat = (state.reshape(-1, state.shape[-1]), act.reshape(-1, act.shape[-1]))
        flat_next = next_state.reshape(-1, next_state.shape[-1])
        if reward_fn is not None:
            reward = reward_fn(*flat, flat_next).reshape(particles, n_seq)
        elif model_reward is not None:
            reward = model_reward
        else:
            raise ValueError("trajectory_returns: the model predicts no reward; give reward_fn")
        total += torch.where(alive, reward, torch.zeros_like(reward))
        if done_fn is not never_done:  # most envs with a time limit only: skip the work
            alive = alive & ~done_fn(*flat, flat_next).reshape(particles, n_seq)
        state = next_state
    return total.mean(0)
