"""``rlpick run dreamerv3`` refuses what it cannot run before anything is written, with or
without the dreamer extra (the target and the settings are checked before the extra)."""

from __future__ import annotations

import importlib
import shlex
import textwrap
from pathlib import Path

import pytest
from typer.testing import CliRunner

from rlpick.cli import app

runner = CliRunner()


def _has_the_extra() -> bool:
    try:
        importlib.import_module("torchrl.objectives.dreamer_v3")
    except ImportError:
        return False
    return True


def invoke(args: str) -> object:
    return runner.invoke(app, ["run", *shlex.split(args)])


@pytest.fixture
def pixel_env(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> str:
    (tmp_path / "dreamer_pixels.py").write_text(
        textwrap.dedent(
            """
            import gymnasium
            import numpy as np

            class Pixels(gymnasium.Env):
                observation_space = gymnasium.spaces.Box(0, 255, (8, 8, 3), np.uint8)
                action_space = gymnasium.spaces.Box(-1.0, 1.0, (1,), np.float32)

                def reset(self, *, seed=None, options=None):
                    return np.zeros((8, 8, 3), np.uint8), {}

                def step(self, action):
                    return np.zeros((8, 8, 3), np.uint8), 0.0, False, False, {}
            """
        )
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    return "dreamer_pixels:Pixels"


@pytest.mark.parametrize(
    ("args", "code", "words"),
    [
        ("CartPole-v1", 1, ["1-D continuous (Box) action space", "discrete", "dqn or ppo"]),
        ("Pendulum-v1 -p hiden=16", 2, ["'hiden' is not a setting of dreamerv3", "hidden"]),
        ("Pendulum-v1 -p lr=0", 2, ["lr must be > 0"]),
        ("Pendulum-v1 -n 100", 2, ["ends before the first update", "512"]),
    ],
)
def test_bad_input_is_refused_before_anything_is_written(
    tmp_path: Path, args: str, code: int, words: list[str]
) -> None:
    result = invoke(f"dreamerv3 {args} -f {tmp_path}")
    assert result.exit_code == code, result.output  # type: ignore[attr-defined]
    for word in words:
        assert word in result.output  # type: ignore[attr-defined]
    assert "Traceback" not in result.output  # type: ignore[attr-defined]
    assert not any(tmp_path.rglob("result.json"))


def test_pixel_observations_are_refused_naming_what_fits(tmp_path: Path, pixel_env: str) -> None:
    result = invoke(f"dreamerv3 {pixel_env} -f {tmp_path}")
    assert result.exit_code == 1, result.output  # type: ignore[attr-defined]
    out = " ".join(result.output.split())  # type: ignore[attr-defined]
    assert "models state vectors" in out and "pixel observations are not wired in" in out
    assert "mbpo or pets" in out
    assert "Traceback" not in out


@pytest.mark.skipif(_has_the_extra(), reason="the dreamer extra is installed here")
def test_without_the_extra_the_run_exits_3_with_the_pip_command(tmp_path: Path) -> None:
    result = invoke(f"dreamerv3 Pendulum-v1 -f {tmp_path}")
    assert result.exit_code == 3, result.output  # type: ignore[attr-defined]
    out = " ".join(result.output.split())  # type: ignore[attr-defined]
    assert 'pip install "rlpick[dreamer]"' in out
    assert "marl" in out and "Traceback" not in out
    assert not any(tmp_path.rglob("result.json"))
