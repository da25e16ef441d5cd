"""MBPO's rollout schedule and branched rollouts through a real, fitted ensemble."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from rlpick.mbrl.ensemble import Ensemble, EnsembleConfig  # noqa: E402
from rlpick.mbrl.known import never_done  # noqa: E402
from rlpick.mbrl.mbpo import branched_rollout, rollout_length  # noqa: E402

A = np.array([[1.0, 0.1], [0.0, 1.0]])  # a double integrator, dt = 0.1
B = np.array([[0.0], [0.1]])
K = np.array([[0.5, 0.8]])  # a stabilising linear policy a = -K s


def policy(obs: np.ndarray[Any, Any]) -> np.ndarray[Any, Any]:
    return -obs @ K.T


def true_step(obs: np.ndarray[Any, Any]) -> np.ndarray[Any, Any]:
    return obs @ A.T + policy(obs) @ B.T


@pytest.mark.parametrize(
    ("epoch", "expected"),
    [(0, 1), (20, 1), (21, 1), (24, 2), (60, 13), (99, 24), (100, 25), (500, 25)],
)
def test_rollout_length_follows_the_linear_schedule(epoch: int, expected: int) -> None:
    # MBPO's Ant schedule: 1 until epoch 20, then linearly to 25 at epoch 100 (truncated).
    assert rollout_length(epoch, (20, 100, 1, 25)) == expected


def test_a_constant_schedule_and_bad_schedules() -> None:
    assert {rollout_length(e, (1, 15, 1, 1)) for e in range(40)} == {1}
    with pytest.raises(ValueError, match="lengths must be >= 1"):
        rollout_length(0, (1, 15, 0, 1))
    with pytest.raises(ValueError, match="max_epoch must be >= min_epoch"):
        rollout_length(0, (15, 1, 1, 5))


@pytest.fixture(scope="module")
def exact_model() -> Ensemble:
    """The real Ensemble fitted on noiseless data from the linear system: near exact."""
    torch.set_num_threads(1)
    rng = np.random.default_rng(0)
    obs = rng.uniform(-1.5, 1.5, (3000, 2))
    act = rng.uniform(-2.0, 2.0, (3000, 1))
    next_obs = obs @ A.T + act @ B.T
    reward = -(obs**2).sum(1)
    config = EnsembleConfig(members=3, elites=2, hidden=64, layers=2, patience=10)
    ensemble = Ensemble(2, 1, config, seed=0)
    ensemble.fit(obs, act, next_obs, reward)
    return ensemble


def test_rollouts_follow_the_system(exact_model: Ensemble) -> None:
    start = np.random.default_rng(1).uniform(-1.0, 1.0, (200, 2))
    out = branched_rollout(
        exact_model,
        start,
        policy,
        5,
        done_fn=never_done,
        generator=torch.Generator().manual_seed(0),
    )
    assert len(out) == 5 * 200 and not out.terminated.any()
    # Rows are step-major: step t's 200 rows follow step t-1's, in the same order.
    expected = start
    for t in range(5):
        rows = slice(200 * t, 200 * (t + 1))
        np.testing.assert_allclose(out.obs[rows], expected, atol=0.03 * (t + 1))
        np.testing.assert_allclose(out.act[rows], policy(out.obs[rows]), rtol=1e-5, atol=1e-6)
        # The learned reward, which the ensemble models, is -|s|^2 of the step's state.
        error = np.abs(out.reward[rows] - (-(out.obs[rows] ** 2).sum(1)))
        assert error.mean() < 0.02 and error.max() < 0.1
        expected = true_step(expected)
    np.testing.assert_allclose(out.next_obs[-200:], expected, atol=0.15)


def test_terminated_rows_stop_there(exact_model: Ensemble) -> None:
    start = np.column_stack([np.linspace(-1.0, 0.85, 100), np.full(100, 1.0)])

    def done(obs: Any, act: Any, next_obs: Any) -> Any:
        return next_obs[:, 0] > 0.9

    def known_reward(obs: Any, act: Any, next_obs: Any) -> Any:
        return torch.full((len(obs),), 7.0)

    out = branched_rollout(
        exact_model,
        start,
        policy,
        8,
        done_fn=done,
        reward_fn=known_reward,
        generator=torch.Generator().manual_seed(1),
    )
    assert out.terminated.any() and not out.terminated.all()
    np.testing.assert_array_equal(out.terminated, out.next_obs[:, 0] > 0.9)
    # No row starts from a terminal state: terminated trajectories were not continued.
    assert not (out.obs[:, 0] > 0.9).any()
    assert (out.reward == 7.0).all()  # the known reward, not the model's
    # Step-major layout: step t holds one row per trajectory still alive; the true system
    # ends about as many trajectories at each step (the model is near exact).
    blocks, first, alive = [], 0, 100
    truth, true_alive = [], start
    while alive and len(blocks) < 8:
        block = out.terminated[first : first + alive]
        blocks.append(int(block.sum()))
        first, alive = first + alive, alive - int(block.sum())
        nxt = true_step(true_alive)
        truth.append(int((nxt[:, 0] > 0.9).sum()))
        true_alive = nxt[nxt[:, 0] <= 0.9]
    assert first == len(out)
    assert sum(blocks) == out.terminated.sum()
    assert np.abs(np.array(blocks) - np.array(truth[: len(blocks)])).max() <= 2


def test_a_model_without_reward_needs_a_reward_function() -> None:
    config = EnsembleConfig(members=2, elites=1, hidden=8, layers=1, learn_reward=False)
    ensemble = Ensemble(2, 1, config, seed=0)
    with pytest.raises(ValueError, match="give reward_fn"):
        branched_rollout(
            ensemble,
            np.zeros((3, 2)),
            policy,
            2,
            done_fn=never_done,
            generator=torch.Generator().manual_seed(0),
        )
    empty = branched_rollout(
        ensemble,
        np.zeros((0, 2)),
        policy,
        2,
        done_fn=never_done,
        reward_fn=lambda o, a, n: torch.zeros(len(o)),
        generator=torch.Generator().manual_seed(0),
    )
    assert len(empty) == 0 and empty.act.shape == (0, 1)
