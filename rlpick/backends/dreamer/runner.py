"""``rlpick run dreamerv3 ENV``: plan (every check, nothing written), then run; ``rlpick eval``.

Settings come in layers, each value keeping its source: rlpick's defaults
(``spec.KEYS``) < the catalog entry's ``run.defaults`` < its preset for the env <
``--hyperparam`` < the budget flags. The run folder::

    logs/dreamerv3/<EnvId>_<N>/
      agent.pt  config.yml  result.json  learning_curve.png  model_loss.png
"""

from __future__ import annotations

import importlib
import math
import time
from dataclasses import asdict, dataclass, field, replace
from functools import partial
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

from rlpick.backends.api import Reporter, RunRequest, Status
from rlpick.backends.dreamer import BACKEND
from rlpick.backends.dreamer.spec import DREAMER_DEFAULT, TABLE
from rlpick.backends.envelope import result_envelope, versions
from rlpick.backends.keytable import settings_json
from rlpick.backends.shared import (
    EnvelopeFromPlan,
    EvaluationsMixin,
    TrainingBar,
    torch_threads,
)
from rlpick.envs import EnvFactory, EnvTarget, action_kind, build, resolve, reward_threshold
from rlpick.errors import MissingDependencyError, RlpickError, UsageError
from rlpick.runs import files_in, next_run_dir, write_json

if TYPE_CHECKING:
    from rlpick.backends.policies import PolicyEval
    from rlpick.catalog import RunPreset

RESULT_FILE, CURVE_FILE, LOSS_FILE = "result.json", "learning_curve.png", "model_loss.png"
AGENT_FILE, CONFIG_FILE = "agent.pt", "config.yml"
INSTALL = 'pip install "rlpick[dreamer]"'
DEFAULT_BUDGET = 10_000
DEFAULT_EVAL_EPISODES = 3
#: Episode cap for an env that registers none (TorchRL's StepCounter truncates there).
DEFAULT_MAX_STEPS = 1_000
_EXTRA_MODULE = "torchrl.objectives.dreamer_v3"
_FITS = "mbpo or pets (state vectors, continuous actions)"


def require_extra() -> None:
    """TorchRL's DreamerV3 (torchrl>=0.15), or MissingDependencyError (exit 3)."""
    try:
        importlib.import_module(_EXTRA_MODULE)
    except ImportError:
        raise MissingDependencyError(
            f"dreamerv3 runs on TorchRL's DreamerV3 ({_EXTRA_MODULE}, torchrl>=0.15), which is "
            "not installed; the dreamer extra cannot share an env with the marl extra "
            "(BenchMARL pins torchrl<0.12), so give it its own venv",
            hint=INSTALL,
        ) from None


@dataclass(frozen=True)
class Plan:
    """A checked run: everything decided, nothing created yet."""

    algorithm: str
    target: EnvTarget
    factory: EnvFactory
    threshold: float | None
    max_steps: int
    params: dict[str, Any]
    sources: dict[str, str]
    preset_key: str | None
    preset: RunPreset | None
    budget: int
    eval_freq: int
    eval_episodes: int
    early_stop: bool
    seed: int
    seed_source: str
    log_folder: Path
    notes: tuple[str, ...] = ()

    @property
    def env_name(self) -> str:
        return self.target.name

    def make_env(self) -> Any:
        """A callable that builds a gymnasium env of the target (errors made clear by
        ``build``)."""
        return partial(build, self.factory, self.env_name)


def _probe(factory: EnvFactory, name: str) -> tuple[float | None, int | None]:
    """(reward threshold, registered episode cap) of the env, checked for this backend."""
    env = build(factory, name)
    try:
        kind = action_kind(env.action_space)
        obs, act = env.observation_space, env.action_space
        threshold = reward_threshold(env)
        spec = getattr(env, "spec", None)
        cap = getattr(spec, "max_episode_steps", None)
    finally:
        env.close()
    if kind != "continuous" or len(act.shape) != 1:
        raise RlpickError(
            f"rlpick's dreamerv3 takes a 1-D continuous (Box) action space; {name} has "
            f"{str(kind or 'other').replace('_', '-')} actions ({act})",
            hint=f"for discrete actions try dqn or ppo (rlpick recommend --env {name} lists "
            "what fits)",
        )
    bounded = all(math.isfinite(float(v)) for v in (*act.low, *act.high))
    if not bounded:
        raise RlpickError(
            f"rlpick's dreamerv3 squashes actions into the action bounds; {name}'s are not "
            f"finite ({act})",
            hint="rescale the actions with a gymnasium wrapper (RescaleAction)",
        )
    if type(obs).__name__ != "Box" or len(obs.shape) != 1:
        raise RlpickError(
            f"rlpick's dreamerv3 models state vectors (a 1-D Box); {name} observes {obs}",
            hint="pixel observations are not wired in (TorchRL's DreamerV3 image encoder "
            "and decoder are not used here); flatten other observations with "
            f"FlattenObservation. For state vectors, {_FITS} also fit",
        )
    return threshold, None if cap is None else int(cap)


