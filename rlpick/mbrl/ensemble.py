"""A probabilistic ensemble of MLPs: the dynamics model PETS and MBPO share.

Each member maps a normalised (observation, action) to a diagonal Gaussian over the
normalised target ``[next_obs - obs, reward]`` (the reward column only when
``learn_reward``). The members are one module with weights of shape ``(E, in, out)``, so a
forward pass over all of them is a handful of batched matmuls. The shape and the numbers
follow the reference code of PETS (Chua et al. 2018, arXiv 1805.12114, appendix A.1) and MBPO
(Janner et al. 2019, arXiv 1906.08253, appendix C), as mbrl-lib packages them
(``conf/dynamics_model/gaussian_mlp_ensemble.yaml``: 7 members, 4 hidden layers of 200, SiLU;
5 elites): log-variance soft-clamped between learned bounds started at -10 and 0.5 with a
0.01 penalty on their spread, Gaussian negative log-likelihood, bootstrapped training sets,
and early stopping when no member improves its holdout error by more than 1% for
``patience`` epochs, each member keeping its best snapshot.

Array layout: observations ``(N, obs_dim)``, actions ``(N, act_dim)``, rewards ``(N,)``;
model outputs ``(E, N, out)`` with ``out = obs_dim (+ 1)``, the reward last.
"""

from __future__ import annotations

import copy
import itertools
import math
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
import torch
from torch import Tensor, nn

Activation = Literal["silu", "relu", "tanh"]
ArrayOrTensor = np.ndarray[Any, Any] | Tensor

#: Where the learned log-variance bounds start (PETS and MBPO reference code).
MIN_LOGVAR, MAX_LOGVAR = -10.0, 0.5
#: Weight of the penalty that keeps the learned bounds tight (same source).
LOGVAR_BOUND_PENALTY = 0.01
#: A holdout improvement counts when the negative log-likelihood per output drops by more
#: than this many nats: the likelihood grows by more than 1% (MBPO's threshold, 1% of the
#: holdout MSE, stops while the variance heads are far from converged).
IMPROVEMENT = 0.01


@dataclass(frozen=True)
class EnsembleConfig:
    """How the ensemble is shaped and trained; defaults are MBPO's (see the module docstring)."""

    members: int = 7
    elites: int = 5
    hidden: int = 200
    layers: int = 4  # hidden layers
    activation: Activation = "silu"
    learning_rate: float = 1e-3
    weight_decay: float = 5e-5  # L2 on the weights (not the biases or log-variance bounds)
    batch_size: int = 256
    holdout_ratio: float = 0.2
    max_holdout: int = 5000  # MBPO caps the holdout set at 5000 rows
    max_epochs: int | None = None  # None: until ``patience`` epochs without improvement
    patience: int = 5  # epochs in which no member gains 1% holdout likelihood (IMPROVEMENT)
    learn_reward: bool = True

    def __post_init__(self) -> None:
        checks = (
            (self.members >= 1, "members must be >= 1"),
            (1 <= self.elites <= self.members, "elites must be between 1 and members"),
            (self.hidden >= 1, "hidden must be >= 1"),
            (self.layers >= 1, "layers must be >= 1"),
            (self.learning_rate > 0, "learning_rate must be > 0"),
            (self.weight_decay >= 0, "weight_decay must be >= 0"),
            (self.batch_size >= 1, "batch_size must be >= 1"),
            (0 <= self.holdout_ratio < 1, "holdout_ratio must be in [0, 1)"),
            (self.max_holdout >= 0, "max_holdout must be >= 0"),
            (self.max_epochs is None or self.max_epochs >= 1, "max_epochs must be >= 1"),
            (self.patience >= 1, "patience must be >= 1"),
        )
        for ok, message in checks:
            if not ok:
                raise ValueError(f"EnsembleConfig: {message}")


