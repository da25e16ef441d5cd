"""DreamerV3 through ``rlpick run`` (the dreamer backend, TorchRL's classes) for real: a tiny
Pendulum run, its folder and result, ``rlpick eval``, and Ctrl-C keeping the agent.

Needs the dreamer extra (torchrl>=0.15); the refusals that need no extra are in
test_dreamer_plan.py."""

from __future__ import annotations

import json
import shlex
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("torchrl.objectives.dreamer_v3")

import jsonschema
from typer.testing import CliRunner

from rlpick.backends.envelope import SCHEMA
from rlpick.cli import app

runner = CliRunner()
#: Four collected batches, four updates and two evaluations in a few seconds.
TINY = (
    "-n 120 --seed 3 --eval-freq 60 --eval-episodes 1 --env-kwargs max_episode_steps=30 "
    "-p hidden=16 -p rnn_hidden=8 -p batch_size=2 -p seq_len=8 -p frames_per_batch=30 "
    "-p updates_per_batch=1"
)


def run_json(args: str) -> tuple[int, dict[str, Any]]:
    result = runner.invoke(app, ["run", *shlex.split(args), "--json"])
    assert result.exit_code in (0, 130), result.output
    return result.exit_code, json.loads(result.stdout)


def test_a_tiny_run_on_pendulum_and_eval_of_its_folder(tmp_path: Path) -> None:
    code, data = run_json(f"dreamerv3 Pendulum-v1 {TINY} -f {tmp_path}")
    assert code == 0
    jsonschema.validate(data, SCHEMA)
    assert data["runner"] == "dreamer" and data["algorithm"] == "dreamerv3"
    assert data["status"] == "completed" and data["seed"] == 3
    assert data["versions"]["torchrl"].startswith("0.15")
    assert data["timesteps"] == 120 and data["updates"] > 0
    assert [e["timesteps"] for e in data["evaluations"]] == [60, 120]
    assert data["final_eval"]["episodes"] == 1
    assert data["hyperparams"]["hidden"] == {"value": 16, "source": "--hyperparam"}
    assert data["hyperparams"]["horizon"]["source"].startswith("rlpick default")
    assert data["preset"]["env"] == "Pendulum-v1" and data["preset"]["tuned"] is False
    assert data["max_episode_steps"] == 30
    run_dir = Path(data["run_dir"])
    assert run_dir.parent.name == "dreamerv3"
    for name in ("agent.pt", "config.yml", "learning_curve.png", "model_loss.png", "result.json"):
        assert name in data["files"] and (run_dir / name).is_file()
    assert (run_dir / "learning_curve.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    saved = json.loads((run_dir / "result.json").read_text(encoding="utf-8"))
    assert saved["evaluations"] == data["evaluations"]

    again = runner.invoke(app, ["eval", str(run_dir), "-n", "2", "--json"])
    assert again.exit_code == 0, again.output
    report = json.loads(again.stdout)
    assert report["runner"] == "dreamer" and report["algorithm"] == "dreamerv3"
    assert len(report["returns"]) == 2 and report["lengths"] == [30, 30]
    # the first evaluation episode replays training's last one (same weights and seed)
    assert report["returns"][0] == pytest.approx(data["final_eval"]["mean"], abs=1e-3)


def test_ctrl_c_keeps_the_agent_and_the_results_so_far(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from rlpick.dreamer.agent import Agent

    update = Agent.update
    calls = {"n": 0}

    def update_then_stop(self: Agent, batch: Any) -> dict[str, float]:
        calls["n"] += 1
        if calls["n"] > 2:
            raise KeyboardInterrupt
        return update(self, batch)

    monkeypatch.setattr(Agent, "update", update_then_stop)
    code, data = run_json(f"dreamerv3 Pendulum-v1 {TINY} -f {tmp_path}")
    assert code == 130 and data["status"] == "interrupted"
    # the third update (after the fourth batch) is interrupted: the last evaluation is lost
    assert data["updates"] == 2 and [e["timesteps"] for e in data["evaluations"]] == [60]
    run_dir = Path(data["run_dir"])
    assert (run_dir / "agent.pt").is_file() and (run_dir / "result.json").is_file()
