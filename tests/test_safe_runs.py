"""Safe RL through ``rlpick run`` for real: the three Lagrangian methods on bundled tasks,
costs from ``--cost``, the baseline beside, ``rlpick eval`` on the result, bad input, Ctrl-C."""

from __future__ import annotations

import json
import math
import shlex
from pathlib import Path
from typing import Any

import pytest
from typer.testing import CliRunner

from rlpick.cli import app

runner = CliRunner()
NAV = "rlpick/SafeNavigation-v0"
TINY = "-n 1024 --seed 4 --eval-freq 512 --eval-episodes 2 -p n_steps=128 -p batch_size=64"


def invoke(args: str) -> object:
    return runner.invoke(app, ["run", *shlex.split(args)])


def run_json(args: str) -> dict:
    result = invoke(args + " --json")
    assert result.exit_code == 0, result.output  # type: ignore[attr-defined]
    return json.loads(result.stdout)  # type: ignore[attr-defined]


@pytest.fixture
def cost_module(user_module: Any) -> str:
    """A module ``safecosts`` on sys.path with good, bad and interrupting cost functions."""
    return user_module(
        "safecosts",
        """
        LIMIT = 3.0
        calls = 0

        def off_centre(obs, action, next_obs):
            return 1.0 if abs(float(next_obs[0])) > 0.2 else 0.0

        def negative(obs, action, next_obs):
            return -1.0

        def interrupt(obs, action, next_obs):
            global calls
            calls += 1
            if calls > 700:
                raise KeyboardInterrupt
            return 0.0
        """,
    )


@pytest.mark.parametrize(
    ("algo", "target", "extra"),
    [
        ("pid_lagrangian", "rlpick/SafeNavigationDiscrete-v0", ""),
        ("trpo_lagrangian", NAV, ""),
    ],
)
def test_each_constrained_algorithm_runs_and_reports_costs(
    tmp_path: Path, algo: str, target: str, extra: str
) -> None:
    data = run_json(f"{algo} {target} {TINY} -f {tmp_path} {extra}")
    assert data["runner"] == "sb3" and data["algorithm"] == algo and data["status"] == "completed"
    assert data["cost_limit"] == 1.0
    assert math.isfinite(data["eval_cost_mean"]) and data["eval_cost_ci95"] is not None
    assert 0.0 <= data["violation_fraction"] <= 1.0
    safe = data["safe"]
    assert len(safe["eval_costs"]) == 2 and safe["multiplier_rule"] in ("pid", "gradient")
    assert len(safe["multiplier"]) == 1024 // (128 * 4)  # one update per rollout (4 envs)
    assert all(m["value"] >= 0 for m in safe["multiplier"])
    assert safe["training_episodes"] and len(safe["eval_cost_curve"]) == 2
    run_dir = Path(data["run_dir"])
    for name in ("cost_critic.pt", "learning_curve.png", "result.json"):
        assert (run_dir / name).is_file(), name
    assert json.loads((run_dir / "result.json").read_text()) == data
    report = runner.invoke(app, ["eval", str(run_dir), "--episodes", "2", "--json"])
    assert report.exit_code == 0, report.output
    assert json.loads(report.stdout)["episodes"] == 2


def test_ppo_lagrangian_with_a_baseline_and_a_cost_function(
    tmp_path: Path, cost_module: str
) -> None:
    """--cost on an env without costs, and the unconstrained baseline drawn beside."""
    data = run_json(
        f"ppo_lagrangian CartPole-v1 {TINY} -f {tmp_path} --cost {cost_module}:off_centre "
        "--cost-limit 3 --baseline ppo"
    )
    safe = data["safe"]
    assert data["cost_limit"] == 3.0 and safe["cost_limit_source"] == "--cost-limit"
    assert safe["cost_source"] == f"{cost_module}:off_centre"
    baseline = safe["baseline"]
    assert baseline["algorithm"] == "ppo" and Path(baseline["run_dir"]).is_dir()
    other = json.loads((Path(baseline["run_dir"]) / "result.json").read_text())
    assert other["safe"]["multiplier_rule"] is None and other["timesteps"] == data["timesteps"]
    assert other["hyperparams"]["n_steps"]["value"] == 128, (
        "same PPO settings as the constrained run"
    )
    assert (Path(data["run_dir"]) / "learning_curve.png").stat().st_size > 10_000
    config = (Path(data["run_dir"]) / "CartPole-v1" / "args.yml").read_text()
    assert "cost_limit: 3.0" in config and "baseline: ppo" in config