def plan(request: RunRequest) -> Plan:
    """Check the env and every setting, then that the extra is installed."""
    target = resolve(request.target)
    factory = EnvFactory.for_target(target, dict(request.option("env_kwargs") or {}))
    threshold, cap = _probe(factory, target.name)

    entry = "catalog/algorithms/dreamerv3.yaml"
    settings = TABLE.layered(
        request,
        target,
        entry=entry,
        default_label=DREAMER_DEFAULT,
        budget=DEFAULT_BUDGET,
        eval_freq=1_000,
        eval_episodes=DEFAULT_EVAL_EPISODES,
    )
    params, sources = settings.params, settings.sources
    preset_key, preset = settings.preset_key, settings.preset
    budget = settings.budget
    first_update = 2 * params["batch_size"] * params["seq_len"]
    if budget < first_update:
        raise UsageError(
            f"the budget of {budget} steps ends before the first update, which waits for "
            f"{first_update} steps in the buffer (2 x batch_size x seq_len)",
            hint="raise --timesteps or lower -p batch_size / -p seq_len",
        )
    early_stop = bool(request.option("early_stop", True))
    notes = list(target.notes) + settings.notes(target, entry, threshold, early_stop)
    if cap is None:
        notes.append(f"{target.name} registers no episode cap: episodes end at {DEFAULT_MAX_STEPS}")
    require_extra()
    return Plan(
        algorithm=request.algorithm.id,
        target=target,
        factory=factory,
        threshold=threshold,
        max_steps=cap or DEFAULT_MAX_STEPS,
        params=params,
        sources=sources,
        preset_key=preset_key,
        preset=preset,
        budget=budget,
        eval_freq=settings.eval_freq,
        eval_episodes=settings.eval_episodes,
        early_stop=early_stop,
        seed=request.seed,
        seed_source=request.seed_source,
        log_folder=request.log_folder,
        notes=tuple(notes),
    )


# -- the result ----------------------------------------------------------------------------
@dataclass(frozen=True)
class DreamerResult(EvaluationsMixin, EnvelopeFromPlan):
    plan: Plan
    run_dir: Path | None
    status: Status
    time_s: float
    steps: int
    updates: int
    update_time_s: float
    evaluations: tuple[Any, ...]
    losses: tuple[tuple[int, dict[str, float]], ...]
    files: tuple[str, ...] = ()
    found_versions: dict[str, str] = field(default_factory=dict)

    @property
    def steps_per_s(self) -> float | None:
        return self.steps / self.time_s if self.time_s > 0 else None

    @property
    def updates_per_s(self) -> float | None:
        return self.updates / self.update_time_s if self.update_time_s > 0 else None

    def to_json(self) -> dict[str, Any]:
        p = self.plan

        def point(e: Any) -> dict[str, Any] | None:
            return None if e is None else asdict(e)

        return {
            **result_envelope("dreamer", self),
            "env": p.env_name,
            "env_kwargs": dict(p.factory.kwargs),
            "budget": p.budget,
            "timesteps": self.steps,
            "updates": self.updates,
            "env_steps_per_s": self.steps_per_s,
            "updates_per_s": self.updates_per_s,
            "max_episode_steps": p.max_steps,
            "reward_threshold": p.threshold,
            "final_eval": point(self.last_eval),
            "best_eval": point(self.best_eval),
            "evaluations": [point(e) for e in self.evaluations],
            "losses": [{"timesteps": steps, **losses} for steps, losses in self.losses],
            **settings_json(p),
        }


