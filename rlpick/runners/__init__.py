"""The runner registry: the one place that names every backend ``rlpick run`` can use.

A catalog entry names its runner by key (``run: [{runner: sb3}]``); the loader checks the
key against ``RUNNERS``. This module is light: it imports no backend. The backend module
named by ``RunnerInfo.module`` is imported only when a run starts, and must define::

    def run(request: RunRequest) -> RunResult

where the result has ``to_json() -> dict`` (what ``--json`` prints and ``result.json``
holds) and ``run_dir``. Rendering lives in ``rlpick.render.<key>`` as
``render(result, console)``.
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

from rlpick.errors import RlpickError, UsageError

if TYPE_CHECKING:
    from rich.console import Console

    from rlpick.catalog import Algorithm, Catalog, RunSpec

#: Options of ``rlpick run`` that every runner accepts.
COMMON_OPTIONS = frozenset({"json", "plot", "log_folder", "seed"})


@dataclass(frozen=True)
class RunnerInfo:
    key: str
    title: str
    module: str
    target: str
    options: frozenset[str]
    #: Example targets by action space ("*" = any), for the run command the catalog shows.
    examples: Mapping[str, str]
    compares: bool = False

    def example_for(self, action_spaces: tuple[str, ...]) -> str:
        for space in action_spaces:
            if space in self.examples:
                return self.examples[space]
        return self.examples["*"]

    def accepts(self, option: str) -> bool:
        return option in COMMON_OPTIONS or option in self.options


RUNNERS: dict[str, RunnerInfo] = {
    info.key: info
    for info in (
        RunnerInfo(
            key="exact",
            title="rlpick's exact solvers (dynamic programming, LP)",
            module="rlpick.runners.exact",
            target="a gymnasium id with a tabular model (FrozenLake-v1), an MDP file "
            "(.npz, .yaml, .json, .mdp) or random:states=N,actions=A,successors=K,seed=S",
            options=frozenset(
                {"gamma", "epsilon", "horizon", "max_iter", "episodes", "env_kwargs", "hyperparam"}
            ),
            examples={"*": "FrozenLake-v1"},
        ),
        RunnerInfo(
            key="bandit",
            title="rlpick's bandit simulator (vectorised over seeds)",
            module="rlpick.runners.bandit",
            target="bernoulli:0.1,0.5,0.9 | gaussian:0,0.5,1[,sigma=1] | "
            "random-bernoulli:arms=10,seed=0 | a YAML file",
            options=frozenset({"steps", "seeds", "hyperparam"}),
            examples={"*": "bernoulli:0.1,0.5,0.9"},
            compares=True,
        ),
        RunnerInfo(
            key="sb3",
            title="Stable-Baselines3 / sb3-contrib",
            module="rlpick.runners.sb3",
            target="a gymnasium env id (CartPole-v1), module:Class or module:env-id",
            options=frozenset(
                {
                    "timesteps",
                    "n_envs",
                    "vec_env",
                    "device",
                    "eval_freq",
                    "eval_episodes",
                    "early_stop",
                    "hyperparam",
                    "env_kwargs",
                    "base",
                }
            ),
            examples={"discrete": "CartPole-v1", "*": "Pendulum-v1"},
        ),
        RunnerInfo(
            key="rllib",
            title="Ray RLlib (one machine or an existing Ray cluster)",
            module="rlpick.runners.rllib",
            target="a gymnasium env id (CartPole-v1)",
            options=frozenset(
                {
                    "timesteps",
                    "iterations",
                    "stop_reward",
                    "num_env_runners",
                    "num_envs_per_runner",
                    "num_learners",
                    "gpus_per_learner",
                    "address",
                    "hyperparam",
                    "env_kwargs",
                }
            ),
            examples={"discrete": "CartPole-v1", "*": "Pendulum-v1"},
        ),
    )
}


@dataclass(frozen=True)
class RunRequest:
    """Everything a runner needs. ``options`` holds only what the user gave explicitly.

    ``console`` writes to stderr: progress bars and notes go there, so that ``--json``
    output on stdout stays one clean document.
    """

    algorithms: tuple[Algorithm, ...]
    spec: RunSpec
    target: str
    options: Mapping[str, Any]
    log_folder: Path
    catalog: Catalog
    console: Console

    @property
    def algorithm(self) -> Algorithm:
        return self.algorithms[0]

    def option(self, name: str, default: Any = None) -> Any:
        return self.options.get(name, default)


class RunResult(Protocol):
    run_dir: Path | None

    def to_json(self) -> dict[str, Any]: ...


def runner_for(key: str) -> RunnerInfo:
    try:
        return RUNNERS[key]
    except KeyError:
        raise UsageError(f"unknown runner {key!r}; known runners: {', '.join(RUNNERS)}") from None


def flag(option: str) -> str:
    """The command-line flag of a run option: ``'num_env_runners'`` -> ``'--num-env-runners'``."""
    return "--" + option.replace("_", "-")


def check_options(info: RunnerInfo, algorithm_id: str, given: Mapping[str, Any]) -> None:
    """Refuse options that mean nothing to this runner, before any work starts."""
    stray = sorted(name for name in given if not info.accepts(name))
    if stray:
        flags = ", ".join(flag(name) for name in stray)
        accepted = ", ".join(flag(n) for n in sorted(info.options | COMMON_OPTIONS))
        raise UsageError(
            f"{flags} does not apply to {algorithm_id} (runner {info.key}: {info.title})",
            hint=f"this runner accepts: {accepted}",
        )


def execute(request: RunRequest) -> RunResult:
    """Import the backend for ``request.spec.runner`` and run it."""
    info = runner_for(request.spec.runner)
    module = importlib.import_module(info.module)
    result: RunResult = module.run(request)
    return result


def _likeness(algorithm: Algorithm, other: Algorithm) -> int:
    """How much two entries' properties overlap: action spaces first, then regime and model."""
    mine, theirs = algorithm.properties, other.properties
    score = 4 * len(set(mine.action_spaces) & set(theirs.action_spaces))
    score += 2 * len(set(mine.regimes) & set(theirs.regimes))
    score += 2 * (mine.model_access == theirs.model_access)
    score += len(set(mine.flags) & set(theirs.flags))
    return score


