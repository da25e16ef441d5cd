"""The DreamerV3 loop: collect with the acting policy, replay sequences, update, evaluate.

``DreamerTrainer.run`` is the loop; ``on_batch`` reports progress and ``on_eval`` may stop
the run. KeyboardInterrupt propagates, with ``trainer.agent`` and the counters holding the
progress made, so the caller saves what there is.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import torch
from torchrl.collectors import Collector
from torchrl.data import LazyTensorStorage, ReplayBuffer
from torchrl.data.replay_buffers.samplers import SliceSampler
from torchrl.envs.utils import ExplorationType

from rlpick.dreamer.agent import Agent, DreamerConfig
from rlpick.mbrl.pets import EvalPoint

#: Replayed keys: what the world model and the losses read.
_KEYS = (
    "action",
    "is_init",
    ("next", "observation"),
    ("next", "reward"),
    ("next", "done"),
    ("next", "terminated"),
    ("collector", "traj_ids"),
)
EVAL_SEED_OFFSET = 10_000
_COLLECT_SEED_OFFSET = 2


def learning_starts(config: DreamerConfig) -> int:
    """Env steps in the buffer before the first update: two batches' worth of sequences."""
    return 2 * config.batch_size * config.seq_len


@dataclass(frozen=True)
class BatchInfo:
    """Progress after one collected batch (and the updates that followed it)."""

    steps: int
    updates: int
    #: the batch's rewards per episode that ended in it (None if none did): the mean return
    #: when episodes and batches line up (Pendulum-v1: 200 steps each), else a rough one
    episode_return: float | None
    losses: dict[str, float]


@dataclass(frozen=True)
class DreamerHistory:
    evaluations: tuple[EvalPoint, ...]
    steps: int
    updates: int
    stopped_early: bool
    time_s: float
    update_time_s: float


class DreamerTrainer:
    """One agent trained on one env. ``make_gym_env`` builds a gymnasium env."""

    def __init__(
        self, make_gym_env: Callable[[], Any], config: DreamerConfig, *, max_steps: int, seed: int
    ):
        torch.manual_seed(seed)
        self.config = config
        self.seed = seed
        self.agent = Agent(make_gym_env, config, max_steps=max_steps, seed=seed)
        self.steps = 0
        self.updates = 0
        self.update_time_s = 0.0
        self.losses: list[tuple[int, dict[str, float]]] = []

    def run(
        self,
        budget: int,
        *,
        eval_every: int,
        eval_episodes: int,
        on_batch: Callable[[BatchInfo], None] | None = None,
        on_eval: Callable[[EvalPoint], bool] | None = None,
    ) -> DreamerHistory:
        """Train for ``budget`` env steps, evaluating every ``eval_every`` steps (0: never)
        and after the last batch. ``on_eval(point)`` returning True stops the run early."""
        c = self.config
        started = time.perf_counter()
        # TorchRL logs INFO lines to stdout, which would break ``rlpick run --json``
        torchrl_logger = logging.getLogger("torchrl")
        level = torchrl_logger.level
        torchrl_logger.setLevel(logging.WARNING)
        per_batch = min(c.frames_per_batch, budget)
        collector = Collector(
            self.agent.env(self.seed + _COLLECT_SEED_OFFSET),
            self.agent.policy,
            frames_per_batch=per_batch,
            total_frames=-1,
            exploration_type=ExplorationType.RANDOM,
        )
        buffer = ReplayBuffer(
            storage=LazyTensorStorage(c.buffer_size),
            sampler=SliceSampler(slice_len=c.seq_len, traj_key=("collector", "traj_ids")),
            batch_size=c.batch_size * c.seq_len,
        )
        evaluations: list[EvalPoint] = []
        next_eval = eval_every
        stopped = False
        try:
            for data in collector:
                buffer.extend(data.select(*_KEYS).reshape(-1))
                self.steps += data.numel()
                losses = self._train(buffer)
                if on_batch is not None:
                    on_batch(BatchInfo(self.steps, self.updates, _episode_return(data), losses))
                last = self.steps >= budget
                if (eval_every and self.steps >= next_eval) or last:
                    while eval_every and next_eval <= self.steps:
                        next_eval += eval_every
                    point = self._evaluate(eval_episodes, started)
                    evaluations.append(point)
                    stopped = bool(on_eval(point)) if on_eval is not None else False
                if last or stopped:
                    break
        finally:
            collector.shutdown()
            torchrl_logger.setLevel(level)
        return DreamerHistory(
            evaluations=tuple(evaluations),
            steps=self.steps,
            updates=self.updates,
            stopped_early=stopped,
            time_s=time.perf_counter() - started,
            update_time_s=self.update_time_s,
        )

    def _train(self, buffer: ReplayBuffer) -> dict[str, float]:
        c = self.config
        if len(buffer) < learning_starts(c):
            return {}
        began = time.perf_counter()
        losses: dict[str, float] = {}
        for _ in range(c.updates_per_batch):
            losses = self.agent.update(buffer.sample().reshape(c.batch_size, c.seq_len))
            self.updates += 1
        self.update_time_s += time.perf_counter() - began
        self.losses.append((self.steps, losses))
        return losses

    def _evaluate(self, episodes: int, started: float) -> EvalPoint:
        began = time.perf_counter()
        found = self.agent.evaluate(episodes, seed=self.seed + EVAL_SEED_OFFSET)
        return EvalPoint.measured(
            [r for r, _ in found], timesteps=self.steps, started=started, began=began
        )


def _episode_return(data: Any) -> float | None:
    ended = int(data[("next", "done")].sum().item())
    if ended == 0:
        return None
    return float(data[("next", "reward")].sum().item()) / ended