@pytest.mark.parametrize(
    ("args", "code", "words"),
    [
        ("ppo_lagrangian CartPole-v1", 1, ["reports no cost", "--cost"]),
        ("ppo_lagrangian CartPole-v1 --cost-limit 5", 1, ["reports no cost", "SafeNavigation"]),
        ("ppo_lagrangian CartPole-v1 --cost safecosts:LIMIT", 2, ["not a function"]),
        ("ppo_lagrangian CartPole-v1 --cost safecosts:negative --cost-limit 1", 1, [">= 0"]),
        ("ppo_lagrangian CartPole-v1 --cost nomodule_q:f --cost-limit 1", 2, ["cannot import"]),
        (f"ppo {NAV} --baseline ppo", 2, ["--baseline applies to the constrained"]),
        ("sac Pendulum-v1 --cost-limit 2", 2, ["on-policy"]),
        (f"ppo_lagrangian {NAV} -p pid_kp=1", 2, ["pid_kp", "pid_lagrangian"]),
        (f"ppo_lagrangian {NAV} -p lagrangian_lr=-1", 2, [">= 0"]),
        (f"ppo_lagrangian {NAV} --cost-limit -1", 2, ["--cost-limit"]),
        (f"ppo_lagrangian {NAV} --baseline sac", 2, ["unconstrained on-policy"]),
        ("ppo_lagrangian CartPole-v1 --cost safecosts:off_centre", 2, ["--cost-limit"]),
    ],
)
def test_bad_input_is_a_clear_error(
    tmp_path: Path, cost_module: str, args: str, code: int, words: list[str]
) -> None:
    result = invoke(f"{args} -f {tmp_path}")
    assert result.exit_code == code, result.output  # type: ignore[attr-defined]
    for word in words:
        assert word in result.output, (word, result.output)  # type: ignore[attr-defined]
    assert "Traceback" not in result.output  # type: ignore[attr-defined]
    assert not list(tmp_path.rglob("*.zip")), "nothing trained"


def test_ctrl_c_keeps_the_model_and_the_cost_critic(tmp_path: Path, cost_module: str) -> None:
    result = invoke(
        f"ppo_lagrangian CartPole-v1 {TINY} -f {tmp_path} --cost {cost_module}:interrupt "
        "--cost-limit 1 --json"
    )
    assert result.exit_code == 130, result.output  # type: ignore[attr-defined]
    data = json.loads(result.stdout)  # type: ignore[attr-defined]
    assert data["status"] == "interrupted"
    run_dir = Path(data["run_dir"])
    assert (run_dir / "CartPole-v1.zip").is_file() and (run_dir / "cost_critic.pt").is_file()


@pytest.mark.parametrize("actions", ["continuous", "discrete"])
def test_the_recommenders_try_line_for_a_constrained_problem_runs(
    tmp_path: Path, actions: str
) -> None:
    """``recommend -a constraints=yes`` ends in a command that trains on a task with costs."""
    result = runner.invoke(
        app, ["recommend", "-a", "constraints=yes", "-a", f"actions={actions}", "--json"]
    )
    assert result.exit_code == 0, result.output
    first = json.loads(result.stdout)["recommendations"]
    command = next(r["next_step"]["command"] for r in first if r["next_step"]["command"])
    argv = shlex.split(command)[2:]  # drop "rlpick run"
    assert argv[1].startswith("rlpick/SafeNavigation")
    data = run_json(shlex.join(argv) + f" {TINY} -f {tmp_path}")
    assert data["cost_limit"] == 1.0 and data["status"] == "completed"
