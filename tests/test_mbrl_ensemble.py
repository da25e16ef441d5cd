"""The probabilistic ensemble against a known linear-Gaussian system (real torch fits)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from rlpick.mbrl.ensemble import Ensemble, EnsembleConfig, FitRound  # noqa: E402

A = np.array([[1.0, 0.1], [-0.2, 0.9]])
B = np.array([[0.0], [0.5]])
C = np.array([1.0, -0.5])  # reward = C @ s + 0.3 * a
NOISE_STD = 0.05

SMALL = EnsembleConfig(members=5, elites=3, hidden=64, layers=2)


@pytest.fixture(autouse=True)
def _one_thread() -> Any:
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)


def linear_data(
    n: int, rng: np.random.Generator, scale: float = 1.0
) -> tuple[np.ndarray[Any, Any], ...]:
    obs = rng.uniform(-scale, scale, (n, 2))
    act = rng.uniform(-scale, scale, (n, 1))
    next_obs = obs @ A.T + act @ B.T + rng.normal(0, NOISE_STD, (n, 2))
    reward = obs @ C + 0.3 * act[:, 0] + rng.normal(0, NOISE_STD, n)
    return obs, act, next_obs, reward


@pytest.fixture(scope="module")
def fitted() -> tuple[Ensemble, FitRound]:
    torch.set_num_threads(1)
    ensemble = Ensemble(2, 1, SMALL, seed=0)
    fit = ensemble.fit(*linear_data(3000, np.random.default_rng(0)))
    return ensemble, fit


def test_fits_a_linear_gaussian_system(fitted: tuple[Ensemble, FitRound]) -> None:
    ensemble, fit = fitted
    obs, act, _, _ = linear_data(500, np.random.default_rng(1))
    mean, var = ensemble.predict(obs, act)
    elites = list(fit.elites)
    true_next = obs @ A.T + act @ B.T
    true_reward = obs @ C + 0.3 * act[:, 0]
    predicted = mean[elites].mean(0).numpy()
    # The mean is the noise-free system: errors well below the noise std.
    assert np.abs(predicted[:, :2] - true_next).mean() < 0.015
    assert np.abs(predicted[:, 2] - true_reward).mean() < 0.015
    # The learned (aleatoric) variance is the noise variance, within 25%.
    learned = var[elites].mean(dim=(0, 1)).numpy()
    assert learned == pytest.approx(np.full(3, NOISE_STD**2), rel=0.25)
    # The holdout error is the noise floor (in standardised units), and the round reports
    # what it did.
    floor = float((NOISE_STD**2 / ensemble.out_norm.std**2).mean())
    assert fit.holdout_mse == pytest.approx(floor, rel=0.15)
    assert fit.rows == 3000
    assert fit.epochs >= SMALL.patience
    assert len(fit.holdout_mse_per_member) == SMALL.members


def test_variance_grows_away_from_the_data(fitted: tuple[Ensemble, FitRound]) -> None:
    ensemble, fit = fitted
    rng = np.random.default_rng(2)
    near_obs, near_act, _, _ = linear_data(200, rng, scale=0.8)
    far_obs = np.sign(rng.uniform(-1, 1, (200, 2))) * 5.0  # |x| = 5, data was |x| < 1
    far_act = np.sign(rng.uniform(-1, 1, (200, 1))) * 5.0
    elites = list(fit.elites)

    def epistemic(obs: np.ndarray[Any, Any], act: np.ndarray[Any, Any]) -> float:
        mean, _ = ensemble.predict(obs, act)
        return float(mean[elites].var(0).mean())

    def total(obs: np.ndarray[Any, Any], act: np.ndarray[Any, Any]) -> float:
        mean, var = ensemble.predict(obs, act)
        return float((mean[elites].var(0) + var[elites].mean(0)).mean())

    assert epistemic(far_obs, far_act) > 20 * epistemic(near_obs, near_act)
    assert total(far_obs, far_act) > 5 * total(near_obs, near_act)


def test_elites_are_the_best_holdout_members(fitted: tuple[Ensemble, FitRound]) -> None:
    _, fit = fitted
    per_member = np.array(fit.holdout_mse_per_member)
    assert fit.elites == tuple(int(i) for i in np.argsort(per_member)[: SMALL.elites])
    assert fit.holdout_mse == pytest.approx(per_member[list(fit.elites)].mean())
    assert max(per_member[list(fit.elites)]) <= min(np.delete(per_member, list(fit.elites)))


def test_elites_avoid_a_broken_member() -> None:
    """A member whose weights are wrecked after the fit is never chosen as an elite."""
    config = EnsembleConfig(members=4, elites=2, hidden=32, layers=2, max_epochs=30)
    ensemble = Ensemble(2, 1, config, seed=3)
    data = linear_data(600, np.random.default_rng(3))
    ensemble.fit(*data)
    with torch.no_grad():
        for w in ensemble.net.weights:
            w[1].normal_(0, 3.0)
    # One more epoch is far too little to repair member 1; the elites are chosen again.
    refit = Ensemble(2, 1, replace(config, max_epochs=1), seed=3)
    refit.load_state_dict(ensemble.state_dict())
    fit = refit.fit(*data)
    assert 1 not in fit.elites
    assert fit.holdout_mse_per_member[1] == max(fit.holdout_mse_per_member)


def test_save_load_round_trip(fitted: tuple[Ensemble, FitRound], tmp_path: Path) -> None:
    ensemble, _ = fitted
    path = tmp_path / "model.pt"
    ensemble.save(path)
    loaded = Ensemble.load(path)
    obs, act, _, _ = linear_data(50, np.random.default_rng(4))
    for a, b in zip(ensemble.predict(obs, act), loaded.predict(obs, act), strict=True):
        assert torch.equal(a, b)
    assert loaded.elites == ensemble.elites
    assert loaded.config == ensemble.config
    member = ensemble.random_elites(50, torch.Generator().manual_seed(0))
    first = ensemble.sample(obs, act, member=member, generator=torch.Generator().manual_seed(5))
    second = loaded.sample(obs, act, member=member, generator=torch.Generator().manual_seed(5))
    assert torch.equal(first[0], second[0])


def test_sample_goes_through_the_named_member(fitted: tuple[Ensemble, FitRound]) -> None:
    ensemble, _ = fitted
    obs, act, _, _ = linear_data(400, np.random.default_rng(5))
    member = ensemble.random_elites(400, torch.Generator().manual_seed(1))
    assert set(member.tolist()) <= set(ensemble.elites)
    next_obs, reward = ensemble.sample(
        obs, act, member=member, generator=torch.Generator().manual_seed(2)
    )
    mean, var = ensemble.predict(obs, act)
    rows = torch.arange(400)
    z = (next_obs - mean[member, rows, :2]) / var[member, rows, :2].sqrt()
    # Draws around the chosen member's mean with its variance: standard normal residuals.
    assert abs(float(z.mean())) < 0.15
    assert float(z.std()) == pytest.approx(1.0, abs=0.15)
    assert reward is not None and reward.shape == (400,)


def test_without_reward_sample_returns_none() -> None:
    config = EnsembleConfig(
        members=2, elites=1, hidden=16, layers=1, max_epochs=3, learn_reward=False
    )
    ensemble = Ensemble(2, 1, config, seed=0)
    obs, act, next_obs, _ = linear_data(200, np.random.default_rng(6))
    fit = ensemble.fit(obs, act, next_obs)
    assert fit.epochs == 3
    mean, _ = ensemble.predict(obs, act)
    assert mean.shape == (2, 200, 2)
    member = torch.zeros(200, dtype=torch.long)
    next_sample, reward = ensemble.sample(
        obs, act, member=member, generator=torch.Generator().manual_seed(0)
    )
    assert reward is None and next_sample.shape == (200, 2)


def test_same_seed_same_model() -> None:
    config = EnsembleConfig(members=2, elites=1, hidden=16, layers=1, max_epochs=5)
    data = linear_data(300, np.random.default_rng(7))
    fits = [Ensemble(2, 1, config, seed=11).fit(*data) for _ in range(2)]
    assert fits[0].holdout_mse_per_member == fits[1].holdout_mse_per_member


def test_bad_config_is_refused() -> None:
    with pytest.raises(ValueError, match="elites must be between 1 and members"):
        EnsembleConfig(members=3, elites=4)