@dataclass(frozen=True)
class FitRound:
    """One training round: how long it ran and how well each member does on the holdout.

    ``holdout_mse`` is in standardised target units (each output column divided by its
    standard deviation in the training data), so 1.0 means no better than predicting the
    mean; it is the mean over the elites. Without a holdout (too few rows) the errors are
    measured on the training rows.
    """

    epochs: int
    train_loss: float  # mean Gaussian NLL of the last epoch, standardised units
    holdout_mse: float
    holdout_mse_per_member: tuple[float, ...]
    elites: tuple[int, ...]  # best first
    rows: int  # transitions the round trained on (training + holdout)
    time_s: float


class _Normaliser(nn.Module):
    """Per-column mean and standard deviation, kept as buffers so they save with the model."""

    mean: Tensor
    std: Tensor

    def __init__(self, size: int) -> None:
        super().__init__()
        self.register_buffer("mean", torch.zeros(size))
        self.register_buffer("std", torch.ones(size))

    def set(self, data: Tensor) -> None:
        self.mean.copy_(data.mean(0))
        # A constant column (e.g. a reward that never changed) must not divide by zero.
        self.std.copy_(data.std(0).clamp_min(1e-6) if len(data) > 1 else torch.ones_like(self.std))


class _Net(nn.Module):
    """E Gaussian MLPs as one module: weights ``(E, in, out)``, biases ``(E, 1, out)``."""

    def __init__(
        self, in_dim: int, out_dim: int, config: EnsembleConfig, generator: torch.Generator
    ) -> None:
        super().__init__()
        sizes = [in_dim] + [config.hidden] * config.layers + [2 * out_dim]
        self.weights = nn.ParameterList()
        self.biases = nn.ParameterList()
        for d_in, d_out in itertools.pairwise(sizes):
            w = torch.empty(config.members, d_in, d_out)
            # Truncated normal with std 1/(2 sqrt(fan_in)), as in the PETS/MBPO code.
            std = 1.0 / (2.0 * math.sqrt(d_in))
            nn.init.trunc_normal_(w, std=std, a=-2 * std, b=2 * std, generator=generator)
            self.weights.append(nn.Parameter(w))
            self.biases.append(nn.Parameter(torch.zeros(config.members, 1, d_out)))
        self.max_logvar = nn.Parameter(torch.full((out_dim,), MAX_LOGVAR))
        self.min_logvar = nn.Parameter(torch.full((out_dim,), MIN_LOGVAR))
        self.activation = {"silu": nn.functional.silu, "relu": torch.relu, "tanh": torch.tanh}[
            config.activation
        ]
        self.out_dim = out_dim

    def forward(self, x: Tensor, members: Tensor | None = None) -> tuple[Tensor, Tensor]:
        """Mean and log-variance, ``(G, M, out)`` each, for ``x`` of shape ``(G, M, in)``.

        Group g goes through member ``members[g]`` (all members in order when None).
        """
        last = len(self.weights) - 1
        for i, (w, b) in enumerate(zip(self.weights, self.biases, strict=True)):
            if members is not None:
                w, b = w[members], b[members]
            x = torch.baddbmm(b, x, w)
            if i < last:
                x = self.activation(x)
        mean, logvar = x[..., : self.out_dim], x[..., self.out_dim :]
        # Soft clamp: smooth, so the gradient still reaches the bounds themselves.
        logvar = self.max_logvar - nn.functional.softplus(self.max_logvar - logvar)
        logvar = self.min_logvar + nn.functional.softplus(logvar - self.min_logvar)
        return mean, logvar