# -- running -------------------------------------------------------------------------------
def run(plan: Plan, reporter: Reporter) -> DreamerResult:
    """Train as planned; the agent and the results so far are saved even on Ctrl-C."""
    from rlpick.dreamer.agent import DreamerConfig
    from rlpick.dreamer.training import BatchInfo, DreamerTrainer

    found = versions(BACKEND.packages)
    run_dir = next_run_dir(plan.log_folder, plan.algorithm, plan.env_name)
    (run_dir / CONFIG_FILE).write_text(yaml.safe_dump(dict(plan.params), sort_keys=True))
    reporter.info(f"log path: {run_dir}")
    bar = TrainingBar(
        reporter,
        f"{plan.algorithm} {plan.env_name}",
        plan.budget,
        threshold=plan.threshold,
        early_stop=plan.early_stop,
    )

    def on_batch(batch: BatchInfo) -> None:
        ret = "" if batch.episode_return is None else f"episode return {batch.episode_return:.1f}"
        bar.news(batch.steps, ", ".join(t for t in (ret, f"{batch.updates} updates") if t))

    interrupted = False
    history = None
    started = time.perf_counter()
    with torch_threads(1):
        trainer = DreamerTrainer(
            plan.make_env(),
            DreamerConfig(**plan.params),
            max_steps=plan.max_steps,
            seed=plan.seed,
        )
        try:
            history = trainer.run(
                plan.budget,
                eval_every=plan.eval_freq,
                eval_episodes=plan.eval_episodes,
                on_batch=on_batch,
                on_eval=bar.evaluated,
            )
        except KeyboardInterrupt:
            interrupted = True
        finally:
            bar.close()
        wall = time.perf_counter() - started
        trainer.agent.save(run_dir / AGENT_FILE)
    stopped_early = bool(history is not None and history.stopped_early)
    status: Status = (
        "interrupted" if interrupted else "stopped_early" if stopped_early else "completed"
    )
    result = DreamerResult(
        plan=plan,
        run_dir=run_dir,
        status=status,
        time_s=wall,
        steps=trainer.steps,
        updates=trainer.updates,
        update_time_s=trainer.update_time_s,
        evaluations=tuple(bar.evaluations),
        losses=tuple(trainer.losses),
        found_versions=found,
    )
    _plot(run_dir, result)
    result = replace(result, files=files_in(run_dir, RESULT_FILE))
    write_json(run_dir / RESULT_FILE, result.to_json())
    return result


def _plot(run_dir: Path, result: DreamerResult) -> None:
    from rlpick.plots import learning_curve, line_plot

    p = result.plan
    losses = [(steps, row) for steps, row in result.losses if row]
    if losses:
        names = {"loss_model_reco": "reconstruction", "loss_model_reward": "reward"}
        line_plot(
            run_dir / LOSS_FILE,
            f"dreamerv3 on {p.env_name}: world model",
            x=[steps for steps, _ in losses],
            series={label: [row[key] for _, row in losses] for key, label in names.items()},
            xlabel="env steps",
            ylabel="loss (last update of each batch)",
            log_y=True,
        )
    title = f"dreamerv3 on {p.env_name} (seed {p.seed})"
    learning_curve(
        run_dir / CURVE_FILE,
        title + (" - interrupted" if result.status == "interrupted" else ""),
        evaluations=[(e.timesteps, e.mean, e.std) for e in result.evaluations],
        threshold=p.threshold,
        label="dreamerv3 evaluation (actor mode)",
    )


# -- rlpick eval RUN_DIR ---------------------------------------------------------------------
def evaluate_run(
    run_dir: Path, *, episodes: int, seed: int | None, reporter: Reporter
) -> PolicyEval:
    """Act with the saved agent (actor mode, no training) for ``episodes`` episodes."""
    from rlpick.backends.policies import PolicyEval, read_run
    from rlpick.dreamer.agent import Agent
    from rlpick.dreamer.training import EVAL_SEED_OFFSET

    if episodes < 1:
        raise UsageError(f"--episodes must be at least 1, got {episodes}")
    data = read_run(run_dir)
    if not (run_dir / AGENT_FILE).is_file():
        raise RlpickError(f"{run_dir} has no {AGENT_FILE}: it is not a finished dreamerv3 run")
    require_extra()
    target = resolve(str(data["target"]))
    factory = EnvFactory.for_target(target, data.get("env_kwargs") or {})
    chosen = int(data["seed"]) if seed is None else seed
    bar = reporter.progress("evaluating", episodes, unit="episodes")
    found: list[tuple[float, int]] = []
    try:
        with torch_threads(1):
            agent = Agent.load(
                run_dir / AGENT_FILE, partial(build, factory, target.name), seed=chosen
            )
            for episode in range(episodes):
                found += agent.evaluate(1, seed=chosen + EVAL_SEED_OFFSET + episode)
                bar.update(episode + 1, info=f"last return {found[-1][0]:.1f}")
    finally:
        bar.close()
    return PolicyEval(
        run_dir=run_dir,
        runner="dreamer",
        algorithm=str(data.get("algorithm", "dreamerv3")),
        env=str(data["env"]),
        best=False,
        seed=chosen,
        returns=tuple(r for r, _ in found),
        lengths=tuple(n for _, n in found),
        training_final_eval=data.get("final_eval"),
    )
