"""PETS (Chua et al. 2018, arXiv 1805.12114): model-predictive control with CEM through a
probabilistic ensemble, refitted on the agent's own data.

The loop: ``random_steps`` steps of uniform random actions, a first model fit, then every
step plans with CEM from the current observation and acts with the first action; the model
is refitted on all data at the end of every episode (PETS's schedule) or every
``train_every`` steps. Evaluation runs the current controller on a separate env and its
steps are not training data.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from functools import partial
from typing import Any, Literal

import numpy as np
import torch

from rlpick.mbrl.cem import CEMConfig, CEMPlanner, trajectory_returns
from rlpick.mbrl.ensemble import Ensemble, EnsembleConfig, FitRound
from rlpick.mbrl.known import KNOWN, DoneFn, RewardFn, never_done

#: The model PETS plans through by default: smaller than MBPO's 7 x 4 x 200, because
#: planning evaluates it population x particles x horizon x iterations times per env step.
#: mbrl-lib's PETS runs use 4 hidden layers of 200 units
#: (``conf/dynamics_model/gaussian_mlp_ensemble.yaml``) and PETS 5 members; on Pendulum-v1 (3-D observation) 5 members of 2 x 32 SiLU units learn the dynamics well
#: enough from one random episode to swing up (benchmarks/mbrl_pets_probe.py), and halve
#: the planning time of 2 x 64.
# patience 20 (MBPO uses 5): on seed 1 the patience-5 model plateaued at a mean evaluation
# return of -202..-206 over 5 episodes for 2,000 steps; patience 20 reached -179 at 1,600.
PETS_ENSEMBLE = EnsembleConfig(
    members=5, elites=5, hidden=32, layers=2, patience=20, learn_reward=False
)
#: rlpick's CEM defaults for PETS, tuned on Pendulum-v1 (see CEMConfig for the paper's).
PETS_CEM = CEMConfig()


@dataclass(frozen=True)
class PetsConfig:
    """PETS settings. ``reward``: plan with a known reward function or the model's learned
    one (the ensemble learns the reward only when it is ``"learned"``). ``done``: a known
    termination function, or ``"never"`` for envs that only truncate."""

    ensemble: EnsembleConfig = PETS_ENSEMBLE
    cem: CEMConfig = PETS_CEM
    random_steps: int = 200  # one Pendulum-v1 episode of uniform random actions
    train_every: int | None = None  # None: refit at the end of every episode, as PETS does
    reward: Literal["known", "learned"] = "known"
    done: Literal["known", "never"] = "known"

    def __post_init__(self) -> None:
        if self.random_steps < 1:
            raise ValueError("PetsConfig: random_steps must be >= 1 (the first fit needs data)")
        if self.train_every is not None and self.train_every < 1:
            raise ValueError("PetsConfig: train_every must be >= 1 or None")


@dataclass(frozen=True)
class EvalPoint:
    """One evaluation: the mean and std of ``episodes`` returns after ``timesteps`` steps."""

    timesteps: int
    mean: float
    std: float
    episodes: int
    time_s: float  # wall clock since the run started, at the end of this evaluation
    duration_s: float  # how long this evaluation took (not training time)

    @classmethod
    def measured(
        cls, returns: list[float], *, timesteps: int, started: float, began: float
    ) -> EvalPoint:
        """The point of ``returns``, timed from the run's ``started`` and the evaluation's
        ``began`` (``time.perf_counter()`` values)."""
        now = time.perf_counter()
        return cls(
            timesteps=timesteps,
            mean=float(np.mean(returns)),
            std=float(np.std(returns)),
            episodes=len(returns),
            time_s=now - started,
            duration_s=now - began,
        )


@dataclass(frozen=True)
class PetsHistory:
    evaluations: tuple[EvalPoint, ...]
    rounds: tuple[FitRound, ...]
    steps: int
    stopped_early: bool
    time_s: float


class PetsController:
    """The PETS policy: CEM through ``ensemble`` from each observation, warm-started."""

    def __init__(
        self,
        ensemble: Ensemble,
        cem: CEMConfig,
        low: np.ndarray[Any, Any],
        high: np.ndarray[Any, Any],
        *,
        reward_fn: RewardFn | None,
        done_fn: DoneFn,
        seed: int,
    ) -> None:
        if reward_fn is None and not ensemble.config.learn_reward:
            raise ValueError("PetsController: the ensemble learns no reward; give reward_fn")
        self.ensemble = ensemble
        self.cem = cem
        self.generator = torch.Generator().manual_seed(seed)
        self.planner = CEMPlanner(cem, low, high, generator=self.generator)
        self.reward_fn, self.done_fn = reward_fn, done_fn

    def reset(self) -> None:
        """Start of an episode: drop the warm start."""
        self.planner.reset()

    def act(self, obs: np.ndarray[Any, Any]) -> np.ndarray[Any, Any]:
        objective = partial(
            trajectory_returns,
            self.ensemble,
            np.asarray(obs, dtype=np.float32),
            particles=self.cem.particles,
            propagation=self.cem.propagation,
            reward_fn=self.reward_fn,
            done_fn=self.done_fn,
            generator=self.generator,
        )
        return self.planner.plan(objective)


def evaluate(
    make_env: Callable[[], Any], controller: PetsController, episodes: int, *, seed: int
) -> tuple[float, ...]:
    """Episode returns of ``controller`` on a fresh env, episode i seeded ``seed + i``."""
    env = make_env()
    returns = []
    try:
        for i in range(episodes):
            obs, _ = env.reset(seed=seed + i)
            controller.reset()
            total, done = 0.0, False
            while not done:
                obs, reward, terminated, truncated, _ = env.step(controller.act(obs))
                total += float(reward)
                done = terminated or truncated
            returns.append(total)
    finally:
        env.close()
    return tuple(returns)


@dataclass
class _Data:
    """The agent's transitions so far, appended step by step."""

    obs: list[np.ndarray[Any, Any]] = field(default_factory=list)
    act: list[np.ndarray[Any, Any]] = field(default_factory=list)
    next_obs: list[np.ndarray[Any, Any]] = field(default_factory=list)
    reward: list[float] = field(default_factory=list)

    def arrays(self) -> tuple[np.ndarray[Any, Any], ...]:
        return (
            np.asarray(self.obs, dtype=np.float32),
            np.asarray(self.act, dtype=np.float32),
            np.asarray(self.next_obs, dtype=np.float32),
            np.asarray(self.reward, dtype=np.float32),
        )


