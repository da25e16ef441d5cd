"""Custom envs through ``module:Class`` and ``module:env-id``: SB3's env checker first, its
complaints shown readably; the envs below are importable as ``test_sb3_envs:<Name>``."""

from __future__ import annotations

import json
from pathlib import Path

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from typer.testing import CliRunner

from rlpick.cli import app

runner = CliRunner()
QUICK = ["--seed", "0", "--eval-freq", "100", "--eval-episodes", "2", "-n", "200"]


class LineEnv(gym.Env):
    """Walk left or right on a line; reaching +5 ends the episode with reward 1."""

    def __init__(self, length: int = 5) -> None:
        self.length = length
        self.observation_space = spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        self.action_space = spaces.Discrete(2)
        self._pos = 0
        self._steps = 0

    def _obs(self) -> np.ndarray:
        return np.array([self._pos / self.length], dtype=np.float32)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self._pos, self._steps = 0, 0
        return self._obs(), {}

    def step(self, action):
        self._pos = int(np.clip(self._pos + (1 if action == 1 else -1), -self.length, self.length))
        self._steps += 1
        reached = self._pos == self.length
        return self._obs(), float(reached), reached, self._steps >= 50, {}


class WideActionEnv(LineEnv):
    """Valid, but its Box actions are not in [-1, 1]: the checker warns (a note, not an error)."""

    def __init__(self) -> None:
        super().__init__()
        self.action_space = spaces.Box(0.0, 10.0, shape=(1,), dtype=np.float32)

    def step(self, action):
        return super().step(1 if float(np.asarray(action).ravel()[0]) > 5 else 0)


class OldApiEnv(LineEnv):
    """Returns only the observation from reset(): the old gym API the checker rejects."""

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        return self._obs()


gym.register("RlpickLine-v0", entry_point=LineEnv, max_episode_steps=50, reward_threshold=0.9)


def invoke(*args: str):
    return runner.invoke(app, list(args))


def flat(result) -> str:
    """The output with rich's line wrapping undone."""
    return " ".join(result.output.split())


def test_custom_class_runs_after_the_checker(tmp_path):
    result = invoke(
        "run",
        "ppo",
        "test_sb3_envs:LineEnv",
        "-f",
        str(tmp_path),
        *QUICK,
        "--env-kwargs",
        "length=3",
        "-p",
        "n_steps=32",
        "-p",
        "batch_size=32",
        "--n-envs",
        "1",
        "--json",
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["env"] == "LineEnv" and data["env_kwargs"] == {"length": 3}
    assert Path(data["run_dir"]).name == "LineEnv_1"
    assert (Path(data["run_dir"]) / "LineEnv.zip").is_file()
    assert data["reward_threshold"] is None
    evaluated = invoke("eval", data["run_dir"], "--episodes", "2", "--json")
    assert evaluated.exit_code == 0, evaluated.output


def test_checker_warnings_are_shown_as_notes(tmp_path):
    result = invoke(
        "run",
        "sac",
        "test_sb3_envs:WideActionEnv",
        "-f",
        str(tmp_path),
        *QUICK,
        "-p",
        "learning_starts=50",
        "-p",
        "batch_size=32",
    )
    assert result.exit_code == 0, result.output
    assert "env checker:" in flat(result) and "symmetric" in flat(result)


def test_checker_rejection_is_a_readable_error_before_any_folder(tmp_path):
    result = invoke("run", "ppo", "test_sb3_envs:OldApiEnv", "-f", str(tmp_path), *QUICK)
    assert result.exit_code == 1
    assert "the SB3 env checker rejected OldApiEnv" in flat(result)
    assert "Traceback" not in result.output
    assert not any(tmp_path.rglob("*"))


def test_module_registered_id_with_its_threshold(tmp_path):
    result = invoke(
        "run",
        "dqn",
        "test_sb3_envs:RlpickLine-v0",
        "-f",
        str(tmp_path),
        *QUICK,
        "-p",
        "learning_starts=50",
        "--json",
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["env"] == "RlpickLine-v0" and data["reward_threshold"] == 0.9


def test_missing_module_and_missing_class_are_clear(tmp_path):
    missing = invoke("run", "ppo", "no_such_module_xyz:Env", "-f", str(tmp_path))
    assert missing.exit_code == 1 and "cannot import module 'no_such_module_xyz'" in flat(missing)
    wrong = invoke("run", "ppo", "test_sb3_envs:NoSuchEnv", "-f", str(tmp_path))
    assert wrong.exit_code == 1 and "no gymnasium.Env subclass" in flat(wrong)


def test_bad_env_kwargs_name_the_option(tmp_path):
    result = invoke(
        "run", "ppo", "test_sb3_envs:LineEnv", "-f", str(tmp_path), "--env-kwargs", "lenght=3"
    )
    assert result.exit_code == 1
    assert "cannot create LineEnv with --env-kwargs {'lenght': 3}" in flat(result)
    assert not any(tmp_path.rglob("*"))


def test_a_class_under_another_name_is_created_by_its_own(tmp_path, monkeypatch):
    # mod:Walk where mod does `from test_sb3_envs import LineEnv as Walk`: the class is
    # found under the name given, and created (in the probe and the vec envs) as itself.
    (tmp_path / "rlpick_alias_envs.py").write_text("from test_sb3_envs import LineEnv as Walk\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    logs = tmp_path / "logs"
    result = invoke("run", "ppo", "rlpick_alias_envs:Walk", "-f", str(logs), *QUICK, "--json")
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["env"] == "LineEnv" and data["target"] == "rlpick_alias_envs:Walk"
