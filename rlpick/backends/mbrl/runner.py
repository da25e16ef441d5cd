"""``rlpick run pets ENV``: plan (every check, nothing written), then run; ``rlpick eval``.

Settings come in layers, each value keeping its source: rlpick's defaults
(``spec.KEYS``) < the catalog entry's ``run.defaults`` < its preset for the env <
``--hyperparam`` < the budget flags. The run folder::

    logs/pets/<EnvId>_<N>/
      dynamics_model.pt  evaluations.npz  result.json  learning_curve.png  model_loss.png
      <EnvId>/config.yml  args.yml

``--baseline sac`` trains the model-free algorithm's own sb3 preset for the same env steps
and draws its evaluation curve on the same axes: what the model bought, in samples.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import yaml

from rlpick.backends.api import Reporter, RunRequest, Status
from rlpick.backends.envelope import result_envelope, versions
from rlpick.backends.keytable import settings_json
from rlpick.backends.mbrl import BACKEND
from rlpick.backends.mbrl.spec import PETS_DEFAULT, TABLE
from rlpick.backends.shared import (
    EnvelopeFromPlan,
    EvaluationsMixin,
    TrainingBar,
    torch_threads,
)
from rlpick.envs import EnvFactory, EnvTarget, action_kind, build, resolve, reward_threshold
from rlpick.errors import RlpickError, UsageError
from rlpick.mbrl.efficiency import compare
from rlpick.mbrl.sources import Source, reward_source, termination_source
from rlpick.runs import files_in, next_run_dir, safe_name, write_json

if TYPE_CHECKING:
    from rlpick.catalog import RunPreset

RESULT_FILE, CURVE_FILE, LOSS_FILE = "result.json", "learning_curve.png", "model_loss.png"
MODEL_FILE = "dynamics_model.pt"
DEFAULT_BUDGET = 3_000
DEFAULT_EVAL_EPISODES = 3
_EVAL_SEED_OFFSET = 10_000


@dataclass(frozen=True)
class Plan:
    """A checked run: everything decided, nothing created yet."""

    algorithm: str
    target: EnvTarget
    factory: EnvFactory
    env_id: str | None
    threshold: float | None
    params: dict[str, Any]
    sources: dict[str, str]
    preset_key: str | None
    preset: RunPreset | None
    budget: int
    eval_freq: int
    eval_episodes: int
    early_stop: bool
    reward: Source
    termination: Source
    seed: int
    seed_source: str
    log_folder: Path
    baseline: Any = None  # the sb3 Plan of the model-free run drawn beside
    notes: tuple[str, ...] = ()

    @property
    def env_name(self) -> str:
        return self.target.name


def _probe(factory: EnvFactory, name: str) -> tuple[str | None, float | None, str]:
    """(action kind, reward threshold, observation space) of the env, checked for PETS."""
    env = build(factory, name)
    try:
        kind = action_kind(env.action_space)
        threshold = reward_threshold(env)
        obs = env.observation_space
        flat = type(obs).__name__ == "Box" and len(obs.shape) == 1
    finally:
        env.close()
    if kind != "continuous":
        raise RlpickError(
            f"pets plans continuous actions; {name} has {str(kind or 'other').replace('_', '-')} "
            f"actions ({env.action_space})",
            hint="for discrete actions try dqn or ppo (rlpick recommend --env "
            f"{name} lists what fits); mbpo is continuous-only too",
        )
    if not flat:
        raise RlpickError(
            f"pets models flat vector observations; {name} observes {obs}",
            hint="flatten the observations with a gymnasium wrapper (FlattenObservation)",
        )
    return kind, threshold, str(obs)


def plan(request: RunRequest) -> Plan:
    """Check the env, every setting, the reward and termination sources and the baseline."""
    target = resolve(request.target)
    factory = EnvFactory.for_target(target, dict(request.option("env_kwargs") or {}))
    kind, threshold, _ = _probe(factory, target.name)

    entry = "catalog/algorithms/pets.yaml"
    settings = TABLE.layered(
        request,
        target,
        entry=entry,
        default_label=PETS_DEFAULT,
        budget=DEFAULT_BUDGET,
        eval_freq=200,
        eval_episodes=DEFAULT_EVAL_EPISODES,
    )
    params, sources = settings.params, settings.sources
    preset_key, preset = settings.preset_key, settings.preset
    for small, large in (("elites", "ensemble_size"), ("cem_elites", "population")):
        if params[small] > params[large]:
            raise UsageError(
                f"{small} ({params[small]}, from {sources[small]}) cannot exceed {large} "
                f"({params[large]}, from {sources[large]})"
            )
    budget = settings.budget
    if params["random_steps"] >= budget:
        raise UsageError(
            f"random_steps ({params['random_steps']}) uses the whole budget of {budget} steps",
            hint="raise --timesteps or lower -p random_steps",
        )
    reward = reward_source(request.option("reward"), target.env_id, default="known")
    termination = termination_source(request.option("termination"), target.env_id, can_learn=False)
    notes = list(target.notes)
    notes += [f"imagined rewards: {reward.text}", f"imagined terminations: {termination.text}"]
    early_stop = bool(request.option("early_stop", True))
    notes += settings.notes(target, entry, threshold, early_stop)
    result = Plan(
        algorithm=request.algorithm.id,
        target=target,
        factory=factory,
        env_id=target.env_id,
        threshold=threshold,
        params=params,
        sources=sources,
        preset_key=preset_key,
        preset=preset,
        budget=budget,
        eval_freq=settings.eval_freq,
        eval_episodes=settings.eval_episodes,
        early_stop=early_stop,
        reward=reward,
        termination=termination,
        seed=request.seed,
        seed_source=request.seed_source,
        log_folder=request.log_folder,
        notes=tuple(notes),
    )
    if request.option("baseline") is None:
        return result
    from rlpick.backends.sb3 import runner as sb3
    from rlpick.backends.sb3.baseline import baseline_options, baseline_request
    from rlpick.backends.sb3.mbpo import check_baseline

    chosen = check_baseline(str(request.option("baseline")), kind or "continuous")
    options = baseline_options(request, budget, 1)
    options.update(eval_freq=result.eval_freq, eval_episodes=result.eval_episodes)
    sibling = sb3.plan(baseline_request(request, chosen, options))
    notes.append(f"baseline {chosen}: its own sb3 preset, the same budget and evaluations")
    return replace(result, baseline=sibling, notes=tuple(notes))


# -- the result ----------------------------------------------------------------------------
@dataclass(frozen=True)
class PetsResult(EvaluationsMixin, EnvelopeFromPlan):
    plan: Plan
    run_dir: Path | None
    status: Status
    time_s: float
    steps: int
    evaluations: tuple[Any, ...]
    rounds: tuple[Any, ...]
    plan_seconds_per_step: float | None
    baseline: Any = None  # the baseline's Sb3Result
    files: tuple[str, ...] = ()
    found_versions: dict[str, str] = field(default_factory=dict)

    def sample_efficiency(self) -> dict[str, Any] | None:
        if self.baseline is None:
            return None
        return compare(
            [(p.timesteps, p.mean) for p in self.evaluations],
            [(p.timesteps, p.mean) for p in self.baseline.evaluations],
        )

    def to_json(self) -> dict[str, Any]:
        p = self.plan

        def point(e: Any) -> dict[str, Any] | None:
            if e is None:
                return None
            return {
                "timesteps": e.timesteps,
                "mean": e.mean,
                "std": e.std,
                "episodes": e.episodes,
                "time_s": round(e.time_s, 3),
            }

        from rlpick.backends.sb3.report import baseline_json

        other = self.baseline
        return {
            **result_envelope("mbrl", self),
            "env": p.env_name,
            "env_kwargs": dict(p.factory.kwargs),
            "budget": p.budget,
            "timesteps": self.steps,
            "plan_seconds_per_step": self.plan_seconds_per_step,
            "reward_threshold": p.threshold,
            "final_eval": point(self.last_eval),
            "best_eval": point(self.best_eval),
            "evaluations": [point(e) for e in self.evaluations],
            "model_based": {
                "reward": p.reward.to_json(),
                "termination": p.termination.to_json(),
                "model_rounds": [
                    {
                        "timesteps": steps,
                        "real_transitions": r.rows,
                        "epochs": r.epochs,
                        "train_loss": r.train_loss,
                        "holdout_mse": r.holdout_mse,
                        "elites": list(r.elites),
                        "time_s": round(r.time_s, 3),
                    }
                    for steps, r in self.rounds
                ],
                "baseline": None if other is None else baseline_json(other),
                "sample_efficiency": self.sample_efficiency(),
            },
            **settings_json(p),
        }


# -- running -------------------------------------------------------------------------------
def pets_config(params: Mapping[str, Any], reward: Source, termination: Source) -> Any:
    """The domain's PetsConfig from the flat settings."""
    from rlpick.mbrl.cem import CEMConfig
    from rlpick.mbrl.ensemble import EnsembleConfig
    from rlpick.mbrl.pets import PetsConfig

    ensemble = EnsembleConfig(
        members=params["ensemble_size"],
        elites=params["elites"],
        hidden=params["model_hidden"],
        layers=params["model_layers"],
        learning_rate=params["model_lr"],
        max_epochs=params["model_max_epochs"] or None,
        patience=params["model_patience"],
        learn_reward=reward.kind == "learned",
    )
    cem = CEMConfig(
        horizon=params["horizon"],
        population=params["population"],
        elites=params["cem_elites"],
        iterations=params["iterations"],
        alpha=params["alpha"],
        particles=params["particles"],
    )
    return PetsConfig(
        ensemble=ensemble,
        cem=cem,
        random_steps=params["random_steps"],
        train_every=params["train_every"] or None,
        reward="learned" if reward.kind == "learned" else "known",
        done="never" if termination.kind == "never" else "known",
    )