class Ensemble:
    """A probabilistic ensemble dynamics model; see the module docstring for the layout."""

    def __init__(
        self,
        obs_dim: int,
        act_dim: int,
        config: EnsembleConfig | None = None,
        *,
        seed: int,
        device: str = "cpu",
    ) -> None:
        self.config = config or EnsembleConfig()
        self.obs_dim, self.act_dim = obs_dim, act_dim
        self.out_dim = obs_dim + (1 if self.config.learn_reward else 0)
        self.device = torch.device(device)
        self.seed = seed
        self._generator = torch.Generator().manual_seed(seed)
        self._rng = np.random.default_rng(seed)
        self.net = _Net(obs_dim + act_dim, self.out_dim, self.config, self._generator).to(
            self.device
        )
        self.in_norm = _Normaliser(obs_dim + act_dim).to(self.device)
        self.out_norm = _Normaliser(self.out_dim).to(self.device)
        self.elites: tuple[int, ...] = tuple(range(self.config.elites))
        self._all_members = torch.arange(self.config.members, device=self.device)
        self.trained = False

    # -- training ---------------------------------------------------------------------------

    def fit(
        self,
        obs: np.ndarray[Any, Any],
        act: np.ndarray[Any, Any],
        next_obs: np.ndarray[Any, Any],
        reward: np.ndarray[Any, Any] | None = None,
    ) -> FitRound:
        """Train on all the data so far (a new holdout split each round); choose the elites.

        Training resumes from the current weights, as PETS and MBPO do between rounds; the
        normalisers are reset from this round's training rows.
        """
        started = time.perf_counter()
        cfg = self.config
        if self.config.learn_reward and reward is None:
            raise ValueError("fit: this ensemble learns the reward, so reward is required")
        x_all = self._tensor(np.concatenate([_rows(obs), _rows(act)], axis=1))
        target = _rows(next_obs) - _rows(obs)
        if cfg.learn_reward:
            assert reward is not None
            target = np.concatenate([target, np.asarray(reward, dtype=np.float64)[:, None]], 1)
        y_all = self._tensor(target)
        rows = len(x_all)
        if rows == 0:
            raise ValueError("fit: no transitions to train on")

        order = torch.as_tensor(self._rng.permutation(rows), device=self.device)
        n_holdout = min(int(rows * cfg.holdout_ratio), cfg.max_holdout)
        hold, train = order[:n_holdout], order[n_holdout:]
        self.in_norm.set(x_all[train])
        self.out_norm.set(y_all[train])
        x_train, y_train = self._norm_x(x_all[train]), self.out_norm_apply(y_all[train])
        if n_holdout:
            x_hold, y_hold = self._norm_x(x_all[hold]), self.out_norm_apply(y_all[hold])
        else:
            x_hold, y_hold = x_train, y_train

        decay: list[Tensor] = list(self.net.weights)
        no_decay: list[Tensor] = [*self.net.biases, self.net.max_logvar, self.net.min_logvar]
        groups: list[dict[str, Any]] = [
            {"params": decay, "weight_decay": cfg.weight_decay},
            {"params": no_decay},
        ]
        optimiser = torch.optim.Adam(groups, lr=cfg.learning_rate)
        n_train = len(x_train)
        # Each member trains on its own bootstrap resample of the training rows (PETS).
        bootstrap = torch.randint(n_train, (cfg.members, n_train), generator=self._generator).to(
            self.device
        )

        # As in MBPO, the first epoch always counts as an improvement (best starts at inf).
        best = torch.full((cfg.members,), math.inf, device=self.device)
        best_state = copy.deepcopy(self.net.state_dict())
        epochs = since_improved = 0
        train_loss = math.nan
        while cfg.max_epochs is None or epochs < cfg.max_epochs:
            epochs += 1
            shuffle = torch.argsort(
                torch.rand(cfg.members, n_train, generator=self._generator), dim=1
            ).to(self.device)
            idx = torch.gather(bootstrap, 1, shuffle)
            losses = []
            for start in range(0, n_train, cfg.batch_size):
                batch = idx[:, start : start + cfg.batch_size]
                loss = self._nll(x_train[batch], y_train[batch])
                optimiser.zero_grad()
                (loss + LOGVAR_BOUND_PENALTY * self._bound_spread()).backward()  # type: ignore[no-untyped-call]
                optimiser.step()
                losses.append(loss.item())
            train_loss = float(np.mean(losses)) / cfg.members
            score = self._holdout_nll(x_hold, y_hold)
            improved = score < best - IMPROVEMENT
            if bool(improved.any()):
                for name, value in self.net.state_dict().items():
                    # Weights and biases are per member: keep the improved members' slices
                    # and leave the others at their best snapshot.
                    if name.startswith(("weights.", "biases.")):
                        best_state[name][improved] = value[improved].detach().clone()
                best = torch.where(improved, score, best)
                since_improved = 0
            else:
                since_improved += 1
            if since_improved >= cfg.patience:
                break
        # The shared bounds are not per member: keep the latest ones with the best weights.
        for name in ("max_logvar", "min_logvar"):
            best_state[name] = self.net.state_dict()[name].clone()
        self.net.load_state_dict(best_state)
        per_member = self._holdout_mse(x_hold, y_hold)
        ranking = torch.argsort(per_member).tolist()
        self.elites = tuple(int(i) for i in ranking[: cfg.elites])
        self.trained = True
        return FitRound(
            epochs=epochs,
            train_loss=train_loss,
            holdout_mse=float(per_member[list(self.elites)].mean()),
            holdout_mse_per_member=tuple(float(v) for v in per_member),
            elites=self.elites,
            rows=rows,
            time_s=time.perf_counter() - started,
        )

    def _nll(self, x: Tensor, y: Tensor) -> Tensor:
        """Gaussian NLL (without the constant), averaged over rows and outputs, summed over
        members so each member's gradient is its own loss's."""
        mean, logvar = self._forward(x)
        per_member = (((mean - y) ** 2) * torch.exp(-logvar) + logvar).mean(dim=(1, 2))
        return per_member.sum()

    def _bound_spread(self) -> Tensor:
        return self.net.max_logvar.sum() - self.net.min_logvar.sum()

    @torch.no_grad()
    def _holdout_nll(self, x: Tensor, y: Tensor) -> Tensor:
        mean, logvar = self._forward(x.expand(self.config.members, *x.shape))
        return (((mean - y) ** 2) * torch.exp(-logvar) + logvar).mean(dim=(1, 2)) / 2

    @torch.no_grad()
    def _holdout_mse(self, x: Tensor, y: Tensor) -> Tensor:
        mean, _ = self._forward(x.expand(self.config.members, *x.shape))
        return ((mean - y) ** 2).mean(dim=(1, 2))

    # -- prediction -------------------------------------------------------------------------

    @torch.no_grad()
    def predict(self, obs: ArrayOrTensor, act: ArrayOrTensor) -> tuple[Tensor, Tensor]:
        """Every member's Gaussian in raw units: mean and variance, ``(E, N, out)`` each.

        The mean is of ``[next_obs, reward]`` (the observation change added back to ``obs``).
        Epistemic uncertainty is the variance of the members' means over dimension 0.
        """
        o, a = self._tensor(obs), self._tensor(act)
        x = self._norm_x(torch.cat([o, a], dim=-1))
        mean_n, logvar = self._forward(x.expand(self.config.members, *x.shape))
        mean = mean_n * self.out_norm.std + self.out_norm.mean
        mean[..., : self.obs_dim] += o
        var = torch.exp(logvar) * self.out_norm.std**2
        return mean, var

    @torch.no_grad()
    def sample(
        self, obs: ArrayOrTensor, act: ArrayOrTensor, *, member: Tensor, generator: torch.Generator
    ) -> tuple[Tensor, Tensor | None]:
        """One sampled step per row, row i through member ``member[i]``.

        Returns ``(next_obs (N, obs_dim), reward (N,))``; reward is None when the ensemble
        does not learn it.
        """
        o, a = self._tensor(obs), self._tensor(act)
        next_obs = torch.empty_like(o)
        reward = torch.empty(len(o), device=self.device) if self.config.learn_reward else None
        # One batched pass per member used: at most E small matmul chains, no wasted rows.
        for m in torch.unique(member).tolist():
            rows = (member == m).nonzero(as_tuple=True)[0]
            members = torch.tensor([m], device=self.device)
            n_obs, n_rew = self.sample_grouped(
                o[rows][None], a[rows][None], members=members, generator=generator
            )
            next_obs[rows] = n_obs[0]
            if reward is not None and n_rew is not None:
                reward[rows] = n_rew[0]
        return next_obs, reward

    @torch.no_grad()
    def sample_grouped(
        self, obs: Tensor, act: Tensor, *, members: Tensor, generator: torch.Generator
    ) -> tuple[Tensor, Tensor | None]:
        """One sampled step for ``(G, M, ·)`` inputs, group g through member ``members[g]``.

        The fast path for planners whose particles each keep one member (TS-inf): no
        gathering of rows. Returns ``(next_obs (G, M, obs_dim), reward (G, M))``.
        """
        x = self._norm_x(torch.cat([obs, act], dim=-1))
        if len(members) == self.config.members and torch.equal(members, self._all_members):
            members_or_all = None  # every member in order: skip gathering the weights
        else:
            members_or_all = members
        mean, logvar = self._forward(x, members_or_all)
        noise = torch.randn(mean.shape, generator=generator).to(self.device)
        out = (mean + torch.exp(0.5 * logvar) * noise) * self.out_norm.std + self.out_norm.mean
        next_obs = obs + out[..., : self.obs_dim]
        reward = out[..., self.obs_dim] if self.config.learn_reward else None
        return next_obs, reward

    def random_elites(self, n: int, generator: torch.Generator) -> Tensor:
        """``n`` member indices drawn uniformly from the elites (a long tensor)."""
        elites = torch.tensor(self.elites, device=self.device)
        return elites[torch.randint(len(elites), (n,), generator=generator).to(self.device)]

    # -- persistence ------------------------------------------------------------------------

    def state_dict(self) -> dict[str, Any]:
        """Everything needed to rebuild the model: sizes, config, weights, normalisers, elites."""
        return {
            "obs_dim": self.obs_dim,
            "act_dim": self.act_dim,
            "config": asdict(self.config),
            "seed": self.seed,
            "net": self.net.state_dict(),
            "in_norm": self.in_norm.state_dict(),
            "out_norm": self.out_norm.state_dict(),
            "elites": list(self.elites),
            "trained": self.trained,
        }

    def load_state_dict(self, state: dict[str, Any]) -> None:
        if (state["obs_dim"], state["act_dim"]) != (self.obs_dim, self.act_dim):
            raise ValueError(
                f"load_state_dict: saved for obs_dim={state['obs_dim']}, "
                f"act_dim={state['act_dim']}, not {self.obs_dim}, {self.act_dim}"
            )
        self.net.load_state_dict(state["net"])
        self.in_norm.load_state_dict(state["in_norm"])
        self.out_norm.load_state_dict(state["out_norm"])
        self.elites = tuple(int(e) for e in state["elites"])
        self.trained = bool(state["trained"])

    def save(self, path: str | Path) -> None:
        torch.save(self.state_dict(), Path(path))

    @classmethod
    def load(cls, path: str | Path, *, device: str = "cpu") -> Ensemble:
        state = torch.load(Path(path), map_location=device, weights_only=True)
        ensemble = cls(
            state["obs_dim"],
            state["act_dim"],
            EnsembleConfig(**state["config"]),
            seed=state["seed"],
            device=device,
        )
        ensemble.load_state_dict(state)
        return ensemble

    # -- helpers ----------------------------------------------------------------------------

    def _forward(self, x: Tensor, members: Tensor | None = None) -> tuple[Tensor, Tensor]:
        out: tuple[Tensor, Tensor] = self.net(x, members)
        return out

    def _tensor(self, data: ArrayOrTensor) -> Tensor:
        return torch.as_tensor(data, dtype=torch.float32, device=self.device)

    def _norm_x(self, x: Tensor) -> Tensor:
        return (x - self.in_norm.mean) / self.in_norm.std

    def out_norm_apply(self, y: Tensor) -> Tensor:
        """``y`` (raw ``[delta_obs, reward]``) in the standardised units the heads predict."""
        return (y - self.out_norm.mean) / self.out_norm.std


def _rows(data: np.ndarray[Any, Any]) -> np.ndarray[Any, Any]:
    """``data`` as float64 rows: a 1-D array is one column per row."""
    array = np.asarray(data, dtype=np.float64)
    return array[:, None] if array.ndim == 1 else array
