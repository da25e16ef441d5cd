"""Known reward and termination functions against the real gymnasium envs."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

torch = pytest.importorskip("torch")
gym = pytest.importorskip("gymnasium")

from rlpick.errors import UsageError  # noqa: E402
from rlpick.mbrl.known import KNOWN, load_function  # noqa: E402


def batch(rows: list[Any]) -> Any:
    return torch.as_tensor(np.array(rows), dtype=torch.float32)


def test_pendulum_reward_is_the_envs_own() -> None:
    env = gym.make("Pendulum-v1")
    rng = np.random.default_rng(0)
    obs, _ = env.reset(seed=0)
    rows: list[tuple[Any, Any, Any]] = []
    rewards, ends = [], []
    for _ in range(200):
        # Some torques outside [-2, 2]: the env clips them before the cost, so must we.
        act = rng.uniform(-3.0, 3.0, size=1).astype(np.float32)
        next_obs, reward, terminated, truncated, _ = env.step(act)
        rows.append((obs, act, next_obs))
        rewards.append(reward)
        ends.append(terminated)
        obs = next_obs
        if terminated or truncated:
            obs, _ = env.reset()
    model = KNOWN["Pendulum-v1"]
    o, a, n = (batch([r[i] for r in rows]) for i in range(3))
    # float32 observations vs the env's float64 state: agreement to ~1e-5 relative.
    np.testing.assert_allclose(model.reward(o, a, n).numpy(), rewards, rtol=1e-4, atol=1e-4)
    assert not model.done(o, a, n).any() and not any(ends)
    assert "Pendulum-v1" in model.source


def test_mountain_car_reward_and_termination_are_the_envs_own() -> None:
    env = gym.make("MountainCarContinuous-v0")
    rng = np.random.default_rng(1)
    env.reset(seed=1)
    rows: list[tuple[Any, Any, Any]] = []
    rewards, ends = [], []
    for _ in range(300):
        # Start each step near the goal half the time, so reaching it is common; the
        # environment's own dynamics decide whether a step gets there.
        if rng.random() < 0.5:
            state = [rng.uniform(0.35, 0.6), rng.uniform(-0.07, 0.07)]
        else:
            state = [rng.uniform(-1.2, 0.6), rng.uniform(-0.07, 0.07)]
        env.unwrapped.state = np.array(state, dtype=np.float32)
        obs = env.unwrapped.state.copy()
        act = rng.uniform(-1.5, 1.5, size=1).astype(np.float32)
        next_obs, reward, terminated, _, _ = env.step(act)
        rows.append((obs, act, next_obs))
        rewards.append(reward)
        ends.append(terminated)
    model = KNOWN["MountainCarContinuous-v0"]
    o, a, n = (batch([r[i] for r in rows]) for i in range(3))
    assert 50 < sum(ends) < 250  # both outcomes are well represented
    assert model.done(o, a, n).tolist() == ends
    np.testing.assert_allclose(model.reward(o, a, n).numpy(), rewards, rtol=1e-5, atol=1e-5)


def test_inverted_pendulum_termination_is_the_envs_own() -> None:
    pytest.importorskip("mujoco")
    env = gym.make("InvertedPendulum-v5")
    rng = np.random.default_rng(2)
    obs, _ = env.reset(seed=2)
    rows, rewards, ends = [], [], []
    for _ in range(300):
        act = rng.uniform(-3.0, 3.0, size=1).astype(np.float32)
        next_obs, reward, terminated, truncated, _ = env.step(act)
        rows.append((obs, act, next_obs))
        rewards.append(reward)
        ends.append(terminated)
        obs = next_obs if not (terminated or truncated) else env.reset()[0]
    model = KNOWN["InvertedPendulum-v5"]
    o, a, n = (batch([r[i] for r in rows]) for i in range(3))
    assert any(ends)
    assert model.done(o, a, n).tolist() == ends
    np.testing.assert_allclose(model.reward(o, a, n).numpy(), rewards)


def test_load_function_finds_a_users_function(tmp_path: Path, monkeypatch: Any) -> None:
    (tmp_path / "my_model.py").write_text(
        "def reward(obs, act, next_obs):\n    return -(obs ** 2).sum(1)\nNOT_A_FUNCTION = 3\n"
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    fn = load_function("my_model:reward")
    assert fn(torch.ones(2, 3), None, None).tolist() == [-3.0, -3.0]
    with pytest.raises(UsageError, match="expected module:function"):
        load_function("my_model")
    with pytest.raises(UsageError, match="cannot import module 'no_such_module_xyz'"):
        load_function("no_such_module_xyz:f")
    with pytest.raises(UsageError, match="has no attribute 'missing'"):
        load_function("my_model:missing")
    with pytest.raises(UsageError, match=r"--done 'my_model:NOT_A_FUNCTION': .* is a int"):
        load_function("my_model:NOT_A_FUNCTION", flag="--done")
    sys.modules.pop("my_model", None)