def _functions(plan: Plan) -> tuple[Any, Any]:
    from rlpick.mbrl.sources import load

    return load(plan.reward, plan.env_id, "reward"), load(plan.termination, plan.env_id, "done")


def _write_params(run_dir: Path, plan: Plan) -> None:
    params_dir = run_dir / safe_name(plan.env_name)
    params_dir.mkdir()
    (params_dir / "config.yml").write_text(yaml.safe_dump(dict(plan.params), sort_keys=True))
    args = {
        "algo": plan.algorithm,
        "env": plan.target.text,
        "env_kwargs": dict(plan.factory.kwargs),
        "seed": plan.seed,
        "timesteps": plan.budget,
        "eval_freq": plan.eval_freq,
        "eval_episodes": plan.eval_episodes,
        "early_stop": plan.early_stop,
        "reward": plan.reward.to_json(),
        "termination": plan.termination.to_json(),
    }
    (params_dir / "args.yml").write_text(yaml.safe_dump(args, sort_keys=False))


def run(plan: Plan, reporter: Reporter) -> PetsResult:
    """Plan-and-act as planned; the model and the results so far are saved even on Ctrl-C."""
    from rlpick.mbrl.pets import PetsTrainer

    found = versions(BACKEND.packages)
    run_dir = next_run_dir(plan.log_folder, plan.algorithm, plan.env_name)
    _write_params(run_dir, plan)
    reporter.info(f"log path: {run_dir}")
    reward_fn, done_fn = _functions(plan)
    bar = TrainingBar(
        reporter,
        f"{plan.algorithm} {plan.env_name}",
        plan.budget,
        threshold=plan.threshold,
        early_stop=plan.early_stop,
    )
    round_steps: list[int] = []

    def on_step(steps: int, last_round: Any) -> None:
        while len(round_steps) < len(trainer.rounds):
            round_steps.append(steps)
        loss = None if last_round is None else f"model holdout mse {last_round.holdout_mse:.4g}"
        bar.news(steps, loss)

    interrupted = False
    started = time.perf_counter()
    with torch_threads(1):
        trainer = PetsTrainer(
            plan.factory,
            pets_config(plan.params, plan.reward, plan.termination),
            seed=plan.seed,
            reward_fn=reward_fn,
            done_fn=done_fn,
        )
        history = None
        try:
            history = trainer.run(
                plan.budget,
                eval_every=plan.eval_freq,
                eval_episodes=plan.eval_episodes,
                on_step=on_step,
                on_eval=bar.evaluated,
            )
        except KeyboardInterrupt:
            interrupted = True
        finally:
            bar.close(trainer.steps)
        wall = time.perf_counter() - started
        if trainer.rounds:
            trainer.ensemble.save(run_dir / MODEL_FILE)
    stopped_early = bool(history is not None and history.stopped_early)
    status: Status = (
        "interrupted" if interrupted else "stopped_early" if stopped_early else "completed"
    )
    baseline = None
    if plan.baseline is not None and not interrupted:
        from rlpick.backends.sb3 import runner as sb3

        reporter.info(f"baseline: {plan.baseline.algorithm.id} on the same task, model-free")
        baseline = sb3.run(plan.baseline, reporter)
        if baseline.interrupted:
            status = "interrupted"
    result = PetsResult(
        plan=plan,
        run_dir=run_dir,
        status=status,
        time_s=wall,
        steps=int(trainer.steps),
        evaluations=tuple(bar.evaluations),
        rounds=tuple(zip(round_steps, trainer.rounds, strict=False)),
        plan_seconds_per_step=_seconds_per_planned_step(
            wall, trainer.steps, plan.params["random_steps"], trainer.rounds, bar.evaluations
        ),
        baseline=baseline,
        found_versions=found,
    )
    _save_evaluations(run_dir, tuple(bar.evaluations))
    _plot(run_dir, result)
    result = replace(result, files=files_in(run_dir, RESULT_FILE))
    write_json(run_dir / RESULT_FILE, result.to_json())
    return result


