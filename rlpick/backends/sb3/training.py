"""Training-time callbacks: a rich progress bar on stderr, periodic evaluation, early stop.

SB3's own ``progress_bar=True`` draws with tqdm.rich on stdout, which would corrupt
``--json``; this one goes through the run's reporter (the CLI draws it on stderr).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from rlpick.backends.api import ProgressBar, Reporter


@dataclass(frozen=True)
class EvalPoint:
    """One periodic evaluation: deterministic episodes on the separate eval env."""

    timesteps: int
    mean: float
    std: float
    episodes: int
    time_s: float


class Progress:
    """Progress over env steps, with the latest evaluation as its status; redrawn at most
    ten times a second (SB3 calls back on every step)."""

    def __init__(self, reporter: Reporter, total: int, title: str) -> None:
        self._reporter = reporter
        self._total = total
        self._title = title
        self._bar: ProgressBar | None = None
        self._steps = 0
        self._status = ""
        self._detail = ""
        self._next_draw = 0.0

    def start(self) -> None:
        self._bar = self._reporter.progress(self._title, self._total, unit="steps")

    @property
    def _info(self) -> str:
        return " · ".join(part for part in (self._status, self._detail) if part)

    def advance_to(self, steps: int) -> None:
        self._steps = steps
        now = time.monotonic()
        if self._bar is not None and now >= self._next_draw:
            self._bar.update(steps, self._info)
            self._next_draw = now + 0.1

    def status(self, text: str) -> None:
        """The latest evaluation."""
        self._status = text
        if self._bar is not None:
            self._bar.update(self._steps, self._info)

    def detail(self, text: str) -> None:
        """A second line of news beside the evaluation (MBPO: the model's loss)."""
        self._detail = text
        if self._bar is not None:
            self._bar.update(self._steps, self._info)

    def stop(self, steps: int) -> None:
        if self._bar is not None:
            self._bar.update(steps, self._info)
            self._bar.close()
            self._bar = None


def progress_callback(progress: Progress) -> Any:
    from stable_baselines3.common.callbacks import BaseCallback

    class ProgressCallback(BaseCallback):
        def _on_training_start(self) -> None:
            progress.start()

        def _on_step(self) -> bool:
            progress.advance_to(self.num_timesteps)
            return True

    return ProgressCallback()


def evaluation_callback(
    *,
    masking: bool,
    eval_env: Any,
    eval_freq: int,
    episodes: int,
    run_dir: Path,
    threshold: float | None,
    early_stop: bool,
    on_new_best: Callable[[], None],
    clock: Callable[[], float],
    progress: Progress,
) -> Any:
    """SB3's EvalCallback (Maskable for action masks) that records points and stops early.

    Writes ``evaluations.npz`` and ``best_model.zip`` into ``run_dir``. ``eval_freq`` is in
    callback calls (env steps / n_envs). Training stops after the first evaluation whose
    mean reaches ``threshold`` when ``early_stop`` is on.
    """
    from stable_baselines3.common.callbacks import EvalCallback

    base: Any = EvalCallback
    if masking:
        from sb3_contrib.common.maskable.callbacks import MaskableEvalCallback

        base = MaskableEvalCallback

    class Evaluation(base):  # type: ignore[misc]
        def __init__(self) -> None:
            super().__init__(
                eval_env,
                n_eval_episodes=episodes,
                eval_freq=eval_freq,
                log_path=str(run_dir),
                best_model_save_path=str(run_dir),
                deterministic=True,
                verbose=0,
            )
            self.points: list[EvalPoint] = []
            self.stopped_early = False

        def _on_step(self) -> bool:
            done_before = len(self.evaluations_timesteps)
            best_before = self.best_mean_reward
            keep_going = bool(super()._on_step())
            if len(self.evaluations_timesteps) == done_before:
                return keep_going
            rewards = np.asarray(self.evaluations_results[-1], dtype=float)
            point = EvalPoint(
                timesteps=int(self.num_timesteps),
                mean=float(rewards.mean()),
                std=float(rewards.std()),
                episodes=int(rewards.size),
                time_s=clock(),
            )
            self.points.append(point)
            if self.best_mean_reward > best_before:
                on_new_best()
            progress.status(f"eval {point.mean:.1f} ± {point.std:.1f}")
            if early_stop and threshold is not None and point.mean >= threshold:
                self.stopped_early = True
                return False
            return keep_going

    return Evaluation()


def final_evaluation(model: Any, eval_env: Any, episodes: int, masking: bool) -> np.ndarray:
    """Deterministic episodes of the final model on the eval env (its statistics synced)."""
    from stable_baselines3.common.vec_env import sync_envs_normalization

    if model.get_vec_normalize_env() is not None:
        sync_envs_normalization(model.get_env(), eval_env)
    return episode_returns(model, eval_env, episodes, masking)[0]


def episode_returns(
    model: Any,
    env: Any,
    episodes: int,
    masking: bool,
    callback: Callable[[dict[str, Any], dict[str, Any]], None] | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """(returns, lengths) of deterministic episodes; MaskablePPO evaluates with its masks."""
    evaluate: Any
    if masking:
        from sb3_contrib.common.maskable.evaluation import evaluate_policy as evaluate
    else:
        from stable_baselines3.common.evaluation import evaluate_policy as evaluate
    rewards, lengths = evaluate(
        model,
        env,
        n_eval_episodes=episodes,
        deterministic=True,
        return_episode_rewards=True,
        callback=callback,
    )
    return np.asarray(rewards, dtype=float), np.asarray(lengths, dtype=int)
