"""PETS through ``rlpick run`` (the mbrl backend) for real: tiny Pendulum runs with the
known and the learned reward, the SAC baseline beside, ``rlpick eval``, refusals, Ctrl-C."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from typer.testing import CliRunner

from rlpick.cli import app

#: Two model fits and two evaluations in a few seconds.
TINY = (
    "-n 80 --seed 2 --eval-freq 40 --eval-episodes 1 --env-kwargs max_episode_steps=20 "
    "-p random_steps=20 -p population=30 -p cem_elites=3 -p iterations=2 -p horizon=5 "
    "-p particles=5 -p model_max_epochs=2"
)


def test_a_tiny_pets_run_plans_with_the_known_reward(tmp_path: Path, run_cli: Any) -> None:
    data = run_cli.json(f"pets Pendulum-v1 {TINY} -f {tmp_path}")
    assert data["runner"] == "mbrl" and data["status"] == "completed"
    assert data["timesteps"] == 80
    assert [e["timesteps"] for e in data["evaluations"]] == [40, 80]
    model = data["model_based"]
    assert model["reward"]["kind"] == "known" and "Pendulum-v1" in model["reward"]["source"]
    assert model["termination"]["kind"] == "known"
    rounds = model["model_rounds"]
    assert rounds and rounds[0]["timesteps"] == 20  # the first fit right after the random steps
    assert all(r["holdout_mse"] > 0 for r in rounds)
    assert data["hyperparams"]["horizon"] == {"value": 5, "source": "--hyperparam"}
    assert data["plan_seconds_per_step"] > 0
    run_dir = Path(data["run_dir"])
    for name in ("dynamics_model.pt", "learning_curve.png", "model_loss.png", "evaluations.npz"):
        assert name in data["files"] and (run_dir / name).is_file()
    assert json.loads((run_dir / "result.json").read_text())["evaluations"] == data["evaluations"]

    again = CliRunner().invoke(app, ["eval", str(run_dir), "-n", "2", "--json"])
    assert again.exit_code == 0, again.output
    report = json.loads(again.stdout)
    assert report["algorithm"] == "pets" and report["episodes"] == 2


def test_the_learned_reward_path_and_the_sac_baseline(tmp_path: Path, run_cli: Any) -> None:
    data = run_cli.json(f"pets Pendulum-v1 {TINY} --reward learned --baseline sac -f {tmp_path}")
    model = data["model_based"]
    assert model["reward"]["kind"] == "learned"
    other = model["baseline"]
    assert other["algorithm"] == "sac"
    assert [e["timesteps"] for e in other["evaluations"]] == [40, 80]
    assert model["sample_efficiency"]["steps"] in (40, 80)
    shown = run_cli.invoke(f"pets Pendulum-v1 {TINY} --reward learned -f {tmp_path}")
    assert shown.exit_code == 0
    out = shown.stdout
    assert "imagined rewards" in out and "learned by the dynamics ensemble" in out


@pytest.mark.parametrize(
    ("args", "code", "words"),
    [
        ("pets CartPole-v1", 1, ["pets plans continuous actions", "discrete"]),
        ("pets Pendulum-v1 -p horizn=5", 2, ["'horizn' is not a setting of pets", "horizon"]),
        ("pets Pendulum-v1 -p population=10 -p cem_elites=20", 2, ["cannot exceed population"]),
        ("pets Pendulum-v1 -n 100 -p random_steps=100", 2, ["uses the whole budget"]),
        ("pets Pendulum-v1 --termination learned", 2, ["mbpo can learn a classifier"]),
        ("pets Pendulum-v1 --baseline ppo", 2, ["model-free off-policy"]),
        ("pets Pendulum-v1 --reward nope", 2, ["module:function"]),
    ],
)
def test_bad_input_is_refused_before_anything_is_written(
    tmp_path: Path, run_cli: Any, args: str, code: int, words: list[str]
) -> None:
    run_cli.refused(args, tmp_path, code, words)


@pytest.fixture
def interrupting(user_module: Any) -> str:
    name = user_module(
        "pets_stop",
        """
        import torch

        def pendulum_then_stop(obs, act, next_obs):
            global calls
            calls = globals().get("calls", 0) + 1
            if calls > 30:
                raise KeyboardInterrupt
            cos, sin, speed = obs[:, 0], obs[:, 1], obs[:, 2]
            theta = torch.atan2(sin, cos)
            return -(theta**2 + 0.1 * speed**2 + 0.001 * act[:, 0] ** 2)
        """,
    )
    return f"{name}:pendulum_then_stop"


def test_ctrl_c_keeps_the_model_and_the_results_so_far(
    tmp_path: Path, run_cli: Any, interrupting: str
) -> None:
    result = run_cli.invoke(f"pets Pendulum-v1 {TINY} --reward {interrupting} -f {tmp_path} --json")
    assert result.exit_code == 130, result.output
    data = json.loads(result.stdout)
    assert data["status"] == "interrupted"
    assert data["model_based"]["reward"]["kind"] == "function"
    assert 20 < data["timesteps"] < 80
    assert (Path(data["run_dir"]) / "dynamics_model.pt").is_file()
