"""What an SB3 run leaves behind: result objects, the Zoo-style files, the learning curve.

Layout (RL Baselines3 Zoo's, plus rlpick's ``result.json`` and ``learning_curve.png``)::

    logs/<algo>/<EnvId>_<N>/
      <EnvId>.zip  best_model.zip  evaluations.npz  0.monitor.csv ...
      result.json  learning_curve.png
      <EnvId>/config.yml  args.yml  command.txt  vecnormalize.pkl
"""

from __future__ import annotations

import csv
import json
import shlex
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from rlpick.backends.api import Status
from rlpick.backends.envelope import result_envelope
from rlpick.backends.envelope import versions as found_versions
from rlpick.backends.sb3.hyperparams import Config
from rlpick.backends.sb3.training import EvalPoint
from rlpick.runs import safe_name, to_jsonable, write_json

RESULT_FILE = "result.json"
CURVE_FILE = "learning_curve.png"
MODEL_LOSS_FILE = "model_loss.png"


@dataclass(frozen=True)
class Stats:
    mean: float
    std: float
    episodes: int
    timesteps: int | None = None

    def to_json(self) -> dict[str, Any]:
        data: dict[str, Any] = {"mean": self.mean, "std": self.std, "episodes": self.episodes}
        if self.timesteps is not None:
            data["timesteps"] = self.timesteps
        return data


@dataclass(frozen=True)
class RunFiles:
    """Where a run's files go; the names the Zoo uses."""

    run_dir: Path
    env_name: str

    @property
    def stem(self) -> str:
        return safe_name(self.env_name)

    @property
    def params_dir(self) -> Path:
        return self.run_dir / self.stem

    @property
    def model(self) -> Path:
        return self.run_dir / f"{self.stem}.zip"

    @property
    def best_model(self) -> Path:
        return self.run_dir / "best_model.zip"

    @property
    def evaluations(self) -> Path:
        return self.run_dir / "evaluations.npz"

    @property
    def vecnormalize(self) -> Path:
        return self.params_dir / "vecnormalize.pkl"

    @property
    def best_vecnormalize(self) -> Path:
        return self.params_dir / "best_vecnormalize.pkl"

    @property
    def result(self) -> Path:
        return self.run_dir / RESULT_FILE

    @property
    def curve(self) -> Path:
        return self.run_dir / CURVE_FILE

    def monitors(self) -> list[Path]:
        return sorted(self.run_dir.glob("*.monitor.csv"))

    def existing(self) -> list[str]:
        """Every file the run left, relative to the run folder."""
        return [
            str(p.relative_to(self.run_dir)) for p in sorted(self.run_dir.rglob("*")) if p.is_file()
        ]