def _closest_runnable(algorithm: Algorithm, catalog: Catalog) -> list[str]:
    """Runnable entries a user could try instead: related first, then the same family, then
    the runnable entries whose properties overlap most (so an answer exists for every entry).
    """
    ordered = [*algorithm.related_ids("alternative_to"), *(r.id for r in algorithm.related)]
    ordered += [a.id for a in catalog.in_family(algorithm.family)]
    related = [a.id for a in catalog.algorithms if algorithm.id in {r.id for r in a.related}]
    ordered += related
    others = [a for a in catalog.algorithms if a.runnable and a.id != algorithm.id]
    others.sort(key=lambda a: -_likeness(algorithm, a))  # stable: catalog order breaks ties
    ordered += [a.id for a in others if _likeness(algorithm, a) > 0]
    found: dict[str, None] = {}
    for other_id in ordered:
        if other_id in catalog and other_id != algorithm.id and catalog.get(other_id).runnable:
            found.setdefault(other_id)
    return list(found)[:3]


def not_runnable_error(algorithm: Algorithm, catalog: Catalog) -> RlpickError:
    where = [f"{i.library} ({i.path})" for i in algorithm.implementations]
    message = f"rlpick cannot run {algorithm.id} ({algorithm.name})"
    if where:
        message += "; it is implemented in " + ", ".join(where)
    closest = _closest_runnable(algorithm, catalog)
    hint = (
        "the closest algorithms rlpick can run: " + ", ".join(closest)
        if closest
        else "see `rlpick catalog list --runnable` for what rlpick can run"
    )
    return RlpickError(message, hint=hint)


def plan_run(
    catalog: Catalog,
    algorithm_names: str,
    target: str,
    options: Mapping[str, Any],
    *,
    engine: str | None,
    log_folder: Path,
    console: Console,
) -> RunRequest:
    """Resolve ``ALGO[,ALGO...]`` and the engine into a checked RunRequest (no work yet)."""
    names = [n.strip() for n in algorithm_names.split(",") if n.strip()]
    if not names:
        raise UsageError("give at least one algorithm, e.g. `rlpick run ppo CartPole-v1`")
    algorithms = tuple(catalog.resolve(n) for n in names)
    if len({a.id for a in algorithms}) != len(algorithms):
        raise UsageError("an algorithm is listed twice in the comparison")
    if engine is not None:
        runner_for(engine)
    specs = []
    for algorithm in algorithms:
        if not algorithm.runnable:
            raise not_runnable_error(algorithm, catalog)
        spec = algorithm.run_spec(engine)
        if spec is None:
            engines = ", ".join(s.runner for s in algorithm.run)
            raise UsageError(
                f"{algorithm.id} has no {engine} engine in rlpick",
                hint=f"engines for {algorithm.id}: {engines} (choose with --engine)",
            )
        specs.append(spec)
    runners = {spec.runner for spec in specs}
    if len(runners) > 1:
        raise UsageError(
            "a comparison needs algorithms run by the same engine; got "
            + ", ".join(f"{a.id} ({s.runner})" for a, s in zip(algorithms, specs, strict=True))
        )
    info = runner_for(specs[0].runner)
    if len(algorithms) > 1 and not info.compares:
        raise UsageError(
            f"the {info.key} runner runs one algorithm at a time",
            hint="run them one by one; comparisons are supported by: "
            + ", ".join(k for k, i in RUNNERS.items() if i.compares),
        )
    check_options(info, algorithms[0].id, options)
    return RunRequest(
        algorithms=algorithms,
        spec=specs[0],
        target=target,
        options=dict(options),
        log_folder=log_folder,
        catalog=catalog,
        console=console,
    )
