"""MBPO's training-time parts on SB3: the mixed replay buffer and the model callback.

* :class:`MixedReplayBuffer` is SB3's ``ReplayBuffer`` (real transitions, added by SAC as
  usual) plus a ring of model-generated transitions; ``sample`` draws ``real_ratio`` of each
  batch from the real data and the rest from the model data (all real until the first
  rollouts exist).
* :func:`model_callback` refits the dynamics ensemble on every real transition so far each
  ``model_train_freq`` env steps (from ``learning_starts`` on) and branches
  ``rollout_batch_size`` rollouts of the scheduled length from real states, with SAC's own
  stochastic policy, into the model ring.

SAC sees normalised-to-[-1, 1] actions in its buffer (SB3 rescales Box actions), so the
dynamics model learns on those too; a known reward or termination function gets the
actions back in the env's units.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import torch
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.type_aliases import ReplayBufferSamples

from rlpick.backends.sb3.mbpo import MODEL_FILE, TERMINATION_FILE
from rlpick.mbrl import sources

if TYPE_CHECKING:
    from rlpick.backends.sb3.mbpo import ModelPlan
    from rlpick.backends.sb3.training import Progress


class MixedReplayBuffer(ReplayBuffer):
    """Real transitions as SB3 stores them, and a ring of model transitions beside them."""

    def __init__(
        self,
        buffer_size: int,
        observation_space: Any,
        action_space: Any,
        device: Any = "auto",
        n_envs: int = 1,
        optimize_memory_usage: bool = False,
        handle_timeout_termination: bool = True,
        *,
        real_ratio: float = 0.05,
        model_capacity: int = 100_000,
    ) -> None:
        super().__init__(
            buffer_size,
            observation_space,
            action_space,
            device,
            n_envs=n_envs,
            optimize_memory_usage=optimize_memory_usage,
            handle_timeout_termination=handle_timeout_termination,
        )
        self.real_ratio = real_ratio
        self.model_capacity = model_capacity
        obs_dim = int(np.prod(self.obs_shape))
        self.model_obs = np.zeros((model_capacity, obs_dim), dtype=np.float32)
        self.model_next_obs = np.zeros((model_capacity, obs_dim), dtype=np.float32)
        self.model_actions = np.zeros((model_capacity, self.action_dim), dtype=np.float32)
        self.model_rewards = np.zeros((model_capacity, 1), dtype=np.float32)
        self.model_dones = np.zeros((model_capacity, 1), dtype=np.float32)
        self.model_pos = 0
        self.model_size = 0

    # -- the real data, flat -------------------------------------------------------------
    def real_transitions(self) -> dict[str, np.ndarray]:
        """Every real transition so far, one row each: obs, act, next_obs, reward and
        terminated (a time-limit truncation is not an ending the model should learn)."""
        rows = self.buffer_size if self.full else self.pos

        def flat(array: np.ndarray) -> np.ndarray:
            """(rows, n_envs, ...) -> (rows * n_envs, -1) float32."""
            return array[:rows].reshape(rows * self.n_envs, -1).astype(np.float32)

        return {
            "obs": flat(self.observations),
            "act": flat(self.actions),
            "next_obs": flat(self.next_observations),
            "reward": flat(self.rewards)[:, 0],
            "terminated": (flat(self.dones) * (1.0 - flat(self.timeouts)))[:, 0] > 0.5,
        }

    # -- the model data --------------------------------------------------------------------
    def add_model(
        self,
        obs: np.ndarray,
        act: np.ndarray,
        reward: np.ndarray,
        next_obs: np.ndarray,
        terminated: np.ndarray,
    ) -> None:
        """Append model transitions to the ring (the oldest are overwritten)."""
        n = len(obs)
        if n == 0:
            return
        if n > self.model_capacity:  # only the newest rows fit
            obs, act, reward, next_obs, terminated = (
                a[-self.model_capacity :] for a in (obs, act, reward, next_obs, terminated)
            )
            n = self.model_capacity
        index = (self.model_pos + np.arange(n)) % self.model_capacity
        self.model_obs[index] = obs.reshape(n, -1)
        self.model_actions[index] = act.reshape(n, -1)
        self.model_rewards[index, 0] = reward.reshape(n)
        self.model_next_obs[index] = next_obs.reshape(n, -1)
        self.model_dones[index, 0] = terminated.reshape(n)
        self.model_pos = int((self.model_pos + n) % self.model_capacity)
        self.model_size = min(self.model_capacity, self.model_size + n)

    def split(self, batch_size: int) -> tuple[int, int]:
        """(real, model) rows of a batch: ``real_ratio`` real, at least one real row."""
        if self.model_size == 0:
            return batch_size, 0
        real = min(batch_size, max(1, round(self.real_ratio * batch_size)))
        return real, batch_size - real

    def sample(self, batch_size: int, env: Any = None) -> ReplayBufferSamples:
        real_rows, model_rows = self.split(batch_size)
        real = super().sample(real_rows, env=env)
        if model_rows == 0:
            return real
        index = np.random.randint(0, self.model_size, size=model_rows)
        shape = (model_rows, *self.obs_shape)
        model = (
            self._normalize_obs(self.model_obs[index].reshape(shape), env),
            self.model_actions[index],
            self._normalize_obs(self.model_next_obs[index].reshape(shape), env),
            self.model_dones[index],
            self._normalize_reward(self.model_rewards[index], env),
        )
        parts = [
            torch.cat([r, self.to_torch(np.asarray(m))])
            for r, m in zip(real[:5], model, strict=True)
        ]
        return ReplayBufferSamples(*parts)


def buffer_kwargs(plan: ModelPlan) -> dict[str, Any]:
    return {"real_ratio": float(plan["real_ratio"]), "model_capacity": plan.model_capacity}


@dataclass(frozen=True)
class ModelRound:
    """One refit of the ensemble and the rollouts that followed it."""

    timesteps: int
    real_transitions: int
    epochs: int
    train_loss: float
    holdout_mse: float
    rollout_length: int
    model_transitions: int
    time_s: float

    def to_json(self) -> dict[str, Any]:
        return {
            "timesteps": self.timesteps,
            "real_transitions": self.real_transitions,
            "epochs": self.epochs,
            "train_loss": self.train_loss,
            "holdout_mse": self.holdout_mse,
            "rollout_length": self.rollout_length,
            "model_transitions": self.model_transitions,
            "time_s": round(self.time_s, 3),
        }


@dataclass
class ModelLog:
    rounds: list[ModelRound] = field(default_factory=list)


def _unscaler(action_space: Any) -> Any:
    """Actions in SAC's [-1, 1] back to the env's units (for known functions)."""
    low = torch.as_tensor(action_space.low, dtype=torch.float32)
    high = torch.as_tensor(action_space.high, dtype=torch.float32)

    def unscale(act: torch.Tensor) -> torch.Tensor:
        scaled: torch.Tensor = low + (act + 1.0) * 0.5 * (high - low)
        return scaled

    return unscale


def _in_env_units(fn: Any, unscale: Any) -> Any:
    if fn is None:
        return None

    def wrapped(obs: torch.Tensor, act: torch.Tensor, next_obs: torch.Tensor) -> torch.Tensor:
        out: torch.Tensor = fn(obs, unscale(act), next_obs)
        return out

    return wrapped


def model_callback(plan: ModelPlan, log: ModelLog, progress: Progress, seed: int) -> Any:
    """The callback that refits the ensemble and fills the model buffer (see the module)."""
    from rlpick.mbrl.ensemble import Ensemble, EnsembleConfig
    from rlpick.mbrl.known import never_done
    from rlpick.mbrl.mbpo import branched_rollout, rollout_length

    class ModelCallback(BaseCallback):
        def __init__(self) -> None:
            super().__init__(verbose=0)
            self.ensemble: Any = None
            self.termination: Any = None
            self.last_fit: int | None = None
            self.generator = torch.Generator().manual_seed(seed)
            self.rng = np.random.default_rng(seed)

        def _on_training_start(self) -> None:
            model: Any = self.model
            obs_dim = int(np.prod(model.observation_space.shape))
            act_dim = int(np.prod(model.action_space.shape))
            config = EnsembleConfig(
                members=plan["ensemble_size"],
                elites=plan["elites"],
                hidden=plan["model_hidden"],
                layers=plan["model_layers"],
                learning_rate=plan["model_lr"],
                learn_reward=plan.reward.kind == "learned",
            )
            self.ensemble = Ensemble(obs_dim, act_dim, config, seed=seed)
            unscale = _unscaler(model.action_space)
            self.reward_fn = _in_env_units(
                sources.load(plan.reward, plan.env_id, "reward"), unscale
            )
            self.done_fn = _in_env_units(
                sources.load(plan.termination, plan.env_id, "done"), unscale
            )
            if plan.termination.kind == "learned":
                from rlpick.mbrl.termination import TerminationModel

                self.termination = TerminationModel(obs_dim, act_dim, seed=seed)

        def _on_step(self) -> bool:
            steps = int(self.num_timesteps)
            if steps < max(1, int(getattr(self.model, "learning_starts", 0))):
                return True
            if self.last_fit is not None and steps - self.last_fit < plan["model_train_freq"]:
                return True
            self.last_fit = steps
            self.refit(steps)
            return True

        def refit(self, steps: int) -> None:
            started = time.perf_counter()
            sac: Any = self.model
            buffer: MixedReplayBuffer = sac.replay_buffer
            data = buffer.real_transitions()
            progress.detail(f"fitting the model on {len(data['obs']):,} transitions")
            fit = self.ensemble.fit(data["obs"], data["act"], data["next_obs"], data["reward"])
            done_fn = self.done_fn or never_done
            if self.termination is not None:
                self.termination.fit(data["obs"], data["act"], data["next_obs"], data["terminated"])
                done_fn = self.termination.predict
            epoch = steps // plan["epoch_length"]
            length = rollout_length(epoch, tuple(plan["rollout_schedule"]))
            starts = data["obs"][
                self.rng.integers(0, len(data["obs"]), size=plan["rollout_batch_size"])
            ]
            actor = sac.actor

            def policy(obs: np.ndarray) -> np.ndarray:
                with torch.no_grad():
                    tensor = torch.as_tensor(obs, dtype=torch.float32, device=actor.device)
                    return actor(tensor, deterministic=False).cpu().numpy()  # type: ignore[no-any-return]

            rolled = branched_rollout(
                self.ensemble,
                starts,
                policy,
                length,
                done_fn=done_fn,
                reward_fn=self.reward_fn,
                generator=self.generator,
            )
            buffer.add_model(
                rolled.obs, rolled.act, rolled.reward, rolled.next_obs, rolled.terminated
            )
            log.rounds.append(
                ModelRound(
                    timesteps=steps,
                    real_transitions=len(data["obs"]),
                    epochs=int(fit.epochs),
                    train_loss=float(fit.train_loss),
                    holdout_mse=float(fit.holdout_mse),
                    rollout_length=length,
                    model_transitions=len(rolled.obs),
                    time_s=time.perf_counter() - started,
                )
            )
            progress.detail(f"model holdout mse {fit.holdout_mse:.4g} · rollouts k={length}")

        def save(self, run_dir: Path) -> list[Path]:
            saved = []
            if self.ensemble is not None and self.last_fit is not None:
                self.ensemble.save(run_dir / MODEL_FILE)
                saved.append(run_dir / MODEL_FILE)
            if self.termination is not None and self.last_fit is not None:
                self.termination.save(run_dir / TERMINATION_FILE)
                saved.append(run_dir / TERMINATION_FILE)
            return saved

    return ModelCallback()