@dataclass(frozen=True)
class Sb3Result:
    """The outcome of one ``rlpick run`` through SB3 (what ``result.json`` holds)."""

    run_dir: Path | None
    algorithm: str
    sb3_class: str
    base: str | None
    env: str
    target: str
    env_kwargs: dict[str, Any]
    seed: int
    budget: int
    timesteps: int
    n_envs: int
    device: str
    torch_threads: int | None
    time_s: float
    steps_per_second: float
    final_eval: Stats | None
    best_eval: Stats | None
    reward_threshold: float | None
    threshold_reached: bool
    solved_at: EvalPoint | None
    early_stopped: bool
    interrupted: bool
    evaluations: tuple[EvalPoint, ...]
    preset: dict[str, Any] | None
    config: Config
    normalize: bool
    files: tuple[str, ...] = ()
    versions: dict[str, str] = field(default_factory=dict)
    notes: tuple[str, ...] = ()
    #: Safe RL runs: costs, the limit and the multiplier (``backends.sb3.safe.summary``).
    safe: dict[str, Any] | None = None
    #: MBPO runs: the model's settings, its refits and the baseline (``model_summary``).
    model_based: dict[str, Any] | None = None

    @property
    def status(self) -> Status:
        if self.interrupted:
            return "interrupted"
        return "stopped_early" if self.early_stopped else "completed"

    def to_json(self) -> dict[str, Any]:
        return {
            **result_envelope("sb3", self),
            "sb3_class": self.sb3_class,
            "base": self.base,
            "env": self.env,
            "env_kwargs": self.env_kwargs,
            "budget": self.budget,
            "timesteps": self.timesteps,
            "n_envs": self.n_envs,
            "device": self.device,
            "torch_threads": self.torch_threads,
            "steps_per_second": round(self.steps_per_second, 1),
            "final_eval": None if self.final_eval is None else self.final_eval.to_json(),
            "best_eval": None if self.best_eval is None else self.best_eval.to_json(),
            "reward_threshold": self.reward_threshold,
            "threshold_reached": self.threshold_reached,
            "solved_at": None
            if self.solved_at is None
            else {
                "timesteps": self.solved_at.timesteps,
                "time_s": round(self.solved_at.time_s, 3),
            },
            "early_stopped": self.early_stopped,
            "interrupted": self.interrupted,
            "evaluations": [
                {
                    "timesteps": p.timesteps,
                    "mean": p.mean,
                    "std": p.std,
                    "episodes": p.episodes,
                    "time_s": round(p.time_s, 3),
                }
                for p in self.evaluations
            ],
            "preset": self.preset,
            "normalize": self.normalize,
            "hyperparams": {
                s.key: {"value": to_jsonable(s.value), "source": s.source}
                for s in self.config.settings
            },
            "notes": list(self.notes),
            **self._safe_json(),
            **({} if self.model_based is None else {"model_based": self.model_based}),
        }

    def _safe_json(self) -> dict[str, Any]:
        if self.safe is None:
            return {}
        keys = ("cost_limit", "eval_cost_mean", "eval_cost_ci95", "violation_fraction")
        return {**{k: self.safe[k] for k in keys}, "safe": self.safe}


@dataclass(frozen=True)
class EvalReport:
    """``rlpick eval RUN_DIR``: a saved model evaluated again, from its files alone."""

    run_dir: Path
    algorithm: str
    env: str
    model_file: str
    vecnormalize: str | None
    seed: int
    rewards: tuple[float, ...]
    lengths: tuple[int, ...]
    training_final_eval: dict[str, Any] | None

    @property
    def mean(self) -> float:
        return sum(self.rewards) / len(self.rewards)

    @property
    def std(self) -> float:
        mean = self.mean
        return float((sum((r - mean) ** 2 for r in self.rewards) / len(self.rewards)) ** 0.5)

    def to_json(self) -> dict[str, Any]:
        return {
            "run_dir": str(self.run_dir),
            "algorithm": self.algorithm,
            "env": self.env,
            "model": self.model_file,
            "vecnormalize": self.vecnormalize,
            "seed": self.seed,
            "episodes": len(self.rewards),
            "mean": self.mean,
            "std": self.std,
            "min": min(self.rewards),
            "max": max(self.rewards),
            "mean_length": sum(self.lengths) / len(self.lengths),
            "rewards": list(self.rewards),
            "training_final_eval": self.training_final_eval,
        }


def versions() -> dict[str, str]:
    from rlpick.backends.sb3 import BACKEND

    return found_versions(BACKEND.packages)


def command_line(argv: list[str]) -> str:
    """The command as typed: ``python -m rlpick`` for the module, the script's name otherwise."""
    if not argv:
        return "rlpick"
    head = Path(argv[0])
    program = "python -m rlpick" if head.name == "__main__.py" else head.name
    return " ".join([program, *(shlex.quote(a) for a in argv[1:])])


def write_params(
    files: RunFiles, config: Config, args: dict[str, Any], command: str, reproduce: str
) -> None:
    """``<EnvId>/config.yml`` (plain YAML), ``args.yml`` and ``command.txt``, before training."""
    files.params_dir.mkdir(parents=True, exist_ok=True)
    header = (
        "# Hyperparameters rlpick chose for this run (SB3 defaults left out);\n"
        "# result.json lists every value with its source.\n"
    )
    chosen = to_jsonable(config.chosen())
    (files.params_dir / "config.yml").write_text(
        header + yaml.safe_dump(chosen, sort_keys=True), encoding="utf-8"
    )
    (files.params_dir / "args.yml").write_text(
        yaml.safe_dump(to_jsonable(args), sort_keys=True), encoding="utf-8"
    )
    (files.params_dir / "command.txt").write_text(
        f"{command}\n# reproduce with: {reproduce}\n", encoding="utf-8"
    )