class PetsTrainer:
    """Runs PETS on ``make_env()``'s env; ``ensemble``, ``steps`` and ``rounds`` are public so
    that a caller interrupted mid-run can save what there is."""

    def __init__(
        self,
        make_env: Callable[[], Any],
        config: PetsConfig | None = None,
        *,
        seed: int,
        reward_fn: RewardFn | None = None,
        done_fn: DoneFn | None = None,
    ) -> None:
        import gymnasium

        self.config = config = config or PetsConfig()
        self.make_env = make_env
        self.seed = seed
        self.env = make_env()
        action_space, obs_space = self.env.action_space, self.env.observation_space
        if not isinstance(action_space, gymnasium.spaces.Box):
            raise ValueError(f"PETS needs continuous (Box) actions, not {action_space}")
        if not isinstance(obs_space, gymnasium.spaces.Box) or len(obs_space.shape) != 1:
            raise ValueError(f"PETS needs a flat Box observation space, not {obs_space}")
        env_id = self.env.spec.id if self.env.spec is not None else None
        known = KNOWN.get(env_id) if env_id else None
        if config.reward == "known" and reward_fn is None:
            if known is None:
                raise ValueError(
                    f"PETS: no known reward function for {env_id}; give reward_fn or "
                    'use reward="learned"'
                )
            reward_fn = known.reward
        if config.done == "never":
            done_fn = never_done
        elif done_fn is None:
            if known is None:
                raise ValueError(
                    f'PETS: no known termination for {env_id}; give done_fn or "never"'
                )
            done_fn = known.done
        self.reward_fn = reward_fn if config.reward == "known" else None
        self.done_fn: DoneFn = done_fn
        ensemble_config = replace(config.ensemble, learn_reward=config.reward == "learned")
        self.ensemble = Ensemble(
            obs_space.shape[0], action_space.shape[0], ensemble_config, seed=seed
        )
        self.low, self.high = action_space.low, action_space.high
        action_space.seed(seed)
        self.steps = 0
        self.rounds: list[FitRound] = []
        self._data = _Data()
        self._controller = self.controller(seed=seed)
        self._act_controller = self.controller(seed=seed + 1)

    def controller(self, *, seed: int) -> PetsController:
        """A fresh controller planning through the trainer's (current) ensemble."""
        return PetsController(
            self.ensemble,
            self.config.cem,
            self.low,
            self.high,
            reward_fn=self.reward_fn,
            done_fn=self.done_fn,
            seed=seed,
        )

    def act(self, obs: np.ndarray[Any, Any]) -> np.ndarray[Any, Any]:
        """Plan one action with the current model (warm-started from the previous call)."""
        return self._act_controller.act(obs)

    def run(
        self,
        budget: int,
        *,
        eval_every: int,
        eval_episodes: int,
        on_step: Callable[[int, FitRound | None], None] | None = None,
        on_eval: Callable[[EvalPoint], bool] | None = None,
    ) -> PetsHistory:
        """Train for ``budget`` more env steps, evaluating every ``eval_every`` steps (0: never).

        ``on_eval(point)`` returning True stops the run early. KeyboardInterrupt propagates;
        ``self.ensemble`` and ``self.rounds`` hold the progress made.
        """
        started = time.perf_counter()
        cfg = self.config
        evaluations: list[EvalPoint] = []
        last_round = self.rounds[-1] if self.rounds else None
        stopped = False
        end = self.steps + budget
        obs, _ = self.env.reset(seed=self.seed)
        self._controller.reset()
        while self.steps < end and not stopped:
            if self.steps < cfg.random_steps or not self.ensemble.trained:
                action = self.env.action_space.sample()
            else:
                action = self._controller.act(obs)
            next_obs, reward, terminated, truncated, _ = self.env.step(action)
            self._data.obs.append(obs)
            self._data.act.append(np.asarray(action, dtype=np.float32))
            self._data.next_obs.append(next_obs)
            self._data.reward.append(float(reward))
            self.steps += 1
            episode_over = bool(terminated or truncated)
            if self._fit_due(episode_over):
                last_round = self.ensemble.fit(*self._data.arrays())
                self.rounds.append(last_round)
            if on_step is not None:
                on_step(self.steps, last_round)
            if episode_over:
                obs, _ = self.env.reset()
                self._controller.reset()
            else:
                obs = next_obs
            if eval_every and self.steps % eval_every == 0:
                point = self._evaluate(eval_episodes, started)
                evaluations.append(point)
                stopped = bool(on_eval(point)) if on_eval is not None else False
        return PetsHistory(
            evaluations=tuple(evaluations),
            rounds=tuple(self.rounds),
            steps=self.steps,
            stopped_early=stopped,
            time_s=time.perf_counter() - started,
        )

    def _fit_due(self, episode_over: bool) -> bool:
        random_steps, every = self.config.random_steps, self.config.train_every
        if self.steps < random_steps:
            return False
        if self.steps == random_steps or not self.ensemble.trained:
            return True
        if every is None:
            return episode_over
        return (self.steps - random_steps) % every == 0

    def _evaluate(self, episodes: int, started: float) -> EvalPoint:
        eval_started = time.perf_counter()
        controller = self.controller(seed=self.seed + 10_000)
        returns = evaluate(self.make_env, controller, episodes, seed=self.seed + 10_000)
        return EvalPoint.measured(
            list(returns), timesteps=self.steps, started=started, began=eval_started
        )