def _seconds_per_planned_step(
    wall: float, steps: int, random_steps: int, rounds: Any, evaluations: Any
) -> float | None:
    """Wall time of the planned steps (the run less its model fits and evaluations), each."""
    planned = steps - random_steps
    if planned <= 0:
        return None
    spent = wall - sum(r.time_s for r in rounds) - sum(e.duration_s for e in evaluations)
    return float(max(spent, 0.0)) / planned


def _save_evaluations(run_dir: Path, points: tuple[Any, ...]) -> None:
    np.savez(
        run_dir / "evaluations.npz",
        timesteps=np.array([p.timesteps for p in points], dtype=np.int64),
        mean=np.array([p.mean for p in points], dtype=float),
        std=np.array([p.std for p in points], dtype=float),
    )


def _plot(run_dir: Path, result: PetsResult) -> None:
    from rlpick.plots import learning_curve, line_plot

    p = result.plan
    if result.rounds:
        line_plot(
            run_dir / LOSS_FILE,
            f"pets on {p.env_name}: dynamics model",
            x=[steps for steps, _ in result.rounds],
            series={"holdout MSE (elites)": [r.holdout_mse for _, r in result.rounds]},
            xlabel="env steps",
            ylabel="validation loss",
            log_y=True,
        )
    others = []
    if result.baseline is not None:
        others.append(
            (
                f"{result.baseline.algorithm} (model-free)",
                [(e.timesteps, e.mean, e.std) for e in result.baseline.evaluations],
            )
        )
    title = f"pets on {p.env_name} (seed {p.seed})"
    learning_curve(
        run_dir / CURVE_FILE,
        title + (" - interrupted" if result.status == "interrupted" else ""),
        evaluations=[(e.timesteps, e.mean, e.std) for e in result.evaluations],
        threshold=p.threshold,
        others=others,
        label="pets evaluation (planning)",
    )


