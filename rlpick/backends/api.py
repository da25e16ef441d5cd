"""The contract between rlpick and a backend: options, the run request, the reporter, hooks.

A backend is one ``Backend`` value, exported as ``BACKEND`` by ``rlpick.backends.<key>``
(a light module: data and lazy imports only). ``docs/architecture.md`` describes the whole
life of a run; in short::

    request = planning.plan_run(...)         # catalog entry, target, checked options
    plan = backend.plan(request)             # everything decided, nothing written
    backend.render_plan(plan, console)       # the CLI shows it (stderr)
    result = backend.run(plan, reporter)     # the work; progress goes through the reporter
    backend.render(result, console)          # or print result.to_json() for --json

Nothing in this module imports rich, numpy or a backend's library.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from contextlib import AbstractContextManager, nullcontext
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal, Protocol

from rlpick.errors import UsageError
from rlpick.values import Check

if TYPE_CHECKING:
    from rich.console import Console

    from rlpick.catalog import Algorithm, Catalog, RunSpec

#: What an option's value is. ``assignments`` is a repeatable ``key=value`` flag whose
#: values are read as YAML (``-p lr=3.0e-4``); it arrives as a dict.
OptionKind = Literal["int", "real", "str", "bool", "assignments"]

#: How a run ended (the envelope's ``status``).
Status = Literal["completed", "stopped_early", "interrupted"]


@dataclass(frozen=True)
class Option:
    """One ``rlpick run`` option, declared once: its flag, ``--help`` line and checks.

    ``default`` is what the backend uses when neither the user nor the catalog entry gives
    a value (``None``: there is no fixed default; ``default_text`` may say what happens).
    Typer always sees ``None``, so a backend knows what the user gave explicitly.
    """

    name: str
    kind: OptionKind
    help: str
    panel: str | None = None  # None: the backend's panel
    default: Any = None
    default_text: str | None = None
    ge: float | None = None
    gt: float | None = None
    le: float | None = None
    lt: float | None = None
    choices: tuple[str, ...] = ()
    short: str | None = None
    envvar: str | None = None
    #: The long flag when it cannot be spelled from ``name`` (a Python keyword: ``--lambda``).
    long: str | None = None

    @property
    def flag(self) -> str:
        return self.long or flag(self.name)

    @cached_property
    def value_check(self) -> Check | None:
        """The ``Check`` of a plain value (``None`` for ``assignments``)."""
        if self.kind == "assignments":
            return None
        kind = {"int": "int", "real": "real", "bool": "bool", "str": "str"}[self.kind]
        if self.choices:
            kind = "choice"
        return Check(
            kind, self.help, ge=self.ge, gt=self.gt, le=self.le, lt=self.lt, choices=self.choices
        )

    def convert(self, value: Any) -> Any:
        """The value, converted (``2.0`` -> ``2`` for ints), or ValueError saying what is
        wrong (``must be >= 1, got 0``)."""
        check = self.value_check
        if check is None:
            if not isinstance(value, Mapping):
                raise ValueError(f"must be a mapping of key: value, got {value!r}")
            return dict(value)
        return check.apply(value)

    def check(self, value: Any, where: str | None = None) -> Any:
        """``convert``, with a UsageError naming ``where`` (the flag by default):
        ``--steps must be >= 1, got 0``."""
        try:
            return self.convert(value)
        except ValueError as exc:
            raise UsageError(f"{where or self.flag} {exc}") from None

    def describe(self) -> str:
        """The accepted values in words, for docs and hints: ``integer >= 1``."""
        check = self.value_check
        return "key=value (repeatable)" if check is None else check.describe()

    def help_text(self) -> str:
        """The ``--help`` line: the help, then the default when there is one."""
        shown = self.default_text
        if shown is None and self.default is not None and self.kind != "bool":
            if self.kind == "int":
                shown = f"{self.default:,}"
            elif self.kind == "real":
                shown = f"{self.default:g}"
            else:
                shown = str(self.default)
        return self.help if shown is None else f"{self.help} \\[default: {shown}]"


def flag(option: str) -> str:
    """The command-line flag of a run option: ``'num_env_runners'`` -> ``'--num-env-runners'``."""
    return "--" + option.replace("_", "-")


def flag_of(name: str) -> str:
    """The flag of the option ``name`` as whichever backend declares it spells it."""
    from rlpick.backends import all_backends

    for backend in all_backends():
        option = backend.option_map.get(name)
        if option is not None:
            return option.flag
    return flag(name)


#: Options every backend takes; the CLI handles ``json``, ``plot`` and ``log_folder`` itself.
COMMON_PANEL = "Common options"
SEED = Option(
    "seed", "int", "Random seed (random when absent; always saved).", panel=COMMON_PANEL, ge=0
)
#: Options several backends take; a backend lists the ones it accepts in its ``options``.
HYPERPARAM = Option(
    "hyperparam",
    "assignments",
    "Override a hyperparameter: key=value (YAML value; repeatable).",
    panel=COMMON_PANEL,
    short="-p",
)
ENV_KWARGS = Option(
    "env_kwargs",
    "assignments",
    "Pass an option to the env: key=value (repeatable), e.g. map_name=8x8.",
    panel=COMMON_PANEL,
)
#: The training-loop options of the env-step learners (sb3, tianshou): one declaration each.
TIMESTEPS = Option(
    "timesteps",
    "int",
    "Training budget in env steps.",
    default_text="the preset's",
    ge=1,
    short="-n",
)
EVAL_FREQ = Option("eval_freq", "int", "Evaluate every N steps.")
EVAL_EPISODES = Option("eval_episodes", "int", "Episodes per evaluation.", ge=1)
EARLY_STOP = Option(
    "early_stop", "bool", "Stop at the env's reward threshold.", default=True, default_text="on"
)
#: Model-based RL (mbpo on sb3, pets on mbrl): where the model's reward and termination come
#: from, and the model-free run drawn beside it.
MODEL_PANEL = "Model-based RL (mbpo, pets)"
MODEL_REWARD = Option(
    "reward",
    "str",
    "Model-based RL: the reward in imagined steps: learned (by the ensemble), known (rlpick's "
    "formula for a standard env) or module:function (obs, action, next_obs) -> reward.",
    panel=MODEL_PANEL,
    default_text="pets: known when rlpick has the env's formula; mbpo: learned",
)
MODEL_TERMINATION = Option(
    "termination",
    "str",
    "Model-based RL: when an imagined episode ends: known, learned (a classifier), never, or "
    "module:function (obs, action, next_obs) -> bool.",
    panel=MODEL_PANEL,
    default_text="known when rlpick has the env's rule, else learned (mbpo) or never (pets)",
)
BASELINE = Option(
    "baseline",
    "str",
    "Also train this algorithm on the same task and draw it beside: a model-free one (sac) "
    "for mbpo and pets, an unconstrained one (ppo) for safe RL.",
)
#: Names every backend accepts without declaring them.
COMMON_OPTIONS = frozenset({"json", "plot", "log_folder", "seed"})


@dataclass(frozen=True)
class RunRequest:
    """Everything a backend's ``plan`` needs. ``options`` holds only what the user gave
    (checked against the declarations); ``seed`` is the user's or a freshly drawn one."""

    algorithms: tuple[Algorithm, ...]
    spec: RunSpec
    target: str
    options: Mapping[str, Any]
    log_folder: Path
    catalog: Catalog
    seed: int
    seed_source: str = "random"  # "--seed" when the user gave it

    @property
    def algorithm(self) -> Algorithm:
        return self.algorithms[0]

    def option(self, name: str, default: Any = None) -> Any:
        return self.options.get(name, default)


