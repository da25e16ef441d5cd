"""PETS end to end on the real Pendulum-v1, with tiny budgets."""

from __future__ import annotations

from typing import Any

import pytest

torch = pytest.importorskip("torch")
gym = pytest.importorskip("gymnasium")

from rlpick.mbrl.cem import CEMConfig  # noqa: E402
from rlpick.mbrl.ensemble import EnsembleConfig  # noqa: E402
from rlpick.mbrl.pets import EvalPoint, PetsConfig, PetsTrainer  # noqa: E402

TINY = PetsConfig(
    ensemble=EnsembleConfig(members=3, elites=3, hidden=32, layers=2, max_epochs=20),
    cem=CEMConfig(horizon=8, population=40, elites=4, iterations=2, particles=3),
    random_steps=100,
    train_every=100,
)


@pytest.fixture(autouse=True)
def _one_thread() -> Any:
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)


def pendulum() -> Any:
    # 50-step episodes: evaluation episodes are planned step by step, and dominate the time.
    return gym.make("Pendulum-v1", max_episode_steps=50)


@pytest.mark.parametrize("reward", ["known", "learned"])
def test_a_tiny_run_on_pendulum(reward: str) -> None:
    config = PetsConfig(**{**TINY.__dict__, "reward": reward})
    trainer = PetsTrainer(pendulum, config, seed=0)
    calls: list[tuple[int, Any]] = []
    history = trainer.run(
        300, eval_every=150, eval_episodes=1, on_step=lambda s, r: calls.append((s, r))
    )
    assert history.steps == trainer.steps == 300  # evaluation steps are not counted
    assert [p.timesteps for p in history.evaluations] == [150, 300]
    assert all(-600 < p.mean <= 0 and p.episodes == 1 for p in history.evaluations)
    assert history.evaluations[0].time_s < history.evaluations[1].time_s
    # Fits after the random steps, then every 100 steps: at 100, 200 and 300.
    assert len(history.rounds) == 3 and [r.rows for r in history.rounds] == [100, 200, 300]
    assert trainer.ensemble.config.learn_reward is (reward == "learned")
    assert [s for s, _ in calls] == list(range(1, 301))
    assert calls[98][1] is None and calls[99][1] is history.rounds[0]
    action = trainer.act(trainer.env.reset(seed=1)[0])
    assert action.shape == (1,) and -2.0 <= float(action[0]) <= 2.0


def test_on_eval_stops_early_and_refits_at_episode_ends() -> None:
    config = PetsConfig(**{**TINY.__dict__, "train_every": None})
    trainer = PetsTrainer(pendulum, config, seed=1)
    seen: list[EvalPoint] = []

    def stop_at_second(point: EvalPoint) -> bool:
        seen.append(point)
        return len(seen) == 2

    history = trainer.run(1000, eval_every=100, eval_episodes=1, on_eval=stop_at_second)
    assert history.stopped_early and history.steps == 200
    assert len(history.evaluations) == 2
    # First fit after the 100 random steps, then at every (50-step) episode end.
    assert [r.rows for r in history.rounds] == [100, 150, 200]


def test_a_terminating_env_with_its_known_termination() -> None:
    trainer = PetsTrainer(lambda: gym.make("MountainCarContinuous-v0"), TINY, seed=2)
    history = trainer.run(120, eval_every=0, eval_episodes=1)
    assert history.steps == 120 and history.evaluations == ()
    assert [r.rows for r in history.rounds] == [100]


def test_discrete_actions_and_unknown_rewards_are_refused() -> None:
    with pytest.raises(ValueError, match="continuous"):
        PetsTrainer(lambda: gym.make("CartPole-v1"), TINY, seed=0)
    from gymnasium.envs.classic_control.pendulum import PendulumEnv

    # Made without the registry, the env has no id to look a known reward up by.
    with pytest.raises(ValueError, match="no known reward function for None"):
        PetsTrainer(PendulumEnv, TINY, seed=0)
    learned = PetsTrainer(PendulumEnv, PetsConfig(reward="learned", done="never"), seed=0)
    assert learned.reward_fn is None and learned.ensemble.config.learn_reward