def write_result(files: RunFiles, result: Sb3Result) -> None:
    write_json(files.result, result.to_json())


def read_result(run_dir: Path) -> dict[str, Any]:
    path = run_dir / RESULT_FILE
    data: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    return data


def training_episodes(files: RunFiles) -> tuple[list[int], list[float]]:
    """(cumulative env steps, return) of every training episode, from the Monitor CSVs."""
    episodes: list[tuple[float, int, float]] = []
    for path in files.monitors():
        with path.open(encoding="utf-8") as handle:
            first = handle.readline()
            if not first.startswith("#"):
                continue
            for row in csv.DictReader(handle):
                try:
                    episodes.append((float(row["t"]), int(row["l"]), float(row["r"])))
                except (KeyError, ValueError):
                    continue
    episodes.sort()
    steps: list[int] = []
    total = 0
    for _, length, _ in episodes:
        total += length
        steps.append(total)
    return steps, [r for _, _, r in episodes]


def baseline_json(baseline: Sb3Result) -> dict[str, Any]:
    """The model-free run drawn beside a model-based one, as its ``result.json`` shows it."""
    return {
        "algorithm": baseline.algorithm,
        "run_dir": str(baseline.run_dir),
        "final_eval": None if baseline.final_eval is None else baseline.final_eval.to_json(),
        "best_eval": None if baseline.best_eval is None else baseline.best_eval.to_json(),
        "time_s": baseline.time_s,
        "evaluations": [
            {"timesteps": p.timesteps, "mean": p.mean, "std": p.std} for p in baseline.evaluations
        ],
    }


def model_summary(
    plan: Any, log: Any, result: Sb3Result, baseline: Sb3Result | None
) -> dict[str, Any]:
    """The model part of an MBPO run's ``result.json``: settings, sources, every refit (with
    the model's validation loss) and, beside a baseline, the sample-efficiency comparison."""
    from rlpick.mbrl.efficiency import compare

    other = efficiency = None
    if baseline is not None:
        other = baseline_json(baseline)
        efficiency = compare(
            [(p.timesteps, p.mean) for p in result.evaluations],
            [(p.timesteps, p.mean) for p in baseline.evaluations],
        )
    return {
        **plan.to_json(),
        "model_rounds": [r.to_json() for r in log.rounds],
        "baseline": other,
        "sample_efficiency": efficiency,
    }


def plot_model_run(files: RunFiles, result: Sb3Result, baseline: Sb3Result | None) -> Path:
    """The learning curve with the baseline's on the same axes (env steps), and the model's
    validation loss per refit (``model_loss.png``)."""
    from rlpick.plots import learning_curve, line_plot

    summary = result.model_based or {}
    rounds = summary.get("model_rounds") or []
    if rounds:
        line_plot(
            files.run_dir / MODEL_LOSS_FILE,
            f"{result.algorithm} on {result.env}: dynamics model",
            x=[r["timesteps"] for r in rounds],
            series={"holdout MSE (elites)": [r["holdout_mse"] for r in rounds]},
            xlabel="env steps",
            ylabel="validation loss",
            log_y=True,
        )
    others = []
    if baseline is not None:
        others.append(
            (
                f"{baseline.algorithm} (model-free)",
                [(p.timesteps, p.mean, p.std) for p in baseline.evaluations],
            )
        )
    title = f"{result.algorithm} on {result.env} (seed {result.seed})"
    return learning_curve(
        files.curve,
        title + (" - interrupted" if result.interrupted else ""),
        episodes=training_episodes(files),
        evaluations=[(p.timesteps, p.mean, p.std) for p in result.evaluations],
        threshold=result.reward_threshold,
        others=others,
        label=f"{result.algorithm} evaluation",
    )


def plot_learning_curve(files: RunFiles, result: Sb3Result) -> Path:
    """Training returns (smoothed) and evaluation mean ± std against env steps."""
    from rlpick.plots import learning_curve

    title = f"{result.algorithm} on {result.env} (seed {result.seed})"
    return learning_curve(
        files.curve,
        title + (" - interrupted" if result.interrupted else ""),
        episodes=training_episodes(files),
        evaluations=[(p.timesteps, p.mean, p.std) for p in result.evaluations],
        threshold=result.reward_threshold,
    )