class ProgressBar(Protocol):
    def update(self, completed: float, info: str = "") -> None: ...

    def close(self) -> None: ...


class Reporter(Protocol):
    """How library code tells the user what is going on; the CLI's draws on stderr.

    Library code never prints: it calls these, and a headless caller passes
    ``NullReporter()`` (the default everywhere).
    """

    def info(self, text: str) -> None: ...

    def note(self, text: str) -> None: ...

    def status(self, text: str) -> AbstractContextManager[None]: ...

    def progress(
        self, description: str, total: float | None, *, unit: str = "", delay_s: float = 0.0
    ) -> ProgressBar: ...


class _NullBar:
    def update(self, completed: float, info: str = "") -> None:
        return None

    def close(self) -> None:
        return None


class NullReporter:
    """Reports nothing: for library use, tests and benchmarks."""

    def info(self, text: str) -> None:
        return None

    def note(self, text: str) -> None:
        return None

    def status(self, text: str) -> AbstractContextManager[None]:
        return nullcontext()

    def progress(
        self, description: str, total: float | None, *, unit: str = "", delay_s: float = 0.0
    ) -> ProgressBar:
        return _NullBar()


class RunResult(Protocol):
    """What ``run`` returns: ``to_json()`` is ``result.json`` and the ``--json`` output,
    the common envelope (``rlpick.backends.envelope``) plus the backend's own fields."""

    @property
    def run_dir(self) -> Path | None: ...

    @property
    def status(self) -> Status: ...

    def to_json(self) -> dict[str, Any]: ...


class SavedPolicy(Protocol):
    """A trained policy loaded from a run folder, acting on one observation at a time."""

    #: The run's TARGET and ``--env-kwargs``: what it was trained on.
    target: str
    env_kwargs: Mapping[str, Any]

    def act(self, observation: Any) -> Any:
        """The greedy (deterministic) action for one raw env observation."""
        ...

    def close(self) -> None: ...


@dataclass(frozen=True)
class SpecProblem:
    """One problem in a catalog entry's run block: ``where`` is relative to the block."""

    where: str
    message: str


#: ``check_spec(algorithm_id, spec) -> problems``: checks a catalog run block without
#: importing the backend's heavy library (``rlpick catalog validate`` calls it).
SpecCheck = Callable[[str, "RunSpec"], list[SpecProblem]]


