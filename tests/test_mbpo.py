"""MBPO on SB3 for real: the mixed replay buffer's ratio, tiny Pendulum runs through the CLI
(run folder, JSON, plots, the SAC baseline, ``rlpick eval``), refusals and Ctrl-C."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from typer.testing import CliRunner

from rlpick.cli import app

#: A run that refits the model twice and trains SAC a little, in a few seconds.
TINY = (
    "-n 240 --seed 3 --eval-freq 120 --eval-episodes 1 --env-kwargs max_episode_steps=60 "
    "-p learning_starts=80 -p model_train_freq=80 -p rollout_batch_size=200 "
    "-p gradient_steps=2 -p batch_size=64 -p ensemble_size=3 -p elites=2 -p model_hidden=32 "
    "-p model_layers=2"
)


# -- the buffer ------------------------------------------------------------------------------
def _buffer(real_ratio: float) -> object:
    from gymnasium import spaces

    from rlpick.backends.sb3.model_training import MixedReplayBuffer

    obs = spaces.Box(-10, 10, shape=(3,), dtype=np.float32)
    act = spaces.Box(-1, 1, shape=(1,), dtype=np.float32)
    return MixedReplayBuffer(
        500, obs, act, device="cpu", real_ratio=real_ratio, model_capacity=1000
    )


def _fill_real(buffer: object, n: int) -> None:
    for _ in range(n):
        buffer.add(
            np.ones((1, 3), np.float32),
            np.ones((1, 3), np.float32),
            np.zeros((1, 1), np.float32),
            np.zeros(1),
            np.zeros(1),
            [{}],
        )


@pytest.mark.parametrize(
    ("ratio", "batch", "real"), [(0.05, 200, 10), (0.25, 64, 16), (1.0, 32, 32)]
)
def test_batches_mix_real_and_model_data_in_the_stated_ratio(
    ratio: float, batch: int, real: int
) -> None:
    buffer = _buffer(ratio)
    _fill_real(buffer, 50)
    all_real = buffer.sample(batch)
    assert (all_real.observations == 1).all()  # no model data yet: every row is real
    n = 300
    buffer.add_model(
        -np.ones((n, 3), np.float32),
        np.zeros((n, 1), np.float32),
        np.full(n, 7.0, np.float32),
        -np.ones((n, 3), np.float32),
        np.zeros(n, bool),
    )
    for _ in range(5):
        sample = buffer.sample(batch)
        rows = sample.observations[:, 0]
        assert int((rows == 1).sum()) == real
        assert int((rows == -1).sum()) == batch - real
        assert sample.rewards[rows == -1].eq(7.0).all()


def test_the_model_ring_keeps_the_newest_rows() -> None:
    buffer = _buffer(0.05)
    for start in (0, 800):
        n = 800
        values = np.arange(start, start + n, dtype=np.float32)
        buffer.add_model(
            np.repeat(values[:, None], 3, axis=1),
            np.zeros((n, 1), np.float32),
            values,
            np.zeros((n, 3), np.float32),
            np.zeros(n, bool),
        )
    assert buffer.model_size == 1000
    kept = np.sort(buffer.model_rewards[:, 0])
    assert kept[0] == 600 and kept[-1] == 1599


# -- runs ------------------------------------------------------------------------------------
def test_a_tiny_mbpo_run_writes_the_sb3_folder_and_the_model(tmp_path: Path, run_cli: Any) -> None:
    data = run_cli.json(f"mbpo Pendulum-v1 {TINY} -f {tmp_path}")
    assert data["runner"] == "sb3" and data["algorithm"] == "mbpo"
    assert data["sb3_class"] == "stable_baselines3.SAC"
    model = data["model_based"]
    assert model["reward"]["kind"] == "learned"
    assert model["termination"]["kind"] == "known"  # Pendulum never terminates
    rounds = model["model_rounds"]
    assert [r["timesteps"] for r in rounds] == [80, 160, 240]
    assert all(r["holdout_mse"] > 0 and r["model_transitions"] == 200 for r in rounds)
    assert model["settings"]["rollout_batch_size"] == {"value": 200, "source": "--hyperparam"}
    assert model["settings"]["real_ratio"]["source"].startswith("MBPO paper")
    run_dir = Path(data["run_dir"])
    for name in ("dynamics_model.pt", "learning_curve.png", "model_loss.png", "Pendulum-v1.zip"):
        assert name in data["files"] and (run_dir / name).is_file()
    on_disk = json.loads((run_dir / "result.json").read_text())
    assert on_disk["model_based"]["model_rounds"] == rounds

    again = CliRunner().invoke(app, ["eval", str(run_dir), "-n", "1", "--json"])
    assert again.exit_code == 0, again.output
    assert json.loads(again.stdout)["episodes"] == 1


def test_the_sac_baseline_is_drawn_beside_with_the_sample_efficiency(
    tmp_path: Path, run_cli: Any
) -> None:
    data = run_cli.json(f"mbpo Pendulum-v1 {TINY} --baseline sac -f {tmp_path}")
    model = data["model_based"]
    other = model["baseline"]
    assert other["algorithm"] == "sac"
    assert [e["timesteps"] for e in other["evaluations"]] == [120, 240]
    assert Path(other["run_dir"]).parent.name == "sac"
    found = model["sample_efficiency"]
    assert found["target_return"] <= max(e["mean"] for e in data["evaluations"])
    assert found["steps"] in (120, 240)
    shown = run_cli.invoke(f"mbpo Pendulum-v1 {TINY} --baseline sac -f {tmp_path}")
    assert shown.exit_code == 0
    assert "sample efficiency" in shown.stdout and "baseline sac" in shown.stdout


@pytest.mark.parametrize(
    ("args", "code", "words"),
    [
        ("mbpo CartPole-v1", 1, ["cannot handle", "discrete actions"]),
        ("mbpo Pendulum-v1 -p elites=9", 2, ["cannot exceed ensemble_size"]),
        ("mbpo Pendulum-v1 -p real_ratio=0", 2, ["real_ratio", "(0, 1]"]),
        (
            "mbpo Pendulum-v1 -p rollout_schedule=[1,2]",
            2,
            ["rollout_schedule", "four whole numbers"],
        ),
        ("mbpo Pendulum-v1 -p model_trian_freq=5", 2, ["model_train_freq"]),
        ("mbpo Pendulum-v1 -p normalize=true", 1, ["normalize"]),
        ("mbpo Pendulum-v1 --baseline ppo", 2, ["model-free off-policy", "sac"]),
        ("mbpo Pendulum-v1 --termination nonsense", 2, ["module:function"]),
        ("ppo Pendulum-v1 --reward learned", 2, ["applies to the model-based"]),
        ("ppo Pendulum-v1 -p real_ratio=0.5", 2, ["unknown hyperparameter 'real_ratio'"]),
    ],
)
def test_bad_input_is_refused_before_anything_is_written(
    tmp_path: Path, run_cli: Any, args: str, code: int, words: list[str]
) -> None:
    run_cli.refused(args, tmp_path, code, words)


@pytest.fixture
def interrupting(user_module: Any) -> str:
    name = user_module(
        "mbpo_stop",
        """
        import torch

        def stop_at_second_refit(obs, act, next_obs):
            global calls
            calls = globals().get("calls", 0) + 1
            if calls > 1:
                raise KeyboardInterrupt
            return torch.zeros(len(obs), dtype=torch.bool)
        """,
    )
    return f"{name}:stop_at_second_refit"


def test_ctrl_c_keeps_the_model_and_the_sac_policy(
    tmp_path: Path, run_cli: Any, interrupting: str
) -> None:
    logs = tmp_path / "logs"
    result = run_cli.invoke(
        f"mbpo Pendulum-v1 {TINY} -p rollout_schedule=[0,1,1,1] --termination {interrupting} "
        f"-f {logs} --json"
    )
    assert result.exit_code == 130, result.output
    data = json.loads(result.stdout)
    assert data["status"] == "interrupted"
    assert data["model_based"]["termination"]["kind"] == "function"
    run_dir = Path(data["run_dir"])
    assert (run_dir / "dynamics_model.pt").is_file() and (run_dir / "Pendulum-v1.zip").is_file()
    assert data["timesteps"] == 160  # stopped inside the second refit's rollouts


# -- the learned termination -----------------------------------------------------------------
def test_the_termination_classifier_learns_a_boundary_and_says_never_without_endings() -> None:
    import torch

    from rlpick.mbrl.termination import TerminationModel

    rng = np.random.default_rng(0)
    obs = rng.uniform(-1, 1, size=(2000, 2)).astype(np.float32)
    act = rng.uniform(-1, 1, size=(2000, 1)).astype(np.float32)
    next_obs = obs + 0.3 * act
    ended = next_obs[:, 0] > 0.8
    model = TerminationModel(2, 1, seed=0)
    assert model.fit(obs, act, next_obs, np.zeros(2000, bool)) == 0.0
    assert not model.predict(*(torch.as_tensor(x) for x in (obs, act, next_obs))).any()
    model.fit(obs, act, next_obs, ended)
    guess = model.predict(*(torch.as_tensor(x) for x in (obs, act, next_obs))).numpy()
    assert (guess == ended).mean() > 0.95
    assert guess[ended].mean() > 0.8  # the rare class is found, not ignored


@pytest.fixture
def walk_env(user_module: Any) -> str:
    """A 1-D walk that ends when |x| > 1: an env rlpick has no termination rule for."""
    name = user_module(
        "mbpo_walk",
        """
            import gymnasium as gym
            import numpy as np

            class Walk(gym.Env):
                observation_space = gym.spaces.Box(-5, 5, shape=(1,), dtype=np.float32)
                action_space = gym.spaces.Box(-1, 1, shape=(1,), dtype=np.float32)

                def reset(self, *, seed=None, options=None):
                    super().reset(seed=seed)
                    self.x, self.t = 0.0, 0
                    return np.array([self.x], np.float32), {}

                def step(self, action):
                    self.x += 0.5 * float(action[0])
                    self.t += 1
                    ended = abs(self.x) > 1
                    return np.array([self.x], np.float32), -abs(self.x), ended, self.t >= 30, {}
            """,
    )
    return f"{name}:Walk"


def test_an_env_without_a_known_rule_gets_a_learned_termination(
    tmp_path: Path, run_cli: Any, walk_env: str
) -> None:
    data = run_cli.json(
        f"mbpo {walk_env} {TINY.replace('--env-kwargs max_episode_steps=60', '')} -f {tmp_path}"
    )
    model = data["model_based"]
    assert model["termination"]["kind"] == "learned"
    assert "classifier" in model["termination"]["source"]
    assert (Path(data["run_dir"]) / "termination_model.pt").is_file()


def test_mbpo_and_its_baseline_evaluate_ten_times_by_default(tmp_path: Path) -> None:
    from rlpick.backends import get
    from rlpick.backends.planning import plan_run
    from rlpick.catalog import load_catalog

    request = plan_run(
        load_catalog(),
        "mbpo",
        "Pendulum-v1",
        {"seed": 0, "baseline": "sac"},
        engine=None,
        log_folder=tmp_path,
    )
    plan = get("sb3").plan(request)
    assert plan.budget == 2000 and plan.eval_freq == 200
    assert plan.model.baseline.eval_freq == 200 and plan.model.baseline.budget == 2000
    assert plan.model.baseline.preset_key == "Pendulum-v1"  # sac's own preset, not mbpo's
    assert not any(tmp_path.iterdir())  # planning writes nothing