# -- rlpick eval RUN_DIR ---------------------------------------------------------------------
@dataclass(frozen=True)
class PetsEval:
    run_dir: Path
    env: str
    seed: int
    returns: tuple[float, ...]

    def to_json(self) -> dict[str, Any]:
        array = np.asarray(self.returns, dtype=float)
        return {
            "run_dir": str(self.run_dir),
            "algorithm": "pets",
            "env": self.env,
            "seed": self.seed,
            "episodes": len(self.returns),
            "mean": float(array.mean()),
            "std": float(array.std()),
            "returns": list(self.returns),
        }


def evaluate_run(run_dir: Path, *, episodes: int, seed: int | None, reporter: Reporter) -> PetsEval:
    """Replan with the saved dynamics model (no refits) for ``episodes`` episodes."""
    import json

    from rlpick.mbrl.ensemble import Ensemble
    from rlpick.mbrl.pets import PetsTrainer, evaluate
    from rlpick.mbrl.sources import load

    if episodes < 1:
        raise UsageError(f"--episodes must be at least 1, got {episodes}")
    try:
        data = json.loads((run_dir / RESULT_FILE).read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise RlpickError(f"{run_dir} is not a readable pets run folder: {exc}") from None
    if not (run_dir / MODEL_FILE).is_file():
        raise RlpickError(
            f"{run_dir} has no {MODEL_FILE}: the run ended before the model was first fitted"
        )
    target = resolve(str(data["target"]))
    factory = EnvFactory.for_target(target, data.get("env_kwargs") or {})
    params = {k: v["value"] for k, v in data["hyperparams"].items()}
    model = data["model_based"]
    reward = Source(model["reward"]["kind"], model["reward"]["source"])
    termination = Source(model["termination"]["kind"], model["termination"]["source"])
    if "function" in (reward.kind, termination.kind):
        args = yaml.safe_load((run_dir / safe_name(target.name) / "args.yml").read_text())
        reward = replace(reward, spec=_spec_of(args["reward"]["source"]))
        termination = replace(termination, spec=_spec_of(args["termination"]["source"]))
    chosen_seed = int(data["seed"]) if seed is None else seed
    with torch_threads(1):
        trainer = PetsTrainer(
            factory,
            pets_config(params, reward, termination),
            seed=chosen_seed,
            reward_fn=load(reward, target.env_id, "reward"),
            done_fn=load(termination, target.env_id, "done"),
        )
        trainer.ensemble = Ensemble.load(run_dir / MODEL_FILE)
        controller = trainer.controller(seed=chosen_seed + _EVAL_SEED_OFFSET)
        bar = reporter.progress("evaluating", episodes, unit="episodes")
        returns = []
        try:
            for episode in range(episodes):
                seed_i = chosen_seed + _EVAL_SEED_OFFSET + episode
                returns += list(evaluate(factory, controller, 1, seed=seed_i))
                bar.update(episode + 1)
        finally:
            bar.close()
    return PetsEval(run_dir, str(data["env"]), chosen_seed, tuple(float(r) for r in returns))


def _spec_of(text: str) -> str:
    """``module:function`` back from its source text ("mod:fn (given with --reward)")."""
    return text.split(" ", 1)[0]
