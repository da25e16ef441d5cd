"""``rlpick run ALGO ENV`` through Stable-Baselines3 / sb3-contrib, and ``rlpick eval RUN_DIR``.

A run is planned first (``plan``: every option, the env, the action space and every
hyperparameter checked; nothing written) and then trained (``train``: the Zoo-style run
folder, periodic evaluation on a separate, identically wrapped env, early stop at the env's
reward threshold, the model saved even on Ctrl-C). torch, SB3 and gymnasium are imported
only inside these functions.
"""

from __future__ import annotations

import shlex
import shutil
import sys
import time
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import yaml

from rlpick.backends.api import Reporter, RunRequest
from rlpick.backends.sb3 import algorithms as algos
from rlpick.backends.sb3 import mbpo
from rlpick.backends.sb3 import safe as safety
from rlpick.backends.sb3.baseline import baseline_options, baseline_request
from rlpick.backends.sb3.envs import (
    EnvInfo,
    check_fit,
    close,
    inspect_env,
    load_normalization,
    make_vec,
    normalized,
)
from rlpick.backends.sb3.hyperparams import (
    CATALOG_DEFAULT,
    CLI,
    RLPICK,
    Config,
    Layer,
    normalize_kwargs,
    to_sb3,
)
from rlpick.backends.sb3.hyperparams import resolve as resolve_config
from rlpick.backends.sb3.policy import load_model, model_files
from rlpick.backends.sb3.report import (
    RESULT_FILE,
    EvalReport,
    RunFiles,
    Sb3Result,
    Stats,
    command_line,
    plot_learning_curve,
    read_result,
    versions,
    write_params,
    write_result,
)
from rlpick.backends.sb3.training import (
    EvalPoint,
    Progress,
    episode_returns,
    evaluation_callback,
    final_evaluation,
    progress_callback,
)
from rlpick.backends.shared import torch_threads as set_torch_threads
from rlpick.envs import EnvFactory, EnvTarget, resolve
from rlpick.errors import RlpickError, UsageError
from rlpick.runs import next_run_dir

if TYPE_CHECKING:
    from rlpick.backends.sb3.mbpo import ModelPlan
    from rlpick.backends.sb3.safe import SafePlan
    from rlpick.catalog import RunPreset

DEFAULT_EVAL_EPISODES = 5
#: Evaluation episodes run side by side in this many envs (same wrappers, fewer steps).
MAX_EVAL_ENVS = 5
_EVAL_SEED_OFFSET = 10_000


@dataclass(frozen=True)
class Plan:
    """A checked run: everything decided, nothing created yet."""

    algorithm: algos.Sb3Algorithm
    runs_on: algos.Sb3Algorithm
    target: EnvTarget
    factory: EnvFactory
    env: EnvInfo
    config: Config
    preset_key: str | None
    preset: RunPreset | None
    seed: int
    seed_source: str
    device: str
    device_source: str
    vec_env: str
    eval_freq: int
    eval_episodes: int
    early_stop: bool
    log_folder: Path
    args: dict[str, Any]
    reproduce: str
    notes: tuple[str, ...]
    safe: SafePlan | None = None
    model: ModelPlan | None = None

    @property
    def budget(self) -> int:
        return int(self.config["n_timesteps"])

    @property
    def n_envs(self) -> int:
        return int(self.config["n_envs"])

    @property
    def policy(self) -> str:
        return str(self.config["policy"])

    @property
    def threshold(self) -> float | None:
        return self.env.reward_threshold

    @property
    def sibling(self) -> tuple[Plan, str] | None:
        """The ``--baseline`` run drawn beside this one, and how it differs."""
        if self.safe is not None and self.safe.baseline is not None:
            return self.safe.baseline, "unconstrained"
        if self.model is not None and self.model.baseline is not None:
            return self.model.baseline, "model-free"
        return None


