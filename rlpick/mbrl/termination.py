"""A learned termination classifier for imagined rollouts, when no rule is known.

MBPO's own code hard-codes a termination function per MuJoCo task; for an env rlpick has no
rule for, this small MLP learns ``P(terminated | obs, act, next_obs)`` from the real data
(time-limit truncations are not terminations), with the positive class weighted up because
endings are rare. While no real episode has terminated it predicts "never" and says so.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import Tensor, nn


class TerminationModel:
    """``fit`` on real transitions, ``predict`` a bool per imagined one."""

    def __init__(
        self, obs_dim: int, act_dim: int, *, seed: int, hidden: int = 64, epochs: int = 20
    ) -> None:
        self.obs_dim, self.act_dim = obs_dim, act_dim
        self.epochs = epochs
        self._generator = torch.Generator().manual_seed(seed)
        torch.manual_seed(seed)
        size = 2 * obs_dim + act_dim
        self.net = nn.Sequential(
            nn.Linear(size, hidden),
            nn.SiLU(),
            nn.Linear(hidden, hidden),
            nn.SiLU(),
            nn.Linear(hidden, 1),
        )
        self.mean = torch.zeros(size)
        self.std = torch.ones(size)
        self.seen_ending = False

    def _inputs(self, obs: Any, act: Any, next_obs: Any) -> Tensor:
        parts = [torch.as_tensor(np.asarray(x), dtype=torch.float32) for x in (obs, act, next_obs)]
        return (torch.cat(parts, dim=-1) - self.mean) / self.std

    def fit(
        self, obs: np.ndarray, act: np.ndarray, next_obs: np.ndarray, terminated: np.ndarray
    ) -> float:
        """Train on all real data so far; returns the last epoch's loss (0 with no endings)."""
        labels = torch.as_tensor(np.asarray(terminated, dtype=np.float32)).reshape(-1, 1)
        self.seen_ending = bool(labels.sum() > 0)
        if not self.seen_ending:
            return 0.0
        raw = torch.cat(
            [torch.as_tensor(np.asarray(x), dtype=torch.float32) for x in (obs, act, next_obs)], -1
        )
        self.mean, self.std = raw.mean(0), raw.std(0).clamp_min(1e-6)
        x = (raw - self.mean) / self.std
        positives = float(labels.sum())
        weight = torch.tensor((len(labels) - positives) / positives)
        loss_fn = nn.BCEWithLogitsLoss(pos_weight=weight)
        optimiser = torch.optim.Adam(self.net.parameters(), lr=1e-3)
        loss = torch.tensor(0.0)
        for _ in range(self.epochs):
            order = torch.randperm(len(x), generator=self._generator)
            for start in range(0, len(x), 256):
                rows = order[start : start + 256]
                loss = loss_fn(self.net(x[rows]), labels[rows])
                optimiser.zero_grad()
                loss.backward()
                optimiser.step()
        return float(loss.detach())

    @torch.no_grad()
    def predict(self, obs: Tensor, act: Tensor, next_obs: Tensor) -> Tensor:
        if not self.seen_ending:
            return torch.zeros(len(obs), dtype=torch.bool)
        logits: Tensor = self.net(self._inputs(obs, act, next_obs))
        return logits.squeeze(-1) > 0

    def save(self, path: Path) -> None:
        torch.save(
            {
                "net": self.net.state_dict(),
                "mean": self.mean,
                "std": self.std,
                "seen_ending": self.seen_ending,
                "sizes": (self.obs_dim, self.act_dim),
            },
            path,
        )