@dataclass(frozen=True)
class Command:
    """A command a backend adds to ``rlpick``: ``target`` is ``module:function`` (a typer
    command function). With ``group``, it is ``rlpick <group> <name>``."""

    name: str
    target: str
    group: str | None = None
    no_args_is_help: bool = True

    def load(self) -> Callable[..., Any]:
        module, _, attribute = self.target.partition(":")
        function: Callable[..., Any] = getattr(importlib.import_module(module), attribute)
        return function


@dataclass(frozen=True)
class Backend:
    """One backend of ``rlpick run``.

    ``runner`` names the module with ``plan(request) -> Plan`` and
    ``run(plan, reporter) -> RunResult``; ``renderer`` the module with
    ``render(result, console)`` and, optionally, ``render_plan(plan, console)``. Both are
    imported only when a run starts, so they may import the heavy libraries at module level
    (but need not).
    """

    key: str
    title: str
    #: What TARGET may be, in words (shown by ``rlpick run --help`` and errors).
    target: str
    #: The ``--help`` panel of this backend's options.
    panel: str
    runner: str
    renderer: str
    options: tuple[Option, ...] = ()
    #: Example targets by action space (``"*"``: any), for the commands rlpick suggests.
    examples: Mapping[str, str] = field(default_factory=lambda: {"*": ""})
    #: True when TARGET is a gymnasium env, so ``rlpick recommend --env ENV`` targets it.
    takes_env: bool = False
    #: True when ``rlpick run a,b,c`` compares several algorithms in one run.
    compares: bool = False
    #: The module of the member-run hooks (``rlpick.backends.comparison``): with it,
    #: ``rlpick run a,b,c ENV --seeds N`` compares single runs, run in worker processes.
    members: str | None = None
    check_spec: SpecCheck | None = None
    commands: tuple[Command, ...] = ()
    #: Packages whose versions the result's ``versions`` lists (besides rlpick, python, numpy).
    packages: tuple[str, ...] = ()
    #: ``module:function`` loading one of this backend's run folders as a ``SavedPolicy``
    #: (``rlpick collect`` rolls it out, ``rlpick eval`` evaluates it when the backend has no
    #: evaluation of its own): ``(run_dir, result, *, best=False) -> policy``.
    policy_loader: str | None = None
    #: ``"module:function"`` that re-evaluates a saved run of this backend, called as
    #: ``function(run_dir, *, episodes, seed, reporter) -> report`` (``report.to_json()``;
    #: the renderer's ``render_eval(report, console)`` shows it). ``rlpick eval RUN_DIR``
    #: calls it for the runs whose ``result.json`` names this backend.
    evaluate: str | None = None

    # -- declarations -------------------------------------------------------------------
    @cached_property
    def option_map(self) -> dict[str, Option]:
        return {option.name: option for option in (SEED, *self.options)}

    def accepts(self, name: str) -> bool:
        return name in COMMON_OPTIONS or name in self.option_map

    def defaults(self) -> dict[str, Any]:
        """The declared defaults: what applies when neither user nor catalog gives a value."""
        return {o.name: o.default for o in self.options if o.default is not None}

    def example_for(self, action_spaces: tuple[str, ...]) -> str:
        for space in action_spaces:
            if space in self.examples:
                return self.examples[space]
        return self.examples["*"]

    def check_options(self, algorithm_id: str, given: Mapping[str, Any]) -> dict[str, Any]:
        """Refuse options that mean nothing to this backend; check and convert the rest."""
        stray = sorted(name for name in given if not self.accepts(name))
        if stray:
            flags = ", ".join(flag_of(name) for name in stray)
            accepted = ", ".join(flag_of(n) for n in sorted({*self.option_map, *COMMON_OPTIONS}))
            raise UsageError(
                f"{flags} does not apply to {algorithm_id} (runner {self.key}: {self.title})",
                hint=f"this runner accepts: {accepted}",
            )
        return {
            name: self.option_map[name].check(value) if name in self.option_map else value
            for name, value in given.items()
        }

    # -- the steps ------------------------------------------------------------------------
    def plan(self, request: RunRequest) -> Any:
        return importlib.import_module(self.runner).plan(request)

    def run(self, plan: Any, reporter: Reporter | None = None) -> RunResult:
        result: RunResult = importlib.import_module(self.runner).run(
            plan, reporter or NullReporter()
        )
        return result

    def render_plan(self, plan: Any, console: Console) -> None:
        hook = getattr(importlib.import_module(self.renderer), "render_plan", None)
        if hook is not None:
            hook(plan, console)

    def render(self, result: RunResult, console: Console) -> None:
        importlib.import_module(self.renderer).render(result, console)

    def evaluate_run(
        self, run_dir: Path, *, episodes: int, seed: int | None, reporter: Reporter
    ) -> Any:
        if self.evaluate is None:
            raise UsageError(f"the {self.key} runner cannot evaluate a saved run")
        module, _, function = self.evaluate.partition(":")
        evaluate = getattr(importlib.import_module(module), function)
        return evaluate(run_dir, episodes=episodes, seed=seed, reporter=reporter)

    def render_eval(self, report: Any, console: Console) -> None:
        importlib.import_module(self.renderer).render_eval(report, console)