# -- planning ------------------------------------------------------------------------------
def default_eval_freq(budget: int) -> int:
    """About twenty evaluations per run, at least every 1,000 and at most every 25,000 steps."""
    return min(budget, max(1_000, min(25_000, budget // 20)))


def plan(request: RunRequest) -> Plan:
    """Check everything a run needs, from options to hyperparameters, without side effects.

    The options' types and bounds were checked against their declarations already."""
    algorithm = algos.get(request.algorithm.id)
    vec_env = str(request.option("vec_env", "dummy"))
    device_option = request.option("device")
    timesteps = request.option("timesteps")
    n_envs = request.option("n_envs")
    eval_episodes = int(request.option("eval_episodes", DEFAULT_EVAL_EPISODES))
    base = request.option("base")
    if base is not None and not algorithm.goal_relabelling:
        raise UsageError(
            f"--base applies to her only (it picks the algorithm under HER), not to {algorithm.id}"
        )

    target = resolve(request.target)
    factory, env = inspect_env(target, request.option("env_kwargs"))
    runs_on = algos.her_base(base, env.action_kind) if algorithm.goal_relabelling else algorithm
    check_fit(algorithm, env, runs_on)

    cls = algos.load_class(runs_on)
    spec = request.spec
    preset_key = next((k for k in (env.env_id, env.name) if k and k in spec.presets), None)
    preset = spec.presets[preset_key] if preset_key else None
    entry = f"catalog/algorithms/{algorithm.id}.yaml"
    layers = [Layer(CATALOG_DEFAULT, spec.defaults, f"{entry} run.defaults")]
    if preset is not None and preset_key is not None:
        label = f"preset {preset_key} ({'tuned' if preset.tuned else 'untuned'})"
        layers.append(Layer(label, preset.values, f"{entry} run.presets.{preset_key}"))
    layers.append(Layer(CLI, request.option("hyperparam") or {}, "--hyperparam", user=True))
    dedicated = {"n_timesteps": timesteps, "n_envs": n_envs}
    for key, value in dedicated.items():
        if value is not None:
            flag = "--timesteps" if key == "n_timesteps" else "--n-envs"
            layers.append(Layer(flag, {key: value}, flag, user=True))
    safe, layers = safety.plan_safety(algorithm, request, factory, env.name, layers)
    if safe is not None:
        factory = replace(factory, cost=safe.cost)
    model, layers = mbpo.plan_model(algorithm, request, env.env_id or env.name, layers)
    fixed: dict[str, Any] | None = None
    if algorithm.goal_relabelling:
        fixed = {"replay_buffer_class": "HerReplayBuffer"}
    elif model is not None:
        fixed = {"replay_buffer_class": "MixedReplayBuffer", "replay_buffer_kwargs": None}
    elsewhere = mbpo.MODEL_KEYS if model is not None else ()
    config = resolve_config(
        cls, layers, class_name=runs_on.class_name, fixed=fixed, elsewhere=elsewhere
    )
    if model is not None:
        mbpo.check_model_config(config.values())
    if env.dict_observations and config["policy"] == "MlpPolicy" and config.source("policy") != CLI:
        config = config.with_value("policy", "MultiInputPolicy", f"{RLPICK} (Dict observations)")
    to_sb3(config, env.action_shape)  # structured values checked now, not after the folder exists

    if device_option is not None:
        device, device_source = str(device_option), "--device"
    elif runs_on.on_policy and "Cnn" not in str(config["policy"]):
        device, device_source = "cpu", f"{RLPICK} (on-policy MLP policies run fastest on CPU)"
    else:
        device, device_source = "auto", "SB3 default"
    if device == "cuda":
        import torch

        if not torch.cuda.is_available():
            raise RlpickError(
                "--device cuda: torch sees no CUDA GPU on this machine",
                hint="use --device cpu (or auto), or install a CUDA build of torch",
            )

    seed, seed_source = request.seed, request.seed_source
    budget = int(config["n_timesteps"])
    eval_freq_option = request.option("eval_freq")
    if eval_freq_option is not None:
        eval_freq = int(eval_freq_option)
    elif model is not None:  # sample efficiency is the point: a finer curve over fewer steps
        eval_freq = mbpo.default_eval_freq(budget)
    else:
        eval_freq = default_eval_freq(budget)
    early_stop = bool(request.option("early_stop", True))

    notes = list(env.notes) + list(safe.notes if safe is not None else ())
    notes += list(model.notes if model is not None else ())
    if preset is None:
        notes.append(
            f"no preset for {env.name} in {entry}: catalog defaults over SB3's defaults (untuned)"
        )
    if early_stop and env.reward_threshold is None and eval_freq > 0:
        notes.append(f"{env.name} has no reward threshold: training runs the whole budget")
    if eval_freq <= 0:
        notes.append("periodic evaluation is off (--eval-freq <= 0): no best model, no early stop")

    args: dict[str, Any] = {
        "algo": algorithm.id,
        "base": None if runs_on is algorithm else runs_on.id,
        "env": request.target,
        "env_kwargs": dict(request.option("env_kwargs") or {}),
        "seed": seed,
        "n_timesteps": budget,
        "n_envs": int(config["n_envs"]),
        "vec_env": vec_env,
        "device": device,
        "eval_freq": eval_freq,
        "eval_episodes": eval_episodes,
        "early_stop": early_stop,
        "hyperparams": dict(request.option("hyperparam") or {}),
        "log_folder": str(request.log_folder),
    }
    if safe is not None:
        args.update(cost_limit=safe.cost_limit, cost=safe.cost or None)
        if request.option("baseline") is not None:
            chosen = safety.check_baseline(str(request.option("baseline")), env.action_kind)
            args["baseline"] = chosen
            same = algos.get(chosen).path == runs_on.path
            kept = {k: v for k, v in config.chosen().items() if k not in ("n_timesteps", "n_envs")}
            baseline = safety.baseline_request(
                request, chosen, budget, int(config["n_envs"]), safe, kept if same else None
            )
            if same:
                notes.append(
                    f"baseline {chosen} uses {algorithm.id}'s {runs_on.class_name} settings"
                )
            safe = replace(safe, baseline=plan(baseline))
    if model is not None and request.option("baseline") is not None:
        chosen = mbpo.check_baseline(str(request.option("baseline")), env.action_kind)
        args["baseline"] = chosen
        options = {**baseline_options(request, budget, 1), "eval_freq": eval_freq}
        sibling = baseline_request(request, chosen, options)
        model = replace(model, baseline=plan(sibling))
        notes.append(f"baseline {chosen}: its own preset, the same budget and evaluations")
    if model is not None:
        args.update(reward=request.option("reward"), termination=request.option("termination"))
    return Plan(
        algorithm=algorithm,
        runs_on=runs_on,
        target=target,
        factory=factory,
        env=env,
        config=config,
        preset_key=preset_key,
        preset=preset,
        seed=seed,
        seed_source=seed_source,
        device=device,
        device_source=device_source,
        vec_env=vec_env,
        eval_freq=eval_freq,
        eval_episodes=eval_episodes,
        early_stop=early_stop,
        log_folder=request.log_folder,
        args=args,
        reproduce=reproduce_command(request, seed),
        notes=tuple(notes),
        safe=safe,
        model=model,
    )


def _flow(value: Any) -> str:
    return (
        yaml.safe_dump(value, default_flow_style=True, width=10_000)
        .strip()
        .removesuffix("...")
        .strip()
    )


def reproduce_command(request: RunRequest, seed: int) -> str:
    """The ``rlpick run`` line that repeats this run (same seed, same explicit options)."""
    parts = ["rlpick", "run", request.algorithm.id, request.target, "--seed", str(seed)]
    flags = {
        "timesteps": "--timesteps",
        "n_envs": "--n-envs",
        "vec_env": "--vec-env",
        "device": "--device",
        "eval_freq": "--eval-freq",
        "eval_episodes": "--eval-episodes",
        "base": "--base",
        "cost_limit": "--cost-limit",
        "cost": "--cost",
        "baseline": "--baseline",
        "reward": "--reward",
        "termination": "--termination",
    }
    for name, flag in flags.items():
        if request.option(name) is not None:
            parts += [flag, str(request.option(name))]
    if request.option("early_stop") is False:
        parts.append("--no-early-stop")
    for option, flag in (("hyperparam", "-p"), ("env_kwargs", "--env-kwargs")):
        for key, value in (request.option(option) or {}).items():
            parts += [flag, f"{key}={_flow(value)}"]
    parts += ["-f", str(request.log_folder)]
    return " ".join(shlex.quote(p) for p in parts)


# -- training ------------------------------------------------------------------------------
@contextmanager
def torch_threads(device: str, policy: str) -> Iterator[int | None]:
    """One torch thread for small policies on CPU: faster, and fair to other processes."""
    with set_torch_threads(None if device == "cuda" or "Cnn" in policy else 1) as threads:
        yield threads


def _build_envs(plan: Plan, files: RunFiles) -> tuple[Any, Any]:
    venv = make_vec(plan.factory, plan.n_envs, plan.seed, plan.vec_env, files.run_dir)
    # one eval env for safe runs, so that each evaluation's episode costs are exactly its own
    n_eval = 1 if plan.safe is not None else min(plan.eval_episodes, MAX_EVAL_ENVS)
    eval_seed = (plan.seed + _EVAL_SEED_OFFSET) % (2**31 - 1)
    eval_venv = make_vec(plan.factory, n_eval, eval_seed, plan.vec_env, None)
    if plan.safe is not None:
        venv, eval_venv = safety.recorded(venv), safety.recorded(eval_venv)
    options = normalize_kwargs(plan.config)
    if options is not None:
        venv = normalized(venv, options, training=True)
        eval_venv = normalized(eval_venv, options, training=False)
    return venv, eval_venv


def _build_model(plan: Plan, venv: Any) -> Any:
    cls = algos.load_class(plan.runs_on)
    kwargs = to_sb3(plan.config, plan.env.action_shape)
    if plan.algorithm.goal_relabelling:
        from stable_baselines3 import HerReplayBuffer

        kwargs["replay_buffer_class"] = HerReplayBuffer
    if plan.model is not None:
        from rlpick.backends.sb3.model_training import MixedReplayBuffer, buffer_kwargs

        kwargs["replay_buffer_class"] = MixedReplayBuffer
        kwargs["replay_buffer_kwargs"] = buffer_kwargs(plan.model)
    try:
        return cls(plan.policy, venv, seed=plan.seed, device=plan.device, verbose=0, **kwargs)
    except (TypeError, ValueError, AssertionError, KeyError) as exc:
        raise RlpickError(
            f"cannot build {plan.runs_on.class_name} with these settings: "
            f"{type(exc).__name__}: {' '.join(str(exc).split())}",
            hint="check the hyperparameters printed above; change them with -p key=value",
        ) from None


def run(plan: Plan, reporter: Reporter) -> Sb3Result:
    """Train as planned; the run folder gets every file, even when training is interrupted."""
    run_dir = next_run_dir(plan.log_folder, plan.algorithm.id, plan.env.name)
    files = RunFiles(run_dir, plan.env.name)
    write_params(files, plan.config, plan.args, command_line(sys.argv), plan.reproduce)
    reporter.info(f"log path: {run_dir}")

    progress = Progress(reporter, plan.budget, f"{plan.algorithm.id} {plan.env.name}")
    venv = eval_venv = None
    with torch_threads(plan.device, plan.policy) as threads:
        try:
            try:
                venv, eval_venv = _build_envs(plan, files)
                model = _build_model(plan, venv)
            except RlpickError:
                shutil.rmtree(run_dir, ignore_errors=True)  # ours, made a moment ago, no results
                raise
            started = time.perf_counter()

            def clock() -> float:
                return time.perf_counter() - started

            def on_new_best() -> None:
                normalizer = model.get_vec_normalize_env()
                if normalizer is not None:
                    normalizer.save(str(files.best_vecnormalize))

            callbacks = [progress_callback(progress)]
            evaluation = None
            if plan.eval_freq > 0:
                evaluation = evaluation_callback(
                    masking=plan.runs_on.masking,
                    eval_env=eval_venv,
                    eval_freq=max(plan.eval_freq // plan.n_envs, 1),
                    episodes=plan.eval_episodes,
                    run_dir=run_dir,
                    threshold=plan.threshold,
                    early_stop=plan.early_stop,
                    on_new_best=on_new_best,
                    clock=clock,
                    progress=progress,
                )
                callbacks.append(evaluation)
            costs = safety.Tracking.start(plan.safe, eval_venv)
            if costs is not None:
                callbacks.append(costs.callback)
            modelling = None
            if plan.model is not None:
                from rlpick.backends.sb3.model_training import ModelLog, model_callback

                model_log = ModelLog()
                modelling = model_callback(plan.model, model_log, progress, plan.seed)
                callbacks.append(modelling)
            interrupted = False
            try:
                model.learn(plan.budget, callback=callbacks, progress_bar=False)
            except KeyboardInterrupt:
                interrupted = True
            except Exception as exc:
                raise RlpickError(
                    f"training stopped with {type(exc).__name__}: {' '.join(str(exc).split())}",
                    hint=f"the files so far are in {run_dir}; rerun with --debug for the traceback",
                ) from exc
            finally:
                progress.stop(int(model.num_timesteps))
            wall = clock()
            model.save(str(files.model))
            if costs is not None:
                safety.save_critic(costs.callback, run_dir)
            if modelling is not None:
                modelling.save(run_dir)
            normalizer = model.get_vec_normalize_env()
            if normalizer is not None:
                normalizer.save(str(files.vecnormalize))
            final = None
            if not interrupted:
                try:
                    rewards = final_evaluation(
                        model, eval_venv, plan.eval_episodes, plan.runs_on.masking
                    )
                    final = Stats(float(rewards.mean()), float(rewards.std()), int(rewards.size))
                except KeyboardInterrupt:
                    interrupted = True
        finally:
            close(*(e for e in (venv, eval_venv) if e is not None))

    points = tuple(evaluation.points) if evaluation is not None else ()
    baseline = None
    if plan.sibling is not None and not interrupted:
        other, differs = plan.sibling
        reporter.info(f"baseline: {other.algorithm.id} on the same task, {differs}")
        baseline = run(other, reporter)
        interrupted = baseline.interrupted
    result = _result(
        plan,
        files,
        model=model,
        wall=wall,
        threads=threads,
        points=points,
        final=final,
        early_stopped=bool(evaluation is not None and evaluation.stopped_early),
        interrupted=interrupted,
    )
    if costs is not None and plan.safe is not None:
        summary = costs.summary(plan.safe, points, plan.eval_episodes, final, baseline)
        result = replace(result, safe=summary)
        safety.plot(files.curve, result.to_json(), None if baseline is None else baseline.to_json())
    elif modelling is not None and plan.model is not None:
        from rlpick.backends.sb3.report import model_summary, plot_model_run

        summary = model_summary(plan.model, model_log, result, baseline)
        result = replace(result, model_based=summary)
        plot_model_run(files, result, baseline)
    else:
        plot_learning_curve(files, result)
    result = replace(result, files=tuple(sorted({*files.existing(), RESULT_FILE})))
    write_result(files, result)
    return result


def _result(
    plan: Plan,
    files: RunFiles,
    *,
    model: Any,
    wall: float,
    threads: int | None,
    points: tuple[EvalPoint, ...],
    final: Stats | None,
    early_stopped: bool,
    interrupted: bool,
) -> Sb3Result:
    threshold = plan.threshold
    solved = next((p for p in points if threshold is not None and p.mean >= threshold), None)
    best_point = max(points, key=lambda p: p.mean, default=None)
    best = (
        None
        if best_point is None
        else Stats(best_point.mean, best_point.std, best_point.episodes, best_point.timesteps)
    )
    reached = threshold is not None and (
        solved is not None or (final is not None and final.mean >= threshold)
    )
    timesteps = int(model.num_timesteps)
    preset = None
    if plan.preset is not None:
        preset = {"env": plan.preset_key, "tuned": plan.preset.tuned, "source": plan.preset.source}
    notes = list(plan.notes)
    if interrupted:
        notes.append("interrupted: the model and the results so far are saved")
    return Sb3Result(
        run_dir=files.run_dir,
        algorithm=plan.algorithm.id,
        sb3_class=plan.runs_on.path,
        base=None if plan.runs_on is plan.algorithm else plan.runs_on.id,
        env=plan.env.name,
        target=plan.target.text,
        env_kwargs=dict(plan.factory.kwargs),
        seed=plan.seed,
        budget=plan.budget,
        timesteps=timesteps,
        n_envs=plan.n_envs,
        device=str(model.device),
        torch_threads=threads,
        time_s=wall,
        steps_per_second=timesteps / wall if wall > 0 else 0.0,
        final_eval=final,
        best_eval=best,
        reward_threshold=threshold,
        threshold_reached=reached,
        solved_at=solved,
        early_stopped=early_stopped,
        interrupted=interrupted,
        evaluations=points,
        preset=preset,
        config=plan.config,
        normalize=normalize_kwargs(plan.config) is not None,
        versions=versions(),
        notes=tuple(notes),
    )


# -- rlpick eval RUN_DIR ---------------------------------------------------------------------
def evaluate_run(
    run_dir: Path,
    *,
    episodes: int,
    best: bool,
    seed: int | None,
    reporter: Reporter,
) -> EvalReport:
    """Load a saved run (its VecNormalize statistics frozen) and evaluate it again."""
    if episodes < 1:
        raise UsageError(f"--episodes must be at least 1, got {episodes}")
    data = _read_run(run_dir)
    algorithm = algos.get(str(data["algorithm"]))
    runs_on = algos.get(str(data["base"])) if data.get("base") else algorithm
    model_path, stats_path = model_files(run_dir, data, best)
    factory = EnvFactory.for_target(resolve(str(data["target"])), data.get("env_kwargs") or {})
    chosen_seed = int(data["seed"]) if seed is None else seed
    policy = str((data.get("hyperparams") or {}).get("policy", {}).get("value", "MlpPolicy"))
    with torch_threads("cpu", policy):
        venv = make_vec(factory, 1, chosen_seed, "dummy", None)
        try:
            if stats_path is not None:
                venv = load_normalization(stats_path, venv)
            model = load_model(runs_on, model_path, venv)
            rewards, lengths = _evaluate_with_progress(
                model, venv, episodes, runs_on.masking, reporter
            )
        finally:
            close(venv)
    return EvalReport(
        run_dir=run_dir,
        algorithm=algorithm.id,
        env=str(data["env"]),
        model_file=str(model_path),
        vecnormalize=None if stats_path is None else str(stats_path),
        seed=chosen_seed,
        rewards=tuple(float(r) for r in rewards),
        lengths=tuple(int(n) for n in lengths),
        training_final_eval=data.get("final_eval"),
    )


def _read_run(run_dir: Path) -> Mapping[str, Any]:
    if not run_dir.is_dir():
        raise UsageError(
            f"{run_dir} is not a folder",
            hint="give a run folder such as logs/ppo/CartPole-v1_1",
        )
    try:
        data = read_result(run_dir)
    except FileNotFoundError:
        raise RlpickError(
            f"{run_dir} has no result.json, so it is not an rlpick run folder",
            hint="give a run folder such as logs/ppo/CartPole-v1_1",
        ) from None
    except ValueError as exc:
        raise RlpickError(f"{run_dir}/result.json is not valid JSON: {exc}") from None
    if data.get("runner") != "sb3":
        raise RlpickError(
            f"{run_dir} is a {data.get('runner', 'unknown')} run; rlpick eval loads SB3 runs",
        )
    return data


def _evaluate_with_progress(
    model: Any, env: Any, episodes: int, masking: bool, reporter: Reporter
) -> tuple[np.ndarray, np.ndarray]:
    """``episode_returns`` with a bar of the episodes done."""
    bar = reporter.progress("evaluating", episodes, unit="episodes")
    try:

        def count(locals_: dict[str, Any], _globals: dict[str, Any]) -> None:
            bar.update(int(np.sum(locals_["episode_counts"])))

        returns = episode_returns(model, env, episodes, masking, callback=count)
        bar.update(episodes)
    finally:
        bar.close()
    return returns
